//! `mrsim fmu`: packages the MR damper + leg controller FMU (FMI 2.0 Co-Simulation).

use anyhow::{Context, Result, bail};
use clap::Args;
use fmu::variables::{self, MODEL_IDENTIFIER};
use std::io::Write;
use std::path::{Path, PathBuf};
use zip::write::SimpleFileOptions;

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
    /// Where to write the .fmu archive.
    #[arg(long, default_value = "target/fmu/MRDamperLeg.fmu", value_name = "PATH")]
    pub out: PathBuf,
    /// The FMU shared library to package (default: libmrdamperleg.so next to this executable).
    #[arg(long, value_name = "PATH")]
    pub binary: Option<PathBuf>,
}

fn default_binary() -> Result<PathBuf> {
    let exe = std::env::current_exe().context("cannot locate the mrsim executable")?;
    let dir = exe.parent().context("the mrsim executable has no folder")?;
    for candidate in [dir.join("libmrdamperleg.so"), dir.join("../libmrdamperleg.so")] {
        if candidate.exists() {
            return Ok(candidate);
        }
    }
    bail!(
        "the FMU library libmrdamperleg.so is not next to {}: build it with `cargo build -p mrsim-fmu` \
         (same profile as mrsim) or give --binary PATH",
        exe.display()
    )
}

/// Writes the FMU archive `out` from the shared library `binary`; returns the GUID.
pub fn package(out: &Path, binary: &Path) -> Result<String> {
    let so = std::fs::read(binary)
        .with_context(|| format!("cannot read the FMU library {}", binary.display()))?;
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    }
    let file =
        std::fs::File::create(out).with_context(|| format!("cannot write {}", out.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let deflate = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    let mut add = |name: &str, bytes: &[u8]| -> Result<()> {
        zip.start_file(name, deflate).with_context(|| format!("cannot add {name}"))?;
        zip.write_all(bytes).with_context(|| format!("cannot add {name}"))?;
        Ok(())
    };
    add("modelDescription.xml", variables::model_description().as_bytes())?;
    add(&format!("binaries/linux64/{MODEL_IDENTIFIER}.so"), &so)?;
    add("documentation/index.html", variables::documentation_html().as_bytes())?;
    for (name, text) in models::damper::DamperDataSet::builtin_sources() {
        add(&format!("resources/{name}.toml"), text.as_bytes())?;
    }
    zip.finish().with_context(|| format!("cannot finish {}", out.display()))?;
    Ok(variables::guid())
}

/// Runs `mrsim fmu`.
pub fn run(a: &FmuArgs) -> Result<()> {
    let binary = match &a.binary {
        Some(b) => b.clone(),
        None => default_binary()?,
    };
    let guid = package(&a.out, &binary)?;
    say!(
        "wrote {} (FMI 2.0 Co-Simulation, model identifier {MODEL_IDENTIFIER}, GUID {guid})",
        a.out.display()
    );
    Ok(())
}
