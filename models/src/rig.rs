//! The damper test rig of 2.3 and 5.2.1.2: the lower end held still, the upper end stroked
//! vertically as q(t) = q* + X sin(2π f t), the damper at a constant current or under a leg
//! control law. Built on [`DamperLeg`], the unit the FMU wraps, so the rig exercises the same
//! damper, controller and coil lag (4.42) as every co-simulation.

use crate::control::ControlMode;
use crate::damper::{DamperDataSet, LumpedDamper};
use crate::leg::{DamperLeg, LegConfig, LegError, LegInputs, LegState};
use serde::Serialize;
use std::f64::consts::PI;

/// The imposed stroke: amplitude X [m] and frequency f [Hz] about the static stroke q* [m].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigStroke {
    /// Amplitude X [m].
    pub amplitude_m: f64,
    /// Frequency f [Hz].
    pub frequency_hz: f64,
    /// Static stroke q* [m] (negative, from full extension).
    pub q_star_m: f64,
}

impl RigStroke {
    /// Angular frequency ω [rad/s].
    pub fn omega(&self) -> f64 {
        2.0 * PI * self.frequency_hz
    }
}

/// What drives the coil.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RigDrive {
    /// A constant command current [A], settled from the start.
    Constant(f64),
    /// A leg control law; the rig's upper end moves with the stroke, so the absolute velocity
    /// the law sees is the stroke velocity.
    Law(ControlMode),
}

/// One sample of a rig run (the CSV row of `mrsim damper`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RigSample {
    /// Time [s].
    pub time_s: f64,
    /// Stroke q [m].
    pub stroke_m: f64,
    /// Stroke velocity q̇ [m/s].
    pub velocity_mps: f64,
    /// Force the damper resists the stroke with, bias removed as in 2.3 (2.16, 5.5) [N].
    pub force_n: f64,
    /// Command current [A].
    pub current_cmd_a: f64,
    /// Actual current after the lag (4.42) [A].
    pub current_a: f64,
    /// Stroke acceleration q̈ [m/s²].
    pub acceleration_mps2: f64,
    /// Damper force on the body f_d (4.22), static gas force included [N].
    pub force_on_body_n: f64,
    /// Desired force of the control law [N], none at a constant current or for Off/On.
    pub desired_force_n: Option<f64>,
}

/// A damper on the test rig.
#[derive(Debug, Clone)]
pub struct Rig {
    leg: DamperLeg,
    /// The damper at the operating temperature, for the bias (rest force) of 2.3.
    plant: LumpedDamper,
    stroke: RigStroke,
    drive: RigDrive,
    temperature_c: f64,
}

impl Rig {
    /// The damper of `dataset` at `temperature_c`, its controller characterized at
    /// `characterization_c` (3.5.3), under `drive` on `stroke`.
    pub fn new(
        dataset: &DamperDataSet,
        stroke: RigStroke,
        drive: RigDrive,
        temperature_c: f64,
        characterization_c: f64,
    ) -> Result<Self, LegError> {
        // A constant current is Passive On at that current (Off at zero), settled from the
        // start: the rig's characterization records were taken at a held current.
        let (mode, phi_max_a) = match drive {
            RigDrive::Constant(c) if c > 0.0 => (ControlMode::PassiveOn, c),
            RigDrive::Constant(_) => (ControlMode::Off, dataset.phi_max_a),
            RigDrive::Law(mode) => (mode, dataset.phi_max_a),
        };
        let mut leg = DamperLeg::new(LegConfig {
            dataset: dataset.clone(),
            q_star_m: stroke.q_star_m,
            mode,
            phi_max_a,
            coil_lag_s: dataset.coil_lag_s,
            characterization_temperature_c: characterization_c,
            scatter: crate::damper::DamperScatter::NOMINAL,
            sensing: crate::control::ic_box::Sensing::Ideal,
        })?;
        if let RigDrive::Constant(c) = drive {
            let settled = LegState { current_a: c, current_cmd_a: c, ..leg.state() };
            leg.set_state(settled);
        }
        let plant = LumpedDamper::new(dataset.model_at(temperature_c)?, stroke.q_star_m);
        Ok(Self { leg, plant, stroke, drive, temperature_c })
    }

    /// The leg's inputs at time `t`: the imposed stroke, the upper end moving with it.
    fn inputs(&self, t: f64) -> LegInputs {
        let (x, w) = (self.stroke.amplitude_m, self.stroke.omega());
        let (d, v, a) = (x * (w * t).sin(), x * w * (w * t).cos(), -x * w * w * (w * t).sin());
        LegInputs {
            stroke_m: self.stroke.q_star_m + d,
            stroke_velocity_mps: v,
            stroke_acceleration_mps2: a,
            upper_velocity_z_mps: v,
            upper_displacement_z_m: d,
            force_command_n: 0.0,
            temperature_c: self.temperature_c,
            accel_body_mps2: [0.0, 0.0, crate::units::G + a],
        }
    }

    /// Strokes the damper for `cycles` cycles of `steps_per_cycle` steps and returns every
    /// sample, the first at t = 0 and the last at the end of the last cycle. The force at each
    /// instant uses the current reached so far; the command then acts over the following step
    /// (zero-order hold, exact lag 4.42).
    pub fn run(
        &mut self,
        cycles: usize,
        steps_per_cycle: usize,
    ) -> Result<Vec<RigSample>, LegError> {
        let dt = 1.0 / (self.stroke.frequency_hz * steps_per_cycle as f64);
        let total = cycles * steps_per_cycle;
        let mut samples = Vec::with_capacity(total + 1);
        for k in 0..=total {
            let t = k as f64 * dt;
            let u = self.inputs(t);
            let out = self.leg.outputs(&u)?;
            self.leg.step(&u, dt)?;
            let state = self.leg.state();
            let desired = match (self.drive, state.desired_force_n) {
                (RigDrive::Law(ControlMode::Skyhook(_) | ControlMode::SlidingMode(_)), f) => {
                    Some(f)
                }
                _ => None,
            };
            samples.push(RigSample {
                time_s: t,
                stroke_m: u.stroke_m,
                velocity_mps: u.stroke_velocity_mps,
                force_n: -(out.force_n - self.plant.rest_force(out.current_a)),
                current_cmd_a: state.current_cmd_a,
                current_a: out.current_a,
                acceleration_mps2: u.stroke_acceleration_mps2,
                force_on_body_n: out.force_n,
                desired_force_n: desired,
            });
        }
        Ok(samples)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn gse() -> DamperDataSet {
        DamperDataSet::builtin("gse").unwrap()
    }

    fn stroke() -> RigStroke {
        RigStroke { amplitude_m: 0.00635, frequency_hz: 2.0, q_star_m: -0.0762 }
    }

    /// A constant current is held from the start (the characterization records of 5.2.1.2):
    /// the actual current equals the command on every sample, with no lag transient (4.42).
    #[test]
    fn a_constant_current_is_settled_from_the_start() {
        let mut rig = Rig::new(&gse(), stroke(), RigDrive::Constant(1.5), 25.0, 50.0).unwrap();
        for s in rig.run(2, 400).unwrap() {
            assert_eq!((s.current_a, s.current_cmd_a, s.desired_force_n), (1.5, 1.5, None));
        }
    }

    /// Passive On starts at 0 A and, through the coil lag (4.42), reaches the force of a held
    /// φ_max: after twenty time constants the two rigs' forces agree to round-off.
    #[test]
    fn passive_on_settles_to_the_held_maximum_current() {
        let set = gse();
        let mut on =
            Rig::new(&set, stroke(), RigDrive::Law(ControlMode::PassiveOn), 25.0, 50.0).unwrap();
        let mut held =
            Rig::new(&set, stroke(), RigDrive::Constant(set.phi_max_a), 25.0, 50.0).unwrap();
        let (a, b) = (on.run(2, 1000).unwrap(), held.run(2, 1000).unwrap());
        assert_eq!(a[0].current_a, 0.0);
        let settled = (20.0 * set.coil_lag_s * 2.0 * 1000.0) as usize;
        for (x, y) in a[settled..].iter().zip(&b[settled..]) {
            assert!((x.force_n - y.force_n).abs() <= 1e-6 * y.force_n.abs().max(1.0));
        }
    }

    /// The bias of 2.3: at q* and rest, the rig's force (static gas force removed) is zero.
    #[test]
    fn the_rig_force_has_no_bias_at_rest() {
        let still = RigStroke { amplitude_m: 0.0, ..stroke() };
        let mut rig = Rig::new(&gse(), still, RigDrive::Constant(2.0), 25.0, 50.0).unwrap();
        let s = rig.run(1, 100).unwrap();
        assert!(s.iter().all(|s| s.force_n.abs() < 1e-9 && s.force_on_body_n != 0.0));
    }
}
