//! Writing an SSP 1.0 archive of the whole suspension: the SuspensionPlant FMU, one MRDamperLeg
//! component per damper, every connection, and one parameter set per component for the
//! experiment — the archive [`super::run_archive`] and third-party SSP tools read.

use super::ParameterValue as Value;
use crate::control::Control;
use crate::error::{CoSimError, Result};
use crate::plant::Engine;
use crate::scenario::Scenario;
use fmi_export::package::{CompressionMethod, FmuContents, write_zip};
use fmu::variables::parameter;
use models::control::ControlMode;
use models::control::ic_box::{SensingKind, SensingSettings};
use models::control::mode_value::control_mode_value;
use models::signals::DisturbanceKind;
use plant_fmu::variables::{self as plant_vars, LEG_OUTPUTS, MAX_LEGS};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The floor of the archive's experiment.
#[derive(Debug, Clone)]
pub enum SspFloor {
    /// A built-in floor the plant synthesizes.
    Synthesized {
        /// The disturbance.
        kind: DisturbanceKind,
        /// The seed of its random phases (an FMI Integer).
        seed: u32,
        /// The experiment's duration [s].
        duration_s: f64,
    },
    /// A measured floor record (CSV whose header names its units), copied into the plant FMU's
    /// resources; the experiment lasts the record.
    Record(PathBuf),
}

/// What the archive holds: the suspension, its control, its floor and the step.
#[derive(Debug, Clone)]
pub struct SspExperiment {
    /// A built-in configuration name (shipped in the plant FMU) or a URDF path (written into
    /// the parameter set as an absolute path, so the archive then runs only on this machine).
    pub config: String,
    /// The legs' control law (a decentralized one).
    pub control: Control,
    /// The floor.
    pub floor: SspFloor,
    /// Communication step and floor sample period [s].
    pub dt: f64,
    /// Factor on the floor motion.
    pub scale: f64,
    /// Damper operating temperature [°C].
    pub temperature_c: f64,
    /// Characterization temperature of the legs' damper model [°C] (3.5.3).
    pub characterization_c: f64,
    /// The legs' sensing: with the IC box, the plant's accelerometer outputs are connected too.
    pub sensing: SensingSettings,
    /// The plant inside the SuspensionPlant FMU.
    pub engine: Engine,
    /// The FMI version of both FMUs in the archive.
    pub fmi_version: fmi_export::Version,
}

/// The two FMU libraries the archive packages.
#[derive(Debug, Clone)]
pub struct SspBinaries {
    /// The SuspensionPlant FMU's shared library.
    pub plant: PathBuf,
    /// The MRDamperLeg FMU's shared library.
    pub leg: PathBuf,
}

impl SspBinaries {
    /// Both libraries where a workspace build puts them, next to the running executable.
    pub fn next_to_exe() -> Result<Self> {
        Ok(Self {
            plant: plant_fmu::package::built_library().map_err(package_error)?,
            leg: fmu::package::built_library().map_err(package_error)?,
        })
    }
}

/// The archive written: its number of legs and the experiment's duration [s].
#[derive(Debug, Clone, Copy)]
pub struct SspWritten {
    /// Leg components.
    pub legs: usize,
    /// The experiment's stop time [s].
    pub duration_s: f64,
}

fn package_error(e: fmi_export::package::PackageError) -> CoSimError {
    CoSimError::Fmu(e.to_string())
}

fn options(message: String) -> CoSimError {
    CoSimError::Options(message)
}

/// `s` escaped for an XML attribute.
fn attr(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// An `ssv:ParameterSet` document.
fn parameter_set(name: &str, values: &[(&str, Value)]) -> String {
    let mut x = format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<ssv:ParameterSet xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" version=\"1.0\" name=\"{}\">\n  <ssv:Parameters>\n",
        attr(name)
    );
    for (n, v) in values {
        let (tag, value) = match v {
            Value::Real(r) => ("Real", format!("{r:?}")),
            Value::Integer(i) => ("Integer", i.to_string()),
            Value::Boolean(b) => ("Boolean", b.to_string()),
            Value::Text(t) => ("String", attr(t)),
        };
        let _ = writeln!(
            x,
            "    <ssv:Parameter name=\"{n}\"><ssv:{tag} value=\"{value}\"/></ssv:Parameter>"
        );
    }
    x + "  </ssv:Parameters>\n</ssv:ParameterSet>\n"
}

/// One `ssd:Component` with its connectors and parameter binding.
fn component(name: &str, fmu: &str, connectors: &[(String, &str, &str)]) -> String {
    let mut x = format!(
        "      <ssd:Component name=\"{name}\" source=\"resources/{fmu}.fmu\" type=\"application/x-fmu-sharedlibrary\">\n        <ssd:Connectors>\n"
    );
    for (c, kind, ty) in connectors {
        let _ = writeln!(
            x,
            "          <ssd:Connector name=\"{c}\" kind=\"{kind}\"><ssc:{ty}/></ssd:Connector>"
        );
    }
    x + &format!(
        "        </ssd:Connectors>\n        <ssd:ParameterBindings>\n          <ssd:ParameterBinding source=\"resources/{name}.ssv\"/>\n        </ssd:ParameterBindings>\n      </ssd:Component>\n"
    )
}

/// The plant's connectors: each leg's force in and signals out, the body outputs, the counters.
fn plant_connectors(legs: usize) -> Vec<(String, &'static str, &'static str)> {
    let mut c = Vec::new();
    for n in 1..=legs {
        c.push((format!("leg{n}_damper_force_n"), "input", "Real"));
        c.extend(LEG_OUTPUTS.iter().map(|(s, _, _)| (format!("leg{n}_{s}"), "output", "Real")));
    }
    c.extend(plant_vars::BODY_OUTPUTS.iter().map(|(s, _, _)| (s.to_string(), "output", "Real")));
    c.push(("leg_count".into(), "output", "Integer"));
    c.extend(plant_vars::EVENT_OUTPUTS.iter().map(|(s, _)| (s.to_string(), "output", "Integer")));
    c
}

/// The plant's leg outputs the legs take: the accelerometer's only with the IC box.
fn driven(sensing: SensingKind) -> &'static [(&'static str, &'static str, &'static str)] {
    match sensing {
        SensingKind::Ideal => &LEG_OUTPUTS[..plant_vars::IDEAL_LEG_OUTPUTS],
        SensingKind::IcBox => &LEG_OUTPUTS,
    }
}

/// A leg's connectors: only the inputs the plant drives (FMPy wires an unconnected input
/// connector wrongly), and the outputs worth recording.
fn leg_connectors(sensing: SensingKind) -> Vec<(String, &'static str, &'static str)> {
    let mut c: Vec<_> =
        driven(sensing).iter().map(|(s, _, _)| (s.to_string(), "input", "Real")).collect();
    c.extend(
        ["damper_force_n", "current_a", "desired_force_n"]
            .map(|s| (s.to_string(), "output", "Real")),
    );
    c
}

/// The connections plant → legs first, then legs → plant (the order [`super::run_archive`]
/// evaluates them in).
fn connections(legs: usize, sensing: SensingKind) -> String {
    let mut x = String::new();
    let mut connect = |a: &str, ac: &str, b: &str, bc: &str| {
        let _ = writeln!(
            x,
            "      <ssd:Connection startElement=\"{a}\" startConnector=\"{ac}\" endElement=\"{b}\" endConnector=\"{bc}\"/>"
        );
    };
    for n in 1..=legs {
        for (s, _, _) in driven(sensing) {
            connect("plant", &format!("leg{n}_{s}"), &format!("leg{n}"), s);
        }
    }
    for n in 1..=legs {
        connect(&format!("leg{n}"), "damper_force_n", "plant", &format!("leg{n}_damper_force_n"));
    }
    x
}

/// `SystemStructure.ssd` for `legs` legs, with the experiment's stop time and step.
fn system_structure(
    name: &str,
    legs: usize,
    duration: f64,
    dt: f64,
    sensing: SensingKind,
) -> String {
    let name = attr(name);
    let mut x = format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<ssd:SystemStructureDescription xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" xmlns:osp=\"http://opensimulationplatform.com/SSP/OSPAnnotations\" version=\"1.0\" name=\"{name}\" generationTool=\"mrsim {}\">\n  <ssd:System name=\"{name}\" description=\"cabinet suspension: the SuspensionPlant FMU and one MRDamperLeg FMU per damper\">\n    <ssd:Elements>\n",
        env!("CARGO_PKG_VERSION")
    );
    x += &component("plant", plant_vars::MODEL_IDENTIFIER, &plant_connectors(legs));
    for n in 1..=legs {
        let connectors = leg_connectors(sensing);
        x += &component(&format!("leg{n}"), fmu::variables::MODEL_IDENTIFIER, &connectors);
    }
    x += "    </ssd:Elements>\n    <ssd:Connections>\n";
    x += &connections(legs, sensing);
    x + &format!(
        "    </ssd:Connections>\n  </ssd:System>\n  <ssd:DefaultExperiment startTime=\"0.0\" stopTime=\"{duration:?}\">\n    <ssd:Annotations>\n      <ssc:Annotation type=\"com.opensimulationplatform\">\n        <osp:Algorithm>\n          <osp:FixedStepAlgorithm baseStepSize=\"{dt:?}\"/>\n        </osp:Algorithm>\n      </ssc:Annotation>\n    </ssd:Annotations>\n  </ssd:DefaultExperiment>\n</ssd:SystemStructureDescription>\n"
    )
}

/// The floor as the archive carries it: a record's bytes (for the plant FMU's resources) or
/// none, and the experiment's duration [s].
struct ArchiveFloor {
    record: Option<Vec<u8>>,
    duration_s: f64,
}

/// The floor of `e`; a record is read here once, so that a bad one fails before any archive is
/// written.
fn archive_floor(e: &SspExperiment) -> Result<ArchiveFloor> {
    let (floor, archived) = match &e.floor {
        SspFloor::Synthesized { kind, seed, duration_s } => {
            let floor =
                models::signals::synthesize(&kind.spectrum(), *duration_s, e.dt, *seed as u64);
            (floor, ArchiveFloor { record: None, duration_s: *duration_s })
        }
        SspFloor::Record(path) => {
            let record = crate::floor_csv::read(path, e.dt, None, 0.1)?;
            let bytes = std::fs::read(path)
                .map_err(|source| CoSimError::Read { path: path.display().to_string(), source })?;
            let duration_s = record.run_length_s();
            (record, ArchiveFloor { record: Some(bytes), duration_s })
        }
    };
    // The plant FMU refuses a floor its scale leaves non-finite: so does the archive.
    floor
        .checked_scaled(e.scale)
        .map_err(|err| options(format!("the floor scale {:?}: {err}", e.scale)))?;
    Ok(archived)
}

/// The plant's parameter set.
fn plant_parameters(
    e: &SspExperiment,
    config: &str,
    scenario: &Scenario,
    floor: &ArchiveFloor,
) -> String {
    let sus = &scenario.suspension;
    let (kind, seed) = match &e.floor {
        SspFloor::Synthesized { kind, seed, .. } => (*kind, *seed),
        SspFloor::Record(_) => (DisturbanceKind::ColoredDelivered, 1),
    };
    let record = floor.record.as_ref().map_or("", |_| plant_fmu::package::RECORD_RESOURCE);
    parameter_set(
        "plant",
        &[
            ("config", Value::Text(config.into())),
            ("engine", Value::Text(e.engine.name().into())),
            ("floor_kind", Value::Text(kind.name().into())),
            ("floor_record", Value::Text(record.into())),
            ("floor_seed", Value::Integer(i32::try_from(seed).unwrap_or(i32::MAX))),
            ("floor_scale", Value::Real(e.scale)),
            ("duration_s", Value::Real(floor.duration_s)),
            ("floor_dt_s", Value::Real(e.dt)),
            ("temperature_c", Value::Real(e.temperature_c)),
            ("mass_kg", Value::Real(sus.payload.mass_kg)),
            ("cg_fraction", Value::Real(sus.cg_fraction())),
        ],
    )
}

/// Leg `i`'s parameter set: what `mrsim run` sets on each leg FMU, and the law's gains.
fn leg_parameters(e: &SspExperiment, scenario: &Scenario, i: usize) -> Result<String> {
    let d = &scenario.suspension.dampers[i];
    let mode = e.control.leg_mode();
    let mut values = vec![
        (parameter::CONTROL_MODE, Value::Integer(control_mode_value(&mode))),
        (parameter::Q_STAR_M, Value::Real(d.q_star_m)),
        (parameter::PHI_MAX_A, Value::Real(d.dataset.phi_max_a)),
        (parameter::COIL_LAG_S, Value::Real(d.dataset.coil_lag_s)),
        (parameter::CHARACTERIZATION_TEMPERATURE_C, Value::Real(e.characterization_c)),
        (parameter::DATASET, Value::Text(d.dataset_source.clone())),
    ];
    match mode {
        ControlMode::Skyhook(s) => {
            values.push(("skyhook_gain_n_s_per_m", Value::Real(s.gain_n_s_per_m)))
        }
        ControlMode::SlidingMode(s) => values.push(("smc_gain_per_s", Value::Real(s.gain_per_s))),
        _ => {}
    }
    if e.sensing.kind == SensingKind::IcBox {
        let (integers, reals) = fmu::variables::sensing_values(&e.sensing, i).map_err(options)?;
        values.extend(integers.map(|(n, v)| (n, Value::Integer(v))));
        values.extend(reals.map(|(n, v)| (n, Value::Real(v))));
    }
    Ok(parameter_set(&format!("leg{}", i + 1), &values))
}

/// The configuration as the plant's parameter names it: a built-in name as is, a path absolute.
fn config_parameter(config: &str) -> Result<String> {
    if crate::configurations::BUILTIN.iter().any(|(n, _)| *n == config) {
        return Ok(config.into());
    }
    let path = std::fs::canonicalize(config).map_err(|_| {
        options(format!("the configuration `{config}` is neither a built-in name nor a file"))
    })?;
    Ok(path.display().to_string())
}

impl SspExperiment {
    /// Checks what the archive cannot carry; the step bound is the one [`super::run_archive`]
    /// reads archives with, so each accepts what the other does.
    pub fn check(&self) -> Result<()> {
        if self.control == Control::CentralSkyhook {
            return Err(options("the SSP covers the decentralized laws (off, on, skyhook, smc): centralized Skyhook would need a controller FMU between the plant and the legs, which a Jacobi master (libcosim, FMPy) would delay by a second communication step (see the README)".into()));
        }
        let grid = |e: models::signals::FloorGridError| options(e.to_string());
        models::signals::check_step(self.dt).map_err(grid)?;
        models::signals::check_scale(self.scale).map_err(grid)?;
        if let SspFloor::Synthesized { duration_s, seed, .. } = self.floor {
            // The floor's one check, as the plant FMU applies it to these parameters.
            models::signals::FloorGrid::new(duration_s, self.dt, self.scale).map_err(grid)?;
            if i32::try_from(seed).is_err() {
                return Err(options(format!(
                    "the seed is an FMI Integer: at most {}, got {seed}",
                    i32::MAX
                )));
            }
        }
        Ok(())
    }

    /// Writes the archive to `out` with the FMU libraries `binaries`, packaging both FMUs in
    /// `scratch` first; written beside `out` and moved into place, so that a failure leaves no
    /// archive looking whole.
    pub fn write(&self, out: &Path, binaries: &SspBinaries, scratch: &Path) -> Result<SspWritten> {
        self.check()?;
        let config = config_parameter(&self.config)?;
        let scenario =
            Scenario::new(&config, self.control)?.with_temperature(self.temperature_c)?;
        let legs = scenario.suspension.dampers.len();
        if legs > MAX_LEGS {
            return Err(options(format!(
                "{}: {legs} legs, the plant FMU takes at most {MAX_LEGS}",
                self.config
            )));
        }
        if let Err((name, value, why)) = self.sensing.check() {
            return Err(options(format!("{name} = {value} {why}")));
        }
        let floor = archive_floor(self)?;
        let [plant_fmu, leg_fmu] =
            packaged_fmus(scratch, binaries, floor.record.as_deref(), self.fmi_version)?;
        let name = &scenario.suspension.name;
        let mut files: Vec<(String, Vec<u8>)> = vec![
            (
                "SystemStructure.ssd".into(),
                system_structure(name, legs, floor.duration_s, self.dt, self.sensing.kind)
                    .into_bytes(),
            ),
            ("resources/SuspensionPlant.fmu".into(), plant_fmu),
            ("resources/MRDamperLeg.fmu".into(), leg_fmu),
            (
                "resources/plant.ssv".into(),
                plant_parameters(self, &config, &scenario, &floor).into_bytes(),
            ),
        ];
        for i in 0..legs {
            files.push((
                format!("resources/leg{}.ssv", i + 1),
                leg_parameters(self, &scenario, i)?.into_bytes(),
            ));
        }
        let files: Vec<(String, &[u8])> =
            files.iter().map(|(n, b)| (n.clone(), b.as_slice())).collect();
        let mut partial = out.to_path_buf().into_os_string();
        partial.push(".partial");
        let partial = PathBuf::from(partial);
        write_zip(&partial, &files, entry_compression).map_err(package_error)?;
        std::fs::rename(&partial, out).map_err(|source| CoSimError::Read {
            path: format!("{} (moving it into place)", partial.display()),
            source,
        })?;
        Ok(SspWritten { legs, duration_s: floor.duration_s })
    }
}

/// How the archive stores its entry `name`: the FMUs as they are, the text deflated.
///
/// An importer unpacks the FMUs before it loads them, and inflating the plant's 6 MB library
/// took about 25 ms of the 30 ms our master spent loading an archive beyond what `mrsim run`
/// does (measured by perf samples of `mrsim run --ssp`); stored, the archive is 7.7 MB
/// instead of 3.3 MB, and every importer (ours, libcosim, FMPy) reads it without inflating.
fn entry_compression(name: &str) -> CompressionMethod {
    if name.ends_with(".fmu") { CompressionMethod::Stored } else { CompressionMethod::Deflated }
}

/// How an FMU in the archive stores its entry `name`: the shared library as it is (see
/// [`entry_compression`]), the rest — the model description, the documentation, the URDFs and
/// a floor record, which can be megabytes of CSV — deflated.
fn fmu_entry_compression(name: &str) -> CompressionMethod {
    if name.starts_with("binaries/") {
        CompressionMethod::Stored
    } else {
        CompressionMethod::Deflated
    }
}

/// Both FMUs packaged for FMI `version` (see [`fmu_entry_compression`]) into `scratch`, read
/// back.
fn packaged_fmus(
    scratch: &Path,
    binaries: &SspBinaries,
    record: Option<&[u8]>,
    version: fmi_export::Version,
) -> Result<[Vec<u8>; 2]> {
    let pack = |name: &str, contents: FmuContents, binary: &Path| -> Result<Vec<u8>> {
        let path = scratch.join(name);
        contents.write(&path, binary, fmu_entry_compression).map_err(package_error)?;
        std::fs::read(&path)
            .map_err(|source| CoSimError::Read { path: path.display().to_string(), source })
    };
    Ok([
        pack(
            "SuspensionPlant.fmu",
            plant_fmu::package::contents(record, version),
            &binaries.plant,
        )?,
        pack("MRDamperLeg.fmu", fmu::package::contents(version), &binaries.leg)?,
    ])
}
