//! The dissertation's tables that the report sets beside ours and grades its conclusions on,
//! written once, as data: the template shows them through `diss.…` keys, and the grading rules'
//! test applies each rule to them.

/// Table 5.4 experiment (Off, Skyhook, SMC) for m1, m3–m8 [g].
pub const T54_EXPERIMENT: [[f64; 8]; 3] = [
    [0.125, f64::NAN, 0.115, 0.102, 0.129, 0.241, 0.040, 0.494],
    [0.113, f64::NAN, 0.069, 0.055, 0.052, 0.115, 0.072, 0.449],
    [0.121, f64::NAN, 0.072, 0.063, 0.058, 0.150, 0.059, 0.431],
];

/// Table 5.4's model column of m1, m3–m8 [g] (Off, Skyhook, SMC; m2 not tabled), as
/// [`T54_EXPERIMENT`] holds the experiment's.
pub const T54_MODEL: [[f64; 8]; 3] = [
    [0.124, f64::NAN, 0.077, 0.079, 0.125, 0.124, 0.040, 0.406],
    [0.089, f64::NAN, 0.045, 0.040, 0.041, 0.091, 0.105, 0.492],
    [0.094, f64::NAN, 0.052, 0.043, 0.056, 0.131, 0.074, 0.417],
];

/// Table 6.2 (the five configurations under Skyhook, the Hexapod's forces scaled by 4/6):
/// (metric, [Pyramid, Vertical, Trapezoid, Vee, Hexapod]) in g (m10 in inches); m2 and m9 are
/// not tabled.
pub const TABLE_6_2: [(usize, [f64; 5]); 8] = [
    (1, [0.089, 0.054, 0.053, 0.084, 0.056]),
    (3, [0.045, 0.096, 0.046, 0.046, 0.047]),
    (4, [0.040, 0.070, 0.062, 0.103, 0.041]),
    (5, [0.041, 0.050, 0.045, 0.038, 0.040]),
    (6, [0.091, 0.083, 0.072, 0.068, 0.047]),
    (7, [0.105, 0.067, 0.065, 0.102, 0.111]),
    (8, [0.492, 0.421, 0.390, 0.501, 0.485]),
    (10, [7.8, 5.1, 5.0, 6.3, 5.5]),
];

/// Sets table 6.2 into `v` under `{prefix}.{configuration index}.m{k}`: `diss.t62` for the
/// template, `study.configurations` (our own keys) for grading the rules on it.
pub fn set_table_6_2(v: &mut super::Values, prefix: &str) {
    for (k, row) in TABLE_6_2 {
        for (i, x) in row.iter().enumerate() {
            v.set(format!("{prefix}.{i}.m{k}"), *x);
        }
    }
}

/// Table 5.3 (the Rep. Launch floor, measured) at the top corner of the Rigid floor and of Off,
/// Skyhook and SMC [g]: the RMS per axis x, y, z, f(x, y, z) RMS m8, the maximum per axis and
/// f(x, y, z) maximum m9, in [`TABLE_5_3_COLUMNS`]' order.
pub const TABLE_5_3: [(&str, [f64; 8]); 4] = [
    ("rigid", [1.59, 1.30, 0.494, 2.11, 5.71, 5.2, 1.87, 5.71]),
    ("off", [0.408, 0.348, 0.244, 0.59, 1.36, 1.32, 0.807, 1.36]),
    ("skyhook", [0.437, 0.396, 0.258, 0.644, 1.51, 1.73, 0.84, 1.73]),
    ("smc", [0.426, 0.385, 0.247, 0.625, 1.41, 1.48, 0.802, 1.48]),
];

/// The keys of [`TABLE_5_3`]'s columns, as our runs' (`Values::set_metrics`).
pub const TABLE_5_3_COLUMNS: [&str; 8] =
    ["rms_x", "rms_y", "rms_z", "m8", "peak_x", "peak_y", "peak_z", "m9"];

/// Sets table 5.3 into `v` under `{prefix}.{case}.{column}`: `diss.t53` for the template.
pub fn set_table_5_3(v: &mut super::Values, prefix: &str) {
    for (case, row) in TABLE_5_3 {
        for (column, x) in TABLE_5_3_COLUMNS.iter().zip(row) {
            v.set(format!("{prefix}.{case}.{column}"), x);
        }
    }
}

#[cfg(test)]
/// Table 5.2 (the Colored floor, measured): f(x, y, z) RMS m8 and maximum m9 [g], as table 5.3.
pub const TABLE_5_2_COMPOSITE: [(&str, f64, f64); 4] =
    [("rigid", 1.07, 3.46), ("off", 0.489, 1.38), ("skyhook", 0.469, 2.48), ("smc", 0.434, 1.08)];

#[cfg(test)]
/// Sets tables 5.2's and 5.3's composites into `v` under our keys: the Colored runs as
/// `t54.scene.{control}` with their rigid floor `rigid.delivered`, the Launch runs as
/// `t53.scene.{control}` with `rigid.launch_delivered` — for grading the rules on them.
pub fn set_composites_as_ours(v: &mut super::Values) {
    let column = |key| TABLE_5_3_COLUMNS.iter().position(|c| *c == key).expect("a column");
    let (m8, m9) = (column("m8"), column("m9"));
    let table_5_3 = TABLE_5_3.map(|(case, row)| (case, row[m8], row[m9]));
    for (table, runs, rigid) in [
        (TABLE_5_2_COMPOSITE, "t54.scene", "rigid.delivered"),
        (table_5_3, "t53.scene", "rigid.launch_delivered"),
    ] {
        for (case, m8, m9) in table {
            let key = if case == "rigid" { rigid.to_string() } else { format!("{runs}.{case}") };
            v.set(format!("{key}.m8"), m8);
            v.set(format!("{key}.m9"), m9);
        }
    }
}

/// Table 6.1's mean effectiveness (6.5) of the Pyramid, Vertical, Trapezoid, Vee and Hexapod.
pub const TABLE_6_1_MEAN: [(&str, f64); 5] =
    [("pyramid", 0.43), ("vertical", 0.49), ("trapezoid", 0.51), ("vee", 0.52), ("hexapod", 0.54)];

/// Sets table 6.1 into `v` under `{prefix}.{configuration}.{mode}.eps` (ε1–ε6, the
/// identification's targets in urdf/identified.json, which holds them as data) and
/// `{prefix}.{configuration}.eps_mean`: `diss.t61` for the template, `modes` (our own keys) for
/// grading the rules on it.
pub fn set_table_6_1(v: &mut super::Values, prefix: &str) -> anyhow::Result<()> {
    for (c, mean) in TABLE_6_1_MEAN {
        v.set(format!("{prefix}.{c}.eps_mean"), mean);
    }
    let json: serde_json::Value =
        serde_json::from_str(include_str!("../../../urdf/identified.json"))?;
    let targets = json["targets"].as_array().ok_or_else(|| anyhow::anyhow!("no targets"))?;
    for t in targets {
        let (Some(c), Some(q), Some(x)) =
            (t["configuration"].as_str(), t["quantity"].as_str(), t["target"].as_f64())
        else {
            continue;
        };
        if let Some(j) = q.strip_prefix("eps").and_then(|j| j.parse::<usize>().ok()) {
            v.set(format!("{prefix}.{c}.{}.eps", j - 1), x);
        }
    }
    Ok(())
}

/// Table 6.3 (the passive Klembczyk–Mosher suspension against the Trapezoid): m1–m10 of
/// Klembczyk Off, Trapezoid Off, Skyhook, SMC — g, m9 as printed (its unit, like table 5.4's,
/// is m/s²; the rules compare m9 only within the table), m10 in inches.
pub const TABLE_6_3: [[f64; 10]; 4] = [
    [0.351, 0.181, 0.157, 0.172, 0.156, 0.206, 0.175, 1.037, 26.294, 8.654],
    [0.080, 0.039, 0.168, 0.244, 0.086, 0.085, 0.028, 0.505, 12.479, 6.579],
    [0.053, 0.027, 0.046, 0.062, 0.045, 0.072, 0.065, 0.390, 11.415, 5.039],
    [0.055, 0.025, 0.078, 0.101, 0.047, 0.091, 0.051, 0.399, 10.317, 5.154],
];

/// Tables 6.4 and 6.5 (payload and CG perturbations of the Trapezoid): m̂1–m̂7 (areas, 6.4),
/// m8 [g], m9 (as printed), m10 [in], by the perturbation study's case index (0 Off 1200 lb,
/// 1 Off 600 lb, 2 Off CG 1/2, 5 Skyhook 1200 lb, 6 Skyhook 600 lb, 7 Skyhook CG 1/2).
pub const TABLES_6_4_AND_6_5: [(usize, [f64; 10]); 6] = [
    (0, [2.66, 1.87, 1.22, 1.63, 0.79, 0.86, 0.09, 0.52, 12.48, 9.84]),
    (1, [2.41, 1.80, 0.87, 1.23, 0.70, 0.66, 0.14, 0.54, 12.62, 6.06]),
    (2, [2.15, 1.47, 0.80, 1.12, 0.76, 0.48, 0.07, 0.36, 8.64, 6.04]),
    (5, [1.51, 1.09, 0.31, 0.41, 0.37, 0.74, 0.25, 0.39, 11.42, 5.04]),
    (6, [1.08, 0.85, 0.28, 0.32, 0.35, 0.80, 0.34, 0.45, 13.91, 3.88]),
    (7, [1.32, 0.97, 0.24, 0.32, 0.36, 0.57, 0.24, 0.31, 9.84, 4.85]),
];

/// Table 6.6 (the Trapezoid at 0 and 100 °C): m1–m10, by the perturbation study's case index
/// (3 Off 0 °C, 4 Off 100 °C, 8 Skyhook 0 °C, 9 Skyhook 100 °C).
pub const TABLE_6_6: [(usize, [f64; 10]); 4] = [
    (3, [0.065, 0.025, 0.081, 0.116, 0.058, 0.083, 0.044, 0.384, 9.481, 6.500]),
    (4, [0.131, 0.051, 0.290, 0.361, 0.133, 0.091, 0.022, 0.691, 16.243, 12.807]),
    (8, [0.046, 0.019, 0.041, 0.051, 0.042, 0.072, 0.071, 0.393, 10.812, 4.531]),
    (9, [0.079, 0.037, 0.135, 0.162, 0.063, 0.124, 0.035, 0.459, 13.050, 7.783]),
];

/// Sets table 6.3 into `v` under `{prefix}.{row}.m{k}`: `diss.t63` for the template,
/// `study.baseline` (our own keys) for grading the rules on it.
pub fn set_table_6_3(v: &mut super::Values, prefix: &str) {
    for (i, row) in TABLE_6_3.iter().enumerate() {
        for (k, x) in row.iter().enumerate() {
            v.set(format!("{prefix}.{i}.m{}", k + 1), *x);
        }
    }
}

/// Sets tables 6.4–6.6 into `v` under `{prefix}.{case}.mhat{k}` (m̂, areas) and `.m{k}`:
/// `diss.perturbations` for the template, `study.perturbations` (our own keys) for grading the
/// rules on them.
pub fn set_perturbations(v: &mut super::Values, prefix: &str) {
    for (case, row) in TABLES_6_4_AND_6_5 {
        for (k, x) in row.iter().enumerate() {
            let key = if k < 7 { format!("mhat{}", k + 1) } else { format!("m{}", k + 1) };
            v.set(format!("{prefix}.{case}.{key}"), *x);
        }
    }
    for (case, row) in TABLE_6_6 {
        for (k, x) in row.iter().enumerate() {
            v.set(format!("{prefix}.{case}.m{}", k + 1), *x);
        }
    }
}
