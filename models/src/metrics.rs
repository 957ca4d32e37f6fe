//! The performance metrics of table 5.1 at the cabinet top corner, and the pseudo-
//! transmissibility metrics m̂1–m̂7 of 6.4.
//!
//! m1–m7 are band RMS accelerations over 0.4 Hz bands centred on the modal frequencies (5.3):
//! m1 1st rocking x (x axis), m2 1st rocking y (y), m3 2nd rocking x (x), m4 2nd rocking y (y),
//! m5 vertical translation (z), m6 yaw f(x, y), m7 high frequency near 8 Hz f(x, y, z); m8 the
//! overall RMS f(x, y, z); m9 the peak acceleration max(x, y, z); m10 the peak relative
//! displacement max(x, y, z). f(x, y, z) is √(x² + y² + z²) for RMS values and the largest axis
//! for maxima (5.3).
//!
//! m̂_i replace the output PSD by the pseudo-transmissibility T = S_out/S_in per axis (6.4),
//! "the area under the transmissibility curves". Of the readings of that phrase, the one that
//! fits the dissertation's own numbers (docs/validation.md derives it from tables 5.4, 6.3 and
//! 6.4) is the area under the amplitude pseudo-transmissibility, A_i = ∫_B √T df [Hz] per axis,
//! combined over the band's axes by f: 0.4 per axis for a rigid connection (0.4 √2 for m̂6, 0.4 √3
//! for m̂7). The earlier reading, the band RMS √((1/B)∫_B T df) (1 per axis for a rigid path), is
//! kept as [`Metrics::m_hat_band_rms`].
//!
pub mod table;

pub use table::Metric;

use crate::signals::{Spectrum, WelchOptions, band_rms, welch};
use crate::suspension::{Mode, ModeKind, Suspension};
use serde::{Deserialize, Serialize};

/// The stiffness a simulation integrates, and so the modes its bands centre on.
///
/// **The rule** (one for every command): the 0.4 Hz bands of m1–m6 (and m̂1–m̂6) sit on the
/// modes of the system being measured, as its engine sees them. 5.3 puts the bands "around the
/// modes" of the PSD measured (fig. 5.11); 6.4 adds that perturbations shift the natural
/// frequencies, which is why a comparison across shifted systems uses m̂ — so a band follows its
/// own system's mode, not another system's. Both co-simulation plants (the Rapier scene and the
/// reference plant of `mrsim run`, the plant FMU, `mrsim ssp`) integrate the weight's geometric
/// (preload) stiffness, so their bands sit on the modes with it ([`Stiffness::WithPreload`]: 0.488,
/// 0.184, 2.702, 2.660, 1.995, 1.746 Hz for the Pyramid); the chapter 6 studies run
/// the dissertation's small-angle model without it ([`Stiffness::WithoutPreload`]: 0.619, 0.439,
/// 2.846, 2.812, 2.026, 1.770 Hz). Given frequencies (`--mode-frequencies`) override the rule.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Stiffness {
    /// With the geometric (preload) stiffness of the weight: the co-simulation plants.
    WithPreload,
    /// Without it: the reference model of chapters 4 and 6 as the studies integrate it.
    WithoutPreload,
}

impl Stiffness {
    /// What the rule centres the bands on, in words for the outputs that state it.
    pub fn describe(self) -> &'static str {
        match self {
            Stiffness::WithPreload => "the plant's modes with the weight's preload stiffness",
            Stiffness::WithoutPreload => "the reference model's modes without preload stiffness",
        }
    }
}

/// The modal frequencies the band metrics are centred on [Hz].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ModeFrequencies {
    /// 1st rocking x.
    pub rocking1_x: f64,
    /// 1st rocking y.
    pub rocking1_y: f64,
    /// 2nd rocking x.
    pub rocking2_x: f64,
    /// 2nd rocking y.
    pub rocking2_y: f64,
    /// Vertical translation.
    pub vertical: f64,
    /// Yaw.
    pub yaw: f64,
}

impl ModeFrequencies {
    /// The band centres of `sus` by the rule of [`Stiffness`]; None when the suspension lacks a
    /// mode of table 5.1 (with the preload stiffness, a cabinet whose weight outweighs its
    /// springs has fewer than six oscillating modes) or its mass matrix is singular.
    pub fn of(sus: &Suspension, stiffness: Stiffness) -> Option<Self> {
        let modes = sus.modes_with(stiffness == Stiffness::WithPreload)?;
        Self::from_modes(&modes)
    }

    /// The six centres in the order of table 5.1's m1–m6: 1st rocking x and y, 2nd rocking x
    /// and y, vertical, yaw.
    pub fn as_array(&self) -> [f64; 6] {
        [
            self.rocking1_x,
            self.rocking1_y,
            self.rocking2_x,
            self.rocking2_y,
            self.vertical,
            self.yaw,
        ]
    }

    /// From a modal analysis (the first mode of each kind and order).
    pub fn from_modes(modes: &[Mode]) -> Option<Self> {
        let nth = |kind: ModeKind, k: usize| {
            modes.iter().filter(|m| m.kind == kind).nth(k).map(|m| m.frequency_hz)
        };
        Some(Self {
            rocking1_x: nth(ModeKind::RockingX, 0)?,
            rocking1_y: nth(ModeKind::RockingY, 0)?,
            rocking2_x: nth(ModeKind::RockingX, 1)?,
            rocking2_y: nth(ModeKind::RockingY, 1)?,
            vertical: nth(ModeKind::Vertical, 0)?,
            yaw: nth(ModeKind::Yaw, 0)?,
        })
    }
}

/// Options of the metrics.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MetricOptions {
    /// Width of each band [Hz] (0.4 Hz, 5.3).
    pub band_hz: f64,
    /// Centre of the high-frequency band [Hz] (≈ 8 Hz, 5.3).
    pub high_frequency_hz: f64,
    /// The PSD estimator.
    pub welch: WelchOptions,
}

impl Default for MetricOptions {
    fn default() -> Self {
        Self { band_hz: 0.4, high_frequency_hz: 8.0, welch: WelchOptions::default() }
    }
}

/// The metrics in SI units: m1–m9 in m/s², m10 in m; m̂1–m̂7 dimensionless.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Metrics {
    /// m1 … m10.
    pub m: [f64; 10],
    /// m̂1 … m̂7 in the band-RMS reading √((1/B)∫_B S_out/S_in df) (1 per axis for a rigid path),
    /// when the floor input is known; the same as [`Metrics::m_hat_band_rms`], under its old name.
    pub m_hat: Option<[f64; 7]>,
    /// m̂1 … m̂7 as 6.4 defines them: the area ∫_B √(S_out/S_in) df under the amplitude
    /// pseudo-transmissibility [Hz] (0.4 per axis for a rigid path), when the floor is known.
    #[serde(default)]
    pub m_hat_area: Option<[f64; 7]>,
    /// Per-axis RMS acceleration at the corner [m/s²].
    pub rms_axis_mps2: [f64; 3],
    /// Per-axis peak acceleration at the corner [m/s²].
    pub peak_axis_mps2: [f64; 3],
}

fn rms(x: &[f64]) -> f64 {
    (x.iter().map(|v| v * v).sum::<f64>() / x.len().max(1) as f64).sqrt()
}

fn peak(x: &[f64]) -> f64 {
    x.iter().fold(0.0, |m, v| m.max(v.abs()))
}

/// The axes each of m1–m7 combines by f (table 5.1): x, y, x, y, z, (x, y), (x, y, z).
const BAND_AXES: [&[usize]; 7] = [&[0], &[1], &[0], &[1], &[2], &[0, 1], &[0, 1, 2]];

/// Band centres and axes of m1–m7: (centre, axes combined by f).
fn bands(f: &ModeFrequencies, o: &MetricOptions) -> [(f64, &'static [usize]); 7] {
    let centres = [
        f.rocking1_x,
        f.rocking1_y,
        f.rocking2_x,
        f.rocking2_y,
        f.vertical,
        f.yaw,
        o.high_frequency_hz,
    ];
    std::array::from_fn(|k| (centres[k], BAND_AXES[k]))
}

/// The frequency ranges [Hz] of m1–m7 (table 5.1): each band `o.band_hz` wide about its centre.
pub fn metric_bands(f: &ModeFrequencies, o: &MetricOptions) -> [(f64, f64); 7] {
    let half = 0.5 * o.band_hz;
    bands(f, o).map(|(centre, _)| (centre - half, centre + half))
}

/// The m̂1–m̂7 areas of a rigid mount [Hz] (6.4): √T = 1 over each band of each axis, so a band
/// `o.band_hz` wide gives that much per axis, combined over the band's axes by f (√Σ x²).
pub fn rigid_m_hat_area(o: &MetricOptions) -> [f64; 7] {
    BAND_AXES.map(|axes| o.band_hz * (axes.len() as f64).sqrt())
}

/// Combines band values of several axes by f of table 5.1: √Σ x².
fn combine(spectra: &[Spectrum; 3], axes: &[usize], lo: f64, hi: f64, normalize: f64) -> f64 {
    axes.iter().map(|&a| band_rms(&spectra[a], lo, hi).powi(2) / normalize).sum::<f64>().sqrt()
}

/// Computes the metrics from the corner acceleration and relative displacement (per axis,
/// sampled at `fs`), the floor acceleration for m̂ (optional) and the modal frequencies.
///
/// ```
/// use models::metrics::{compute, MetricOptions, ModeFrequencies};
/// let fs = 200.0;
/// let t: Vec<f64> = (0..40_000).map(|k| k as f64 / fs).collect();
/// let z: Vec<f64> = t.iter().map(|t| (2.0 * std::f64::consts::PI * 2.0 * t).sin()).collect();
/// let zero = vec![0.0; t.len()];
/// let f = ModeFrequencies { rocking1_x: 0.5, rocking1_y: 0.4, rocking2_x: 2.8, rocking2_y: 2.7, vertical: 2.0, yaw: 1.2 };
/// let m = compute(&[zero.clone(), zero.clone(), z], &[zero.clone(), zero.clone(), zero], None, fs, &f, &MetricOptions::default());
/// assert!((m.m[4] - 1.0 / 2f64.sqrt()).abs() < 1e-3); // m5: the 2 Hz sine's RMS
/// ```
pub fn compute(
    corner_acc: &[Vec<f64>; 3],
    corner_rel_disp: &[Vec<f64>; 3],
    floor_acc: Option<&[Vec<f64>; 3]>,
    fs: f64,
    freqs: &ModeFrequencies,
    o: &MetricOptions,
) -> Metrics {
    let spectra = corner_acc.each_ref().map(|x| welch(x, fs, &o.welch));
    let half = 0.5 * o.band_hz;
    let mut m = [0.0; 10];
    for (k, (centre, axes)) in bands(freqs, o).iter().enumerate() {
        m[k] = combine(&spectra, axes, centre - half, centre + half, 1.0);
    }
    let rms_axis_mps2 = corner_acc.each_ref().map(|x| rms(x));
    let peak_axis_mps2 = corner_acc.each_ref().map(|x| peak(x));
    m[7] = rms_axis_mps2.iter().map(|v| v * v).sum::<f64>().sqrt();
    m[8] = peak_axis_mps2.iter().fold(0.0, |a: f64, b| a.max(*b));
    m[9] = corner_rel_disp.iter().map(|x| peak(x)).fold(0.0, f64::max);
    let hats = floor_acc.map(|floor| {
        let input = floor.each_ref().map(|x| welch(x, fs, &o.welch));
        let ratio: [Spectrum; 3] = std::array::from_fn(|a| Spectrum {
            frequency_hz: spectra[a].frequency_hz.clone(),
            value: spectra[a]
                .value
                .iter()
                .zip(&input[a].value)
                .map(|(o, i)| if *i > 0.0 { o / i } else { 0.0 })
                .collect(),
        });
        // The amplitude pseudo-transmissibility √T, whose band "PSD integral" is ∫_B √T df.
        let amplitude: [Spectrum; 3] = ratio.each_ref().map(|r| Spectrum {
            frequency_hz: r.frequency_hz.clone(),
            value: r.value.iter().map(|t| t.sqrt()).collect(),
        });
        let (mut band_rms_hat, mut area_hat) = ([0.0; 7], [0.0; 7]);
        for (k, (centre, axes)) in bands(freqs, o).iter().enumerate() {
            let (lo, hi) = (centre - half, centre + half);
            // √((1/B)∫_B T df) per axis, combined by f over the band's axes.
            band_rms_hat[k] = combine(&ratio, axes, lo, hi, o.band_hz);
            // ∫_B √T df per axis (band_rms returns √∫, hence the square), combined by f.
            area_hat[k] =
                axes.iter().map(|&a| band_rms(&amplitude[a], lo, hi).powi(4)).sum::<f64>().sqrt();
        }
        (band_rms_hat, area_hat)
    });
    Metrics {
        m,
        m_hat: hats.map(|h| h.0),
        m_hat_area: hats.map(|h| h.1),
        rms_axis_mps2,
        peak_axis_mps2,
    }
}

impl Metrics {
    /// m̂1 … m̂7 in the band-RMS reading (an alias of the `m_hat` field, named by definition).
    pub fn m_hat_band_rms(&self) -> Option<[f64; 7]> {
        self.m_hat
    }
}

impl Metrics {
    /// The metrics in the dissertation's display units: m1–m9 in g, m10 in inches.
    pub fn display(&self) -> [f64; 10] {
        let mut d = self.m.map(|v| v / crate::units::G);
        d[9] = self.m[9] / crate::units::INCH_M;
        d
    }
}
