//! `mrsim metrics`: the performance metrics of table 5.1 (and m̂ of 6.4) from a recorded response
//! at the cabinet top corner, with bands centred on a configuration's modal frequencies.

use crate::{config, floor, metrics_table};
use anyhow::{Context, Result, bail, ensure};
use clap::Args;
use models::metrics::{MetricOptions, ModeFrequencies, compute};
use std::path::{Path, PathBuf};
use viewer::plot;

/// Options of `mrsim metrics`.
#[derive(Debug, Args)]
#[command(
    after_help = "Example:\n  mrsim metrics --response corner.csv --floor floor.csv --config pyramid --json m.json --radar m.svg\n\n\
The response CSV has time_s, acc_x_mps2, acc_y_mps2, acc_z_mps2 (top-corner absolute acceleration) and\n\
optionally rel_disp_x_m, rel_disp_y_m, rel_disp_z_m (top corner relative to the floor) for m10."
)]
pub struct MetricsArgs {
    /// The top-corner response (CSV).
    #[arg(long, value_name = "PATH")]
    pub response: PathBuf,
    /// The floor input (CSV as written by `mrsim disturbance`), for m̂1–m̂7.
    #[arg(long, value_name = "PATH")]
    pub floor: Option<PathBuf>,
    /// Configuration whose reference-model modes centre the bands (name or URDF path).
    #[arg(long, default_value = "pyramid", value_name = "NAME|PATH")]
    pub config: String,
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

/// Reads the response CSV: (dt, acceleration, relative displacement).
fn read_response(path: &Path) -> Result<(f64, Axes, Axes)> {
    let file = path.display();
    let mut r = csv::Reader::from_path(path).with_context(|| format!("cannot read {file}"))?;
    let header: Vec<String> = r.headers()?.iter().map(|h| h.trim().to_string()).collect();
    let find = |n: &str| header.iter().position(|h| h == n);
    let need = ["time_s", "acc_x_mps2", "acc_y_mps2", "acc_z_mps2"];
    let idx: Vec<usize> = need
        .iter()
        .map(|n| {
            find(n).with_context(|| {
                format!("{file}: missing column `{n}` (columns: {})", header.join(", "))
            })
        })
        .collect::<Result<_>>()?;
    let rel: Option<Vec<usize>> =
        ["rel_disp_x_m", "rel_disp_y_m", "rel_disp_z_m"].iter().map(|n| find(n)).collect();
    let (mut t, mut acc, mut disp) =
        (Vec::new(), [vec![], vec![], vec![]], [vec![], vec![], vec![]]);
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
        t.push(num(idx[0])?);
        for a in 0..3 {
            acc[a].push(num(idx[1 + a])?);
            disp[a].push(rel.as_ref().map_or(Ok(0.0), |r| num(r[a]))?);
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
    Ok((dt, acc, disp))
}

/// The band centres: given, or from the reference model's modes.
pub fn mode_frequencies(given: Option<&[f64]>, config_spec: &str) -> Result<ModeFrequencies> {
    if let Some(f) = given {
        ensure!(
            f.len() == 6,
            "--mode-frequencies takes six frequencies (1st rocking x, 1st rocking y, 2nd rocking \
             x, 2nd rocking y, vertical, yaw), got {}",
            f.len()
        );
        ensure!(f.iter().all(|v| v.is_finite() && *v > 0.0), "--mode-frequencies must be positive");
        return Ok(ModeFrequencies {
            rocking1_x: f[0],
            rocking1_y: f[1],
            rocking2_x: f[2],
            rocking2_y: f[3],
            vertical: f[4],
            yaw: f[5],
        });
    }
    let sus = config::suspension(config_spec, 25.0)?;
    let modes = sus.modes().context("the mass matrix is singular")?;
    match ModeFrequencies::from_modes(&modes) {
        Some(f) => Ok(f),
        None => bail!(
            "configuration `{config_spec}` does not have the six modes of table 5.1; give --mode-frequencies"
        ),
    }
}

/// Runs `mrsim metrics`.
pub fn run(a: &MetricsArgs) -> Result<()> {
    let (dt, acc, disp) = read_response(&a.response)?;
    let freqs = mode_frequencies(a.mode_frequencies.as_deref(), &a.config)?;
    let floor_acc = match &a.floor {
        Some(p) => {
            let rec = floor::read(p, dt, None, 0.1)?;
            let n = acc[0].len().min(rec.len());
            Some(rec.acc.map(|v| v[..n].to_vec()))
        }
        None => None,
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
    say!(
        "metrics of {} ({} s at {} s), bands at {:?} Hz",
        a.response.display(),
        n as f64 * dt,
        dt,
        [
            freqs.rocking1_x,
            freqs.rocking1_y,
            freqs.rocking2_x,
            freqs.rocking2_y,
            freqs.vertical,
            freqs.yaw
        ]
    );
    metrics_table::print(&m);
    if let Some(path) = &a.json {
        let v = serde_json::json!({
            "response": a.response.display().to_string(),
            "mode_frequencies_hz": freqs,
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
