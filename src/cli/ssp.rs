//! `mrsim ssp`: the whole suspension as an SSP 1.0 archive — the SuspensionPlant FMU, one
//! MRDamperLeg component per damper, every connection, and parameter sets for the experiment.

use crate::cli::disturbance::Kind;
use anyhow::Result;
use clap::Args;
use cosim::plant::Engine;
use cosim::ssp::{SspBinaries, SspExperiment, SspFloor};
use cosim::study::Control;
use fmi_export::package::Scratch;
use std::path::PathBuf;

/// Options of `mrsim ssp`.
#[derive(Debug, Args)]
#[command(after_help = "Example:\n  mrsim ssp --config pyramid --out out/suspension.ssp\n\n\
The archive holds SystemStructure.ssd (the plant, one leg component per damper, every connection and\n\
the default experiment with its step as an OSP FixedStepAlgorithm annotation), resources/SuspensionPlant.fmu,\n\
resources/MRDamperLeg.fmu and one parameter set per component (resources/plant.ssv, resources/legN.ssv).\n\
libcosim applies the parameter sets itself; FMPy's simulate_ssp takes them as its parameter_set argument\n\
(see the README). Centralized Skyhook is not offered: the SSP covers the decentralized laws (README).")]
pub struct SspArgs {
    /// Configuration: a built-in name (shipped in the plant FMU), or a URDF path (written into
    /// the parameter set as an absolute path, so the archive then runs only on this machine).
    #[arg(long, default_value = "pyramid", value_name = "NAME|PATH")]
    pub config: String,
    /// Control law of the legs (a decentralized one).
    #[arg(long, value_enum, default_value = "skyhook")]
    pub control: Control,
    /// Built-in floor disturbance the plant synthesizes.
    #[arg(long, value_enum, default_value = "colored-delivered")]
    pub kind: Kind,
    /// Seed of the floor's random phases (an FMI Integer: at most 2147483647).
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u32).range(0..=i32::MAX as i64))]
    pub seed: u32,
    /// Duration of the experiment and of the synthesized floor [s].
    #[arg(long, default_value_t = 60.0, value_name = "S")]
    pub duration: f64,
    /// A measured floor record (CSV whose header names its units, as `mrsim run --record`
    /// reads it) instead of a synthesized floor: copied into the plant FMU's resources as
    /// floor_record.csv; the experiment lasts the record.
    #[arg(long, value_name = "PATH.csv", conflicts_with_all = ["kind", "seed", "duration"])]
    pub record: Option<PathBuf>,
    /// Communication step and floor sample period [s].
    #[arg(long, default_value_t = 1e-3, value_name = "S")]
    pub dt: f64,
    /// Factor on the floor motion.
    #[arg(long, default_value_t = 1.0, value_name = "FACTOR")]
    pub scale: f64,
    /// Damper operating temperature [°C].
    #[arg(long, default_value_t = 25.0, value_name = "DEGC", allow_negative_numbers = true)]
    pub temperature: f64,
    /// Characterization temperature of the legs' damper model [°C] (3.5.3).
    #[arg(long, default_value_t = 50.0, value_name = "DEGC", allow_negative_numbers = true)]
    pub char_temperature: f64,
    #[command(flatten)]
    pub sensing: crate::config::SensingArgs,
    /// The plant inside the SuspensionPlant FMU.
    #[arg(long, value_enum, default_value = "scene")]
    pub engine: Engine,
    /// Where to write the archive.
    #[arg(long, default_value = "out/suspension.ssp", value_name = "PATH.ssp")]
    pub out: PathBuf,
    /// The FMI version of the archive's FMUs: 2 (FMI 2.0) or 3 (FMI 3.0).
    #[arg(long, value_name = "VERSION", default_value = "2", value_parser = ["2", "3"])]
    pub fmi_version: String,
}

impl SspArgs {
    /// The experiment these options describe.
    pub fn experiment(&self) -> SspExperiment {
        let floor = match &self.record {
            Some(path) => SspFloor::Record(path.clone()),
            None => SspFloor::Synthesized {
                kind: self.kind,
                seed: self.seed,
                duration_s: self.duration,
            },
        };
        SspExperiment {
            config: self.config.clone(),
            control: self.control,
            floor,
            dt: self.dt,
            scale: self.scale,
            temperature_c: self.temperature,
            characterization_c: self.char_temperature,
            sensing: self.sensing.settings(),
            engine: self.engine,
            fmi_version: if self.fmi_version == "3" {
                fmi_export::Version::Fmi3
            } else {
                fmi_export::Version::Fmi2
            },
        }
    }
}

/// Runs `mrsim ssp`.
pub fn run(a: &SspArgs) -> Result<()> {
    let scratch = Scratch::new()?;
    let written = a.experiment().write(&a.out, &SspBinaries::next_to_exe()?, scratch.dir())?;
    say!(
        "wrote {} (SSP 1.0: SuspensionPlant + {} MRDamperLeg components, {} s at {} s, {:?})",
        a.out.display(),
        written.legs,
        written.duration_s,
        a.dt,
        a.control
    );
    Ok(())
}
