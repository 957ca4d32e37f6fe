//! Identification of the seven lumped parameters of (2.16) from measured force loops by
//! constrained least squares (2.22), with the fit quality metrics (2.24)–(2.27).
//!
//! As in 2.3 the displacement of each cycle is reduced to its fundamental Fourier component,
//! which gives the velocity and acceleration analytically. All seven parameters are kept
//! positive (2.22) by fitting their logarithms with Levenberg–Marquardt.
//!
//! Note (2.29): on a single-frequency cycle ẍ = −ω² x, so k_d and m_f enter only through
//! γ = k_d − ω² m_f and cannot be separated; [`fit_cycles`] fits cycles of several frequencies
//! jointly, which separates them.

use super::{LumpedParameters, complex_correlation, energy_error_percent, loop_energy};
use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt};
use nalgebra034::{DMatrix, DVector, Dyn, Owned};
use serde::Serialize;
use std::f64::consts::PI;

/// One cycle's samples after reducing the displacement to its fundamental.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Cycle {
    /// Angular frequency ω [rad/s].
    pub omega: f64,
    /// Displacement about the cycle mean [m] (fundamental component).
    pub x: Vec<f64>,
    /// Velocity [m/s].
    pub x_dot: Vec<f64>,
    /// Acceleration [m/s²].
    pub x_ddot: Vec<f64>,
    /// Measured force [N].
    pub force: Vec<f64>,
    /// Mean operating temperature over the cycle [°C], when recorded.
    pub temperature_c: Option<f64>,
    /// Applied current [A], when recorded.
    pub current_a: Option<f64>,
}

/// Errors of identification.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FitError {
    /// Fewer complete cycles than needed.
    #[error("the record holds {found} complete cycle(s); at least {needed} are needed")]
    TooFewCycles {
        /// Cycles found.
        found: usize,
        /// Cycles needed.
        needed: usize,
    },
    /// A NaN or infinite sample.
    #[error("sample {index}: {what} = {value} is not a finite number")]
    NonFinite {
        /// 0-based sample index.
        index: usize,
        /// Which quantity.
        what: &'static str,
        /// Its value.
        value: f64,
    },
    /// Times that do not increase.
    #[error("sample {index}: time {t} does not increase (previous {previous})")]
    NonMonotonicTime {
        /// 0-based sample index.
        index: usize,
        /// The time.
        t: f64,
        /// The previous time.
        previous: f64,
    },
}

/// A fit and its quality.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Fit {
    /// The identified parameters.
    pub params: LumpedParameters,
    /// Energy error ΔE% (2.24), worst cycle.
    pub energy_error_percent: f64,
    /// Complex correlation coefficient (2.25)–(2.27), worst cycle.
    pub ccf: f64,
    /// RMS residual force [N].
    pub rms_residual_n: f64,
}

/// Splits a record into complete cycles at the upward crossings of its mean displacement and
/// reduces each to its fundamental. `temperature` and `current` columns are optional.
pub fn split_cycles(
    time: &[f64],
    displacement: &[f64],
    force: &[f64],
    temperature: Option<&[f64]>,
    current: Option<&[f64]>,
) -> Result<Vec<Cycle>, FitError> {
    for (k, (&t, (&x, &f))) in time.iter().zip(displacement.iter().zip(force)).enumerate() {
        for (what, v) in [("time", t), ("displacement", x), ("force", f)] {
            if !v.is_finite() {
                return Err(FitError::NonFinite { index: k, what, value: v });
            }
        }
        if k > 0 && t <= time[k - 1] {
            return Err(FitError::NonMonotonicTime { index: k, t, previous: time[k - 1] });
        }
    }
    let mean = displacement.iter().sum::<f64>() / displacement.len().max(1) as f64;
    let ups: Vec<usize> = (1..displacement.len())
        .filter(|&k| displacement[k - 1] - mean < 0.0 && displacement[k] - mean >= 0.0)
        .collect();
    let mut cycles = Vec::new();
    for w in ups.windows(2) {
        let (a, b) = (w[0], w[1]);
        if b - a < 16 {
            continue;
        }
        let t = &time[a..=b];
        // A cycle must be sampled without gaps: records made of separate segments (one per
        // frequency, current or temperature) must not yield a cycle spanning two of them.
        let steps: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
        let typical = steps.iter().sum::<f64>() / steps.len() as f64;
        if steps.iter().any(|&d| d > 1.5 * typical) {
            continue;
        }
        let period = t[t.len() - 1] - t[0];
        let omega = 2.0 * PI / period;
        // Least-squares fundamental x ≈ c + p cos ωt + q sin ωt over the cycle.
        let n = t.len();
        let m = nalgebra::DMatrix::from_fn(n, 3, |r, c| match c {
            0 => 1.0,
            1 => (omega * (t[r] - t[0])).cos(),
            _ => (omega * (t[r] - t[0])).sin(),
        });
        let rhs = nalgebra::DVector::from_column_slice(&displacement[a..=b]);
        let Ok(sol) = m.clone().svd(true, true).solve(&rhs, 1e-12) else { continue };
        let (p, q) = (sol[1], sol[2]);
        let (mut x, mut xd, mut xdd) =
            (Vec::with_capacity(n), Vec::with_capacity(n), Vec::with_capacity(n));
        for &tk in t {
            let (c, s) = ((omega * (tk - t[0])).cos(), (omega * (tk - t[0])).sin());
            x.push(p * c + q * s);
            xd.push(omega * (-p * s + q * c));
            xdd.push(-omega * omega * (p * c + q * s));
        }
        let avg = |col: Option<&[f64]>| col.map(|v| v[a..=b].iter().sum::<f64>() / n as f64);
        cycles.push(Cycle {
            omega,
            x,
            x_dot: xd,
            x_ddot: xdd,
            force: force[a..=b].to_vec(),
            temperature_c: avg(temperature),
            current_a: avg(current),
        });
    }
    Ok(cycles)
}

struct Problem<'a> {
    cycles: &'a [&'a Cycle],
    theta: DVector<f64>,
    scale: f64,
}

impl Problem<'_> {
    fn params(&self) -> [f64; 7] {
        std::array::from_fn(|k| self.theta[k].exp())
    }

    fn rows(&self) -> usize {
        self.cycles.iter().map(|c| c.x.len()).sum()
    }
}

impl LeastSquaresProblem<f64, Dyn, Dyn> for Problem<'_> {
    type ResidualStorage = Owned<f64, Dyn>;
    type JacobianStorage = Owned<f64, Dyn, Dyn>;
    type ParameterStorage = Owned<f64, Dyn>;

    fn set_params(&mut self, x: &DVector<f64>) {
        self.theta.copy_from(x);
    }

    fn params(&self) -> DVector<f64> {
        self.theta.clone()
    }

    fn residuals(&self) -> Option<DVector<f64>> {
        let p = LumpedParameters::from_array(self.params());
        let mut r = Vec::with_capacity(self.rows());
        for c in self.cycles {
            for k in 0..c.x.len() {
                r.push((p.rig_force(c.x[k], c.x_dot[k], c.x_ddot[k]) - c.force[k]) / self.scale);
            }
        }
        Some(DVector::from_vec(r))
    }

    fn jacobian(&self) -> Option<DMatrix<f64>> {
        let p = self.params();
        let [_, _, _, _, fy, l1, l2] = p;
        let mut j = DMatrix::zeros(self.rows(), 7);
        let mut row = 0;
        for c in self.cycles {
            for k in 0..c.x.len() {
                let (x, xd, xdd) = (c.x[k], c.x_dot[k], c.x_ddot[k]);
                let u = (xd + l1 * x) * l2;
                let (th, sech2) = (u.tanh(), 1.0 - u.tanh().powi(2));
                let d = [1.0, x, xd, xdd, th, fy * sech2 * x * l2, fy * sech2 * (xd + l1 * x)];
                for (col, dv) in d.iter().enumerate() {
                    // ∂r/∂θ = p ∂f/∂p for p = e^θ.
                    j[(row, col)] = p[col] * dv / self.scale;
                }
                row += 1;
            }
        }
        Some(j)
    }
}

/// Quality of `p` on `cycles`: worst energy error and CCF over the cycles, RMS residual.
pub fn quality(p: &LumpedParameters, cycles: &[&Cycle]) -> (f64, f64, f64) {
    let (mut de, mut ccf, mut sq, mut n) = (0.0f64, 1.0f64, 0.0, 0usize);
    for c in cycles {
        let model: Vec<f64> =
            (0..c.x.len()).map(|k| p.rig_force(c.x[k], c.x_dot[k], c.x_ddot[k])).collect();
        let e_meas = loop_energy(&c.x, &c.force, c.omega).energy_j;
        let e_model = loop_energy(&c.x, &model, c.omega).energy_j;
        de = de.max(energy_error_percent(e_meas, e_model));
        ccf = ccf.min(complex_correlation(&c.x, &c.force, &model));
        sq += model.iter().zip(&c.force).map(|(a, b)| (a - b).powi(2)).sum::<f64>();
        n += c.x.len();
    }
    (de, ccf, (sq / n.max(1) as f64).sqrt())
}

/// Fits the seven parameters jointly to `cycles` (2.22). Cycles of one frequency only cannot
/// separate k_d from m_f (2.29): the fit then finds the right γ = k_d − ω² m_f with an
/// arbitrary split between the two.
pub fn fit_cycles(cycles: &[&Cycle]) -> Result<Fit, FitError> {
    if cycles.is_empty() {
        return Err(FitError::TooFewCycles { found: 0, needed: 1 });
    }
    let scale =
        cycles.iter().flat_map(|c| c.force.iter()).fold(0.0f64, |m, f| m.max(f.abs())).max(1e-9);
    let w_hi = cycles.iter().fold(0.0f64, |hi, c| hi.max(c.omega));
    let v_max =
        cycles.iter().flat_map(|c| c.x_dot.iter()).fold(0.0f64, |m, v| m.max(v.abs())).max(1e-9);
    let x_max =
        cycles.iter().flat_map(|c| c.x.iter()).fold(0.0f64, |m, v| m.max(v.abs())).max(1e-12);
    // Start: for a fixed shape (λ1, λ2) the model is linear in f0, k_d, c_po, m_f and f_y, so a
    // grid over the shape with linear least squares gives a starting point near the optimum.
    let rows: usize = cycles.iter().map(|c| c.x.len()).sum();
    let rhs =
        nalgebra::DVector::from_iterator(rows, cycles.iter().flat_map(|c| c.force.iter().copied()));
    let mut starts: Vec<(f64, [f64; 7])> = Vec::new();
    for l2 in [2.0, 5.0, 10.0, 20.0, 50.0, 100.0].map(|k| k / v_max) {
        for l1 in [0.02, 0.05, 0.1, 0.2, 0.4, 0.8].map(|k| k * v_max / x_max) {
            let mut a = nalgebra::DMatrix::zeros(rows, 5);
            let mut r = 0;
            for c in cycles {
                for k in 0..c.x.len() {
                    let th = ((c.x_dot[k] + l1 * c.x[k]) * l2).tanh();
                    for (col, v) in [1.0, c.x[k], c.x_dot[k], c.x_ddot[k], th].iter().enumerate() {
                        a[(r, col)] = *v;
                    }
                    r += 1;
                }
            }
            let Ok(sol) = a.clone().svd(true, true).solve(&rhs, 1e-12) else { continue };
            let res = (&a * &sol - &rhs).norm();
            // Positivity (2.22): a negative linear estimate starts from a small positive value.
            let floor = |v: f64, typical: f64| if v > 1e-6 * typical { v } else { 1e-6 * typical };
            let p = [
                floor(sol[0], scale),
                floor(sol[1], scale / x_max),
                floor(sol[2], scale / v_max),
                floor(sol[3], scale / (x_max * w_hi * w_hi)),
                floor(sol[4], scale),
                l1,
                l2,
            ];
            starts.push((res, p));
        }
    }
    starts.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut best: Option<(f64, Fit)> = None;
    for (_, s) in starts.iter().take(3) {
        let theta = DVector::from_iterator(7, s.iter().map(|v| v.ln()));
        let problem = Problem { cycles, theta, scale };
        let (solved, _report) = LevenbergMarquardt::new().with_patience(400).minimize(problem);
        let params = LumpedParameters::from_array(solved.params());
        let (de, ccf, rms) = quality(&params, cycles);
        if best.as_ref().is_none_or(|(r, _)| rms < *r) {
            best = Some((rms, Fit { params, energy_error_percent: de, ccf, rms_residual_n: rms }));
        }
    }
    Ok(best.expect("at least one start").1)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn split_rejects_bad_time() {
        let t = [0.0, 0.1, 0.1];
        let e = split_cycles(&t, &[0.0; 3], &[0.0; 3], None, None).unwrap_err();
        assert!(matches!(e, FitError::NonMonotonicTime { index: 2, .. }));
    }
}
