//! Welch power spectral density and H1 transmissibility estimates (with realfft).

use num_complex::Complex;
use realfft::RealFftPlanner;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Welch estimator settings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WelchOptions {
    /// Frequency resolution [Hz]: each segment lasts 1/resolution seconds.
    pub resolution_hz: f64,
    /// Fraction of each segment shared with the next (0 ≤ overlap < 1).
    pub overlap: f64,
    /// Window applied to each segment.
    pub window: Window,
}

/// Segment windows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Window {
    /// Hann (raised cosine).
    Hann,
    /// Rectangular (no window).
    Rectangular,
}

impl Default for WelchOptions {
    /// 0.05 Hz resolution (eight bins across a 0.4 Hz band of table 5.1), 50 % overlap, Hann.
    fn default() -> Self {
        Self { resolution_hz: 0.05, overlap: 0.5, window: Window::Hann }
    }
}

/// A one-sided spectrum on uniformly spaced frequencies.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Spectrum {
    /// Bin frequencies [Hz], from 0 to Nyquist.
    pub frequency_hz: Vec<f64>,
    /// Values at those frequencies (a PSD: signal unit² / Hz).
    pub value: Vec<f64>,
}

impl Spectrum {
    /// Bin spacing [Hz].
    pub fn df(&self) -> f64 {
        self.frequency_hz.get(1).copied().unwrap_or(0.0) - self.frequency_hz[0]
    }
}

fn window(n: usize, w: Window) -> Vec<f64> {
    match w {
        Window::Rectangular => vec![1.0; n],
        Window::Hann => {
            (0..n).map(|k| 0.5 - 0.5 * (2.0 * PI * k as f64 / n as f64).cos()).collect()
        }
    }
}

/// Averaged one-sided cross spectrum S_xy (Welch), the building block of [`welch`] and
/// [`h1_transmissibility`]: segments of 1/resolution s, windowed, detrended by their mean.
///
/// **Segment placement, stable to the record length.** Segments starting every `step` samples
/// from the first (SciPy's placement) drop the record's tail that no whole segment covers: at
/// 1 ms and 0.05 Hz a segment is 20 000 samples, so a 59 999-sample record loses a fifth of its
/// data against a 60 000-sample one, and the band metrics jumped by up to 8 %. Here the segments
/// always span the whole record: for x = (n − segment)/step, the estimate is the blend
/// (1 − f)·S(K) + f·S(K + 1) with K = ⌊x⌋ + 1 and f = x − ⌊x⌋, where S(K) averages K segments
/// spread evenly from the first sample to the last. One more or one less sample moves each
/// segment by at most one sample and the blend weight by 1/step, so the estimate moves by a
/// small fraction of a percent; where the segments tile the record exactly (f = 0, e.g. 60 000
/// samples) it is SciPy's estimate (`scipy.signal.welch`, periodic Hann, constant detrend) to
/// the bit of our FFT.
pub fn cross_spectrum(
    x: &[f64],
    y: &[f64],
    fs: f64,
    opts: &WelchOptions,
) -> (Vec<f64>, Vec<Complex<f64>>) {
    let n = x.len().min(y.len());
    let seg = ((fs / opts.resolution_hz).round() as usize).clamp(8, n.max(8));
    let seg = seg.min(n);
    let step = (((1.0 - opts.overlap.clamp(0.0, 0.95)) * seg as f64).round() as usize).max(1);
    let spans = n.saturating_sub(seg) as f64 / step as f64;
    let (whole, frac) = (spans.floor(), spans - spans.floor());
    let mut averager = Averager::new(seg, opts.window);
    let count = whole as usize + 1;
    let mut vals = averager.one_sided(x, y, n, count, fs);
    if frac > 0.0 {
        let more = averager.one_sided(x, y, n, count + 1, fs);
        for (a, b) in vals.iter_mut().zip(&more) {
            *a = *a * (1.0 - frac) + *b * frac;
        }
    }
    let freqs = (0..seg / 2 + 1).map(|k| k as f64 * fs / seg as f64).collect();
    (freqs, vals)
}

/// The FFT plan, window and buffers of one segment length, reused for every average.
struct Averager {
    seg: usize,
    w: Vec<f64>,
    power: f64,
    fft: std::sync::Arc<dyn realfft::RealToComplex<f64>>,
    bx: Vec<f64>,
    by: Vec<f64>,
    sx: Vec<Complex<f64>>,
    sy: Vec<Complex<f64>>,
}

impl Averager {
    fn new(seg: usize, window_kind: Window) -> Self {
        let w = window(seg, window_kind);
        let power: f64 = w.iter().map(|v| v * v).sum();
        let fft = RealFftPlanner::<f64>::new().plan_fft_forward(seg);
        let (bx, by) = (fft.make_input_vec(), fft.make_input_vec());
        let (sx, sy) = (fft.make_output_vec(), fft.make_output_vec());
        Self { seg, w, power, fft, bx, by, sx, sy }
    }

    /// The one-sided cross spectrum averaged over `count` segments spread evenly over the first
    /// `n` samples (sampled at `fs`), the first at 0 and the last ending at `n`.
    fn one_sided(
        &mut self,
        x: &[f64],
        y: &[f64],
        n: usize,
        count: usize,
        fs: f64,
    ) -> Vec<Complex<f64>> {
        let bins = self.seg / 2 + 1;
        let scale = 1.0 / (fs * self.power * count as f64);
        let sum = self.sum(x, y, n, count);
        sum.iter()
            .enumerate()
            .map(|(k, v)| {
                // One-sided: double every bin but DC and (for even lengths) Nyquist.
                let one_sided =
                    if k == 0 || (self.seg.is_multiple_of(2) && k == bins - 1) { 1.0 } else { 2.0 };
                v * scale * one_sided
            })
            .collect()
    }

    /// The sum of X̄·Y over `count` segments spread evenly over the first `n` samples.
    fn sum(&mut self, x: &[f64], y: &[f64], n: usize, count: usize) -> Vec<Complex<f64>> {
        let seg = self.seg;
        let mut acc = vec![Complex::new(0.0, 0.0); seg / 2 + 1];
        let span = (n - seg) as f64;
        for k in 0..count {
            let start = if count == 1 {
                0
            } else {
                (k as f64 * span / (count - 1) as f64).round() as usize
            };
            let (xs, ys) = (&x[start..start + seg], &y[start..start + seg]);
            let mx = xs.iter().sum::<f64>() / seg as f64;
            let my = ys.iter().sum::<f64>() / seg as f64;
            for k in 0..seg {
                self.bx[k] = (xs[k] - mx) * self.w[k];
                self.by[k] = (ys[k] - my) * self.w[k];
            }
            self.fft.process(&mut self.bx, &mut self.sx).expect("buffer sizes from the plan");
            self.fft.process(&mut self.by, &mut self.sy).expect("buffer sizes from the plan");
            for (a, (p, q)) in acc.iter_mut().zip(self.sx.iter().zip(&self.sy)) {
                *a += p.conj() * q;
            }
        }
        acc
    }
}

/// One-sided power spectral density by Welch's method [unit²/Hz].
///
/// ```
/// use models::signals::{welch, WelchOptions};
/// let fs = 100.0;
/// let x: Vec<f64> = (0..20_000).map(|k| (2.0 * std::f64::consts::PI * 5.0 * k as f64 / fs).sin()).collect();
/// let psd = welch(&x, fs, &WelchOptions { resolution_hz: 0.5, ..Default::default() });
/// let power: f64 = psd.value.iter().sum::<f64>() * psd.df();
/// assert!((power - 0.5).abs() < 1e-3); // a unit sine carries 1/2 (Parseval)
/// ```
pub fn welch(x: &[f64], fs: f64, opts: &WelchOptions) -> Spectrum {
    let (f, s) = cross_spectrum(x, x, fs, opts);
    Spectrum { frequency_hz: f, value: s.iter().map(|v| v.re).collect() }
}

/// |H1| = |S_xy / S_xx|: the transmissibility from input x to output y.
pub fn h1_transmissibility(x: &[f64], y: &[f64], fs: f64, opts: &WelchOptions) -> Spectrum {
    let (f, sxy) = cross_spectrum(x, y, fs, opts);
    let (_, sxx) = cross_spectrum(x, x, fs, opts);
    let value = sxy
        .iter()
        .zip(&sxx)
        .map(|(a, b)| if b.re > 0.0 { (a / b.re).norm() } else { 0.0 })
        .collect();
    Spectrum { frequency_hz: f, value }
}

/// RMS of the part of a PSD inside [lo, hi] [unit]: √(∫ S df), with the edge bins weighted by
/// the fraction of their width inside the band (table 5.1's band metrics).
pub fn band_rms(psd: &Spectrum, lo: f64, hi: f64) -> f64 {
    let df = psd.df();
    let mut power = 0.0;
    for (&f, &s) in psd.frequency_hz.iter().zip(&psd.value) {
        let (a, b) = ((f - 0.5 * df).max(lo), (f + 0.5 * df).min(hi));
        if b > a {
            power += s * (b - a);
        }
    }
    power.max(0.0).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A deterministic broadband record: a sum of incommensurate sines.
    fn record(n: usize, fs: f64) -> Vec<f64> {
        (0..n)
            .map(|k| {
                let t = k as f64 / fs;
                (1..40)
                    .map(|j| (2.0 * PI * (0.37 * j as f64) * t + j as f64).sin() / j as f64)
                    .sum()
            })
            .collect()
    }

    /// The band powers of 0.4 Hz bands at the modal frequencies of table 5.1.
    fn bands(x: &[f64], fs: f64) -> Vec<f64> {
        let psd = welch(x, fs, &WelchOptions::default());
        [0.5, 1.9, 2.7, 8.0].iter().map(|c| band_rms(&psd, c - 0.2, c + 0.2)).collect()
    }

    /// One sample more or less moves no band by 0.5 %: at a length the segments tile (60 000 at
    /// 1 kHz), just past it (where the blend starts) and half-way to the next tiling length.
    #[test]
    fn band_power_is_stable_to_one_sample() {
        let fs = 1000.0;
        let x = record(66_001, fs);
        for n in [60_000, 60_001, 65_000, 62_345] {
            let (a, b) = (bands(&x[..n], fs), bands(&x[..n - 1], fs));
            for (p, q) in a.iter().zip(&b) {
                assert!((p / q - 1.0).abs() < 5e-3, "{n} samples: {p} against {q}");
            }
        }
    }

    /// Where segments tile the record, the estimate is the plain Welch average of the segments
    /// starting every `step` samples (SciPy's placement), computed here independently.
    #[test]
    fn a_tiling_record_is_plain_welch() {
        let (fs, seg, step) = (100.0, 64, 32);
        let x = record(seg + 5 * step, fs);
        let opts = WelchOptions { resolution_hz: fs / seg as f64, ..Default::default() };
        let ours = welch(&x, fs, &opts);
        let w = window(seg, Window::Hann);
        let power: f64 = w.iter().map(|v| v * v).sum();
        for (bin, f) in ours.frequency_hz.iter().enumerate().skip(1).take(seg / 2 - 1) {
            let mut s = 0.0;
            for start in (0..=5).map(|k| k * step) {
                let xs = &x[start..start + seg];
                let mean = xs.iter().sum::<f64>() / seg as f64;
                let (mut re, mut im) = (0.0, 0.0);
                for (k, v) in xs.iter().enumerate() {
                    let a = -2.0 * PI * (f / fs) * k as f64;
                    re += (v - mean) * w[k] * a.cos();
                    im += (v - mean) * w[k] * a.sin();
                }
                s += re * re + im * im;
            }
            let expected = 2.0 * s / (6.0 * fs * power);
            let got = ours.value[bin];
            assert!((got / expected - 1.0).abs() < 1e-9, "bin {bin}: {got} against {expected}");
        }
    }
}
