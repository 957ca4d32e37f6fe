//! `mrsim modes`: modal analysis of a suspension configuration (6.2.1): damped natural
//! frequencies, mode shapes, controllability (6.2) and effectiveness factors (6.3–6.5).

use crate::config;
use anyhow::{Context, Result};
use clap::Args;
use serde::Serialize;
use std::path::PathBuf;

/// Options of `mrsim modes`.
#[derive(Debug, Args)]
#[command(
    after_help = "Examples:\n  mrsim modes --config pyramid\n  mrsim modes --config urdf/vee.urdf --json vee_modes.json\n  mrsim modes --config trapezoid --mass 272 --cg-fraction 0.3333333\n\n\
Shapes are [x, y, z, phi, theta, psi] at the CG in metres and radians, normalized so that the largest\n\
component is 1. JSON: {\"config\", \"modes\": [{\"name\", \"frequency_hz\", \"damping_ratio\", \"shape\",\n\
\"effectiveness\", \"controllable\", ...}], \"effectiveness_mean\"}."
)]
pub struct ModesArgs {
    /// Configuration: pyramid, vertical, trapezoid, vee, hexapod, or the path of a URDF file.
    #[arg(long, default_value = "pyramid", value_name = "NAME|PATH")]
    pub config: String,
    /// Damper temperature for the zero-field parameters [°C].
    #[arg(long, default_value_t = 25.0, value_name = "DEGC", allow_negative_numbers = true)]
    pub temperature: f64,
    #[command(flatten)]
    pub payload: config::PayloadArgs,
    /// Add the geometric (preload) stiffness the dissertation's linear model leaves out: the
    /// spring and damper forces that carry the weight lose lever arm as the cabinet rocks.
    #[arg(long)]
    pub gravity_stiffness: bool,
    /// Write the table as JSON.
    #[arg(long, value_name = "PATH")]
    pub json: Option<PathBuf>,
}

#[derive(Serialize)]
struct ModeRow {
    name: String,
    frequency_hz: f64,
    damping_ratio: f64,
    shape: [f64; 6],
    effectiveness: f64,
    controllable: bool,
    controllability_rank: usize,
    phase_spread_deg: f64,
}

#[derive(Serialize)]
struct ModesReport {
    config: String,
    payload_mass_kg: f64,
    cg_height_m: f64,
    damper_temperature_c: f64,
    gravity_stiffness: bool,
    modes: Vec<ModeRow>,
    effectiveness_mean: f64,
}

/// Runs `mrsim modes`.
pub fn run(a: &ModesArgs) -> Result<()> {
    let mut sus = config::suspension(&a.config, a.temperature)?;
    if let Some((mass, fraction, inertia)) = a.payload.variant(&sus)? {
        let height = sus.payload_size_m[2];
        sus = sus.with_payload(mass, fraction * height, inertia);
    }
    let modes = sus.modes_with(a.gravity_stiffness).context("the mass matrix is singular")?;
    let rows: Vec<ModeRow> = modes
        .iter()
        .map(|m| ModeRow {
            name: m.name.clone(),
            frequency_hz: m.frequency_hz,
            damping_ratio: m.damping_ratio,
            shape: m.shape,
            effectiveness: m.effectiveness,
            controllable: m.controllable,
            controllability_rank: m.controllability_rank,
            phase_spread_deg: m.phase_spread_deg,
        })
        .collect();
    let mean = rows.iter().map(|r| r.effectiveness).sum::<f64>() / rows.len().max(1) as f64;
    let report = ModesReport {
        config: sus.name.clone(),
        payload_mass_kg: sus.payload.mass_kg,
        cg_height_m: sus.payload.cg_m[2],
        damper_temperature_c: a.temperature,
        gravity_stiffness: a.gravity_stiffness,
        modes: rows,
        effectiveness_mean: mean,
    };
    say!(
        "{}: {} kg, CG {:.3} m above the cabinet bottom, {} springs, {} dampers at {} °C (zero current{})",
        report.config,
        report.payload_mass_kg,
        report.cg_height_m,
        sus.springs.len(),
        sus.dampers.len(),
        a.temperature,
        if a.gravity_stiffness { ", with gravity stiffness" } else { "" }
    );
    say!(
        "  {:<22} {:>8} {:>7} {:>6} {:>12}   shape [x y z phi theta psi]",
        "mode",
        "f [Hz]",
        "zeta",
        "eps",
        "controllable"
    );
    for r in &report.modes {
        let shape: Vec<String> = r.shape.iter().map(|v| format!("{v:6.3}")).collect();
        say!(
            "  {:<22} {:>8.3} {:>7.3} {:>6.2} {:>12}   [{}]",
            r.name,
            r.frequency_hz,
            r.damping_ratio,
            r.effectiveness,
            if r.controllable { "yes" } else { "no" },
            shape.join(" ")
        );
    }
    say!("  mean effectiveness (6.5): {:.2}", report.effectiveness_mean);
    if let Some(path) = &a.json {
        std::fs::write(path, serde_json::to_string_pretty(&report)? + "\n")
            .with_context(|| format!("cannot write {}", path.display()))?;
    }
    Ok(())
}
