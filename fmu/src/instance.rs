//! One FMU instance as safe Rust: the FMI 2.0 Co-Simulation state machine around a
//! [`models::leg::DamperLeg`]. Every misuse is an [`FmiError`] naming the problem.

use crate::variables::{self, ControlModeValue, SMC_BOUNDS, vr};
use models::control::{ControlMode, Skyhook, SlidingMode, SlidingModeBounds};
use models::damper::DamperDataSet;
use models::leg::{DamperLeg, LegConfig, LegInputs, LegOutputs, LegState};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::PathBuf;

/// Severity of a failed call.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Severity {
    /// fmi2Discard.
    Discard,
    /// fmi2Error.
    Error,
}

/// A failed call: its severity and the logged reason.
#[derive(Debug, Clone, PartialEq)]
pub struct FmiError {
    /// fmi2Discard or fmi2Error.
    pub severity: Severity,
    /// What went wrong, naming the variable or call.
    pub message: String,
}

impl FmiError {
    /// An fmi2Error.
    pub fn error(message: impl Into<String>) -> Self {
        Self { severity: Severity::Error, message: message.into() }
    }
}

/// The FMI 2.0 Co-Simulation states (2.2.7, figure 7) this FMU distinguishes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Phase {
    /// After fmi2Instantiate or fmi2Reset.
    Instantiated,
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode.
    Initialization,
    /// Ready for fmi2DoStep.
    StepComplete,
    /// After fmi2Terminate.
    Terminated,
}

/// The variable values and phase of an instance: what a snapshot restores besides the leg.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct Values {
    phase: Phase,
    time: f64,
    reals: BTreeMap<u32, f64>,
    control_mode: i32,
    dataset: String,
    inputs: LegInputs,
}

/// Everything a snapshot (get/set/serialize FMU state) must restore.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Snapshot {
    values: Values,
    leg: Option<LegState>,
}

/// One instance.
#[derive(Debug)]
pub struct Instance {
    /// Instance name given to fmi2Instantiate.
    pub name: String,
    resources: Option<PathBuf>,
    values: Values,
    leg: Option<DamperLeg>,
}

fn real_start(v: &variables::Variable) -> Option<f64> {
    match v.kind {
        variables::Kind::Real { start, .. } => start,
        _ => None,
    }
}

/// Decodes a `file:` URI of fmuResourceLocation into a path.
pub fn resource_path(uri: &str) -> Result<PathBuf, FmiError> {
    let rest = uri
        .strip_prefix("file://localhost")
        .or_else(|| uri.strip_prefix("file://"))
        .or_else(|| uri.strip_prefix("file:"))
        .ok_or_else(|| {
            FmiError::error(format!("fmuResourceLocation `{uri}` is not a file: URI"))
        })?;
    let mut bytes = Vec::with_capacity(rest.len());
    let raw = rest.as_bytes();
    let mut i = 0;
    while i < raw.len() {
        if raw[i] == b'%' && i + 2 < raw.len() {
            let hex = std::str::from_utf8(&raw[i + 1..i + 3])
                .ok()
                .and_then(|h| u8::from_str_radix(h, 16).ok());
            match hex {
                Some(b) => {
                    bytes.push(b);
                    i += 3;
                    continue;
                }
                None => {
                    return Err(FmiError::error(format!(
                        "fmuResourceLocation `{uri}` has a bad %-escape"
                    )));
                }
            }
        }
        bytes.push(raw[i]);
        i += 1;
    }
    let path = String::from_utf8(bytes)
        .map_err(|_| FmiError::error(format!("fmuResourceLocation `{uri}` is not UTF-8")))?;
    Ok(PathBuf::from(path))
}

impl Instance {
    /// A new instance; `resources` is the decoded resources folder, if the importer gave one.
    pub fn new(name: String, resources: Option<PathBuf>) -> Self {
        let reals = variables::table()
            .iter()
            .filter(|v| matches!(v.kind, variables::Kind::Real { .. }))
            .filter_map(|v| real_start(v).map(|s| (v.vr, s)))
            .collect();
        let values = Values {
            phase: Phase::Instantiated,
            time: 0.0,
            reals,
            control_mode: 3,
            dataset: "gse".into(),
            inputs: LegInputs::default(),
        };
        let mut inst = Self { name, resources, values, leg: None };
        inst.values.inputs = inst.inputs_from_reals();
        inst
    }

    fn inputs_from_reals(&self) -> LegInputs {
        let r = |vr: u32| self.values.reals[&vr];
        LegInputs {
            stroke_m: r(vr::STROKE),
            stroke_velocity_mps: r(vr::STROKE_VELOCITY),
            stroke_acceleration_mps2: r(vr::STROKE_ACCELERATION),
            upper_velocity_z_mps: r(vr::UPPER_VELOCITY_Z),
            upper_displacement_z_m: r(vr::UPPER_DISPLACEMENT_Z),
            force_command_n: r(vr::FORCE_COMMAND),
            temperature_c: r(vr::TEMPERATURE),
        }
    }

    /// The current phase.
    pub fn phase(&self) -> Phase {
        self.values.phase
    }

    fn phase_error(&self, what: &str) -> FmiError {
        let allowed = match what.starts_with("setting parameter") {
            true => "Instantiated, Initialization",
            false => "Instantiated, Initialization, StepComplete",
        };
        FmiError::error(format!(
            "{what} is not allowed in state {:?} (allowed: [{allowed}])",
            self.values.phase
        ))
    }

    fn require(&self, call: &str, allowed: &[Phase]) -> Result<(), FmiError> {
        if allowed.contains(&self.values.phase) {
            Ok(())
        } else {
            Err(FmiError::error(format!(
                "{call} is not allowed in state {:?} (allowed: {allowed:?})",
                self.values.phase
            )))
        }
    }

    /// fmi2SetupExperiment.
    pub fn setup_experiment(&mut self, start_time: f64) -> Result<(), FmiError> {
        self.require("fmi2SetupExperiment", &[Phase::Instantiated])?;
        if !start_time.is_finite() {
            return Err(FmiError::error("fmi2SetupExperiment: startTime is not finite"));
        }
        self.values.time = start_time;
        Ok(())
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization(&mut self) -> Result<(), FmiError> {
        self.require("fmi2EnterInitializationMode", &[Phase::Instantiated])?;
        self.values.phase = Phase::Initialization;
        Ok(())
    }

    /// fmi2ExitInitializationMode: checks every parameter and builds the leg.
    pub fn exit_initialization(&mut self) -> Result<(), FmiError> {
        self.require("fmi2ExitInitializationMode", &[Phase::Initialization])?;
        self.leg = Some(self.build_leg()?);
        self.values.phase = Phase::StepComplete;
        Ok(())
    }

    fn load_dataset(&self) -> Result<DamperDataSet, FmiError> {
        let spec = self.values.dataset.as_str();
        let path = if std::path::Path::new(spec).is_absolute() {
            PathBuf::from(spec)
        } else {
            let dir = self.resources.as_ref().ok_or_else(|| {
                FmiError::error(format!("no fmuResourceLocation was given, so data set `{spec}` cannot be read from resources/"))
            })?;
            let file =
                if spec.ends_with(".toml") { spec.to_string() } else { format!("{spec}.toml") };
            dir.join(file)
        };
        let text = std::fs::read_to_string(&path).map_err(|e| {
            FmiError::error(format!("cannot read damper data set {}: {e}", path.display()))
        })?;
        DamperDataSet::from_toml(&path.display().to_string(), &text)
            .map_err(|e| FmiError::error(e.to_string()))
    }

    fn build_leg(&self) -> Result<DamperLeg, FmiError> {
        let r = |vr: u32| self.values.reals[&vr];
        let mut bounds = SlidingModeBounds::default();
        for (k, (_, _, field)) in SMC_BOUNDS.iter().enumerate() {
            *field(&mut bounds) = r(vr::SMC_BOUNDS + k as u32);
        }
        let value = ControlModeValue::try_from(self.values.control_mode).map_err(|other| {
            FmiError::error(format!(
                "control_mode = {other} is not a valid mode ({})",
                ControlModeValue::list()
            ))
        })?;
        let mode = match value {
            ControlModeValue::Off => ControlMode::Off,
            ControlModeValue::PassiveOn => ControlMode::PassiveOn,
            ControlModeValue::Skyhook => {
                ControlMode::Skyhook(Skyhook { gain_n_s_per_m: r(vr::SKYHOOK_GAIN) })
            }
            ControlModeValue::SlidingMode => {
                ControlMode::SlidingMode(SlidingMode { gain_per_s: r(vr::SMC_GAIN), bounds })
            }
            ControlModeValue::ForceCommand => ControlMode::ForceCommand,
        };
        let config = LegConfig {
            dataset: self.load_dataset()?,
            q_star_m: r(vr::Q_STAR),
            mode,
            phi_max_a: r(vr::PHI_MAX),
            coil_lag_s: r(vr::COIL_LAG),
            characterization_temperature_c: r(vr::CHARACTERIZATION_TEMPERATURE),
        };
        DamperLeg::new(config).map_err(|e| FmiError::error(e.to_string()))
    }

    fn variable(vr: u32) -> Option<&'static variables::Variable> {
        variables::by_vr(vr)
    }

    /// fmi2SetReal for one variable.
    pub fn set_real(&mut self, vr: u32, value: f64) -> Result<(), FmiError> {
        let v = Self::variable(vr)
            .filter(|v| matches!(v.kind, variables::Kind::Real { .. }))
            .ok_or_else(|| {
                FmiError::error(format!("fmi2SetReal: no Real variable has value reference {vr}"))
            })?;
        match v.causality {
            variables::Causality::Output => {
                return Err(FmiError::error(format!(
                    "fmi2SetReal: `{}` is an output and cannot be set",
                    v.name
                )));
            }
            // The message is formatted only on failure: inputs are set on every step.
            variables::Causality::Parameter => self
                .require("", &[Phase::Instantiated, Phase::Initialization])
                .map_err(|_| self.phase_error(&format!("setting parameter `{}`", v.name)))?,
            variables::Causality::Input => self
                .require("", &[Phase::Instantiated, Phase::Initialization, Phase::StepComplete])
                .map_err(|_| self.phase_error(&format!("setting input `{}`", v.name)))?,
        }
        if !value.is_finite() {
            return Err(FmiError::error(format!(
                "fmi2SetReal: `{}` = {value} is not a finite number",
                v.name
            )));
        }
        self.values.reals.insert(vr, value);
        let u = &mut self.values.inputs;
        match vr {
            vr::STROKE => u.stroke_m = value,
            vr::STROKE_VELOCITY => u.stroke_velocity_mps = value,
            vr::STROKE_ACCELERATION => u.stroke_acceleration_mps2 = value,
            vr::UPPER_VELOCITY_Z => u.upper_velocity_z_mps = value,
            vr::UPPER_DISPLACEMENT_Z => u.upper_displacement_z_m = value,
            vr::FORCE_COMMAND => u.force_command_n = value,
            vr::TEMPERATURE => u.temperature_c = value,
            _ => {}
        }
        Ok(())
    }

    fn outputs(&mut self) -> Result<LegOutputs, FmiError> {
        if self.leg.is_none() {
            // In initialization mode the outputs follow from the parameters set so far.
            self.leg = Some(self.build_leg()?);
        }
        let leg = self.leg.as_ref().expect("built above");
        leg.outputs(&self.values.inputs).map_err(|e| FmiError::error(e.to_string()))
    }

    /// fmi2GetReal for several variables; the outputs are evaluated once for the whole call.
    pub fn get_reals(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), FmiError> {
        self.require(
            "fmi2GetReal",
            &[Phase::Initialization, Phase::StepComplete, Phase::Terminated],
        )?;
        let mut outputs = None;
        for (&vr, value) in vrs.iter().zip(values.iter_mut()) {
            let v = Self::variable(vr)
                .filter(|v| matches!(v.kind, variables::Kind::Real { .. }))
                .ok_or_else(|| {
                FmiError::error(format!("fmi2GetReal: no Real variable has value reference {vr}"))
            })?;
            if v.causality != variables::Causality::Output {
                *value = self.values.reals[&vr];
                continue;
            }
            if outputs.is_none() {
                outputs = Some(self.outputs()?);
            }
            let o = outputs.as_ref().expect("set above");
            *value = match vr {
                vr::FORCE => o.force_n,
                vr::CURRENT_CMD => o.current_cmd_a,
                vr::CURRENT => o.current_a,
                vr::POWER => o.power_w,
                vr::DESIRED_FORCE => o.desired_force_n,
                _ => unreachable!("every output is listed"),
            };
        }
        Ok(())
    }

    /// fmi2SetInteger (the control-mode enumeration).
    pub fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), FmiError> {
        if vr != vr::CONTROL_MODE {
            return Err(FmiError::error(format!(
                "fmi2SetInteger: no Integer or Enumeration variable has value reference {vr}"
            )));
        }
        self.require(
            "setting parameter `control_mode`",
            &[Phase::Instantiated, Phase::Initialization],
        )?;
        if ControlModeValue::try_from(value).is_err() {
            return Err(FmiError::error(format!(
                "control_mode = {value} is not a valid mode ({})",
                ControlModeValue::list()
            )));
        }
        self.values.control_mode = value;
        self.leg = None;
        Ok(())
    }

    /// fmi2GetInteger.
    pub fn get_integer(&self, vr: u32) -> Result<i32, FmiError> {
        self.require(
            "fmi2GetInteger",
            &[Phase::Instantiated, Phase::Initialization, Phase::StepComplete, Phase::Terminated],
        )?;
        if vr == vr::CONTROL_MODE {
            Ok(self.values.control_mode)
        } else {
            Err(FmiError::error(format!(
                "fmi2GetInteger: no Integer or Enumeration variable has value reference {vr}"
            )))
        }
    }

    /// fmi2SetString (the data set).
    pub fn set_string(&mut self, vr: u32, value: &str) -> Result<(), FmiError> {
        if vr != vr::DATASET {
            return Err(FmiError::error(format!(
                "fmi2SetString: no String variable has value reference {vr}"
            )));
        }
        self.require("setting parameter `dataset`", &[Phase::Instantiated, Phase::Initialization])?;
        if value.is_empty() {
            return Err(FmiError::error("dataset must not be empty"));
        }
        self.values.dataset = value.to_string();
        self.leg = None;
        Ok(())
    }

    /// fmi2GetString.
    pub fn get_string(&self, vr: u32) -> Result<&str, FmiError> {
        if vr == vr::DATASET {
            Ok(&self.values.dataset)
        } else {
            Err(FmiError::error(format!(
                "fmi2GetString: no String variable has value reference {vr}"
            )))
        }
    }

    /// fmi2DoStep.
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), FmiError> {
        self.require("fmi2DoStep", &[Phase::StepComplete])?;
        if !(t.is_finite() && h.is_finite() && h > 0.0) {
            return Err(FmiError::error(format!(
                "fmi2DoStep: currentCommunicationPoint = {t} and communicationStepSize = {h} must be finite and the step positive"
            )));
        }
        // FMI 2.0: a step starts where the last one ended (importers accumulate their clock in
        // their own arithmetic, hence the round-off allowance).
        let now = self.values.time;
        if (t - now).abs() > 1e-9 * (1.0 + now.abs()) {
            return Err(FmiError::error(format!(
                "fmi2DoStep: currentCommunicationPoint = {t} s is not the instance's time {now} s (a step must start where the last one ended)"
            )));
        }
        let inputs = self.values.inputs;
        let leg = self.leg.as_mut().expect("built when initialization ended");
        leg.step(&inputs, h).map_err(|e| FmiError::error(format!("fmi2DoStep at t = {t}: {e}")))?;
        self.values.time = t + h;
        Ok(())
    }

    /// fmi2Terminate.
    pub fn terminate(&mut self) -> Result<(), FmiError> {
        self.require("fmi2Terminate", &[Phase::StepComplete, Phase::Initialization])?;
        self.values.phase = Phase::Terminated;
        Ok(())
    }

    /// fmi2Reset: back to the freshly instantiated state.
    pub fn reset(&mut self) {
        *self = Self::new(std::mem::take(&mut self.name), self.resources.take());
    }

    /// Time reached by the last step.
    pub fn time(&self) -> f64 {
        self.values.time
    }

    /// fmi2GetFMUstate.
    pub fn snapshot(&self) -> Snapshot {
        Snapshot { values: self.values.clone(), leg: self.leg.as_ref().map(DamperLeg::state) }
    }

    /// fmi2SetFMUstate.
    pub fn restore(&mut self, s: &Snapshot) -> Result<(), FmiError> {
        self.values = s.values.clone();
        self.leg = match s.leg {
            None => None,
            Some(state) => {
                let mut leg = self.build_leg()?;
                leg.set_state(state);
                Some(leg)
            }
        };
        Ok(())
    }
}

impl Snapshot {
    /// fmi2SerializeFMUstate: JSON, whose numbers round-trip every f64 exactly.
    pub fn to_bytes(&self) -> Vec<u8> {
        serde_json::to_vec(self).expect("a snapshot always serializes")
    }

    /// fmi2DeSerializeFMUstate.
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, FmiError> {
        serde_json::from_slice(bytes).map_err(|e| {
            FmiError::error(format!("fmi2DeSerializeFMUstate: not a state of this FMU: {e}"))
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An initialized instance reading the built-in data sets from `models/data`.
    fn ready() -> Instance {
        let data = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../models/data");
        let mut inst = Instance::new("leg".into(), Some(data));
        inst.setup_experiment(0.0).unwrap();
        inst.enter_initialization().unwrap();
        inst.exit_initialization().unwrap();
        inst
    }

    /// FMI 2.0 (fmi2DoStep): a step starts at the instance's current communication point and
    /// has a positive size; anything else is an fmi2Error naming the problem, and the
    /// instance's time does not move.
    #[test]
    fn do_step_starts_where_the_last_step_ended() {
        let mut inst = ready();
        inst.do_step(0.0, 1e-3).unwrap();
        let wrong = inst.do_step(0.5, 1e-3).unwrap_err();
        assert_eq!(wrong.severity, Severity::Error);
        assert!(wrong.message.contains("is not the instance's time"), "{}", wrong.message);
        for h in [0.0, -1e-3, f64::NAN] {
            let e = inst.do_step(1e-3, h).unwrap_err();
            assert!(e.message.contains("step positive"), "{}", e.message);
        }
        assert_eq!(inst.time(), 1e-3);
        // An importer's own clock (k · h) differs from the accumulated one by round-off only.
        for k in 1..1000 {
            inst.do_step(k as f64 * 1e-3, 1e-3).unwrap();
        }
    }
}
