//! `mrsim metrics`: the performance metrics of table 5.1 (and m̂ of 6.4) from a recorded response
//! at the cabinet top corner, with bands centred on a configuration's modal frequencies.

use crate::{config, floor, metrics_table};
use anyhow::{Context, Result, ensure};
use clap::Args;
use models::metrics::{MetricOptions, ModeFrequencies, Stiffness, compute};
use std::path::{Path, PathBuf};
use viewer::plot;

/// Options of `mrsim metrics`.
#[derive(Debug, Args)]
#[command(
    after_help = "Example:\n  mrsim metrics --response corner.csv --floor floor.csv --config pyramid --json m.json --radar m.svg\n\n\
The response CSV has time_s, acc_x_mps2, acc_y_mps2, acc_z_mps2 (top-corner absolute acceleration),\n\
optionally rel_disp_x_m, rel_disp_y_m, rel_disp_z_m (top corner relative to the floor) for m10 and\n\
floor_acc_x_mps2, floor_acc_y_mps2, floor_acc_z_mps2 (the floor's acceleration) for m̂ — the columns\n\
`mrsim run --response-csv` writes.\n\n\
The bands of m1–m6 sit on the measured system's own modes (the rule of models::metrics::Stiffness):\n\
by default those of --config with its payload and temperature and the weight's preload stiffness, as\n\
`mrsim run` centres them on either engine; --study-model centres them as `mrsim study` does (the\n\
reference model without preload stiffness); --mode-frequencies gives them."
)]
pub struct MetricsArgs {
    /// The top-corner response (CSV).
    #[arg(long, value_name = "PATH")]
    pub response: PathBuf,
    /// The floor input (CSV as written by `mrsim disturbance`), for m̂1–m̂7; default: the
    /// response's floor_acc_* columns, when it has them.
    #[arg(long, value_name = "PATH")]
    pub floor: Option<PathBuf>,
    /// Configuration whose modes centre the bands (name or URDF path).
    #[arg(long, default_value = "pyramid", value_name = "NAME|PATH")]
    pub config: String,
    /// The configuration's payload, as `mrsim run` takes it.
    #[command(flatten)]
    pub payload: config::PayloadArgs,
    /// Damper operating temperature [°C] (the dampers' stiffness enters the modes).
    #[arg(long, default_value_t = 25.0, value_name = "DEGC", allow_negative_numbers = true)]
    pub temperature: f64,
    /// Centre the bands as the chapter 6 studies do: the reference model's modes without the
    /// weight's preload stiffness.
    #[arg(long, conflicts_with = "mode_frequencies")]
    pub study_model: bool,
    /// The six modal frequencies instead [Hz]: 1st rock. x, 1st rock. y, 2nd rock. x, 2nd rock.
    /// y, vertical, yaw; separated by spaces or commas.
    #[arg(long, value_name = "HZ", value_delimiter = ',', num_args = 1..=6)]
    pub mode_frequencies: Option<Vec<f64>>,
    /// Write the metrics as JSON.
    #[arg(long, value_name = "PATH")]
    pub json: Option<PathBuf>,
    /// Draw the metrics as a radar plot (SVG).
    #[arg(long, value_name = "PATH.svg")]
    pub radar: Option<PathBuf>,
}

/// Three per-axis series.
type Axes = [Vec<f64>; 3];

/// The response CSV: sample period, acceleration, relative displacement and, when it has the
/// columns, the floor's acceleration.
struct Response {
    dt: f64,
    acc: Axes,
    disp: Axes,
    floor_acc: Option<Axes>,
}

/// The columns of `names` in `header`, all or none.
fn columns(header: &[String], names: [&str; 3]) -> Option<Vec<usize>> {
    names.iter().map(|n| header.iter().position(|h| h == n)).collect()
}

/// Reads the response CSV.
fn read_response(path: &Path) -> Result<Response> {
    let file = path.display();
    let mut r = csv::Reader::from_path(path).with_context(|| format!("cannot read {file}"))?;
    let header: Vec<String> = r.headers()?.iter().map(|h| h.trim().to_string()).collect();
    let acc_cols = ["time_s", "acc_x_mps2", "acc_y_mps2", "acc_z_mps2"];
    let idx: Vec<usize> = acc_cols
        .iter()
        .map(|n| {
            header.iter().position(|h| h == n).with_context(|| {
                format!("{file}: missing column `{n}` (columns: {})", header.join(", "))
            })
        })
        .collect::<Result<_>>()?;
    let rel = columns(&header, ["rel_disp_x_m", "rel_disp_y_m", "rel_disp_z_m"]);
    let flo = columns(&header, ["floor_acc_x_mps2", "floor_acc_y_mps2", "floor_acc_z_mps2"]);
    let (mut t, mut acc, mut disp) = (Vec::new(), Axes::default(), Axes::default());
    let mut floor_acc = Axes::default();
    for (row, rec) in r.records().enumerate() {
        let rec = rec.with_context(|| format!("{file}: row {}", row + 1))?;
        let num = |i: usize| -> Result<f64> {
            let text = rec.get(i).unwrap_or("");
            let v: f64 = text.trim().parse().with_context(|| {
                format!("{file}: row {}, column `{}`: `{text}` is not a number", row + 1, header[i])
            })?;
            ensure!(
                v.is_finite(),
                "{file}: row {}, column `{}`: {v} is not finite",
                row + 1,
                header[i]
            );
            Ok(v)
        };
        ensure!(
            row < models::signals::MAX_SAMPLES,
            "{file}: more than {} rows",
            models::signals::MAX_SAMPLES
        );
        t.push(num(idx[0])?);
        for a in 0..3 {
            acc[a].push(num(idx[1 + a])?);
            disp[a].push(rel.as_ref().map_or(Ok(0.0), |r| num(r[a]))?);
            if let Some(f) = &flo {
                floor_acc[a].push(num(f[a])?);
            }
        }
    }
    ensure!(t.len() >= 16, "{file}: too few rows ({})", t.len());
    let dt = (t[t.len() - 1] - t[0]) / (t.len() - 1) as f64;
    for (k, w) in t.windows(2).enumerate() {
        ensure!(
            ((w[1] - w[0]) - dt).abs() <= 1e-6 * dt,
            "{file}: row {}: the response must be uniformly sampled (dt = {dt} s)",
            k + 2
        );
    }
    Ok(Response { dt, acc, disp, floor_acc: flo.map(|_| floor_acc) })
}

/// The band centres and the rule that chose them: given, or the configuration's modes as the
/// rule of [`Stiffness`] has them.
fn mode_frequencies(a: &MetricsArgs) -> Result<(ModeFrequencies, String)> {
    if let Some(f) = a.mode_frequencies.as_deref() {
        ensure!(
            f.len() == 6,
            "--mode-frequencies takes six frequencies (1st rocking x, 1st rocking y, 2nd rocking \
             x, 2nd rocking y, vertical, yaw), got {}",
            f.len()
        );
        ensure!(f.iter().all(|v| v.is_finite() && *v > 0.0), "--mode-frequencies must be positive");
        let freqs = ModeFrequencies {
            rocking1_x: f[0],
            rocking1_y: f[1],
            rocking2_x: f[2],
            rocking2_y: f[3],
            vertical: f[4],
            yaw: f[5],
        };
        return Ok((freqs, "given with --mode-frequencies".into()));
    }
    let mut sus = config::suspension(&a.config, a.temperature)?;
    if let Some(p) = a.payload.variant(&sus)? {
        sus = p.apply(&sus);
    }
    let stiffness = if a.study_model { Stiffness::WithoutPreload } else { Stiffness::WithPreload };
    let freqs = match stiffness {
        Stiffness::WithPreload => cosim::record::band_centres(&sus)?,
        Stiffness::WithoutPreload => ModeFrequencies::of(&sus, stiffness).with_context(|| {
            format!("configuration `{}` does not have the six modes of table 5.1; give --mode-frequencies", a.config)
        })?,
    };
    Ok((freqs, format!("{} of `{}`", stiffness.describe(), a.config)))
}

/// Runs `mrsim metrics`.
pub fn run(a: &MetricsArgs) -> Result<()> {
    let Response { dt, acc, disp, floor_acc } = read_response(&a.response)?;
    let (freqs, rule) = mode_frequencies(a)?;
    let floor_acc = match &a.floor {
        Some(p) => {
            let rec = floor::read(p, dt, None, 0.1)?;
            let n = acc[0].len().min(rec.len());
            Some(rec.acc.map(|v| v[..n].to_vec()))
        }
        None => floor_acc,
    };
    let n = floor_acc.as_ref().map_or(acc[0].len(), |f| f[0].len());
    let trim = |x: &[Vec<f64>; 3]| x.each_ref().map(|v| v[..n].to_vec());
    let m = compute(
        &trim(&acc),
        &trim(&disp),
        floor_acc.as_ref(),
        1.0 / dt,
        &freqs,
        &MetricOptions::default(),
    );
    say!("metrics of {} ({} s at {} s)", a.response.display(), n as f64 * dt, dt);
    metrics_table::print_centres(&freqs, &rule);
    metrics_table::print(&m);
    if let Some(path) = &a.json {
        let v = serde_json::json!({
            "response": a.response.display().to_string(),
            "mode_frequencies_hz": freqs,
            "band_centre_rule": rule,
        });
        let v = metrics_table::with_metrics(v, &m);
        super::write_json(path, &v)?;
    }
    if let Some(path) = &a.radar {
        super::ensure_svg(path)?;
        let labels = metrics_table::names();
        plot::radar(
            path,
            "performance metrics (table 5.1)",
            &labels,
            &[("response", m.display().to_vec())],
        )?;
    }
    Ok(())
}
