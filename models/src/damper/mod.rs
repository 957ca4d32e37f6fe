//! The lumped MR damper model of chapter 2 in the body-frame convention of chapter 4.
//!
//! The test-rig form (2.16) is
//! `f = f0 + k_d x + c_po ẋ + m_f ẍ + f_y tanh((ẋ + λ1 x) λ2)`, the force the damper resists a
//! piston displacement `x` with. Installed in a suspension leg the force *on the body* along the
//! damper axis is (4.22)
//! `f_d = f0 − k_d q − c_po q̇ − m_f q̈ − f_y tanh((q̇ + λ1 (q − q*)) λ2)`,
//! where `q` is the stroke from full extension (negative in compression) and `q*` its static value.
//! Every parameter is quadratic in the coil current φ (4.52).

mod dataset;
mod energy;
pub mod identify;
mod inverse;
mod lag;

pub use dataset::{DamperDataSet, DataSetError, DataSetLimits, TemperatureTable};
pub use energy::{LoopEnergy, complex_correlation, energy_error_percent, loop_energy};
pub use inverse::{InverseOutcome, InverseSolution};
pub use lag::CoilLag;

use serde::{Deserialize, Serialize};

/// The seven lumped parameters of (2.16) at one current and temperature.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LumpedParameters {
    /// Force offset f0 [N], (2.17): static gas pressure times rod area.
    pub f0: f64,
    /// Stiffness k_d [N/m], (2.18): the accumulator's gas spring.
    pub k_d: f64,
    /// Post-yield damping c_po [N s/m], (2.19).
    pub c_po: f64,
    /// Fluid inertia m_f [kg], (2.20).
    pub m_f: f64,
    /// Yield force f_y [N], (2.21), including seal friction at zero field.
    pub f_y: f64,
    /// Shape parameter λ1 [1/s] of the pre-yield hysteresis.
    pub lambda1: f64,
    /// Shape parameter λ2 [s/m] of the pre-yield hysteresis.
    pub lambda2: f64,
}

impl LumpedParameters {
    /// The parameters as an array in the order f0, k_d, c_po, m_f, f_y, λ1, λ2.
    pub fn to_array(&self) -> [f64; 7] {
        [self.f0, self.k_d, self.c_po, self.m_f, self.f_y, self.lambda1, self.lambda2]
    }

    /// Builds parameters from an array in the order of [`LumpedParameters::to_array`].
    pub fn from_array(a: [f64; 7]) -> Self {
        Self { f0: a[0], k_d: a[1], c_po: a[2], m_f: a[3], f_y: a[4], lambda1: a[5], lambda2: a[6] }
    }

    /// Test-rig force of (2.16) for piston displacement `x` [m], velocity and acceleration.
    ///
    /// ```
    /// use models::damper::LumpedParameters;
    /// let p = LumpedParameters { f0: 0.0, k_d: 0.0, c_po: 500.0, m_f: 0.0, f_y: 0.0, lambda1: 0.0, lambda2: 0.0 };
    /// assert_eq!(p.rig_force(0.0, 0.2, 0.0), 100.0);
    /// ```
    pub fn rig_force(&self, x: f64, x_dot: f64, x_ddot: f64) -> f64 {
        self.f0
            + self.k_d * x
            + self.c_po * x_dot
            + self.m_f * x_ddot
            + self.f_y * ((x_dot + self.lambda1 * x) * self.lambda2).tanh()
    }

    /// γ = k_d − ω² m_f of (2.29): positive when stiffness dominates (thick high-velocity
    /// hysteresis), negative when fluid inertia dominates (force overshoot before peak velocity).
    pub fn gamma(&self, omega: f64) -> f64 {
        self.k_d - omega * omega * self.m_f
    }
}

/// Quadratic-in-current coefficients of every lumped parameter, (4.52):
/// `p(φ) = p₂ φ² + p₁ φ + p₀`, stored as `[p₀, p₁, p₂]`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CurrentQuadratic {
    /// Coefficients `[p₀, p₁, p₂]` in the order f0, k_d, c_po, m_f, f_y, λ1, λ2.
    pub coefficients: [[f64; 3]; 7],
}

impl CurrentQuadratic {
    /// The lumped parameters at current `phi` [A], (4.52).
    pub fn at(&self, phi: f64) -> LumpedParameters {
        let mut a = [0.0; 7];
        for (v, c) in a.iter_mut().zip(&self.coefficients) {
            *v = c[0] + phi * (c[1] + phi * c[2]);
        }
        LumpedParameters::from_array(a)
    }

    /// The coefficient vector of one power of φ (0, 1 or 2) as parameters, as used in (4.54).
    pub fn order(&self, power: usize) -> LumpedParameters {
        let mut a = [0.0; 7];
        for (v, c) in a.iter_mut().zip(&self.coefficients) {
            *v = c[power];
        }
        LumpedParameters::from_array(a)
    }

    /// The model of a damper whose every lumped parameter departs from this one's by the
    /// factors of `scatter`, at every current: `p(φ)` becomes `s_p · p(φ)` in (4.52).
    pub fn scattered(&self, scatter: &DamperScatter) -> Self {
        let mut coefficients = self.coefficients;
        for (c, s) in coefficients.iter_mut().zip(scatter.factors) {
            c.iter_mut().for_each(|v| *v *= s);
        }
        Self { coefficients }
    }
}

/// One damper's departure from its data set (damper-to-damper scatter): a factor on each lumped
/// parameter of (2.16) in the order of [`LumpedParameters::to_array`] (f0, k_d, c_po, m_f, f_y,
/// λ1, λ2), the same at every current and temperature. A data set describes a nominal damper;
/// its controller keeps the nominal model while the damper itself is scattered.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DamperScatter {
    /// The factors, 1 for the nominal damper.
    pub factors: [f64; 7],
}

impl DamperScatter {
    /// The nominal damper: every factor 1.
    pub const NOMINAL: Self = Self { factors: [1.0; 7] };

    /// Whether every factor is 1.
    pub fn is_nominal(&self) -> bool {
        self.factors == [1.0; 7]
    }
}

impl Default for DamperScatter {
    fn default() -> Self {
        Self::NOMINAL
    }
}

/// Stroke kinematics of one damper: `q` from full extension (negative in compression), [m, m/s, m/s²].
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct StrokeState {
    /// Stroke q [m], positive in extension, zero at full extension (4.22–4.23).
    pub q: f64,
    /// Stroke velocity q̇ [m/s], (4.25).
    pub q_dot: f64,
    /// Stroke acceleration q̈ [m/s²], (4.26).
    pub q_ddot: f64,
}

/// One installed MR damper: a current-quadratic model at the operating temperature and its
/// static stroke q*.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LumpedDamper {
    /// The model at the damper's operating temperature.
    pub model: CurrentQuadratic,
    /// Static equilibrium stroke q* [m] about which the pre-yield hysteresis is centred (4.22).
    pub q_star: f64,
}

impl LumpedDamper {
    /// A damper with model `model` installed at static stroke `q_star` [m].
    pub fn new(model: CurrentQuadratic, q_star: f64) -> Self {
        Self { model, q_star }
    }

    /// Damper force on the body along the damper axis [N] at current `phi` [A], eq. (4.22).
    pub fn force_on_body(&self, s: &StrokeState, phi: f64) -> f64 {
        let p = self.model.at(phi);
        self.force_with_shape(s, &p, p.lambda1, p.lambda2)
    }

    /// Force (4.22) with parameters `p` but the tanh shape taken from `lambda1`, `lambda2`: the
    /// form the inverse model (4.53–4.54) solves, where λ1, λ2 come from the previous step.
    pub fn force_with_shape(
        &self,
        s: &StrokeState,
        p: &LumpedParameters,
        lambda1: f64,
        lambda2: f64,
    ) -> f64 {
        p.f0 - p.k_d * s.q
            - p.c_po * s.q_dot
            - p.m_f * s.q_ddot
            - p.f_y * self.shape(s, lambda1, lambda2)
    }

    /// The pre-yield shape function tanh((q̇ + λ1 (q − q*)) λ2) of (4.22).
    pub fn shape(&self, s: &StrokeState, lambda1: f64, lambda2: f64) -> f64 {
        ((s.q_dot + lambda1 * (s.q - self.q_star)) * lambda2).tanh()
    }

    /// The force on the body at rest at q* with current `phi` [A]: `f0 − k_d q*` of (4.22),
    /// the static part of the damper force that the springs' preload balances at equilibrium (5.8).
    pub fn rest_force(&self, phi: f64) -> f64 {
        self.force_on_body(&StrokeState { q: self.q_star, q_dot: 0.0, q_ddot: 0.0 }, phi)
    }

    /// Mechanical power the damper dissipates [W]: `−f_d q̇`, positive when the force on the
    /// body opposes the stroke velocity.
    pub fn dissipated_power(&self, s: &StrokeState, phi: f64) -> f64 {
        -self.force_on_body(s, phi) * s.q_dot
    }
}
