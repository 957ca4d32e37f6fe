//! A leg's sensing: what its controller works from. [`Sensing::Ideal`] hands it the plant's exact
//! stroke velocity and upper-attachment motion at every step; [`Sensing::IcBox`] is the "IC box"
//! each damper of the rig carried (5.4, fig. 5.22): a 6 g MEMS accelerometer at d_i and the
//! damper's stroke sensor (4.58), read by a fixed-point microcontroller at its own rate, which
//! integrates the acceleration (with a high-pass against drift, 4.3.2), differentiates the
//! stroke and drives the current through a converter.
//!
//! The text names the parts but prints none of their figures; every number of
//! [`IcBoxSpec::datasheet`] is reconstructed, its source beside it.

use super::sensors::{LegEstimator, LegMeasurement, LegSignals};
use crate::leg::LegInputs;
use crate::units::G;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

/// Which sensing a leg has, by name (`ideal`, `ic-box`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum SensingKind {
    /// The plant's exact signals every step.
    #[default]
    Ideal,
    /// The IC box of 5.4: measured acceleration and stroke, estimated velocities.
    IcBox,
}

crate::named_enum!(SensingKind, "sensing" {
    Ideal => "ideal", "The plant's exact stroke velocity and upper-attachment motion at every step";
    IcBox => "ic-box",
        "The IC box of 5.4: a 6 g accelerometer and the stroke sensor sampled by a microcontroller, velocities integrated and differentiated";
});

impl SensingKind {
    /// Every kind with its FMU value, `0 = ideal, 1 = ic-box`, for descriptions and errors.
    pub fn list() -> String {
        let kinds: Vec<String> =
            Self::ALL.iter().map(|k| format!("{} = {}", k.value(), k.name())).collect();
        kinds.join(", ")
    }

    /// The FMU's Integer value of the kind (`sensing` parameter).
    pub fn value(self) -> i32 {
        match self {
            Self::Ideal => 0,
            Self::IcBox => 1,
        }
    }

    /// The kind of an FMU Integer value.
    pub fn from_value(value: i32) -> Option<Self> {
        Self::ALL.iter().copied().find(|k| k.value() == value)
    }
}

/// A leg's sensing with its parameters.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub enum Sensing {
    /// The plant's exact signals (every run before the IC box existed, bit for bit).
    #[default]
    Ideal,
    /// The IC box.
    IcBox(IcBoxSpec),
}

impl Sensing {
    /// The kind.
    pub fn kind(&self) -> SensingKind {
        match self {
            Self::Ideal => SensingKind::Ideal,
            Self::IcBox(_) => SensingKind::IcBox,
        }
    }
}

/// The sensing a suspension's legs share, as a run, a scenario file, a sweep case and the leg
/// FMU's parameters give it: the kind, and for the IC box the three figures the text leaves
/// most open (its rate, its high-pass and its noise) and the seed of its noise.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SensingSettings {
    /// Ideal or IC box.
    pub kind: SensingKind,
    /// The box's sample-and-hold rate [Hz] ([`SAMPLE_RATE_HZ`]).
    pub sample_rate_hz: f64,
    /// The box's high-pass corner [Hz] ([`HIGHPASS_HZ`]).
    pub highpass_hz: f64,
    /// The box's sensor noise as a multiple of the data sheets' (1).
    pub noise_scale: f64,
    /// Seed of the first leg's noise; leg i draws from seed + i.
    pub seed: u64,
}

impl Default for SensingSettings {
    /// Ideal sensing; the box's figures those of [`IcBoxSpec::datasheet`].
    fn default() -> Self {
        Self {
            kind: SensingKind::Ideal,
            sample_rate_hz: SAMPLE_RATE_HZ,
            highpass_hz: HIGHPASS_HZ,
            noise_scale: 1.0,
            seed: 1,
        }
    }
}

impl SensingSettings {
    /// The data-sheet IC box.
    pub fn ic_box() -> Self {
        Self { kind: SensingKind::IcBox, ..Self::default() }
    }

    /// The first of the box's figures out of its range ([`IcBoxSpec::check`]); ideal sensing
    /// has none.
    pub fn check(&self) -> Result<(), (&'static str, f64, &'static str)> {
        match self.for_leg(1.0, 0) {
            Sensing::Ideal => Ok(()),
            Sensing::IcBox(spec) => spec.check(),
        }
    }

    /// The sensing of leg `index`, whose damper strokes `stroke_m` [m]: each box draws its
    /// noise from its own stream (seed + index), as four boxes' sensors are independent.
    pub fn for_leg(&self, stroke_m: f64, index: usize) -> Sensing {
        match self.kind {
            SensingKind::Ideal => Sensing::Ideal,
            SensingKind::IcBox => Sensing::IcBox(
                IcBoxSpec {
                    sample_rate_hz: self.sample_rate_hz,
                    highpass_hz: self.highpass_hz,
                    seed: self.seed.wrapping_add(index as u64),
                    ..IcBoxSpec::datasheet(stroke_m)
                }
                .with_noise_scale(self.noise_scale),
            ),
        }
    }
}

/// The box's accelerometer: its reading is the specific force ᴮ(a − g) at d_i in body axes
/// (what a MEMS accelerometer measures: +g on b̂₃ at rest, level).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Accelerometer {
    /// Full-scale range ± [m/s²]; readings beyond it clip.
    pub range_mps2: f64,
    /// White-noise density [m/s²/√Hz].
    pub noise_density_mps2_per_rthz: f64,
    /// Converter step [m/s²] (0: none).
    pub resolution_mps2: f64,
}

/// The damper's stroke sensor as the box reads it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StrokeSensor {
    /// Converter step [m] (0: none).
    pub resolution_m: f64,
    /// RMS noise [m].
    pub noise_m: f64,
}

/// An IC box's parameters.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct IcBoxSpec {
    /// The microcontroller's sample-and-hold rate [Hz].
    pub sample_rate_hz: f64,
    /// Corner of the integrators' high-pass [Hz] (0: pure integration).
    pub highpass_hz: f64,
    /// Corner of the low-pass behind the stroke's differences [Hz] (infinite: plain differences).
    pub derivative_corner_hz: f64,
    /// The accelerometer.
    pub accelerometer: Accelerometer,
    /// The stroke sensor.
    pub stroke: StrokeSensor,
    /// The current command's converter step as a fraction of φ_max (0: none).
    pub current_resolution: f64,
    /// Seed of the box's noise stream.
    pub seed: u64,
}

/// Bits of the box's converters. Reconstructed: 12-bit converters are what fixed-point
/// microcontrollers of the period carry on chip (5.4 names only "a fixed-point
/// microcontroller"); one width serves the accelerometer, the stroke and the current.
const CONVERTER_LEVELS: f64 = 4096.0;

/// The accelerometer's range, ±6 g: stated (5.4, "6 g MEMS accelerometer"; the 70 g part serves
/// shocks, not control).
pub const ACCELEROMETER_RANGE_MPS2: f64 = 6.0 * G;

/// The accelerometer's noise density, 50 µg/√Hz. Reconstructed: typical of the ±6 g MEMS parts
/// of the period's data sheets (e.g. ST's LIS3L06AL); the text gives none.
pub const ACCELEROMETER_NOISE_MPS2_PER_RTHZ: f64 = 50e-6 * G;

/// The stroke sensor's noise as a fraction of its full scale, 0.01 %. Reconstructed: the ripple
/// magnetostrictive position sensors' data sheets give for their analog output (4.3.1 names the
/// sensor "magnetostrictive, linear-stroke").
pub const STROKE_NOISE_FRACTION: f64 = 1e-4;

/// The sample-and-hold rate, 500 Hz. Reconstructed, the text gives none: fifty samples per
/// period at the Colored band's top (10 Hz, 5.5.3), and a 2 ms delay, a tenth of the coil and
/// supply lag τ (25 ms, 4.42).
pub const SAMPLE_RATE_HZ: f64 = 500.0;

/// The integrators' high-pass corner, 0.1 Hz. Reconstructed: a quarter of the lowest mode the
/// experiment measured (the 1st rocking x mode at 0.4 Hz, 5.6.1), where it leads the velocity's
/// phase by 14°; 4.3.2 asks for a high-pass without a corner.
pub const HIGHPASS_HZ: f64 = 0.1;

/// The stroke differentiator's low-pass corner, 50 Hz. Reconstructed: five times the Colored
/// band's top (10 Hz, 5.5.3), where it lags by 11°, so that a converter step of the stroke
/// reaches the law as a 10 ms-wide bump rather than a one-sample spike.
pub const DERIVATIVE_CORNER_HZ: f64 = 50.0;

/// The most samples one communication step may hold: a step 10⁴ samples long is refused rather
/// than looped through.
pub const MAX_SAMPLES_PER_STEP: f64 = 1e4;

/// What the accelerometer reads at rest, level: the box's zero, taken off every reading (its
/// calibration; a bias beyond it is what the high-pass is for, 4.3.2).
const AT_REST_MPS2: [f64; 3] = [0.0, 0.0, G];

impl IcBoxSpec {
    /// The box as the rig's parts make it, for a damper of stroke `stroke_m` [m] (seed 1).
    pub fn datasheet(stroke_m: f64) -> Self {
        Self {
            sample_rate_hz: SAMPLE_RATE_HZ,
            highpass_hz: HIGHPASS_HZ,
            derivative_corner_hz: DERIVATIVE_CORNER_HZ,
            accelerometer: Accelerometer {
                range_mps2: ACCELEROMETER_RANGE_MPS2,
                noise_density_mps2_per_rthz: ACCELEROMETER_NOISE_MPS2_PER_RTHZ,
                resolution_mps2: 2.0 * ACCELEROMETER_RANGE_MPS2 / CONVERTER_LEVELS,
            },
            stroke: StrokeSensor {
                resolution_m: stroke_m / CONVERTER_LEVELS,
                noise_m: STROKE_NOISE_FRACTION * stroke_m,
            },
            current_resolution: 1.0 / CONVERTER_LEVELS,
            seed: 1,
        }
    }

    /// A box that measures exactly: no noise, no range, no converter steps, no high-pass and
    /// plain differences, sampling at `sample_rate_hz`. What is left of it is the estimator's
    /// own discretization.
    pub fn exact(sample_rate_hz: f64) -> Self {
        Self {
            sample_rate_hz,
            highpass_hz: 0.0,
            derivative_corner_hz: f64::INFINITY,
            accelerometer: Accelerometer {
                range_mps2: f64::INFINITY,
                noise_density_mps2_per_rthz: 0.0,
                resolution_mps2: 0.0,
            },
            stroke: StrokeSensor { resolution_m: 0.0, noise_m: 0.0 },
            current_resolution: 0.0,
            seed: 1,
        }
    }

    /// The same box with both sensors' noise times `scale`.
    pub fn with_noise_scale(mut self, scale: f64) -> Self {
        self.accelerometer.noise_density_mps2_per_rthz *= scale;
        self.stroke.noise_m *= scale;
        self
    }

    /// The first parameter out of its range: name, value and why.
    pub fn check(&self) -> Result<(), (&'static str, f64, &'static str)> {
        let a = &self.accelerometer;
        let checks: [(&'static str, f64, bool, &'static str); 8] = [
            (
                "ic_box_sample_rate_hz",
                self.sample_rate_hz,
                self.sample_rate_hz.is_finite() && (1.0..=1e5).contains(&self.sample_rate_hz),
                "must lie between 1 Hz and 100 kHz",
            ),
            (
                "ic_box_highpass_hz",
                self.highpass_hz,
                self.highpass_hz.is_finite()
                    && (0.0..self.sample_rate_hz / 2.0).contains(&self.highpass_hz),
                "must be zero or positive and below half the sample rate",
            ),
            (
                "ic_box_derivative_corner_hz",
                self.derivative_corner_hz,
                self.derivative_corner_hz > 0.0,
                "must be positive (infinite: plain differences)",
            ),
            ("accelerometer range", a.range_mps2, a.range_mps2 > 0.0, "must be positive"),
            (
                "accelerometer noise density",
                a.noise_density_mps2_per_rthz,
                finite_non_negative(a.noise_density_mps2_per_rthz),
                "must be finite and not negative",
            ),
            (
                "accelerometer resolution",
                a.resolution_mps2,
                finite_non_negative(a.resolution_mps2),
                "must be finite and not negative",
            ),
            (
                "stroke sensor noise",
                self.stroke.noise_m,
                finite_non_negative(self.stroke.noise_m)
                    && finite_non_negative(self.stroke.resolution_m),
                "noise and resolution must be finite and not negative",
            ),
            (
                "current resolution",
                self.current_resolution,
                (0.0..1.0).contains(&self.current_resolution),
                "must be a fraction of phi_max in [0, 1)",
            ),
        ];
        match checks.into_iter().find(|(_, _, ok, _)| !ok) {
            Some((name, value, _, why)) => Err((name, value, why)),
            None => Ok(()),
        }
    }

    fn sample_period_s(&self) -> f64 {
        1.0 / self.sample_rate_hz
    }
}

fn finite_non_negative(v: f64) -> bool {
    v.is_finite() && v >= 0.0
}

/// The dynamic state of an IC box, for FMU snapshots.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct IcBoxState {
    /// Time to the next sample instant [s].
    until_sample_s: f64,
    /// Whether the first sample has started the estimator.
    started: bool,
    estimator: LegEstimator,
    /// Position of the noise stream, high and low words.
    noise_word_pos: [u64; 2],
}

/// A running IC box: its sample clock, zero, estimator and noise stream.
#[derive(Debug, Clone)]
pub struct IcBox {
    spec: IcBoxSpec,
    /// RMS of the accelerometer's noise per sample [m/s²] ([`accelerometer_sigma`]).
    accel_sigma_mps2: f64,
    noise: ChaCha8Rng,
    state: IcBoxState,
}

impl IcBox {
    /// A box of `spec` (checked by the leg that owns it) about to take its first sample.
    pub fn new(spec: IcBoxSpec) -> Self {
        let dt = spec.sample_period_s();
        let estimator = LegEstimator::filtered(dt, spec.highpass_hz, spec.derivative_corner_hz);
        Self {
            spec,
            accel_sigma_mps2: accelerometer_sigma(&spec),
            noise: ChaCha8Rng::seed_from_u64(spec.seed),
            state: IcBoxState {
                until_sample_s: 0.0,
                started: false,
                estimator,
                noise_word_pos: [0, 0],
            },
        }
    }

    /// The parameters.
    pub fn spec(&self) -> &IcBoxSpec {
        &self.spec
    }

    /// The dynamic state.
    pub fn state(&self) -> IcBoxState {
        let pos = self.noise.get_word_pos();
        IcBoxState { noise_word_pos: [(pos >> 64) as u64, pos as u64], ..self.state }
    }

    /// Restores a state taken with [`IcBox::state`].
    pub fn set_state(&mut self, s: IcBoxState) {
        self.state = s;
        let [hi, lo] = s.noise_word_pos;
        self.noise.set_word_pos((u128::from(hi) << 64) | u128::from(lo));
    }

    /// Sample instants in a communication step of `h` [s] from now, and advances the box's clock
    /// by `h`: the microcontroller samples on its own clock and holds its command between samples.
    /// `None` when the step holds more than [`MAX_SAMPLES_PER_STEP`].
    pub fn samples_in(&mut self, h: f64) -> Option<u32> {
        let period = self.spec.sample_period_s();
        if h * self.spec.sample_rate_hz > MAX_SAMPLES_PER_STEP {
            return None;
        }
        // An instant a rounding error short of the step's end belongs to the next step.
        let end = h - 1e-9 * period;
        let mut n = 0;
        while self.state.until_sample_s < end {
            n += 1;
            self.state.until_sample_s += period;
        }
        self.state.until_sample_s -= h;
        Some(n)
    }

    /// One sample of the sensors from what the plant gives `u` (the accelerometer's reading and
    /// the stroke), and the estimate the controller works from (4.58 integrated and
    /// differentiated).
    ///
    /// The first sample starts the estimator from `u`'s own velocities and displacement (an
    /// importer that leaves them unset starts it from rest): a run starts mid-motion of a
    /// periodic floor record, where the rig's table started from rest with its boxes running,
    /// and a box started from rest there would carry the floor's initial velocity as an offset
    /// for the whole run.
    pub fn sample(&mut self, u: &LegInputs) -> LegSignals {
        let acc = &self.spec.accelerometer;
        let sigma_a = self.accel_sigma_mps2;
        let mut accel_body_mps2 = [0.0; 3];
        for (k, out) in accel_body_mps2.iter_mut().enumerate() {
            let reading = u.accel_body_mps2[k] + sigma_a * gaussian(&mut self.noise);
            let clipped = reading.clamp(-acc.range_mps2, acc.range_mps2);
            *out = quantize(clipped, acc.resolution_mps2) - AT_REST_MPS2[k];
        }
        let stroke = &self.spec.stroke;
        let q = u.stroke_m + stroke.noise_m * gaussian(&mut self.noise);
        let m = LegMeasurement { accel_body_mps2, stroke_m: quantize(q, stroke.resolution_m) };
        if self.state.started {
            self.state.estimator.update(&m)
        } else {
            self.state.started = true;
            self.state.estimator.start_at(&m, &u.signals())
        }
    }

    /// The command current `current_a` [A] as the box's converter puts it out, in [0, φ_max].
    pub fn convert_current(&self, current_a: f64, phi_max_a: f64) -> f64 {
        quantize(current_a, self.spec.current_resolution * phi_max_a).clamp(0.0, phi_max_a)
    }
}

/// RMS of the accelerometer's noise per sample: its density over a bandwidth of half the sample
/// rate (reconstructed: an anti-alias filter at the box's Nyquist frequency).
fn accelerometer_sigma(spec: &IcBoxSpec) -> f64 {
    spec.accelerometer.noise_density_mps2_per_rthz * (0.5 * spec.sample_rate_hz).sqrt()
}

/// `x` on a converter's grid of step `step` (0: unchanged).
fn quantize(x: f64, step: f64) -> f64 {
    if step > 0.0 { (x / step).round() * step } else { x }
}

/// A standard normal deviate (Box–Muller): rand 0.10 keeps its normal distribution in the
/// separate rand_distr crate, which this workspace does not carry for one line of it.
fn gaussian(rng: &mut ChaCha8Rng) -> f64 {
    let (u1, u2): (f64, f64) = (rng.random(), rng.random());
    (-2.0 * (1.0 - u1).ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

#[cfg(test)]
mod tests;
