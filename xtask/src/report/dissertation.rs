//! The dissertation's tables that the report sets beside ours and grades its conclusions on,
//! written once, as data: the template shows them through `diss.…` keys, and the grading rules'
//! test applies each rule to them.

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
