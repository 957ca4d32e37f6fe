//! One FMU instance as safe Rust: the FMI 2.0 Co-Simulation phases around a
//! [`models::leg::DamperLeg`]. The C API checks every call against the allowed-state table
//! ([`fmi_export::guard`]) before it reaches this model; what is left here is the model's own
//! misuse (unknown variables, bad values), each an [`FmiError`] naming the problem.

use crate::variables::{self, Causality, ControlModeValue, Kind, SMC_BOUNDS, Variable, vr};
use fmi_export::{Interface, Slave, Version};
use models::control::ic_box::{Sensing, SensingKind, SensingSettings};
use models::control::{ControlMode, Skyhook, SlidingMode, SlidingModeBounds};
use models::damper::DamperDataSet;
use models::leg::{DamperLeg, LegConfig, LegInputs, LegOutputs, LegState};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::PathBuf;

pub use fmi_export::{Call, FmiError, Phase, Severity, resource_path};

/// What each phase owns: the leg exists from the end of initialization on, and during
/// initialization only as a cache for outputs read there.
#[derive(Debug)]
enum State {
    Instantiated,
    /// The leg built from the parameters so far, dropped whenever one of them changes.
    Initialization {
        leg: Option<DamperLeg>,
    },
    StepComplete {
        leg: DamperLeg,
    },
    Terminated {
        leg: DamperLeg,
    },
    /// The leg of the phase the error ended, kept for diagnostic reads.
    Error {
        leg: Option<DamperLeg>,
    },
}

impl State {
    fn phase(&self) -> Phase {
        match self {
            State::Instantiated => Phase::Instantiated,
            State::Initialization { .. } => Phase::Initialization,
            State::StepComplete { .. } => Phase::StepComplete,
            State::Terminated { .. } => Phase::Terminated,
            State::Error { .. } => Phase::Error,
        }
    }

    fn leg(&self) -> Option<&DamperLeg> {
        match self {
            State::Instantiated => None,
            State::Initialization { leg } | State::Error { leg } => leg.as_ref(),
            State::StepComplete { leg } | State::Terminated { leg } => Some(leg),
        }
    }

    fn take_leg(self) -> Option<DamperLeg> {
        match self {
            State::Instantiated => None,
            State::Initialization { leg } | State::Error { leg } => leg,
            State::StepComplete { leg } | State::Terminated { leg } => Some(leg),
        }
    }
}

/// The parameters of an instance (the Real and Integer ones by value reference).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct Parameters {
    reals: BTreeMap<u32, f64>,
    integers: BTreeMap<u32, i32>,
    dataset: String,
}

impl Parameters {
    /// The start values of the model description.
    fn start() -> Self {
        let mut p =
            Self { reals: BTreeMap::new(), integers: BTreeMap::new(), dataset: String::new() };
        for v in variables::table().iter().filter(|v| v.causality == Causality::Parameter) {
            match v.kind {
                Kind::Real { start: Some(s), .. } => {
                    p.reals.insert(v.vr, s);
                }
                Kind::Integer { start: Some(start), .. } => {
                    p.integers.insert(v.vr, start);
                }
                Kind::String { start } => p.dataset = start.into(),
                Kind::Real { start: None, .. } | Kind::Integer { start: None, .. } => {}
            }
        }
        p
    }

    fn real(&self, vr: u32) -> f64 {
        self.reals[&vr]
    }

    fn integer(&self, vr: u32) -> i32 {
        self.integers[&vr]
    }

    /// The sensing the parameters select, for a damper of stroke `stroke_m` [m].
    fn sensing(&self, stroke_m: f64) -> Result<Sensing, FmiError> {
        let value = self.integer(vr::SENSING);
        let kind = SensingKind::from_value(value).ok_or_else(|| invalid_sensing(value))?;
        let settings = SensingSettings {
            kind,
            sample_rate_hz: self.real(vr::IC_BOX_SAMPLE_RATE),
            highpass_hz: self.real(vr::IC_BOX_HIGHPASS),
            noise_scale: self.real(vr::IC_BOX_NOISE_SCALE),
            seed: self.integer(vr::IC_BOX_SEED) as u64,
        };
        Ok(settings.for_leg(stroke_m, 0))
    }

    /// The leg control law the parameters select.
    fn control_mode(&self) -> Result<ControlMode, FmiError> {
        let value =
            ControlModeValue::try_from(self.integer(vr::CONTROL_MODE)).map_err(invalid_mode)?;
        let mut bounds = SlidingModeBounds::default();
        for (k, (_, _, field)) in SMC_BOUNDS.iter().enumerate() {
            *field(&mut bounds) = self.real(vr::SMC_BOUNDS + k as u32);
        }
        Ok(match value {
            ControlModeValue::Off => ControlMode::Off,
            ControlModeValue::PassiveOn => ControlMode::PassiveOn,
            ControlModeValue::Skyhook => {
                ControlMode::Skyhook(Skyhook { gain_n_s_per_m: self.real(vr::SKYHOOK_GAIN) })
            }
            ControlModeValue::SlidingMode => ControlMode::SlidingMode(SlidingMode {
                gain_per_s: self.real(vr::SMC_GAIN),
                bounds,
            }),
            ControlModeValue::ForceCommand => ControlMode::ForceCommand,
        })
    }
}

fn invalid_sensing(value: i32) -> FmiError {
    FmiError::error(format!("sensing = {value} is not a valid sensing ({})", SensingKind::list()))
}

fn invalid_mode(value: i32) -> FmiError {
    FmiError::error(format!(
        "control_mode = {value} is not a valid mode ({})",
        ControlModeValue::list()
    ))
}

/// Everything a snapshot (get/set/serialize FMU state) must restore.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Snapshot {
    phase: Phase,
    time: f64,
    parameters: Parameters,
    inputs: LegInputs,
    leg: Option<LegState>,
}

/// One instance.
#[derive(Debug)]
pub struct Instance {
    /// Instance name given to fmi2Instantiate.
    pub name: String,
    resources: Option<PathBuf>,
    parameters: Parameters,
    inputs: LegInputs,
    time: f64,
    state: State,
    /// The data set last read, by its `dataset` parameter: read once per instance, not on
    /// every fmi2SetFMUstate.
    dataset: Option<(String, DamperDataSet)>,
    /// The FMI version the instance was created through.
    version: Version,
}

/// The input field of value reference `vr`.
fn input_field(u: &mut LegInputs, vr: u32) -> Option<&mut f64> {
    Some(match vr {
        vr::STROKE => &mut u.stroke_m,
        vr::STROKE_VELOCITY => &mut u.stroke_velocity_mps,
        vr::STROKE_ACCELERATION => &mut u.stroke_acceleration_mps2,
        vr::UPPER_VELOCITY_Z => &mut u.upper_velocity_z_mps,
        vr::UPPER_DISPLACEMENT_Z => &mut u.upper_displacement_z_m,
        vr::FORCE_COMMAND => &mut u.force_command_n,
        vr::TEMPERATURE => &mut u.temperature_c,
        v if (vr::ACCEL_BODY..vr::ACCEL_BODY + 3).contains(&v) => {
            &mut u.accel_body_mps2[(v - vr::ACCEL_BODY) as usize]
        }
        _ => return None,
    })
}

/// The start values of the inputs.
fn start_inputs() -> LegInputs {
    let mut u = LegInputs::default();
    for v in variables::table().iter().filter(|v| v.causality == Causality::Input) {
        if let (Kind::Real { start: Some(s), .. }, Some(field)) =
            (&v.kind, input_field(&mut u, v.vr))
        {
            *field = *s;
        }
    }
    u
}

/// The Real variable of value reference `vr`, or an error naming `call`.
fn real_variable(vr: u32) -> Result<&'static Variable, FmiError> {
    variables::by_vr(vr)
        .filter(|v| matches!(v.kind, Kind::Real { .. }))
        .ok_or_else(|| FmiError::error(format!("no Real variable has value reference {vr}")))
}

/// Reads data set `spec`: an absolute path, or a file name under `resources`.
fn read_dataset(spec: &str, resources: Option<&PathBuf>) -> Result<DamperDataSet, FmiError> {
    let path = if std::path::Path::new(spec).is_absolute() {
        PathBuf::from(spec)
    } else {
        let dir = resources.ok_or_else(|| {
            FmiError::error(format!("no fmuResourceLocation was given, so data set `{spec}` cannot be read from resources/"))
        })?;
        let file = if spec.ends_with(".toml") { spec.to_string() } else { format!("{spec}.toml") };
        dir.join(file)
    };
    let text = std::fs::read_to_string(&path).map_err(|e| {
        FmiError::error(format!("cannot read damper data set {}: {e}", path.display()))
    })?;
    DamperDataSet::from_toml(&path.display().to_string(), &text)
        .map_err(|e| FmiError::error(e.to_string()))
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
            name,
            resources,
            parameters: Parameters::start(),
            inputs: start_inputs(),
            time: 0.0,
            state: State::Instantiated,
            dataset: None,
            version,
        }
    }

    /// The leg the parameters describe, with the data set read once per `dataset` value.
    fn build_leg(&mut self) -> Result<DamperLeg, FmiError> {
        let spec = &self.parameters.dataset;
        if self.dataset.as_ref().is_none_or(|(cached, _)| cached != spec) {
            let set = read_dataset(spec, self.resources.as_ref())?;
            self.dataset = Some((spec.clone(), set));
        }
        let Some((_, dataset)) = &self.dataset else { unreachable!("read above") };
        let p = &self.parameters;
        let config = LegConfig {
            dataset: dataset.clone(),
            q_star_m: p.real(vr::Q_STAR),
            mode: p.control_mode()?,
            phi_max_a: p.real(vr::PHI_MAX),
            coil_lag_s: p.real(vr::COIL_LAG),
            characterization_temperature_c: p.real(vr::CHARACTERIZATION_TEMPERATURE),
            scatter: models::damper::DamperScatter::NOMINAL,
            sensing: p.sensing(dataset.stroke_m)?,
        };
        DamperLeg::new(config).map_err(|e| FmiError::error(e.to_string()))
    }

    /// A parameter changed: a leg cached during initialization no longer describes them.
    fn parameters_changed(&mut self) {
        if let State::Initialization { leg } = &mut self.state {
            *leg = None;
        }
    }

    /// The outputs for the inputs last set; in initialization mode they follow from the
    /// parameters set so far.
    fn outputs(&mut self) -> Result<LegOutputs, FmiError> {
        if let State::Initialization { leg: None } = self.state {
            let built = self.build_leg()?;
            self.state = State::Initialization { leg: Some(built) };
        }
        let leg = self.state.leg().ok_or_else(|| {
            FmiError::error("the outputs are not available: initialization did not complete")
        })?;
        leg.outputs(&self.inputs).map_err(|e| FmiError::error(e.to_string()))
    }
}

impl Snapshot {
    /// fmi2SerializeFMUstate: JSON, whose numbers round-trip every f64 exactly.
    pub fn to_bytes(&self) -> Vec<u8> {
        serde_json::to_vec(self).expect("a snapshot always serializes")
    }

    /// fmi2DeSerializeFMUstate.
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, FmiError> {
        serde_json::from_slice(bytes)
            .map_err(|e| FmiError::error(format!("not a state of this FMU: {e}")))
    }
}

/// The C API's view of an instance (FMI 2.0, one method per call).
impl Slave for Instance {
    type Snapshot = Snapshot;

    fn interface() -> &'static Interface {
        variables::interface()
    }

    fn instantiate(name: String, resources: Option<PathBuf>, version: Version) -> Self {
        Self::of_version(name, resources, version)
    }

    fn phase(&self) -> Phase {
        self.state.phase()
    }

    fn version(&self) -> Version {
        self.version
    }

    /// Moves the instance to its error phase: a call returned fmi2Error (FMI 2.0, 2.1.3).
    fn fail(&mut self) {
        let leg = std::mem::replace(&mut self.state, State::Instantiated).take_leg();
        self.state = State::Error { leg };
    }

    /// fmi2SetupExperiment.
    fn setup_experiment(&mut self, start_time: f64) -> Result<(), FmiError> {
        self.time = start_time;
        Ok(())
    }

    /// fmi2EnterInitializationMode.
    fn enter_initialization(&mut self) -> Result<(), FmiError> {
        self.state = State::Initialization { leg: None };
        Ok(())
    }

    /// fmi2ExitInitializationMode: checks every parameter and builds the leg.
    fn exit_initialization(&mut self) -> Result<(), FmiError> {
        let leg = match std::mem::replace(&mut self.state, State::Initialization { leg: None }) {
            State::Initialization { leg: Some(leg) } => leg,
            _ => self.build_leg()?,
        };
        self.state = State::StepComplete { leg };
        Ok(())
    }

    /// fmi2Terminate.
    fn terminate(&mut self) -> Result<(), FmiError> {
        let State::StepComplete { leg } = std::mem::replace(&mut self.state, State::Instantiated)
        else {
            unreachable!("fmi2Terminate is allowed in StepComplete only")
        };
        self.state = State::Terminated { leg };
        Ok(())
    }

    /// fmi2Reset: back to the freshly instantiated state (the data set stays cached).
    fn reset(&mut self) {
        let dataset = self.dataset.take();
        *self =
            Self::of_version(std::mem::take(&mut self.name), self.resources.take(), self.version);
        self.dataset = dataset;
    }

    /// Time reached by the last step.
    fn time(&self) -> f64 {
        self.time
    }

    /// fmi2DoStep.
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), FmiError> {
        let State::StepComplete { leg } = &mut self.state else {
            unreachable!("fmi2DoStep is allowed in StepComplete only")
        };
        leg.step(&self.inputs, h).map_err(|e| FmiError::error(format!("at t = {t}: {e}")))?;
        self.time = t + h;
        Ok(())
    }

    /// fmi2GetReal for several variables; the outputs are evaluated once for the whole call.
    fn get_reals(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), FmiError> {
        let mut outputs = None;
        for (&vr, value) in vrs.iter().zip(values.iter_mut()) {
            let v = real_variable(vr)?;
            *value = match v.causality {
                Causality::Parameter => self.parameters.real(vr),
                Causality::Input => *input_field(&mut self.inputs, vr).ok_or_else(|| {
                    FmiError::error(format!("`{}` is no input of the leg", v.name))
                })?,
                Causality::Output => {
                    let o = match outputs {
                        Some(o) => o,
                        None => *outputs.insert(self.outputs()?),
                    };
                    match vr {
                        vr::FORCE => o.force_n,
                        vr::CURRENT_CMD => o.current_cmd_a,
                        vr::CURRENT => o.current_a,
                        vr::POWER => o.power_w,
                        vr::DESIRED_FORCE => o.desired_force_n,
                        _ => unreachable!("every output is listed"),
                    }
                }
            };
        }
        Ok(())
    }

    /// fmi2SetReal for one variable.
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), FmiError> {
        let v = real_variable(vr)?;
        match v.causality {
            Causality::Output => {
                return Err(FmiError::error(format!(
                    "`{}` is an output and cannot be set",
                    v.name
                )));
            }
            Causality::Parameter | Causality::Input => {}
        }
        if !value.is_finite() {
            return Err(FmiError::error(format!("`{}` = {value} is not a finite number", v.name)));
        }
        match input_field(&mut self.inputs, vr) {
            Some(field) => *field = value,
            None => {
                self.parameters.reals.insert(vr, value);
                self.parameters_changed();
            }
        }
        Ok(())
    }

    /// fmi2GetInteger.
    fn get_integer(&mut self, vr: u32) -> Result<i32, FmiError> {
        self.parameters
            .integers
            .get(&vr)
            .copied()
            .ok_or_else(|| FmiError::error(format!("no Integer variable has value reference {vr}")))
    }

    /// fmi2SetInteger (the control mode, the sensing, the IC box's seed), each value checked.
    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), FmiError> {
        match vr {
            vr::CONTROL_MODE => {
                ControlModeValue::try_from(value).map(drop).map_err(invalid_mode)?
            }
            vr::SENSING => {
                SensingKind::from_value(value).map(drop).ok_or_else(|| invalid_sensing(value))?
            }
            vr::IC_BOX_SEED if value < 0 => {
                return Err(FmiError::error(format!("ic_box_seed = {value} must not be negative")));
            }
            vr::IC_BOX_SEED => {}
            _ => {
                return Err(FmiError::error(format!(
                    "no Integer variable has value reference {vr}"
                )));
            }
        }
        self.parameters.integers.insert(vr, value);
        self.parameters_changed();
        Ok(())
    }

    /// fmi2GetString.
    fn get_string(&self, vr: u32) -> Result<&str, FmiError> {
        if vr == vr::DATASET {
            Ok(&self.parameters.dataset)
        } else {
            Err(FmiError::error(format!("no String variable has value reference {vr}")))
        }
    }

    /// fmi2SetString (the data set).
    fn set_string(&mut self, vr: u32, value: &str) -> Result<(), FmiError> {
        if vr != vr::DATASET {
            return Err(FmiError::error(format!("no String variable has value reference {vr}")));
        }
        if value.is_empty() {
            return Err(FmiError::error("dataset must not be empty"));
        }
        self.parameters.dataset = value.to_string();
        self.parameters_changed();
        Ok(())
    }

    /// fmi2GetFMUstate.
    fn snapshot(&self) -> Result<Snapshot, FmiError> {
        Ok(Snapshot {
            phase: self.phase(),
            time: self.time,
            parameters: self.parameters.clone(),
            inputs: self.inputs,
            leg: self.state.leg().map(DamperLeg::state),
        })
    }

    /// fmi2SetFMUstate.
    fn restore(&mut self, s: &Snapshot) -> Result<(), FmiError> {
        self.parameters = s.parameters.clone();
        self.inputs = s.inputs;
        self.time = s.time;
        let leg = match s.leg {
            None => None,
            Some(state) => {
                let mut leg = self.build_leg()?;
                leg.set_state(state);
                Some(leg)
            }
        };
        let missing = || FmiError::error("the state has no leg for its phase");
        self.state = match s.phase {
            Phase::Instantiated => State::Instantiated,
            Phase::Initialization => State::Initialization { leg },
            Phase::StepComplete => State::StepComplete { leg: leg.ok_or_else(missing)? },
            Phase::Terminated => State::Terminated { leg: leg.ok_or_else(missing)? },
            Phase::Error => State::Error { leg },
        };
        Ok(())
    }

    fn serialize(s: &Snapshot) -> Result<Vec<u8>, FmiError> {
        Ok(s.to_bytes())
    }

    fn deserialize(bytes: &[u8]) -> Result<Snapshot, FmiError> {
        Snapshot::from_bytes(bytes)
    }
}

#[cfg(test)]
mod tests;
