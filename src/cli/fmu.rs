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
    /// After packaging, load the archive through the `fmi` crate as an importer would and check
    /// that it reproduces the library bit for bit in every control mode.
    #[arg(long)]
    pub verify: bool,
    /// Check an existing FMU instead of packaging: its interface (every documented input and
    /// output, with the right causality) and, for ours, the bit-for-bit cross-check.
    #[arg(long, value_name = "PATH.fmu", conflicts_with_all = ["binary", "verify"])]
    pub check: Option<PathBuf>,
}

/// A private temporary folder for one command's scratch files, removed when dropped.
pub struct Scratch {
    dir: PathBuf,
}

impl Scratch {
    /// A fresh folder of our own: `create_dir` fails on one that already exists (planted or
    /// another run's), and the counter keeps two in one process apart.
    pub fn new() -> Result<Self> {
        static COUNT: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
        let mut attempt = 0;
        loop {
            let n = COUNT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            let nanos = std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map_or(0, |d| d.subsec_nanos());
            let dir =
                std::env::temp_dir().join(format!("mrsim-run-{}-{n}-{nanos}", std::process::id()));
            match std::fs::create_dir(&dir) {
                Ok(()) => return Ok(Self { dir }),
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists && attempt < 100 => {
                    attempt += 1;
                }
                Err(e) => {
                    return Err(e).with_context(|| format!("cannot create {}", dir.display()));
                }
            }
        }
    }

    /// The folder.
    pub fn dir(&self) -> &Path {
        &self.dir
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}

/// Our FMU packaged into a private temporary folder for one run, removed when dropped.
pub struct TemporaryFmu {
    scratch: Scratch,
    /// The packaged archive.
    pub path: PathBuf,
}

impl TemporaryFmu {
    /// Packages the FMU next to the running executable's library.
    pub fn package() -> Result<Self> {
        let scratch = Scratch::new()?;
        let path = scratch.dir().join("MRDamperLeg.fmu");
        package_with(&path, &default_binary()?, zip::CompressionMethod::Stored)?;
        Ok(Self { scratch, path })
    }

    /// The temporary folder holding the archive, removed with it: a place for other scratch
    /// files of the same command.
    pub fn dir(&self) -> &Path {
        self.scratch.dir()
    }
}

/// Our FMU's shared library, next to the running executable.
pub fn default_binary() -> Result<PathBuf> {
    library_next_to_exe("libmrdamperleg.so", "mrsim-fmu")
}

/// The shared library `file` of crate `package`, next to the running executable.
pub fn library_next_to_exe(file: &str, package: &str) -> Result<PathBuf> {
    let exe = std::env::current_exe().context("cannot locate the mrsim executable")?;
    let dir = exe.parent().context("the mrsim executable has no folder")?;
    for candidate in [dir.join(file), dir.join("..").join(file)] {
        if candidate.exists() {
            return Ok(candidate);
        }
    }
    bail!(
        "the FMU library {file} is not next to {}: build it with `cargo build -p {package}` \
         (same profile as mrsim) or give --binary PATH",
        exe.display()
    )
}

/// What an FMU archive holds besides its binary.
pub struct FmuContents {
    /// The model identifier (the binary's name in the archive).
    pub identifier: &'static str,
    /// `modelDescription.xml`.
    pub model_description: String,
    /// `documentation/index.html`.
    pub documentation: String,
    /// Files under `resources/`: name and content.
    pub resources: Vec<(String, Vec<u8>)>,
    /// The GUID.
    pub guid: String,
}

/// The leg FMU's archive contents: its description and the damper data sets.
pub fn leg_contents() -> FmuContents {
    FmuContents {
        identifier: MODEL_IDENTIFIER,
        model_description: variables::model_description(),
        documentation: variables::documentation_html(),
        resources: models::damper::DamperDataSet::builtin_sources()
            .map(|(name, text)| (format!("{name}.toml"), text.as_bytes().to_vec()))
            .collect(),
        guid: variables::guid(),
    }
}

/// Writes the FMU archive `out` from the shared library `binary`; returns the GUID.
pub fn package(out: &Path, binary: &Path) -> Result<String> {
    package_with(out, binary, zip::CompressionMethod::Deflated)
}

/// [`package`] with a given compression: the archives `mrsim run` and `mrsim bench` package for
/// their own use are stored uncompressed, since deflating and inflating the 20 MB library took
/// longer than a whole co-simulation.
pub fn package_with(out: &Path, binary: &Path, method: zip::CompressionMethod) -> Result<String> {
    write_fmu(out, binary, &leg_contents(), method)
}

/// Writes an FMU archive: `contents` and the shared library `binary`; returns the GUID.
pub fn write_fmu(
    out: &Path,
    binary: &Path,
    contents: &FmuContents,
    method: zip::CompressionMethod,
) -> Result<String> {
    let so = std::fs::read(binary)
        .with_context(|| format!("cannot read the FMU library {}", binary.display()))?;
    let mut files = vec![
        ("modelDescription.xml".to_string(), contents.model_description.as_bytes()),
        (format!("binaries/linux64/{}.so", contents.identifier), so.as_slice()),
        ("documentation/index.html".to_string(), contents.documentation.as_bytes()),
    ];
    files.extend(contents.resources.iter().map(|(n, b)| (format!("resources/{n}"), b.as_slice())));
    write_zip(out, &files, method)?;
    Ok(contents.guid.clone())
}

/// Writes the zip archive `out` of `files` (name, content).
pub fn write_zip(
    out: &Path,
    files: &[(String, &[u8])],
    method: zip::CompressionMethod,
) -> Result<()> {
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    }
    let file =
        std::fs::File::create(out).with_context(|| format!("cannot write {}", out.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = SimpleFileOptions::default().compression_method(method);
    for (name, bytes) in files {
        zip.start_file(name.as_str(), options).with_context(|| format!("cannot add {name}"))?;
        zip.write_all(bytes).with_context(|| format!("cannot add {name}"))?;
    }
    zip.finish().with_context(|| format!("cannot finish {}", out.display()))?;
    Ok(())
}

/// Drives every control mode of the FMU at `path` and of the library with the same inputs for
/// 2000 steps of 1 ms; returns the number of compared values. Any difference is an error.
pub fn cross_check(path: &Path) -> Result<usize> {
    use cosim::legs::{DamperFmu, InProcessLeg, LegParameters, LegUnit};
    use models::leg::{DamperLeg, LegConfig, LegInputs};
    let fmu = DamperFmu::load(path)?;
    let mut compared = 0;
    for (name, value, _) in variables::CONTROL_MODES {
        let mode = variables::default_control_mode(value).expect("a control_mode value");
        let config = LegConfig::with_defaults(mode)?;
        let params = LegParameters { control_mode: Some(value), ..Default::default() };
        let mut legs: [Box<dyn LegUnit>; 2] = [
            Box::new(fmu.instantiate(name, &params)?),
            Box::new(InProcessLeg::new(DamperLeg::new(config)?)),
        ];
        let h = 1e-3;
        for k in 0..2000 {
            let t = k as f64 * h;
            let w = 2.0 * std::f64::consts::PI * 2.0;
            let u = LegInputs {
                stroke_m: models::leg::defaults::Q_STAR_M + 0.006 * (w * t).sin(),
                stroke_velocity_mps: 0.006 * w * (w * t).cos(),
                stroke_acceleration_mps2: -0.006 * w * w * (w * t).sin(),
                upper_velocity_z_mps: 0.06 * (1.7 * w * t).cos(),
                upper_displacement_z_m: 0.005 * (1.7 * w * t).sin(),
                force_command_n: -400.0 * (0.6 * w * t).cos(),
                temperature_c: 30.0 + 20.0 * (0.3 * w * t).sin(),
            };
            let mut outs = Vec::with_capacity(2);
            for leg in legs.iter_mut() {
                leg.set_inputs(&u)?;
                outs.push(leg.outputs()?);
                leg.step(t, h)?;
            }
            if outs[0] != outs[1] {
                bail!(
                    "mode {name}, t = {t} s: the FMU gives {:?} but the library {:?}",
                    outs[0],
                    outs[1]
                );
            }
            compared += 5;
        }
    }
    Ok(compared)
}

/// Runs `mrsim fmu`.
pub fn run(a: &FmuArgs) -> Result<()> {
    if let Some(path) = &a.check {
        cosim::legs::DamperFmu::load(path)?;
        say!("{}: declares every documented input and output", path.display());
        // Ours (same GUID, so the same variable table) can also be held against the library.
        let description = std::fs::File::open(path)
            .ok()
            .and_then(|f| zip::ZipArchive::new(f).ok())
            .and_then(|mut z| {
                let mut s = String::new();
                std::io::Read::read_to_string(&mut z.by_name("modelDescription.xml").ok()?, &mut s)
                    .ok()?;
                Some(s)
            });
        if description.is_some_and(|t| t.contains(&variables::guid())) {
            let n = cross_check(path)?;
            say!(
                "{}: reproduces the library bit for bit ({n} values over 5 modes × 2000 steps)",
                path.display()
            );
        }
        return Ok(());
    }
    if a.plant {
        let out = a.out.clone().unwrap_or_else(|| "target/fmu/SuspensionPlant.fmu".into());
        let binary = match &a.binary {
            Some(b) => b.clone(),
            None => library_next_to_exe("libsuspensionplant.so", "mrsim-plant-fmu-cdylib")?,
        };
        let contents = crate::cli::ssp::plant_contents(None);
        let guid = write_fmu(&out, &binary, &contents, zip::CompressionMethod::Deflated)?;
        say!(
            "wrote {} (FMI 2.0 Co-Simulation, model identifier {}, GUID {guid})",
            out.display(),
            contents.identifier
        );
        return Ok(());
    }
    let out = a.out.clone().unwrap_or_else(|| "target/fmu/MRDamperLeg.fmu".into());
    let binary = match &a.binary {
        Some(b) => b.clone(),
        None => default_binary()?,
    };
    let guid = package(&out, &binary)?;
    say!(
        "wrote {} (FMI 2.0 Co-Simulation, model identifier {MODEL_IDENTIFIER}, GUID {guid})",
        out.display()
    );
    if a.verify {
        let n = cross_check(&out)?;
        say!(
            "verified through the fmi crate: {n} output values over 5 modes × 2000 steps equal the library bit for bit"
        );
    }
    Ok(())
}
