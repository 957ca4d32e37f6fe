//! One case of a sweep run through the library engine, and its row of the result table.

use super::design::CaseSpec;
use super::factor::{FactorName, Value};
use super::plan::Plan;
use crate::builder::CoSim;
use crate::error::{CoSimError, Result};
use crate::run::Legs;
use crate::scenario::Scenario;
use models::control::ic_box::SensingSettings;
use models::signals::{
    DisturbanceKind, FloorGrid, FloorRecord, check_scale, check_step, synthesize,
};
use std::path::Path;
use std::time::Instant;

/// The type of a column of the result table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ColumnType {
    /// Unsigned integer.
    U64,
    /// Number.
    F64,
    /// Text.
    Text,
    /// Flag.
    Bool,
}

/// One cell of the result table.
#[derive(Debug, Clone, PartialEq)]
pub enum Cell {
    /// Unsigned integer.
    U64(u64),
    /// Number (NaN where there is none, e.g. no event).
    F64(f64),
    /// Text.
    Text(String),
    /// Flag.
    Bool(bool),
}

/// The metric columns: m1–m9 [m/s²], m10 [m] (table 5.1, SI), then m̂1–m̂7 as 6.4's areas [Hz].
pub const METRIC_COLUMNS: [&str; 17] = [
    "m1_mps2",
    "m2_mps2",
    "m3_mps2",
    "m4_mps2",
    "m5_mps2",
    "m6_mps2",
    "m7_mps2",
    "m8_mps2",
    "m9_mps2",
    "m10_m",
    "m_hat1_hz",
    "m_hat2_hz",
    "m_hat3_hz",
    "m_hat4_hz",
    "m_hat5_hz",
    "m_hat6_hz",
    "m_hat7_hz",
];

/// One row of the result table: the case, every factor's value as run, the metrics, the limit
/// events and the wall time.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseRow {
    /// Case index.
    pub case_index: u64,
    /// Case seed.
    pub case_seed: u64,
    /// Every factor's value as run (canonical order); mass and CG fraction resolved.
    pub factors: Vec<Cell>,
    /// The payload inertia diagonal about the CG [kg m²] as run.
    pub inertia_kg_m2: [f64; 3],
    /// m1–m10 in SI, then m̂1–m̂7 [Hz] (NaN when failed or unknown).
    pub metrics: [f64; 17],
    /// Number of working limits crossed.
    pub event_count: u64,
    /// Time of the first crossing [s] (NaN: none).
    pub first_event_time_s: f64,
    /// Whether any working limit was crossed (5.5.3).
    pub left_working_range: bool,
    /// Why the case failed (empty: it did not).
    pub error: String,
    /// Wall time of the case [s] (the only column that differs between identical runs).
    pub wall_time_s: f64,
}

impl CaseRow {
    /// The table's columns: name and type, in order.
    pub fn columns() -> Vec<(String, ColumnType)> {
        let mut c =
            vec![("case_index".into(), ColumnType::U64), ("case_seed".into(), ColumnType::U64)];
        for f in FactorName::ALL {
            let t = match f {
                FactorName::FloorSeed => ColumnType::U64,
                _ if f.is_text() => ColumnType::Text,
                _ => ColumnType::F64,
            };
            c.push((f.key().into(), t));
        }
        for k in ["inertia_xx_kg_m2", "inertia_yy_kg_m2", "inertia_zz_kg_m2"] {
            c.push((k.into(), ColumnType::F64));
        }
        c.extend(METRIC_COLUMNS.iter().map(|m| (m.to_string(), ColumnType::F64)));
        c.push(("event_count".into(), ColumnType::U64));
        c.push(("first_event_time_s".into(), ColumnType::F64));
        c.push(("left_working_range".into(), ColumnType::Bool));
        c.push(("error".into(), ColumnType::Text));
        c.push(("wall_time_s".into(), ColumnType::F64));
        c
    }

    /// The row's cells in the order of [`CaseRow::columns`].
    pub fn cells(&self) -> Vec<Cell> {
        let mut c = vec![Cell::U64(self.case_index), Cell::U64(self.case_seed)];
        c.extend(self.factors.iter().cloned());
        c.extend(self.inertia_kg_m2.iter().map(|v| Cell::F64(*v)));
        c.extend(self.metrics.iter().map(|v| Cell::F64(*v)));
        c.push(Cell::U64(self.event_count));
        c.push(Cell::F64(self.first_event_time_s));
        c.push(Cell::Bool(self.left_working_range));
        c.push(Cell::Text(self.error.clone()));
        c.push(Cell::F64(self.wall_time_s));
        c
    }

    /// The row from cells in the order of [`CaseRow::columns`].
    pub fn from_cells(cells: &[Cell]) -> std::result::Result<Self, String> {
        let n_factors = FactorName::ALL.len();
        if cells.len() != Self::columns().len() {
            return Err(format!("{} cells, expected {}", cells.len(), Self::columns().len()));
        }
        let u = |i: usize| match &cells[i] {
            Cell::U64(v) => Ok(*v),
            other => Err(format!("column {i}: expected an integer, got {other:?}")),
        };
        let f = |i: usize| match &cells[i] {
            Cell::F64(v) => Ok(*v),
            other => Err(format!("column {i}: expected a number, got {other:?}")),
        };
        let base = 2 + n_factors;
        let metrics_at = base + 3;
        let tail = metrics_at + METRIC_COLUMNS.len();
        Ok(Self {
            case_index: u(0)?,
            case_seed: u(1)?,
            factors: cells[2..base].to_vec(),
            inertia_kg_m2: [f(base)?, f(base + 1)?, f(base + 2)?],
            metrics: std::array::from_fn(|k| f(metrics_at + k).unwrap_or(f64::NAN)),
            event_count: u(tail)?,
            first_event_time_s: f(tail + 1)?,
            left_working_range: matches!(cells[tail + 2], Cell::Bool(true)),
            error: match &cells[tail + 3] {
                Cell::Text(s) => s.clone(),
                _ => String::new(),
            },
            wall_time_s: f(tail + 4)?,
        })
    }

    /// The numeric factor `name` as run (NaN for a text factor).
    pub fn number(&self, name: FactorName) -> f64 {
        match &self.factors[name as usize] {
            Cell::F64(v) => *v,
            Cell::U64(v) => *v as f64,
            _ => f64::NAN,
        }
    }

    /// The factor `name` as text (for grouping).
    pub fn text(&self, name: FactorName) -> String {
        match &self.factors[name as usize] {
            Cell::Text(s) => s.clone(),
            Cell::F64(v) => v.to_string(),
            Cell::U64(v) => v.to_string(),
            Cell::Bool(b) => b.to_string(),
        }
    }
}

/// Reads a measured floor record at a sample period [s] (the command line's CSV reader).
pub type FloorReader<'a> =
    dyn Fn(&Path, f64) -> std::result::Result<FloorRecord, String> + Sync + 'a;

/// What a case may need from outside the plan: the leg FMU and a reader of floor records.
#[derive(Clone, Copy, Default)]
pub struct CaseResources<'a> {
    /// The leg FMU for cases whose `legs` factor is `fmu`.
    pub fmu: Option<&'a Path>,
    /// The reader for cases with a `floor_record`.
    pub floor_reader: Option<&'a FloorReader<'a>>,
}

fn text(v: &Value) -> &str {
    match v {
        Value::Text(s) => s,
        _ => unreachable!("text factors take names"),
    }
}

fn number(v: &Value) -> Option<f64> {
    match v {
        Value::Number(x) => Some(*x),
        _ => None,
    }
}

/// A case ready to run: what it simulates, its floor and steps, and the factors as run.
struct Prepared {
    scenario: Scenario,
    floor: FloorRecord,
    steps: usize,
    factors: Vec<Cell>,
    inertia: [f64; 3],
}

/// The case's scenario, floor and steps, and the factor cells as run.
fn prepare(plan: &Plan, case: &CaseSpec, resources: CaseResources<'_>) -> Result<Prepared> {
    let v = |n: FactorName| case.value(n);
    let num = |n: FactorName| number(v(n)).expect("a numeric factor");
    let config = text(v(FactorName::Config));
    let control: crate::control::Control = text(v(FactorName::Control)).parse().map_err(named)?;
    let temperature = num(FactorName::TemperatureC);
    let mut sus = base_suspension(config, temperature)?;
    let file_fraction = sus.cg_fraction();
    let mass = number(v(FactorName::MassKg)).unwrap_or(sus.payload.mass_kg);
    let fraction = number(v(FactorName::CgFraction)).unwrap_or(file_fraction);
    let varied = number(v(FactorName::MassKg)).is_some()
        || number(v(FactorName::CgFraction)).is_some()
        || plan.inertia_kg_m2.is_some();
    let inertia = if varied {
        let i = plan
            .inertia_kg_m2
            .unwrap_or_else(|| crate::configurations::payload_inertia(mass, fraction));
        sus = crate::payload::Payload::new(mass, fraction, i)?.apply(&sus);
        i
    } else {
        let i = sus.payload.inertia_kg_m2;
        [i[0][0], i[1][1], i[2][2]]
    };
    if plan.scatter_rsd.iter().any(|s| *s > 0.0) {
        sus = sus.with_damper_scatter(&plan.damper_scatter(case.index, sus.dampers.len()));
    }
    let scenario = Scenario::from_suspension(sus, control, temperature)
        .with_characterization(num(FactorName::CharacterizationC))
        .with_sensing(case_sensing(case)?);
    let dt = num(FactorName::DtS);
    let (floor, duration) = case_floor(case, resources)?;
    let steps = (duration / dt).round() as usize;
    let cells = FactorName::ALL
        .iter()
        .map(|n| match n {
            FactorName::MassKg => Cell::F64(mass),
            FactorName::CgFraction => Cell::F64(fraction),
            FactorName::DurationS => Cell::F64(duration),
            _ => planned_cell(case, *n).expect("only the payload and a record's length resolve"),
        })
        .collect();
    Ok(Prepared { scenario, floor, steps, factors: cells, inertia })
}

/// The legs' sensing of case `case`: its `sensing` factor, the IC box's data-sheet figures, and
/// the case's own noise — the low 30 bits of its seed, which the leg FMU's Integer `ic_box_seed`
/// holds with every leg's offset added.
pub fn case_sensing(case: &CaseSpec) -> Result<SensingSettings> {
    Ok(SensingSettings {
        kind: text(case.value(FactorName::Sensing)).parse().map_err(named)?,
        seed: case.seed & 0x3fff_ffff,
        ..SensingSettings::default()
    })
}

/// The case's floor, through the floor's one check ([`FloorGrid`]), and how long it runs [s]: a
/// synthesized floor its duration, a record what it lasts (as with `mrsim run --record`).
fn case_floor(case: &CaseSpec, resources: CaseResources<'_>) -> Result<(FloorRecord, f64)> {
    let v = |n: FactorName| case.value(n);
    let num = |n: FactorName| number(v(n)).expect("a numeric factor");
    let (dt, scale) = (num(FactorName::DtS), num(FactorName::FloorScale));
    let bad = |e: &dyn std::fmt::Display| CoSimError::Options(format!("case {}: {e}", case.index));
    let record = text(v(FactorName::FloorRecord));
    let floor = if record.is_empty() {
        let grid = FloorGrid::new(num(FactorName::DurationS), dt, scale).map_err(|e| bad(&e))?;
        let kind: DisturbanceKind = text(v(FactorName::FloorKind)).parse().map_err(named)?;
        let seed = match v(FactorName::FloorSeed) {
            Value::Seed(s) => *s,
            _ => case.seed,
        };
        synthesize(&kind.spectrum(), grid.duration_s(), dt, seed)
    } else {
        check_step(dt).and_then(|_| check_scale(scale)).map_err(|e| bad(&e))?;
        let read = resources.floor_reader.ok_or_else(|| {
            CoSimError::Options("the plan names a floor record but no reader was given".into())
        })?;
        read(Path::new(record), dt).map_err(CoSimError::Options)?
    };
    let floor =
        floor.checked_scaled(scale).map_err(|e| bad(&format!("floor_scale = {scale:?}: {e}")))?;
    let duration =
        if record.is_empty() { num(FactorName::DurationS) } else { floor.run_length_s() };
    Ok((floor, duration))
}

/// The cell factor `name` of `case` has in its row, where the plan alone fixes it: `None` for
/// the payload taken from the configuration and for the duration of a measured record (both
/// resolved when the case is prepared). What a journal row is verified against on resume.
pub fn planned_cell(case: &CaseSpec, name: FactorName) -> Option<Cell> {
    let record = matches!(case.value(FactorName::FloorRecord), Value::Text(r) if !r.is_empty());
    match (name, case.value(name)) {
        (_, Value::FromConfiguration) => None,
        (FactorName::DurationS, _) if record => None,
        (FactorName::FloorSeed, Value::Seed(s)) => Some(Cell::U64(*s)),
        (FactorName::FloorSeed, _) => Some(Cell::U64(case.seed)),
        (_, Value::Text(s)) => Some(Cell::Text(s.clone())),
        (_, other) => number(other).map(Cell::F64),
    }
}

/// `e` with its sources, on one line (a table cell).
fn error_chain(e: &dyn std::error::Error) -> String {
    let mut text = e.to_string();
    let mut source = e.source();
    while let Some(s) = source {
        text.push_str(": ");
        text.push_str(&s.to_string());
        source = s.source();
    }
    text.replace('\n', " ")
}

impl CaseRow {
    /// The row of a case that has not run (or failed): its factors, no metrics, no events.
    fn unrun(case: &CaseSpec, factors: Vec<Cell>, inertia_kg_m2: [f64; 3]) -> Self {
        Self {
            case_index: case.index as u64,
            case_seed: case.seed,
            factors,
            inertia_kg_m2,
            metrics: [f64::NAN; 17],
            event_count: 0,
            first_event_time_s: f64::NAN,
            left_working_range: false,
            error: String::new(),
            wall_time_s: 0.0,
        }
    }
}

thread_local! {
    /// The leg FMU this worker thread loaded, by its path: a sweep unpacks and loads it once
    /// per thread, and each case's legs take the instances the previous case's legs left, reset
    /// with fmi2Reset ([`crate::legs::DamperFmu`]; a case's row is the one `--case K` gives on
    /// fresh instances, tested).
    static WORKER_FMU: std::cell::RefCell<Option<(std::path::PathBuf, std::rc::Rc<crate::legs::DamperFmu>)>> =
        const { std::cell::RefCell::new(None) };
}

/// The leg FMU at `path`, loaded once per worker thread of a sweep's pool; outside a pool
/// (`--case K`) loaded for the one case, so that no unpacked copy outlives the process (the
/// main thread's thread-locals are not dropped at exit).
fn worker_fmu(path: &Path) -> Result<std::rc::Rc<crate::legs::DamperFmu>> {
    if rayon::current_thread_index().is_none() {
        return Ok(std::rc::Rc::new(crate::legs::DamperFmu::load(path)?));
    }
    WORKER_FMU.with(|cell| {
        let mut cell = cell.borrow_mut();
        if let Some((_, fmu)) = cell.as_ref().filter(|(p, _)| p == path) {
            return Ok(std::rc::Rc::clone(fmu));
        }
        let fmu = std::rc::Rc::new(crate::legs::DamperFmu::load(path)?);
        *cell = Some((path.to_path_buf(), std::rc::Rc::clone(&fmu)));
        Ok(fmu)
    })
}

/// The suspension of configuration `config` at `temperature` [°C] before the case's payload and
/// scatter: resolved once per distinct pair (its URDF read, its data sets resolved) and cloned for
/// the cases that share it. At most [`SUSPENSION_CACHE`] pairs are kept, so that a plan sampling
/// the temperature continuously does not grow the cache with every case.
fn base_suspension(config: &str, temperature: f64) -> Result<models::suspension::Suspension> {
    type Cache = std::collections::HashMap<(String, u64), models::suspension::Suspension>;
    static CACHE: std::sync::OnceLock<std::sync::Mutex<Cache>> = std::sync::OnceLock::new();
    let cache = CACHE.get_or_init(Default::default);
    let key = (config.to_string(), temperature.to_bits());
    let lock = || cache.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
    if let Some(sus) = lock().get(&key) {
        return Ok(sus.clone());
    }
    let sus = crate::configurations::suspension(config, temperature)?;
    let mut cache = lock();
    if cache.len() < SUSPENSION_CACHE {
        cache.insert(key, sus.clone());
    }
    Ok(sus)
}

/// How many (configuration, temperature) pairs [`base_suspension`] keeps.
const SUSPENSION_CACHE: usize = 64;

/// Drops this thread's loaded leg FMU, if any.
pub(super) fn release_worker_fmu() {
    WORKER_FMU.with(|cell| cell.borrow_mut().take());
}

/// Case `case` of `plan` as it would run, without running it: its factors as run (mass and
/// CG resolved against the configuration) and its inertia; no metrics.
pub fn prepare_row(plan: &Plan, case: &CaseSpec, resources: CaseResources<'_>) -> Result<CaseRow> {
    let p = prepare(plan, case, resources)?;
    Ok(CaseRow::unrun(case, p.factors, p.inertia))
}

/// Runs case `case` of `plan` through the library engine: the same co-simulation as `mrsim
/// run` with these options. A failed co-simulation is a row with its error, not a failed
/// sweep; a case that cannot be set up at all is an error.
pub fn run_case(plan: &Plan, case: &CaseSpec, resources: CaseResources<'_>) -> Result<CaseRow> {
    Ok(run_case_outcome(plan, case, resources)?.row)
}

/// A case's row with the co-simulation's whole outcome (its series included) when it ran.
pub struct CaseOutcome {
    /// The row, as [`run_case`] gives it.
    pub row: CaseRow,
    /// The co-simulation's outcome, unless it failed (the row then holds the error).
    pub run: Option<crate::run::RunOutcome>,
    /// The case's step [s].
    pub dt: f64,
}

/// [`run_case`], keeping the co-simulation's outcome: e.g. its top-corner response
/// (`mrsim sweep --case K --response-csv`).
pub fn run_case_outcome(
    plan: &Plan,
    case: &CaseSpec,
    resources: CaseResources<'_>,
) -> Result<CaseOutcome> {
    let start = Instant::now();
    let Prepared { scenario, floor, steps, factors, inertia } = prepare(plan, case, resources)?;
    let mut row = CaseRow::unrun(case, factors, inertia);
    let engine: crate::plant::Engine =
        text(case.value(FactorName::Engine)).parse().map_err(named)?;
    let fmu = match text(case.value(FactorName::Legs)) {
        "fmu" => Some(worker_fmu(resources.fmu.ok_or_else(|| {
            CoSimError::Options("the plan asks for FMU legs but no leg FMU was given".into())
        })?)?),
        _ => None,
    };
    let leg_units = fmu.as_deref().map_or(Legs::InProcess, Legs::Loaded);
    let dt = floor.dt;
    let outcome = CoSim::builder(&scenario)
        .legs(leg_units)
        .engine(engine)
        .floor(&floor)
        .duration(steps as f64 * dt)
        .build()?
        .run(&mut ());
    let run = match outcome {
        Ok(o) => {
            row.metrics[..10].copy_from_slice(&o.metrics.m);
            if let Some(h) = o.metrics.m_hat_area {
                row.metrics[10..].copy_from_slice(&h);
            }
            row.event_count = o.events.len() as u64;
            row.first_event_time_s = o.events.iter().map(|e| e.time_s).fold(f64::NAN, f64::min);
            row.left_working_range = !o.events.is_empty();
            Some(o)
        }
        Err(e) if is_tool_failure(&e) => return Err(e),
        Err(e) => {
            row.error = error_chain(&e);
            None
        }
    };
    row.wall_time_s = start.elapsed().as_secs_f64();
    Ok(CaseOutcome { row, run, dt })
}

/// The tool failing (an FMU that does not load, a file that cannot be read) is no result of the
/// case: it fails the sweep, and a rerun (or Dask's retry) resumes it.
fn is_tool_failure(e: &CoSimError) -> bool {
    matches!(
        e,
        CoSimError::Fmu(_)
            | CoSimError::Read { .. }
            | CoSimError::Options(_)
            | CoSimError::Observer(_)
            | CoSimError::Viewer(_)
    )
}

/// A name the plan check let through but no enum knows (a plan built by hand, not parsed).
fn named(e: models::names::UnknownName) -> CoSimError {
    CoSimError::Options(e.to_string())
}
