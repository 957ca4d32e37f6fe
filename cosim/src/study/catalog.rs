//! The four 6-DOF studies of chapter 6 as lists of cases: the damper configurations (tables
//! 6.1–6.2), decentralized against centralized control (fig. 6.8), the payload and temperature
//! perturbations (tables 6.4–6.6) and the passive baseline (table 6.3).

use super::{Case, CaseResult, Control, Settings, floor, linear_damper, run_case};
use crate::configurations as config;
use crate::error::{CoSimError, Result};
use rayon::prelude::*;
use serde_json::{Value, json};

/// One of the studies of chapter 6.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StudyKind {
    /// The five damper configurations under Skyhook (tables 6.1–6.2, fig. 6.6).
    Configurations,
    /// Decentralized against centralized Skyhook on the Trapezoid (fig. 6.8).
    Control,
    /// Mass, CG and temperature perturbations of the Trapezoid, Off against Skyhook
    /// (tables 6.4–6.6).
    Perturbations,
    /// The passive Klembczyk–Mosher suspension against the Trapezoid (table 6.3).
    Baseline,
}

/// The five configurations of 6.2, in the order of table 6.1.
pub const CONFIGURATIONS: [&str; 5] = ["pyramid", "vertical", "trapezoid", "vee", "hexapod"];

impl StudyKind {
    /// Its name in `mrsim study <name>` and in its JSON.
    pub fn name(self) -> &'static str {
        match self {
            StudyKind::Configurations => "configurations",
            StudyKind::Control => "control",
            StudyKind::Perturbations => "perturbations",
            StudyKind::Baseline => "baseline",
        }
    }

    /// Whether the study compares systems whose modes move, so that its tables show m̂1–m̂7 in
    /// place of m1–m7 (6.4).
    pub fn compares_shifted_modes(self) -> bool {
        self == StudyKind::Perturbations
    }

    /// The study's cases, in the order of its table.
    pub fn cases(self) -> Result<Vec<Case>> {
        Ok(match self {
            StudyKind::Configurations => configuration_cases(),
            StudyKind::Control => vec![
                Case::new("decentralized Skyhook", "trapezoid", Control::Skyhook),
                Case::new("centralized Skyhook", "trapezoid", Control::CentralSkyhook),
            ],
            StudyKind::Perturbations => perturbation_cases()?,
            StudyKind::Baseline => baseline_cases()?,
        })
    }

    /// Runs every case under `settings` on the reference model, in parallel; an error names the
    /// case.
    pub fn run(self, settings: &Settings) -> Result<Vec<CaseResult>> {
        settings.check()?;
        let floor = floor(settings);
        self.cases()?
            .par_iter()
            .map(|c| {
                run_case(c, settings, &floor)
                    .map_err(|e| CoSimError::Configuration(format!("{}: {e}", c.label)))
            })
            .collect()
    }
}

impl Settings {
    /// The shortest simulated time that holds enough cycles of the 0.4 Hz bands [s].
    pub const MIN_DURATION_S: f64 = 5.0;
    /// The longest step the reference model's integration is checked at [s].
    pub const MAX_STEP_S: f64 = 5e-3;

    /// Checks the duration and step against the study's bounds and the floor's sample bound.
    pub fn check(&self) -> Result<()> {
        let (d, h) = (self.duration_s, self.dt);
        if !(d.is_finite() && d >= Self::MIN_DURATION_S) {
            return Err(CoSimError::Options(format!(
                "the duration must be at least {} s, got {d} s",
                Self::MIN_DURATION_S
            )));
        }
        if !(h > 0.0 && h <= Self::MAX_STEP_S) {
            return Err(CoSimError::Options(format!(
                "the step must be positive and at most {} s, got {h} s",
                Self::MAX_STEP_S
            )));
        }
        models::signals::grid_samples(d + 1.0, h)
            .map(|_| ())
            .map_err(|e| CoSimError::Options(e.to_string()))
    }
}

/// The five configurations under Skyhook; the Hexapod's forces scaled by 4/6 against the
/// four-damper layouts (6.2.3).
fn configuration_cases() -> Vec<Case> {
    CONFIGURATIONS
        .iter()
        .map(|c| {
            let mut case = Case::new(*c, c, Control::Skyhook);
            if *c == "hexapod" {
                case.force_scale = 4.0 / 6.0;
            }
            case
        })
        .collect()
}

/// Off and Skyhook on the Trapezoid with the payload variants of table 6.4 and the damper at
/// 0 and 100 °C (tables 6.5–6.6).
fn perturbation_cases() -> Result<Vec<Case>> {
    let mut v = Vec::new();
    for control in [Control::Off, Control::Skyhook] {
        let name = if control == Control::Off { "Control Off" } else { "Skyhook" };
        for (label, mass, frac) in [
            ("1200 lb, CG 1/3", 544.0, 1.0 / 3.0),
            ("600 lb, CG 1/3", 272.0, 1.0 / 3.0),
            ("1200 lb, CG 1/2", 544.0, 0.5),
        ] {
            let mut c = Case::new(format!("{name}, {label}"), "trapezoid", control);
            c.payload = Some(crate::payload::Payload::dissertation(mass, frac)?);
            v.push(c);
        }
        for t in [0.0, 100.0] {
            let mut c = Case::new(format!("{name}, {t} °C"), "trapezoid", control);
            c.temperature_c = t;
            v.push(c);
        }
    }
    Ok(v)
}

/// Klembczyk–Mosher (6.2.3, [47]): vertical 3.5 Hz and ζ = 0.22 adapted to this cabinet, built
/// on the Trapezoid geometry with linear viscous dampers and stiffer springs; beside it the
/// Trapezoid under Off, Skyhook and SMC.
fn baseline_cases() -> Result<Vec<Case>> {
    let base = config::suspension("trapezoid", 25.0)?;
    let m = base.payload.mass_kg;
    let k_springs: f64 = base
        .springs
        .iter()
        .map(|s| {
            s.axial_n_per_m * s.axis[2].powi(2) + s.lateral_n_per_m * (1.0 - s.axis[2].powi(2))
        })
        .sum();
    let wn = 2.0 * std::f64::consts::PI * 3.5;
    let scale = m * wn * wn / k_springs;
    let uz2: f64 = base.dampers.iter().map(|d| d.axis().z.powi(2)).sum();
    let c = 2.0 * 0.22 * (m * wn * wn * m).sqrt() / uz2;
    let mut k = Case::new("Klembczyk, Control Off", "trapezoid", Control::Off);
    k.spring_scale = scale;
    k.damper_override = Some(linear_damper(0.0, c)?);
    Ok(vec![
        k,
        Case::new("Trapezoid, Control Off", "trapezoid", Control::Off),
        Case::new("Trapezoid, Skyhook", "trapezoid", Control::Skyhook),
        Case::new("Trapezoid, SMC", "trapezoid", Control::Smc),
    ])
}

/// The centralized Skyhook gain diagonal (4.111) as JSON, each key naming its unit.
pub fn central_gains_json(g: &[f64; 6]) -> Value {
    json!({
        "x_n_s_per_m": g[0],
        "y_n_s_per_m": g[1],
        "z_n_s_per_m": g[2],
        "phi_n_m_s_per_rad": g[3],
        "theta_n_m_s_per_rad": g[4],
        "psi_n_m_s_per_rad": g[5],
    })
}

impl CaseResult {
    /// The case as `mrsim study --json` writes it: label, band centres, mean effectiveness,
    /// centralized gains and the metric objects of [`models::metrics::table::with_metrics`].
    pub fn to_json(&self) -> Value {
        let case = json!({
            "label": self.label,
            "mode_frequencies_hz": self.mode_frequencies_hz,
            "effectiveness_mean": self.effectiveness_mean,
            "central_gains": self.central_gains.as_ref().map(central_gains_json),
        });
        models::metrics::table::with_metrics(case, &self.metrics)
    }
}
