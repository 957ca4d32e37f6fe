//! One leg's decentralized controller: a control law, the controller's own damper model (at its
//! characterization temperature, 3.5.3) and the inverse model that turns force into current.

use super::{Skyhook, SlidingMode, sensors::LegSignals};
use crate::damper::{InverseOutcome, LumpedDamper};
use serde::{Deserialize, Serialize};

/// The control law a leg runs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum ControlMode {
    /// Control Off: 0 A, the passive field-off damper (5.4).
    Off,
    /// Passive On: φ_max at all times.
    PassiveOn,
    /// Decentralized Skyhook (4.64–4.65).
    Skyhook(Skyhook),
    /// Decentralized Sliding Mode (4.79, 4.88).
    SlidingMode(SlidingMode),
    /// A desired force given from outside, e.g. by a centralized controller (4.110); the leg only
    /// inverts it.
    ForceCommand,
}

/// What a leg controller decided at one step.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LegCommand {
    /// Desired force on the body [N] (None for Off and Passive On, which command a current).
    pub desired_force_n: Option<f64>,
    /// Command current φ̂ [A].
    pub current_cmd_a: f64,
    /// How the inverse model met the request (None without a desired force).
    pub outcome: Option<InverseOutcome>,
}

/// A decentralized leg controller (4.3.1): law, model and the previous step's λ1, λ2 (4.54).
///
/// ```
/// use models::control::{ControlMode, LegController, Skyhook, sensors::LegSignals};
/// use models::damper::{DamperDataSet, LumpedDamper, StrokeState};
/// let gse = DamperDataSet::builtin("gse").unwrap();
/// let model = LumpedDamper::new(gse.model_at(25.0).unwrap(), -0.0762);
/// let mut leg = LegController::new(ControlMode::Skyhook(Skyhook::default()), model, gse.phi_max_a);
/// let s = LegSignals { stroke: StrokeState { q: -0.0762, q_dot: 0.02, q_ddot: 0.0 }, vel_z_mps: 0.05, disp_z_m: 0.0 };
/// let cmd = leg.command(&s, 0.0);
/// assert!(cmd.current_cmd_a > 0.0 && cmd.current_cmd_a <= 2.5);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LegController {
    /// The law.
    pub mode: ControlMode,
    /// The controller's model of its damper (at the characterization temperature).
    pub model: LumpedDamper,
    /// Largest current φ_max [A].
    pub phi_max: f64,
    lambda_prev: (f64, f64),
}

impl LegController {
    /// A controller running `mode` with its damper model `model` and current limit `phi_max`.
    pub fn new(mode: ControlMode, model: LumpedDamper, phi_max: f64) -> Self {
        let p0 = model.model.at(0.0);
        Self { mode, model, phi_max, lambda_prev: (p0.lambda1, p0.lambda2) }
    }

    /// λ1, λ2 of the previous step's command, used by the inverse model (4.54).
    pub fn lambda_prev(&self) -> (f64, f64) {
        self.lambda_prev
    }

    /// Restores λ1⁻, λ2⁻ (for state snapshots).
    pub fn set_lambda_prev(&mut self, lambda_prev: (f64, f64)) {
        self.lambda_prev = lambda_prev;
    }

    /// The desired force of the law [N]; `force_command` is used only in
    /// [`ControlMode::ForceCommand`].
    pub fn desired_force(&self, s: &LegSignals, force_command: f64) -> Option<f64> {
        match self.mode {
            ControlMode::Off | ControlMode::PassiveOn => None,
            ControlMode::Skyhook(sky) => Some(sky.desired_force(s)),
            ControlMode::SlidingMode(smc) => Some(smc.desired_force(s, self.model.q_star)),
            ControlMode::ForceCommand => Some(force_command),
        }
    }

    /// The static force on the body at rest at q* and zero field, `f0 − k_d q*` of (4.22) [N]:
    /// the part of the damper force the springs balance at equilibrium (5.8).
    pub fn static_force(&self) -> f64 {
        self.model.rest_force(0.0)
    }

    /// One control step: desired force, then command current through (4.53–4.56).
    ///
    /// The laws (4.64, 4.79) give the force *about static equilibrium*, so the inverse model is
    /// asked for `f̂ + static_force()`. Read literally, (4.51) would equate f̂ to the whole model
    /// force, and a clipped request f̂ = 0 would then drive current to cancel the static gas
    /// force f0 − k_d q*; 3.5.1 instead reports that at high frequency the clipped controller
    /// "commands nearly zero current, similar to the passive system", which is what this reading
    /// gives.
    pub fn command(&mut self, s: &LegSignals, force_command: f64) -> LegCommand {
        let desired = self.desired_force(s, force_command);
        let (current_cmd_a, outcome) = match (self.mode, desired) {
            (ControlMode::PassiveOn, _) => (self.phi_max, None),
            (_, None) => (0.0, None),
            (_, Some(f)) => {
                let total = f + self.static_force();
                let sol =
                    self.model.command_current(total, &s.stroke, self.lambda_prev, self.phi_max);
                (sol.current_a, Some(sol.outcome))
            }
        };
        let p = self.model.model.at(current_cmd_a);
        self.lambda_prev = (p.lambda1, p.lambda2);
        LegCommand { desired_force_n: desired, current_cmd_a, outcome }
    }
}
