//! An SSP 1.0 system as `mrsim ssp` writes it ([`SspExperiment::write`]) — any FMUs, their
//! parameter sets and connections — stepped by our master through the `fmi` crate, as any
//! importer would.
//!
//! The master evaluates the connections in the order the SSD lists them, each reading its source
//! output at that moment, and then steps every component over the communication step. With the
//! plant → legs connections first and the legs → plant ones after (as `mrsim ssp` writes them),
//! this is the Gauss–Seidel coupling of [`crate::run`]: each leg sees the plant at t, and the
//! plant steps with the force the leg gives for those inputs (direct feedthrough), so the run
//! reproduces `mrsim run` bit for bit. libcosim and FMPy instead step every component with the
//! inputs of the previous communication point (Jacobi), one step of delay on every connection.

mod write;

pub use write::{SspBinaries, SspExperiment, SspFloor, SspWritten};

use crate::error::{CoSimError, Result};
use crate::legs::coupling::{Coupling, Imported, VarType};
use crate::legs::fmu::fmu_error;
use crate::legs::fmu_log::call_error;
use crate::record::CornerRecord;
use nalgebra::Vector3;
use std::collections::HashMap;
use std::io::Read;
use std::path::Path;

/// A parameter value of an SSV.
#[derive(Debug, Clone, PartialEq)]
pub enum ParameterValue {
    /// `ssv:Real`.
    Real(f64),
    /// `ssv:Integer`.
    Integer(i32),
    /// `ssv:Boolean`.
    Boolean(bool),
    /// `ssv:String`.
    Text(String),
}

/// One `ssd:Component`: its name, FMU and parameter values.
#[derive(Debug, Clone)]
pub struct Component {
    /// Instance name.
    pub name: String,
    /// The FMU's path inside the archive.
    pub source: String,
    /// The parameter values its bindings give, in file order.
    pub parameters: Vec<(String, ParameterValue)>,
    /// Its connectors of kind `input`: each must be fed by a connection.
    pub inputs: Vec<String>,
}

/// One `ssd:Connection`: (element, connector) → (element, connector).
#[derive(Debug, Clone, PartialEq)]
pub struct Connection {
    /// Source component and output.
    pub from: (String, String),
    /// Target component and input.
    pub to: (String, String),
}

/// What `SystemStructure.ssd` and its parameter sets describe.
#[derive(Debug, Clone)]
pub struct SystemStructure {
    /// The system's name.
    pub name: String,
    /// The components, in SSD order.
    pub components: Vec<Component>,
    /// The connections, in SSD order.
    pub connections: Vec<Connection>,
    /// The default experiment's stop time [s].
    pub stop_time_s: f64,
    /// The communication step: the OSP `FixedStepAlgorithm` annotation [s].
    pub step_s: f64,
}

/// An SSP archive: its system structure, and its files for the FMUs.
pub struct SspArchive {
    /// The system.
    pub system: SystemStructure,
    /// The archive, held open from [`SspArchive::open`] on: the FMUs come from the file the SSD
    /// was read from, even if another is moved into its place meanwhile.
    files: zip::ZipArchive<std::fs::File>,
}

fn ssp_error(path: &Path, message: impl std::fmt::Display) -> CoSimError {
    CoSimError::Options(format!("{}: {message}", path.display()))
}

/// The attribute `name` of `node`, or an error naming the element.
fn attribute<'a>(
    node: roxmltree::Node<'a, '_>,
    name: &str,
) -> std::result::Result<&'a str, String> {
    node.attribute(name)
        .ok_or_else(|| format!("<{}> has no `{name}` attribute", node.tag_name().name()))
}

/// The parameters of one `ssv:ParameterSet` document.
fn parameter_set(text: &str) -> std::result::Result<Vec<(String, ParameterValue)>, String> {
    let doc = roxmltree::Document::parse(text).map_err(|e| e.to_string())?;
    let mut out = Vec::new();
    for p in doc.descendants().filter(|n| n.has_tag_name("Parameter")) {
        let name = attribute(p, "name")?.to_string();
        let value = p.children().find(|c| c.is_element()).ok_or("a parameter without a value")?;
        let text = attribute(value, "value")?;
        let bad = |e: &dyn std::fmt::Display| format!("parameter `{name}` = `{text}`: {e}");
        let v = match value.tag_name().name() {
            "Real" => ParameterValue::Real(text.parse().map_err(|e| bad(&e))?),
            "Integer" => ParameterValue::Integer(text.parse().map_err(|e| bad(&e))?),
            "Boolean" => ParameterValue::Boolean(text.parse().map_err(|e| bad(&e))?),
            "String" => ParameterValue::Text(text.to_string()),
            other => return Err(format!("parameter `{name}` has the unsupported type {other}")),
        };
        out.push((name, v));
    }
    Ok(out)
}

impl SspArchive {
    /// Reads the archive at `path`: the SSD, each component's parameter sets, the experiment.
    pub fn open(path: &Path) -> Result<Self> {
        let file = std::fs::File::open(path).map_err(|e| ssp_error(path, e))?;
        let mut files = zip::ZipArchive::new(file).map_err(|e| ssp_error(path, e))?;
        let ssd = read_text(&mut files, "SystemStructure.ssd").map_err(|e| ssp_error(path, e))?;
        let system = parse(&ssd, &mut files).map_err(|e| ssp_error(path, e))?;
        Ok(Self { system, files })
    }
}

impl SystemStructure {
    /// The component named `name`.
    pub fn component(&self, name: &str) -> Option<&Component> {
        self.components.iter().find(|c| c.name == name)
    }
}

/// The system of the SSD text `ssd`, its parameter sets read from `files`.
fn parse(
    ssd: &str,
    files: &mut zip::ZipArchive<std::fs::File>,
) -> std::result::Result<SystemStructure, String> {
    let doc = roxmltree::Document::parse(ssd).map_err(|e| format!("SystemStructure.ssd: {e}"))?;
    let system = doc
        .descendants()
        .find(|n| n.has_tag_name("System"))
        .ok_or("SystemStructure.ssd has no <ssd:System>")?;
    let experiment = doc.descendants().find(|n| n.has_tag_name("DefaultExperiment"));
    let step = doc.descendants().find(|n| n.has_tag_name("FixedStepAlgorithm"));
    let number = |n: Option<roxmltree::Node>, a: &str| -> std::result::Result<f64, String> {
        let node = n.ok_or(format!("SystemStructure.ssd gives no `{a}`"))?;
        let text = attribute(node, a)?;
        match text.parse::<f64>() {
            Ok(x) if x.is_finite() => Ok(x),
            _ => Err(format!("`{a}` = `{text}` is not a finite number")),
        }
    };
    let step_s = number(step, "baseStepSize")?;
    // What `mrsim ssp` writes (its --dt): a coarser step leaves the legs' control and the
    // plant's dynamics unresolved (a 0.5 s step printed m8 = 8.9 million g).
    if !(step_s > 0.0 && step_s <= MAX_STEP_S) {
        return Err(format!("baseStepSize = {step_s:?} s must lie in (0, {MAX_STEP_S}] s"));
    }
    Ok(SystemStructure {
        name: attribute(system, "name")?.into(),
        components: components(system, files)?,
        connections: connections(system)?,
        stop_time_s: number(experiment, "stopTime")?,
        step_s,
    })
}

/// The largest communication step an archive may give [s], the bound `mrsim ssp --dt` has (the
/// floor's, [`models::signals::MAX_STEP_S`]).
pub use models::signals::MAX_STEP_S;

/// The system's components with the parameters of their bindings.
fn components(
    system: roxmltree::Node,
    files: &mut zip::ZipArchive<std::fs::File>,
) -> std::result::Result<Vec<Component>, String> {
    let mut components = Vec::new();
    for c in system.descendants().filter(|n| n.has_tag_name("Component")) {
        let mut parameters = Vec::new();
        for b in c.descendants().filter(|n| n.has_tag_name("ParameterBinding")) {
            let source = attribute(b, "source")?;
            let text = read_text(files, source)?;
            parameters.extend(parameter_set(&text).map_err(|e| format!("{source}: {e}"))?);
        }
        let inputs = c
            .descendants()
            .filter(|n| n.has_tag_name("Connector") && n.attribute("kind") == Some("input"))
            .map(|n| attribute(n, "name").map(str::to_string))
            .collect::<std::result::Result<_, _>>()?;
        components.push(Component {
            name: attribute(c, "name")?.into(),
            source: attribute(c, "source")?.into(),
            parameters,
            inputs,
        });
    }
    Ok(components)
}

/// The system's connections, in document order.
fn connections(system: roxmltree::Node) -> std::result::Result<Vec<Connection>, String> {
    system
        .descendants()
        .filter(|n| n.has_tag_name("Connection"))
        .map(|c| {
            let end = |e: &str, k: &str| -> std::result::Result<_, String> {
                Ok((attribute(c, e)?.to_string(), attribute(c, k)?.to_string()))
            };
            Ok(Connection {
                from: end("startElement", "startConnector")?,
                to: end("endElement", "endConnector")?,
            })
        })
        .collect()
}

/// The largest SSD or parameter set read [bytes]: ours are a few kilobytes; an entry that
/// inflates past this is refused before it fills the memory.
pub const MAX_TEXT_BYTES: u64 = 16 << 20;
/// The largest FMU read from an archive [bytes] (ours are about 2 and 6 MB).
pub const MAX_FMU_BYTES: u64 = 512 << 20;

/// The entry `name` of the archive, read whole up to `limit` bytes.
fn read_entry(
    files: &mut zip::ZipArchive<std::fs::File>,
    name: &str,
    limit: u64,
) -> std::result::Result<Vec<u8>, String> {
    let entry = files.by_name(name).map_err(|e| format!("the archive has no {name}: {e}"))?;
    let mut bytes = Vec::new();
    entry.take(limit + 1).read_to_end(&mut bytes).map_err(|e| format!("{name}: {e}"))?;
    if bytes.len() as u64 > limit {
        return Err(format!("{name} inflates to more than {limit} bytes"));
    }
    Ok(bytes)
}

/// The text file `name` of the archive.
fn read_text(
    files: &mut zip::ZipArchive<std::fs::File>,
    name: &str,
) -> std::result::Result<String, String> {
    String::from_utf8(read_entry(files, name, MAX_TEXT_BYTES)?)
        .map_err(|_| format!("{name} is not UTF-8 text"))
}

/// One component instantiated (of FMI 2.0 or FMI 3.0).
struct Unit {
    name: String,
    inst: Box<dyn Coupling>,
    vars: HashMap<String, (u32, VarType)>,
    /// The value references of its inputs and of its outputs.
    inputs: std::collections::HashSet<u32>,
    outputs: std::collections::HashSet<u32>,
}

/// A connection resolved to (unit, value reference) at both ends.
#[derive(Debug, Clone, Copy)]
struct Link {
    from: (usize, u32),
    to: (usize, u32),
}

/// A run of consecutive connections from one component to another, exchanged by one get of
/// all their sources and one set of all their targets.
#[derive(Debug, Clone)]
struct LinkGroup {
    from: usize,
    to: usize,
    from_vrs: Vec<u32>,
    to_vrs: Vec<u32>,
}

/// The connections in SSD order, consecutive ones between the same two components grouped.
/// Gauss–Seidel in SSD order is kept: within a group every value is read from a component that
/// none of the group's sets touches (a connection from a component to itself stays alone), so
/// reading them together reads what reading them one by one would.
fn grouped(links: &[Link]) -> Vec<LinkGroup> {
    let mut groups: Vec<LinkGroup> = Vec::new();
    for l in links {
        match groups.last_mut() {
            Some(g) if g.from == l.from.0 && g.to == l.to.0 && l.from.0 != l.to.0 => {
                g.from_vrs.push(l.from.1);
                g.to_vrs.push(l.to.1);
            }
            _ => groups.push(LinkGroup {
                from: l.from.0,
                to: l.to.0,
                from_vrs: vec![l.from.1],
                to_vrs: vec![l.to.1],
            }),
        }
    }
    groups
}

/// An SSP system instantiated and initialized, ready to step.
pub struct SspRun {
    units: Vec<Unit>,
    links: Vec<LinkGroup>,
    /// The values in flight along one group, reused from step to step.
    buffer: Vec<f64>,
    step_s: f64,
    time: f64,
    /// The imported FMUs, by archive path; kept while their instances live.
    _imports: HashMap<String, Imported>,
}

impl Unit {
    fn var(&self, name: &str) -> Result<(u32, VarType)> {
        self.vars
            .get(name)
            .copied()
            .ok_or_else(|| fmu_error(format!("component `{}` has no variable `{name}`", self.name)))
    }

    /// Sets one parameter value, by the variable's own type.
    fn set(&mut self, name: &str, value: &ParameterValue) -> Result<()> {
        let (vr, ty) = self.var(name)?;
        let who = format!("{}.{name} = {value:?}", self.name);
        let failed = |e: String| call_error(&self.name, format!("setting {who}: {e}"));
        match (ty, value) {
            (VarType::Real, ParameterValue::Real(v)) => self.inst.set_reals(&[vr], &[*v]),
            (VarType::Integer, ParameterValue::Integer(v)) => self.inst.set_integer(vr, *v),
            (VarType::Boolean, ParameterValue::Boolean(v)) => self.inst.set_boolean(vr, *v),
            (VarType::Text, ParameterValue::Text(v)) => match std::ffi::CString::new(v.as_str()) {
                Ok(c) => self.inst.set_text(vr, c),
                Err(e) => Err(e.to_string()),
            },
            _ => return Err(fmu_error(format!("{who}: the value's type is not the variable's"))),
        }
        .map_err(failed)
    }
}

impl SspArchive {
    /// Every distinct FMU the components use, by archive path. Each is read from the archive in
    /// turn and unpacked and parsed ([`Imported::new`]) on a thread of its own, as many at once
    /// as the machine has cores (and as many in memory): unpacking the plant FMU's 6 MB library
    /// is most of an archive's loading, and the legs' FMU is unpacked beside it. An error is the
    /// first source's in SSD order, and comes before any component is instantiated.
    fn imports(&mut self) -> Result<HashMap<String, Imported>> {
        let mut sources: Vec<String> = Vec::new();
        for c in &self.system.components {
            if !sources.contains(&c.source) {
                sources.push(c.source.clone());
            }
        }
        let width = std::thread::available_parallelism().map_or(1, |n| n.get());
        let mut imports = HashMap::new();
        for batch in sources.chunks(width) {
            let bytes = batch
                .iter()
                .map(|s| read_entry(&mut self.files, s, MAX_FMU_BYTES).map_err(fmu_error))
                .collect::<Result<Vec<_>>>()?;
            for (source, import) in batch.iter().zip(import_all(batch, bytes)) {
                imports.insert(source.clone(), import?);
            }
        }
        Ok(imports)
    }

    /// Instantiates every component, sets its parameters and initializes it, and resolves the
    /// connections.
    pub fn instantiate(&mut self) -> Result<SspRun> {
        let imports = self.imports()?;
        let mut units = Vec::new();
        for c in self.system.components.clone() {
            let import = &imports[&c.source];
            let (vars, inputs, outputs) = import.variables();
            let named = |e: String| call_error(&c.name, format!("{}: {e}", c.name));
            let inst = import.instantiate(&c.name).map_err(named)?;
            let mut unit = Unit { name: c.name.clone(), inst, vars, inputs, outputs };
            for (name, value) in &c.parameters {
                unit.set(name, value)?;
            }
            unit.inst.initialize().map_err(named)?;
            units.push(unit);
        }
        let links = grouped(&self.links(&units)?);
        let buffer = vec![0.0; links.iter().map(|g| g.from_vrs.len()).max().unwrap_or(0)];
        Ok(SspRun {
            units,
            links,
            buffer,
            step_s: self.system.step_s,
            time: 0.0,
            _imports: imports,
        })
    }

    /// The connections as (unit, value reference) pairs; only Real connectors are coupled.
    fn links(&self, units: &[Unit]) -> Result<Vec<Link>> {
        let end = |(element, connector): &(String, String)| -> Result<(usize, u32)> {
            let i = units.iter().position(|u| &u.name == element).ok_or_else(|| {
                fmu_error(format!("a connection names the unknown component `{element}`"))
            })?;
            match units[i].var(connector)? {
                (vr, VarType::Real) => Ok((i, vr)),
                _ => Err(fmu_error(format!(
                    "{element}.{connector}: only Real connections are coupled"
                ))),
            }
        };
        // A connection runs from an output to an input, and no input is fed twice (either
        // once ran silently with a wrong coupling).
        let mut fed = std::collections::HashSet::new();
        let named = |(e, c): &(String, String)| format!("{e}.{c}");
        let mut links = Vec::with_capacity(self.system.connections.len());
        for c in &self.system.connections {
            let (from, to) = (end(&c.from)?, end(&c.to)?);
            let wrong = |at: &str, point: &(String, String), kind: &str| {
                let (a, b, p) = (named(&c.from), named(&c.to), named(point));
                fmu_error(format!("the connection {a} -> {b} {at} `{p}`, which is not an {kind}"))
            };
            if !units[from.0].outputs.contains(&from.1) {
                return Err(wrong("starts at", &c.from, "output"));
            }
            if !units[to.0].inputs.contains(&to.1) {
                return Err(wrong("ends at", &c.to, "input"));
            }
            if !fed.insert(to) {
                return Err(fmu_error(format!(
                    "the input {} is fed by two connections",
                    named(&c.to)
                )));
            }
            links.push(Link { from, to });
        }
        // Every input the SSD declares is fed (an unfed one ran on its start value silently).
        for c in &self.system.components {
            for input in &c.inputs {
                let point = (c.name.clone(), input.clone());
                if !fed.contains(&end(&point)?) {
                    return Err(fmu_error(format!(
                        "the input {} is declared in the SSD but no connection feeds it",
                        named(&point)
                    )));
                }
            }
        }
        Ok(links)
    }
}

/// Value references of Real outputs of one component, read together.
pub struct Probe {
    unit: usize,
    vrs: Vec<u32>,
}

impl SspRun {
    /// Time reached [s].
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The Real variables `names` of the component that has the first of them.
    pub fn probe(&self, names: &[&str]) -> Result<Probe> {
        let first = names.first().copied().unwrap_or_default();
        let unit = self.units.iter().position(|u| u.vars.contains_key(first)).ok_or_else(|| {
            fmu_error(format!("no component of the system has the variable `{first}`"))
        })?;
        let vrs =
            names.iter().map(|n| self.units[unit].var(n).map(|v| v.0)).collect::<Result<_>>()?;
        Ok(Probe { unit, vrs })
    }

    /// Reads `probe`'s values into `out`.
    pub fn read(&mut self, probe: &Probe, out: &mut [f64]) -> Result<()> {
        let u = &mut self.units[probe.unit];
        u.inst
            .get_reals(&probe.vrs, out)
            .map_err(|e| call_error(&u.name, format!("{}: {e}", u.name)))
    }

    /// One communication step: every connection in SSD order, each reading its source now (a
    /// group of them between the same two components in one get and one set); then every
    /// component steps.
    pub fn step(&mut self) -> Result<()> {
        for g in &self.links {
            let v = &mut self.buffer[..g.from_vrs.len()];
            let src = &mut self.units[g.from];
            src.inst
                .get_reals(&g.from_vrs, v)
                .map_err(|e| call_error(&src.name, format!("{}: {e}", src.name)))?;
            let dst = &mut self.units[g.to];
            dst.inst
                .set_reals(&g.to_vrs, v)
                .map_err(|e| call_error(&dst.name, format!("{}: {e}", dst.name)))?;
        }
        let (t, h) = (self.time, self.step_s);
        for u in &mut self.units {
            u.inst.step(t, h).map_err(|e| call_error(&u.name, format!("{}: {e}", u.name)))?;
        }
        self.time = t + h;
        Ok(())
    }
}

/// The top-corner and floor outputs the SuspensionPlant FMU gives for table 5.1.
const CORNER: [&str; 9] = [
    "top_corner_acc_x_mps2",
    "top_corner_acc_y_mps2",
    "top_corner_acc_z_mps2",
    "top_corner_rel_disp_x_m",
    "top_corner_rel_disp_y_m",
    "top_corner_rel_disp_z_m",
    "floor_acc_x_mps2",
    "floor_acc_y_mps2",
    "floor_acc_z_mps2",
];

/// Steps `run` for `steps` steps and records the top corner after each, as [`crate::run`]
/// records it for the metrics of table 5.1.
pub fn record_corner(run: &mut SspRun, steps: usize) -> Result<CornerRecord> {
    let probe = run.probe(&CORNER)?;
    let mut record = CornerRecord::new(steps);
    let mut v = [0.0; 9];
    for k in 0..steps {
        run.step()?;
        run.read(&probe, &mut v)?;
        let a = Vector3::new(v[0], v[1], v[2]);
        if !a.iter().all(|x| x.is_finite()) {
            return Err(CoSimError::Diverged { what: "the SSP system".into(), time_s: run.time() });
        }
        // The plant gives the displacement relative to the floor already.
        record.record(k, &a, &Vector3::new(v[3], v[4], v[5]), &[0.0; 3], &[v[6], v[7], v[8]]);
    }
    Ok(record)
}

/// The outcome of running an SSP archive's default experiment.
pub struct SspOutcome {
    /// Metrics of table 5.1 at the top corner.
    pub metrics: models::metrics::Metrics,
    /// Band centres: the modes of the configuration the plant runs.
    pub mode_frequencies: models::metrics::ModeFrequencies,
    /// Communication steps taken.
    pub steps: usize,
    /// The communication step [s].
    pub step_s: f64,
}

/// The value of the plant component's parameter `name`, if the parameter sets give one.
fn plant_parameter<'a>(plant: &'a Component, name: &str) -> Option<&'a ParameterValue> {
    plant.parameters.iter().rev().find(|(n, _)| n == name).map(|(_, v)| v)
}

/// The configuration the component `plant` runs, from its parameter set (`config` and
/// `temperature_c` required; `mass_kg`, `cg_fraction` where set), whose modes centre table
/// 5.1's bands.
fn plant_suspension(plant: &Component) -> Result<crate::Scenario> {
    let missing =
        |name: &str| CoSimError::Options(format!("the plant's parameter set gives no `{name}`"));
    let real = |name: &str| match plant_parameter(plant, name) {
        Some(ParameterValue::Real(v)) => Some(*v),
        _ => None,
    };
    let Some(ParameterValue::Text(config)) = plant_parameter(plant, "config") else {
        return Err(missing("config"));
    };
    let temperature_c = real("temperature_c").ok_or_else(|| missing("temperature_c"))?;
    crate::scenario::plant_scenario(config, temperature_c, real("mass_kg"), real("cg_fraction"))
}

/// The steps of the archive's experiment, checked before anything runs: its stop time at its
/// step within the floor's one bound ([`models::signals::FloorGrid`]: at least 1 s, a step in
/// (0, 0.05] s, at most `MAX_SAMPLES` steps, which bounds the recorded series), a whole number
/// of steps (no silent rounding), and no later than the plant's synthesized floor lasts
/// (`duration_s`; a record's length is the plant's to check).
fn experiment_steps(
    system: &SystemStructure,
    plant: &Component,
) -> std::result::Result<usize, String> {
    let (step_s, stop) = (system.step_s, system.stop_time_s);
    models::signals::FloorGrid::new(stop, step_s, 1.0)
        .map_err(|e| format!("stop time {stop} s at {step_s} s steps: {e}"))?;
    let steps = (stop / step_s).round();
    if (steps * step_s - stop).abs() > 1e-9 * stop.max(1.0) {
        return Err(format!("stop time {stop} s is not a whole number of {step_s} s steps"));
    }
    let record = matches!(plant_parameter(plant, "floor_record"), Some(ParameterValue::Text(r)) if !r.is_empty());
    if let (false, Some(ParameterValue::Real(duration))) =
        (record, plant_parameter(plant, "duration_s"))
        && stop > duration * (1.0 + 1e-12)
    {
        return Err(format!(
            "stop time {stop} s is past the plant's floor, which lasts duration_s = {duration} s"
        ));
    }
    Ok(steps as usize)
}

/// The FMUs `bytes`, named by `sources`, each imported by its FMI version on a thread of its own.
/// Every thread is joined before a result is looked at, so that no failure leaves another
/// thread running (whose panic the scope would otherwise raise).
fn import_all(sources: &[String], bytes: Vec<Vec<u8>>) -> Vec<Result<Imported>> {
    std::thread::scope(|scope| {
        let threads: Vec<_> = sources
            .iter()
            .zip(bytes)
            .map(|(source, bytes)| {
                let import = move || {
                    Imported::new(bytes)
                        .map_err(|e| fmu_error(format!("cannot load the FMU {source}: {e}")))
                };
                (source, std::thread::Builder::new().spawn_scoped(scope, import))
            })
            .collect();
        threads
            .into_iter()
            .map(|(source, thread)| {
                let failed = |why: String| fmu_error(format!("loading the FMU {source}: {why}"));
                match thread {
                    Ok(thread) => thread.join().map_err(|_| failed("it panicked".into()))?,
                    Err(e) => Err(failed(format!("no thread for it: {e}"))),
                }
            })
            .collect()
    })
}

/// Runs the default experiment of the archive at `path` (its stop time at its step) with our
/// master; the metrics of table 5.1 come from the top-corner outputs, their bands centred on the
/// modes of the configuration the component named `plant` runs.
pub fn run_archive(path: &Path) -> Result<SspOutcome> {
    let mut archive = SspArchive::open(path)?;
    let system = &archive.system;
    let plant = system.component("plant").ok_or_else(|| {
        ssp_error(path, "the system has no component named `plant` (the SuspensionPlant FMU)")
    })?;
    let suspension = plant_suspension(plant)?.suspension;
    let steps = experiment_steps(system, plant).map_err(|e| ssp_error(path, e))?;
    let step_s = system.step_s;
    // The modes that centre the bands are found on a thread of their own while the FMUs load.
    let (freqs, run) = std::thread::scope(|scope| {
        let modes = std::thread::Builder::new()
            .spawn_scoped(scope, || crate::record::band_centres(&suspension));
        let run = archive.instantiate();
        let failed = |why: String| CoSimError::Options(format!("finding the plant's modes: {why}"));
        let modes = modes.map_err(|e| failed(format!("no thread: {e}")));
        (modes.and_then(|m| m.join().map_err(|_| failed("panicked".into()))), run)
    });
    let freqs = freqs??;
    let mut run = run?;
    let record = record_corner(&mut run, steps)?;
    Ok(SspOutcome {
        metrics: record.metrics(step_s, &freqs),
        mode_frequencies: freqs,
        steps,
        step_s,
    })
}

#[cfg(test)]
mod tests {
    use super::{Link, grouped};

    /// Consecutive connections between the same two components form one group, in SSD order;
    /// a change of either component starts a new one, and a connection of a component to itself
    /// stays alone (its set could change what the next read of it gives).
    #[test]
    fn consecutive_connections_between_two_components_are_grouped_in_order() {
        let link = |a: usize, va: u32, b: usize, vb: u32| Link { from: (a, va), to: (b, vb) };
        let links = [
            link(0, 1, 1, 10),
            link(0, 2, 1, 11),
            link(0, 3, 2, 10),
            link(1, 50, 0, 100),
            link(2, 50, 0, 101),
            link(2, 60, 2, 5),
            link(2, 61, 2, 6),
            link(0, 4, 1, 12),
        ];
        let g: Vec<(usize, usize, Vec<u32>, Vec<u32>)> =
            grouped(&links).into_iter().map(|g| (g.from, g.to, g.from_vrs, g.to_vrs)).collect();
        assert_eq!(
            g,
            [
                (0, 1, vec![1, 2], vec![10, 11]),
                (0, 2, vec![3], vec![10]),
                (1, 0, vec![50], vec![100]),
                (2, 0, vec![50], vec![101]),
                (2, 2, vec![60], vec![5]),
                (2, 2, vec![61], vec![6]),
                (0, 1, vec![4], vec![12]),
            ]
        );
    }
}
