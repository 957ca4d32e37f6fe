//! One suspension leg's damper unit as users deploy it: the MR damper (4.22) at its operating
//! temperature, its decentralized controller with a model characterized at another temperature
//! (3.5.3), and the coil lag (4.42). The FMU wraps exactly this type, and the co-simulation's
//! in-process mode calls it directly, so both paths share one implementation.

use crate::control::ic_box::{IcBox, IcBoxState, Sensing};
use crate::control::{ControlMode, LegCommand, LegController, sensors::LegSignals};
use crate::damper::{
    CoilLag, CurrentQuadratic, DamperDataSet, DataSetError, LumpedDamper, StrokeState,
};
use serde::{Deserialize, Serialize};

/// What the leg's sensors and the master provide at a communication point.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct LegInputs {
    /// Stroke q [m] from full extension (negative in compression).
    pub stroke_m: f64,
    /// Stroke velocity q̇ [m/s].
    pub stroke_velocity_mps: f64,
    /// Stroke acceleration q̈ [m/s²].
    pub stroke_acceleration_mps2: f64,
    /// Absolute velocity of the upper attachment along the body vertical ᴮż_d [m/s] (4.64).
    pub upper_velocity_z_mps: f64,
    /// Absolute displacement of the upper attachment along the body vertical from its static
    /// position, z [m] (Sliding Mode, 4.75).
    pub upper_displacement_z_m: f64,
    /// Desired force on the body for [`ControlMode::ForceCommand`] [N].
    pub force_command_n: f64,
    /// Operating temperature of the damper [°C].
    pub temperature_c: f64,
    /// What the IC box's accelerometer at the upper attachment d_i reads, in body axes: the
    /// specific force ᴮ(a − g) [m/s²], +g on the body vertical at rest (4.58). Only the IC box
    /// uses it.
    pub accel_body_mps2: [f64; 3],
}

impl LegInputs {
    /// The signals of ideal sensing: the inputs as given.
    pub fn signals(&self) -> LegSignals {
        LegSignals {
            stroke: StrokeState {
                q: self.stroke_m,
                q_dot: self.stroke_velocity_mps,
                q_ddot: self.stroke_acceleration_mps2,
            },
            vel_z_mps: self.upper_velocity_z_mps,
            disp_z_m: self.upper_displacement_z_m,
        }
    }

    /// The inputs' names (the FMU's input variables), in field order.
    pub const NAMES: [&'static str; 7] = [
        "stroke_m",
        "stroke_velocity_mps",
        "stroke_acceleration_mps2",
        "upper_velocity_z_mps",
        "upper_displacement_z_m",
        "force_command_n",
        "temperature_c",
    ];

    /// The inputs' values in the order of [`LegInputs::NAMES`].
    pub fn to_array(&self) -> [f64; 7] {
        [
            self.stroke_m,
            self.stroke_velocity_mps,
            self.stroke_acceleration_mps2,
            self.upper_velocity_z_mps,
            self.upper_displacement_z_m,
            self.force_command_n,
            self.temperature_c,
        ]
    }

    /// The accelerometer's inputs (the FMU's, for the IC box), in axis order.
    pub const ACCEL_NAMES: [&'static str; 3] =
        ["accel_x_body_mps2", "accel_y_body_mps2", "accel_z_body_mps2"];

    /// The first input that is NaN or infinite, by name.
    pub fn first_non_finite(&self) -> Option<&'static str> {
        // Checked on every step: the names are looked up only when a value is not finite.
        if self.to_array().iter().chain(&self.accel_body_mps2).all(|v| v.is_finite()) {
            return None;
        }
        let names = Self::NAMES.into_iter().chain(Self::ACCEL_NAMES);
        let values = self.to_array().into_iter().chain(self.accel_body_mps2);
        names.zip(values).find(|(_, v)| !v.is_finite()).map(|(n, _)| n)
    }
}

/// What the leg delivers at a communication point.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct LegOutputs {
    /// Damper force on the body along the damper axis f_d [N] (4.22).
    pub force_n: f64,
    /// Command current φ̂ held over the last step [A].
    pub current_cmd_a: f64,
    /// Actual coil current φ [A].
    pub current_a: f64,
    /// Mechanical power dissipated, −f_d q̇ [W].
    pub power_w: f64,
    /// Desired force of the control law over the last step [N] (0 for Off and Passive On).
    pub desired_force_n: f64,
}

impl LegOutputs {
    /// The outputs' names (the FMU's output variables), in field order.
    pub const NAMES: [&'static str; 5] =
        ["damper_force_n", "current_cmd_a", "current_a", "power_w", "desired_force_n"];

    /// Outputs from values in the order of [`LegOutputs::NAMES`].
    pub fn from_array(v: [f64; 5]) -> Self {
        Self {
            force_n: v[0],
            current_cmd_a: v[1],
            current_a: v[2],
            power_w: v[3],
            desired_force_n: v[4],
        }
    }
}

/// The leg's defaults: the FMU's start values, the library's defaults and the command line's. One
/// source, so that the model description, the instance and the master cannot disagree.
pub mod defaults {
    /// The damper data set: the GSE damper of 5.2, as shipped in the FMU's resources.
    pub const DATASET: &str = "gse";
    /// Static stroke q* [m] (4.22): mid-stroke of the GSE damper's 6 in (0.1524 m) stroke
    /// (5.2.1.1), where (5.10)'s spring mounting puts it.
    pub const Q_STAR_M: f64 = -0.0762;
    /// Largest coil current φ_max [A] (5.4: the power supply's limit, the GSE data set's).
    pub const PHI_MAX_A: f64 = 2.5;
    /// Coil and power-supply lag τ [s] (4.42; 25 ms from 5.4, fig. 5.15).
    pub const COIL_LAG_S: f64 = 0.025;
    /// Damper operating temperature [°C] (5.5.2: the tests ran at room temperature).
    pub const TEMPERATURE_C: f64 = 25.0;
    /// Temperature the controller's damper model is characterized at [°C] (3.5.3).
    pub const CHARACTERIZATION_TEMPERATURE_C: f64 = 50.0;
}

/// Configuration of a leg; the FMU's parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct LegConfig {
    /// The damper's data set.
    pub dataset: DamperDataSet,
    /// Static stroke q* [m].
    pub q_star_m: f64,
    /// Control law.
    pub mode: ControlMode,
    /// Largest current φ_max [A].
    pub phi_max_a: f64,
    /// Coil lag τ [s].
    pub coil_lag_s: f64,
    /// Temperature at which the controller's damper model was characterized [°C] (3.5.3).
    pub characterization_temperature_c: f64,
    /// The damper's departure from its data set; the controller's model stays nominal.
    pub scatter: crate::damper::DamperScatter,
    /// What the controller works from: exact signals or its IC box.
    pub sensing: Sensing,
}

impl LegConfig {
    /// The leg of [`defaults`] (the FMU's start values) under `mode`.
    pub fn with_defaults(mode: ControlMode) -> Result<Self, DataSetError> {
        Ok(Self {
            dataset: DamperDataSet::builtin(defaults::DATASET)?,
            q_star_m: defaults::Q_STAR_M,
            mode,
            phi_max_a: defaults::PHI_MAX_A,
            coil_lag_s: defaults::COIL_LAG_S,
            characterization_temperature_c: defaults::CHARACTERIZATION_TEMPERATURE_C,
            scatter: crate::damper::DamperScatter::NOMINAL,
            sensing: Sensing::Ideal,
        })
    }
}

/// The dynamic state of a leg, for FMU state snapshots (get/set/serialize FMU state).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LegState {
    /// Actual coil current φ [A].
    pub current_a: f64,
    /// Command current of the last step [A].
    pub current_cmd_a: f64,
    /// Desired force of the last step [N].
    pub desired_force_n: f64,
    /// λ1⁻, λ2⁻ of the inverse model (4.54).
    pub lambda_prev: (f64, f64),
    /// The IC box's clock, estimator and noise stream (none with ideal sensing).
    #[serde(default)]
    pub ic_box: Option<IcBoxState>,
}

/// One leg: damper, controller and coil lag.
///
/// ```
/// use models::leg::{DamperLeg, LegConfig, LegInputs};
/// use models::control::{ControlMode, Skyhook};
/// let cfg = LegConfig::with_defaults(ControlMode::Skyhook(Skyhook::default())).unwrap();
/// let mut leg = DamperLeg::new(cfg).unwrap();
/// let u = LegInputs { stroke_m: -0.0762, stroke_velocity_mps: 0.05, upper_velocity_z_mps: 0.05, temperature_c: 25.0, ..Default::default() };
/// leg.step(&u, 1e-3).unwrap();
/// assert!(leg.outputs(&u).unwrap().current_a > 0.0);
/// ```
#[derive(Debug, Clone)]
pub struct DamperLeg {
    config: LegConfig,
    controller: LegController,
    lag: CoilLag,
    ic_box: Option<IcBox>,
    state: LegState,
    plant_cache: std::cell::Cell<Option<(f64, CurrentQuadratic)>>,
}

/// Errors of a leg.
#[derive(Debug, thiserror::Error)]
pub enum LegError {
    /// A parameter is out of range.
    #[error("parameter `{name}` = {value} is invalid: {reason}")]
    Parameter {
        /// Parameter name.
        name: &'static str,
        /// Its value.
        value: f64,
        /// Why it is invalid.
        reason: &'static str,
    },
    /// An input is NaN or infinite.
    #[error("input `{0}` is not a finite number")]
    NonFiniteInput(&'static str),
    /// A data-set problem, e.g. a temperature outside the characterized range.
    #[error(transparent)]
    DataSet(#[from] DataSetError),
}

impl DamperLeg {
    /// A leg at rest with zero current, after checking every parameter.
    pub fn new(config: LegConfig) -> Result<Self, LegError> {
        let check = |name, value: f64, ok: bool, reason| {
            if ok && value.is_finite() {
                Ok(())
            } else {
                Err(LegError::Parameter { name, value, reason })
            }
        };
        check("phi_max_a", config.phi_max_a, config.phi_max_a > 0.0, "must be positive")?;
        check(
            "coil_lag_s",
            config.coil_lag_s,
            config.coil_lag_s >= 0.0,
            "must be zero or positive",
        )?;
        let stroke = config.dataset.stroke_m;
        check(
            "q_star_m",
            config.q_star_m,
            (-stroke..=0.0).contains(&config.q_star_m),
            "must lie within the stroke, between -stroke_m and 0",
        )?;
        match config.mode {
            ControlMode::Skyhook(s) => check(
                "skyhook_gain_n_s_per_m",
                s.gain_n_s_per_m,
                s.gain_n_s_per_m >= 0.0,
                "must not be negative",
            )?,
            ControlMode::SlidingMode(s) => {
                check(
                    "smc_gain_per_s",
                    s.gain_per_s,
                    s.gain_per_s > 0.0,
                    "must be positive (4.75)",
                )?;
                if s.bounds.check().is_err() {
                    return Err(LegError::Parameter {
                        name: "smc bounds",
                        value: s.bounds.mu,
                        reason: "violate (4.83)-(4.87)",
                    });
                }
            }
            _ => {}
        }
        let ic_box = match config.sensing {
            Sensing::Ideal => None,
            Sensing::IcBox(spec) => {
                spec.check().map_err(|(name, value, reason)| LegError::Parameter {
                    name,
                    value,
                    reason,
                })?;
                Some(IcBox::new(spec))
            }
        };
        let model = config.dataset.model_at(config.characterization_temperature_c)?;
        let controller = LegController::new(
            config.mode,
            LumpedDamper::new(model, config.q_star_m),
            config.phi_max_a,
        );
        let state = LegState {
            current_a: 0.0,
            current_cmd_a: 0.0,
            desired_force_n: 0.0,
            lambda_prev: controller.lambda_prev(),
            ic_box: None,
        };
        Ok(Self {
            lag: CoilLag::new(config.coil_lag_s, 0.0),
            ic_box,
            controller,
            config,
            state,
            plant_cache: std::cell::Cell::new(None),
        })
    }

    /// The configuration.
    pub fn config(&self) -> &LegConfig {
        &self.config
    }

    fn plant(&self, temperature_c: f64) -> Result<LumpedDamper, LegError> {
        let model = match self.plant_cache.get() {
            Some((t, m)) if t == temperature_c => m,
            _ => {
                let m =
                    self.config.dataset.model_at(temperature_c)?.scattered(&self.config.scatter);
                self.plant_cache.set(Some((temperature_c, m)));
                m
            }
        };
        Ok(LumpedDamper::new(model, self.config.q_star_m))
    }

    /// Outputs at the current communication point for inputs `u` (direct feedthrough): the force
    /// of the damper at `u`'s stroke state and temperature with the actual current.
    pub fn outputs(&self, u: &LegInputs) -> Result<LegOutputs, LegError> {
        if let Some(name) = u.first_non_finite() {
            return Err(LegError::NonFiniteInput(name));
        }
        let s = u.signals().stroke;
        let plant = self.plant(u.temperature_c)?;
        let force_n = plant.force_on_body(&s, self.lag.current());
        Ok(LegOutputs {
            force_n,
            current_cmd_a: self.state.current_cmd_a,
            current_a: self.lag.current(),
            power_w: -force_n * s.q_dot,
            desired_force_n: self.state.desired_force_n,
        })
    }

    /// One communication step of length `h` [s]: the controller turns `u` into a command current
    /// held over the step, and the coil lag advances exactly (4.42).
    pub fn step(&mut self, u: &LegInputs, h: f64) -> Result<(), LegError> {
        if let Some(name) = u.first_non_finite() {
            return Err(LegError::NonFiniteInput(name));
        }
        if !(h.is_finite() && h >= 0.0) {
            return Err(LegError::Parameter {
                name: "communicationStepSize",
                value: h,
                reason: "must be finite and not negative",
            });
        }
        // The operating temperature must lie in the data set's range even though only the
        // outputs use it: a bad input is reported at the step that receives it.
        self.plant(u.temperature_c)?;
        let (current_cmd_a, desired_force_n) = match self.command(u, h)? {
            Some(cmd) => (cmd.current_cmd_a, cmd.desired_force_n.unwrap_or(0.0)),
            // No sample in this step: the box holds its last command.
            None => (self.state.current_cmd_a, self.state.desired_force_n),
        };
        self.lag.step(current_cmd_a, h);
        self.state = LegState {
            current_a: self.lag.current(),
            current_cmd_a,
            desired_force_n,
            lambda_prev: self.controller.lambda_prev(),
            ic_box: None,
        };
        Ok(())
    }

    /// The controller's decision for the step from `u`: from the exact signals every step, or
    /// from the IC box at each of its samples in the step (the last one holds; none when no
    /// sample falls in the step), its current through the box's converter.
    fn command(&mut self, u: &LegInputs, h: f64) -> Result<Option<LegCommand>, LegError> {
        let Some(ic_box) = &mut self.ic_box else {
            return Ok(Some(self.controller.command(&u.signals(), u.force_command_n)));
        };
        let samples = ic_box.samples_in(h).ok_or(LegError::Parameter {
            name: "communicationStepSize",
            value: h,
            reason: "holds more IC-box samples than one step may (models::control::ic_box::MAX_SAMPLES_PER_STEP)",
        })?;
        let mut last = None;
        for _ in 0..samples {
            let signals = ic_box.sample(u);
            let mut cmd = self.controller.command(&signals, u.force_command_n);
            cmd.current_cmd_a = ic_box.convert_current(cmd.current_cmd_a, self.config.phi_max_a);
            last = Some(cmd);
        }
        Ok(last)
    }

    /// The dynamic state, for snapshots.
    pub fn state(&self) -> LegState {
        // The box's state is taken when asked for, not copied on every step.
        LegState { ic_box: self.ic_box.as_ref().map(IcBox::state), ..self.state }
    }

    /// Restores a snapshot taken with [`DamperLeg::state`].
    pub fn set_state(&mut self, s: LegState) {
        self.state = LegState { ic_box: None, ..s };
        self.lag.set_current(s.current_a);
        self.controller.set_lambda_prev(s.lambda_prev);
        if let (Some(ic_box), Some(box_state)) = (&mut self.ic_box, s.ic_box) {
            ic_box.set_state(box_state);
        }
    }
}
