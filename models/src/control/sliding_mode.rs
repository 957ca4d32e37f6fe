//! Decentralized Sliding Mode control, eqs. (4.66)–(4.88).

use super::{clip, sensors::LegSignals};
use serde::{Deserialize, Serialize};

const LB: f64 = 0.453_592_37;

/// Parameter ranges, estimates and estimation-error bounds of (4.66)–(4.73).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SlidingModeBounds {
    /// Coil-spring axial stiffness range [N/m], (4.66).
    pub k_a_min: f64,
    /// Upper end of (4.66) [N/m].
    pub k_a_max: f64,
    /// Damper viscous damping range [N s/m], (4.67).
    pub c_min: f64,
    /// Upper end of (4.67) [N s/m].
    pub c_max: f64,
    /// Range of 1/N of the payload mass [kg], (4.68).
    pub m_n_min: f64,
    /// Upper end of (4.68) [kg].
    pub m_n_max: f64,
    /// Damper angle to the horizon [rad], (4.69).
    pub theta_min: f64,
    /// Upper end of (4.69) [rad].
    pub theta_max: f64,
    /// Estimate k̂_a [N/m].
    pub k_a_hat: f64,
    /// Estimate ĉ [N s/m].
    pub c_hat: f64,
    /// Estimate m̂_N [kg].
    pub m_n_hat: f64,
    /// Estimate θ̂_d [rad].
    pub theta_hat: f64,
    /// Bound k̄_a ≥ |k̂_a − k_a| [N/m], (4.70).
    pub k_a_bar: f64,
    /// Bound c̄ ≥ |ĉ − c| [N s/m], (4.71).
    pub c_bar: f64,
    /// Bound μ ≥ m̂_N / m_N, (4.72).
    pub mu: f64,
}

impl Default for SlidingModeBounds {
    /// The values of (4.73), with pounds converted to kilograms.
    fn default() -> Self {
        let (m_min, m_max) = (150.0 * LB, 300.0 * LB);
        Self {
            k_a_min: 20e3,
            k_a_max: 30e3,
            c_min: 800.0,
            c_max: 2000.0,
            m_n_min: m_min,
            m_n_max: m_max,
            theta_min: 45f64.to_radians(),
            theta_max: 90f64.to_radians(),
            k_a_hat: 25e3,
            c_hat: 2000.0,
            m_n_hat: m_max,
            theta_hat: 45f64.to_radians(),
            k_a_bar: 5e3,
            c_bar: 1200.0,
            mu: m_max / m_min,
        }
    }
}

impl SlidingModeBounds {
    /// Checks the sufficient conditions (4.83)–(4.87) under which ᾱ ≥ |α| for every parameter in
    /// range, i.e. under which (4.79) guarantees σσ̇ < 0. Returns the first violated condition.
    pub fn check(&self) -> Result<(), String> {
        let (s_min, s_hat) = (self.theta_min.sin(), self.theta_hat.sin());
        let s2 = |s: f64| s * s;
        for theta in [self.theta_min, self.theta_max] {
            let s = theta.sin();
            for k_a in [self.k_a_min, self.k_a_max] {
                let lhs = (self.k_a_hat * s / s2(s_hat) - k_a / s).abs();
                let rhs = (self.k_a_bar + self.k_a_hat) * s / s2(s_min);
                if lhs > rhs {
                    return Err(format!("(4.83) fails at θ = {theta:.3} rad, k_a = {k_a} N/m"));
                }
            }
            for c in [self.c_min, self.c_max] {
                if (self.c_hat - c).abs() > self.c_bar {
                    return Err(format!("(4.85) fails at c = {c} N s/m"));
                }
            }
            for m in [self.m_n_min, self.m_n_max] {
                let lhs = 1.0 + self.m_n_hat / m * s;
                let rhs = self.m_n_max / m * (1.0 + self.mu) * s;
                if lhs > rhs {
                    return Err(format!("(4.86) fails at θ = {theta:.3} rad, m_N = {m} kg"));
                }
            }
        }
        Ok(())
    }
}

/// Decentralized Sliding Mode control on the surface σ = ż + G z (4.75).
///
/// ```
/// use models::control::{SlidingMode, sensors::LegSignals};
/// let smc = SlidingMode::default(); // G = 7.5 1/s (5.4), bounds (4.73)
/// assert!(smc.bounds.check().is_ok());
/// let s = LegSignals { vel_z_mps: 0.1, disp_z_m: 0.0, ..Default::default() };
/// assert!(smc.control_input(&s, 0.0) < 0.0); // pushes the upward-moving body down
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SlidingMode {
    /// Slope of the sliding surface G [1/s].
    pub gain_per_s: f64,
    /// Parameter bounds.
    pub bounds: SlidingModeBounds,
}

impl Default for SlidingMode {
    /// G = 7.5 1/s (5.4) and the bounds of (4.73).
    fn default() -> Self {
        Self { gain_per_s: 7.5, bounds: SlidingModeBounds::default() }
    }
}

impl SlidingMode {
    /// Sliding variable σ = ż + G z (4.75).
    pub fn sigma(&self, s: &LegSignals) -> f64 {
        s.vel_z_mps + self.gain_per_s * s.disp_z_m
    }

    /// Desired input ν of (4.79) [N]. `q_star` is the static stroke: (4.74) is written about the
    /// static equilibrium, where gravity is balanced, so q there is the stroke from q*.
    pub fn control_input(&self, s: &LegSignals, q_star: f64) -> f64 {
        let b = &self.bounds;
        let g = self.gain_per_s;
        let q = s.stroke.q - q_star;
        let q_dot = s.stroke.q_dot;
        let z_dot = s.vel_z_mps;
        let s_hat2 = b.theta_hat.sin().powi(2);
        let s_min2 = b.theta_min.sin().powi(2);
        let nominal = b.k_a_hat * q / s_hat2 + b.c_hat * q_dot + b.m_n_hat * g * z_dot;
        let robust = (b.k_a_bar + b.k_a_hat) * q.abs() / s_min2
            + b.c_bar * q_dot.abs()
            + b.m_n_max * (1.0 + b.mu) * g * z_dot.abs();
        nominal - robust * sgn(self.sigma(s))
    }

    /// The clipped desired force on the body of (4.88) [N].
    pub fn desired_force(&self, s: &LegSignals, q_star: f64) -> f64 {
        clip(self.control_input(s, q_star), s.stroke.q_dot, s.vel_z_mps)
    }
}

/// sgn of (4.79): zero on the surface itself.
fn sgn(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}
