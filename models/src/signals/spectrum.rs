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
    let w = window(seg, opts.window);
    let power: f64 = w.iter().map(|v| v * v).sum();
    let mut planner = RealFftPlanner::<f64>::new();
    let fft = planner.plan_fft_forward(seg);
    let bins = seg / 2 + 1;
    let mut acc = vec![Complex::new(0.0, 0.0); bins];
    let (mut bx, mut by) = (fft.make_input_vec(), fft.make_input_vec());
    let (mut sx, mut sy) = (fft.make_output_vec(), fft.make_output_vec());
    let mut count = 0;
    let mut start = 0;
    while start + seg <= n {
        let mx = x[start..start + seg].iter().sum::<f64>() / seg as f64;
        let my = y[start..start + seg].iter().sum::<f64>() / seg as f64;
        for k in 0..seg {
            bx[k] = (x[start + k] - mx) * w[k];
            by[k] = (y[start + k] - my) * w[k];
        }
        fft.process(&mut bx, &mut sx).expect("buffer sizes from the plan");
        fft.process(&mut by, &mut sy).expect("buffer sizes from the plan");
        for k in 0..bins {
            acc[k] += sx[k].conj() * sy[k];
        }
        count += 1;
        start += step;
    }
    let scale = 1.0 / (fs * power * count.max(1) as f64);
    let freqs = (0..bins).map(|k| k as f64 * fs / seg as f64).collect();
    let vals = acc
        .iter()
        .enumerate()
        .map(|(k, v)| {
            // One-sided: double every bin but DC and (for even lengths) Nyquist.
            let one_sided =
                if k == 0 || (seg.is_multiple_of(2) && k == bins - 1) { 1.0 } else { 2.0 };
            v * scale * one_sided
        })
        .collect();
    (freqs, vals)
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
