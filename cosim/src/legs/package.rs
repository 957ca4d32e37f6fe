//! The leg FMU as a run packages it for itself, and its bit-for-bit check against the library.

use super::{DamperFmu, InProcessLeg, LegParameters, LegUnit};
use crate::error::{CoSimError, Result};
use ::fmu::variables;
use fmi_export::package::{CompressionMethod, Scratch};
use models::control::ic_box::{SensingKind, SensingSettings};
use models::leg::{DamperLeg, LegConfig, LegInputs};
use std::path::{Path, PathBuf};

fn package_error(e: fmi_export::package::PackageError) -> CoSimError {
    CoSimError::Fmu(e.to_string())
}

/// Our leg FMU packaged into a private temporary folder for one run, removed when dropped.
#[derive(Debug)]
pub struct TemporaryFmu {
    scratch: Scratch,
    /// The packaged archive.
    pub path: PathBuf,
}

impl TemporaryFmu {
    /// Packages the FMU from the library next to the running executable, uncompressed:
    /// deflating and inflating the library took longer than a whole co-simulation.
    pub fn package() -> Result<Self> {
        let scratch = Scratch::new().map_err(package_error)?;
        let path = scratch.dir().join("MRDamperLeg.fmu");
        let binary = ::fmu::package::built_library().map_err(package_error)?;
        ::fmu::package::write(&path, &binary, CompressionMethod::Stored, fmi_export::Version::Fmi2)
            .map_err(package_error)?;
        Ok(Self { scratch, path })
    }

    /// The temporary folder holding the archive, removed with it: a place for other scratch
    /// files of the same command.
    pub fn dir(&self) -> &Path {
        self.scratch.dir()
    }
}

/// The inputs of step `k` of the cross-check: every input moving at its own frequency.
fn check_inputs(t: f64) -> LegInputs {
    let w = 2.0 * std::f64::consts::PI * 2.0;
    LegInputs {
        stroke_m: models::leg::defaults::Q_STAR_M + 0.006 * (w * t).sin(),
        stroke_velocity_mps: 0.006 * w * (w * t).cos(),
        stroke_acceleration_mps2: -0.006 * w * w * (w * t).sin(),
        upper_velocity_z_mps: 0.06 * (1.7 * w * t).cos(),
        upper_displacement_z_m: 0.005 * (1.7 * w * t).sin(),
        force_command_n: -400.0 * (0.6 * w * t).cos(),
        temperature_c: 30.0 + 20.0 * (0.3 * w * t).sin(),
        // The accelerometer of the upper attachment moving as upper_velocity_z_mps says.
        accel_body_mps2: [0.0, 0.0, models::units::G - 0.06 * 1.7 * w * (1.7 * w * t).sin()],
    }
}

/// Steps of 1 ms the cross-check drives each control mode for.
pub const CHECK_STEPS: usize = 2000;

/// The sensings the cross-check drives every control mode with: ideal, and the data-sheet IC box.
pub const CHECK_SENSINGS: [SensingKind; 2] = [SensingKind::Ideal, SensingKind::IcBox];

/// Drives every control mode of the FMU at `path` and of the library, with each of
/// [`CHECK_SENSINGS`], with the same inputs for [`CHECK_STEPS`] steps of 1 ms; returns the number
/// of compared values. Any difference is an error naming the mode, the sensing and the time.
pub fn cross_check(path: &Path) -> Result<usize> {
    let fmu = DamperFmu::load(path)?;
    let mut compared = 0;
    for (name, value, _) in variables::CONTROL_MODES {
        for sensing in CHECK_SENSINGS {
            compared += cross_check_mode(&fmu, (name, value), sensing)?;
        }
    }
    Ok(compared)
}

/// [`cross_check`] of control mode `(name, value)` under `sensing`.
fn cross_check_mode(
    fmu: &DamperFmu,
    (name, value): (&str, i32),
    sensing: SensingKind,
) -> Result<usize> {
    let mode = variables::default_control_mode(value)
        .ok_or_else(|| CoSimError::Fmu(format!("control mode {value} has no default")))?;
    let settings = SensingSettings { kind: sensing, ..SensingSettings::default() };
    let mut config = LegConfig::with_defaults(mode)?;
    config.sensing = settings.for_leg(config.dataset.stroke_m, 0);
    let mut params = LegParameters { control_mode: Some(value), ..Default::default() };
    if sensing == SensingKind::IcBox {
        params.add_sensing(&settings, 0)?;
    }
    let name = format!("{name}, {sensing} sensing");
    let mut legs: [Box<dyn LegUnit>; 2] = [
        Box::new(fmu.instantiate(&name, &params)?),
        Box::new(InProcessLeg::new(DamperLeg::new(config)?)),
    ];
    let mut compared = 0;
    let h = 1e-3;
    for k in 0..CHECK_STEPS {
        let t = k as f64 * h;
        let u = check_inputs(t);
        let mut outs = Vec::with_capacity(2);
        for leg in legs.iter_mut() {
            leg.set_inputs(&u)?;
            outs.push(leg.outputs()?);
            leg.step(t, h)?;
        }
        if outs[0] != outs[1] {
            return Err(CoSimError::Fmu(format!(
                "mode {name}, t = {t} s: the FMU gives {:?} but the library {:?}",
                outs[0], outs[1]
            )));
        }
        compared += 5;
    }
    Ok(compared)
}

/// Whether the FMU archive at `path` is ours: its model description carries our GUID (the same
/// variable table), so that [`cross_check`] applies.
pub fn is_ours(path: &Path) -> bool {
    let description = std::fs::File::open(path)
        .ok()
        .and_then(|f| zip::ZipArchive::new(f).ok())
        .and_then(|mut z| {
            let mut s = String::new();
            std::io::Read::read_to_string(&mut z.by_name("modelDescription.xml").ok()?, &mut s)
                .ok()?;
            Some(s)
        });
    description.is_some_and(|t| t.contains(&variables::guid()))
}
