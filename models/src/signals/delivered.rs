//! The Colored floor as the shake table delivered it (5.6.2, 5.7).
//!
//! The specified Colored profile (5.5.3) rises linearly from 5e-5 g²/Hz at 0.2 Hz to 0.1 g²/Hz
//! at 10 Hz. The table did not produce it at low frequency: the rigid path of table 5.4 (the
//! floor record itself, evaluated with the metrics of table 5.1 and the model's frequencies of
//! (6.1)) shows m1 = 0.013 g where the specification, scaled to the measured axis RMS of
//! table 5.2, gives 0.044 g. 5.7 drove the model with the measured table motion, and chapter 6
//! did too (table 6.2's Pyramid column is table 5.4's Skyhook model column), so the floor that
//! compares with chapters 5 and 6 is the delivered one.
//!
//! What is constrained, per axis (the rigid experiment row of table 5.4 and the rigid row of
//! table 5.2; bands 0.4 Hz wide at the (6.1) frequencies, table 5.1):
//! - x: m1 (0.58 Hz), m3 (2.79 Hz), its share of m6 (1.88 Hz) and of m7 (8 Hz), its total RMS;
//! - y: m4 (2.78 Hz), its shares of m6 and m7, its total RMS (m2 was not measured: 5.6.1, "not
//!   excited");
//! - z: m5 (1.93 Hz), its share of m7, its total RMS.
//!
//! What is the specification's: the shape everywhere else. The delivered PSD of each axis is
//! the `colored-measured` PSD times a smooth factor r(f): ln r is a C¹ cubic Hermite curve in
//! ln f through one knot per constraint (at the band centre, zero slope there, so it never
//! overshoots between knots), with one more knot at 5 Hz for the total RMS, held constant
//! outside the knots. Reconstructed where the text is silent: y and z take the x axis's
//! low-frequency factor at 0.58 Hz (no constraint below their first band); the combined bands
//! m6 and m7 are shared among their axes in the specification's proportions; and the axis RMS
//! are table 5.2's times one factor that puts m8 at the geometric mean of table 5.2's 1.07 g and
//! table 5.4's 1.016 g for the same floor (each 2.5 % away), so both tables are met within 5 %.
//! The knots are solved by Newton's method on the exact integrals of the PSD (Simpson).
//!
//! A random-phase realization of that PSD does not show exactly its band powers to the metrics'
//! estimator: Welch's method over five 20 s Hann segments of a 60 s record sees the beating of
//! neighbouring lines, and the bands of one realization scatter by up to about ±8 % from seed to
//! seed — more than the 5 % the row is to be met within. The experiment's floor was one
//! realization whose estimate *is* the row; so every realization of the delivered floor is
//! conditioned to it ([`RealizationTargets::condition`]): the lines inside each constrained band
//! are rescaled until the estimator of table 5.1 gives the band's target (three passes), and the
//! lines outside the bands are rescaled to keep the axis's power. Phases stay as drawn.

use super::spectrum::{WelchOptions, band_rms, welch};
use crate::units::G;
use num_complex::Complex;
use realfft::RealFftPlanner;
use serde::{Deserialize, Serialize};

/// Rescaling passes of [`RealizationTargets::condition`]: each removes most of the remaining
/// error (the leakage of the window across band edges); three leave it below 0.1 %.
const PASSES: usize = 3;

/// Table 5.4, Rigid, experiment [g]: m1, m3, m4, m5, m6, m7, m8.
pub const RIGID_EXPERIMENT_G: RigidRow =
    RigidRow { m1: 0.013, m3: 0.060, m4: 0.062, m5: 0.046, m6: 0.059, m7: 0.284, m8: 1.016 };

/// Table 5.2, Rigid: the floor's RMS acceleration per axis [g] (its f(x, y, z) is 1.07 g).
pub const RIGID_AXIS_RMS_G: [f64; 3] = [0.786, 0.608, 0.394];

/// The model's damped frequencies of (6.1) [Hz]: 1st rocking x, 1st rocking y, 2nd rocking x,
/// 2nd rocking y, vertical, yaw; table 5.4's bands are centred on them.
pub const MODEL_FREQUENCIES_HZ: [f64; 6] = [0.58, 0.45, 2.79, 2.78, 1.93, 1.88];

/// Width of a band metric [Hz] (5.3) and the high-frequency band's centre [Hz] (table 5.1).
const BAND_HZ: f64 = 0.4;
const HIGH_FREQUENCY_HZ: f64 = 8.0;
/// The extra knot that carries each axis's total RMS [Hz]: between the 2nd rocking bands and the
/// high-frequency band, where most of the power lies.
const TOTAL_KNOT_HZ: f64 = 5.0;

/// The rigid-path metrics the delivered floor reproduces [g].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidRow {
    /// 1st rocking x band, x axis.
    pub m1: f64,
    /// 2nd rocking x band, x axis.
    pub m3: f64,
    /// 2nd rocking y band, y axis.
    pub m4: f64,
    /// Vertical band, z axis.
    pub m5: f64,
    /// Yaw band, f(x, y).
    pub m6: f64,
    /// 8 Hz band, f(x, y, z).
    pub m7: f64,
    /// Overall RMS, f(x, y, z).
    pub m8: f64,
}

/// A smooth per-axis factor on a PSD: ln r(f) through knots (frequency [Hz], ln r), a cubic
/// Hermite curve in ln f with zero slope at every knot, constant outside them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AxisShaping {
    /// Knots (frequency [Hz], ln factor), in increasing frequency.
    pub knots: Vec<(f64, f64)>,
}

impl AxisShaping {
    /// The factor r(f).
    pub fn factor(&self, f: f64) -> f64 {
        let k = &self.knots;
        let Some((first, last)) = k.first().zip(k.last()) else { return 1.0 };
        if f <= first.0 {
            return first.1.exp();
        }
        if f >= last.0 {
            return last.1.exp();
        }
        let i = k.iter().rposition(|(fk, _)| *fk <= f).unwrap_or(0);
        let ((f0, u0), (f1, u1)) = (k[i], k[i + 1]);
        let t = (f / f0).ln() / (f1 / f0).ln();
        (u0 + (u1 - u0) * t * t * (3.0 - 2.0 * t)).exp()
    }
}

/// The band powers every realization of the delivered floor is conditioned to, per axis:
/// (lo [Hz], hi [Hz], power [(m/s²)²]) as the metrics' Welch estimate (table 5.1) sees it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RealizationTargets {
    /// The constrained bands of x, y and z.
    pub bands: [Vec<(f64, f64, f64)>; 3],
}

impl RealizationTargets {
    /// Rescales the FFT lines `lines` (spacing `df` [Hz], of a record sampled every `dt`) of one
    /// `axis` so that the record's own Welch estimate carries each band's target power, keeping
    /// the axis's total power and every phase.
    pub fn condition(&self, axis: usize, lines: &mut [Complex<f64>], df: f64, dt: f64) {
        let bands = &self.bands[axis];
        if bands.is_empty() || lines.len() < 2 {
            return;
        }
        let in_band = |k: usize| {
            let f = k as f64 * df;
            bands.iter().any(|(lo, hi, _)| f >= *lo && f <= *hi)
        };
        let power = |lines: &[Complex<f64>], inside: bool| -> f64 {
            lines
                .iter()
                .enumerate()
                .filter(|(k, _)| in_band(*k) == inside)
                .map(|(_, c)| c.norm_sqr())
                .sum()
        };
        let total = power(lines, true) + power(lines, false);
        let n = 2 * (lines.len() - 1);
        let ifft = RealFftPlanner::<f64>::new().plan_fft_inverse(n);
        for _ in 0..PASSES {
            let mut spectrum = lines.to_vec();
            let mut record = ifft.make_output_vec();
            ifft.process(&mut spectrum, &mut record).expect("buffer sizes from the plan");
            let psd = welch(&record, 1.0 / dt, &WelchOptions::default());
            for (lo, hi, target) in bands {
                let estimate = band_rms(&psd, *lo, *hi).powi(2);
                if estimate <= 0.0 {
                    continue;
                }
                let c = (target / estimate).sqrt();
                for (k, line) in lines.iter_mut().enumerate() {
                    let f = k as f64 * df;
                    if f >= *lo && f <= *hi {
                        *line *= c;
                    }
                }
            }
            let outside = power(lines, false);
            if outside > 0.0 {
                let c = ((total - power(lines, true)).max(0.0) / outside).sqrt();
                for (k, line) in lines.iter_mut().enumerate() {
                    if !in_band(k) {
                        *line *= c;
                    }
                }
            }
        }
    }
}

/// One constraint on one axis: the power [g²] the axis must carry over [lo, hi] [Hz].
#[derive(Debug, Clone, Copy)]
struct BandPower {
    lo: f64,
    hi: f64,
    power_g2: f64,
}

/// Composite Simpson integral of `g` over [lo, hi] with `n` (even) intervals.
fn simpson(g: impl Fn(f64) -> f64, lo: f64, hi: f64, n: usize) -> f64 {
    let h = (hi - lo) / n as f64;
    let inner: f64 =
        (1..n).map(|k| g(lo + k as f64 * h) * if k % 2 == 1 { 4.0 } else { 2.0 }).sum();
    (g(lo) + g(hi) + inner) * h / 3.0
}

fn band(centre: f64) -> (f64, f64) {
    (centre - 0.5 * BAND_HZ, centre + 0.5 * BAND_HZ)
}

/// Solves the free knots of one axis so that `base · r` carries every target power.
/// `fixed` knots keep their value; `free` frequencies get one unknown each, in the order of
/// `targets` (as many unknowns as targets).
fn solve_axis(
    base: &dyn Fn(f64) -> f64,
    fixed: &[(f64, f64)],
    free: &[f64],
    targets: &[BandPower],
    spectrum_range: (f64, f64),
) -> AxisShaping {
    assert_eq!(free.len(), targets.len(), "one free knot per constraint");
    let shaping = |u: &[f64]| {
        let mut knots: Vec<(f64, f64)> = fixed.to_vec();
        knots.extend(free.iter().zip(u).map(|(f, u)| (*f, *u)));
        knots.sort_by(|a, b| a.0.total_cmp(&b.0));
        AxisShaping { knots }
    };
    let residual = |u: &[f64]| -> Vec<f64> {
        let s = shaping(u);
        targets
            .iter()
            .map(|t| {
                let (lo, hi) = (t.lo.max(spectrum_range.0), t.hi.min(spectrum_range.1));
                let n = (((hi - lo) / 0.002).ceil() as usize).max(2);
                let p = simpson(|f| base(f) * s.factor(f), lo, hi, n + n % 2);
                (p / t.power_g2).ln()
            })
            .collect()
    };
    let mut u = vec![0.0; free.len()];
    for _ in 0..60 {
        let r = residual(&u);
        if r.iter().all(|v| v.abs() < 1e-12) {
            break;
        }
        let n = u.len();
        let h = 1e-6;
        let jac = nalgebra::DMatrix::from_fn(n, n, |row, col| {
            let mut up = u.clone();
            up[col] += h;
            (residual(&up)[row] - r[row]) / h
        });
        let step = jac
            .lu()
            .solve(&nalgebra::DVector::from_vec(r))
            .expect("band powers depend on their own knots");
        for (ui, si) in u.iter_mut().zip(step.iter()) {
            *ui -= si;
        }
    }
    shaping(&u)
}

/// The per-axis factors that turn the `colored-measured` PSD `base(axis, f)` [g²/Hz] into the
/// delivered floor (module docs), for a spectrum with power on `spectrum_range` [Hz], and the
/// band targets its realizations are conditioned to.
pub fn delivered_shaping(
    base: &dyn Fn(usize, f64) -> f64,
    spectrum_range: (f64, f64),
) -> ([AxisShaping; 3], RealizationTargets) {
    let row = RIGID_EXPERIMENT_G;
    let [f1x, _, f2x, f2y, fz, fpsi] = MODEL_FREQUENCIES_HZ;
    let power_in = |axis: usize, (lo, hi): (f64, f64)| {
        simpson(|f| base(axis, f), lo.max(spectrum_range.0), hi.min(spectrum_range.1), 2000)
    };
    // The combined bands shared among their axes as the specification shares them.
    let share = |axes: &[usize], centre: f64, axis: usize| {
        power_in(axis, band(centre)) / axes.iter().map(|&a| power_in(a, band(centre))).sum::<f64>()
    };
    let level = (row.m8 * RIGID_AXIS_RMS_G.iter().map(|v| v * v).sum::<f64>().sqrt()).sqrt()
        / RIGID_AXIS_RMS_G.iter().map(|v| v * v).sum::<f64>().sqrt();
    let target = |(lo, hi): (f64, f64), power_g2: f64| BandPower { lo, hi, power_g2 };
    let total = |axis: usize| target(spectrum_range, (level * RIGID_AXIS_RMS_G[axis]).powi(2));
    let yaw = |axis| target(band(fpsi), share(&[0, 1], fpsi, axis) * row.m6.powi(2));
    let high = |axis| {
        target(band(HIGH_FREQUENCY_HZ), share(&[0, 1, 2], HIGH_FREQUENCY_HZ, axis) * row.m7.powi(2))
    };
    let x_targets = [
        target(band(f1x), row.m1.powi(2)),
        yaw(0),
        target(band(f2x), row.m3.powi(2)),
        total(0),
        high(0),
    ];
    let y_targets = [yaw(1), target(band(f2y), row.m4.powi(2)), total(1), high(1)];
    let z_targets = [target(band(fz), row.m5.powi(2)), total(2), high(2)];
    let x = solve_axis(
        &|f| base(0, f),
        &[],
        &[f1x, fpsi, f2x, TOTAL_KNOT_HZ, HIGH_FREQUENCY_HZ],
        &x_targets,
        spectrum_range,
    );
    let low = [(f1x, x.knots[0].1)];
    let y = solve_axis(
        &|f| base(1, f),
        &low,
        &[fpsi, f2y, TOTAL_KNOT_HZ, HIGH_FREQUENCY_HZ],
        &y_targets,
        spectrum_range,
    );
    let z = solve_axis(
        &|f| base(2, f),
        &low,
        &[fz, TOTAL_KNOT_HZ, HIGH_FREQUENCY_HZ],
        &z_targets,
        spectrum_range,
    );
    // The realizations keep the band targets, not the totals (those the line powers carry).
    let bands = |targets: &[BandPower]| -> Vec<(f64, f64, f64)> {
        targets
            .iter()
            .filter(|t| t.hi - t.lo < 1.0)
            .map(|t| (t.lo, t.hi, t.power_g2 * G * G))
            .collect()
    };
    let realization =
        RealizationTargets { bands: [bands(&x_targets), bands(&y_targets), bands(&z_targets)] };
    ([x, y, z], realization)
}
