//! `mrsim fit`: identify the lumped damper parameters of (2.16) from a measured
//! force/displacement record by constrained least squares (2.22), per cycle and per
//! (temperature, current), and write a damper data set every command can load.

use anyhow::{Context, Result, bail, ensure};
use clap::Args;
use models::damper::identify::{Cycle, Fit, fit_cycles, split_cycles};
use models::damper::{DamperDataSet, DataSetLimits, LumpedParameters, TemperatureTable};
use rayon::prelude::*;
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use viewer::plot::{self, Series};

/// Options of `mrsim fit`.
#[derive(Debug, Args)]
#[command(
    after_help = "Example:\n  mrsim fit --record rig.csv --json fit.json --dataset-out mine.toml --plot-loops loops.svg\n  mrsim damper --dataset mine.toml --current 1.0\n\n\
The record CSV has time_s, displacement_m, force_n and optionally temperature_c and current_a.\n\
Cycles are cut at upward crossings of the mean displacement and reduced to their fundamental (2.3).\n\
Each cycle is fitted alone (energy error 2.24, CCF 2.25-2.27), then all cycles of one current and\n\
temperature bin together; cycles of several frequencies are needed to separate k_d from m_f (2.29)."
)]
pub struct FitArgs {
    /// The measured record (CSV).
    #[arg(long, value_name = "PATH")]
    pub record: PathBuf,
    /// Width of the temperature bins the cycles are grouped in [°C] (2.5 used 1 °C).
    #[arg(long, default_value_t = 1.0, value_name = "DEGC")]
    pub temperature_step: f64,
    /// Fewest complete cycles the record must hold.
    #[arg(long, default_value_t = 1, value_name = "N")]
    pub min_cycles: usize,
    /// Write the per-cycle and per-group results as JSON.
    #[arg(long, value_name = "PATH")]
    pub json: Option<PathBuf>,
    /// Write the identified parameters as a damper data set (needs at least three currents per
    /// temperature for the quadratic of (4.52)).
    #[arg(long, value_name = "PATH.toml")]
    pub dataset_out: Option<PathBuf>,
    /// Name of the written data set.
    #[arg(long, default_value = "fitted")]
    pub name: String,
    /// Coil lag τ to record in the data set [s] (not identifiable from constant-current loops).
    #[arg(long, default_value_t = 0.025, value_name = "S")]
    pub coil_lag: f64,
    /// Total stroke to record in the data set [m].
    #[arg(long, default_value_t = 0.1524, value_name = "M")]
    pub stroke: f64,
    /// Fully extended length to record in the data set [m].
    #[arg(long, default_value_t = 0.5969, value_name = "M")]
    pub extended_length: f64,
    /// Draw measured and model force-velocity loops of each group's first cycle (SVG).
    #[arg(long, value_name = "PATH.svg")]
    pub plot_loops: Option<PathBuf>,
}

#[derive(Serialize)]
struct CycleReport {
    index: usize,
    frequency_hz: f64,
    temperature_c: Option<f64>,
    current_a: Option<f64>,
    energy_error_percent: f64,
    ccf: f64,
    gamma_n_per_m: f64,
}

#[derive(Serialize)]
struct GroupReport {
    temperature_c: f64,
    current_a: f64,
    cycles: usize,
    frequencies_hz: Vec<f64>,
    params: LumpedParameters,
    energy_error_percent: f64,
    ccf: f64,
    rms_residual_n: f64,
}

type Columns = (Vec<f64>, Vec<f64>, Vec<f64>, Option<Vec<f64>>, Option<Vec<f64>>);

fn read(path: &Path) -> Result<Columns> {
    let file = path.display();
    let mut r = csv::Reader::from_path(path).with_context(|| format!("cannot read {file}"))?;
    let header: Vec<String> = r.headers()?.iter().map(|h| h.trim().to_string()).collect();
    let find = |n: &str| header.iter().position(|h| h == n);
    let need = |n: &str| {
        find(n).with_context(|| {
            format!("{file}: missing column `{n}` (columns: {})", header.join(", "))
        })
    };
    let (it, ix, iforce) = (need("time_s")?, need("displacement_m")?, need("force_n")?);
    let (itemp, icur) = (find("temperature_c"), find("current_a"));
    let (mut t, mut x, mut f, mut temp, mut cur) = (vec![], vec![], vec![], vec![], vec![]);
    for (row, rec) in r.records().enumerate() {
        let rec = rec.with_context(|| format!("{file}: row {}", row + 1))?;
        let num = |i: usize| -> Result<f64> {
            let text = rec.get(i).unwrap_or("");
            text.trim().parse().with_context(|| {
                format!("{file}: row {}, column `{}`: `{text}` is not a number", row + 1, header[i])
            })
        };
        t.push(num(it)?);
        x.push(num(ix)?);
        f.push(num(iforce)?);
        if let Some(i) = itemp {
            temp.push(num(i)?);
        }
        if let Some(i) = icur {
            cur.push(num(i)?);
        }
    }
    Ok((t, x, f, itemp.map(|_| temp), icur.map(|_| cur)))
}

/// Cycles grouped by (temperature bin, current in mA).
type Groups<'a> = BTreeMap<(i64, i64), Vec<&'a Cycle>>;

/// Reads the record and splits it into complete cycles; returns the record's name and the cycles.
fn load_cycles(a: &FitArgs) -> Result<(String, Vec<Cycle>)> {
    ensure!(a.temperature_step > 0.0, "--temperature-step must be positive");
    let (t, x, f, temp, cur) = read(&a.record)?;
    let file = a.record.display().to_string();
    let cycles =
        split_cycles(&t, &x, &f, temp.as_deref(), cur.as_deref()).with_context(|| file.clone())?;
    if cycles.len() < a.min_cycles.max(1) {
        bail!(
            "{file}: the record holds {} complete cycle(s); at least {} are needed",
            cycles.len(),
            a.min_cycles.max(1)
        );
    }
    Ok((file, cycles))
}

/// Fits every cycle alone and reports each one's frequency, energy error, CCF and γ.
fn cycle_reports(cycles: &[Cycle]) -> Result<Vec<CycleReport>> {
    let per_cycle: Vec<Fit> =
        cycles.par_iter().map(|c| fit_cycles(&[c])).collect::<Result<_, _>>()?;
    Ok(cycles
        .iter()
        .zip(&per_cycle)
        .enumerate()
        .map(|(i, (c, fit))| CycleReport {
            index: i,
            frequency_hz: c.omega / (2.0 * std::f64::consts::PI),
            temperature_c: c.temperature_c,
            current_a: c.current_a,
            energy_error_percent: fit.energy_error_percent,
            ccf: fit.ccf,
            gamma_n_per_m: fit.params.gamma(c.omega),
        })
        .collect())
}

/// Groups the cycles by temperature bin × current.
fn group_cycles(cycles: &[Cycle], temperature_step: f64) -> Groups<'_> {
    // Groups: temperature bin × current (rounded to 1 mA).
    let mut groups: Groups = BTreeMap::new();
    for c in cycles {
        let tb = (c.temperature_c.unwrap_or(25.0) / temperature_step).round() as i64;
        let cb = (c.current_a.unwrap_or(0.0) * 1000.0).round() as i64;
        groups.entry((tb, cb)).or_default().push(c);
    }
    groups
}

/// Reports each group's bin, cycle count, distinct frequencies and fitted parameters.
fn summarize_groups(
    keys: &[(i64, i64)],
    fits: &[Fit],
    groups: &Groups,
    temperature_step: f64,
) -> Vec<GroupReport> {
    keys.iter()
        .zip(fits)
        .map(|(k, fit)| {
            let mut freqs: Vec<f64> = groups[k]
                .iter()
                .map(|c| (c.omega / (2.0 * std::f64::consts::PI) * 100.0).round() / 100.0)
                .collect();
            freqs.sort_by(f64::total_cmp);
            freqs.dedup();
            GroupReport {
                temperature_c: k.0 as f64 * temperature_step,
                current_a: k.1 as f64 / 1000.0,
                cycles: groups[k].len(),
                frequencies_hz: freqs,
                params: fit.params,
                energy_error_percent: fit.energy_error_percent,
                ccf: fit.ccf,
                rms_residual_n: fit.rms_residual_n,
            }
        })
        .collect()
}

/// Prints the identification summary and the table of group parameters.
fn print_groups(
    file: &str,
    cycles: usize,
    group_reports: &[GroupReport],
    worst_de: f64,
    worst_ccf: f64,
) {
    say!(
        "identified {cycles} cycle(s) of {file} in {} group(s); worst cycle: energy error {worst_de:.3} % (2.24), CCF {worst_ccf:.4} (2.27)",
        group_reports.len()
    );
    say!(
        "  {:>6} {:>6} {:>6} {:>9} {:>9} {:>9} {:>7} {:>8} {:>7} {:>8}  {:>7} {:>7}",
        "T[°C]",
        "φ[A]",
        "cycles",
        "f0[N]",
        "k_d[N/m]",
        "c_po",
        "m_f[kg]",
        "f_y[N]",
        "λ1",
        "λ2",
        "ΔE[%]",
        "CCF"
    );
    for g in group_reports {
        let p = &g.params;
        say!(
            "  {:>6.1} {:>6.3} {:>6} {:>9.1} {:>9.1} {:>9.1} {:>7.3} {:>8.1} {:>7.3} {:>8.2}  {:>7.3} {:>7.4}",
            g.temperature_c,
            g.current_a,
            g.cycles,
            p.f0,
            p.k_d,
            p.c_po,
            p.m_f,
            p.f_y,
            p.lambda1,
            p.lambda2,
            g.energy_error_percent,
            g.ccf
        );
        if g.frequencies_hz.len() < 2 {
            say!(
                "         (one frequency only: k_d and m_f are known only through γ = k_d − ω² m_f, 2.29)"
            );
        }
    }
}

/// The damper data set identified: one table per temperature bin, each row the group fit (2.22)
/// at one current; its TOML text carries a header saying where each number comes from.
fn dataset_text(
    a: &FitArgs,
    file: &str,
    keys: &[(i64, i64)],
    group_reports: &[GroupReport],
    worst_de: f64,
    worst_ccf: f64,
) -> Result<String> {
    let mut by_temp: BTreeMap<i64, Vec<&GroupReport>> = BTreeMap::new();
    for (k, g) in keys.iter().zip(group_reports) {
        by_temp.entry(k.0).or_default().push(g);
    }
    let phi_max = group_reports.iter().map(|g| g.current_a).fold(0.0, f64::max);
    ensure!(
        phi_max > 0.0,
        "{file}: all cycles are at 0 A; a data set needs currents (a current_a column)"
    );
    let mut table = Vec::new();
    for (tb, gs) in &by_temp {
        ensure!(
            gs.len() >= 3,
            "{file}: {} °C has {} current(s); the quadratic in current (4.52) needs at least 3 for --dataset-out",
            *tb as f64 * a.temperature_step,
            gs.len()
        );
        let col = |f: &dyn Fn(&LumpedParameters) -> f64| gs.iter().map(|g| f(&g.params)).collect();
        table.push(TemperatureTable {
            temperature_c: *tb as f64 * a.temperature_step,
            currents_a: gs.iter().map(|g| g.current_a).collect(),
            f0_n: col(&|p| p.f0),
            k_d_n_per_m: col(&|p| p.k_d),
            c_po_n_s_per_m: col(&|p| p.c_po),
            m_f_kg: col(&|p| p.m_f),
            f_y_n: col(&|p| p.f_y),
            lambda1_per_s: col(&|p| p.lambda1),
            lambda2_s_per_m: col(&|p| p.lambda2),
        });
    }
    let limits = DataSetLimits {
        name: a.name.clone(),
        description: format!("identified from {file}"),
        phi_max_a: phi_max,
        coil_lag_s: a.coil_lag,
        stroke_m: a.stroke,
        extended_length_m: a.extended_length,
    };
    let set = DamperDataSet::new(limits, table)
        .context("the identified parameters do not form a valid data set")?;
    let header = format!(
        "# Damper data set identified by `mrsim fit` from {file}.\n\
         # Each table row holds the group fit (2.22) of the cycles at that current and temperature\n\
         # (temperature bins of {} °C); worst cycle energy error {worst_de:.3} % (2.24), CCF {worst_ccf:.4} (2.27).\n\
         # phi_max_a: the largest current in the record; coil_lag_s, stroke_m, extended_length_m: given\n\
         # with --coil-lag, --stroke, --extended-length (not identifiable from constant-current loops).\n\n",
        a.temperature_step
    );
    Ok(header + &set.to_toml()?)
}

/// Checks that `text` loads as a damper data set, writes it to `path` and returns the
/// quadratic coefficients of (4.52) fitted per table as JSON.
fn write_dataset(path: &Path, text: &str) -> Result<serde_json::Value> {
    // The data set must load as every command will load it.
    let set = DamperDataSet::from_toml(&path.display().to_string(), text)
        .context("the identified parameters do not form a valid data set")?;
    std::fs::write(path, text).with_context(|| format!("cannot write {}", path.display()))?;
    let coeffs: Vec<serde_json::Value> = set
        .table
        .iter()
        .map(|t| {
            let q = set.model_at(t.temperature_c).expect("tabulated temperature");
            serde_json::json!({"temperature_c": t.temperature_c, "coefficients_p0_p1_p2": q.coefficients})
        })
        .collect();
    say!(
        "wrote damper data set {} ({} table(s); quadratic coefficients of (4.52) fitted per table)",
        path.display(),
        set.table.len()
    );
    Ok(serde_json::Value::Array(coeffs))
}

/// Draws measured and model force-velocity loops of the first cycle of up to four groups.
fn plot_loops(
    path: &Path,
    temperature_step: f64,
    keys: &[(i64, i64)],
    fits: &[Fit],
    groups: &Groups,
) -> Result<()> {
    super::ensure_svg(path)?;
    let mut labels = Vec::new();
    let mut points = Vec::new();
    for (k, fit) in keys.iter().zip(fits).take(4) {
        let c = groups[k][0];
        labels.push(format!(
            "measured {:.0} °C {:.2} A",
            k.0 as f64 * temperature_step,
            k.1 as f64 / 1000.0
        ));
        points.push(c.x_dot.iter().copied().zip(c.force.iter().copied()).collect::<Vec<_>>());
        labels.push(format!(
            "model {:.0} °C {:.2} A",
            k.0 as f64 * temperature_step,
            k.1 as f64 / 1000.0
        ));
        points.push(
            (0..c.x.len())
                .map(|i| (c.x_dot[i], fit.params.rig_force(c.x[i], c.x_dot[i], c.x_ddot[i])))
                .collect(),
        );
    }
    let series: Vec<Series> =
        labels.iter().zip(points).map(|(l, p)| Series { label: l, points: p }).collect();
    Ok(plot::xy(
        path,
        "measured and model force loops (2.16)",
        "velocity [m/s]",
        "force [N]",
        &series,
    )?)
}

/// Runs `mrsim fit`.
pub fn run(a: &FitArgs) -> Result<()> {
    let (file, cycles) = load_cycles(a)?;
    let reports = cycle_reports(&cycles)?;
    let groups = group_cycles(&cycles, a.temperature_step);
    let keys: Vec<(i64, i64)> = groups.keys().copied().collect();
    let fits: Vec<Fit> =
        keys.par_iter().map(|k| fit_cycles(&groups[k])).collect::<Result<_, _>>()?;
    let group_reports = summarize_groups(&keys, &fits, &groups, a.temperature_step);
    let worst_de = reports.iter().map(|r| r.energy_error_percent).fold(0.0, f64::max);
    let worst_ccf = reports.iter().map(|r| r.ccf).fold(1.0, f64::min);
    print_groups(&file, cycles.len(), &group_reports, worst_de, worst_ccf);
    let quadratic = match &a.dataset_out {
        Some(path) => {
            let text = dataset_text(a, &file, &keys, &group_reports, worst_de, worst_ccf)?;
            write_dataset(path, &text)?
        }
        None => serde_json::Value::Null,
    };
    if let Some(path) = &a.json {
        let v = serde_json::json!({"record": file, "cycles": reports, "groups": group_reports, "quadratic_in_current": quadratic});
        super::write_json(path, &v)?;
    }
    if let Some(path) = &a.plot_loops {
        plot_loops(path, a.temperature_step, &keys, &fits, &groups)?;
    }
    Ok(())
}
