//! `mrsim fmu`: packages the MR damper + leg controller FMU, or the SuspensionPlant FMU (FMI 2.0
//! or FMI 3.0 Co-Simulation, one library for both).

use anyhow::Result;
use clap::Args;
use cosim::legs::package::{CHECK_STEPS, cross_check, is_ours};
use fmi_export::Version;
use fmi_export::package::CompressionMethod;
use fmu::variables::MODEL_IDENTIFIER;
use std::path::PathBuf;

/// Options of `mrsim fmu`.
#[derive(Debug, Args)]
#[command(
    after_help = "Example:\n  cargo build --workspace && mrsim fmu --out target/fmu/MRDamperLeg.fmu\n\n\
The archive holds modelDescription.xml (generated from the FMU's variable table, with a GUID derived\n\
from it), binaries/linux64/MRDamperLeg.so, documentation/index.html and the damper data sets under\n\
resources/. The shared library is the cdylib of the `mrsim-fmu` crate, built by `cargo build` next to\n\
the mrsim executable."
)]
pub struct FmuArgs {
    /// Where to write the .fmu archive (default: target/fmu/MRDamperLeg.fmu, or
    /// target/fmu/SuspensionPlant.fmu with --plant).
    #[arg(long, value_name = "PATH")]
    pub out: Option<PathBuf>,
    /// Package the SuspensionPlant FMU (the cabinet plant, `mrsim ssp`'s other component)
    /// instead of the leg: modelDescription.xml, binaries/linux64/SuspensionPlant.so (the cdylib
    /// of `mrsim-plant-fmu-cdylib`), documentation/index.html and the built-in URDFs.
    #[arg(long, conflicts_with_all = ["verify", "check"])]
    pub plant: bool,
    /// The FMU shared library to package (default: libmrdamperleg.so next to this executable).
    #[arg(long, value_name = "PATH")]
    pub binary: Option<PathBuf>,
    /// After packaging, load the archive through the `fmi` crate as an importer would (its FMI
    /// 2.0 or FMI 3.0 importer) and check that it reproduces the library bit for bit in every
    /// control mode.
    #[arg(long)]
    pub verify: bool,
    /// Check an existing FMU instead of packaging: its interface (every documented input and
    /// output, with the right causality) and, for ours, the bit-for-bit cross-check.
    #[arg(long, value_name = "PATH.fmu", conflicts_with_all = ["binary", "verify"])]
    pub check: Option<PathBuf>,
    /// The FMI version of the archive: 2 (FMI 2.0) or 3 (FMI 3.0, with an instantiation token,
    /// Float64/Int32/String variables and the independent variable `time`).
    #[arg(long, value_name = "VERSION", default_value = "2", value_parser = ["2", "3"])]
    pub fmi_version: String,
}

impl FmuArgs {
    fn version(&self) -> Version {
        if self.fmi_version == "3" { Version::Fmi3 } else { Version::Fmi2 }
    }
}

/// The standard's name of `version`.
fn standard(version: Version) -> &'static str {
    match version {
        Version::Fmi2 => "FMI 2.0",
        Version::Fmi3 => "FMI 3.0",
    }
}

/// Runs `mrsim fmu`.
pub fn run(a: &FmuArgs) -> Result<()> {
    if let Some(path) = &a.check {
        cosim::legs::DamperFmu::load(path)?;
        say!("{}: declares every documented input and output", path.display());
        // Ours (same GUID, so the same variable table) can also be held against the library.
        if is_ours(path) {
            let n = cross_check(path)?;
            say!(
                "{}: reproduces the library bit for bit ({n} values over 5 modes × 2 sensings × {CHECK_STEPS} steps)",
                path.display()
            );
        }
        return Ok(());
    }
    if a.plant {
        let out = a.out.clone().unwrap_or_else(|| "target/fmu/SuspensionPlant.fmu".into());
        let binary = match &a.binary {
            Some(b) => b.clone(),
            None => plant_fmu::package::built_library()?,
        };
        let contents = plant_fmu::package::contents(None, a.version());
        let guid = contents.write(&out, &binary, |_| CompressionMethod::Deflated)?;
        say!(
            "wrote {} ({} Co-Simulation, model identifier {}, GUID {guid})",
            out.display(),
            standard(a.version()),
            contents.identifier
        );
        return Ok(());
    }
    let out = a.out.clone().unwrap_or_else(|| "target/fmu/MRDamperLeg.fmu".into());
    let binary = match &a.binary {
        Some(b) => b.clone(),
        None => fmu::package::built_library()?,
    };
    let guid = fmu::package::write(&out, &binary, CompressionMethod::Deflated, a.version())?;
    say!(
        "wrote {} ({} Co-Simulation, model identifier {MODEL_IDENTIFIER}, GUID {guid})",
        out.display(),
        standard(a.version())
    );
    if a.verify {
        let n = cross_check(&out)?;
        say!(
            "verified through the fmi crate: {n} output values over 5 modes × 2 sensings (ideal, IC box) × {CHECK_STEPS} steps equal the library bit for bit"
        );
    }
    Ok(())
}
