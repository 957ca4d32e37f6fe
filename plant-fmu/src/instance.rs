//! One SuspensionPlant instance as safe Rust: the FMI 2.0 Co-Simulation phases around a
//! [`Simulation`]. The C API checks every call against the allowed-state table
//! ([`fmi_export::guard`]) before it reaches this model; what is left here is the model's own
//! misuse (unknown variables, bad values), each an [`FmiError`] naming the problem.

use crate::parameters::Parameters;
use crate::saved::SavedSimulation;
use crate::simulation::Simulation;
use crate::variables::{self, MAX_LEGS, vr};
use fmi_export::{Causality, FmiError, Interface, Kind, Phase, Slave, Variable, Version};
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// Everything an FMU state restores: the phase and time, the parameters, the inputs, and the
/// plant itself — a copy of the simulation (taking and laying it back costs the same after one
/// step as after fifty thousand), or, deserialized, the simulation written out.
pub struct Snapshot {
    phase: Phase,
    time: f64,
    start_time: f64,
    parameters: Parameters,
    forces: Vec<f64>,
    plant: Option<PlantSnapshot>,
}

/// The plant of a [`Snapshot`].
enum PlantSnapshot {
    /// Taken by fmi2GetFMUstate (boxed: a simulation is large beside a saved one's vectors).
    Held(Box<Simulation>),
    /// Read by fmi2DeSerializeFMUstate.
    Saved(SavedSimulation),
}

/// A [`Snapshot`] as fmi2SerializeFMUstate writes it (JSON).
#[derive(Serialize, Deserialize)]
struct WrittenSnapshot {
    phase: Phase,
    time: f64,
    start_time: f64,
    parameters: Parameters,
    forces: Vec<f64>,
    plant: Option<SavedSimulation>,
}

/// One instance.
pub struct Instance {
    name: String,
    resources: Option<PathBuf>,
    parameters: Parameters,
    /// The damper-force inputs of every declared leg.
    forces: [f64; MAX_LEGS],
    start_time: f64,
    time: f64,
    phase: Phase,
    /// The plant: from the end of initialization on, and during initialization as a cache for
    /// outputs read there (dropped whenever a parameter changes).
    sim: Option<Simulation>,
    /// The FMI version the instance was created through.
    version: Version,
}

/// The variable of value reference `vr` with the type `want` accepts (the C API prefixes the
/// call's name to the error).
fn variable(vr: u32, want: fn(&Kind) -> bool) -> Result<&'static Variable, FmiError> {
    variables::interface()
        .by_vr(vr)
        .filter(|v| want(&v.kind))
        .ok_or_else(|| FmiError::error(format!("no variable of its type has value reference {vr}")))
}

/// Leg index of the damper-force input `vr`.
fn leg_of_input(vr: u32) -> usize {
    ((vr - vr::LEG) / vr::LEG_STRIDE) as usize
}

impl Instance {
    /// A new FMI 2.0 instance; `resources` is the decoded resources folder, if the importer
    /// gave one.
    pub fn new(name: String, resources: Option<PathBuf>) -> Self {
        Self::of_version(name, resources, Version::Fmi2)
    }

    /// A new instance created through FMI `version`.
    pub fn of_version(name: String, resources: Option<PathBuf>, version: Version) -> Self {
        Self {
            version,
            name,
            resources,
            parameters: Parameters::start(),
            forces: [0.0; MAX_LEGS],
            start_time: 0.0,
            time: 0.0,
            phase: Phase::Instantiated,
            sim: None,
        }
    }

    /// A parameter changes: a plant built from the old values no longer describes them.
    fn parameter_changes(&mut self) {
        self.sim = None;
    }

    /// The plant, built from the parameters during initialization if not yet.
    fn simulation(&mut self) -> Result<&Simulation, FmiError> {
        if self.sim.is_none() {
            if self.phase != Phase::Initialization {
                return Err(FmiError::error(
                    "the outputs are not available: initialization did not complete",
                ));
            }
            self.sim = Some(Simulation::new(&self.parameters, self.resources.as_ref())?);
        }
        Ok(self.sim.as_ref().expect("built above"))
    }

    /// The damper forces of the configuration's legs.
    fn leg_forces(&self) -> Vec<f64> {
        let n = self.sim.as_ref().map_or(0, Simulation::leg_count);
        self.forces[..n].to_vec()
    }
}

impl Slave for Instance {
    type Snapshot = Snapshot;

    fn interface() -> &'static Interface {
        variables::interface()
    }

    fn instantiate(name: String, resources: Option<PathBuf>, version: Version) -> Self {
        Self::of_version(name, resources, version)
    }

    fn phase(&self) -> Phase {
        self.phase
    }

    fn version(&self) -> Version {
        self.version
    }

    fn fail(&mut self) {
        self.phase = Phase::Error;
    }

    fn setup_experiment(&mut self, start_time: f64) -> Result<(), FmiError> {
        self.start_time = start_time;
        self.time = start_time;
        Ok(())
    }

    fn enter_initialization(&mut self) -> Result<(), FmiError> {
        self.phase = Phase::Initialization;
        Ok(())
    }

    /// Checks every parameter and builds the plant at equilibrium.
    fn exit_initialization(&mut self) -> Result<(), FmiError> {
        self.simulation()?;
        self.phase = Phase::StepComplete;
        Ok(())
    }

    fn terminate(&mut self) -> Result<(), FmiError> {
        self.phase = Phase::Terminated;
        Ok(())
    }

    fn reset(&mut self) {
        *self =
            Self::of_version(std::mem::take(&mut self.name), self.resources.take(), self.version);
    }

    fn time(&self) -> f64 {
        self.time
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), FmiError> {
        let forces = self.leg_forces();
        let sim = self.sim.as_mut().expect("a plant exists in StepComplete");
        sim.step(&forces, h)?;
        self.time = t + h;
        Ok(())
    }

    fn get_reals(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), FmiError> {
        for (&r, value) in vrs.iter().zip(values.iter_mut()) {
            let v = variable(r, |k| matches!(k, Kind::Real { .. }))?;
            *value = match v.causality {
                Causality::Parameter => self.parameters.real(r),
                Causality::Input => self.forces[leg_of_input(r)],
                Causality::Output => {
                    self.simulation()?.real_output(r).expect("every Real output is listed")
                }
            };
        }
        Ok(())
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), FmiError> {
        let v = variable(vr, |k| matches!(k, Kind::Real { .. }))?;
        match v.causality {
            Causality::Output => {
                return Err(FmiError::error(format!(
                    "`{}` is an output and cannot be set",
                    v.name
                )));
            }
            Causality::Parameter => self.parameter_changes(),
            Causality::Input => {}
        }
        if !value.is_finite() {
            return Err(FmiError::error(format!("`{}` = {value} is not a finite number", v.name)));
        }
        match v.causality {
            Causality::Input => self.forces[leg_of_input(vr)] = value,
            _ => *self.parameters.real_mut(vr).expect("a listed Real parameter") = value,
        }
        Ok(())
    }

    fn get_integer(&mut self, vr: u32) -> Result<i32, FmiError> {
        let v = variable(vr, |k| matches!(k, Kind::Integer { .. }))?;
        if v.causality == Causality::Parameter {
            return Ok(self.parameters.integer(vr));
        }
        // Like the Real outputs, read during initialization they build the plant.
        Ok(self.simulation()?.integer_output(vr).expect("every Integer output is listed"))
    }

    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), FmiError> {
        let v = variable(vr, |k| matches!(k, Kind::Integer { .. }))?;
        if v.causality != Causality::Parameter {
            return Err(FmiError::error(format!("`{}` is an output and cannot be set", v.name)));
        }
        self.parameter_changes();
        if let Kind::Integer { range: Some((lo, hi)), .. } = v.kind
            && !(lo..=hi).contains(&value)
        {
            return Err(FmiError::error(format!("`{}` = {value} is outside {lo}..={hi}", v.name)));
        }
        *self.parameters.integer_mut(vr).expect("a listed Integer parameter") = value;
        Ok(())
    }

    fn get_string(&self, vr: u32) -> Result<&str, FmiError> {
        variable(vr, |k| matches!(k, Kind::String { .. }))?;
        Ok(self.parameters.string(vr))
    }

    fn set_string(&mut self, vr: u32, value: &str) -> Result<(), FmiError> {
        let v = variable(vr, |k| matches!(k, Kind::String { .. }))?;
        self.parameter_changes();
        // Only the record may be empty (no record: synthesize the floor).
        if value.is_empty() && vr != vr::FLOOR_RECORD {
            return Err(FmiError::error(format!("`{}` must not be empty", v.name)));
        }
        *self.parameters.string_mut(vr).expect("a listed String parameter") = value.into();
        Ok(())
    }

    fn snapshot(&self) -> Result<Snapshot, FmiError> {
        Ok(Snapshot {
            phase: self.phase,
            time: self.time,
            start_time: self.start_time,
            parameters: self.parameters.clone(),
            forces: self.forces.to_vec(),
            plant: self.sim.clone().map(|sim| PlantSnapshot::Held(Box::new(sim))),
        })
    }

    /// Checks the snapshot (a deserialized one may come from anywhere) and lays it onto this
    /// instance; no step is replayed.
    fn restore(&mut self, s: &Snapshot) -> Result<(), FmiError> {
        let forces = s.check()?;
        let sim = match &s.plant {
            None => None,
            Some(PlantSnapshot::Held(sim)) => Some(Simulation::clone(sim)),
            Some(PlantSnapshot::Saved(saved)) => {
                let current = self.sim.as_ref().filter(|_| self.parameters == s.parameters);
                Some(saved.restore(&s.parameters, current, self.resources.as_ref())?)
            }
        };
        if let Some(sim) = &sim {
            let elapsed = s.time - s.start_time;
            if (sim.time() - elapsed).abs() > 1e-9 * (1.0 + elapsed.abs()) {
                return Err(FmiError::error(format!(
                    "not a state of this FMU: its plant is at {} s, its time {} s after the start",
                    sim.time(),
                    elapsed
                )));
            }
        }
        (self.parameters, self.forces, self.sim) = (s.parameters.clone(), forces, sim);
        (self.phase, self.time, self.start_time) = (s.phase, s.time, s.start_time);
        Ok(())
    }

    fn serialize(s: &Snapshot) -> Result<Vec<u8>, FmiError> {
        let plant = match &s.plant {
            None => None,
            Some(PlantSnapshot::Saved(saved)) => Some(saved.clone()),
            Some(PlantSnapshot::Held(sim)) => Some(SavedSimulation::of(sim)?),
        };
        let written = WrittenSnapshot {
            phase: s.phase,
            time: s.time,
            start_time: s.start_time,
            parameters: s.parameters.clone(),
            forces: s.forces.clone(),
            plant,
        };
        serde_json::to_vec(&written).map_err(|e| FmiError::error(format!("{e}")))
    }

    fn deserialize(bytes: &[u8]) -> Result<Snapshot, FmiError> {
        let w: WrittenSnapshot = serde_json::from_slice(bytes)
            .map_err(|e| FmiError::error(format!("not a state of this FMU: {e}")))?;
        Ok(Snapshot {
            phase: w.phase,
            time: w.time,
            start_time: w.start_time,
            parameters: w.parameters,
            forces: w.forces,
            plant: w.plant.map(PlantSnapshot::Saved),
        })
    }
}

impl Snapshot {
    /// The inputs, after checking that the state is one this FMU could have issued: its
    /// parameters, a plant wherever its phase needs one, finite times.
    fn check(&self) -> Result<[f64; MAX_LEGS], FmiError> {
        let bad = |why: &str| FmiError::error(format!("not a state of this FMU: {why}"));
        if !Parameters::start().same_variables(&self.parameters) {
            return Err(bad("its parameters are another FMU's"));
        }
        let needs_plant = matches!(self.phase, Phase::StepComplete | Phase::Terminated);
        if needs_plant && self.plant.is_none() {
            return Err(bad("its phase needs a plant it does not have"));
        }
        if !(self.time.is_finite() && self.start_time.is_finite() && self.time >= self.start_time) {
            return Err(bad("its time is not a finite time after its start"));
        }
        if !self.forces.iter().all(|f| f.is_finite()) {
            return Err(bad("its damper forces are not finite"));
        }
        self.forces.as_slice().try_into().map_err(|_| bad("it has the wrong number of legs"))
    }
}

#[cfg(test)]
pub(crate) mod tests;
