//! The co-simulation loop: at every communication step the master reads the plant's sensors, sets
//! each leg's inputs, reads its force (direct feedthrough), steps the legs, applies the forces to
//! the plant and steps it. Centralized Skyhook runs here and drives the legs in force-command mode.

use crate::control::Control;
use crate::error::{CoSimError, Result};
use crate::legs::{DamperFmu, InProcessLeg, LegUnit};
use crate::observers::{Limits, Observer};
use crate::plant::{Engine, Plant, make_plant};
use crate::record::{CornerRecord, band_centres, top_corner};
use crate::scenario::Scenario;
use models::control::{CentralizedSkyhook, Skyhook, sensors::CentralSignals};
use models::leg::{DamperLeg, LegConfig, LegInputs};
use models::metrics::{Metrics, ModeFrequencies};
use models::signals::FloorRecord;
use models::suspension::Suspension;
use models::suspension::limits::Event;
use nalgebra::Vector3;
use std::path::Path;
use std::time::Instant;

/// How the legs are run.
#[derive(Clone, Copy)]
pub enum Legs<'a> {
    /// One instance per leg of this FMU.
    Fmu(&'a Path),
    /// One instance per leg of this FMU, already loaded (a sweep loads it once per worker).
    Loaded(&'a DamperFmu),
    /// The library in process (cross-check mode).
    InProcess,
}

impl std::fmt::Debug for Legs<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Legs::Fmu(path) => f.debug_tuple("Fmu").field(path).finish(),
            Legs::Loaded(_) => f.write_str("Loaded"),
            Legs::InProcess => f.write_str("InProcess"),
        }
    }
}

/// Where a run's wall time went [s].
#[derive(Debug, Clone, Copy, Default, serde::Serialize)]
pub struct Timings {
    /// Stepping the plant (the Rapier scene or the reference ODE).
    pub plant_step_s: f64,
    /// The damper legs: setting inputs, reading outputs and stepping (FMU calls or in process).
    pub legs_s: f64,
    /// Reading the sensors, the centralized law and the metric series.
    pub sensors_s: f64,
    /// The observer's share after each step: limit checks, events, building and logging frames,
    /// progress.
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
    /// The top corner's and the floor's series the metrics were computed from (one sample per
    /// step), e.g. for their spectra ([`CornerRecord::spectra`]).
    pub record: CornerRecord,
}

/// What the one step loop ([`drive`]) advances: the plant coupled to its legs, or the
/// chapter 6 reference simulation.
pub(crate) trait Stepper {
    /// Advances one communication step.
    fn advance(&mut self) -> Result<()>;
    /// Time reached [s].
    fn time(&self) -> f64;
    /// The top corner's absolute acceleration as its accelerometer reads it [m/s²] and its
    /// displacement from equilibrium [m].
    fn corner(&self) -> (Vector3<f64>, Vector3<f64>);
}

/// The one step loop under every co-simulation and study: [`record_step`] after step, then the
/// step goes to `after` (frames, progress) with the corner's acceleration. Its own wall time goes
/// to `timings`.
pub(crate) fn drive<S: Stepper>(
    system: &mut S,
    floor: &FloorRecord,
    steps: usize,
    what: &dyn Fn() -> String,
    timings: &mut Timings,
    mut after: impl FnMut(usize, &S, &Vector3<f64>) -> Result<()>,
) -> Result<CornerRecord> {
    let mut record = CornerRecord::new(steps);
    for k in 0..steps {
        let a = record_step(system, floor, k, &mut record, what, timings)?;
        let clock = Instant::now();
        after(k, system, &a)?;
        timings.recording_s += clock.elapsed().as_secs_f64();
    }
    Ok(record)
}

/// One step of every loop: advance, record the top corner for table 5.1 against the floor as
/// step `k`, stop on divergence (`what` names the simulation); returns the corner's
/// acceleration [m/s²].
fn record_step<S: Stepper>(
    system: &mut S,
    floor: &FloorRecord,
    k: usize,
    record: &mut CornerRecord,
    what: &dyn Fn() -> String,
    timings: &mut Timings,
) -> Result<Vector3<f64>> {
    system.advance()?;
    let clock = Instant::now();
    let t = system.time();
    let (w, _, wa) = floor.at(t);
    let (a, d) = system.corner();
    record.record(k, &a, &d, &w, &wa);
    if !a.iter().all(|v| v.is_finite()) {
        return Err(CoSimError::Diverged { what: what(), time_s: t });
    }
    timings.sensors_s += clock.elapsed().as_secs_f64();
    Ok(a)
}

/// The leg units of `sus` under `scenario`'s control law: FMU instances of `fmu`, or the library in
/// process.
fn leg_units(scenario: &Scenario, fmu: Option<&DamperFmu>) -> Result<Vec<Box<dyn LegUnit>>> {
    let sus = &scenario.suspension;
    let mode = scenario.control.leg_mode();
    let mode_value = models::control::mode_value::control_mode_value(&mode);
    let mut units: Vec<Box<dyn LegUnit>> = Vec::new();
    for (i, d) in sus.dampers.iter().enumerate() {
        let set = &d.dataset;

        units.push(match fmu {
            Some(_) if !d.scatter.is_nominal() => {
                return Err(CoSimError::Options(format!(
                    "{}: a scattered damper runs only in process (the leg FMU has no scatter parameters)",
                    d.name
                )));
            }
            Some(f) => f.leg_unit(d, mode_value, scenario.characterization_c, &scenario.sensing, i)?,
            None => Box::new(InProcessLeg::new(DamperLeg::new(LegConfig {
                dataset: set.clone(),
                q_star_m: d.q_star_m,
                mode,
                phi_max_a: set.phi_max_a,
                coil_lag_s: set.coil_lag_s,
                characterization_temperature_c: scenario.characterization_c,
                scatter: d.scatter,
                sensing: scenario.sensing.for_leg(set.stroke_m, i),
            })?)),
        });
    }
    Ok(units)
}

/// A plant coupled to its legs, as the master steps them (and the centralized law between them,
/// which drives the legs in force-command mode).
struct Coupled<'a> {
    plant: Box<dyn Plant>,
    units: Vec<Box<dyn LegUnit>>,
    central: Option<CentralizedSkyhook>,
    floor: &'a FloorRecord,
    sus: &'a Suspension,
    temperature_c: f64,
    dt: f64,
    /// The top-corner accelerometer in the cabinet frame.
    corner: Vector3<f64>,
    inputs: Vec<LegInputs>,
    forces: Vec<f64>,
    currents: Vec<f64>,
    timings: Timings,
}

impl Stepper for Coupled<'_> {
    /// Reads the sensors, sets each leg's inputs, reads its force (direct feedthrough), steps
    /// the legs, applies the forces to the plant and steps it.
    fn advance(&mut self) -> Result<()> {
        let mut clock = Instant::now();
        let mut lap = |into: &mut f64| {
            let now = Instant::now();
            *into += (now - clock).as_secs_f64();
            clock = now;
        };
        let t = self.plant.time();
        let (plant, floor, temperature_c) = (&self.plant, self.floor, self.temperature_c);
        plant.all_leg_inputs(self.units.len(), floor, temperature_c, &mut self.inputs);
        if let Some(law) = &self.central {
            let s = CentralSignals {
                velocity: self.plant.velocity(),
                q_dot: self.inputs.iter().map(|u| u.stroke_velocity_mps).collect(),
            };
            let d = law.command_forces(&s)?;
            for (u, f) in self.inputs.iter_mut().zip(d.forces) {
                u.force_command_n = f;
            }
        }
        lap(&mut self.timings.sensors_s);
        for (i, (unit, u)) in self.units.iter_mut().zip(&self.inputs).enumerate() {
            unit.set_inputs(u).map_err(|e| match u.first_non_finite() {
                // Where the bad value came from: the plant's signals, which only a diverged
                // plant (on a floor too violent for it) makes non-finite.
                Some(name) => CoSimError::Fmu(format!(
                    "at t = {t} s the plant's `{name}` for leg {} is not finite (the plant diverged on its floor): {e}",
                    i + 1
                )),
                None => e,
            })?;
            let out = unit.outputs()?;
            self.forces[i] = out.force_n;
            self.currents[i] = out.current_a;
            unit.step(t, self.dt)?;
        }
        lap(&mut self.timings.legs_s);
        self.plant.step(&self.forces, self.floor, self.dt)?;
        lap(&mut self.timings.plant_step_s);
        Ok(())
    }

    fn time(&self) -> f64 {
        self.plant.time()
    }

    fn corner(&self) -> (Vector3<f64>, Vector3<f64>) {
        // The table 5.1 accelerometer is body-fixed (5.3): its axes turn with the cabinet.
        (
            self.plant.point_acceleration_in_cabinet(&self.corner),
            self.plant.point_displacement(&self.corner),
        )
    }
}

impl Coupled<'_> {
    /// The recorded state: bodies, leg forces and currents, and the corner acceleration `a`.
    fn frame(&self, a: &Vector3<f64>) -> models::frame::Frame {
        let (plant, floor) = (self.plant.as_ref(), self.floor);
        let g = plant.geometry(floor);
        let q = g.cabinet.rotation.quaternion();
        let legs = g.legs.iter().enumerate().map(|(i, (d, p))| models::frame::LegFrame {
            pivot_m: (*d).into(),
            pin_m: (*p).into(),
            force_n: self.forces[i],
            current_a: self.currents[i],
            stroke_m: plant.leg_inputs(i, floor, self.temperature_c).stroke_m
                - self.sus.dampers[i].q_star_m,
        });
        let springs = g.springs.iter().map(|(a, c, f)| models::frame::SpringFrame {
            free_end_m: (*a).into(),
            seat_m: (*c).into(),
            force_n: *f,
        });
        models::frame::Frame {
            time_s: plant.time(),
            cabinet_translation_m: g.cabinet.translation.vector.into(),
            cabinet_quaternion_xyzw: [q.i, q.j, q.k, q.w],
            floor_offset_m: g.floor_offset.into(),
            legs: legs.collect(),
            springs: springs.collect(),
            corner_m: g.cabinet.transform_point(&self.corner.into()).coords.into(),
            corner_accel_mps2: (*a).into(),
        }
    }
}

/// The plant of `scenario` on `plant` (engine, scene options) coupled to its legs, started on
/// `floor`.
fn couple<'a>(
    scenario: &'a Scenario,
    floor: &'a FloorRecord,
    dt: f64,
    legs: Legs,
    plant: (Engine, scene::SceneOptions),
) -> Result<Coupled<'a>> {
    let loaded;
    let fmu = match legs {
        Legs::Fmu(path) => {
            loaded = DamperFmu::load(path)?;
            Some(&loaded)
        }
        Legs::Loaded(fmu) => Some(fmu),
        Legs::InProcess => None,
    };
    let sus = &scenario.suspension;
    let units = leg_units(scenario, fmu)?;
    let central = if scenario.control == Control::CentralSkyhook {
        // The law is sized on the dampers its designer knows: the data sets' nominal ones.
        let nominal = if sus.dampers.iter().all(|d| d.scatter.is_nominal()) {
            sus.clone()
        } else {
            sus.nominal_at(scenario.temperature_c)?
        };
        Some(CentralizedSkyhook::for_suspension(&nominal, Skyhook::default().gain_n_s_per_m)?)
    } else {
        None
    };
    let mut plant = make_plant(plant.0, scenario, plant.1)?;
    plant.start_on(floor);
    let corner = top_corner(sus)?;
    let n = units.len();
    Ok(Coupled {
        plant,
        units,
        central,
        floor,
        sus,
        temperature_c: scenario.temperature_c,
        dt,
        corner,
        inputs: Vec::with_capacity(n),
        forces: vec![0.0; n],
        currents: vec![0.0; n],
        timings: Timings::default(),
    })
}

/// What one [`Running::step`] did: the time reached, the top corner's acceleration and the limits
/// crossed for the first time in it.
#[derive(Debug, Clone)]
pub struct StepReport {
    /// Time reached [s].
    pub time_s: f64,
    /// The top-corner accelerometer's reading, in the cabinet's axes [m/s²] (5.3).
    pub corner_acceleration_in_cabinet_mps2: [f64; 3],
    /// The limits crossed in this step (5.5.3).
    pub events: Vec<Event>,
}

/// A co-simulation being stepped by its caller ([`crate::CoSim::start`]): one
/// [`Running::step`] per communication step, the state at any time ([`Running::frame`]), and the
/// metrics at the end ([`Running::finish`]) — what [`crate::CoSim::run`] does in one call.
pub struct Running<'a> {
    system: Coupled<'a>,
    record: CornerRecord,
    limits: Limits,
    freqs: ModeFrequencies,
    floor: &'a FloorRecord,
    steps: usize,
    taken: usize,
    corner: Vector3<f64>,
    timings: Timings,
    started: Instant,
}

impl<'a> Running<'a> {
    /// `scenario` under `floor` for `steps` steps of the floor's period on `plant` (engine, scene
    /// options), its legs loaded and its plant started on the floor.
    pub(crate) fn start(
        scenario: &'a Scenario,
        floor: &'a FloorRecord,
        steps: usize,
        legs: Legs,
        plant: (Engine, scene::SceneOptions),
    ) -> Result<Self> {
        let started = Instant::now();
        let sus = &scenario.suspension;
        let freqs = band_centres(sus)?;
        let system = couple(scenario, floor, floor.dt, legs, plant)?;
        Ok(Self {
            system,
            record: CornerRecord::new(steps),
            limits: Limits::new(sus),
            freqs,
            floor,
            steps,
            taken: 0,
            corner: Vector3::zeros(),
            timings: Timings::default(),
            started,
        })
    }

    /// The steps the run takes in all.
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// The steps taken so far.
    pub fn taken(&self) -> usize {
        self.taken
    }

    /// Advances one communication step: the legs and the plant, the corner record, the limit
    /// watch. An error once every step is taken, or when the simulation diverges.
    pub fn step(&mut self) -> Result<StepReport> {
        if self.taken >= self.steps {
            return Err(CoSimError::Options(format!(
                "the co-simulation has taken all of its {} steps",
                self.steps
            )));
        }
        let what = || "the co-simulation".to_string();
        let (k, floor) = (self.taken, self.floor);
        let a =
            record_step(&mut self.system, floor, k, &mut self.record, &what, &mut self.timings)?;
        self.taken += 1;
        self.corner = a;
        let events = self.limits.check(self.system.plant.as_ref(), floor).to_vec();
        Ok(StepReport {
            time_s: self.system.time(),
            corner_acceleration_in_cabinet_mps2: a.into(),
            events,
        })
    }

    /// The state now: bodies, leg forces and currents, and the corner acceleration of the last
    /// step (zero before the first).
    pub fn frame(&self) -> models::frame::Frame {
        self.system.frame(&self.corner)
    }

    /// The outcome: the metrics of table 5.1 over the steps taken (all of them after a whole
    /// run), the band centres, every event and where the wall time went.
    pub fn finish(self) -> RunOutcome {
        let mut timings = self.timings;
        timings.sensors_s += self.system.timings.sensors_s;
        timings.legs_s = self.system.timings.legs_s;
        timings.plant_step_s = self.system.timings.plant_step_s;
        timings.total_s = self.started.elapsed().as_secs_f64();
        RunOutcome {
            metrics: self.record.metrics(self.floor.dt, &self.freqs),
            mode_frequencies: self.freqs,
            events: self.limits.into_events(),
            timings,
            central_gains: self.system.central.as_ref().map(|law| law.gains),
            record: self.record,
        }
    }
}

/// Runs `running` to its end, reporting progress, every `observer.frame_every()`-th state and
/// each limit event to `observer`: the engine under [`crate::CoSim::run`].
pub(crate) fn run(mut running: Running, observer: &mut dyn Observer) -> Result<RunOutcome> {
    let every = observer.frame_every();
    let clock = Instant::now();
    if every > 0 {
        observer.frame(&running.frame())?;
    }
    let steps = running.steps();
    let mut recording_s = clock.elapsed().as_secs_f64();
    for k in 0..steps {
        let report = running.step()?;
        let clock = Instant::now();
        for event in &report.events {
            observer.event(event)?;
        }
        if every > 0 && (k + 1) % every == 0 {
            observer.frame(&running.frame())?;
        }
        observer.progress(k, steps);
        recording_s += clock.elapsed().as_secs_f64();
    }
    running.timings.recording_s += recording_s;
    Ok(running.finish())
}
