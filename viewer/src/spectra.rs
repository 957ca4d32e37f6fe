//! The run's power spectral densities as a plot in a 2D view: the top-corner and floor
//! accelerations per axis (Welch, table 5.1) on log–log axes from 0.2 to 20 Hz, with the bands of
//! m1–m7 marked. Rerun's time-series views plot against the timeline the time panel shows, so a
//! frequency axis is drawn as geometry: curves, band boxes, decade grid lines and their labels.

use crate::{ViewerError, paths};
use models::frame::Spectra;
use re_sdk::{RecordingStream, RecordingStreamError};
use re_sdk_types::archetypes::{Boxes2D, LineStrips2D, Points2D};

/// The plotted frequency range [Hz].
const F_RANGE: (f64, f64) = (0.2, 20.0);
/// Plot size in view units (x: frequency, y: PSD, downward in 2D views).
const SIZE: (f64, f64) = (1400.0, 500.0);
/// Decades of PSD shown below the largest value.
const DECADES: f64 = 6.0;
/// The radar's largest radius, relative to a rigid mount.
const RADAR_LIMIT: f64 = 3.0;
/// Axis colours x, y, z.
const RGB: [[u8; 3]; 3] = [[220, 60, 60], [60, 170, 60], [60, 90, 220]];

/// Maps frequency and PSD to plot coordinates, given the PSD decades [lo, hi] shown.
struct Axes {
    lo: f64,
    hi: f64,
}

impl Axes {
    fn x(&self, f: f64) -> f32 {
        let (a, b) = (F_RANGE.0.log10(), F_RANGE.1.log10());
        ((f.log10() - a) / (b - a) * SIZE.0) as f32
    }

    fn y(&self, psd: f64) -> f32 {
        let v = psd.max(1e-300).log10().clamp(self.lo, self.hi);
        ((self.hi - v) / (self.hi - self.lo) * SIZE.1) as f32
    }
}

/// The points of `psd` over the plotted range.
fn curve(s: &Spectra, psd: &[f64], axes: &Axes) -> Vec<[f32; 2]> {
    s.frequency_hz
        .iter()
        .zip(psd)
        .filter(|(f, p)| (F_RANGE.0..=F_RANGE.1).contains(*f) && **p > 0.0)
        .map(|(f, p)| [axes.x(*f), axes.y(*p)])
        .collect()
}

/// The PSD decades shown: from the largest value in range down [`DECADES`].
fn decades(s: &Spectra) -> Axes {
    let in_range = s.frequency_hz.iter().map(|f| (F_RANGE.0..=F_RANGE.1).contains(f));
    let top = s
        .top_corner
        .iter()
        .chain(&s.floor)
        .flat_map(|p| p.iter().zip(in_range.clone()).filter(|(_, r)| *r).map(|(v, _)| *v))
        .fold(f64::MIN_POSITIVE, f64::max);
    let hi = top.log10().ceil();
    Axes { lo: hi - DECADES, hi }
}

/// Logs the plot at [`paths::SPECTRA`] (static: a spectrum summarizes the whole run).
pub(crate) fn log_spectra(
    rec: &RecordingStream,
    err: &impl Fn(RecordingStreamError) -> ViewerError,
    s: &Spectra,
) -> Result<(), ViewerError> {
    let axes = decades(s);
    for (k, axis) in ["x", "y", "z"].iter().enumerate() {
        let [r, g, b] = RGB[k];
        let top = LineStrips2D::new([curve(s, &s.top_corner[k], &axes)])
            .with_colors([[r, g, b, 255]])
            .with_radii([2.0f32]);
        rec.log_static(format!("{}/top_corner/{axis}", paths::SPECTRA), &top).map_err(err)?;
        let floor = LineStrips2D::new([curve(s, &s.floor[k], &axes)])
            .with_colors([[r / 2, g / 2, b / 2, 200]])
            .with_radii([0.7f32]);
        rec.log_static(format!("{}/floor/{axis}", paths::SPECTRA), &floor).map_err(err)?;
    }
    let bands = Boxes2D::from_mins_and_sizes(
        s.bands.iter().map(|(_, lo, _)| [axes.x(*lo), 0.0]),
        s.bands.iter().map(|(_, lo, hi)| [axes.x(*hi) - axes.x(*lo), SIZE.1 as f32]),
    )
    .with_colors([[230u8, 170, 20, 255]])
    .with_radii([0.8f32])
    .with_labels(s.bands.iter().map(|(n, _, _)| n.clone()));
    rec.log_static(format!("{}/bands", paths::SPECTRA), &bands).map_err(err)?;
    log_grid(rec, err, &axes)
}

/// Logs the decade grid and its labels: 0.2, 1, 2, 10, 20 Hz; every decade of PSD.
fn log_grid(
    rec: &RecordingStream,
    err: &impl Fn(RecordingStreamError) -> ViewerError,
    axes: &Axes,
) -> Result<(), ViewerError> {
    let freqs = [0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0];
    let levels: Vec<f64> = (0..=DECADES as i32).map(|d| axes.hi - d as f64).collect();
    let (w, h) = (SIZE.0 as f32, SIZE.1 as f32);
    let lines = freqs.iter().map(|f| vec![[axes.x(*f), 0.0], [axes.x(*f), h]]).chain(
        levels.iter().map(|l| vec![[0.0, axes.y(10f64.powf(*l))], [w, axes.y(10f64.powf(*l))]]),
    );
    let grid = LineStrips2D::new(lines).with_colors([[150u8, 150, 150, 120]]).with_radii([0.4f32]);
    rec.log_static(format!("{}/grid", paths::SPECTRA), &grid).map_err(err)?;
    let ticks = freqs
        .iter()
        .map(|f| ([axes.x(*f), h + 18.0], format!("{f} Hz")))
        .chain(levels.iter().map(|l| ([-45.0, axes.y(10f64.powf(*l))], format!("1e{l:.0}"))));
    let (positions, labels): (Vec<[f32; 2]>, Vec<String>) = ticks.unzip();
    let labels = Points2D::new(positions).with_radii([0.5f32]).with_labels(labels);
    rec.log_static(format!("{}/ticks", paths::SPECTRA), &labels).map_err(err)
}

/// Logs the radar of the pseudo-transmissibility areas m̂1–m̂7 (6.4) at [`paths::RADAR`]: one spoke
/// per band, each value relative to `rigid_hz` (a rigid mount's area for that band: 0.4 Hz per
/// axis), so that the grey unit circle is the rigid mount and a point inside it is isolation.
pub(crate) fn log_radar(
    rec: &RecordingStream,
    err: &impl Fn(RecordingStreamError) -> ViewerError,
    areas_hz: &[f64; 7],
    rigid_hz: &[f64; 7],
) -> Result<(), ViewerError> {
    let relative: [f64; 7] = std::array::from_fn(|k| areas_hz[k] / rigid_hz[k].max(1e-12));
    // A band whose floor input is nearly zero can show a huge ratio: spokes stop at three times
    // the rigid mount (the label keeps the value).
    let shown = relative.map(|r| r.min(RADAR_LIMIT));
    let outer = shown.iter().copied().fold(1.0f64, f64::max);
    // The radar fits a 400-unit square whatever the largest value.
    let scale = 180.0 / outer;
    let at = |k: usize, r: f64| -> [f32; 2] {
        let a = std::f64::consts::TAU * k as f64 / 7.0 - std::f64::consts::FRAC_PI_2;
        [(r * scale * a.cos()) as f32, (r * scale * a.sin()) as f32]
    };
    let circle: Vec<[f32; 2]> = (0..=72)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / 72.0;
            [(scale * a.cos()) as f32, (scale * a.sin()) as f32]
        })
        .collect();
    let spokes = (0..7).map(|k| vec![[0.0f32, 0.0], at(k, outer)]);
    let frame = LineStrips2D::new(std::iter::once(circle).chain(spokes))
        .with_colors([[140u8, 140, 140, 200]])
        .with_radii([0.8f32]);
    rec.log_static(format!("{}/rigid", paths::RADAR), &frame).map_err(err)?;
    let polygon: Vec<[f32; 2]> = (0..=7).map(|k| at(k % 7, shown[k % 7])).collect();
    let values =
        LineStrips2D::new([polygon]).with_colors([[235u8, 120, 20, 255]]).with_radii([2.0f32]);
    rec.log_static(format!("{}/m_hat", paths::RADAR), &values).map_err(err)?;
    let labels = Points2D::new((0..7).map(|k| at(k, outer * 1.15)))
        .with_radii([0.5f32])
        .with_labels((0..7).map(|k| format!("m̂{} {:.3}", k + 1, relative[k])));
    rec.log_static(format!("{}/labels", paths::RADAR), &labels).map_err(err)
}
