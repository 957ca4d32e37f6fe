//! The co-simulation loop: at every communication step the master reads the plant's sensors, sets
//! each leg's inputs, reads its force (direct feedthrough), steps the legs, applies the forces to
//! the plant and steps it. Centralized Skyhook runs here and drives the legs in force-command mode.

use crate::configurations as config;
use crate::legs::{DamperFmu, InProcessLeg, LegParameters, LegUnit};
use crate::plant::{Engine, Plant, ReferencePlant, ScenePlant};
use crate::study::{Case, Control, CornerRecord, suspension};
use anyhow::{Context, Result};
use models::control::{CentralizedSkyhook, Skyhook, sensors::CentralSignals};
use models::leg::{DamperLeg, LegConfig};
use models::metrics::{Metrics, ModeFrequencies};
use models::signals::FloorRecord;
use models::suspension::Suspension;
use models::suspension::limits::Event;
use models::suspension::plant::RigidPlant;
use nalgebra::Vector3;
use std::path::Path;
use std::time::Instant;

/// How the legs are run.
#[derive(Debug, Clone, Copy)]
pub enum Legs<'a> {
    /// One instance per leg of this FMU.
    Fmu(&'a Path),
    /// The library in process (cross-check mode).
    InProcess,
}

/// Where a run's wall time went [s].
#[derive(Debug, Clone, Copy, Default, serde::Serialize)]
pub struct Timings {
    /// Stepping the plant (the Rapier scene or the reference ODE).
    pub plant_step_s: f64,
    /// The damper legs: setting inputs, reading outputs and stepping (FMU calls or in process).
    pub legs_s: f64,
    /// Reading the sensors, the centralized law, limit checks and the metric series.
    pub sensors_s: f64,
    /// Building and logging the recorded frames.
    pub recording_s: f64,
    /// The whole loop.
    pub total_s: f64,
}

/// The outcome of a run.
pub struct RunOutcome {
    /// Metrics of table 5.1 at the top corner.
    pub metrics: Metrics,
    /// Band centres.
    pub mode_frequencies: ModeFrequencies,
    /// Limits crossed.
    pub events: Vec<Event>,
    /// Where the wall time went.
    pub timings: Timings,
    /// The gain diagonal of centralized Skyhook (4.111) when the run used it: x, y, z [N s/m],
    /// φ, θ, ψ [N m s/rad].
    pub central_gains: Option<[f64; 6]>,
}

/// Each damper's zero-field static force at q* at `temperature_c`, which the springs' preload
/// balances.
pub fn rest_forces(sus: &Suspension, temperature_c: f64) -> Result<Vec<f64>> {
    sus.dampers
        .iter()
        .map(|d| {
            let set = config::dataset(&d.dataset)?;
            Ok(models::damper::LumpedDamper::new(set.model_at(temperature_c)?, d.q_star_m)
                .rest_force(0.0))
        })
        .collect()
}

/// The reference plant of `case` (for the benchmark's export of its matrices).
pub fn plant_for(case: &Case, sus: &Suspension) -> Result<RigidPlant> {
    Ok(RigidPlant::new(sus, rest_forces(sus, case.temperature_c)?, false))
}

/// The plant of `case` on `engine`.
pub fn make_plant(engine: Engine, case: &Case, sus: &Suspension) -> Result<Box<dyn Plant>> {
    let rest = rest_forces(sus, case.temperature_c)?;
    Ok(match engine {
        Engine::Scene => Box::new(ScenePlant::new(sus, &rest)?),
        Engine::Reference => Box::new(ReferencePlant::new(sus, rest)?),
    })
}

/// The recording layout of a suspension (colours saturate at the largest φ_max of its dampers
/// and at the payload's weight shared by the legs).
pub fn layout(sus: &Suspension) -> Result<viewer::RunLayout> {
    let mut phi_max: f64 = 0.0;
    for d in &sus.dampers {
        phi_max = phi_max.max(config::dataset(&d.dataset)?.phi_max_a);
    }
    let floor_z = sus.dampers.iter().map(|d| d.floor_point[2]).fold(f64::INFINITY, f64::min);
    let weight = sus.payload.mass_kg * scene::statics::G;
    Ok(viewer::RunLayout {
        name: sus.name.clone(),
        cabinet_size_m: sus.payload_size_m,
        cabinet_box_center_m: sus.payload_box_center_m,
        floor_z_m: if floor_z.is_finite() { floor_z } else { 0.0 },
        legs: sus.dampers.iter().map(|d| d.name.clone()).collect(),
        springs: sus.springs.len(),
        max_force_n: (weight / sus.dampers.len().max(1) as f64).max(1.0),
        max_current_a: phi_max,
        trail_scale: 10.0,
    })
}

/// How a run is made.
#[derive(Debug, Clone, Copy)]
pub struct RunOptions {
    /// The plant.
    pub engine: Engine,
    /// Hand a frame to the recorder every this many steps (0: never).
    pub record_every: usize,
}

/// [`run`] on `engine` without progress reports or recording (studies, comparisons, benchmarks).
pub fn run_unrecorded(
    case: &Case,
    floor: &FloorRecord,
    dt: f64,
    steps: usize,
    legs: Legs,
    engine: Engine,
) -> Result<RunOutcome> {
    run(case, floor, dt, steps, legs, RunOptions { engine, record_every: 0 }, |_| {}, |_| Ok(()))
}

/// Runs `case` under `floor` for `steps` steps of `dt` on `options.engine`, calling `progress`
/// with the step index and `on_frame` with every `options.record_every`-th state.
pub fn run(
    case: &Case,
    floor: &FloorRecord,
    dt: f64,
    steps: usize,
    legs: Legs,
    options: RunOptions,
    mut progress: impl FnMut(usize),
    mut on_frame: impl FnMut(&viewer::Frame) -> Result<()>,
) -> Result<RunOutcome> {
    anyhow::ensure!(
        case.force_scale == 1.0 && case.damper_override.is_none() && case.central_gains.is_none(),
        "the co-simulation runs the legs' own dampers and the sized centralized gains: force scaling, damper overrides and gain overrides are study options"
    );
    let sus = suspension(case)?;
    // Table 5.1's bands are centred on the modes of the plant's physics, which includes the
    // gravity (preload) stiffness on both engines.
    let modes = sus.modes_with(true).context("the mass matrix is singular")?;
    let freqs = ModeFrequencies::from_modes(&modes)
        .context("the configuration lacks a mode of table 5.1")?;
    let mode = case.control.leg_mode();
    let mode_value = fmu::variables::control_mode_value(&mode);
    let fmu = match legs {
        Legs::Fmu(path) => Some(DamperFmu::load(path)?),
        Legs::InProcess => None,
    };
    let mut units: Vec<Box<dyn LegUnit>> = Vec::new();
    for d in &sus.dampers {
        let set = config::dataset(&d.dataset)?;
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
        Some(CentralizedSkyhook::for_suspension(&sus, Skyhook::default().gain_n_s_per_m)?)
    } else {
        None
    };
    let mut plant = make_plant(options.engine, case, &sus)?;
    plant.start_on(floor);
    let corner = Vector3::from(
        sus.accelerometers
            .iter()
            .find(|(n, _)| n == "top_corner")
            .context("the configuration has no `top_corner` accelerometer")?
            .1,
    );
    let mut record = CornerRecord::new(steps);
    let mut forces = vec![0.0; units.len()];
    let mut currents = vec![0.0; units.len()];
    let frame = |plant: &dyn Plant, forces: &[f64], currents: &[f64], a: &Vector3<f64>| {
        let g = plant.geometry(floor);
        let q = g.cabinet.rotation.quaternion();
        viewer::Frame {
            time_s: plant.time(),
            cabinet_translation_m: g.cabinet.translation.vector.into(),
            cabinet_quaternion_xyzw: [q.i, q.j, q.k, q.w],
            floor_offset_m: g.floor_offset.into(),
            legs: g
                .legs
                .iter()
                .enumerate()
                .map(|(i, (d, p))| viewer::LegFrame {
                    pivot_m: (*d).into(),
                    pin_m: (*p).into(),
                    force_n: forces[i],
                    current_a: currents[i],
                    stroke_m: plant.leg_inputs(i, floor, case.temperature_c).stroke_m
                        - sus.dampers[i].q_star_m,
                })
                .collect(),
            springs: g
                .springs
                .iter()
                .map(|(a, c, f)| viewer::SpringFrame {
                    free_end_m: (*a).into(),
                    seat_m: (*c).into(),
                    force_n: *f,
                })
                .collect(),
            corner_m: g.cabinet.transform_point(&corner.into()).coords.into(),
            corner_accel_mps2: (*a).into(),
        }
    };
    let mut timings = Timings::default();
    let started = Instant::now();
    if options.record_every > 0 {
        on_frame(&frame(plant.as_ref(), &forces, &currents, &Vector3::zeros()))?;
    }
    timings.recording_s += started.elapsed().as_secs_f64();
    let mut inputs = Vec::with_capacity(units.len());
    for k in 0..steps {
        let mut clock = Instant::now();
        let mut lap = |into: &mut f64| {
            let now = Instant::now();
            *into += (now - clock).as_secs_f64();
            clock = now;
        };
        let t = plant.time();
        inputs.clear();
        inputs.extend((0..units.len()).map(|i| plant.leg_inputs(i, floor, case.temperature_c)));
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
        lap(&mut timings.sensors_s);
        for (i, (unit, u)) in units.iter_mut().zip(&inputs).enumerate() {
            unit.set_inputs(u)?;
            let out = unit.outputs()?;
            forces[i] = out.force_n;
            currents[i] = out.current_a;
            unit.step(t, dt)?;
        }
        lap(&mut timings.legs_s);
        plant.step(&forces, floor, dt)?;
        lap(&mut timings.plant_step_s);
        let (w, _, wa) = floor.at(plant.time());
        // The table 5.1 accelerometer is body-fixed (5.3): its axes turn with the cabinet.
        let a = plant.point_acceleration_in_cabinet(&corner);
        record.record(k, &a, &plant.point_displacement(&corner), &w, &wa);
        anyhow::ensure!(
            a.iter().all(|v| v.is_finite()),
            "the co-simulation diverged at t = {} s",
            plant.time()
        );
        lap(&mut timings.sensors_s);
        if options.record_every > 0 && (k + 1) % options.record_every == 0 {
            on_frame(&frame(plant.as_ref(), &forces, &currents, &a))?;
        }
        lap(&mut timings.recording_s);
        progress(k);
    }
    timings.total_s = started.elapsed().as_secs_f64();
    let metrics = record.metrics(dt, &freqs);
    Ok(RunOutcome {
        metrics,
        mode_frequencies: freqs,
        events: plant.events().to_vec(),
        timings,
        central_gains: central.as_ref().map(|law| law.gains),
    })
}
