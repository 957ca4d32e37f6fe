//! `mrsim disturbance`: synthesize a floor disturbance (5.5.3) or resample a measured record,
//! print its RMS and peaks, write it as CSV and plot its PSD against the target.

use crate::floor::{self, RecordUnits};
use anyhow::{Context, Result, ensure};
use clap::Args;
use models::signals::{
    FloorGrid, FloorRecord, FloorSpectrum, WelchOptions, check_scale, check_step, synthesize, welch,
};
use models::units::G;
use std::path::PathBuf;
use viewer::plot::{self, Series};

/// The built-in disturbances (their names and helps are `models::signals::DisturbanceKind`'s).
pub use models::signals::DisturbanceKind as Kind;

/// Where a floor motion comes from; shared by the commands that take one.
#[derive(Debug, Args)]
pub struct FloorArgs {
    /// Built-in disturbance to synthesize.
    #[arg(
        long,
        visible_alias = "disturbance",
        value_enum,
        default_value = "colored-delivered",
        conflicts_with = "record"
    )]
    pub kind: Kind,
    /// A measured floor record (CSV) instead: `time_s` and disp_{x,y,z}_m (or _mm, _in) or
    /// acc_{x,y,z}_mps2 (or _g); a file written by `mrsim disturbance` reads back as is.
    #[arg(long, value_name = "PATH")]
    pub record: Option<PathBuf>,
    /// Units of a record whose value columns are plain x, y, z.
    #[arg(long, value_enum, value_name = "UNITS", requires = "record")]
    pub record_units: Option<RecordUnits>,
    /// Corner below which an acceleration record is high-passed before integration [Hz].
    #[arg(long, default_value_t = 0.1, value_name = "HZ")]
    pub record_highpass: f64,
    /// Duration of a synthesized disturbance [s].
    #[arg(long, default_value_t = 60.0, value_name = "S")]
    pub duration: f64,
    /// Seed of the random phases: the same seed gives the identical series.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Sample period [s] (the simulation step).
    #[arg(long, default_value_t = 1e-3, value_name = "S")]
    pub dt: f64,
    /// Scale the floor motion (displacement, velocity, acceleration) by this factor; 0.01 runs
    /// a disturbance at 1 % of its amplitude, where the small-angle model holds.
    #[arg(long, default_value_t = 1.0, value_name = "FACTOR")]
    pub scale: f64,
}

impl FloorArgs {
    /// The floor record and, when synthesized, its target spectrum.
    pub fn load(&self) -> Result<(FloorRecord, Option<FloorSpectrum>, String)> {
        check_scale(self.scale).context("--scale")?;
        let (rec, spec, name) = self.load_unscaled()?;
        if self.scale != 1.0 {
            // The target spectrum describes the unscaled floor; a scaled one has none.
            let rec = rec
                .checked_scaled(self.scale)
                .with_context(|| format!("--scale {:?}", self.scale))?;
            return Ok((rec, None, format!("{name} ×{}", self.scale)));
        }
        Ok((rec, spec, name))
    }

    fn load_unscaled(&self) -> Result<(FloorRecord, Option<FloorSpectrum>, String)> {
        check_step(self.dt).context("--dt")?;
        if let Some(path) = &self.record {
            let rec = floor::read(path, self.dt, self.record_units, self.record_highpass)?;
            return Ok((rec, None, path.display().to_string()));
        }
        FloorGrid::new(self.duration, self.dt, self.scale).context("--duration and --dt")?;
        let spec = self.kind.spectrum();
        let rec = synthesize(&spec, self.duration, self.dt, self.seed);
        Ok((rec, Some(spec.clone()), spec.name))
    }
}

/// Options of `mrsim disturbance`.
#[derive(Debug, Args)]
#[command(
    after_help = "Example:\n  mrsim disturbance --kind colored --duration 60 --seed 1 --csv floor.csv --plot floor_psd.svg\n\n\
CSV columns: time_s, disp_x_m, disp_y_m, disp_z_m, vel_x_mps, vel_y_mps, vel_z_mps, acc_x_mps2,\n\
acc_y_mps2, acc_z_mps2. The same columns are accepted back with --record."
)]
pub struct DisturbanceArgs {
    #[command(flatten)]
    floor: FloorArgs,
    /// Write the record as CSV.
    #[arg(long, value_name = "PATH")]
    csv: Option<PathBuf>,
    /// Plot the Welch PSD of each axis (and the target) as SVG.
    #[arg(long, value_name = "PATH.svg")]
    plot: Option<PathBuf>,
    /// Welch frequency resolution for the plot [Hz].
    #[arg(long, default_value_t = 0.1, value_name = "HZ")]
    resolution: f64,
}

/// Runs `mrsim disturbance`.
pub fn run(a: &DisturbanceArgs) -> Result<()> {
    if let Some(p) = &a.plot {
        super::ensure_svg(p)?;
    }
    ensure!(a.resolution > 0.0 && a.resolution.is_finite(), "--resolution must be positive");
    let (rec, spec, name) = a.floor.load()?;
    say!(
        "floor disturbance `{name}`: {:.1} s at {} s steps ({} samples)",
        rec.duration(),
        rec.dt,
        rec.len()
    );
    say!("  axis   RMS [g]   RMS [m/s²]   peak [g]   peak disp [in]");
    for (axis, label) in ["x", "y", "z"].iter().enumerate() {
        let acc = &rec.acc[axis];
        let rms = (acc.iter().map(|v| v * v).sum::<f64>() / acc.len() as f64).sqrt();
        let peak = acc.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let disp = rec.disp[axis].iter().fold(0.0f64, |m, v| m.max(v.abs()));
        say!(
            "  {label:>4} {:>9.3} {:>12.3} {:>10.3} {:>16.3}",
            rms / G,
            rms,
            peak / G,
            disp / models::units::INCH_M
        );
    }
    if let Some(path) = &a.csv {
        floor::write(path, &rec)?;
    }
    if let Some(path) = &a.plot {
        let fs = 1.0 / rec.dt;
        let opts = WelchOptions { resolution_hz: a.resolution, ..Default::default() };
        let mut series = Vec::new();
        let psds: Vec<_> = rec.acc.iter().map(|x| welch(x, fs, &opts)).collect();
        for (axis, label) in ["x", "y", "z"].iter().enumerate() {
            let pts = psds[axis]
                .frequency_hz
                .iter()
                .zip(&psds[axis].value)
                .filter(|(f, _)| **f > 0.0 && **f <= 20.0)
                .map(|(f, s)| (*f, s / (G * G)))
                .collect();
            series.push(Series { label, points: pts });
        }
        if let Some(spec) = &spec {
            let targets = ["target x", "target y", "target z"];
            for (axis, label) in targets.iter().enumerate() {
                let lo = spec.low_frequency_limit();
                let pts = (0..400)
                    .map(|k| lo * (10.0f64 / lo).powf(k as f64 / 399.0))
                    .map(|f| (f, spec.psd(axis, f) / (G * G)))
                    .collect();
                series.push(Series { label, points: pts });
            }
        }
        plot::log_log(
            path,
            &format!("floor PSD: {name}"),
            "frequency [Hz]",
            "PSD [g²/Hz]",
            &series,
        )?;
    }
    Ok(())
}
