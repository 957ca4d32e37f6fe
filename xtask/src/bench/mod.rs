//! `xtask bench`: speed measured side by side in one run — the FMU step from Rust (through the
//! `fmi` crate) and from fmpy's Python master, the in-process leg, the seat sweep against a SciPy
//! `solve_ivp` implementation of the same model and its scaling from 1 to 2 threads, and the
//! reference model's real-time factor. Figures, not assertions: the machine is shared and noisy,
//! so ratios measured in the same run are what to compare.

use models::seat::{Occupant, SeatStudy};
mod rollback;
mod scaling;
mod ssp;
mod sweep;

use anyhow::{Context, Result, ensure};
use clap::Args;
use cosim::legs::{DamperFmu, InProcessLeg, LegParameters, LegUnit};
use cosim::observers::Recording;
use cosim::{CoSim, Scenario};
use models::control::{ControlMode, Skyhook};
use models::damper::DamperDataSet;
use models::leg::{DamperLeg, LegConfig, LegInputs};
use serde_json::json;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

/// Options of `xtask bench`.
#[derive(Debug, Args)]
#[command(
    after_help = "Example:\n  ./scripts/bench        (installs SciPy, fmpy, Drake and MuJoCo into .venv, then runs\n                          `mrsim bench --json out/bench.json --scaling-svg out/bench_scaling.svg`)\n\n\
The default experiment is timed as `mrsim run` makes it (Rapier scene, 4 FMUs, .rrd written),\n\
with the loop's breakdown; the fmpy-driven co-simulation, whose plant is a NumPy small-angle\n\
model, is compared with ours on the reference plant (like with like); our scene's step against\n\
Drake's MultibodyPlant on the same URDF (benches/drake_scene.py) and MuJoCo on an MJCF built from\n\
it (benches/mujoco_scene.py, its modes checked against the scene's first); and the cost per simulated\n\
second against the number of legs (4, 6 and synthetic 8, 12, 16), scene and reference plant."
)]
pub struct BenchArgs {
    /// Write every figure as JSON (keys name their unit).
    #[arg(long, value_name = "PATH")]
    pub json: Option<PathBuf>,
    /// The Python with fmpy and SciPy (default: the project virtual environment).
    #[arg(long, value_name = "PATH")]
    pub python: Option<PathBuf>,
    /// FMU steps timed from Rust.
    #[arg(long, default_value_t = 200_000)]
    pub steps: usize,
    /// Draw the cost against the number of legs as a log-log plot (SVG).
    #[arg(long, value_name = "PATH.svg")]
    pub scaling_svg: Option<PathBuf>,
}

fn leg_inputs(k: usize, h: f64) -> LegInputs {
    let t = k as f64 * h;
    LegInputs {
        stroke_m: models::leg::defaults::Q_STAR_M + 0.006 * (12.6 * t).sin(),
        stroke_velocity_mps: 0.075 * (12.6 * t).cos(),
        upper_velocity_z_mps: 0.06 * (21.4 * t).cos(),
        temperature_c: 25.0,
        ..Default::default()
    }
}

/// Nanoseconds per set-inputs / outputs / step cycle.
fn time_leg(leg: &mut dyn LegUnit, steps: usize) -> Result<f64> {
    let h = 1e-3;
    let start = Instant::now();
    for k in 0..steps {
        leg.set_inputs(&leg_inputs(k, h))?;
        std::hint::black_box(leg.outputs()?);
        leg.step(k as f64 * h, h)?;
    }
    Ok(start.elapsed().as_nanos() as f64 / steps as f64)
}

fn python_figure(python: &Path, args: &[&std::ffi::OsStr], what: &str) -> Result<f64> {
    let out = Command::new(python)
        .args(args)
        .output()
        .with_context(|| format!("{what}: cannot start {}", python.display()))?;
    ensure!(out.status.success(), "{what} failed:\n{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8_lossy(&out.stdout);
    text.lines()
        .last()
        .and_then(|l| l.trim().parse().ok())
        .with_context(|| format!("{what}: no figure in its output:\n{text}"))
}

/// The seat sweep timed: the 50th male at 0 and 100 °C, Off and Skyhook, 30 frequencies.
fn seat_study(threads: usize) -> SeatStudy {
    SeatStudy {
        occupants: vec![Occupant::Male50th],
        points: 30,
        threads: Some(threads),
        ..SeatStudy::default()
    }
}

/// The `mrsim` binary of the same build, next to this one: the figures of the user's commands
/// are timed on it.
fn mrsim_exe() -> Result<PathBuf> {
    let exe = std::env::current_exe().context("cannot locate the xtask executable")?;
    let mrsim = exe.with_file_name("mrsim");
    ensure!(
        mrsim.exists(),
        "{} is missing: build the workspace first (`cargo build --workspace`)",
        mrsim.display()
    );
    Ok(mrsim)
}

/// Runs `xtask bench`.
pub fn run(a: &BenchArgs) -> Result<()> {
    ensure!(a.steps >= 1000, "--steps must be at least 1000");
    let python = python_path(a);
    // The archive `mrsim run` packages for itself; its folder (removed on drop, also when a
    // figure fails) takes the benchmark's other scratch files.
    let packaged = cosim::legs::TemporaryFmu::package()?;
    let (dir, fmu_path) = (packaged.dir(), &packaged.path);
    // The importer stays loaded while the later benchmarks run.
    let fmu = DamperFmu::load(fmu_path)?;
    let step = time_step_cycles(&python, &fmu, fmu_path, a.steps)?;
    let seat_sweep = time_seat_sweep()?;
    let seat_scipy = time_seat_against_scipy(&python, dir)?;
    let experiment = Experiment::default_60_s()?;
    let cosim_rtf = time_reference_cosim(&experiment, fmu_path)?;
    let scene = time_scene_cosim(&experiment, fmu_path, dir)?;
    let fmpy_s_per_s = time_fmpy_cosim(&python, &experiment, fmu_path, dir)?;
    let reference_rtf = time_reference_model(&experiment)?;
    let drake_step_s = time_drake_scene(&python, &experiment)?;
    let mujoco_step_s = time_mujoco_scene(&python, &experiment)?;
    let scaling = scaling::measure(&python, dir)?;
    let sweep = sweep::measure(&python, dir)?;
    let ssp = ssp::measure(&python, dir)?;
    let rollback = rollback::measure(5_000)?;
    if let Some(path) = &a.scaling_svg {
        anyhow::ensure!(
            path.extension().is_some_and(|e| e == "svg"),
            "plots are written as SVG: {} must end in .svg",
            path.display()
        );
        scaling::plot(&scaling, path)?;
    }
    let figures = Figures {
        step,
        seat_sweep,
        seat_scipy,
        reference_rtf,
        cosim_rtf,
        fmpy_s_per_s,
        scene,
        drake_step_s,
        mujoco_step_s,
        scaling,
        sweep,
        ssp,
        rollback,
    };
    let json = figures.json();
    figures.print();
    if let Some(path) = &a.json {
        crate::write_json(path, &json)?;
    }
    Ok(())
}

/// The Python with fmpy and SciPy: `--python`, else the one of the project virtual environment
/// (`MRSIM_VENV`, default `.venv`).
fn python_path(a: &BenchArgs) -> PathBuf {
    a.python.clone().unwrap_or_else(|| {
        let venv =
            std::env::var_os("MRSIM_VENV").map_or_else(|| PathBuf::from(".venv"), PathBuf::from);
        venv.join("bin/python")
    })
}

/// Nanoseconds per leg step cycle: the FMU from Rust, the same leg in process, and the FMU from
/// fmpy.
#[derive(Debug, Clone, Copy)]
struct StepFigures {
    fmu_ns: f64,
    in_process_ns: f64,
    fmpy_ns: f64,
}

/// Times one leg step cycle through `fmu` (loaded from `fmu_path`) from Rust, in process and
/// through fmpy.
fn time_step_cycles(
    python: &Path,
    fmu: &DamperFmu,
    fmu_path: &Path,
    steps: usize,
) -> Result<StepFigures> {
    // 2: one FMU step from Rust, through the fmi crate as an importer; the same leg in process.
    let mut fmu_leg =
        fmu.instantiate("bench", &LegParameters { control_mode: Some(3), ..Default::default() })?;
    let fmu_ns = time_leg(&mut fmu_leg, steps)?;
    let config = LegConfig::with_defaults(ControlMode::Skyhook(Skyhook::default()))?;
    let mut in_process = InProcessLeg::new(DamperLeg::new(config)?);
    let in_process_ns = time_leg(&mut in_process, steps)?;
    let fmpy_steps = 20_000.to_string();
    let fmpy_ns = python_figure(
        python,
        &["benches/fmpy_dostep.py".as_ref(), fmu_path.as_os_str(), fmpy_steps.as_ref()],
        "fmpy step benchmark",
    )?;
    Ok(StepFigures { fmu_ns, in_process_ns, fmpy_ns })
}

/// The seat sweep's speed: case-frequencies per second on 1 and 2 threads, and seconds per
/// case-frequency on 1.
#[derive(Debug, Clone, Copy)]
struct SeatSweepFigures {
    rate: [f64; 2],
    per_case_frequency_s: f64,
}

/// Times the seat sweep on 1 and 2 threads.
fn time_seat_sweep() -> Result<SeatSweepFigures> {
    // 4: the seat sweep, 1 and 2 threads, against SciPy on the same model.
    let mut seat_rate = [0.0; 2];
    let mut per_case_frequency_s = 0.0;
    for (k, threads) in [1usize, 2].iter().enumerate() {
        let study = seat_study(*threads);
        let efv = cosim::configurations::dataset("efv")?;
        let start = Instant::now();
        let cases = study.cases(&efv)?;
        let secs = start.elapsed().as_secs_f64();
        let n = (cases.len() * study.points) as f64;
        seat_rate[k] = n / secs;
        if k == 0 {
            per_case_frequency_s = secs / n;
        }
    }
    Ok(SeatSweepFigures { rate: seat_rate, per_case_frequency_s })
}

/// Seconds per Skyhook seat frequency, from Rust and from SciPy's `solve_ivp`.
#[derive(Debug, Clone, Copy)]
struct SeatScipyFigures {
    rust_sky: f64,
    scipy_s: f64,
}

/// Times the Skyhook seat at 2 and 5 Hz in SciPy (on the model written to `dir`) and in Rust.
fn time_seat_against_scipy(python: &Path, dir: &Path) -> Result<SeatScipyFigures> {
    let efv = DamperDataSet::builtin("efv")?;
    let occupant = models::seat::Occupant::Male50th;
    let model = models::seat::SeatModel::for_occupant(occupant, &efv, 100.0, 50.0, true, true)?;
    let (m, plant, ctrl) = (model.mass_kg, model.plant, model.controller_model);
    let q_star = model.static_stroke();
    let rest = models::damper::LumpedDamper::new(ctrl, q_star).rest_force(0.0);
    let coeffs = json!({
        "plant": plant.coefficients, "controller": ctrl.coefficients, "mass": m, "k_a": model.k_a, "q_star": q_star,
        "tau": efv.coil_lag_s, "gain": model.skyhook_gain, "phi_max": efv.phi_max_a, "rest_force": rest,
    });
    let coeff_path = dir.join("seat.json");
    std::fs::write(&coeff_path, coeffs.to_string())?;
    let freqs = "2.0,5.0";
    let scipy_s = python_figure(
        python,
        &["benches/seat_scipy.py".as_ref(), coeff_path.as_os_str(), freqs.as_ref()],
        "SciPy seat benchmark",
    )?;
    let rust_sky: f64 = {
        let start = Instant::now();
        for f in [2.0, 5.0] {
            std::hint::black_box(model.harmonic_response(f, 400));
        }
        start.elapsed().as_secs_f64() / 2.0
    };
    Ok(SeatScipyFigures { rust_sky, scipy_s })
}

/// The default 60 s experiment (Pyramid, Skyhook, colored floor) the co-simulation benchmarks
/// run.
struct Experiment {
    case: cosim::study::Case,
    scenario: Scenario,
    sus: models::suspension::Suspension,
    settings: cosim::study::Settings,
    floor: models::signals::FloorRecord,
}

impl Experiment {
    /// The case, its suspension, the settings and the co-simulation's synthesized floor.
    fn default_60_s() -> Result<Self> {
        let case =
            cosim::study::Case::new("pyramid, Skyhook", "pyramid", cosim::study::Control::Skyhook);
        let sus = cosim::study::suspension(&case)?;
        let settings = cosim::study::Settings {
            duration_s: 60.0,
            dt: 1e-3,
            seed: 1,
            disturbance: models::signals::DisturbanceKind::Colored,
        };
        let floor = models::signals::synthesize(&settings.disturbance.spectrum(), 60.0, 1e-3, 1);
        let scenario = Scenario::new(&case.config, case.control)?;
        Ok(Self { case, scenario, sus, settings, floor })
    }

    /// The experiment's 60 s co-simulation with `legs` on `engine`.
    fn cosim<'a>(
        &'a self,
        legs: cosim::run::Legs<'a>,
        engine: cosim::plant::Engine,
    ) -> Result<CoSim<'a>> {
        let sim = CoSim::builder(&self.scenario).legs(legs).engine(engine).floor(&self.floor);
        Ok(sim.duration(60.0).build()?)
    }
}

/// Real-time factors of the experiment's co-simulation on the reference plant, through the FMUs
/// and in process.
fn time_reference_cosim(e: &Experiment, fmu_path: &Path) -> Result<[f64; 2]> {
    // 1 and 3: the default 60 s experiment as a co-simulation through the FMUs and in process,
    // and the same 4-leg co-simulation driven by fmpy with a NumPy plant.
    let mut rtf = [0.0; 2];
    for (k, legs) in
        [cosim::run::Legs::Fmu(fmu_path), cosim::run::Legs::InProcess].into_iter().enumerate()
    {
        let start = Instant::now();
        e.cosim(legs, cosim::plant::Engine::Reference)?.run(&mut ())?;
        rtf[k] = 60.0 / start.elapsed().as_secs_f64();
    }
    Ok(rtf)
}

/// The recorded scene co-simulation: real-time factors through the FMUs and in process, and the
/// FMU run's breakdown [s].
#[derive(Debug, Clone, Copy)]
struct SceneFigures {
    rtf: [f64; 2],
    timings: cosim::run::Timings,
    finish_s: f64,
    total_s: f64,
}

/// Times the experiment as `mrsim run` makes it, writing the recordings into `dir`.
fn time_scene_cosim(e: &Experiment, fmu_path: &Path, dir: &Path) -> Result<SceneFigures> {
    // 1: the default experiment as `mrsim run` makes it — the Rapier scene, recording on (the
    // .rrd written and closed inside the timed span) — through the FMUs and in process, with
    // the loop's breakdown.
    let mut scene_rtf = [0.0; 2];
    let mut breakdown = None;
    for (k, legs) in
        [cosim::run::Legs::Fmu(fmu_path), cosim::run::Legs::InProcess].into_iter().enumerate()
    {
        let rrd = dir.join(format!("bench{k}.rrd"));
        let start = Instant::now();
        let mut recorder = viewer::RunRecorder::create(&rrd, &cosim::observers::layout(&e.sus)?)?;
        let sim = e.cosim(legs, cosim::plant::Engine::Scene)?;
        let outcome = sim.run(&mut Recording::new(&mut recorder, 10))?;
        let finish = Instant::now();
        recorder.finish(&models::metrics::table::markdown(&outcome.metrics, &outcome.events))?;
        let finish_s = finish.elapsed().as_secs_f64();
        let total = start.elapsed().as_secs_f64();
        scene_rtf[k] = 60.0 / total;
        if k == 0 {
            breakdown = Some((outcome.timings, finish_s, total));
        }
    }
    let (timings, finish_s, total_s) = breakdown.context("the FMU run")?;
    Ok(SceneFigures { rtf: scene_rtf, timings, finish_s, total_s })
}

/// Seconds per simulated second of the experiment's 4-leg co-simulation driven by fmpy with a
/// NumPy plant (exported into `dir`).
fn time_fmpy_cosim(python: &Path, e: &Experiment, fmu_path: &Path, dir: &Path) -> Result<f64> {
    let mut plant_json = cosim::plant::plant_for(&e.scenario)?.export();
    plant_json["dt"] = json!(1e-3);
    plant_json["floor"] = json!({"disp": e.floor.disp, "vel": e.floor.vel, "acc": e.floor.acc});
    let plant_path = dir.join("plant.json");
    std::fs::write(&plant_path, plant_json.to_string())?;
    python_figure(
        python,
        &[
            "benches/fmpy_cosim.py".as_ref(),
            fmu_path.as_os_str(),
            plant_path.as_os_str(),
            "5".as_ref(),
        ],
        "fmpy co-simulation benchmark",
    )
}

/// Seconds per step of Drake's MultibodyPlant on the experiment's URDF (`benches/drake_scene.py`,
/// the 60 s at 1 ms of the scene), its strokes sprung with the dampers' zero-field stiffness.
fn time_drake_scene(python: &Path, e: &Experiment) -> Result<f64> {
    // Relative to the workspace root, where `scripts/bench` runs the bench (as the scripts).
    let urdf = Path::new("urdf/pyramid.urdf");
    let stiffness = e.scenario.suspension.dampers[0].k_d0.to_string();
    python_figure(
        python,
        &[
            "benches/drake_scene.py".as_ref(),
            urdf.as_os_str(),
            "60".as_ref(),
            "0.001".as_ref(),
            stiffness.as_ref(),
        ],
        "Drake scene benchmark (scripts/bench installs drake)",
    )
}

/// Seconds per step of MuJoCo on an MJCF built from the experiment's URDF
/// (`benches/mujoco_scene.py`, 60 s at 1 ms), its strokes sprung with the dampers' zero-field
/// stiffness; the script first checks its six modes against the scene's undamped ones (its model
/// has no damping) within 1 % and refuses to time a model that differs.
fn time_mujoco_scene(python: &Path, e: &Experiment) -> Result<f64> {
    // Relative to the workspace root, where `scripts/bench` runs the bench (as the scripts).
    let urdf = Path::new("urdf/pyramid.urdf");
    let stiffness = e.scenario.suspension.dampers[0].k_d0.to_string();
    let rest = cosim::plant::rest_forces(&e.sus);
    let scene = scene::Scene::new(&e.sus, &rest, scene::SceneOptions::default())?;
    let modes = scene.linearize().undamped_frequencies_hz().context("a singular mass matrix")?;
    let modes: Vec<String> = modes.iter().take(6).map(|f| f.to_string()).collect();
    let modes = modes.join(",");
    python_figure(
        python,
        &[
            "benches/mujoco_scene.py".as_ref(),
            urdf.as_os_str(),
            "60".as_ref(),
            "0.001".as_ref(),
            stiffness.as_ref(),
            modes.as_ref(),
        ],
        "MuJoCo scene benchmark (scripts/bench installs mujoco)",
    )
}

/// The reference model's real-time factor on the experiment.
fn time_reference_model(e: &Experiment) -> Result<f64> {
    // 1 (reference model only): the default 60 s experiment's real-time factor, on the floor
    // `mrsim study` synthesizes for the same settings.
    let floor = cosim::study::floor(&e.settings);
    let start = Instant::now();
    cosim::study::run_case(&e.case, &e.settings, &floor)?;
    Ok(60.0 / start.elapsed().as_secs_f64())
}

/// Every figure of one `xtask bench` run.
struct Figures {
    step: StepFigures,
    seat_sweep: SeatSweepFigures,
    seat_scipy: SeatScipyFigures,
    reference_rtf: f64,
    cosim_rtf: [f64; 2],
    fmpy_s_per_s: f64,
    scene: SceneFigures,
    /// Drake's seconds per step on the same URDF at the same step.
    drake_step_s: f64,
    /// MuJoCo's seconds per step on an MJCF of the same URDF at the same step.
    mujoco_step_s: f64,
    /// The cost against the number of legs.
    scaling: scaling::Scaling,
    /// Sweep throughput, local and on Dask.
    sweep: sweep::SweepFigures,
    /// The SSP archive in libcosim, FMPy and our master against `mrsim run`.
    ssp: ssp::SspFigures,
    rollback: rollback::RollbackFigures,
}

impl Figures {
    /// The figures as the JSON of `--json` (keys name their unit).
    fn json(&self) -> serde_json::Value {
        let StepFigures { fmu_ns, in_process_ns, fmpy_ns } = self.step;
        let SeatSweepFigures { rate: seat_rate, per_case_frequency_s } = self.seat_sweep;
        let SeatScipyFigures { rust_sky, scipy_s } = self.seat_scipy;
        let (reference_rtf, rtf, fmpy_s_per_s) =
            (self.reference_rtf, self.cosim_rtf, self.fmpy_s_per_s);
        let SceneFigures { rtf: scene_rtf, timings: tm, finish_s, total_s: scene_total_s } =
            self.scene;
        let scene_step_s = tm.plant_step_s / 60_000.0;
        json!({
            "scene_step_us": 1e6 * scene_step_s,
            "drake_scene_step_us": 1e6 * self.drake_step_s,
            "drake_scene_step_ratio": self.drake_step_s / scene_step_s,
            "mujoco_scene_step_us": 1e6 * self.mujoco_step_s,
            "mujoco_scene_step_ratio": self.mujoco_step_s / scene_step_s,
            "scaling": self.scaling,
            "fmu_step_cycle_ns": fmu_ns,
            "inprocess_step_cycle_ns": in_process_ns,
            "fmpy_step_cycle_ns": fmpy_ns,
            "fmpy_vs_rust_step_ratio": fmpy_ns / fmu_ns,
            "fmu_vs_inprocess_ratio": fmu_ns / in_process_ns,
            "seat_case_frequencies_per_s_1_thread": seat_rate[0],
            "seat_case_frequencies_per_s_2_threads": seat_rate[1],
            "seat_thread_scaling": seat_rate[1] / seat_rate[0],
            "seat_s_per_case_frequency": per_case_frequency_s,
            "seat_skyhook_s_per_frequency": rust_sky,
            "scipy_seat_skyhook_s_per_frequency": scipy_s,
            "seat_vs_scipy_ratio": scipy_s / rust_sky,
            "reference_model_realtime_factor": reference_rtf,
            "cosim_realtime_factor": rtf[0],
            "cosim_inprocess_realtime_factor": rtf[1],
            "fmpy_cosim_realtime_factor": 1.0 / fmpy_s_per_s,
            "fmpy_cosim_ratio": rtf[0] * fmpy_s_per_s,
            "scene_cosim_recording_realtime_factor": scene_rtf[0],
            "scene_cosim_recording_inprocess_realtime_factor": scene_rtf[1],
            "scene_cosim_wall_s": scene_total_s,
            "scene_cosim_breakdown_s": {
                "scene_step_s": tm.plant_step_s,
                "fmu_calls_s": tm.legs_s,
                "sensors_and_metrics_s": tm.sensors_s,
                "frame_capture_s": tm.recording_s,
                "recording_write_s": finish_s,
            },
            "cores": std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1),
            "sweep": self.sweep.json(),
            "ssp": self.ssp.json(),
            "plant_fmu_rollback": self.rollback.json(),
        })
    }

    /// Prints the figures side by side.
    fn print(&self) {
        let StepFigures { fmu_ns, in_process_ns, fmpy_ns } = self.step;
        let seat_rate = self.seat_sweep.rate;
        let SeatScipyFigures { rust_sky, scipy_s } = self.seat_scipy;
        let (reference_rtf, rtf, fmpy_s_per_s) =
            (self.reference_rtf, self.cosim_rtf, self.fmpy_s_per_s);
        let SceneFigures { rtf: scene_rtf, timings: tm, finish_s, total_s: scene_total_s } =
            self.scene;
        say!("xtask bench (ratios measured side by side in this run)");
        say!("  FMU step cycle from Rust (fmi crate)   {fmu_ns:>12.0} ns");
        say!(
            "  same leg in process                    {in_process_ns:>12.0} ns   (FMU/in-process {:.2}×)",
            fmu_ns / in_process_ns
        );
        say!(
            "  FMU step cycle from fmpy (Python)      {fmpy_ns:>12.0} ns   (fmpy/Rust {:.1}×)",
            fmpy_ns / fmu_ns
        );
        say!("  seat sweep, 1 thread                   {:>12.1} case-frequencies/s", seat_rate[0]);
        say!(
            "  seat sweep, 2 threads                  {:>12.1} case-frequencies/s   (scaling {:.2}×)",
            seat_rate[1],
            seat_rate[1] / seat_rate[0]
        );
        say!("  seat Skyhook frequency, Rust           {rust_sky:>12.4} s");
        say!(
            "  seat Skyhook frequency, SciPy          {scipy_s:>12.4} s   (SciPy/Rust {:.0}×)",
            scipy_s / rust_sky
        );
        say!("  reference model, 60 s Pyramid Skyhook  {reference_rtf:>12.0}× real time");
        say!(
            "  default run: scene + 4 FMUs + .rrd     {:>12.0}× real time   (in process {:.0}×)",
            scene_rtf[0],
            scene_rtf[1]
        );
        let pct = |x: f64| 100.0 * x / scene_total_s;
        say!(
            "    breakdown: scene step {:.0} %, FMU calls {:.0} %, sensors and metrics {:.0} %, frames {:.0} %, writing the .rrd {:.0} %",
            pct(tm.plant_step_s),
            pct(tm.legs_s),
            pct(tm.sensors_s),
            pct(tm.recording_s),
            pct(finish_s)
        );
        for r in &self.scaling.rows {
            say!(
                "  {:>2} legs ({:<11}) cost per simulated s   scene {:.4} s, reference {:.4} s",
                r.legs,
                r.config,
                r.scene_s_per_s,
                r.reference_s_per_s
            );
        }
        say!(
            "    cost ∝ legs^k: scene k = {:.2}, reference k = {:.2}",
            self.scaling.scene_exponent,
            self.scaling.reference_exponent
        );
        let scene_step_us = 1e6 * tm.plant_step_s / 60_000.0;
        say!(
            "  scene step against Drake (same URDF)   {scene_step_us:>12.1} µs   (Drake {:.1} µs, {:.1}× ours)",
            1e6 * self.drake_step_s,
            1e6 * self.drake_step_s / scene_step_us
        );
        say!(
            "  scene step against MuJoCo (MJCF of the URDF) {:>6.1} µs   (MuJoCo {:.1} µs, {:.1}× ours)",
            scene_step_us,
            1e6 * self.mujoco_step_s,
            1e6 * self.mujoco_step_s / scene_step_us
        );
        self.sweep.print();
        self.ssp.print();
        self.rollback.print();
        say!("  co-simulation, reference plant, 4 FMUs {:>11.0}× real time", rtf[0]);
        say!("  co-simulation, reference plant, in process {:>7.0}× real time", rtf[1]);
        say!(
            "  co-simulation driven by fmpy + NumPy   {:>12.2}× real time   (ours {:.0}× faster)",
            1.0 / fmpy_s_per_s,
            rtf[0] * fmpy_s_per_s
        );
    }
}
