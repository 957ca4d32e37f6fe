//! `mrsim seat`: the 1-DOF MR seat suspension of chapter 3 — transmissibility and equivalent
//! damping ratio against frequency for occupants, temperatures, control, characterization
//! temperature and friction (figs. 3.9–3.17), in parallel over the cores.

use crate::config;
use crate::plot::{self, Series};
use anyhow::{Context, Result, ensure};
use clap::{Args, ValueEnum};
use models::damper::DamperDataSet;
use models::seat::{HarmonicResponse, Occupant, SeatModel};
use rayon::prelude::*;
use serde::Serialize;
use std::path::PathBuf;

/// Occupants of 3.4.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum OccupantArg {
    /// 5th percentile female (46.5 kg).
    #[value(name = "5th-female")]
    Female5th,
    /// 50th percentile male (77.5 kg).
    #[value(name = "50th-male")]
    Male50th,
    /// 95th percentile male (96.0 kg).
    #[value(name = "95th-male")]
    Male95th,
}

/// Control of the seat damper.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SeatControl {
    /// Control Off (0 A).
    Off,
    /// Skyhook with C_sky for ζ = 1 (3.4.2).
    Skyhook,
}

/// Friction cases (figs. 3.11–3.12).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FrictionArg {
    /// With the damper's seal friction.
    On,
    /// With the zero-field yield force removed.
    Off,
}

/// Options of `mrsim seat`.
#[derive(Debug, Args)]
#[command(
    after_help = "Example:\n  mrsim seat --occupants 50th-male --temperatures 0,100 --controls off,skyhook --json seat.json \\\n    --plot-transmissibility seat_tr.svg --plot-zeta seat_zeta.svg\n\n\
Harmonic floor motion with |w'| = 0.5 m/s at every frequency (3.4.2); steady state is detected by the\n\
cycle RMS acceleration repeating to 1e-3 twice in a row. Sprung mass: 71 % of the occupant plus\n\
13.7 kg of equipment (3.4); spring k_a = 55 kN/m (models::seat::SPRING_K_A_N_PER_M); the efv damper (or --dataset)."
)]
pub struct SeatArgs {
    /// Occupants.
    #[arg(long, value_enum, value_delimiter = ',', default_values_t = [OccupantArg::Female5th, OccupantArg::Male50th, OccupantArg::Male95th])]
    pub occupants: Vec<OccupantArg>,
    /// Operating temperatures of the damper [°C].
    #[arg(long, value_delimiter = ',', default_values_t = [0.0, 100.0], value_name = "DEGC,…")]
    pub temperatures: Vec<f64>,
    /// Control laws.
    #[arg(long, value_enum, value_delimiter = ',', default_values_t = [SeatControl::Off, SeatControl::Skyhook])]
    pub controls: Vec<SeatControl>,
    /// Characterization temperatures of the controller's damper model [°C] (3.5.3).
    #[arg(long, value_delimiter = ',', default_values_t = [50.0], value_name = "DEGC,…")]
    pub characterization: Vec<f64>,
    /// Friction cases.
    #[arg(long, value_enum, value_delimiter = ',', default_values_t = [FrictionArg::On])]
    pub friction: Vec<FrictionArg>,
    /// Damper data set (name or TOML path).
    #[arg(long, default_value = "efv", value_name = "NAME|PATH")]
    pub dataset: String,
    /// Lowest frequency [Hz].
    #[arg(long, default_value_t = 0.5, value_name = "HZ")]
    pub freq_min: f64,
    /// Highest frequency [Hz].
    #[arg(long, default_value_t = 15.0, value_name = "HZ")]
    pub freq_max: f64,
    /// Frequencies in the sweep (log-spaced).
    #[arg(long, default_value_t = 60, value_name = "N")]
    pub points: usize,
    /// Most cycles simulated per frequency before steady state is declared not reached.
    #[arg(long, default_value_t = 400, value_name = "N")]
    pub max_cycles: usize,
    /// Worker threads (default: all cores).
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
    /// Write the cases as JSON.
    #[arg(long, value_name = "PATH")]
    pub json: Option<PathBuf>,
    /// Plot transmissibility against frequency (SVG).
    #[arg(long, value_name = "PATH.svg")]
    pub plot_transmissibility: Option<PathBuf>,
    /// Plot the equivalent damping ratio against frequency (SVG).
    #[arg(long, value_name = "PATH.svg")]
    pub plot_zeta: Option<PathBuf>,
}

/// One case of the study, as in the JSON contract.
#[derive(Debug, Clone, Serialize)]
pub struct Case {
    pub(crate) occupant: String,
    pub(crate) temperature_c: f64,
    pub(crate) control: String,
    pub(crate) characterization_c: f64,
    friction: bool,
    sprung_mass_kg: f64,
    skyhook_gain_n_s_per_m: Option<f64>,
    pub(crate) resonance_hz: f64,
    pub(crate) peak_transmissibility: f64,
    pub(crate) steady_state_reached: bool,
    frequencies_hz: Vec<f64>,
    transmissibility: Vec<f64>,
    zeta_eq: Vec<f64>,
    rms_current_a: Vec<f64>,
    cycles: Vec<usize>,
}

impl Case {
    /// The transmissibility at the study's highest frequency (the isolation far above resonance).
    pub(crate) fn transmissibility_at_highest_frequency(&self) -> f64 {
        self.transmissibility.last().copied().unwrap_or(f64::NAN)
    }
}

/// The study's cases, computed in parallel; also used by the benchmarks.
pub fn cases(a: &SeatArgs) -> Result<Vec<Case>> {
    ensure!(a.freq_min > 0.0 && a.freq_max > a.freq_min, "need 0 < --freq-min < --freq-max");
    ensure!(a.points >= 2, "--points must be at least 2");
    ensure!(a.max_cycles >= 3, "--max-cycles must be at least 3");
    let set = config::dataset(&a.dataset)?;
    let freqs = frequencies(a);
    let prepared: Vec<(Case, SeatModel)> = case_specs(a)
        .into_iter()
        .map(|spec| prepare_case(&set, &freqs, spec))
        .collect::<Result<_>>()?;
    let responses = sweep_responses(a, &prepared, &freqs)?;
    let mut out = Vec::with_capacity(prepared.len());
    for (c, (mut case, _)) in prepared.into_iter().enumerate() {
        let rs = &responses[c * freqs.len()..(c + 1) * freqs.len()];
        fill_results(&mut case, rs, &freqs, a.max_cycles);
        out.push(case);
    }
    Ok(out)
}

/// One case of the study: occupant, temperature, control, characterization temperature and
/// friction.
type CaseSpec = (OccupantArg, f64, SeatControl, f64, FrictionArg);

/// The sweep's log-spaced frequencies [Hz].
fn frequencies(a: &SeatArgs) -> Vec<f64> {
    (0..a.points)
        .map(|k| a.freq_min * (a.freq_max / a.freq_min).powf(k as f64 / (a.points - 1) as f64))
        .collect()
}

/// Every case of the study in table order; Control Off only at the first characterization
/// temperature, which it does not use.
fn case_specs(a: &SeatArgs) -> Vec<CaseSpec> {
    let mut specs = Vec::new();
    for &o in &a.occupants {
        for &t in &a.temperatures {
            for &c in &a.controls {
                let chars: &[f64] = if c == SeatControl::Skyhook {
                    &a.characterization
                } else {
                    &a.characterization[..1]
                };
                for &ch in chars {
                    for &fr in &a.friction {
                        specs.push((o, t, c, ch, fr));
                    }
                }
            }
        }
    }
    specs
}

/// The seat model of one case and its row, still without the sweep's results.
fn prepare_case(
    set: &DamperDataSet,
    freqs: &[f64],
    (o, t, c, ch, fr): CaseSpec,
) -> Result<(Case, SeatModel)> {
    let occupant = match o {
        OccupantArg::Female5th => Occupant::Female5th,
        OccupantArg::Male50th => Occupant::Male50th,
        OccupantArg::Male95th => Occupant::Male95th,
    };
    let skyhook = c == SeatControl::Skyhook;
    let model = SeatModel::for_occupant(occupant, set, t, ch, skyhook, fr == FrictionArg::On)?;
    let (m, gain) = (model.mass_kg, model.skyhook_gain);
    let case = Case {
        occupant: occupant.name().into(),
        temperature_c: t,
        control: if gain.is_some() { "skyhook".into() } else { "off".into() },
        characterization_c: ch,
        friction: model.friction,
        sprung_mass_kg: m,
        skyhook_gain_n_s_per_m: gain,
        resonance_hz: 0.0,
        peak_transmissibility: 0.0,
        steady_state_reached: true,
        frequencies_hz: freqs.to_vec(),
        transmissibility: vec![],
        zeta_eq: vec![],
        rms_current_a: vec![],
        cycles: vec![],
    };
    Ok((case, model))
}

/// The harmonic response of every case at every frequency (case-major), on `--threads`
/// workers (default: the global pool).
fn sweep_responses(
    a: &SeatArgs,
    prepared: &[(Case, SeatModel)],
    freqs: &[f64],
) -> Result<Vec<HarmonicResponse>> {
    // Every (case, frequency) pair is independent: spread them all over the pool.
    let jobs: Vec<(usize, f64)> =
        (0..prepared.len()).flat_map(|c| freqs.iter().map(move |&f| (c, f))).collect();
    let run = || -> Vec<HarmonicResponse> {
        jobs.par_iter().map(|&(c, f)| prepared[c].1.harmonic_response(f, a.max_cycles)).collect()
    };
    Ok(match a.threads {
        Some(n) => rayon::ThreadPoolBuilder::new()
            .num_threads(n.max(1))
            .build()
            .context("cannot start the worker threads")?
            .install(run),
        None => run(),
    })
}

/// Fills a case's row from its responses `rs` at `freqs`: the curves, whether every frequency
/// settled within `max_cycles`, and the resonance.
fn fill_results(case: &mut Case, rs: &[HarmonicResponse], freqs: &[f64], max_cycles: usize) {
    case.transmissibility = rs.iter().map(|r| r.transmissibility).collect();
    case.zeta_eq = rs.iter().map(|r| r.zeta_eq).collect();
    case.rms_current_a = rs.iter().map(|r| r.rms_current_a).collect();
    case.cycles = rs.iter().map(|r| r.cycles).collect();
    case.steady_state_reached = rs.iter().all(|r| r.cycles < max_cycles);
    let (k, peak) = case
        .transmissibility
        .iter()
        .enumerate()
        .fold((0, 0.0), |b, (k, &v)| if v > b.1 { (k, v) } else { b });
    case.resonance_hz = freqs[k];
    case.peak_transmissibility = peak;
}

fn label(c: &Case) -> String {
    let mut s = format!("{}, {} °C, {}", c.occupant, c.temperature_c, c.control);
    if c.control == "skyhook" {
        s.push_str(&format!(" (char. {} °C)", c.characterization_c));
    }
    if !c.friction {
        s.push_str(", no friction");
    }
    s
}

/// Runs `mrsim seat`.
pub fn run(a: &SeatArgs) -> Result<()> {
    for p in [&a.plot_transmissibility, &a.plot_zeta].into_iter().flatten() {
        super::ensure_svg(p)?;
    }
    let cases = cases(a)?;
    say!("1-DOF MR seat suspension (chapter 3), damper `{}`, |w'| = 0.5 m/s", a.dataset);
    say!("  {:<48} {:>14} {:>12}", "case", "resonance [Hz]", "peak Tr");
    for c in &cases {
        let unsettled: Vec<String> = c
            .frequencies_hz
            .iter()
            .zip(&c.cycles)
            .filter(|(_, n)| **n >= a.max_cycles)
            .map(|(f, _)| format!("{f:.2}"))
            .collect();
        let warn = if unsettled.is_empty() {
            String::new()
        } else {
            format!(
                "  (no steady state within {} cycles at {} Hz)",
                a.max_cycles,
                unsettled.join(", ")
            )
        };
        say!("  {:<48} {:>14.2} {:>12.3}{warn}", label(c), c.resonance_hz, c.peak_transmissibility);
    }
    if let Some(path) = &a.json {
        let v = serde_json::json!({ "dataset": a.dataset, "base_velocity_mps": models::seat::BASE_VELOCITY_MPS, "cases": cases });
        super::write_json(path, &v)?;
    }
    let labels: Vec<String> = cases.iter().map(label).collect();
    let draw =
        |path: &PathBuf, title: &str, y: &str, pick: &dyn Fn(&Case) -> &Vec<f64>| -> Result<()> {
            let series: Vec<Series> = cases
                .iter()
                .zip(&labels)
                .map(|(c, l)| Series {
                    label: l,
                    points: c.frequencies_hz.iter().copied().zip(pick(c).iter().copied()).collect(),
                })
                .collect();
            plot::log_log(path, title, "frequency [Hz]", y, &series)
        };
    if let Some(p) = &a.plot_transmissibility {
        draw(
            p,
            "seat transmissibility (figs. 3.9, 3.13, 3.15)",
            "transmissibility |x''|/|w''|",
            &|c| &c.transmissibility,
        )?;
    }
    if let Some(p) = &a.plot_zeta {
        draw(
            p,
            "equivalent damping ratio (3.17; figs. 3.11, 3.12, 3.14, 3.17)",
            "zeta_eq",
            &|c| &c.zeta_eq,
        )?;
    }
    Ok(())
}
