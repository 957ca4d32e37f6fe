//! The coil and power-supply lag (4.42) as an exact discrete filter.

use serde::{Deserialize, Serialize};

/// First-order lag of the actual current behind the command, `φ̇ = (φ̂ − φ)/τ` (4.42).
///
/// [`CoilLag::step`] integrates it exactly for a command held over the step (zero-order hold):
/// `φ(t+h) = φ̂ + (φ(t) − φ̂) e^{−h/τ}`, so any step size is accurate.
///
/// ```
/// use models::damper::CoilLag;
/// let mut lag = CoilLag::new(0.025, 0.0);
/// lag.step(2.5, 0.025);
/// assert!((lag.current() - 2.5 * (1.0 - (-1.0f64).exp())).abs() < 1e-12);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CoilLag {
    tau_s: f64,
    current_a: f64,
    #[serde(skip)]
    decay: Decay,
}

/// `e^{−h/τ}` for the last step size `h`: a run at one step size evaluates the exponential once
/// instead of once per step and leg (it was about 5 % of the reference co-simulation). A cache,
/// not state: it takes no part in equality or serialization.
#[derive(Debug, Clone, Copy)]
struct Decay {
    dt: f64,
    factor: f64,
}

impl Default for Decay {
    fn default() -> Self {
        // NaN equals no step size, so the first step computes the factor.
        Self { dt: f64::NAN, factor: 0.0 }
    }
}

impl PartialEq for Decay {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl CoilLag {
    /// A lag with time constant `tau_s` [s] (zero: no lag) starting at `current_a` [A].
    pub fn new(tau_s: f64, current_a: f64) -> Self {
        Self { tau_s, current_a, decay: Decay::default() }
    }

    /// Time constant τ [s].
    pub fn tau(&self) -> f64 {
        self.tau_s
    }

    /// Actual current φ [A].
    pub fn current(&self) -> f64 {
        self.current_a
    }

    /// Sets the actual current [A], e.g. to start in steady state.
    pub fn set_current(&mut self, current_a: f64) {
        self.current_a = current_a;
    }

    /// Advances by `dt` [s] with the command `command_a` [A] held, exactly; returns φ.
    pub fn step(&mut self, command_a: f64, dt: f64) -> f64 {
        self.current_a = if self.tau_s > 0.0 {
            if self.decay.dt != dt {
                self.decay = Decay { dt, factor: (-dt / self.tau_s).exp() };
            }
            command_a + (self.current_a - command_a) * self.decay.factor
        } else {
            command_a
        };
        self.current_a
    }
}
