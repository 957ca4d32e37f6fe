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
    /// Why an m̂ is undefined (NaN), one note per band: its input carries almost no power
    /// (see [`EMPTY_BAND_FRACTION`]). Empty when every m̂ is defined.
    #[serde(default)]
    pub m_hat_undefined: Vec<String>,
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

/// An input bin under this fraction of its band's mean input PSD carries no pseudo-
/// transmissibility (6.4's T = S_out/S_in would divide by almost nothing there): it adds nothing
/// to m̂. With Welch's Hann window a broadband floor's bins stay within a few decades of their
/// band's mean, so only bins without input are dropped.
pub const EMPTY_BIN_FRACTION: f64 = 1e-3;

/// A band whose mean input PSD, on any of its axes, is under this fraction of the floor's mean
/// PSD over all seven bands of that axis (or of which less than half the width is excited,
/// [`EMPTY_BIN_FRACTION`]) has no m̂: the floor does not excite it, so no
/// transmissibility can be read there. Its m̂ is NaN (null in JSON) and
/// [`Metrics::m_hat_undefined`] says why — never a ratio of two noise floors (a 20 s run once
/// gave m̂2 = 4·10⁸ where the delivered floor's y input nearly vanishes at 0.44 Hz).
pub const EMPTY_BAND_FRACTION: f64 = 1e-6;

/// The mean of `psd` over the bins whose centres lie in [lo, hi].
fn band_mean(psd: &Spectrum, lo: f64, hi: f64) -> f64 {
    let inside: Vec<f64> = psd
        .frequency_hz
        .iter()
        .zip(&psd.value)
        .filter(|(f, _)| (lo..=hi).contains(*f))
        .map(|(_, v)| *v)
        .collect();
    inside.iter().sum::<f64>() / inside.len().max(1) as f64
}

/// T = S_out/S_in per bin of one axis, and the mask of the bins it is read on (1, else 0): a
/// bin whose input is under [`EMPTY_BIN_FRACTION`] of the mean input of the band it lies in
/// carries none.
fn pseudo_transmissibility(
    out: &Spectrum,
    input: &Spectrum,
    bands: &[(f64, f64)],
) -> (Spectrum, Spectrum) {
    let means: Vec<f64> = bands.iter().map(|(lo, hi)| band_mean(input, *lo, *hi)).collect();
    let (mut value, mut mask) = (Vec::new(), Vec::new());
    for (f, (o, i)) in out.frequency_hz.iter().zip(out.value.iter().zip(&input.value)) {
        let floor = bands
            .iter()
            .zip(&means)
            .filter(|((lo, hi), _)| (*lo..=*hi).contains(f))
            .map(|(_, m)| EMPTY_BIN_FRACTION * m)
            .fold(0.0, f64::max);
        let read = *i > floor && *i > 0.0;
        value.push(if read { o / i } else { 0.0 });
        mask.push(if read { 1.0 } else { 0.0 });
    }
    let spectrum = |value| Spectrum { frequency_hz: out.frequency_hz.clone(), value };
    (spectrum(value), spectrum(mask))
}

/// m̂1–m̂7 (6.4) from the corner's PSDs `spectra` and the floor's acceleration: in the band-RMS
/// reading √((1/B)∫_B T df) and as areas ∫_B √T df, each per axis and combined by f over the
/// band's axes, T read only where the floor excites the band (bins dropped by
/// [`EMPTY_BIN_FRACTION`] leave the band's width B to the bins that remain, so a rigid path is
/// still 1 per axis); undefined (NaN, with a note) where the band's input is empty
/// ([`EMPTY_BAND_FRACTION`]) or fewer than half its width carries input.
fn pseudo_metrics(
    spectra: &[Spectrum; 3],
    floor: &[Vec<f64>; 3],
    fs: f64,
    freqs: &ModeFrequencies,
    o: &MetricOptions,
) -> ([f64; 7], [f64; 7], Vec<String>) {
    let ranges = metric_bands(freqs, o);
    let input = floor.each_ref().map(|x| welch(x, fs, &o.welch));
    let read: [(Spectrum, Spectrum); 3] =
        std::array::from_fn(|a| pseudo_transmissibility(&spectra[a], &input[a], &ranges));
    // The amplitude pseudo-transmissibility √T, whose band "PSD integral" is ∫_B √T df.
    let amplitude: [Spectrum; 3] = read.each_ref().map(|(ratio, _)| Spectrum {
        frequency_hz: ratio.frequency_hz.clone(),
        value: ratio.value.iter().map(|t| t.sqrt()).collect(),
    });
    let (mut band_rms_hat, mut area_hat) = ([0.0; 7], [0.0; 7]);
    let mut empty = empty_bands(&input, &ranges, &bands(freqs, o));
    for (k, (centre, axes)) in bands(freqs, o).iter().enumerate() {
        let (lo, hi) = (centre - 0.5 * o.band_hz, centre + 0.5 * o.band_hz);
        let (mut rms2, mut area2) = (0.0, 0.0);
        for &a in axes.iter() {
            let (ratio, mask) = &read[a];
            // The width T is read on (band_rms returns √∫, hence the squares); the whole band
            // where no bin was dropped, so that a fully excited band is computed as before.
            let dropped = mask.frequency_hz.iter().zip(&mask.value).any(|(f, m)| {
                *m == 0.0 && (lo - 0.5 * ratio.df()..=hi + 0.5 * ratio.df()).contains(f)
            });
            let width = if dropped { band_rms(mask, lo, hi).powi(2) } else { o.band_hz };
            if width < 0.5 * o.band_hz && !empty.iter().any(|(e, _)| *e == k) {
                empty.push((
                    k,
                    format!(
                        "m̂{}: the floor excites only {width:.2} Hz of the {lo:.2}–{hi:.2} Hz band on {}: no transmissibility can be read there",
                        k + 1,
                        ["x", "y", "z"][a]
                    ),
                ));
            }
            rms2 += band_rms(ratio, lo, hi).powi(2) / width;
            let root_area = band_rms(&amplitude[a], lo, hi);
            area2 += if dropped {
                (root_area.powi(2) * o.band_hz / width).powi(2)
            } else {
                root_area.powi(4)
            };
        }
        (band_rms_hat[k], area_hat[k]) = (rms2.sqrt(), area2.sqrt());
    }
    empty.sort_by_key(|(k, _)| *k);
    for (k, _) in &empty {
        (band_rms_hat[*k], area_hat[*k]) = (f64::NAN, f64::NAN);
    }
    (band_rms_hat, area_hat, empty.into_iter().map(|(_, n)| n).collect())
}

/// The notes of the bands whose input is empty on one of their axes ([`EMPTY_BAND_FRACTION`]).
fn empty_bands(
    input: &[Spectrum; 3],
    bands: &[(f64, f64)],
    all: &[(f64, &[usize])],
) -> Vec<(usize, String)> {
    let mut notes = Vec::new();
    for (k, ((lo, hi), (_, axes))) in bands.iter().zip(all).enumerate() {
        for &a in axes.iter() {
            let overall = bands.iter().map(|(l, h)| band_mean(&input[a], *l, *h)).sum::<f64>()
                / bands.len() as f64;
            let here = band_mean(&input[a], *lo, *hi);
            if !(here >= EMPTY_BAND_FRACTION * overall && here > 0.0) {
                notes.push((
                    k,
                    format!(
                        "m̂{}: the floor carries almost no power in {lo:.2}–{hi:.2} Hz on {} ({here:.1e} of a band mean of {overall:.1e} (m/s²)²/Hz): no transmissibility can be read there",
                        k + 1,
                        ["x", "y", "z"][a]
                    ),
                ));
                break;
            }
        }
    }
    notes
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
    let hats = floor_acc.map(|floor| pseudo_metrics(&spectra, floor, fs, freqs, o));
    let (m_hat, m_hat_area, m_hat_undefined) = match hats {
        Some((b, a, notes)) => (Some(b), Some(a), notes),
        None => (None, None, Vec::new()),
    };
    Metrics { m, m_hat, m_hat_area, m_hat_undefined, rms_axis_mps2, peak_axis_mps2 }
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

#[cfg(test)]
mod tests {
    use super::*;

    /// m̂ is guarded where the floor does not excite a band: a floor of sines that leaves the 1st
    /// rocking y band (0.2–0.6 Hz on y) empty gives m̂2 undefined with its reason, and every other
    /// m̂ finite and of the rigid size (the corner moves with the floor).
    #[test]
    fn an_empty_input_band_has_no_m_hat() {
        let fs = 100.0;
        let n = 12_000;
        let sines = |fs_hz: &[f64]| -> Vec<f64> {
            (0..n)
                .map(|k| {
                    let t = k as f64 / fs;
                    fs_hz.iter().map(|f| (2.0 * std::f64::consts::PI * f * t).sin()).sum()
                })
                .collect()
        };
        // x and z excite every band; y only above 1 Hz (nothing in m2's 0.2–0.6 Hz).
        let broad: Vec<f64> = (1..200).map(|j| 0.05 * j as f64).collect();
        let high: Vec<f64> = broad.iter().copied().filter(|f| *f > 1.0).collect();
        let floor = [sines(&broad), sines(&high), sines(&broad)];
        let zero = [vec![0.0; n], vec![0.0; n], vec![0.0; n]];
        let f = ModeFrequencies {
            rocking1_x: 0.5,
            rocking1_y: 0.4,
            rocking2_x: 2.8,
            rocking2_y: 2.7,
            vertical: 2.0,
            yaw: 1.2,
        };
        let m = compute(&floor, &zero, Some(&floor), fs, &f, &MetricOptions::default());
        let area = m.m_hat_area.unwrap();
        assert!(area[1].is_nan(), "m̂2 = {}", area[1]);
        assert_eq!(m.m_hat_undefined.len(), 1, "{:?}", m.m_hat_undefined);
        assert!(m.m_hat_undefined[0].starts_with("m̂2") && m.m_hat_undefined[0].contains(" on y"));
        let rigid = rigid_m_hat_area(&MetricOptions::default());
        for k in [0, 2, 3, 4, 5, 6] {
            assert!(
                (area[k] / rigid[k] - 1.0).abs() < 0.05,
                "m̂{}: {} against {}",
                k + 1,
                area[k],
                rigid[k]
            );
        }
    }
}
