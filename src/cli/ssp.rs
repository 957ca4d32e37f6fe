//! `mrsim ssp`: the whole suspension as an SSP 1.0 archive — the SuspensionPlant FMU, one
//! MRDamperLeg component per damper, every connection, and parameter sets for the experiment.

use crate::cli::disturbance::Kind;
use crate::cli::fmu::{FmuContents, leg_contents, library_next_to_exe, write_fmu, write_zip};
use anyhow::{Context, Result, bail, ensure};
use clap::Args;
use cosim::Scenario;
use cosim::plant::Engine;
// The values `mrsim ssp` writes are the ones `mrsim run --ssp` reads back.
use cosim::ssp::ParameterValue as Value;
use cosim::study::Control;
use models::control::mode_value::control_mode_value;
use plant_fmu::variables::{self as plant, LEG_OUTPUTS, MAX_LEGS};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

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
    /// The plant inside the SuspensionPlant FMU.
    #[arg(long, value_enum, default_value = "scene")]
    pub engine: Engine,
    /// Where to write the archive.
    #[arg(long, default_value = "out/suspension.ssp", value_name = "PATH.ssp")]
    pub out: PathBuf,
}

/// The name a floor record takes in the plant FMU's resources.
const RECORD_RESOURCE: &str = "floor_record.csv";

/// The SuspensionPlant FMU's archive contents: its description, the built-in URDFs and, when
/// given, a floor record.
pub fn plant_contents(record: Option<&[u8]>) -> FmuContents {
    let mut resources: Vec<(String, Vec<u8>)> = cosim::configurations::BUILTIN
        .iter()
        .map(|(name, text)| (format!("{name}.urdf"), text.as_bytes().to_vec()))
        .collect();
    resources.extend(record.map(|r| (RECORD_RESOURCE.to_string(), r.to_vec())));
    FmuContents {
        identifier: plant::MODEL_IDENTIFIER,
        model_description: plant::model_description(),
        documentation: plant::documentation_html(),
        resources,
        guid: plant::guid(),
    }
}

/// The floor of the archive's plant: a record's bytes (for the plant FMU's resources), or none
/// (synthesized), and the experiment's duration [s].
struct ArchiveFloor {
    record: Option<Vec<u8>>,
    duration_s: f64,
}

/// The floor `a` asks for; a record is read here once, so that a bad one fails before any
/// archive is written.
fn archive_floor(a: &SspArgs) -> Result<ArchiveFloor> {
    let Some(path) = &a.record else {
        return Ok(ArchiveFloor { record: None, duration_s: a.duration });
    };
    let record = crate::floor::read(path, a.dt, None, 0.1)?;
    ensure!(record.duration() >= 1.0, "{}: the record lasts less than 1 s", path.display());
    let bytes = std::fs::read(path).with_context(|| format!("cannot read {}", path.display()))?;
    Ok(ArchiveFloor { record: Some(bytes), duration_s: record.duration() })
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
    c.extend(plant::BODY_OUTPUTS.iter().map(|(s, _, _)| (s.to_string(), "output", "Real")));
    c.push(("leg_count".into(), "output", "Integer"));
    c.extend(plant::EVENT_OUTPUTS.iter().map(|(s, _)| (s.to_string(), "output", "Integer")));
    c
}

/// A leg's connectors: only the inputs the plant drives (FMPy wires an unconnected input
/// connector wrongly), and the outputs worth recording.
fn leg_connectors() -> Vec<(String, &'static str, &'static str)> {
    let mut c: Vec<_> =
        LEG_OUTPUTS.iter().map(|(s, _, _)| (s.to_string(), "input", "Real")).collect();
    c.extend(
        ["damper_force_n", "current_a", "desired_force_n"]
            .map(|s| (s.to_string(), "output", "Real")),
    );
    c
}

/// `SystemStructure.ssd` for `legs` legs: the connections plant → legs first, then legs →
/// plant (the order `mrsim run --ssp` evaluates them in).
fn system_structure(name: &str, legs: usize, duration: f64, dt: f64) -> String {
    let name = attr(name);
    let mut x = format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<ssd:SystemStructureDescription xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" xmlns:osp=\"http://opensimulationplatform.com/SSP/OSPAnnotations\" version=\"1.0\" name=\"{name}\" generationTool=\"mrsim {}\">\n  <ssd:System name=\"{name}\" description=\"cabinet suspension: the SuspensionPlant FMU and one MRDamperLeg FMU per damper\">\n    <ssd:Elements>\n",
        env!("CARGO_PKG_VERSION")
    );
    x += &component("plant", plant::MODEL_IDENTIFIER, &plant_connectors(legs));
    for n in 1..=legs {
        x += &component(&format!("leg{n}"), fmu::variables::MODEL_IDENTIFIER, &leg_connectors());
    }
    x += "    </ssd:Elements>\n    <ssd:Connections>\n";
    let mut connect = |a: &str, ac: &str, b: &str, bc: &str| {
        let _ = writeln!(
            x,
            "      <ssd:Connection startElement=\"{a}\" startConnector=\"{ac}\" endElement=\"{b}\" endConnector=\"{bc}\"/>"
        );
    };
    for n in 1..=legs {
        for (s, _, _) in LEG_OUTPUTS {
            connect("plant", &format!("leg{n}_{s}"), &format!("leg{n}"), s);
        }
    }
    for n in 1..=legs {
        connect(&format!("leg{n}"), "damper_force_n", "plant", &format!("leg{n}_damper_force_n"));
    }
    x + &format!(
        "    </ssd:Connections>\n  </ssd:System>\n  <ssd:DefaultExperiment startTime=\"0.0\" stopTime=\"{duration:?}\">\n    <ssd:Annotations>\n      <ssc:Annotation type=\"com.opensimulationplatform\">\n        <osp:Algorithm>\n          <osp:FixedStepAlgorithm baseStepSize=\"{dt:?}\"/>\n        </osp:Algorithm>\n      </ssc:Annotation>\n    </ssd:Annotations>\n  </ssd:DefaultExperiment>\n</ssd:SystemStructureDescription>\n"
    )
}

/// The plant's parameter set.
fn plant_parameters(
    a: &SspArgs,
    config: &str,
    scenario: &Scenario,
    floor: &ArchiveFloor,
) -> String {
    let sus = &scenario.suspension;
    let kind = clap::ValueEnum::to_possible_value(&a.kind).expect("no kind is hidden");
    let engine = match a.engine {
        Engine::Scene => "scene",
        Engine::Reference => "reference",
    };
    parameter_set(
        "plant",
        &[
            ("config", Value::Text(config.into())),
            ("engine", Value::Text(engine.into())),
            ("floor_kind", Value::Text(kind.get_name().into())),
            (
                "floor_record",
                Value::Text(floor.record.as_ref().map_or("", |_| RECORD_RESOURCE).into()),
            ),
            (
                "floor_seed",
                Value::Integer(i32::try_from(a.seed).expect("--seed is at most i32::MAX")),
            ),
            ("floor_scale", Value::Real(a.scale)),
            ("duration_s", Value::Real(floor.duration_s)),
            ("floor_dt_s", Value::Real(a.dt)),
            ("temperature_c", Value::Real(a.temperature)),
            ("mass_kg", Value::Real(sus.payload.mass_kg)),
            ("cg_fraction", Value::Real(sus.cg_fraction())),
        ],
    )
}

/// Leg `i`'s parameter set: what `mrsim run` sets on each leg FMU, and the law's gains.
fn leg_parameters(a: &SspArgs, scenario: &Scenario, i: usize) -> String {
    let d = &scenario.suspension.dampers[i];
    let mode = a.control.leg_mode();
    let mut values = vec![
        ("control_mode", Value::Integer(control_mode_value(&mode))),
        ("q_star_m", Value::Real(d.q_star_m)),
        ("phi_max_a", Value::Real(d.dataset.phi_max_a)),
        ("coil_lag_s", Value::Real(d.dataset.coil_lag_s)),
        ("characterization_temperature_c", Value::Real(a.char_temperature)),
        ("dataset", Value::Text(d.dataset_source.clone())),
    ];
    match mode {
        models::control::ControlMode::Skyhook(s) => {
            values.push(("skyhook_gain_n_s_per_m", Value::Real(s.gain_n_s_per_m)))
        }
        models::control::ControlMode::SlidingMode(s) => {
            values.push(("smc_gain_per_s", Value::Real(s.gain_per_s)))
        }
        _ => {}
    }
    parameter_set(&format!("leg{}", i + 1), &values)
}

/// The configuration as the plant's parameter names it: a built-in name as is, a path absolute.
fn config_parameter(config: &str) -> Result<String> {
    if cosim::configurations::BUILTIN.iter().any(|(n, _)| *n == config) {
        return Ok(config.into());
    }
    let path = std::fs::canonicalize(config)
        .with_context(|| format!("--config `{config}` is neither a built-in name nor a file"))?;
    Ok(path.display().to_string())
}

/// Checks what the archive cannot carry.
fn check(a: &SspArgs) -> Result<()> {
    if a.control == Control::CentralSkyhook {
        bail!(
            "the SSP covers the decentralized laws (off, on, skyhook, smc): centralized Skyhook would need a controller FMU between the plant and the legs, which a Jacobi master (libcosim, FMPy) would delay by a second communication step (see the README)"
        );
    }
    // The step bound is the one `run --ssp` reads archives with, so each accepts the other.
    let max_dt = cosim::ssp::MAX_STEP_S;
    ensure!(
        a.duration >= 1.0 && a.duration.is_finite() && a.dt > 0.0 && a.dt <= max_dt,
        "--duration must be a finite number of seconds, at least 1, and --dt in (0, {max_dt}] s"
    );
    ensure!(
        a.scale > 0.0 && a.scale.is_finite(),
        "--scale must be a positive factor, got {}",
        a.scale
    );
    Ok(())
}

/// Both FMUs packaged (uncompressed, the archive deflates them) into `scratch`, read back.
fn packaged_fmus(scratch: &Path, record: Option<&[u8]>) -> Result<[Vec<u8>; 2]> {
    let stored = zip::CompressionMethod::Stored;
    let plant_fmu = scratch.join("SuspensionPlant.fmu");
    let plant_binary = library_next_to_exe("libsuspensionplant.so", "mrsim-plant-fmu-cdylib")?;
    write_fmu(&plant_fmu, &plant_binary, &plant_contents(record), stored)?;
    let leg_fmu = scratch.join("MRDamperLeg.fmu");
    write_fmu(&leg_fmu, &crate::cli::fmu::default_binary()?, &leg_contents(), stored)?;
    let read = |p: &Path| std::fs::read(p).with_context(|| format!("cannot read {}", p.display()));
    Ok([read(&plant_fmu)?, read(&leg_fmu)?])
}

/// Writes the archive; returns the number of legs and the experiment's duration [s].
pub fn write_ssp(a: &SspArgs, scratch: &Path) -> Result<(usize, f64)> {
    check(a)?;
    let config = config_parameter(&a.config)?;
    let scenario = Scenario::new(&config, a.control)?.with_temperature(a.temperature)?;
    let legs = scenario.suspension.dampers.len();
    ensure!(legs <= MAX_LEGS, "{}: {legs} legs, the plant FMU takes at most {MAX_LEGS}", a.config);
    let floor = archive_floor(a)?;
    let [plant_fmu, leg_fmu] = packaged_fmus(scratch, floor.record.as_deref())?;
    let name = &scenario.suspension.name;
    let mut files: Vec<(String, Vec<u8>)> = vec![
        (
            "SystemStructure.ssd".into(),
            system_structure(name, legs, floor.duration_s, a.dt).into_bytes(),
        ),
        ("resources/SuspensionPlant.fmu".into(), plant_fmu),
        ("resources/MRDamperLeg.fmu".into(), leg_fmu),
        (
            "resources/plant.ssv".into(),
            plant_parameters(a, &config, &scenario, &floor).into_bytes(),
        ),
    ];
    for i in 0..legs {
        let ssv = leg_parameters(a, &scenario, i).into_bytes();
        files.push((format!("resources/leg{}.ssv", i + 1), ssv));
    }
    let files: Vec<(String, &[u8])> =
        files.iter().map(|(n, b)| (n.clone(), b.as_slice())).collect();
    // Written beside and moved into place, so that a failure leaves no archive looking whole.
    let mut partial = a.out.clone().into_os_string();
    partial.push(".partial");
    let partial = PathBuf::from(partial);
    write_zip(&partial, &files, zip::CompressionMethod::Deflated)?;
    std::fs::rename(&partial, &a.out)
        .with_context(|| format!("cannot move {} into place", partial.display()))?;
    Ok((legs, floor.duration_s))
}

/// Runs `mrsim ssp`.
pub fn run(a: &SspArgs) -> Result<()> {
    let scratch = crate::cli::fmu::Scratch::new()?;
    let (legs, duration) = write_ssp(a, scratch.dir())?;
    say!(
        "wrote {} (SSP 1.0: SuspensionPlant + {legs} MRDamperLeg components, {duration} s at {} s, {:?})",
        a.out.display(),
        a.dt,
        a.control
    );
    Ok(())
}
