//! Floor disturbances synthesized from a one-sided acceleration PSD per axis (5.5.3): random
//! phase, deterministic amplitude, inverse real FFT; velocity and displacement follow in the
//! frequency domain (dividing by iω and −ω²), so the three are exactly consistent.

use super::delivered::{AxisShaping, RealizationTargets, delivered_shaping};
use super::record::FloorRecord;
use crate::units::G;
use num_complex::Complex;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use realfft::RealFftPlanner;
use serde::{Deserialize, Serialize};

/// A one-sided acceleration PSD per axis [(m/s²)²/Hz], zero outside [lo, hi].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FloorSpectrum {
    /// Name of the disturbance.
    pub name: String,
    /// Breakpoints (frequency [Hz], PSD [g²/Hz]) of the common shape, interpolated linearly in
    /// frequency, or log-log where `log_log` is set.
    pub shape: Vec<(f64, f64)>,
    /// Interpolate the shape log-log instead of linearly.
    pub log_log: bool,
    /// Per-axis factor on the shape.
    pub axis_scale: [f64; 3],
    /// Per-axis smooth factors on top of the scaled shape (the delivered floor), if any.
    #[serde(default)]
    pub shaping: Option<[AxisShaping; 3]>,
    /// Band levels every realization is conditioned to (the delivered floor), if any.
    #[serde(default)]
    pub realization: Option<RealizationTargets>,
}

/// The built-in disturbances.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum DisturbanceKind {
    /// 'Colored' (5.5.3): linear in frequency from 5e-5 g²/Hz at 0.2 Hz to 0.1 g²/Hz at 10 Hz,
    /// on all three axes, as specified ('Desired' of fig. 5.26).
    Colored,
    /// The Colored profile scaled per axis to the floor RMS the shake table actually produced
    /// (table 5.2, Rigid: 0.786, 0.608, 0.394 g; 'Measured' of fig. 5.26).
    ColoredMeasured,
    /// The Colored floor as the shake table delivered it: `ColoredMeasured` shaped smoothly per
    /// axis so that, as a rigid path, it reproduces table 5.4's Rigid experiment row at the (6.1)
    /// frequencies and table 5.2's axis RMS (derivation in `signals::delivered`). What the
    /// dissertation's model was driven with (5.7) and what compares with chapters 5 and 6.
    ColoredDelivered,
    /// 'Rep. Launch' (5.5.3, fig. 5.24): a reconstruction of the STS-31 mobile launch platform
    /// floor, 1–10 Hz with most power in 4–10 Hz, scaled to the rigid RMS of table 5.3: the
    /// specification.
    Launch,
    /// The Rep. Launch specification as the shake table delivered it: the `launch` shape times
    /// the per-axis delivery factor r(f) the Colored floor identified (the table and the loaded
    /// cabinet, not the spectrum, set it: [`super::delivered`]), scaled per axis to table 5.3's
    /// Rigid RMS.
    LaunchDelivered,
}

crate::named_enum!(DisturbanceKind, "floor" {
    Colored => "colored",
        "Colored noise (5.5.3): 5e-5 g²/Hz at 0.2 Hz rising linearly to 0.1 g²/Hz at 10 Hz, every axis";
    ColoredMeasured => "colored-measured",
        "Colored scaled per axis to the floor RMS the shake table produced (table 5.2 Rigid)";
    ColoredDelivered => "colored-delivered",
        "Colored as the shake table delivered it: shaped per axis so that the floor itself reproduces table 5.4's Rigid row at the (6.1) frequencies and table 5.2's axis RMS (the floor the dissertation's model was driven with, 5.7)";
    Launch => "launch",
        "Representative STS-31 launch floor (fig. 5.24, reconstructed), scaled to table 5.3 Rigid: the specification";
    LaunchDelivered => "launch-delivered",
        "The launch floor as the shake table delivered it: its shape times the table's per-axis delivery factor identified on the Colored floor, scaled to table 5.3 Rigid";
});

/// Table 5.3, Rigid: the Rep. Launch floor's RMS acceleration per axis [g].
pub const LAUNCH_RIGID_AXIS_RMS_G: [f64; 3] = [1.59, 1.30, 0.494];

impl DisturbanceKind {
    /// The spectrum of this disturbance.
    pub fn spectrum(self) -> FloorSpectrum {
        let colored = vec![(0.2, 5e-5), (10.0, 0.1)];
        // ∫ of the colored shape over 0.2–10 Hz [g²]: the trapezoid.
        let colored_power = 0.5 * (5e-5 + 0.1) * (10.0 - 0.2);
        match self {
            Self::Colored => FloorSpectrum {
                name: self.name().into(),
                shape: colored,
                log_log: false,
                axis_scale: [1.0; 3],
                shaping: None,
                realization: None,
            },
            Self::ColoredMeasured => FloorSpectrum {
                name: self.name().into(),
                shape: colored,
                log_log: false,
                axis_scale: super::delivered::RIGID_AXIS_RMS_G
                    .map(|rms: f64| rms * rms / colored_power),
                shaping: None,
                realization: None,
            },
            Self::ColoredDelivered => {
                static SHAPING: std::sync::OnceLock<([AxisShaping; 3], RealizationTargets)> =
                    std::sync::OnceLock::new();
                let measured = Self::ColoredMeasured.spectrum();
                let range = (measured.shape[0].0, measured.shape[measured.shape.len() - 1].0);
                let (shaping, targets) = SHAPING.get_or_init(|| {
                    delivered_shaping(&|axis, f| measured.psd(axis, f) / (G * G), range)
                });
                FloorSpectrum {
                    name: self.name().into(),
                    shaping: Some(shaping.clone()),
                    realization: Some(targets.clone()),
                    ..measured
                }
            }
            Self::Launch => {
                // Reconstructed shape (fig. 5.24 is a plot only): rising log-log from 0.02 at
                // 1 Hz to 1 at 4 Hz, flat to 10 Hz, so 85 % of the power lies in 4–10 Hz.
                let shape = vec![(1.0, 0.02), (4.0, 1.0), (10.0, 1.0)];
                let spectrum = FloorSpectrum {
                    name: self.name().into(),
                    shape,
                    log_log: true,
                    axis_scale: [1.0; 3],
                    shaping: None,
                    realization: None,
                };
                let power = spectrum.shape_power();
                FloorSpectrum {
                    axis_scale: LAUNCH_RIGID_AXIS_RMS_G.map(|rms: f64| rms * rms / power),
                    ..spectrum
                }
            }
            Self::LaunchDelivered => {
                // Reconstructed (the text gives the launch floor's delivered levels only as table
                // 5.3's Rigid RMS): the delivery factor is the table's and the loaded cabinet's,
                // so the Colored floor's r(f) carries over; its absolute level drops out in the
                // per-axis scaling to table 5.3's Rigid RMS. No realization conditioning: no band
                // of the launch floor's rigid row is tabled.
                let shaping = Self::ColoredDelivered.spectrum().shaping;
                let shaped = FloorSpectrum {
                    name: self.name().into(),
                    axis_scale: [1.0; 3],
                    shaping,
                    realization: None,
                    ..Self::Launch.spectrum()
                };
                let axis_scale = std::array::from_fn(|a| {
                    let power = shaped.integral(|f| shaped.psd(a, f)) / (G * G);
                    LAUNCH_RIGID_AXIS_RMS_G[a].powi(2) / power
                });
                FloorSpectrum { axis_scale, ..shaped }
            }
        }
    }
}

impl FloorSpectrum {
    /// The shape at `f` [g²/Hz] (0 outside the breakpoints).
    pub fn shape_at(&self, f: f64) -> f64 {
        let s = &self.shape;
        if s.is_empty() || f < s[0].0 || f > s[s.len() - 1].0 {
            return 0.0;
        }
        for w in s.windows(2) {
            let ((f0, p0), (f1, p1)) = (w[0], w[1]);
            if f <= f1 {
                let t = if self.log_log {
                    (f / f0).ln() / (f1 / f0).ln()
                } else {
                    (f - f0) / (f1 - f0)
                };
                return if self.log_log {
                    (p0.ln() + t * (p1.ln() - p0.ln())).exp()
                } else {
                    p0 + t * (p1 - p0)
                };
            }
        }
        s[s.len() - 1].1
    }

    /// The one-sided PSD of axis `axis` at `f` [(m/s²)²/Hz].
    pub fn psd(&self, axis: usize, f: f64) -> f64 {
        let shaped = self.shaping.as_ref().map_or(1.0, |s| s[axis].factor(f));
        self.axis_scale[axis] * self.shape_at(f) * shaped * G * G
    }

    /// ∫ shape df [g²], by fine trapezoids.
    fn shape_power(&self) -> f64 {
        self.integral(|f| self.shape_at(f))
    }

    /// ∫ g df over the spectrum's range, by 100 000 trapezoids.
    fn integral(&self, g: impl Fn(f64) -> f64) -> f64 {
        let (lo, hi) = (self.shape[0].0, self.shape[self.shape.len() - 1].0);
        let n = 100_000;
        let h = (hi - lo) / n as f64;
        (0..n).map(|k| 0.5 * h * (g(lo + k as f64 * h) + g(lo + (k + 1) as f64 * h))).sum()
    }

    /// The RMS acceleration of axis `axis` [m/s²] the spectrum specifies.
    pub fn rms(&self, axis: usize) -> f64 {
        match self.shaping {
            None => (self.axis_scale[axis] * self.shape_power()).sqrt() * G,
            Some(_) => self.integral(|f| self.psd(axis, f)).sqrt(),
        }
    }

    /// Lowest frequency with power [Hz]: below it displacement and velocity carry nothing, which
    /// is what keeps the double integration finite and drift-free.
    pub fn low_frequency_limit(&self) -> f64 {
        self.shape[0].0
    }
}

/// Three per-axis series.
type Axes = [Vec<f64>; 3];

/// Synthesizes a floor record of `duration_s` sampled every `dt` from `spectrum` with `seed`.
///
/// Each FFT bin k (spacing 1/T) gets the amplitude √(2 S(f_k) Δf) and a uniformly random phase
/// from a ChaCha8 stream seeded by `seed` (one stream per axis); velocity and displacement are
/// A/(iω) and −A/ω² bin by bin. The record is periodic over its duration and has zero mean, so
/// the integration neither drifts nor needs a high-pass; the price is that no power below the
/// spectrum's lowest frequency can be represented (0.2 Hz for Colored, 1 Hz for Launch).
///
/// ```
/// use models::signals::{synthesize, DisturbanceKind};
/// let spec = DisturbanceKind::Colored.spectrum();
/// let a = synthesize(&spec, 10.0, 1e-3, 7);
/// let b = synthesize(&spec, 10.0, 1e-3, 7);
/// assert_eq!(a.acc[0], b.acc[0]); // same seed, same series
/// ```
pub fn synthesize(spectrum: &FloorSpectrum, duration_s: f64, dt: f64, seed: u64) -> FloorRecord {
    let n = ((duration_s / dt).round() as usize).max(2);
    let n = n + n % 2; // even length: the Nyquist bin is real
    let total = n as f64 * dt;
    let df = 1.0 / total;
    let mut planner = RealFftPlanner::<f64>::new();
    let ifft = planner.plan_fft_inverse(n);
    let (mut acc, mut vel, mut disp) = (Axes::default(), Axes::default(), Axes::default());
    for axis in 0..3 {
        let mut rng = ChaCha8Rng::seed_from_u64(seed.wrapping_mul(3).wrapping_add(axis as u64));
        let bins = n / 2 + 1;
        let mut spec_a = vec![Complex::new(0.0, 0.0); bins];
        for (k, line) in spec_a.iter_mut().enumerate().take(bins - 1).skip(1) {
            let f = k as f64 * df;
            let phase = rng.random_range(0.0..std::f64::consts::TAU);
            let s = spectrum.psd(axis, f);
            if s <= 0.0 {
                continue;
            }
            // x[n] = Σ_k 2|X_k| cos(ω_k t + φ_k) for the unnormalized inverse real FFT, so
            // |X_k| = amplitude / 2 = √(S Δf / 2).
            *line = Complex::from_polar((0.5 * s * df).sqrt(), phase);
        }
        if let Some(targets) = &spectrum.realization {
            targets.condition(axis, &mut spec_a, df, dt);
        }
        let mut spec_v = vec![Complex::new(0.0, 0.0); bins];
        let mut spec_d = spec_v.clone();
        for k in 1..bins - 1 {
            let a = spec_a[k];
            if a == Complex::new(0.0, 0.0) {
                continue;
            }
            let w = 2.0 * std::f64::consts::PI * k as f64 * df;
            spec_v[k] = a / Complex::new(0.0, w);
            spec_d[k] = -a / (w * w);
        }
        for (spec, dst) in [
            (&mut spec_a, &mut acc[axis]),
            (&mut spec_v, &mut vel[axis]),
            (&mut spec_d, &mut disp[axis]),
        ] {
            let mut time = ifft.make_output_vec();
            ifft.process(spec, &mut time).expect("buffer sizes from the plan");
            *dst = time;
        }
    }
    FloorRecord { dt, disp, vel, acc }
}
