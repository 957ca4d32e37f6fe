//! Energy of a force loop (2.23), equivalent viscous damping (3.15) and the model-fit metrics
//! (2.24–2.27).

use serde::Serialize;
use std::f64::consts::PI;

/// Energy dissipated over a sampled loop and the equivalent viscous damping.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LoopEnergy {
    /// Dissipated energy E = ∮ f dx [J], (2.23).
    pub energy_j: f64,
    /// Displacement amplitude Q [m]: half the peak-to-peak stroke.
    pub amplitude_m: f64,
    /// Equivalent viscous damping C_eq = E / (π ω Q²) [N s/m], (3.15).
    pub equivalent_damping_n_s_per_m: f64,
}

/// Energy of one closed loop `f(x)` sampled at `x`, `f` (trapezoidal rule on ∮ f dx, (2.23)) and
/// the equivalent damping (3.15) at angular frequency `omega` [rad/s].
///
/// ```
/// use models::damper::loop_energy;
/// // A viscous damper c = 100 N s/m on x = X sin t dissipates π c ω X².
/// let n = 2000;
/// let (x, f): (Vec<f64>, Vec<f64>) = (0..=n)
///     .map(|k| { let t = 2.0 * std::f64::consts::PI * k as f64 / n as f64; (0.1 * t.sin(), 100.0 * 0.1 * t.cos()) })
///     .unzip();
/// let e = loop_energy(&x, &f, 1.0);
/// assert!((e.energy_j - std::f64::consts::PI).abs() < 1e-4);
/// assert!((e.equivalent_damping_n_s_per_m - 100.0).abs() < 1e-2);
/// ```
pub fn loop_energy(x: &[f64], f: &[f64], omega: f64) -> LoopEnergy {
    let energy_j: f64 = x
        .windows(2)
        .zip(f.windows(2))
        .map(|(xw, fw)| 0.5 * (fw[0] + fw[1]) * (xw[1] - xw[0]))
        .sum();
    let (lo, hi) =
        x.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| (lo.min(v), hi.max(v)));
    let amplitude_m = 0.5 * (hi - lo);
    LoopEnergy {
        energy_j,
        amplitude_m,
        equivalent_damping_n_s_per_m: energy_j / (PI * omega * amplitude_m * amplitude_m),
    }
}

/// Energy error ΔE% = 100 |(E − Ê)/E| between measured and modelled loop energy, (2.24).
pub fn energy_error_percent(measured_j: f64, modelled_j: f64) -> f64 {
    100.0 * ((measured_j - modelled_j) / measured_j).abs()
}

/// Modulus of the complex correlation coefficient (2.25–2.27) of the boundaries
/// `b = x + j f` and `b̂ = x + j f̂`, for uniformly sampled signals; 1 for identical loops.
pub fn complex_correlation(x: &[f64], f: &[f64], f_model: &[f64]) -> f64 {
    let (mut re, mut im, mut bb, mut mm) = (0.0, 0.0, 0.0, 0.0);
    for ((&x, &f), &g) in x.iter().zip(f).zip(f_model) {
        // b b̂* = (x + j f)(x − j g) = x² + f g + j (f x − x g)
        re += x * x + f * g;
        im += x * (f - g);
        bb += x * x + f * f;
        mm += x * x + g * g;
    }
    (re * re + im * im).sqrt() / (bb * mm).sqrt()
}
