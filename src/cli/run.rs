//! `mrsim run`: the co-simulation of a suspension — one damper-leg FMU per leg (loaded through
//! the `fmi` crate) coupled to the plant — with the metrics of table 5.1 as table and JSON.

use crate::cli::disturbance::FloorArgs;
use crate::{config, metrics_table};
use anyhow::{Context, Result, ensure};
use clap::Args;
use cosim::legs::TemporaryFmu;
use cosim::observers::layout;
use cosim::payload::Payload;
use cosim::plant::Engine;
use cosim::run::{Legs, RunOutcome};
use cosim::study::Control;
use cosim::{CoSim, Observer};
use models::metrics::Stiffness;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Options of `mrsim run`.
#[derive(Debug, Args)]
#[command(
    after_help = "Example (the dissertation's experiment, all defaults):\n  mrsim run --json out/run.json\n\n\
Engine: the Rapier scene built from the URDF (default) or the small-angle reference plant of\n\
chapter 4 (--engine reference). Legs: our MRDamperLeg FMU packaged on the fly, any FMU with the\n\
documented variables (--damper-fmu), or the library in process (--in-process, to cross-check the\n\
FMU: the two give identical results).\n\
Recording: a Rerun .rrd with its default blueprint (3D scene with a framing camera, PSDs and the\n\
m-hat radar, time series, limit events, metrics), frames at --record-hz on the sim_time timeline;\n\
open it with `rerun out/run.rrd`.\n\
JSON: {\"scenario\", \"metrics\" (SI), \"metrics_display\" (g, in), \"metrics_hat_area_hz\" (m̂ of 6.4, areas [Hz]), \"metrics_hat_band_rms\" (= \"metrics_hat\"), \"events\",\n\
\"wall_time_s\", \"timings\", \"sim_time_s\", \"mode_frequencies_hz\", \"engine\", \"rrd\", \"trajectory\" (the recorded cabinet poses),\n\
\"central_gains\"}.\n\
Outputs are written only when the run succeeds; a failed run leaves none of them behind."
)]
pub struct RunArgs {
    /// Configuration: a built-in name or a URDF path.
    #[arg(long, default_value = "pyramid", value_name = "NAME|PATH")]
    pub config: String,
    /// Control law.
    #[arg(long, value_enum, default_value = "skyhook")]
    pub control: Control,
    #[command(flatten)]
    pub floor: FloorArgs,
    #[command(flatten)]
    pub payload: config::PayloadArgs,
    #[command(flatten)]
    pub sensing: config::SensingArgs,
    /// Damper operating temperature [°C].
    #[arg(long, default_value_t = 25.0, value_name = "DEGC", allow_negative_numbers = true)]
    pub temperature: f64,
    /// Characterization temperature of the controllers' damper model [°C] (3.5.3).
    #[arg(long, default_value_t = 50.0, value_name = "DEGC", allow_negative_numbers = true)]
    pub char_temperature: f64,
    /// A damper-leg FMU to use instead of ours.
    #[arg(long, value_name = "PATH.fmu", conflicts_with = "in_process")]
    pub damper_fmu: Option<PathBuf>,
    /// Call the damper library in process instead of the FMU (cross-check mode).
    #[arg(long)]
    pub in_process: bool,
    /// The plant coupled to the legs.
    #[arg(long, value_enum, default_value = "scene")]
    pub engine: Engine,
    /// Write the results as JSON.
    #[arg(long, value_name = "PATH")]
    pub json: Option<PathBuf>,
    /// Write the top-corner response and the floor's acceleration, one row per step (time_s,
    /// acc_{x,y,z}_mps2, rel_disp_{x,y,z}_m, floor_acc_{x,y,z}_mps2), as CSV: what
    /// `mrsim metrics --response` reads, so that a run can be re-measured or compared with
    /// another tool's.
    #[arg(long, value_name = "PATH.csv")]
    pub response_csv: Option<PathBuf>,
    /// Write the Rerun recording here.
    #[arg(long, value_name = "PATH.rrd", default_value = "out/run.rrd", conflicts_with = "no_rrd")]
    pub rrd: PathBuf,
    /// Do not write a recording.
    #[arg(long)]
    pub no_rrd: bool,
    /// Frames per simulated second in the recording (decimated from the step).
    #[arg(long, value_name = "HZ", default_value_t = 100.0)]
    pub record_hz: f64,
    /// Run an SSP archive (as `mrsim ssp` writes it) with our master instead: every FMU of the
    /// archive through the `fmi` crate, its parameter sets, its step and stop time; the
    /// connections evaluated in SSD order (plant → legs, then legs → plant), so the default
    /// archive reproduces `mrsim run`'s metrics bit for bit. No recording.
    #[arg(long, value_name = "PATH.ssp", conflicts_with_all = [
        "config", "control", "temperature", "char_temperature", "damper_fmu", "in_process",
        "engine", "scenario", "kind", "record", "duration", "seed", "dt", "scale", "mass",
        "cg_fraction", "inertia", "rrd", "record_hz", "sensing", "ic_box_rate", "ic_box_highpass",
        "ic_box_noise", "ic_box_seed",
    ])]
    pub ssp: Option<PathBuf>,
    /// A TOML scenario file setting any of these options by name (`config = "vee"`,
    /// `control = "smc"`, `kind = "launch"`, `duration = 30.0`, `mass = 272.0`, …); options given
    /// on the command line override it.
    #[arg(long, value_name = "PATH.toml")]
    pub scenario: Option<PathBuf>,
}

/// Fills the options not given on the command line (`matches`) from `--scenario`.
pub fn apply_scenario(a: &mut RunArgs, matches: &clap::ArgMatches) -> Result<()> {
    let Some(path) = a.scenario.clone() else { return Ok(()) };
    let text = std::fs::read_to_string(&path)
        .with_context(|| format!("cannot read the scenario {}", path.display()))?;
    let s = cosim::scenario_file::ScenarioFile::parse(&path.display().to_string(), &text)?;
    let given = |id: &str| matches.value_source(id) == Some(clap::parser::ValueSource::CommandLine);
    use clap::ValueEnum;
    macro_rules! take {
        ($field:ident, $id:literal, $target:expr) => {
            if let Some(v) = s.$field.clone() {
                if !given($id) {
                    $target = v;
                }
            }
        };
    }
    take!(config, "config", a.config);
    if let Some(c) = s.control.as_ref().filter(|_| !given("control")) {
        a.control = Control::from_str(c, true)
            .map_err(|e| anyhow::anyhow!("scenario {}: control: {e}", path.display()))?;
    }
    if let Some(k) = s.kind.as_ref().or(s.disturbance.as_ref()).filter(|_| !given("kind")) {
        a.floor.kind = crate::cli::disturbance::Kind::from_str(k, true)
            .map_err(|e| anyhow::anyhow!("scenario {}: kind: {e}", path.display()))?;
    }
    // An option given on the command line also overrides the file's conflicting ones.
    if s.record.is_some() && !given("record") && !given("kind") {
        a.floor.record = s.record.clone();
    }
    if let Some(u) = s.record_units.as_ref().filter(|_| !given("record_units")) {
        a.floor.record_units = Some(
            crate::floor::RecordUnits::from_str(u, true)
                .map_err(|e| anyhow::anyhow!("scenario {}: record_units: {e}", path.display()))?,
        );
    }
    take!(record_highpass, "record_highpass", a.floor.record_highpass);
    take!(duration, "duration", a.floor.duration);
    take!(dt, "dt", a.floor.dt);
    take!(seed, "seed", a.floor.seed);
    take!(scale, "scale", a.floor.scale);
    take!(temperature, "temperature", a.temperature);
    take!(char_temperature, "char_temperature", a.char_temperature);
    if let Some(k) = s.sensing.as_ref().filter(|_| !given("sensing")) {
        a.sensing.sensing =
            k.parse().map_err(|e| anyhow::anyhow!("scenario {}: sensing: {e}", path.display()))?;
    }
    take!(ic_box_rate, "ic_box_rate", a.sensing.ic_box_rate);
    take!(ic_box_highpass, "ic_box_highpass", a.sensing.ic_box_highpass);
    take!(ic_box_noise, "ic_box_noise", a.sensing.ic_box_noise);
    take!(ic_box_seed, "ic_box_seed", a.sensing.ic_box_seed);
    if !given("damper_fmu") {
        take!(in_process, "in_process", a.in_process);
    }
    if s.mass.is_some() && !given("mass") {
        a.payload.mass = s.mass;
    }
    if s.cg_fraction.is_some() && !given("cg_fraction") {
        a.payload.cg_fraction = s.cg_fraction;
    }
    if let Some(i) = s.inertia.filter(|_| !given("inertia")) {
        a.payload.inertia = Some(i.to_vec());
    }
    if s.damper_fmu.is_some() && !given("damper_fmu") && !given("in_process") {
        a.damper_fmu = s.damper_fmu.clone();
    }
    if s.json.is_some() && !given("json") {
        a.json = s.json.clone();
    }
    if let Some(e) = s.engine.as_ref().filter(|_| !given("engine")) {
        a.engine = Engine::from_str(e, true)
            .map_err(|e| anyhow::anyhow!("scenario {}: engine: {e}", path.display()))?;
    }
    take!(rrd, "rrd", a.rrd);
    if !given("rrd") {
        take!(no_rrd, "no_rrd", a.no_rrd);
    }
    take!(record_hz, "record_hz", a.record_hz);
    ensure!(
        !(a.in_process && a.damper_fmu.is_some()),
        "scenario {}: in_process and damper_fmu exclude each other",
        path.display()
    );
    Ok(())
}

/// One recorded cabinet pose of the JSON `trajectory` (fields in the key order serde_json
/// writes maps in, so the file reads as before).
#[derive(serde::Serialize)]
struct Pose {
    position_m: [f64; 3],
    quaternion_xyzw: [f64; 4],
    time_s: f64,
}

/// What `mrsim run` watches a co-simulation with: the progress bar, the recording (the
/// library's [`cosim::observers::Recording`]) and the JSON trajectory.
struct RunObserver<'a> {
    bar: &'a indicatif::ProgressBar,
    recording: Option<cosim::observers::Recording<'a>>,
    trajectory: Option<&'a mut Vec<Pose>>,
    every: usize,
}

impl Observer for RunObserver<'_> {
    fn frame_every(&self) -> usize {
        self.every
    }

    fn progress(&mut self, step: usize, _steps: usize) {
        if step.is_multiple_of(1000) {
            self.bar.set_position(step as u64);
        }
    }

    fn frame(&mut self, f: &viewer::Frame) -> cosim::Result<()> {
        if let Some(t) = self.trajectory.as_mut() {
            t.push(Pose {
                position_m: f.cabinet_translation_m,
                quaternion_xyzw: f.cabinet_quaternion_xyzw,
                time_s: f.time_s,
            });
        }
        match self.recording.as_mut() {
            Some(r) => r.frame(f),
            None => Ok(()),
        }
    }

    fn event(&mut self, e: &models::suspension::limits::Event) -> cosim::Result<()> {
        match self.recording.as_mut() {
            Some(r) => r.event(e),
            None => Ok(()),
        }
    }
}

/// What the printed summary and the JSON say about a finished run besides its outcome.
struct RunFacts<'a> {
    floor_name: &'a str,
    duration: f64,
    dt: f64,
    legs_label: &'a str,
    wall: f64,
}

/// Removes stale outputs of an earlier run, so that they cannot survive a failed one looking
/// complete.
fn remove_stale_outputs(a: &RunArgs) -> Result<()> {
    for p in a.json.iter().chain(&a.response_csv).chain((!a.no_rrd).then_some(&a.rrd)) {
        if p.exists() {
            std::fs::remove_file(p).with_context(|| format!("cannot replace {}", p.display()))?;
        }
    }
    Ok(())
}

/// Packages our damper-leg FMU unless the legs run in process or another FMU is given.
fn package_fmu(a: &RunArgs) -> Result<Option<TemporaryFmu>> {
    Ok(if a.in_process || a.damper_fmu.is_some() { None } else { Some(TemporaryFmu::package()?) })
}

/// The legs of the run: in process, the given FMU or the packaged one.
fn choose_legs<'a>(a: &'a RunArgs, packaged: Option<&'a TemporaryFmu>) -> Legs<'a> {
    match (packaged, &a.damper_fmu) {
        _ if a.in_process => Legs::InProcess,
        (_, Some(p)) => Legs::Fmu(p),
        (Some(t), None) => Legs::Fmu(&t.path),
        (None, None) => unreachable!("packaged above"),
    }
}

/// The progress bar: shown on a terminal for runs of more than 2000 steps, hidden otherwise.
fn progress_bar(steps: usize) -> indicatif::ProgressBar {
    if std::io::stderr().is_terminal() && steps > 2000 {
        indicatif::ProgressBar::new(steps as u64)
    } else {
        indicatif::ProgressBar::hidden()
    }
}

/// Runs the co-simulation watched by the progress bar, the recording and the trajectory; on a
/// failure the recording is abandoned.
fn run_watched(
    sim: &CoSim<'_>,
    bar: &indicatif::ProgressBar,
    recorder: &mut Option<viewer::RunRecorder>,
    trajectory: Option<&mut Vec<Pose>>,
    every: usize,
    label: &str,
) -> Result<RunOutcome> {
    let recording = recorder.as_mut().map(|r| cosim::observers::Recording::new(r, every));
    let mut observer = RunObserver { bar, recording, trajectory, every };
    let outcome = sim.run(&mut observer).with_context(|| format!("co-simulation of {label}"));
    match outcome {
        Ok(o) => Ok(o),
        Err(e) => {
            if let Some(r) = recorder.take() {
                r.abandon();
            }
            Err(e)
        }
    }
}

/// Prints the run, its wall and loop times, the metrics of table 5.1 and the events.
fn print_summary(a: &RunArgs, facts: &RunFacts, outcome: &RunOutcome) {
    let RunFacts { floor_name, duration, dt, legs_label, wall } = *facts;
    say!(
        "co-simulation: {} with {:?} control, {floor_name} floor, {duration} s at {dt} s steps, legs {legs_label}, {} sensing",
        a.config,
        a.control,
        a.sensing.sensing
    );
    say!("  wall time {wall:.2} s ({:.0}× real time)", duration / wall);
    let tm = &outcome.timings;
    let share = |x: f64| 100.0 * x / tm.total_s.max(1e-12);
    say!(
        "  loop time: plant {:.0} %, legs {:.0} %, sensors and metrics {:.0} %, recording {:.0} %",
        share(tm.plant_step_s),
        share(tm.legs_s),
        share(tm.sensors_s),
        share(tm.recording_s)
    );
    metrics_table::print_centres(&outcome.mode_frequencies, Stiffness::WithPreload.describe());
    metrics_table::print(&outcome.metrics);
    for e in &outcome.events {
        say!("  event at {:.3} s: {} ({})", e.time_s, e.kind, e.element);
    }
}

/// Writes the JSON results to `PATH.partial` beside `path` and returns that partial file.
fn write_partial_json(
    path: &Path,
    a: &RunArgs,
    facts: &RunFacts,
    payload: Option<Payload>,
    trajectory: &[Pose],
    outcome: &RunOutcome,
) -> Result<PathBuf> {
    let RunFacts { floor_name, duration, dt, legs_label, wall } = *facts;
    let rrd = (!a.no_rrd).then(|| a.rrd.clone());
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    }
    let mut partial = path.to_path_buf().into_os_string();
    partial.push(".partial");
    let partial = PathBuf::from(partial);
    let v = serde_json::json!({
    "scenario": {
        "config": a.config, "control": a.control, "disturbance": floor_name, "duration_s": duration, "step_s": dt,
        "seed": a.floor.seed, "floor_scale": a.floor.scale, "temperature_c": a.temperature, "characterization_c": a.char_temperature,
        "sensing": a.sensing.settings(),
        "payload": payload.map(|p| (p.mass_kg, p.cg_fraction, p.inertia_kg_m2)), "legs": legs_label, "engine": a.engine, "record_hz": a.record_hz,
    },
    "engine": a.engine,
    "rrd": rrd,
    "trajectory": trajectory,
    "mode_frequencies_hz": outcome.mode_frequencies,
    "events": outcome.events,
    "central_gains": outcome.central_gains.as_ref().map(cosim::study::central_gains_json),
    "wall_time_s": wall,
    "timings": outcome.timings,
    "sim_time_s": duration,
    });
    let v = metrics_table::with_metrics(v, &outcome.metrics);
    super::write_json(&partial, &v)?;
    Ok(partial)
}

/// Finishes the recording and moves the JSON into place; a failed recording deletes the
/// partial JSON.
fn finish_outputs(
    recorder: Option<viewer::RunRecorder>,
    outcome: &RunOutcome,
    dt: f64,
    json_partial: Option<(PathBuf, &Path)>,
) -> Result<()> {
    if let Some(mut r) = recorder {
        let frames = r.frames();
        let spectra = outcome.record.spectra(dt, &outcome.mode_frequencies);
        // A rigid mount passes each band's floor motion whole (6.4).
        let rigid_hz = models::metrics::rigid_m_hat_area(&Default::default());
        let logged = r.log_spectra(&spectra).and_then(|()| match outcome.metrics.m_hat_area {
            Some(areas) => r.log_radar(&areas, &rigid_hz),
            None => Ok(()),
        });
        let finished = match logged {
            Ok(()) => r.finish(&metrics_table::markdown(&outcome.metrics, &outcome.events)),
            Err(e) => {
                r.abandon();
                Err(e)
            }
        };
        match finished {
            Ok(path) => say!(
                "  recording: {} ({frames} frames; open with `rerun {}`)",
                path.display(),
                path.display()
            ),
            Err(e) => {
                if let Some((partial, _)) = &json_partial {
                    let _ = std::fs::remove_file(partial);
                }
                return Err(e.into());
            }
        }
    }
    if let Some((partial, path)) = json_partial {
        std::fs::rename(&partial, path)
            .with_context(|| format!("cannot write {}", path.display()))?;
    }
    Ok(())
}

/// Runs `mrsim run`.
pub fn run(a: &RunArgs) -> Result<()> {
    if let Some(ssp) = &a.ssp {
        return run_ssp(a, ssp);
    }
    // Stale outputs of an earlier run must not survive a failed one looking complete: remove
    // them before anything can fail.
    remove_stale_outputs(a)?;
    ensure!(
        a.record_hz.is_finite() && a.record_hz > 0.0,
        "--record-hz must be a positive number of frames per second, got {}",
        a.record_hz
    );
    let base = config::suspension(&a.config, a.temperature)?;
    let payload = a.payload.variant(&base)?;
    let mut scenario = cosim::Scenario::from_suspension(base, a.control, a.temperature)
        .with_characterization(a.char_temperature)
        .with_sensing(a.sensing.settings());
    if let Some(p) = &payload {
        scenario = scenario.with_payload(p);
    }
    let label = format!("{} {:?}", a.config, a.control);
    let (floor, _, floor_name) = a.floor.load()?;
    let dt = a.floor.dt;
    let duration = if a.floor.record.is_some() { floor.run_length_s() } else { a.floor.duration };
    let steps = (duration / dt).round() as usize;
    let packaged = package_fmu(a)?;
    let legs = choose_legs(a, packaged.as_ref());
    let legs_label = match &legs {
        Legs::InProcess => "in process".to_string(),
        Legs::Fmu(p) => format!("FMU {}", p.display()),
        Legs::Loaded(_) => "FMU".to_string(),
    };
    let bar = progress_bar(steps);
    let mut recorder = if a.no_rrd {
        None
    } else {
        Some(viewer::RunRecorder::create(&a.rrd, &layout(&scenario.suspension)?)?)
    };
    let record_every = ((1.0 / a.record_hz) / dt).round().max(1.0) as usize;
    let mut trajectory = Vec::new();
    let start = Instant::now();
    let sim = CoSim::builder(&scenario)
        .legs(legs)
        .engine(a.engine)
        .floor(&floor)
        .duration(steps as f64 * dt)
        .build()?;
    let outcome = run_watched(
        &sim,
        &bar,
        &mut recorder,
        a.json.is_some().then_some(&mut trajectory),
        record_every,
        &label,
    )?;
    bar.finish_and_clear();
    let wall = start.elapsed().as_secs_f64();
    let facts = RunFacts { floor_name: &floor_name, duration, dt, legs_label: &legs_label, wall };
    print_summary(a, &facts, &outcome);
    // The JSON goes to `PATH.partial` first; both outputs are moved into place only when both
    // are complete.
    let json_partial = match &a.json {
        Some(path) => {
            let partial = write_partial_json(path, a, &facts, payload, &trajectory, &outcome)?;
            Some((partial, path.as_path()))
        }
        None => None,
    };
    finish_outputs(recorder, &outcome, dt, json_partial)?;
    if let Some(path) = &a.response_csv {
        cosim::output::write_csv(path, &outcome.record.samples(dt))?;
        say!("  response: {} (re-measure with `mrsim metrics --response`)", path.display());
    }
    Ok(())
}

/// `mrsim run --ssp`: the archive's default experiment with our master, its metrics and JSON.
fn run_ssp(a: &RunArgs, ssp: &Path) -> Result<()> {
    if let Some(json) = a.json.as_ref().filter(|p| p.exists()) {
        std::fs::remove_file(json).with_context(|| format!("cannot replace {}", json.display()))?;
    }
    let start = Instant::now();
    let outcome = cosim::ssp::run_archive(ssp)?;
    let wall = start.elapsed().as_secs_f64();
    let duration = outcome.steps as f64 * outcome.step_s;
    say!(
        "SSP {}: {} steps of {} s with our master (connections in SSD order)",
        ssp.display(),
        outcome.steps,
        outcome.step_s
    );
    say!("  wall time {wall:.2} s ({:.0}× real time)", duration / wall);
    metrics_table::print_centres(&outcome.mode_frequencies, Stiffness::WithPreload.describe());
    metrics_table::print(&outcome.metrics);
    if let Some(path) = &a.json {
        let v = serde_json::json!({
            "ssp": ssp,
            "master": "mrsim: connections in SSD order, then every component steps",
            "steps": outcome.steps,
            "step_s": outcome.step_s,
            "sim_time_s": duration,
            "wall_time_s": wall,
            "mode_frequencies_hz": outcome.mode_frequencies,
        });
        super::write_json(path, &metrics_table::with_metrics(v, &outcome.metrics))?;
    }
    Ok(())
}
