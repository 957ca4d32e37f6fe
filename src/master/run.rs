//! The co-simulation loop: at every communication step the master reads the plant's sensors, sets
//! each leg's inputs, reads its force (direct feedthrough), steps the legs, applies the forces to
//! the plant and steps it. Centralized Skyhook runs here and drives the legs in force-command mode.

use super::{DamperFmu, InProcessLeg, LegParameters, LegUnit};
use crate::config;
use crate::study::{Case, Control, central_gains, suspension};
use anyhow::{Context, Result};
use models::control::{
    CentralizedSkyhook, ControlMode, Skyhook, SlidingMode, gamma_matrix, sensors::CentralSignals,
};
use models::leg::{DamperLeg, LegConfig};
use models::metrics::{MetricOptions, Metrics, ModeFrequencies, compute};
use models::signals::FloorRecord;
use models::suspension::plant::RigidPlant;
use serde::Serialize;
use std::path::Path;

/// How the legs are run.
pub enum Legs<'a> {
    /// One instance per leg of this FMU.
    Fmu(&'a Path),
    /// The library in process (cross-check mode).
    InProcess,
}

/// A limit of 5.5.3 crossed during the run.
#[derive(Debug, Clone, Serialize)]
pub struct Event {
    /// Time of the first crossing [s].
    pub time_s: f64,
    /// What happened.
    pub kind: String,
    /// The leg or spring concerned.
    pub element: String,
}

/// The outcome of a run.
pub struct RunOutcome {
    /// Metrics of table 5.1 at the top corner.
    pub metrics: Metrics,
    /// Band centres.
    pub mode_frequencies: ModeFrequencies,
    /// Limits crossed.
    pub events: Vec<Event>,
}

/// The plant of `case`: its suspension with each damper's zero-field static force at q*, which
/// the springs' preload balances.
pub fn plant_for(case: &Case, sus: &models::suspension::Suspension) -> Result<RigidPlant> {
    let mut static_force = Vec::new();
    for d in &sus.dampers {
        let set = config::dataset(&d.dataset, None)?;
        let damper =
            models::damper::LumpedDamper::new(set.model_at(case.temperature_c)?, d.q_star_m);
        static_force.push(damper.rest_force(0.0));
    }
    Ok(RigidPlant::new(sus, static_force, false))
}

/// Runs `case` under `floor` for `steps` steps of `dt`, calling `progress` with the step index.
pub fn run(
    case: &Case,
    floor: &FloorRecord,
    dt: f64,
    steps: usize,
    legs: Legs,
    mut progress: impl FnMut(usize),
) -> Result<RunOutcome> {
    let sus = suspension(case)?;
    let modes = sus.modes().context("the mass matrix is singular")?;
    let freqs = ModeFrequencies::from_modes(&modes)
        .context("the configuration lacks a mode of table 5.1")?;
    let (mode_value, mode) = match case.control {
        Control::Off => (1, ControlMode::Off),
        Control::On => (2, ControlMode::PassiveOn),
        Control::Skyhook => (3, ControlMode::Skyhook(Skyhook::default())),
        Control::Smc => (4, ControlMode::SlidingMode(SlidingMode::default())),
        Control::CentralSkyhook => (5, ControlMode::ForceCommand),
    };
    let fmu = match legs {
        Legs::Fmu(path) => Some(DamperFmu::load(path)?),
        Legs::InProcess => None,
    };
    let mut units: Vec<Box<dyn LegUnit>> = Vec::new();
    for d in &sus.dampers {
        let set = config::dataset(&d.dataset, None)?;
        units.push(match &fmu {
            Some(f) => {
                let params = LegParameters {
                    reals: vec![
                        ("q_star_m".into(), d.q_star_m),
                        ("phi_max_a".into(), set.phi_max_a),
                        ("coil_lag_s".into(), set.coil_lag_s),
                        ("characterization_temperature_c".into(), case.characterization_c),
                    ],
                    control_mode: Some(mode_value),
                    dataset: Some(d.dataset.clone()),
                };
                Box::new(f.instantiate(&d.name, &params)?)
            }
            None => Box::new(InProcessLeg::new(DamperLeg::new(LegConfig {
                dataset: set.clone(),
                q_star_m: d.q_star_m,
                mode,
                phi_max_a: set.phi_max_a,
                coil_lag_s: set.coil_lag_s,
                characterization_temperature_c: case.characterization_c,
            })?)),
        });
    }
    let central = if case.control == Control::CentralSkyhook {
        let gamma = gamma_matrix(&sus.leg_geometry())?;
        Some(CentralizedSkyhook {
            gains: central_gains(&sus, &gamma, Skyhook::default().gain_n_s_per_m),
            gamma,
        })
    } else {
        None
    };
    let mut plant = plant_for(case, &sus)?;
    let corner = sus
        .accelerometer("top_corner")
        .context("the configuration has no `top_corner` accelerometer")?;
    let (mut acc, mut rel, mut flo) = (
        [vec![0.0; steps], vec![0.0; steps], vec![0.0; steps]],
        [vec![0.0; steps], vec![0.0; steps], vec![0.0; steps]],
        [vec![0.0; steps], vec![0.0; steps], vec![0.0; steps]],
    );
    let mut events: Vec<Event> = Vec::new();
    let mut forces = vec![0.0; units.len()];
    let stroke_half = 3.0 * 0.0254; // 5.2.1.1: ±3 in about mid-stroke
    let spring_limit = 5.68 * 0.0254; // 5.5.3: deflection no larger than the coil's outer diameter
    let cg = sus.cg();
    let seats: Vec<nalgebra::Vector3<f64>> =
        sus.springs.iter().map(|s| nalgebra::Vector3::from(s.body_point) - cg).collect();
    // 5.5.3: the CG must stay inside the horizontal perimeter of the springs' floor attachments.
    let (x_lim, y_lim) =
        seats.iter().fold((0.0f64, 0.0f64), |(x, y), p| (x.max(p.x.abs()), y.max(p.y.abs())));
    for k in 0..steps {
        let t = plant.time();
        let mut inputs: Vec<_> =
            (0..units.len()).map(|i| plant.leg_inputs(i, floor, case.temperature_c)).collect();
        if let Some(law) = &central {
            let s = CentralSignals {
                velocity: plant.velocity(),
                q_dot: inputs.iter().map(|u| u.stroke_velocity_mps).collect(),
            };
            let d = law.command_forces(&s)?;
            for (u, f) in inputs.iter_mut().zip(d.forces) {
                u.force_command_n = f;
            }
        }
        for (i, (unit, u)) in units.iter_mut().zip(&inputs).enumerate() {
            unit.set_inputs(u)?;
            forces[i] = unit.outputs()?.force_n;
            unit.step(t, dt)?;
            if (u.stroke_m - sus.dampers[i].q_star_m).abs() > stroke_half
                && !events.iter().any(|e| e.element == sus.dampers[i].name)
            {
                events.push(Event {
                    time_s: t,
                    kind: "end-stop contact: stroke beyond ±3 in from mid-stroke".into(),
                    element: sus.dampers[i].name.clone(),
                });
            }
        }
        plant.step(&forces, floor, dt);
        let (w, _, wa) = floor.at(plant.time());
        let wv = nalgebra::Vector3::from(w);
        for (j, (s, p)) in sus.springs.iter().zip(&seats).enumerate() {
            let axis = nalgebra::Vector3::from(s.axis).normalize();
            let deflection =
                s.preload_compression_m - (plant.point_displacement(p) - wv).dot(&axis);
            let name = format!("spring{}", j + 1);
            if deflection.abs() > spring_limit && !events.iter().any(|e| e.element == name) {
                events.push(Event { time_s: plant.time(), kind: format!("spring deflection {:.3} in beyond the coil's 5.68 in outer diameter (5.5.3)", deflection / 0.0254), element: name });
            }
        }
        let cg_rel = plant.point_displacement(&nalgebra::Vector3::zeros()) - wv;
        if (cg_rel.x.abs() > x_lim || cg_rel.y.abs() > y_lim)
            && !events.iter().any(|e| e.element == "cabinet")
        {
            events.push(Event {
                time_s: plant.time(),
                kind: "CG outside the perimeter of the spring attachments (5.5.3)".into(),
                element: "cabinet".into(),
            });
        }
        let a = plant.point_acceleration(&corner);
        let d = plant.point_displacement(&corner);
        for ax in 0..3 {
            acc[ax][k] = a[ax];
            rel[ax][k] = d[ax] - w[ax];
            flo[ax][k] = wa[ax];
        }
        anyhow::ensure!(
            a.iter().all(|v| v.is_finite()),
            "the co-simulation diverged at t = {} s",
            plant.time()
        );
        progress(k);
    }
    let metrics = compute(&acc, &rel, Some(&flo), 1.0 / dt, &freqs, &MetricOptions::default());
    Ok(RunOutcome { metrics, mode_frequencies: freqs, events })
}
