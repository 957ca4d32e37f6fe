//! `xtask report`: regenerates docs/validation.md from the studies. The document's prose — the
//! dissertation's tables and the explanation of every difference — is a template compiled into
//! the binary (`xtask/src/report/report.md`); every number of ours in it is a `{{key:decimals}}`
//! placeholder filled from a fresh computation: modes and effectiveness (chapter 6), the seat
//! study (chapter 3), the 6-DOF studies, and co-simulations on both engines (table 5.4, the
//! scene against the reference model).

use anyhow::{Context, Result, bail};
use clap::Args;
use cosim::configurations as config;
use cosim::plant::Engine;
use cosim::plant::rest_forces;
use cosim::run::Legs;
use cosim::study::{Case, Control};
use cosim::study::{Settings, StudyKind};
use cosim::{CoSim, Scenario};
use models::control::Skyhook;
use models::seat::{Occupant, SeatControl, SeatStudy};
use models::signals::DisturbanceKind as Kind;
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::path::PathBuf;

mod check;
mod conclusions;
mod dissertation;
mod sensing;

const TEMPLATE: &str = include_str!("report.md");
use cosim::study::CONFIGURATIONS as CONFIGS;

/// Options of `xtask report`.
#[derive(Debug, Args)]
#[command(
    after_help = "Example:\n  xtask report                 (rewrites docs/validation.md)\n  \
xtask report --check         (fails if docs/validation.md is not what the code computes)\n\n\
Runs everything the document reports — about fifteen seconds on two cores — with the defaults of\n\
each command (seed 1, 60 s, 1 ms). Deterministic on every x86-64 CPU: the same code gives the same\n\
file. The report re-runs itself with glibc's libm on its baseline kernels (GLIBC_TUNABLES), which\n\
every CPU executes alike, where FMA builds would move last bits; the FFTs use scalar kernels."
)]
pub struct ReportArgs {
    /// Where to write the document.
    #[arg(long, default_value = "docs/validation.md", value_name = "PATH")]
    pub out: PathBuf,
    /// Do not write: compare with the existing file and fail on any difference, naming it.
    #[arg(long)]
    pub check: bool,
}

/// Our numbers by key, and generated blocks of text (`{{@name}}` in the template).
#[derive(Default)]
struct Values(BTreeMap<String, f64>, BTreeMap<String, String>);

impl Values {
    fn set(&mut self, key: impl Into<String>, v: f64) {
        self.0.insert(key.into(), v);
    }

    fn get(&self, key: &str) -> Result<f64> {
        self.0.get(key).copied().with_context(|| format!("the report computes no `{key}`"))
    }

    fn metrics(&mut self, prefix: &str, m: &models::metrics::Metrics) {
        for (k, v) in m.display().iter().enumerate() {
            self.set(format!("{prefix}.m{}", k + 1), *v);
        }
        // m̂ as 6.4 defines them (areas, `mhat`) and in the earlier band-RMS reading (`mhatb`).
        for (name, hat) in [("mhat", m.m_hat_area), ("mhatb", m.m_hat_band_rms())] {
            for (k, v) in hat.iter().flatten().enumerate() {
                self.set(format!("{prefix}.{name}{}", k + 1), *v);
            }
        }
        for (axis, (rms, peak)) in
            ["x", "y", "z"].iter().zip(m.rms_axis_mps2.iter().zip(m.peak_axis_mps2))
        {
            self.set(format!("{prefix}.rms_{axis}"), rms / models::units::G);
            self.set(format!("{prefix}.peak_{axis}"), peak / models::units::G);
        }
    }
}

/// Fills `{{key}}` (three decimals) and `{{key:N}}` placeholders.
fn render(template: &str, v: &Values) -> Result<String> {
    let mut out = String::with_capacity(template.len());
    let mut rest = template;
    while let Some(start) = rest.find("{{") {
        out.push_str(&rest[..start]);
        let end = rest[start..].find("}}").context("an unclosed {{ in the report template")?;
        let inner = &rest[start + 2..start + end];
        if let Some(name) = inner.strip_prefix('@') {
            let text = v.1.get(name).with_context(|| format!("the report writes no `{name}`"))?;
            out.push_str(text);
            rest = &rest[start + end + 2..];
            continue;
        }
        let (key, spec) = inner.rsplit_once(':').unwrap_or((inner, "3"));
        let (signed, digits) = match spec.strip_prefix('+') {
            Some(d) => (true, d),
            None => (false, spec),
        };
        let decimals: usize = digits.parse().with_context(|| format!("`{inner}`: decimals"))?;
        let x = v.get(key.trim())?;
        // Round first so that a value that rounds to zero prints without a sign.
        let scale = 10f64.powi(decimals as i32);
        let x = (x * scale).round() / scale;
        let x = if x == 0.0 { 0.0 } else { x };
        let text = if signed { format!("{x:+.decimals$}") } else { format!("{x:.decimals$}") };
        out.push_str(&text.replace('-', "−"));
        rest = &rest[start + end + 2..];
    }
    out.push_str(rest);
    Ok(out)
}

fn modes(v: &mut Values) -> Result<()> {
    for c in CONFIGS {
        let sus = config::suspension(c, 25.0)?;
        let modes = sus.modes().context("singular mass matrix")?;
        for (k, m) in modes.iter().take(6).enumerate() {
            v.set(format!("modes.{c}.{k}.f"), m.frequency_hz);
            v.set(format!("modes.{c}.{k}.eps"), m.effectiveness);
            v.set(format!("modes.{c}.{k}.zeta"), m.damping_ratio);
            for (j, s) in m.shape.iter().enumerate() {
                v.set(format!("modes.{c}.{k}.shape{j}"), *s);
            }
            // The ratios (6.1) prints: θ/x, φ/y, x/θ, y/φ for the four rocking modes.
            if let Some((num, den)) = [(4, 0), (3, 1), (0, 4), (1, 3)].get(k) {
                v.set(format!("modes.{c}.{k}.ratio"), m.shape[*num] / m.shape[*den]);
            }
            v.set(format!("modes.{c}.{k}.rank"), m.controllability_rank as f64);
        }
        let mean = modes.iter().take(6).map(|m| m.effectiveness).sum::<f64>() / 6.0;
        v.set(format!("modes.{c}.eps_mean"), mean);
        v.set(format!("modes.{c}.states"), (12 + sus.dampers.len()) as f64);
        let gravity = sus.modes_with(true).context("singular mass matrix")?;
        for (k, m) in gravity.iter().take(6).enumerate() {
            v.set(format!("modes_g.{c}.{k}.f"), m.frequency_hz);
        }
        let scene = scene::Scene::new(&sus, &rest_forces(&sus), scene::SceneOptions::default())?;
        let a = scene.linearize().state_matrix().context("singular scene mass matrix")?;
        for (k, m) in sus.modes_of(&a).iter().take(6).enumerate() {
            v.set(format!("scene_modes.{c}.{k}.f"), m.frequency_hz);
        }
        v.set(format!("scene.{c}.preload_correction_mm"), 1e3 * scene.preload_correction_m());
    }
    Ok(())
}

fn seat(v: &mut Values) -> Result<()> {
    let efv = config::dataset("efv")?;
    let study = SeatStudy {
        occupants: vec![Occupant::Male50th],
        characterization_c: vec![50.0, 0.0],
        ..SeatStudy::default()
    };
    let cases = study.cases(&efv)?;
    for c in &cases {
        let key = format!("seat.{}.{}.{}", c.control, c.temperature_c, c.characterization_c);
        v.set(format!("{key}.f"), c.resonance_hz);
        v.set(format!("{key}.peak"), c.peak_transmissibility);
    }
    // 3.5.2: the lightest and heaviest occupants under Skyhook, characterized at 50 °C.
    let occupants = SeatStudy {
        occupants: vec![Occupant::Female5th, Occupant::Male95th],
        controls: vec![SeatControl::Skyhook],
        characterization_c: vec![50.0],
        ..study
    };
    for c in &occupants.cases(&efv)? {
        let who = c.occupant.replace(' ', "-");
        let key = format!("seat.{who}.{}.{}.{}", c.control, c.temperature_c, c.characterization_c);
        v.set(format!("{key}.f"), c.resonance_hz);
        v.set(format!("{key}.peak"), c.peak_transmissibility);
        v.set(format!("{key}.t_high"), c.transmissibility_at_highest_frequency());
    }
    let off = v.get("seat.off.100.50.peak")? / v.get("seat.off.0.50.peak")?;
    v.set("seat.passive_ratio", off);
    let sky = v.get("seat.skyhook.100.50.peak")? / v.get("seat.skyhook.0.50.peak")?;
    v.set("seat.skyhook_rise_pct", 100.0 * (sky - 1.0));
    Ok(())
}

/// The further floor seeds on which the report repeats the control study (fig. 6.8).
const CONTROL_SEEDS: std::ops::RangeInclusive<u64> = 2..=5;

/// The decentralized and centralized cases of a control study's results.
fn control_pair(
    r: &[cosim::study::CaseResult],
) -> Result<(&cosim::study::CaseResult, &cosim::study::CaseResult)> {
    let find = |label: &str| {
        r.iter()
            .find(|c| c.label == label)
            .with_context(|| format!("the control study has no `{label}` case"))
    };
    Ok((find("decentralized Skyhook")?, find("centralized Skyhook")?))
}

/// Fig. 6.8 beyond seed 1: the centralized / decentralized ratios on further floor realizations
/// (worst case over the seeds, so the document shows the conclusion is not one seed's), the
/// sized gains, and the same comparison under the other sizing rules considered.
fn control_study(v: &mut Values, settings: &Settings) -> Result<()> {
    let r = StudyKind::Control.run(settings)?;
    for (i, c) in r.iter().enumerate() {
        v.metrics(&format!("study.control.{i}"), &c.metrics);
    }
    let (dec, cen) = control_pair(&r)?;
    let sized = cen.central_gains.context("the centralized case reports no gains")?;
    for (k, g) in sized.iter().enumerate() {
        v.set(format!("central.gain.{k}"), *g);
    }
    let mut worst_rotation = f64::NEG_INFINITY;
    let mut spread = [(f64::INFINITY, f64::NEG_INFINITY); 3];
    for seed in CONTROL_SEEDS {
        let r = StudyKind::Control.run(&Settings { seed, ..*settings })?;
        let (d, c) = control_pair(&r)?;
        let (d, c) = (d.metrics.display(), c.metrics.display());
        for k in [0, 1, 2, 3, 5] {
            worst_rotation = worst_rotation.max(c[k] / d[k]);
        }
        for (s, k) in spread.iter_mut().zip([4, 6, 9]) {
            *s = (s.0.min(c[k] / d[k]), s.1.max(c[k] / d[k]));
        }
    }
    v.set("control_seeds.worst_rotation", worst_rotation);
    for (name, (lo, hi)) in ["m5", "m7", "m10"].iter().zip(spread) {
        v.set(format!("control_seeds.{name}_min"), lo);
        v.set(format!("control_seeds.{name}_max"), hi);
    }
    // The sizing rules compared on seed 1: the rule in use, its two predecessors' rotational
    // sizing (the diagonal of the decentralized law's damping) and chapter 3's ζ = 1, and x, y
    // sized like the rotations.
    let sus = cosim::study::suspension(&Case::new("", "trapezoid", Control::CentralSkyhook))?;
    let g = Skyhook::default().gain_n_s_per_m;
    let d = Skyhook::default().generalized_damping(&sus);
    let c = sus.diagonal_critical_damping();
    let zeta_z = sized[2] / c[2];
    v.set("central.zeta_z", zeta_z);
    v.set("central.rot_over_dec.3", sized[3] / d[(3, 3)]);
    v.set("central.rot_over_dec.4", sized[4] / d[(4, 4)]);
    v.set("central.xy_at_zeta", zeta_z * c[0]);
    let gamma = models::control::gamma_matrix(&sus.leg_geometry())?;
    let psi_along_axes = g * gamma.row(5).norm_squared();
    let variants = [
        ("equal_authority", [sized[0], sized[1], sized[2], d[(3, 3)], d[(4, 4)], psi_along_axes]),
        ("zeta_one", [sized[0], sized[1], sized[2], c[3], c[4], c[5]]),
        ("xy_at_zeta", [zeta_z * c[0], zeta_z * c[1], sized[2], sized[3], sized[4], sized[5]]),
    ];
    let floor = cosim::study::floor(settings);
    let results: Vec<_> = variants
        .par_iter()
        .map(|(name, gains)| {
            let mut case = Case::new(*name, "trapezoid", Control::CentralSkyhook);
            case.central_gains = Some(*gains);
            cosim::study::run_case(&case, settings, &floor).with_context(|| name.to_string())
        })
        .collect::<Result<_>>()?;
    let base = dec.metrics.display();
    for ((name, _), r) in variants.iter().zip(&results) {
        for (k, m) in r.metrics.display().iter().enumerate().take(7) {
            v.set(format!("control_sizing.{name}.m{}", k + 1), m / base[k]);
        }
    }
    for (k, m) in cen.metrics.display().iter().enumerate().take(7) {
        v.set(format!("control_sizing.sized.m{}", k + 1), m / base[k]);
    }
    Ok(())
}

fn studies(v: &mut Values) -> Result<()> {
    let settings =
        Settings { duration_s: 60.0, dt: 1e-3, seed: 1, disturbance: Kind::ColoredDelivered };
    for (name, kind) in [
        ("configurations", StudyKind::Configurations),
        ("perturbations", StudyKind::Perturbations),
        ("baseline", StudyKind::Baseline),
    ] {
        let results = kind.run(&settings)?;
        for (i, r) in results.iter().enumerate() {
            v.metrics(&format!("study.{name}.{i}"), &r.metrics);
        }
    }
    control_study(v, &settings)?;
    // Perturbations: cases 0–4 Control Off (1200 lb, 600 lb, CG 1/2, 0 °C, 100 °C), 5–9 Skyhook.
    let rise = |v: &Values, cold: usize, hot: usize| -> Result<f64> {
        Ok(100.0
            * (v.get(&format!("study.perturbations.{hot}.m5"))?
                / v.get(&format!("study.perturbations.{cold}.m5"))?
                - 1.0))
    };
    let (off, sky) = (rise(v, 3, 4)?, rise(v, 8, 9)?);
    v.set("pert.m5_rise_off_pct", off);
    v.set("pert.m5_rise_sky_pct", sky);
    // Baseline: case 0 Klembczyk, 2 Trapezoid Skyhook.
    let drop = 100.0 * (1.0 - v.get("study.baseline.2.m8")? / v.get("study.baseline.0.m8")?);
    v.set("baseline.m8_drop_sky_pct", drop);
    Ok(())
}

fn floor(kind: Kind, scale: f64) -> Result<models::signals::FloorRecord> {
    floor_seeded(kind, scale, 1)
}

/// The built-in floor `kind` as `mrsim run` synthesizes it by default (60 s at 1 ms), scaled.
fn floor_seeded(kind: Kind, scale: f64, seed: u64) -> Result<models::signals::FloorRecord> {
    let rec = models::signals::synthesize(&kind.spectrum(), 60.0, 1e-3, seed);
    Ok(if scale == 1.0 { rec } else { rec.scaled(scale) })
}

/// A co-simulation of `scenario` over the whole of `floor` on `engine`, legs in process (which
/// the tests prove identical to the FMU path).
fn run_in_process(
    scenario: &Scenario,
    floor: &models::signals::FloorRecord,
    engine: Engine,
) -> Result<cosim::run::RunOutcome> {
    let sim = CoSim::builder(scenario).legs(Legs::InProcess).engine(engine).floor(floor).build()?;
    Ok(sim.run(&mut ())?)
}

/// The default experiment of `scripts/run` (Pyramid, Skyhook, delivered floor, 60 s, the scene)
/// on seeds 1–5: the limit events of 5.5.3 it reports, summed, and its largest m10. Seed 1 is
/// table 5.4's Skyhook scene run, already computed under `t54.scene.skyhook`.
fn default_runs(v: &mut Values) -> Result<()> {
    let results = (2..=5u64)
        .into_par_iter()
        .map(|seed| {
            let floor = floor_seeded(Kind::ColoredDelivered, 1.0, seed)?;
            run_in_process(&Scenario::new("pyramid", Control::Skyhook)?, &floor, Engine::Scene)
                .with_context(|| format!("the default run, seed {seed}"))
        })
        .collect::<Result<Vec<_>>>()?;
    let events = v.get("t54.scene.skyhook.events")?
        + results.iter().map(|r| r.events.len() as f64).sum::<f64>();
    let m10 = results
        .iter()
        .map(|r| r.metrics.shown(models::metrics::Metric::M10))
        .fold(v.get("t54.scene.skyhook.m10")?, f64::max);
    v.set("default.events", events);
    v.set("default.m10_max", m10);
    Ok(())
}

/// The floors as rigid paths: the record's own metrics at the (6.1) frequencies, the bands of
/// table 5.4's Rigid row.
fn rigid_paths(v: &mut Values, floors: &[(&str, &models::signals::FloorRecord)]) -> Result<()> {
    let [r1x, r1y, r2x, r2y, vertical, yaw] = models::signals::delivered::MODEL_FREQUENCIES_HZ;
    let freqs = models::metrics::ModeFrequencies {
        rocking1_x: r1x,
        rocking1_y: r1y,
        rocking2_x: r2x,
        rocking2_y: r2y,
        vertical,
        yaw,
    };
    for (name, rec) in floors {
        let zero = [vec![0.0; rec.len()], vec![0.0; rec.len()], vec![0.0; rec.len()]];
        let m = models::metrics::compute(
            &rec.acc,
            &zero,
            None,
            1.0 / rec.dt,
            &freqs,
            &models::metrics::MetricOptions::default(),
        );
        v.metrics(&format!("rigid.{name}"), &m);
    }
    Ok(())
}

/// The launch floors' power above 4 Hz per axis (5.6.2.2: "dominated by content above 4 Hz"),
/// as a share of the axis's power, and the 2nd rocking x band (2.59–2.99 Hz) on x [g], from each
/// record's Welch PSD.
fn launch_shares(v: &mut Values, floors: &[(&str, &models::signals::FloorRecord)]) {
    let o = models::metrics::MetricOptions::default();
    for (name, rec) in floors {
        for (a, axis) in ["x", "y", "z"].iter().enumerate() {
            let psd = models::signals::welch(&rec.acc[a], 1.0 / rec.dt, &o.welch);
            let total = models::signals::band_rms(&psd, 0.0, f64::INFINITY).powi(2);
            let high = models::signals::band_rms(&psd, 4.0, f64::INFINITY).powi(2);
            v.set(format!("launch_share.{name}.{axis}"), 100.0 * high / total);
            if a == 0 {
                let band = models::signals::band_rms(&psd, 2.59, 2.99) / models::units::G;
                v.set(format!("launch_share.{name}.rocking2_x_g"), band);
            }
        }
    }
}

/// The seed-1 floors of the co-simulations and the rigid paths.
struct RunFloors {
    delivered: models::signals::FloorRecord,
    launch: models::signals::FloorRecord,
    launch_delivered: models::signals::FloorRecord,
    colored: models::signals::FloorRecord,
    small: models::signals::FloorRecord,
    measured: models::signals::FloorRecord,
}

impl RunFloors {
    /// Synthesizes the delivered, launch (specified and delivered), colored, 1 % colored and
    /// measured floors, in that order.
    fn synthesize() -> Result<Self> {
        let delivered = floor(Kind::ColoredDelivered, 1.0)?;
        let launch = floor(Kind::Launch, 1.0)?;
        let launch_delivered = floor(Kind::LaunchDelivered, 1.0)?;
        let colored = floor(Kind::Colored, 1.0)?;
        let small = floor(Kind::Colored, 0.01)?;
        let measured = floor(Kind::ColoredMeasured, 1.0)?;
        Ok(Self { delivered, launch, launch_delivered, colored, small, measured })
    }
}

/// One co-simulation of [`engine_runs`]: its key, engine, control and floor.
type EngineJob<'a> = (String, Engine, Control, &'a models::signals::FloorRecord);

fn runs(v: &mut Values) -> Result<()> {
    let floors = RunFloors::synthesize()?;
    let rigid = [
        ("delivered", &floors.delivered),
        ("measured", &floors.measured),
        ("colored", &floors.colored),
        ("launch", &floors.launch),
        ("launch_delivered", &floors.launch_delivered),
    ];
    rigid_paths(v, &rigid)?;
    launch_shares(v, &[("launch", &floors.launch), ("launch_delivered", &floors.launch_delivered)]);
    engine_runs(v, &floors)?;
    characterization_choice(v, &floors.delivered)?;
    sensing::runs(v, &floors.delivered)?;
    default_runs(v)?;
    scene_against_reference(v)?;
    t54_cuts(v)?;
    t54_against_model(v)?;
    t54_m9(v);
    Ok(())
}

/// The co-simulations of table 5.4 (Off, Skyhook, SMC on the delivered floor) and of the small
/// and full colored floors (Control Off) on both engines, then table 5.3's on the launch floor
/// (scene).
fn engine_jobs(floors: &RunFloors) -> Vec<EngineJob<'_>> {
    let mut jobs = Vec::new();
    let controls = [("off", Control::Off), ("skyhook", Control::Skyhook), ("smc", Control::Smc)];
    for engine in [Engine::Scene, Engine::Reference] {
        let e = if engine == Engine::Scene { "scene" } else { "reference" };
        for (c, control) in controls {
            jobs.push((format!("t54.{e}.{c}"), engine, control, &floors.delivered));
        }
        jobs.push((format!("small.{e}"), engine, Control::Off, &floors.small));
        jobs.push((format!("full.{e}"), engine, Control::Off, &floors.colored));
    }
    for (c, control) in controls {
        jobs.push((format!("t53.scene.{c}"), Engine::Scene, control, &floors.launch_delivered));
    }
    jobs
}

/// The 1st rocking x mode as the experiment measured it [Hz] (5.6.1: "0.4 Hz").
const EXPERIMENT_ROCKING1_X_HZ: f64 = 0.4;

/// The other reading of the controller's damper model for table 5.4: characterized at the
/// dampers' operating temperature (25 °C) instead of 3.4.2's 50 °C, for Skyhook and SMC on the
/// scene (Control Off commands no current, so it has no model to choose).
fn characterization_choice(v: &mut Values, floor: &models::signals::FloorRecord) -> Result<()> {
    let results = [("skyhook", Control::Skyhook), ("smc", Control::Smc)]
        .par_iter()
        .map(|(name, control)| {
            let scenario = Scenario::new("pyramid", *control)?
                .with_characterization(models::leg::defaults::TEMPERATURE_C);
            let out = run_in_process(&scenario, floor, Engine::Scene)
                .with_context(|| format!("{name}, characterized at 25 °C"))?;
            Ok((format!("t54_char25.scene.{name}"), out))
        })
        .collect::<Result<Vec<_>>>()?;
    for (key, out) in &results {
        v.metrics(key, &out.metrics);
    }
    Ok(())
}

/// Runs the [`engine_jobs`] in parallel and sets each one's metrics, event count and first
/// event time.
fn engine_runs(v: &mut Values, floors: &RunFloors) -> Result<()> {
    let jobs = engine_jobs(floors);
    let results = jobs
        .par_iter()
        .map(|(key, engine, control, floor)| {
            let out = run_in_process(&Scenario::new("pyramid", *control)?, floor, *engine)
                .with_context(|| key.clone())?;
            Ok((key.clone(), out))
        })
        .collect::<Result<Vec<_>>>()?;
    for (key, out) in &results {
        v.metrics(key, &out.metrics);
        for (k, f) in out.mode_frequencies.as_array().iter().enumerate() {
            v.set(format!("{key}.centre{}", k + 1), *f);
        }
        // m1 with its band where the experiment measured the 1st rocking x mode (0.4 Hz,
        // 5.6.1), the rest of the record and its centres as they are.
        let measured = models::metrics::ModeFrequencies {
            rocking1_x: EXPERIMENT_ROCKING1_X_HZ,
            ..out.mode_frequencies
        };
        let at_measured = out.record.metrics(1e-3, &measured);
        v.set(format!("{key}.m1_at_measured"), at_measured.shown(models::metrics::Metric::M1));
        v.set(format!("{key}.events"), out.events.len() as f64);
        if let Some(first) = out.events.iter().map(|e| e.time_s).reduce(f64::min) {
            v.set(format!("{key}.first_event_s"), first);
        }
    }
    Ok(())
}

/// The scene's difference from the reference model [%] per metric on the small and full
/// colored floors.
fn scene_against_reference(v: &mut Values) -> Result<()> {
    for k in 1..=10 {
        for set in ["small", "full"] {
            let d = v.get(&format!("{set}.scene.m{k}"))?
                / v.get(&format!("{set}.reference.m{k}"))?
                - 1.0;
            v.set(format!("{set}.diff.m{k}"), 100.0 * d);
        }
    }
    Ok(())
}

/// The smallest and largest cut [%] of m3–m5 by Skyhook and SMC against Control Off (table 5.4,
/// scene).
fn t54_cuts(v: &mut Values) -> Result<()> {
    let mut cuts = Vec::new();
    for c in ["skyhook", "smc"] {
        for m in ["m3", "m4", "m5"] {
            cuts.push(
                100.0
                    * (1.0
                        - v.get(&format!("t54.scene.{c}.{m}"))?
                            / v.get(&format!("t54.scene.off.{m}"))?),
            );
        }
    }
    v.set("t54.cut_min_pct", cuts.iter().copied().fold(f64::INFINITY, f64::min));
    v.set("t54.cut_max_pct", cuts.iter().copied().fold(f64::NEG_INFINITY, f64::max));
    Ok(())
}

/// Table 5.4 against the dissertation's model on both engines (the largest factor, and the
/// metrics beyond 1.5×) and against its experiment's m8 (the largest difference).
fn t54_against_model(v: &mut Values) -> Result<()> {
    // Table 5.4's model column (m1, m3–m8 for Off, Skyhook, SMC) and experiment m8: the largest
    // factor between ours and the model, and the largest m8 difference from the experiment.
    use dissertation::{T54_EXPERIMENT, T54_MODEL};
    let laws = ["off", "skyhook", "smc"];
    for (engine, key) in
        [("scene", "t54.model_factor_max"), ("reference", "t54.model_factor_max_ref")]
    {
        let mut worst: f64 = 1.0;
        let mut beyond = Vec::new();
        for (c, column) in laws.iter().zip(&T54_MODEL) {
            for k in [1, 3, 4, 5, 6, 7, 8] {
                let r = v.get(&format!("t54.{engine}.{c}.m{k}"))? / column[k - 1];
                worst = worst.max(r.max(1.0 / r));
                if r.max(1.0 / r) > 1.5 {
                    beyond.push(format!("{c} m{k} ({r:.2}×)"));
                }
            }
        }
        v.set(key, worst);
        let text = if beyond.is_empty() { "none".to_string() } else { beyond.join(", ") };
        v.1.insert(format!("t54_beyond_1_5_{engine}"), text);
    }
    let mut m8: f64 = 0.0;
    for (c, exp) in laws.iter().zip(&T54_EXPERIMENT) {
        m8 = m8.max((v.get(&format!("t54.scene.{c}.m8"))? / exp[7] - 1.0).abs());
    }
    v.set("t54.m8_exp_max_pct", 100.0 * m8);
    Ok(())
}

/// The dissertation's table 5.4 m9 values in g.
fn t54_m9(v: &mut Values) {
    // Table 5.4's m9 is printed as g but its numbers are m/s² (34.346 / 9.807 = 3.50 g against
    // table 5.2's Rigid 3.46 g): the dissertation's values converted once, here.
    for (key, value) in [
        ("rigid.exp", 34.346),
        ("rigid.model", 30.633),
        ("off.exp", 13.559),
        ("off.model", 7.547),
        ("skyhook.exp", 24.290),
        ("skyhook.model", 11.984),
        ("smc.exp", 10.591),
        ("smc.model", 10.861),
    ] {
        v.set(format!("diss.t54.m9.{key}"), value / models::units::G);
    }
}

/// Which reading of 6.4's "area under the transmissibility curves" fits the dissertation's own
/// numbers. For a flat pseudo-transmissibility T over a band of width B, with amplitude ratio
/// r = m / m_rigid (tables 6.3 and 5.4), the readings predict m̂ per axis as ∫T df = B r²,
/// ∫√T df = B r, or the band RMS √((1/B)∫T df) = r, combined over the band's k axes by f (√k).
/// Sets `hat.{reading}.{case}.{k}` (prediction) and `hat.{reading}.error` (mean |ln| of printed
/// over predicted).
fn hat_derivation(v: &mut Values) {
    const B: f64 = 0.4;
    // Table 5.4 Rigid model m1, m3–m7 [g]; table 6.3 Trapezoid Off and Skyhook; table 6.4 m̂.
    let metrics = [1, 3, 4, 5, 6, 7];
    let axes: [f64; 6] = [1.0, 1.0, 1.0, 1.0, 2.0, 3.0];
    let rigid: [f64; 6] = [0.012, 0.058, 0.059, 0.046, 0.058, 0.266];
    let cases: [(&str, [f64; 6], [f64; 6]); 2] = [
        ("off", [0.080, 0.168, 0.244, 0.086, 0.085, 0.028], [2.66, 1.22, 1.63, 0.79, 0.86, 0.09]),
        ("sky", [0.053, 0.046, 0.062, 0.045, 0.072, 0.065], [1.51, 0.31, 0.41, 0.37, 0.74, 0.25]),
    ];
    /// A reading's prediction of m̂ per axis from the amplitude ratio r.
    type PerAxis = fn(f64) -> f64;
    let readings: [(&str, PerAxis); 3] =
        [("power", |r| B * r * r), ("amplitude", |r| B * r), ("band_rms", |r| r)];
    for (name, per_axis) in readings {
        let mut error = 0.0;
        for (case, m, printed) in &cases {
            for i in 0..6 {
                let predicted = axes[i].sqrt() * per_axis(m[i] / rigid[i]);
                v.set(format!("hat.{name}.{case}.{}", metrics[i]), predicted);
                error += (printed[i] / predicted).ln().abs() / 12.0;
            }
        }
        v.set(format!("hat.{name}.error"), error);
    }
}

/// glibc's libm picks FMA or AVX builds of `exp`, `sin`, `cos`, `tanh`, … at load time by the
/// CPU, and their last bits differ from its baseline (SSE2) builds; through 60 s of switching
/// control laws that moves published digits (measured: m9 of SMC on the Launch floor 2.81 against
/// 2.83 g). The report runs on the baseline builds, which every x86-64 CPU executes alike, so
/// that the document is the same on every machine of this kind (with rustfft's scalar kernels,
/// Cargo.toml). glibc reads its tunables only at start-up, hence the re-execution.
const BASELINE_LIBM: &str = "glibc.cpu.hwcaps=-AVX,-AVX2,-FMA,-FMA4,-AVX512F";

/// Re-runs this command with glibc's libm on its baseline kernels unless it already is; the
/// child's exit code ends this process.
fn on_baseline_libm() -> Result<()> {
    if std::env::var("GLIBC_TUNABLES").is_ok_and(|t| t == BASELINE_LIBM) {
        return Ok(());
    }
    let exe = std::env::current_exe().context("cannot locate the xtask executable")?;
    let status = std::process::Command::new(&exe)
        .args(std::env::args_os().skip(1))
        .env("GLIBC_TUNABLES", BASELINE_LIBM)
        .status()
        .with_context(|| format!("cannot re-run {} on the baseline libm", exe.display()))?;
    std::process::exit(status.code().unwrap_or(1));
}

/// Runs `xtask report`.
pub fn run(a: &ReportArgs) -> Result<()> {
    on_baseline_libm()?;
    let mut v = Values::default();
    dissertation::set_table_5_3(&mut v, "diss.t53");
    dissertation::set_table_6_1(&mut v, "diss.t61")?;
    dissertation::set_table_6_2(&mut v, "diss.t62");
    dissertation::set_table_6_3(&mut v, "diss.t63");
    dissertation::set_perturbations(&mut v, "diss.perturbations");
    identification(&mut v)?;
    modes(&mut v)?;
    seat(&mut v)?;
    studies(&mut v)?;
    runs(&mut v)?;
    hat_derivation(&mut v);
    let table = conclusions::table(&v)?;
    v.1.insert("conclusions".into(), table);
    let text = render(TEMPLATE, &v)?;
    if a.check {
        let old = std::fs::read_to_string(&a.out)
            .with_context(|| format!("cannot read {}", a.out.display()))?;
        if let Some((line, what)) = check::first_difference(&old, &text) {
            bail!(
                "{} is not what the code computes (first difference at line {line}: {what}): run `xtask report`",
                a.out.display(),
            );
        }
        say!("{} is current", a.out.display());
        return Ok(());
    }
    if let Some(dir) = a.out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    }
    std::fs::write(&a.out, text).with_context(|| format!("cannot write {}", a.out.display()))?;
    say!("wrote {} ({} numbers computed)", a.out.display(), v.0.len());
    Ok(())
}

/// The identification of urdf/identify.py (urdf/identified.json, compiled in with the URDFs it
/// wrote) as markdown: parameters, targets, identifiability.
fn identification(v: &mut Values) -> Result<()> {
    let json: serde_json::Value =
        serde_json::from_str(include_str!("../../../urdf/identified.json"))
            .context("urdf/identified.json is not JSON")?;
    let num = |x: &serde_json::Value| x.as_f64().unwrap_or(f64::NAN);
    let mut s = String::from(
        "| parameter | layouts | documented | bounds | identified | status | source of value and bounds |\n\
         |---|---|---:|---|---:|---|---|\n",
    );
    let params = json["parameters"].as_object().context("identified.json: no parameters")?;
    for (name, p) in params {
        let unit = p["unit"].as_str().unwrap_or("");
        let (scale, shown) = if unit == "N/m" { (1e-3, "kN/m") } else { (1.0, unit) };
        s += &format!(
            "| `{name}` | {} | {:.4} | [{:.4}, {:.4}] {shown} | **{:.4}** {shown} | {} | {} |\n",
            p["configuration"].as_str().unwrap_or(""),
            num(&p["documented"]) * scale,
            num(&p["lower"]) * scale,
            num(&p["upper"]) * scale,
            num(&p["value"]) * scale,
            p["status"].as_str().unwrap_or(""),
            p["source"].as_str().unwrap_or("")
        );
        v.set(format!("ident.{name}"), num(&p["value"]));
    }
    v.1.insert("identification_parameters".into(), s);
    let mut t = String::from(
        "| layout | target | dissertation | identified model | within tolerance |\n|---|---|---:|---:|---|\n",
    );
    let mut missed = 0;
    let targets = json["targets"].as_array().context("identified.json: no targets")?;
    for r in targets {
        let residual = num(&r["weighted_residual"]);
        let ok = residual.abs() <= 1.0 + 1e-9;
        missed += usize::from(!ok);
        t += &format!(
            "| {} | {} | {:.3} | {:.3} | {} |\n",
            r["configuration"].as_str().unwrap_or(""),
            r["quantity"].as_str().unwrap_or(""),
            num(&r["target"]),
            num(&r["model"]),
            if ok { "yes".to_string() } else { format!("**no** ({residual:+.1} tolerances)") }
        );
    }
    v.1.insert("identification_targets".into(), t);
    v.set("ident.targets", targets.len() as f64);
    v.set("ident.missed", missed as f64);
    v.set("ident.cost", num(&json["cost"]));
    let ident = &json["identifiability"];
    let list = |key: &str| -> String {
        ident[key]
            .as_array()
            .map(|a| {
                a.iter()
                    .filter_map(|x| x.as_str())
                    .map(|x| format!("`{x}`"))
                    .collect::<Vec<_>>()
                    .join(", ")
            })
            .unwrap_or_default()
    };
    let sv = ident["interior_singular_values"]
        .as_array()
        .map(|a| a.iter().map(|x| format!("{:.2}", num(x))).collect::<Vec<_>>().join(", "))
        .unwrap_or_default();
    v.1.insert(
        "identification_identifiability".into(),
        format!(
            "On a bound (the constraint binds): {}. Held at the documented value (the targets do \
             not determine it): {}. The interior parameters' Jacobian (residuals in tolerances, \
             parameters in bound widths) has singular values {sv} and condition number {:.1}.",
            list("on_bound"),
            list("held"),
            num(&ident["interior_condition_number"])
        ),
    );
    Ok(())
}
