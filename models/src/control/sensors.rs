//! The signals controllers work from, and the estimators that derive them from raw hardware
//! measurements: the decentralized suite η_i (4.58) and the centralized suite η (4.89).

use crate::damper::StrokeState;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// What a leg controller knows at one step (4.58 after integration and differentiation).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct LegSignals {
    /// Damper stroke, its velocity and acceleration (from the stroke sensor).
    pub stroke: StrokeState,
    /// Absolute velocity of the upper attachment point d_i along the body vertical b̂₃,
    /// `ᴮż_di` [m/s] (integrated accelerometer).
    pub vel_z_mps: f64,
    /// Absolute displacement of d_i along the body vertical from its static position, z [m]
    /// (integrated twice; used by Sliding Mode, 4.75).
    pub disp_z_m: f64,
}

/// The decentralized sensor suite η_i of (4.58): a tri-axial accelerometer fixed at d_i in the
/// body frame and the damper's stroke sensor.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct LegMeasurement {
    /// `ᴮẍ_di` [m/s²], body-frame acceleration at d_i, gravity removed.
    pub accel_body_mps2: [f64; 3],
    /// Stroke q [m].
    pub stroke_m: f64,
}

/// Leaky trapezoidal integrator: a first-order high-pass below `corner_hz` removes the drift a
/// pure integral of a measured acceleration accumulates (4.3.2): its transfer is 1/(s + ω_c),
/// the integral 1/s behind the high-pass s/(s + ω_c).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub(crate) struct LeakyIntegrator {
    leak: f64,
    last_input: Option<f64>,
    value: f64,
}

impl LeakyIntegrator {
    pub(crate) fn new(dt: f64, corner_hz: f64) -> Self {
        Self { leak: (-2.0 * PI * corner_hz * dt).exp(), last_input: None, value: 0.0 }
    }

    pub(crate) fn step(&mut self, input: f64, dt: f64) -> f64 {
        // The first sample only sets the starting point: the estimator starts from rest there.
        if let Some(last) = self.last_input {
            self.value = self.leak * self.value + 0.5 * dt * (input + last);
        }
        self.last_input = Some(input);
        self.value
    }
}

/// Filtered backward difference: the derivative s behind a first-order low-pass at
/// `corner_hz`, ω_f/(s + ω_f), which keeps a quantized signal's steps from reaching the control
/// law as spikes (an infinite corner is the plain difference).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub(crate) struct FilteredDerivative {
    pole: f64,
    last_input: Option<f64>,
    value: f64,
}

impl FilteredDerivative {
    pub(crate) fn new(dt: f64, corner_hz: f64) -> Self {
        Self { pole: (-2.0 * PI * corner_hz * dt).exp(), last_input: None, value: 0.0 }
    }

    pub(crate) fn step(&mut self, input: f64, dt: f64) -> f64 {
        // The first sample only sets the starting point: the signal starts from rest there.
        if let Some(last) = self.last_input {
            self.value = self.pole * self.value + (1.0 - self.pole) * (input - last) / dt;
        }
        self.last_input = Some(input);
        self.value
    }
}

/// Derives [`LegSignals`] from [`LegMeasurement`]s sampled every `dt`: the vertical acceleration is
/// integrated (velocity, displacement) and the stroke differentiated (velocity, acceleration), as
/// 4.3.1 describes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LegEstimator {
    dt: f64,
    velocity: LeakyIntegrator,
    displacement: LeakyIntegrator,
    stroke_rate: FilteredDerivative,
    stroke_acceleration: FilteredDerivative,
}

impl LegEstimator {
    /// An estimator for sample period `dt` [s] whose integrators reject drift below
    /// `highpass_hz` [Hz] (0: pure integration) and whose stroke differences are plain. It
    /// starts from rest.
    pub fn new(dt: f64, highpass_hz: f64) -> Self {
        Self::filtered(dt, highpass_hz, f64::INFINITY)
    }

    /// As [`LegEstimator::new`], the stroke's differences low-passed at `derivative_corner_hz`
    /// [Hz] (infinite: plain differences).
    pub fn filtered(dt: f64, highpass_hz: f64, derivative_corner_hz: f64) -> Self {
        Self {
            dt,
            velocity: LeakyIntegrator::new(dt, highpass_hz),
            displacement: LeakyIntegrator::new(dt, highpass_hz),
            stroke_rate: FilteredDerivative::new(dt, derivative_corner_hz),
            stroke_acceleration: FilteredDerivative::new(dt, derivative_corner_hz),
        }
    }

    /// Starts the estimator at `m` in the state `s` (instead of from rest): its integrators and
    /// differences continue from `s`'s velocities and displacement. Returns `s` with the
    /// measured stroke.
    pub fn start_at(&mut self, m: &LegMeasurement, s: &LegSignals) -> LegSignals {
        self.velocity = LeakyIntegrator {
            last_input: Some(m.accel_body_mps2[2]),
            value: s.vel_z_mps,
            ..self.velocity
        };
        self.displacement = LeakyIntegrator {
            last_input: Some(s.vel_z_mps),
            value: s.disp_z_m,
            ..self.displacement
        };
        self.stroke_rate = FilteredDerivative {
            last_input: Some(m.stroke_m),
            value: s.stroke.q_dot,
            ..self.stroke_rate
        };
        self.stroke_acceleration = FilteredDerivative {
            last_input: Some(s.stroke.q_dot),
            value: s.stroke.q_ddot,
            ..self.stroke_acceleration
        };
        LegSignals { stroke: StrokeState { q: m.stroke_m, ..s.stroke }, ..*s }
    }

    /// Processes one sample and returns the signals for this step.
    pub fn update(&mut self, m: &LegMeasurement) -> LegSignals {
        let dt = self.dt;
        let vel_z_mps = self.velocity.step(m.accel_body_mps2[2], dt);
        let disp_z_m = self.displacement.step(vel_z_mps, dt);
        let q = m.stroke_m;
        let q_dot = self.stroke_rate.step(q, dt);
        let q_ddot = self.stroke_acceleration.step(q_dot, dt);
        LegSignals { stroke: StrokeState { q, q_dot, q_ddot }, vel_z_mps, disp_z_m }
    }
}

/// What a centralized controller knows at one step (4.90): the generalized velocity of the body
/// and the stroke velocities.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct CentralSignals {
    /// `ᴼẋ̄` = [ẋ, ẏ, ż, φ̇, θ̇, ψ̇] at the CG [m/s, rad/s].
    pub velocity: [f64; 6],
    /// Stroke velocity of each damper [m/s].
    pub q_dot: Vec<f64>,
}

/// The centralized sensor suite η of (4.89): accelerometer and gyroscope at the CG, and every
/// damper's stroke.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct BodyMeasurement {
    /// `ᴮẍ_t` [m/s²] at the CG, gravity removed.
    pub accel_cg_mps2: [f64; 3],
    /// `ᴮẋ_r` [rad/s] from the gyroscope.
    pub gyro_radps: [f64; 3],
    /// Stroke of each damper [m].
    pub strokes_m: Vec<f64>,
}

/// Derives [`CentralSignals`] from [`BodyMeasurement`]s: integrates the CG acceleration, takes
/// the gyroscope rates directly (small angles, 4.3.2) and differentiates each stroke.
#[derive(Debug, Clone, PartialEq)]
pub struct CentralEstimator {
    dt: f64,
    translation: [LeakyIntegrator; 3],
    last_q: Option<Vec<f64>>,
}

impl CentralEstimator {
    /// An estimator for sample period `dt` [s] rejecting drift below `highpass_hz` [Hz].
    pub fn new(dt: f64, highpass_hz: f64) -> Self {
        Self { dt, translation: [LeakyIntegrator::new(dt, highpass_hz); 3], last_q: None }
    }

    /// Processes one sample and returns the signals for this step.
    pub fn update(&mut self, m: &BodyMeasurement) -> CentralSignals {
        let mut velocity = [0.0; 6];
        for (k, integ) in self.translation.iter_mut().enumerate() {
            velocity[k] = integ.step(m.accel_cg_mps2[k], self.dt);
        }
        velocity[3..].copy_from_slice(&m.gyro_radps);
        let q_dot = match &self.last_q {
            Some(last) => m.strokes_m.iter().zip(last).map(|(q, l)| (q - l) / self.dt).collect(),
            None => vec![0.0; m.strokes_m.len()],
        };
        self.last_q = Some(m.strokes_m.clone());
        CentralSignals { velocity, q_dot }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Integrating a sampled sinusoidal acceleration and differentiating a sampled stroke must
    /// recover the analytic velocity, displacement and stroke rates (exact calculus, O(h²)).
    #[test]
    fn estimator_recovers_harmonic_motion() {
        let (dt, w, amp) = (1e-4, 2.0 * PI * 2.0, 0.01);
        let mut est = LegEstimator::new(dt, 0.0);
        let mut last = LegSignals::default();
        let n = 5000; // a whole number of periods
        for k in 0..=n {
            let t = k as f64 * dt;
            // z = amp (1 − cos wt) starts at rest: ż = amp w sin wt, z̈ = amp w² cos wt.
            let m = LegMeasurement {
                accel_body_mps2: [0.0, 0.0, amp * w * w * (w * t).cos()],
                stroke_m: amp * (1.0 - (w * t).cos()),
            };
            last = est.update(&m);
        }
        let t = n as f64 * dt;
        assert!((last.vel_z_mps - amp * w * (w * t).sin()).abs() < 1e-5);
        assert!((last.disp_z_m - amp * (1.0 - (w * t).cos())).abs() < 1e-6);
        assert!((last.stroke.q_dot - amp * w * (w * t).sin()).abs() < amp * w * w * dt);
        assert!((last.stroke.q_ddot - amp * w * w * (w * t).cos()).abs() < 1e-2);
    }
}
