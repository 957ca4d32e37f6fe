//! The single-DOF MR seat suspension of chapter 3 under steady-state harmonic floor motion:
//! m ẍ = f_k + f_d + f_g (3.1) with the coil spring f_k = −k_a q (3.2), the damper (3.4) and
//! gravity (3.3), q = x − w. Transmissibility (3.12 for the linear case) and the equivalent
//! damping ratio (3.15)–(3.17) are measured on the steady-state cycle, which is detected, not
//! assumed.

pub mod study;

pub use study::{SeatCase, SeatControl, SeatStudy, SeatStudyError};

use crate::control::{ControlMode, LegController, Skyhook, sensors::LegSignals};
use crate::damper::{CoilLag, CurrentQuadratic, LumpedDamper, StrokeState};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// The three occupants of 3.4.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum Occupant {
    /// 5th percentile female, 46.5 kg.
    #[cfg_attr(feature = "clap", value(name = "5th-female"))]
    Female5th,
    /// 50th percentile male, 77.5 kg.
    #[cfg_attr(feature = "clap", value(name = "50th-male"))]
    Male50th,
    /// 95th percentile male, 96.0 kg.
    #[cfg_attr(feature = "clap", value(name = "95th-male"))]
    Male95th,
}

impl Occupant {
    /// Body mass [kg] (3.4).
    pub fn body_mass_kg(self) -> f64 {
        match self {
            Self::Female5th => 46.5,
            Self::Male50th => 77.5,
            Self::Male95th => 96.0,
        }
    }

    /// Sprung mass [kg]: 71 % of the body (29 % is carried by the floor through the legs) plus
    /// 11.4 kg of worn equipment and a 2.3 kg helmet (3.4).
    pub fn sprung_mass_kg(self) -> f64 {
        0.71 * self.body_mass_kg() + 11.4 + 2.3
    }

    /// Short name for tables.
    pub fn name(self) -> &'static str {
        match self {
            Self::Female5th => "5th female",
            Self::Male50th => "50th male",
            Self::Male95th => "95th male",
        }
    }
}

/// The seat: sprung mass, spring, damper models and controller.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeatModel {
    /// Sprung mass m [kg].
    pub mass_kg: f64,
    /// Coil-spring axial stiffness k_a [N/m] (55 kN/m, 3.4.1).
    pub k_a: f64,
    /// The damper at the operating temperature.
    pub plant: CurrentQuadratic,
    /// The controller's damper model (characterization temperature, 3.5.3).
    pub controller_model: CurrentQuadratic,
    /// None for Control Off, or the Skyhook gain C_sky [N s/m] (3.5).
    pub skyhook_gain: Option<f64>,
    /// Largest current [A].
    pub phi_max_a: f64,
    /// Coil lag τ [s].
    pub coil_lag_s: f64,
    /// Keep the damper's seal friction (the zero-field yield force); without it the passive
    /// damper is purely viscous (fig. 3.12).
    pub friction: bool,
}

/// Steady-state response at one frequency.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HarmonicResponse {
    /// Excitation frequency [Hz].
    pub frequency_hz: f64,
    /// |ẍ| / |ẅ| over the steady cycle.
    pub transmissibility: f64,
    /// ζ_eq of (3.17).
    pub zeta_eq: f64,
    /// RMS actual current over the steady cycle [A] (fig. 3.16).
    pub rms_current_a: f64,
    /// Cycles simulated until the response repeated.
    pub cycles: usize,
}

/// Relative change of the cycle RMS acceleration below which a cycle counts as repeating; two
/// repeats in a row mark the steady state.
pub const STEADY_TOLERANCE: f64 = 1e-3;

/// Base velocity amplitude |ẇ| held constant over frequency (3.4.2).
pub const BASE_VELOCITY_MPS: f64 = 0.5;

/// The seat's coil-spring axial stiffness k_a [N/m] (3.4.1: 55 kN/m).
pub const SPRING_K_A_N_PER_M: f64 = 55e3;

fn without_friction(mut m: CurrentQuadratic) -> CurrentQuadratic {
    // f_y is the fourth-from-last parameter (index 4): remove its constant (zero-field) term.
    m.coefficients[4][0] = 0.0;
    m
}

impl SeatModel {
    /// The seat of chapter 3 for `occupant` on the 55 kN/m spring (3.4.1) with the damper of
    /// `dataset` at `temperature_c`, its controller's model characterized at
    /// `characterization_c` (3.5.3); Skyhook at ζ = 1 when `skyhook` (3.4.2), else Control Off.
    pub fn for_occupant(
        occupant: Occupant,
        dataset: &crate::damper::DamperDataSet,
        temperature_c: f64,
        characterization_c: f64,
        skyhook: bool,
        friction: bool,
    ) -> Result<Self, crate::damper::DataSetError> {
        let mass_kg = occupant.sprung_mass_kg();
        let k_a = SPRING_K_A_N_PER_M;
        Ok(Self {
            mass_kg,
            k_a,
            plant: dataset.model_at(temperature_c)?,
            controller_model: dataset.model_at(characterization_c)?,
            skyhook_gain: skyhook.then(|| Self::critical_skyhook_gain(k_a, mass_kg)),
            phi_max_a: dataset.phi_max_a,
            coil_lag_s: dataset.coil_lag_s,
            friction,
        })
    }

    /// C_sky for a skyhook damping ratio ζ = 1: 2 √(k_a m) (3.4.2).
    pub fn critical_skyhook_gain(k_a: f64, mass_kg: f64) -> f64 {
        2.0 * (k_a * mass_kg).sqrt()
    }

    /// Static stroke q* [m]: the spring and the damper's zero-field static force carry the
    /// weight, −k_a q* + f0 − k_d q* = m g.
    pub fn static_stroke(&self) -> f64 {
        let p = self.plant.at(0.0);
        (p.f0 - self.mass_kg * crate::units::G) / (self.k_a + p.k_d)
    }

    /// Steady-state response to w = (|ẇ|/ω) sin ωt: integrates (RK4 with at least 400 steps per
    /// cycle and within the stability bound of the damper's pre-yield branch, command held per
    /// step, exact lag) until the cycle RMS acceleration repeats to [`STEADY_TOLERANCE`] twice in a
    /// row, then measures the last cycle. Gives up after `max_cycles`.
    pub fn harmonic_response(&self, frequency_hz: f64, max_cycles: usize) -> HarmonicResponse {
        let (plant_q, ctrl_q) = self.damper_models();
        let q_star = self.static_stroke();
        let plant = LumpedDamper::new(plant_q, q_star);
        let rest = plant.rest_force(0.0);
        let mode = match self.skyhook_gain {
            None => ControlMode::Off,
            Some(g) => ControlMode::Skyhook(Skyhook { gain_n_s_per_m: g }),
        };
        let controller =
            LegController::new(mode, LumpedDamper::new(ctrl_q, q_star), self.phi_max_a);
        let lag = CoilLag::new(self.coil_lag_s, 0.0);
        let w = 2.0 * PI * frequency_hz;
        let amp = BASE_VELOCITY_MPS / w;
        let dynamics =
            SeatDynamics { plant, q_star, rest, k_a: self.k_a, mass_kg: self.mass_kg, w, amp };
        let steps = self.steps_per_cycle(&plant_q, frequency_hz);
        let h = 1.0 / (frequency_hz * steps as f64);
        let mut state = SeatState { x: 0.0, v: 0.0, t: 0.0, lag, controller };
        let (mut last_rms, mut agreements) = (f64::NAN, 0);
        let mut cycle = Vec::with_capacity(steps + 1);
        for c in 1..=max_cycles {
            dynamics.integrate_cycle(&mut state, steps, h, &mut cycle);
            // The cycle's RMS acceleration settles smoothly even where the clipped controller's
            // switching makes the peak jitter by a step.
            let rms = rms_acceleration(&cycle);
            if (rms - last_rms).abs() <= STEADY_TOLERANCE * rms {
                agreements += 1;
                if agreements >= 2 {
                    return self.measure(&cycle, frequency_hz, c);
                }
            } else {
                agreements = 0;
            }
            last_rms = rms;
        }
        self.measure(&cycle, frequency_hz, max_cycles)
    }

    /// The plant's and the controller's damper models, with the seal friction removed unless
    /// `friction` keeps it.
    fn damper_models(&self) -> (CurrentQuadratic, CurrentQuadratic) {
        if self.friction {
            (self.plant, self.controller_model)
        } else {
            (without_friction(self.plant), without_friction(self.controller_model))
        }
    }

    /// Integration steps per cycle at `frequency_hz`: at least 400, and enough to keep RK4
    /// stable on the plant damper's pre-yield branch.
    fn steps_per_cycle(&self, plant_q: &CurrentQuadratic, frequency_hz: f64) -> usize {
        let m = self.mass_kg;
        // The pre-yield branch of the damper is stiff: near zero stroke velocity the force
        // changes at the rate c_po + f_y λ2 per m/s, so an explicit step must stay well inside
        // RK4's stability bound of about 2.8 (m + m_f)/(c_po + f_y λ2). The dissertation used a
        // stiff solver (ODE15s, 3.4.2); here the step is cut to a third of that bound.
        let stiffest = [0.0, self.phi_max_a]
            .iter()
            .map(|&phi| {
                let p = plant_q.at(phi);
                (p.c_po + p.f_y * p.lambda2) / m
            })
            .fold(0.0, f64::max);
        (400.0f64).max((2.0 * stiffest / (2.8 * frequency_hz)).ceil()) as usize
    }

    fn measure(
        &self,
        cycle: &[(f64, StrokeState, f64, f64)],
        frequency_hz: f64,
        cycles: usize,
    ) -> HarmonicResponse {
        let w = 2.0 * PI * frequency_hz;
        let peak_acc = cycle.iter().fold(0.0f64, |p, c| p.max(c.0.abs()));
        let transmissibility = peak_acc / (BASE_VELOCITY_MPS * w);
        // (3.16): E = ∮ f_d d(x − w), with the force resisting the stroke; Q = max |x − w|.
        let mut energy = 0.0;
        for k in 0..cycle.len() {
            let (a, b) = (&cycle[k], &cycle[(k + 1) % cycle.len()]);
            energy += 0.5 * (-a.2 - b.2) * (b.1.q - a.1.q);
        }
        let (lo, hi) = cycle
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), c| (l.min(c.1.q), h.max(c.1.q)));
        let amplitude = 0.5 * (hi - lo);
        let c_eq = energy / (PI * w * amplitude * amplitude); // (3.15)
        let zeta_eq = c_eq / (2.0 * (self.k_a * self.mass_kg).sqrt()); // (3.17)
        let rms_current_a =
            (cycle.iter().map(|c| c.3 * c.3).sum::<f64>() / cycle.len() as f64).sqrt();
        HarmonicResponse { frequency_hz, transmissibility, zeta_eq, rms_current_a, cycles }
    }
}

/// One sample of a simulated cycle: body acceleration [m/s²], damper stroke, damper force on
/// the body [N] and actual current [A].
type CycleSample = (f64, StrokeState, f64, f64);

/// RMS body acceleration over a cycle [m/s²].
fn rms_acceleration(cycle: &[CycleSample]) -> f64 {
    (cycle.iter().map(|c| c.0 * c.0).sum::<f64>() / cycle.len() as f64).sqrt()
}

/// The seat's equation of motion (3.1) about static equilibrium under the harmonic floor motion.
struct SeatDynamics {
    /// The installed plant damper.
    plant: LumpedDamper,
    /// Static stroke q* [m].
    q_star: f64,
    /// The damper's zero-field force at rest at q* [N], balanced at equilibrium.
    rest: f64,
    /// Coil-spring axial stiffness k_a [N/m].
    k_a: f64,
    /// Sprung mass m [kg].
    mass_kg: f64,
    /// Excitation angular frequency ω [rad/s].
    w: f64,
    /// Floor displacement amplitude |ẇ|/ω [m].
    amp: f64,
}

/// The integration state carried from step to step.
struct SeatState {
    /// Body displacement from equilibrium [m].
    x: f64,
    /// Body velocity [m/s].
    v: f64,
    /// Time [s].
    t: f64,
    /// The damper coil's current lag.
    lag: CoilLag,
    /// The damper controller.
    controller: LegController,
}

impl SeatDynamics {
    /// Floor displacement, velocity and acceleration at time `t` [s].
    fn floor(&self, t: f64) -> (f64, f64, f64) {
        let (amp, w) = (self.amp, self.w);
        (amp * (w * t).sin(), amp * w * (w * t).cos(), -amp * w * w * (w * t).sin())
    }

    /// Acceleration of the deviation from equilibrium, the m_f q̈ term solved implicitly.
    fn accel(&self, x: f64, v: f64, phi: f64, t: f64) -> (f64, StrokeState) {
        let (wd, wv, wa) = self.floor(t);
        let p = self.plant.model.at(phi);
        let s = StrokeState { q: self.q_star + x - wd, q_dot: v - wv, q_ddot: 0.0 };
        let f = self.plant.force_on_body(&s, phi) - self.rest;
        let a = (-self.k_a * (x - wd) + f + p.m_f * wa) / (self.mass_kg + p.m_f);
        (a, StrokeState { q_ddot: a - wa, ..s })
    }

    /// Integrates one cycle of `steps` steps of `h` [s], replacing `cycle` with its samples.
    fn integrate_cycle(
        &self,
        state: &mut SeatState,
        steps: usize,
        h: f64,
        cycle: &mut Vec<CycleSample>,
    ) {
        cycle.clear();
        for _ in 0..steps {
            cycle.push(self.step(state, h));
        }
    }

    /// One RK4 step of `h` [s] with the controller's command held and the lag exact; returns
    /// the sample at the start of the step.
    fn step(&self, state: &mut SeatState, h: f64) -> CycleSample {
        let (x, v, t, lag) = (state.x, state.v, state.t, state.lag);
        let (a0, s0) = self.accel(x, v, lag.current(), t);
        let cmd = state
            .controller
            .command(&LegSignals { stroke: s0, vel_z_mps: v, disp_z_m: x }, 0.0)
            .current_cmd_a;
        let sample = (a0, s0, self.plant.force_on_body(&s0, lag.current()), lag.current());
        let held = |frac: f64| {
            let mut l = lag;
            l.step(cmd, frac * h)
        };
        let (ph, p1) = (held(0.5), held(1.0));
        let k1 = (v, a0);
        let k2 = (
            v + 0.5 * h * k1.1,
            self.accel(x + 0.5 * h * k1.0, v + 0.5 * h * k1.1, ph, t + 0.5 * h).0,
        );
        let k3 = (
            v + 0.5 * h * k2.1,
            self.accel(x + 0.5 * h * k2.0, v + 0.5 * h * k2.1, ph, t + 0.5 * h).0,
        );
        let k4 = (v + h * k3.1, self.accel(x + h * k3.0, v + h * k3.1, p1, t + h).0);
        state.x += h / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
        state.v += h / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
        state.lag.step(cmd, h);
        state.t += h;
        sample
    }
}
