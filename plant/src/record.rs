//! The top corner of table 5.1: where its accelerometer sits ([`top_corner`]), the series its
//! metrics are computed from ([`CornerRecord`]) and the centres of their bands
//! ([`band_centres`]).

use crate::error::{CoSimError, Result, no_top_corner, singular_mass};
use models::metrics::{MetricOptions, Metrics, ModeFrequencies, compute};
use models::suspension::Suspension;
use nalgebra::Vector3;

/// The top corner's series that table 5.1's metrics are computed from, one sample per step:
/// absolute acceleration, displacement relative to the floor, and the floor's acceleration.
pub struct CornerRecord {
    acc: [Vec<f64>; 3],
    rel: [Vec<f64>; 3],
    flo: [Vec<f64>; 3],
}

impl CornerRecord {
    /// Room for `steps` samples.
    pub fn new(steps: usize) -> Self {
        let axes = || [vec![0.0; steps], vec![0.0; steps], vec![0.0; steps]];
        Self { acc: axes(), rel: axes(), flo: axes() }
    }

    /// Sample `k`: the corner's acceleration `a` and displacement `d`, the floor's displacement
    /// `w` and acceleration `wa`.
    pub fn record(
        &mut self,
        k: usize,
        a: &Vector3<f64>,
        d: &Vector3<f64>,
        w: &[f64; 3],
        wa: &[f64; 3],
    ) {
        for ax in 0..3 {
            self.acc[ax][k] = a[ax];
            self.rel[ax][k] = d[ax] - w[ax];
            self.flo[ax][k] = wa[ax];
        }
    }

    /// The spectra for the recording's PSD plot: Welch estimates (as table 5.1's metrics take
    /// them) of the top corner's and the floor's acceleration per axis, for samples `dt` apart,
    /// and the bands of m1–m7 centred on `freqs`.
    pub fn spectra(&self, dt: f64, freqs: &ModeFrequencies) -> models::frame::Spectra {
        let o = MetricOptions::default();
        let psd = |x: &[f64]| models::signals::welch(x, 1.0 / dt, &o.welch);
        let top = self.acc.each_ref().map(|x| psd(x));
        let frequency_hz = top[0].frequency_hz.clone();
        let bands = models::metrics::metric_bands(freqs, &o)
            .iter()
            .enumerate()
            .map(|(k, (lo, hi))| (format!("m{}", k + 1), *lo, *hi))
            .collect();
        models::frame::Spectra {
            frequency_hz,
            top_corner: top.map(|s| s.value),
            floor: self.flo.each_ref().map(|x| psd(x).value),
            bands,
        }
    }

    /// The metrics of table 5.1 for samples `dt` apart, bands centred on `freqs`.
    pub fn metrics(&self, dt: f64, freqs: &ModeFrequencies) -> Metrics {
        compute(&self.acc, &self.rel, Some(&self.flo), 1.0 / dt, freqs, &MetricOptions::default())
    }
}

/// The centres of table 5.1's bands for a co-simulation of `sus` (the rule of
/// [`models::metrics::Stiffness`]): the modes of the plant's physics, which includes the gravity
/// (preload) stiffness on both engines.
pub fn band_centres(sus: &Suspension) -> Result<ModeFrequencies> {
    let modes = sus.modes_with(true).ok_or_else(singular_mass)?;
    ModeFrequencies::from_modes(&modes).ok_or_else(|| {
        CoSimError::Configuration(if modes.len() < 6 {
            // A mode whose stiffness the weight's lost lever arm outweighs has no oscillation:
            // the cabinet would tip over.
            format!(
                "the suspension is statically unstable: with the gravity (preload) stiffness only {} of its 6 modes oscillate (the CG is too high for the springs' spread)",
                modes.len()
            )
        } else {
            "the configuration lacks a mode of table 5.1".into()
        })
    })
}

/// The table 5.1 top-corner accelerometer of `sus`, in the cabinet frame [m].
pub fn top_corner(sus: &Suspension) -> Result<Vector3<f64>> {
    let corner = sus.accelerometers.iter().find(|(n, _)| n == "top_corner");
    Ok(corner.ok_or_else(no_top_corner)?.1.coords)
}

/// One sample of a run's top-corner response, as `mrsim run --response-csv` writes it and
/// `mrsim metrics --response` reads it.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ResponseSample {
    /// Time at the end of the step [s].
    pub time_s: f64,
    /// Top-corner absolute acceleration in the cabinet's axes, x [m/s²].
    pub acc_x_mps2: f64,
    /// … y [m/s²].
    pub acc_y_mps2: f64,
    /// … z [m/s²].
    pub acc_z_mps2: f64,
    /// Top-corner displacement relative to the floor, x [m].
    pub rel_disp_x_m: f64,
    /// … y [m].
    pub rel_disp_y_m: f64,
    /// … z [m].
    pub rel_disp_z_m: f64,
    /// The floor's acceleration, x [m/s²] (the input of m̂).
    pub floor_acc_x_mps2: f64,
    /// … y [m/s²].
    pub floor_acc_y_mps2: f64,
    /// … z [m/s²].
    pub floor_acc_z_mps2: f64,
}

impl CornerRecord {
    /// The record as samples `dt` apart, the first at the end of the first step.
    pub fn samples(&self, dt: f64) -> Vec<ResponseSample> {
        (0..self.acc[0].len())
            .map(|k| ResponseSample {
                time_s: (k + 1) as f64 * dt,
                acc_x_mps2: self.acc[0][k],
                acc_y_mps2: self.acc[1][k],
                acc_z_mps2: self.acc[2][k],
                rel_disp_x_m: self.rel[0][k],
                rel_disp_y_m: self.rel[1][k],
                rel_disp_z_m: self.rel[2][k],
                floor_acc_x_mps2: self.flo[0][k],
                floor_acc_y_mps2: self.flo[1][k],
                floor_acc_z_mps2: self.flo[2][k],
            })
            .collect()
    }
}
