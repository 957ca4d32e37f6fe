//! `mrsim sweep`: a robustness sweep over a plan's factors, one co-simulation per case through
//! the library engine (`cosim::sweep`), parallel over the cores, resumable, shardable; the
//! result table as Parquet, its summary as JSON and box plots.

use anyhow::{Context, Result, ensure};
use clap::{Args, Subcommand};
use cosim::legs::TemporaryFmu;
use cosim::scenario_file::ScenarioFile;
use cosim::sweep::{
    CaseResources, CaseRow, CaseSpec, FactorName, FloorRecords, Journal, Plan, TableOrigin, Value,
    merge_parts, previous_rows, row_json, write_parquet,
};
use std::collections::BTreeSet;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::Instant;

/// Options of `mrsim sweep`.
#[derive(Debug, Args)]
#[command(
    args_conflicts_with_subcommands = true,
    subcommand_negates_reqs = true,
    after_help = "Example (a 16-case plan, then one case again alone):\n  mrsim sweep docs/sweeps/qualification.toml --out out/sweep\n  mrsim sweep docs/sweeps/qualification.toml --case 7\n\n\
Plan (TOML): design = \"factorial\" | \"latin-hypercube\" | \"random\", samples = N (sampled designs), seed = S;\n\
[factors] config, control, engine, legs, mass_kg, cg_fraction, temperature_c, characterization_c,\n\
floor_kind, floor_record (a measured floor CSV), floor_seed, floor_scale, duration_s, dt_s, sensing (ideal | ic-box), each a value, a list, a range { min, max, levels }\n\
or (sampled designs) { distribution = \"normal\", mean, sd, min, max }; inertia_kg_m2 = [Ixx, Iyy, Izz];\n\
[scatter] f0, k_d, c_po, m_f, f_y, lambda1, lambda2: relative standard deviation from damper to damper.\n\
Outputs in --out: cases.parquet (one row per case: case_index, case_seed, every factor, the inertia,\n\
m1_mps2 … m9_mps2, m10_m, m_hat1_hz … m_hat7_hz, event_count, first_event_time_s, left_working_range,\n\
error, wall_time_s), summary.json, boxplots.svg; with --shard I/N, part-I-of-N.parquet instead.\n\
A killed sweep run again with the same plan and --out skips the cases it finished."
)]
pub struct SweepArgs {
    #[command(subcommand)]
    command: Option<SweepCommand>,
    /// The plan file.
    #[arg(value_name = "PLAN.toml", required = true)]
    plan: Option<PathBuf>,
    /// Directory of the result table, its summary and box plots.
    #[arg(long, value_name = "DIR", default_value = "out/sweep")]
    out: PathBuf,
    /// Threads running cases in parallel (0: one per core).
    #[arg(long, value_name = "N", default_value_t = 0)]
    threads: usize,
    /// Run only the I-th of N interleaved slices of the cases (cases I-1, I-1+N, …) into its
    /// own part file; `mrsim sweep merge` joins the parts.
    #[arg(long, value_name = "I/N", value_parser = parse_shard, conflicts_with = "case")]
    shard: Option<(usize, usize)>,
    /// Run case K alone (from 0) and print its row; nothing in --out is touched.
    #[arg(long, value_name = "K")]
    case: Option<usize>,
    /// With --case: also write the row as JSON.
    #[arg(long, value_name = "PATH", requires = "case")]
    json: Option<PathBuf>,
    /// With --case: also write the case as a `mrsim run --scenario` file (plans without damper
    /// scatter, which a run scenario cannot express).
    #[arg(long, value_name = "PATH.toml", requires = "case")]
    scenario_out: Option<PathBuf>,
    /// With --case: also write the case's top-corner response and floor acceleration as CSV
    /// (the columns `mrsim metrics --response` reads, as `mrsim run --response-csv`).
    #[arg(long, value_name = "PATH.csv", requires = "case")]
    response_csv: Option<PathBuf>,
    /// Check the plan and print its cases' count; run nothing.
    #[arg(long, conflicts_with_all = ["case", "shard"])]
    check: bool,
    /// A damper-leg FMU for the plan's `legs = "fmu"` cases (default: ours, packaged on the fly).
    #[arg(long, value_name = "PATH.fmu")]
    damper_fmu: Option<PathBuf>,
}

#[derive(Debug, Subcommand)]
enum SweepCommand {
    /// Join the part files of a sharded sweep into one table, checking that every case of the
    /// plan is there exactly once; writes cases.parquet, summary.json and boxplots.svg.
    Merge(MergeArgs),
}

/// Options of `mrsim sweep merge`.
#[derive(Debug, Args)]
struct MergeArgs {
    /// The part files (`part-I-of-N.parquet`).
    #[arg(value_name = "PART.parquet", required = true)]
    parts: Vec<PathBuf>,
    /// Directory of the merged table, its summary and box plots.
    #[arg(long, value_name = "DIR", default_value = "out/sweep")]
    out: PathBuf,
}

fn parse_shard(s: &str) -> Result<(usize, usize), String> {
    let (i, n) = s.split_once('/').ok_or("expected I/N, e.g. 2/4")?;
    let (i, n): (usize, usize) = (
        i.trim().parse().map_err(|_| format!("`{i}` is not a shard number"))?,
        n.trim().parse().map_err(|_| format!("`{n}` is not a shard count"))?,
    );
    if n == 0 || i == 0 || i > n {
        return Err(format!("shard {i}/{n}: I must lie between 1 and N"));
    }
    Ok((i, n))
}

/// Runs `mrsim sweep`.
pub fn run(a: &SweepArgs) -> Result<()> {
    if let Some(SweepCommand::Merge(m)) = &a.command {
        return merge(m);
    }
    let plan_path = a.plan.as_ref().expect("clap requires the plan");
    let plan = Plan::load(plan_path)?;
    ensure!(plan.case_count() > 0, "{}: the plan has no cases", plan_path.display());
    if a.check {
        FloorRecords::check_plan(&plan)?;
        return print_check(plan_path, &plan, plan.case_count());
    }
    if let Some(k) = a.case {
        let n = plan.case_count();
        let case = plan.case(k).with_context(|| {
            format!("the plan has {n} cases (0 … {}); there is no case {k}", n - 1)
        })?;
        return run_alone(a, plan_path, &plan, &case);
    }
    let cases = plan.cases();
    let records = FloorRecords::load(&cases)?;
    let packaged = needs_fmu(&cases, a)?;
    let fmu = a.damper_fmu.as_deref().or(packaged.as_ref().map(|t| t.path.as_path()));
    let reader = |path: &Path, dt: f64| records.get(path, dt);
    let legs = CaseResources { fmu, floor_reader: Some(&reader) };
    std::fs::create_dir_all(&a.out)
        .with_context(|| format!("cannot create {}", a.out.display()))?;
    let (stem, shard_label) = match a.shard {
        Some((i, n)) => (format!("part-{i}-of-{n}"), format!("{i}/{n}")),
        None => ("cases".to_string(), "all".to_string()),
    };
    let origin =
        TableOrigin { plan: plan.fingerprint.clone(), plan_cases: cases.len(), shard: shard_label };
    let table_path = a.out.join(format!("{stem}.parquet"));
    let journal_path = a.out.join(format!("{stem}.journal.csv"));
    let mine: Vec<CaseSpec> = match a.shard {
        Some((i, n)) => cases.into_iter().filter(|c| c.index % n == i - 1).collect(),
        None => cases,
    };
    let previous = previous_rows(&table_path, &journal_path, &origin, &mine)?;
    if !previous.refused.is_empty() {
        let shown = previous.refused.iter().take(5).cloned().collect::<Vec<_>>().join("; ");
        say!(
            "sweep: {} journal row(s) failed verification and run again ({shown})",
            previous.refused.len()
        );
    }
    let mut done = previous.rows;
    let wanted: BTreeSet<u64> = mine.iter().map(|c| c.index as u64).collect();
    done.retain(|r| wanted.contains(&r.case_index));
    let finished: BTreeSet<u64> = done.iter().map(|r| r.case_index).collect();
    let todo: Vec<CaseSpec> =
        mine.into_iter().filter(|c| !finished.contains(&(c.index as u64))).collect();
    if !finished.is_empty() {
        say!("sweep: resuming, {} of {} cases already done", finished.len(), wanted.len());
    }
    let start = Instant::now();
    let fresh = run_journaled(&plan, &todo, legs, a.threads, &journal_path, &origin)?;
    done.extend(fresh);
    done.sort_by_key(|r| r.case_index);
    write_parquet(&table_path, &done, &origin)?;
    std::fs::remove_file(&journal_path)
        .with_context(|| format!("cannot remove {}", journal_path.display()))?;
    let wall = start.elapsed().as_secs_f64();
    say!(
        "sweep: {} cases ({} run now in {wall:.1} s) → {}",
        done.len(),
        todo.len(),
        table_path.display()
    );
    if a.shard.is_none() {
        write_summary(&a.out, &done, &origin)?;
    }
    Ok(())
}

/// `--case K`: the case alone (its record read, our FMU packaged if it needs one), with the
/// scenario file when asked.
fn run_alone(a: &SweepArgs, plan_path: &Path, plan: &Plan, case: &CaseSpec) -> Result<()> {
    let records = FloorRecords::load(std::slice::from_ref(case))?;
    let packaged = needs_fmu(std::slice::from_ref(case), a)?;
    let fmu = a.damper_fmu.as_deref().or(packaged.as_ref().map(|t| t.path.as_path()));
    let reader = |path: &Path, dt: f64| records.get(path, dt);
    let legs = CaseResources { fmu, floor_reader: Some(&reader) };
    if let Some(path) = &a.scenario_out {
        let src = ScenarioSource { plan_path, plan, damper_fmu: a.damper_fmu.as_deref() };
        write_run_scenario(&src, case, path, legs)?;
    }
    let outputs = CaseOutputs { json: a.json.as_deref(), response: a.response_csv.as_deref() };
    run_one(plan, case, legs, outputs)
}

/// `--check`: the plan's cases and what varies.
fn print_check(plan_path: &Path, plan: &Plan, cases: usize) -> Result<()> {
    let varied: Vec<&str> =
        plan.factors.iter().filter(|f| f.varies()).map(|f| f.name.key()).collect();
    say!(
        "{}: {cases} cases ({} design), varying {}",
        plan_path.display(),
        serde_json::to_value(plan.design)?.as_str().unwrap_or("?"),
        if varied.is_empty() { "nothing".to_string() } else { varied.join(", ") }
    );
    Ok(())
}

/// Packages our leg FMU when a case asks for FMU legs and no other FMU is given.
fn needs_fmu(cases: &[CaseSpec], a: &SweepArgs) -> Result<Option<TemporaryFmu>> {
    let wants = cases.iter().any(|c| *c.value(FactorName::Legs) == Value::Text("fmu".into()));
    Ok(if wants && a.damper_fmu.is_none() { Some(TemporaryFmu::package()?) } else { None })
}

/// Runs `todo` in parallel, appending each finished row to the journal at `path`, under a
/// progress bar with ETA.
fn run_journaled(
    plan: &Plan,
    todo: &[CaseSpec],
    legs: CaseResources<'_>,
    threads: usize,
    path: &Path,
    origin: &TableOrigin,
) -> Result<Vec<CaseRow>> {
    let journal = Mutex::new(Journal::open(path, origin)?);
    let rows = Mutex::new(Vec::with_capacity(todo.len()));
    let bar = if std::io::stderr().is_terminal() {
        indicatif::ProgressBar::new(todo.len() as u64).with_style(
            indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} cases, ETA {eta}")
                .expect("a valid template"),
        )
    } else {
        indicatif::ProgressBar::hidden()
    };
    let failure: Mutex<Option<cosim::CoSimError>> = Mutex::new(None);
    let finished = |row: CaseRow| -> cosim::Result<()> {
        let mut j = journal.lock().expect("no thread panics holding the journal");
        if let Err(e) = j.append(&row) {
            *failure.lock().expect("not poisoned") = Some(e);
            return Err(cosim::CoSimError::Options("the journal could not be written".into()));
        }
        rows.lock().expect("not poisoned").push(row);
        bar.inc(1);
        Ok(())
    };
    let outcome = cosim::sweep::run_cases(plan, todo, legs, threads, &finished);
    bar.finish_and_clear();
    if let Some(e) = failure.into_inner().expect("not poisoned") {
        return Err(e.into());
    }
    outcome.context("sweep")?;
    Ok(rows.into_inner().expect("not poisoned"))
}

/// What `--scenario-out` writes a case from.
struct ScenarioSource<'a> {
    plan_path: &'a Path,
    plan: &'a Plan,
    damper_fmu: Option<&'a Path>,
}

/// `--scenario-out`: case `k` as the `mrsim run` scenario file with the same options (the
/// payload keys only where the case overrides the configuration's payload, so that the run
/// resolves the same payload to the bit).
fn write_run_scenario(
    src: &ScenarioSource<'_>,
    case: &CaseSpec,
    path: &Path,
    resources: CaseResources<'_>,
) -> Result<()> {
    let (plan, k) = (src.plan, case.index);
    ensure!(
        plan.scatter_rsd.iter().all(|s| *s == 0.0),
        "--scenario-out: the plan scatters the dampers, which a `mrsim run` scenario cannot express; re-run the case with --case {k}"
    );
    let row = cosim::sweep::prepare_row(plan, case, resources)?;
    let text = |n: FactorName| row.text(n);
    let num = |n: FactorName| match &row.factors[n as usize] {
        cosim::sweep::Cell::F64(v) => Some(*v),
        _ => None,
    };
    let fmu_legs = text(FactorName::Legs) == "fmu";
    let mut file = ScenarioFile {
        config: Some(text(FactorName::Config)),
        control: Some(text(FactorName::Control)),
        engine: Some(text(FactorName::Engine)),
        in_process: Some(!fmu_legs),
        scale: num(FactorName::FloorScale),
        dt: num(FactorName::DtS),
        temperature: num(FactorName::TemperatureC),
        char_temperature: num(FactorName::CharacterizationC),
        damper_fmu: src.damper_fmu.filter(|_| fmu_legs).map(Path::to_path_buf),
        sensing: Some(text(FactorName::Sensing)),
        ..ScenarioFile::default()
    };
    let sensing = cosim::sweep::case_sensing(case)?;
    if sensing.kind == models::control::ic_box::SensingKind::IcBox {
        file.ic_box_seed = Some(sensing.seed);
    }
    match text(FactorName::FloorRecord).as_str() {
        "" => {
            file.kind = Some(text(FactorName::FloorKind));
            file.seed = Some(text(FactorName::FloorSeed).parse().context("the case's floor seed")?);
            file.duration = num(FactorName::DurationS);
        }
        record => file.record = Some(record.into()),
    }
    // The payload keys only where the case overrides the configuration's payload, so that the
    // run resolves the same payload to the bit.
    let overrides = |n: FactorName| *case.value(n) != Value::FromConfiguration;
    if overrides(FactorName::MassKg)
        || overrides(FactorName::CgFraction)
        || plan.inertia_kg_m2.is_some()
    {
        file.mass = num(FactorName::MassKg);
        file.cg_fraction = num(FactorName::CgFraction);
        file.inertia = Some(row.inertia_kg_m2);
    }
    let header = [format!(
        "Case {k} of the sweep plan {} (fingerprint {}): `mrsim run --scenario {}`.",
        src.plan_path.display(),
        plan.fingerprint,
        path.display()
    )];
    std::fs::write(path, file.to_toml(&header)?)
        .with_context(|| format!("cannot write {}", path.display()))
}

/// The files `--case K` writes besides printing its row.
struct CaseOutputs<'a> {
    json: Option<&'a Path>,
    response: Option<&'a Path>,
}

/// `--case K`: the case alone, printed (and written as JSON, its response as CSV).
fn run_one(
    plan: &Plan,
    case: &CaseSpec,
    legs: CaseResources<'_>,
    outputs: CaseOutputs,
) -> Result<()> {
    let outcome = cosim::sweep::run_case_outcome(plan, case, legs)?;
    let value = row_json(&outcome.row);
    say!("{}", serde_json::to_string_pretty(&value)?);
    if let Some(run) = &outcome.run {
        let rule = models::metrics::Stiffness::WithPreload.describe();
        crate::metrics_table::print_centres(&run.mode_frequencies, rule);
    }
    if let Some(p) = outputs.json {
        super::write_json(p, &value)?;
    }
    if let Some(p) = outputs.response {
        let run = outcome.run.with_context(|| {
            format!(
                "case {} failed ({}): it has no response to write",
                case.index, outcome.row.error
            )
        })?;
        cosim::output::write_csv(p, &run.record.samples(outcome.dt))?;
    }
    Ok(())
}

/// `mrsim sweep merge`: joins part files, refusing parts of different plans, duplicates and
/// gaps.
fn merge(m: &MergeArgs) -> Result<()> {
    let (rows, origin) = merge_parts(&m.parts)?;
    std::fs::create_dir_all(&m.out)
        .with_context(|| format!("cannot create {}", m.out.display()))?;
    let path = m.out.join("cases.parquet");
    write_parquet(&path, &rows, &origin)?;
    say!("sweep merge: {} parts, {} cases → {}", m.parts.len(), rows.len(), path.display());
    write_summary(&m.out, &rows, &origin)
}

/// Writes summary.json and boxplots.svg and prints the summary.
fn write_summary(out: &Path, rows: &[CaseRow], origin: &TableOrigin) -> Result<()> {
    let groups = cosim::sweep::summarize(rows);
    say!(
        "{:<16} {:<12} {:>6} {:>7} {:>24} {:>24} {:>9}",
        "control",
        "config",
        "cases",
        "failed",
        "m8 [g] p5/median/p95",
        "m10 [in] p5/median/p95",
        "P(limit)"
    );
    for g in &groups {
        let fmt = |s: Option<cosim::sweep::Percentiles>, unit: f64| match s {
            Some(s) => format!("{:.3}/{:.3}/{:.3}", s.p5 / unit, s.median / unit, s.p95 / unit),
            None => "-".into(),
        };
        say!(
            "{:<16} {:<12} {:>6} {:>7} {:>24} {:>24} {:>9.2}",
            g.control,
            g.config,
            g.cases,
            g.failed,
            fmt(g.m8_mps2, models::units::G),
            fmt(g.m10_m, models::units::INCH_M),
            g.probability_left_working_range
        );
    }
    let failed: usize = groups.iter().map(|g| g.failed).sum();
    if let Some(r) = rows.iter().find(|r| !r.error.is_empty()) {
        say!("  {failed} cases failed; the first, case {}: {}", r.case_index, r.error);
    }
    let non_finite: usize = groups.iter().map(|g| g.non_finite).sum();
    if non_finite > 0 {
        say!(
            "  {non_finite} cases have a non-finite m8 or m10: left out of the percentiles and plots"
        );
    }
    let wall: f64 = rows.iter().map(|r| r.wall_time_s).sum();
    let summary = serde_json::json!({
        "plan_fingerprint": origin.plan,
        "cases": rows.len(),
        "failed_cases": failed,
        "case_wall_time_s": wall,
        "band_centres": format!(
            "m1-m6 bands on each case's own modes: {} (models::metrics::Stiffness); `--case K` prints them",
            models::metrics::Stiffness::WithPreload.describe()
        ),
        "groups": groups,
    });
    super::write_json(&out.join("summary.json"), &summary)?;
    boxplots(&out.join("boxplots.svg"), rows, &groups)?;
    say!(
        "  summary: {}, box plots: {}",
        out.join("summary.json").display(),
        out.join("boxplots.svg").display()
    );
    Ok(())
}

/// Box plots of m8 [g] above and m10 [in] below, one box per control law and configuration.
fn boxplots(path: &Path, rows: &[CaseRow], groups: &[cosim::sweep::GroupSummary]) -> Result<()> {
    let labels: Vec<String> =
        groups.iter().map(|g| format!("{} {}", g.control, g.config)).collect();
    let panel = |caption, column, unit| viewer::plot::BoxPanel {
        caption,
        sets: groups.iter().map(|g| g.finite_values(rows, column, unit)).collect(),
    };
    let panels = [
        panel("m8, overall RMS [g]", 7, models::units::G),
        panel("m10, peak relative displacement [in]", 9, models::units::INCH_M),
    ];
    Ok(viewer::plot::boxplots(path, &labels, &panels)?)
}
