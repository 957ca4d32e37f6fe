//! The cost-scaling part of `xtask bench`: wall time per simulated second against the number of
//! legs, on the Rapier scene and on the reference plant, for the Pyramid (4), the Hexapod (6)
//! and synthetic layouts of 8, 12 and 16 legs (`benches/synthetic_legs.py`).

use anyhow::{Context, Result, ensure};
use cosim::plant::Engine;
use cosim::run::Legs;
use cosim::study::Control;
use cosim::{CoSim, Scenario};
use models::signals::{DisturbanceKind, synthesize};
use serde::Serialize;
use std::path::Path;
use std::process::Command;
use std::time::Instant;
use viewer::plot::{self, Series};

/// Simulated time of each timed run [s].
const SECONDS: f64 = 10.0;
/// The leg counts of the synthetic layouts.
const SYNTHETIC: [usize; 3] = [8, 12, 16];

/// One configuration's cost.
#[derive(Debug, Clone, Serialize)]
pub struct ScalingRow {
    /// The configuration.
    pub config: String,
    /// Its number of damper legs.
    pub legs: usize,
    /// Wall time per simulated second on the Rapier scene, legs in process [s/s].
    pub scene_s_per_s: f64,
    /// The same on the reference plant [s/s].
    pub reference_s_per_s: f64,
}

/// The scaling table and the fitted exponents (cost ∝ legs^exponent).
#[derive(Debug, Clone, Serialize)]
pub struct Scaling {
    /// One row per configuration, by leg count.
    pub rows: Vec<ScalingRow>,
    /// Least-squares slope of ln(scene cost) against ln(legs).
    pub scene_exponent: f64,
    /// The same on the reference plant.
    pub reference_exponent: f64,
}

/// Writes the synthetic N-leg URDF into `dir` with `python`.
fn synthetic_urdf(python: &Path, dir: &Path, legs: usize) -> Result<String> {
    let path = dir.join(format!("synthetic{legs}.urdf"));
    let out = Command::new(python)
        .arg("benches/synthetic_legs.py")
        .arg(legs.to_string())
        .arg(&path)
        .output()
        .with_context(|| format!("cannot start {}", python.display()))?;
    ensure!(
        out.status.success(),
        "benches/synthetic_legs.py failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    Ok(path.display().to_string())
}

/// Wall seconds per simulated second of `config` under Skyhook on `engine`, legs in process.
fn cost(config: &str, engine: Engine) -> Result<(usize, f64)> {
    let floor = synthesize(&DisturbanceKind::ColoredDelivered.spectrum(), SECONDS, 1e-3, 1);
    let scenario = Scenario::new(config, Control::Skyhook)?;
    let sim =
        CoSim::builder(&scenario).legs(Legs::InProcess).engine(engine).floor(&floor).build()?;
    let start = Instant::now();
    sim.run(&mut ())?;
    Ok((scenario.suspension.dampers.len(), start.elapsed().as_secs_f64() / SECONDS))
}

/// The slope of ln y against ln x by least squares.
fn exponent(points: &[(f64, f64)]) -> f64 {
    let logs: Vec<(f64, f64)> = points.iter().map(|(x, y)| (x.ln(), y.ln())).collect();
    let n = logs.len() as f64;
    let (mx, my) =
        (logs.iter().map(|p| p.0).sum::<f64>() / n, logs.iter().map(|p| p.1).sum::<f64>() / n);
    let sxy: f64 = logs.iter().map(|(x, y)| (x - mx) * (y - my)).sum();
    let sxx: f64 = logs.iter().map(|(x, _)| (x - mx) * (x - mx)).sum();
    sxy / sxx
}

/// Times every configuration on both plants; synthetic URDFs go to `dir`.
pub fn measure(python: &Path, dir: &Path) -> Result<Scaling> {
    let mut configs = vec!["pyramid".to_string(), "hexapod".to_string()];
    for legs in SYNTHETIC {
        configs.push(synthetic_urdf(python, dir, legs)?);
    }
    let mut rows = Vec::new();
    for config in configs {
        let (legs, scene_s_per_s) = cost(&config, Engine::Scene)?;
        let (_, reference_s_per_s) = cost(&config, Engine::Reference)?;
        let name =
            Path::new(&config).file_stem().map_or(config.clone(), |s| s.to_string_lossy().into());
        rows.push(ScalingRow { config: name, legs, scene_s_per_s, reference_s_per_s });
    }
    let points = |f: fn(&ScalingRow) -> f64| -> Vec<(f64, f64)> {
        rows.iter().map(|r| (r.legs as f64, f(r))).collect()
    };
    let scene_exponent = exponent(&points(|r| r.scene_s_per_s));
    let reference_exponent = exponent(&points(|r| r.reference_s_per_s));
    Ok(Scaling { rows, scene_exponent, reference_exponent })
}

/// Draws the table as a log–log plot (SVG) at `path`.
pub fn plot(scaling: &Scaling, path: &Path) -> Result<()> {
    let series = |r: fn(&ScalingRow) -> f64| {
        scaling.rows.iter().map(|row| (row.legs as f64, r(row))).collect()
    };
    let scene = format!("Rapier scene (exponent {:.2})", scaling.scene_exponent);
    let reference = format!("reference plant (exponent {:.2})", scaling.reference_exponent);
    Ok(plot::log_log(
        path,
        "Cost of a simulated second against the number of legs (Skyhook, legs in process, 1 ms)",
        "damper legs",
        "wall time per simulated second [s]",
        &[
            Series { label: &scene, points: series(|r| r.scene_s_per_s) },
            Series { label: &reference, points: series(|r| r.reference_s_per_s) },
        ],
    )?)
}
