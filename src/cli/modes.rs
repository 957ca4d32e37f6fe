//! `mrsim modes`: modal analysis of a suspension configuration (6.2.1): damped natural
//! frequencies, mode shapes, controllability (6.2) and effectiveness factors (6.3–6.5).

use crate::config;
use anyhow::{Context, Result};
use clap::Args;
use models::suspension::{Mode, Suspension};
use serde::Serialize;
use std::path::{Path, PathBuf};

/// Options of `mrsim modes`.
#[derive(Debug, Args)]
#[command(
    after_help = "Examples:\n  mrsim modes --config pyramid\n  mrsim modes --source scene --rrd out/modes.rrd\n  mrsim modes --config urdf/vee.urdf --json vee_modes.json\n  mrsim modes --config trapezoid --mass 272 --cg-fraction 0.3333333\n\n\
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
    /// Where the modes come from: the reference model of chapter 4 (4.44) or the Rapier scene's
    /// own linearization (finite differences of its forces about the static equilibrium, leg
    /// masses and gravity stiffness included).
    #[arg(long, value_enum, default_value = "reference")]
    pub source: Source,
    /// Write the table as JSON.
    #[arg(long, value_name = "PATH")]
    pub json: Option<PathBuf>,
    /// Write every mode shape animated, one 3D view each, into this Rerun recording.
    #[arg(long, value_name = "PATH.rrd")]
    pub rrd: Option<PathBuf>,
}

/// Source of the modes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, clap::ValueEnum)]
#[serde(rename_all = "kebab-case")]
pub enum Source {
    /// The small-angle reference model.
    Reference,
    /// The Rapier scene's linearization.
    Scene,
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
    source: Source,
    modes: Vec<ModeRow>,
    effectiveness_mean: f64,
}

/// Loads the configuration and applies the payload variant of the options.
fn load_suspension(a: &ModesArgs) -> Result<Suspension> {
    let mut sus = config::suspension(&a.config, a.temperature)?;
    if let Some(payload) = a.payload.variant(&sus)? {
        sus = payload.apply(&sus);
    }
    Ok(sus)
}

/// Computes the modes from the chosen source: the reference model or the scene's linearization.
fn compute_modes(a: &ModesArgs, sus: &Suspension) -> Result<Vec<Mode>> {
    Ok(match a.source {
        Source::Reference => {
            sus.modes_with(a.gravity_stiffness).context("the mass matrix is singular")?
        }
        Source::Scene => {
            anyhow::ensure!(
                !a.gravity_stiffness,
                "--gravity-stiffness applies to the reference model; the scene always has gravity"
            );
            let rest = cosim::plant::rest_forces(sus);
            let scene = scene::Scene::new(sus, &rest, scene::SceneOptions::default())
                .with_context(|| format!("the Rapier scene of {}", a.config))?;
            let a =
                scene.linearize().state_matrix().context("the scene's mass matrix is singular")?;
            sus.modes_of(&a)
        }
    })
}

/// Collects the modes and the configuration's figures into the report.
fn build_report(a: &ModesArgs, sus: &Suspension, modes: &[Mode]) -> ModesReport {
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
    ModesReport {
        config: sus.name.clone(),
        payload_mass_kg: sus.payload.mass_kg,
        cg_height_m: sus.payload.cg_m[2],
        damper_temperature_c: a.temperature,
        gravity_stiffness: a.gravity_stiffness || a.source == Source::Scene,
        source: a.source,
        modes: rows,
        effectiveness_mean: mean,
    }
}

/// Prints the configuration line and the table of modes.
fn print_report(a: &ModesArgs, sus: &Suspension, report: &ModesReport) {
    say!(
        "{}: {} kg, CG {:.3} m above the cabinet bottom, {} springs, {} dampers at {} °C (zero current{})",
        report.config,
        report.payload_mass_kg,
        report.cg_height_m,
        sus.springs.len(),
        sus.dampers.len(),
        a.temperature,
        match a.source {
            Source::Scene => ", the Rapier scene's linearization",
            Source::Reference if a.gravity_stiffness => ", reference model with gravity stiffness",
            Source::Reference => ", reference model",
        }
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
}

/// Writes every mode shape animated into the Rerun recording at `path`.
fn write_recording(path: &Path, sus: &Suspension, report: &ModesReport) -> Result<()> {
    let layout = viewer::ModesLayout {
        name: sus.name.clone(),
        cabinet_size_m: sus.payload_size_m,
        cabinet_box_center_m: sus.payload_box_center_m,
        cg_m: sus.payload.cg_m.into(),
        legs: sus.dampers.iter().map(|d| (d.floor_point.into(), d.body_point.into())).collect(),
        springs: sus.springs.iter().map(|s| (s.free_end().into(), s.body_point.into())).collect(),
        // The largest corner motion drawn at a tenth of the cabinet's largest dimension.
        amplitude_m: 0.1 * sus.payload_size_m.iter().copied().fold(0.0, f64::max),
        frames_per_cycle: 48,
    };
    let shapes: Vec<viewer::ModeShape> = report
        .modes
        .iter()
        .map(|m| viewer::ModeShape {
            name: m.name.clone(),
            frequency_hz: m.frequency_hz,
            effectiveness: m.effectiveness,
            shape: m.shape,
        })
        .collect();
    let written = viewer::record_modes(path, &layout, &shapes)?;
    say!(
        "  recording: {} ({} modes animated; open with `rerun {}`)",
        written.display(),
        shapes.len(),
        written.display()
    );
    Ok(())
}

/// Runs `mrsim modes`.
pub fn run(a: &ModesArgs) -> Result<()> {
    let sus = load_suspension(a)?;
    let modes = compute_modes(a, &sus)?;
    let report = build_report(a, &sus, &modes);
    print_report(a, &sus, &report);
    if let Some(path) = &a.json {
        super::write_json(path, &report)?;
    }
    if let Some(path) = &a.rrd {
        write_recording(path, &sus, &report)?;
    }
    Ok(())
}
