//! What an initialized SuspensionPlant instance simulates: the plant of a configuration on its
//! floor, with the outputs of the current communication point. The floor is read or
//! synthesized once per instance and shared by every FMU state taken of it.

#[cfg(test)]
use crate::instance::tests;
use crate::parameters::Parameters;
use crate::variables::{BODY_OUTPUTS, LEG_OUTPUTS, MAX_LEGS, vr};
use fmi_export::FmiError;
use models::leg::LegInputs;
use models::signals::{FloorGrid, FloorRecord, synthesize};
use models::suspension::limits::Limit;
use nalgebra::Vector3;
use plant::engine::Plant;
use plant::{Scenario, limits::Limits};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// A plant on its floor, and its outputs at the current time.
pub struct Simulation {
    plant: Box<dyn Plant>,
    floor: Arc<FloorRecord>,
    /// How long the plant may run [s]: the floor's nominal duration (its last sample lies one
    /// period before; `mrsim run` steps to the nominal end too).
    duration_s: f64,
    temperature_c: f64,
    /// The top-corner accelerometer in the cabinet frame (table 5.1).
    corner: Vector3<f64>,
    limits: Limits,
    leg_count: usize,
    legs: Vec<LegInputs>,
    body: [f64; BODY_OUTPUTS.len()],
    /// Whether the plant has taken a step (its accelerations exist).
    stepped: bool,
}

impl Clone for Simulation {
    /// A copy that steps on exactly as this one would, in a time that does not grow with the
    /// steps taken (the plant's own copy, [`Plant::clone_box`]; the floor is shared).
    fn clone(&self) -> Self {
        Self {
            plant: self.plant.clone_box(),
            floor: Arc::clone(&self.floor),
            duration_s: self.duration_s,
            temperature_c: self.temperature_c,
            corner: self.corner,
            limits: self.limits.clone(),
            leg_count: self.leg_count,
            legs: self.legs.clone(),
            body: self.body,
            stepped: self.stepped,
        }
    }
}

/// The configuration `spec` names: a built-in URDF under `resources/`, or an absolute path.
fn configuration(spec: &str, resources: Option<&PathBuf>) -> Result<String, FmiError> {
    if Path::new(spec).is_absolute() {
        return Ok(spec.to_string());
    }
    let builtin = plant::configurations::BUILTIN.iter().any(|(n, _)| *n == spec);
    if !builtin {
        let names: Vec<&str> = plant::configurations::BUILTIN.iter().map(|(n, _)| *n).collect();
        return Err(FmiError::error(format!(
            "config `{spec}` is neither a built-in configuration ({}) nor an absolute URDF path",
            names.join(", ")
        )));
    }
    // The shipped copy under resources/ when the importer gave the folder (the same text as
    // the built-in one), else the built-in itself.
    Ok(match resources.map(|r| r.join(format!("{spec}.urdf"))) {
        Some(path) if path.exists() => path.display().to_string(),
        _ => spec.to_string(),
    })
}

/// The scenario the parameters describe.
fn scenario(p: &Parameters, resources: Option<&PathBuf>) -> Result<Scenario, FmiError> {
    let spec = configuration(p.string(vr::CONFIG), resources)?;
    let scenario = plant::scenario::plant_scenario(
        &spec,
        p.real(vr::TEMPERATURE),
        p.given_real(vr::MASS),
        p.given_real(vr::CG_FRACTION),
    )
    .map_err(|e| FmiError::error(format!("config `{spec}`: {e}")))?;
    let legs = scenario.suspension.dampers.len();
    if legs > MAX_LEGS {
        return Err(FmiError::error(format!(
            "config `{spec}` has {legs} legs; this FMU takes at most {MAX_LEGS}"
        )));
    }
    Ok(scenario)
}

/// The floor the parameters describe and how long it lasts [s]: the record `floor_record`
/// names (read as `mrsim run --record` reads it), else the built-in `floor_kind` synthesized as
/// `mrsim disturbance` does; scaled by `floor_scale`.
fn floor(p: &Parameters, resources: Option<&PathBuf>) -> Result<(FloorRecord, f64), FmiError> {
    let (duration, dt, scale) =
        (p.real(vr::DURATION), p.real(vr::FLOOR_DT), p.real(vr::FLOOR_SCALE));
    // The one floor check (its length bounds the floor's memory: past it an importer's process
    // would abort on allocation, which no error status could report).
    FloorGrid::new(duration, dt, scale)
        .map_err(|e| FmiError::error(format!("duration_s, floor_dt_s and floor_scale: {e}")))?;
    let (record, duration) = match p.string(vr::FLOOR_RECORD) {
        "" => {
            let name = p.string(vr::FLOOR_KIND);
            let kind: models::signals::DisturbanceKind =
                name.parse().map_err(|e: models::names::UnknownName| {
                    FmiError::error(format!("floor_kind: {e}"))
                })?;
            let seed = u64::try_from(p.integer(vr::FLOOR_SEED))
                .map_err(|_| FmiError::error("floor_seed must not be negative"))?;
            (synthesize(&kind.spectrum(), duration, dt, seed), duration)
        }
        file => {
            let path = resource(file, resources, "floor_record")?;
            let record = plant::floor_csv::read(&path, dt, None, 0.1)
                .map_err(|e| FmiError::error(format!("floor_record: {e}")))?;
            let length = record.run_length_s();
            (record, length)
        }
    };
    let record = record
        .checked_scaled(scale)
        .map_err(|e| FmiError::error(format!("floor_scale = {scale:?}: {e}")))?;
    Ok((record, duration))
}

/// The file `spec` names: an absolute path, or a file under `resources/`.
fn resource(spec: &str, resources: Option<&PathBuf>, what: &str) -> Result<PathBuf, FmiError> {
    if Path::new(spec).is_absolute() {
        return Ok(PathBuf::from(spec));
    }
    let dir = resources.ok_or_else(|| {
        FmiError::error(format!(
            "{what} `{spec}`: no fmuResourceLocation was given, so it cannot be read from resources/"
        ))
    })?;
    Ok(dir.join(spec))
}

impl Simulation {
    /// The plant the parameters describe, at equilibrium at the floor's start.
    pub fn new(p: &Parameters, resources: Option<&PathBuf>) -> Result<Self, FmiError> {
        let (floor, duration_s) = floor(p, resources)?;
        Self::on_floor(p, resources, Arc::new(floor), duration_s)
    }

    /// The plant the parameters describe on `floor`, at equilibrium at its start.
    pub(crate) fn on_floor(
        p: &Parameters,
        resources: Option<&PathBuf>,
        floor: Arc<FloorRecord>,
        duration_s: f64,
    ) -> Result<Self, FmiError> {
        let engine: plant::engine::Engine = p
            .string(vr::ENGINE)
            .parse()
            .map_err(|e: models::names::UnknownName| FmiError::error(format!("engine: {e}")))?;
        let scenario = scenario(p, resources)?;
        let sus = &scenario.suspension;
        let corner = plant::record::top_corner(sus).map_err(|e| FmiError::error(e.to_string()))?;
        let options = scene::SceneOptions::default();
        let mut plant = plant::engine::make_plant(engine, &scenario, options)
            .map_err(|e| FmiError::error(format!("building the {engine:?} plant: {e}")))?;
        plant.start_on(floor.as_ref());
        let mut sim = Self {
            plant,
            floor,
            duration_s,
            temperature_c: scenario.temperature_c,
            corner,
            limits: Limits::new(sus),
            leg_count: sus.dampers.len(),
            legs: Vec::with_capacity(sus.dampers.len()),
            body: [0.0; BODY_OUTPUTS.len()],
            stepped: false,
        };
        sim.refresh();
        Ok(sim)
    }

    /// Legs of the configuration.
    pub fn leg_count(&self) -> usize {
        self.leg_count
    }

    /// The plant's time [s], from the start of the experiment.
    pub fn time(&self) -> f64 {
        self.plant.time()
    }

    /// The floor and how long the plant may run on it [s].
    pub(crate) fn floor(&self) -> (&FloorRecord, f64) {
        (self.floor.as_ref(), self.duration_s)
    }

    /// The plant's evolving state ([`Plant::state`]).
    pub(crate) fn plant_state(&self) -> Result<Vec<f64>, FmiError> {
        self.plant.state().map_err(|e| FmiError::error(format!("{e}")))
    }

    /// Whether the plant has taken a step.
    pub(crate) fn stepped(&self) -> bool {
        self.stepped
    }

    /// The limits crossed so far.
    pub(crate) fn events(&self) -> &[models::suspension::limits::Event] {
        self.limits.events()
    }

    /// The same plant on another floor (a saved state's).
    pub(crate) fn with_floor(mut self, floor: Arc<FloorRecord>, duration_s: f64) -> Self {
        (self.floor, self.duration_s) = (floor, duration_s);
        self
    }

    /// Lays a saved plant state and its events onto this plant and recomputes the outputs; an
    /// error (the plant's or the monitor's reason) leaves the plant unusable, so the caller
    /// drops it.
    pub(crate) fn lay(
        &mut self,
        state: &[f64],
        stepped: bool,
        events: Vec<models::suspension::limits::Event>,
    ) -> Result<(), String> {
        self.plant.set_state(state).map_err(|e| e.to_string())?;
        self.limits.set_events(events)?;
        self.stepped = stepped;
        self.refresh();
        Ok(())
    }

    /// Advances by `h` with the damper `forces` (one per leg) held; an error names a step past
    /// the floor's end or a diverged plant.
    pub fn step(&mut self, forces: &[f64], h: f64) -> Result<(), FmiError> {
        let t = self.plant.time();
        let end = self.duration_s;
        if t + h > end * (1.0 + 1e-12) + 1e-9 {
            return Err(FmiError::error(format!(
                "t + h = {} s is past the floor's end at duration_s = {end} s (raise duration_s)",
                t + h
            )));
        }
        #[cfg(test)]
        tests::STEPS_TAKEN.with(|n| n.set(n.get() + 1));
        self.plant
            .step(forces, self.floor.as_ref(), h)
            .map_err(|e| FmiError::error(format!("at t = {t} s: {e}")))?;
        self.limits.check(self.plant.as_ref(), self.floor.as_ref());
        self.stepped = true;
        self.refresh();
        if !self.body.iter().all(|v| v.is_finite()) {
            return Err(FmiError::error(format!("the plant diverged at t = {t} s")));
        }
        Ok(())
    }

    /// Recomputes the outputs at the plant's time.
    fn refresh(&mut self) {
        let (plant, floor) = (self.plant.as_ref(), self.floor.as_ref());
        plant.all_leg_inputs(self.leg_count, floor, self.temperature_c, &mut self.legs);
        let pose = plant.cabinet_pose(floor);
        let (roll, pitch, yaw) = pose.rotation.euler_angles();
        let (w, _, wa) = floor.at(plant.time());
        let acc = if self.stepped {
            plant.point_acceleration_in_cabinet(&self.corner)
        } else {
            Vector3::zeros()
        };
        let rel = plant.point_displacement(&self.corner) - Vector3::from(w);
        let x = pose.translation.vector;
        self.body = [
            x.x, x.y, x.z, roll, pitch, yaw, acc.x, acc.y, acc.z, rel.x, rel.y, rel.z, w[0], w[1],
            w[2], wa[0], wa[1], wa[2],
        ];
    }

    /// The Real output of value reference `vr`, if it is one.
    pub fn real_output(&self, vr: u32) -> Option<f64> {
        if let Some(k) = vr.checked_sub(vr::BODY).filter(|k| (*k as usize) < BODY_OUTPUTS.len()) {
            return Some(self.body[k as usize]);
        }
        let offset = vr.checked_sub(vr::LEG)?;
        let (leg, field) = ((offset / vr::LEG_STRIDE) as usize, offset % vr::LEG_STRIDE);
        if leg >= MAX_LEGS || field == 0 || field as usize > LEG_OUTPUTS.len() {
            return None;
        }
        let Some(u) = self.legs.get(leg) else { return Some(0.0) };
        Some(match field {
            1 => u.stroke_m,
            2 => u.stroke_velocity_mps,
            3 => u.stroke_acceleration_mps2,
            4 => u.upper_velocity_z_mps,
            5 => u.upper_displacement_z_m,
            6 => u.temperature_c,
            axis => u.accel_body_mps2[axis as usize - 7],
        })
    }

    /// The Integer output of value reference `vr`, if it is one.
    pub fn integer_output(&self, vr: u32) -> Option<i32> {
        match vr {
            vr::LEG_COUNT => Some(self.leg_count as i32),
            _ => {
                // End stops, springs, CG perimeter: limits crossed so far.
                let limit = [Limit::EndStop, Limit::Spring, Limit::CgPerimeter]
                    .get(vr.checked_sub(vr::EVENTS)? as usize)?;
                Some(self.limits.events().iter().filter(|e| e.limit == *limit).count() as i32)
            }
        }
    }
}
