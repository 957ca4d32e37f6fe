//! The inverse damper model (4.53–4.56): the command current for a desired force.

use super::{LumpedDamper, StrokeState};
use serde::Serialize;

/// How the command current of the inverse model was obtained.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum InverseOutcome {
    /// The quadratic (4.53) has a root in [0, φ_max]: the model force equals the request.
    Exact,
    /// The root exceeds φ_max: saturated to φ_max (4.56).
    SaturatedHigh,
    /// The root is negative, the passive force already exceeds the request: 0 A (4.56).
    SaturatedLow,
    /// (4.53) has no real root: 0 A (4.56).
    NoRealRoot,
}

/// A command current and how it was found.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct InverseSolution {
    /// The command current φ̂ in [0, φ_max] [A].
    pub current_a: f64,
    /// Whether the request was met exactly or saturated.
    pub outcome: InverseOutcome,
}

impl LumpedDamper {
    /// The coefficients a, b, c of (4.53)–(4.54) for a desired force on the body `desired_force`
    /// [N], with the tanh shape frozen at the previous step's `lambda_prev = (λ1⁻, λ2⁻)`.
    pub fn inverse_coefficients(
        &self,
        desired_force: f64,
        s: &StrokeState,
        lambda_prev: (f64, f64),
    ) -> [f64; 3] {
        let shape = self.shape(s, lambda_prev.0, lambda_prev.1);
        let term = |power: usize| {
            let p = self.model.order(power);
            p.f0 - p.k_d * s.q - p.c_po * s.q_dot - p.m_f * s.q_ddot - p.f_y * shape
        };
        [term(2), term(1), term(0) - desired_force]
    }

    /// Command current for `desired_force` on the body [N], eqs. (4.53)–(4.56).
    ///
    /// The root of `a φ² + b φ + c = 0` is taken in the numerically stable form
    /// `φ = −2c / (b + sgn(b) √(b² − 4ac))`. It equals (4.55) whenever `b > 0`, and it is the root
    /// that stays finite as the quadratic coefficients vanish (`a → 0` gives `φ = −c/b`), i.e. the
    /// one on the branch of the linear model; (4.55) read literally would pick the far root of a
    /// nearly linear quadratic when `b < 0`. Saturation follows (4.56): above φ_max → φ_max,
    /// negative or not real → 0.
    ///
    /// ```
    /// use models::damper::{DamperDataSet, LumpedDamper, StrokeState, InverseOutcome};
    /// let d = LumpedDamper::new(DamperDataSet::builtin("gse").unwrap().model_at(25.0).unwrap(), -0.0762);
    /// let s = StrokeState { q: -0.07, q_dot: 0.05, q_ddot: 0.0 };
    /// let want = d.force_on_body(&s, 1.2);
    /// let p = d.model.at(1.2);
    /// let sol = d.command_current(want, &s, (p.lambda1, p.lambda2), 2.5);
    /// assert_eq!(sol.outcome, InverseOutcome::Exact);
    /// assert!((sol.current_a - 1.2).abs() < 1e-9);
    /// ```
    pub fn command_current(
        &self,
        desired_force: f64,
        s: &StrokeState,
        lambda_prev: (f64, f64),
        phi_max: f64,
    ) -> InverseSolution {
        let [a, b, c] = self.inverse_coefficients(desired_force, s, lambda_prev);
        let root = stable_root(a, b, c);
        let (current_a, outcome) = match root {
            None => (0.0, InverseOutcome::NoRealRoot),
            Some(phi) if phi > phi_max => (phi_max, InverseOutcome::SaturatedHigh),
            Some(phi) if phi < 0.0 => (0.0, InverseOutcome::SaturatedLow),
            Some(phi) => (phi, InverseOutcome::Exact),
        };
        InverseSolution { current_a, outcome }
    }
}

/// The root of `a x² + b x + c` on the branch continuous with the linear solution `−c/b`.
fn stable_root(a: f64, b: f64, c: f64) -> Option<f64> {
    if !(a.is_finite() && b.is_finite() && c.is_finite()) {
        return None;
    }
    let scale = b.abs().max(c.abs()).max(f64::MIN_POSITIVE);
    if a.abs() <= 1e-15 * scale {
        return (b != 0.0).then(|| -c / b);
    }
    let disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        return None;
    }
    if b == 0.0 {
        return Some(disc.sqrt() / (2.0 * a));
    }
    let root = -2.0 * c / (b + b.signum() * disc.sqrt());
    root.is_finite().then_some(root)
}

#[cfg(test)]
mod tests {
    use super::stable_root;

    #[test]
    fn stable_root_solves_the_quadratic_and_its_linear_limit() {
        // (x - 0.5)(2x - 7) = 2x² - 8x + 3.5: the near root 0.5 is returned for both signs of b.
        assert!((stable_root(2.0, -8.0, 3.5).unwrap() - 0.5).abs() < 1e-15);
        assert!((stable_root(-2.0, 8.0, -3.5).unwrap() - 0.5).abs() < 1e-15);
        assert_eq!(stable_root(0.0, 4.0, -2.0), Some(0.5));
        assert_eq!(stable_root(1.0, 0.0, 1.0), None);
    }
}
