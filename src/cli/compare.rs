//! `mrsim compare`: every configuration under every control law on one disturbance, as full
//! co-simulations (the Rapier scene with one FMU per leg, like `mrsim run`), side by side in the
//! shape of table 6.2, with radar plots; the cases run in parallel over the cores.

use crate::cli::disturbance::FloorArgs;
use crate::metrics_table::{self, Metric};
use anyhow::{Context, Result, ensure};
use clap::Args;
use cosim::legs::TemporaryFmu;
use cosim::plant::Engine;
use cosim::run::Legs;
use cosim::study::Control;
use cosim::{CoSim, Scenario};
use models::signals::FloorRecord;
use rayon::prelude::*;
use std::path::{Path, PathBuf};
use viewer::plot;

/// Options of `mrsim compare`.
#[derive(Debug, Args)]
#[command(
    after_help = "Example (all five configurations × Off, Skyhook, SMC, centralized Skyhook):\n  \
mrsim compare --json out/compare.json --radar out/compare.svg\n\n\
Every case sees the same floor (same kind, duration and seed). --radar PATH.svg writes one radar plot\n\
per control law, PATH-<control>.svg. The dampers are the configurations' own (the Hexapod's six\n\
are not scaled by 4/6 as in `mrsim study configurations`). JSON: {\"settings\", \"cases\": [{\"config\", \"control\",\n\
\"metrics\" (SI), \"metrics_display\" (g, in), \"events\", \"wall_time_s\"}]}."
)]
pub struct CompareArgs {
    /// Configurations (built-in names or URDF paths).
    #[arg(long, value_delimiter = ',', default_value = "pyramid,vertical,trapezoid,vee,hexapod")]
    pub configs: Vec<String>,
    /// Control laws.
    #[arg(
        long,
        value_enum,
        value_delimiter = ',',
        default_value = "off,skyhook,smc,central-skyhook"
    )]
    pub controls: Vec<Control>,
    #[command(flatten)]
    pub floor: FloorArgs,
    /// The plant coupled to the legs.
    #[arg(long, value_enum, default_value = "scene")]
    pub engine: Engine,
    /// Call the damper library in process instead of the FMU.
    #[arg(long)]
    pub in_process: bool,
    /// Damper operating temperature [°C].
    #[arg(long, default_value_t = 25.0, value_name = "DEGC", allow_negative_numbers = true)]
    pub temperature: f64,
    /// Write the results as JSON.
    #[arg(long, value_name = "PATH")]
    pub json: Option<PathBuf>,
    /// Radar plots of the metrics, one SVG per control law (PATH-<control>.svg).
    #[arg(long, value_name = "PATH.svg")]
    pub radar: Option<PathBuf>,
}

/// One finished case.
struct Row {
    config: String,
    control: Control,
    outcome: cosim::run::RunOutcome,
    wall_s: f64,
}

fn radar_path(base: &Path, control: Control) -> PathBuf {
    let stem = base.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
    let name = format!(
        "{stem}-{}.svg",
        serde_json::to_value(control)
            .ok()
            .and_then(|v| v.as_str().map(String::from))
            .unwrap_or_default()
    );
    base.with_file_name(name)
}

/// Runs every case in parallel as a full co-simulation and times each one.
fn run_cases(
    a: &CompareArgs,
    cases: &[(String, Control)],
    packaged: Option<&TemporaryFmu>,
    floor: &FloorRecord,
    steps: usize,
    dt: f64,
) -> Result<Vec<Row>> {
    cases
        .par_iter()
        .map(|(config, control)| {
            let scenario = Scenario::new(config, *control)?.with_temperature(a.temperature)?;
            let legs = match packaged {
                Some(t) => Legs::Fmu(&t.path),
                None => Legs::InProcess,
            };
            let start = std::time::Instant::now();
            let outcome = CoSim::builder(&scenario)
                .legs(legs)
                .engine(a.engine)
                .floor(floor)
                .duration(steps as f64 * dt)
                .build()
                .and_then(|sim| sim.run(&mut ()))
                .with_context(|| format!("{config} with {control:?}"))?;
            Ok(Row {
                config: config.clone(),
                control: *control,
                outcome,
                wall_s: start.elapsed().as_secs_f64(),
            })
        })
        .collect::<Result<Vec<Row>>>()
}

/// Prints the metrics and events of every configuration under `control`, and draws its radar
/// plot when asked.
fn print_control(a: &CompareArgs, control: Control, rows: &[Row]) -> Result<()> {
    let block: Vec<&Row> = rows.iter().filter(|r| r.control == control).collect();
    say!("\n  {control:?}");
    let mut head = format!("  {:<8}", "metric");
    for r in &block {
        head.push_str(&format!(" {:>10}", r.config));
    }
    say!("{head}");
    for k in Metric::ALL {
        let mut line = format!("  {:<5}{:<3}", k.name(), k.units().0);
        for r in &block {
            line.push_str(&format!(" {:>10.3}", r.outcome.metrics.shown(k)));
        }
        say!("{line}");
    }
    let mut line = format!("  {:<8}", "events");
    for r in &block {
        line.push_str(&format!(" {:>10}", r.outcome.events.len()));
    }
    say!("{line}");
    // The bands of m1–m6 sit on each configuration's own modes (models::metrics::Stiffness).
    for (k, name) in ["f m1", "f m2", "f m3", "f m4", "f m5", "f m6"].iter().enumerate() {
        let mut line = format!("  {name:<5}Hz ");
        for r in &block {
            line.push_str(&format!(" {:>10.3}", r.outcome.mode_frequencies.as_array()[k]));
        }
        say!("{line}");
    }
    if let Some(base) = &a.radar {
        let labels = metrics_table::names();
        let sets: Vec<(&str, Vec<f64>)> = block
            .iter()
            .map(|r| (r.config.as_str(), r.outcome.metrics.display().to_vec()))
            .collect();
        let path = radar_path(base, control);
        plot::radar(&path, &format!("{control:?}: metrics by configuration"), &labels, &sets)?;
        say!("  radar plot: {}", path.display());
    }
    Ok(())
}

/// Writes the settings and every case's metrics, events and wall time as JSON to `path`.
fn write_results(
    path: &Path,
    a: &CompareArgs,
    rows: &[Row],
    floor_name: &str,
    duration: f64,
    dt: f64,
) -> Result<()> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    }
    let cases: Vec<serde_json::Value> = rows
        .iter()
        .map(|r| {
            serde_json::json!({
                "config": r.config,
                "control": r.control,
                "mode_frequencies_hz": r.outcome.mode_frequencies,
                "metrics": models::metrics::table::si_json(&r.outcome.metrics),
                "metrics_display": models::metrics::table::display_json(&r.outcome.metrics),
                "events": r.outcome.events,
                "wall_time_s": r.wall_s,
            })
        })
        .collect();
    let v = serde_json::json!({
        "settings": {"disturbance": floor_name, "duration_s": duration, "step_s": dt, "seed": a.floor.seed,
                     "engine": a.engine, "in_process": a.in_process, "temperature_c": a.temperature},
        "cases": cases,
    });
    super::write_json(path, &v)
}

/// Runs `mrsim compare`.
pub fn run(a: &CompareArgs) -> Result<()> {
    ensure!(!a.configs.is_empty() && !a.controls.is_empty(), "nothing to compare");
    if let Some(p) = &a.radar {
        super::ensure_svg(p)?;
    }
    let (floor, _, floor_name) = a.floor.load()?;
    let dt = a.floor.dt;
    let duration = if a.floor.record.is_some() { floor.run_length_s() } else { a.floor.duration };
    let steps = (duration / dt).round() as usize;
    let packaged = if a.in_process { None } else { Some(TemporaryFmu::package()?) };
    let cases: Vec<(String, Control)> =
        a.configs.iter().flat_map(|c| a.controls.iter().map(move |k| (c.clone(), *k))).collect();
    say!(
        "compare: {} configurations × {} control laws, {floor_name} floor, {duration} s at {dt} s, engine {:?}, legs {}",
        a.configs.len(),
        a.controls.len(),
        a.engine,
        if a.in_process { "in process" } else { "FMU" }
    );
    let rows = run_cases(a, &cases, packaged.as_ref(), &floor, steps, dt)?;
    for control in &a.controls {
        print_control(a, *control, &rows)?;
    }
    if let Some(path) = &a.json {
        write_results(path, a, &rows, &floor_name, duration, dt)?;
    }
    Ok(())
}
