//! The seat study of chapter 3 (figs. 3.9–3.17): the harmonic response of every case —
//! occupant, temperature, control, characterization temperature and friction — over a
//! log-spaced frequency sweep, in parallel over the cores.

use super::{HarmonicResponse, Occupant, SeatModel};
use crate::damper::{DamperDataSet, DataSetError};
use rayon::prelude::*;
use serde::Serialize;

/// Control of the seat damper (3.4.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[serde(rename_all = "kebab-case")]
pub enum SeatControl {
    /// Control Off (0 A).
    Off,
    /// Skyhook with C_sky for ζ = 1 (3.4.2).
    Skyhook,
}

/// Why a seat study cannot run.
#[derive(Debug, thiserror::Error)]
pub enum SeatStudyError {
    /// A setting outside its range; the message names it.
    #[error("{0}")]
    Setting(String),
    /// The damper data set has no model at a temperature of the study.
    #[error(transparent)]
    DataSet(#[from] DataSetError),
    /// The worker threads could not start.
    #[error("cannot start the worker threads: {0}")]
    Threads(String),
}

/// The study's settings; [`SeatStudy::cases`] runs it.
#[derive(Debug, Clone)]
pub struct SeatStudy {
    /// Occupants (3.4).
    pub occupants: Vec<Occupant>,
    /// Operating temperatures of the damper [°C].
    pub temperatures_c: Vec<f64>,
    /// Control laws.
    pub controls: Vec<SeatControl>,
    /// Characterization temperatures of the controller's damper model [°C] (3.5.3).
    pub characterization_c: Vec<f64>,
    /// Friction cases: with the seal friction (true) and without it (figs. 3.11–3.12).
    pub friction: Vec<bool>,
    /// Lowest frequency of the sweep [Hz].
    pub freq_min_hz: f64,
    /// Highest frequency of the sweep [Hz].
    pub freq_max_hz: f64,
    /// Frequencies in the sweep (log-spaced).
    pub points: usize,
    /// Most cycles simulated per frequency before steady state is declared not reached.
    pub max_cycles: usize,
    /// Worker threads (None: the global pool, all cores).
    pub threads: Option<usize>,
}

impl Default for SeatStudy {
    /// The study of `mrsim seat` without options: every occupant at 0 and 100 °C, Off and
    /// Skyhook characterized at 50 °C, with friction, 60 frequencies from 0.5 to 15 Hz.
    fn default() -> Self {
        Self {
            occupants: vec![Occupant::Female5th, Occupant::Male50th, Occupant::Male95th],
            temperatures_c: vec![0.0, 100.0],
            controls: vec![SeatControl::Off, SeatControl::Skyhook],
            characterization_c: vec![50.0],
            friction: vec![true],
            freq_min_hz: 0.5,
            freq_max_hz: 15.0,
            points: 60,
            max_cycles: 400,
            threads: None,
        }
    }
}

/// The most frequencies a sweep takes (each is a steady-state simulation).
pub const MAX_POINTS: usize = 10_000;
/// The most cycles simulated at one frequency.
pub const MAX_CYCLES: usize = 100_000;

/// One case of the study with its curves, as in `mrsim seat --json`.
#[derive(Debug, Clone, Serialize)]
pub struct SeatCase {
    /// The occupant's short name.
    pub occupant: String,
    /// Operating temperature [°C].
    pub temperature_c: f64,
    /// `off` or `skyhook`.
    pub control: String,
    /// Characterization temperature of the controller's model [°C].
    pub characterization_c: f64,
    /// With the damper's seal friction.
    pub friction: bool,
    /// Sprung mass [kg] (3.4).
    pub sprung_mass_kg: f64,
    /// C_sky [N s/m], for Skyhook.
    pub skyhook_gain_n_s_per_m: Option<f64>,
    /// Frequency of the largest transmissibility [Hz].
    pub resonance_hz: f64,
    /// The largest transmissibility.
    pub peak_transmissibility: f64,
    /// Whether every frequency settled within the cycle limit.
    pub steady_state_reached: bool,
    /// The sweep's frequencies [Hz].
    pub frequencies_hz: Vec<f64>,
    /// Transmissibility |x''|/|w''| at each frequency.
    pub transmissibility: Vec<f64>,
    /// Equivalent damping ratio (3.17) at each frequency.
    pub zeta_eq: Vec<f64>,
    /// RMS actual current [A] at each frequency.
    pub rms_current_a: Vec<f64>,
    /// Cycles simulated at each frequency.
    pub cycles: Vec<usize>,
}

impl SeatCase {
    /// The transmissibility at the study's highest frequency (the isolation far above resonance).
    pub fn transmissibility_at_highest_frequency(&self) -> f64 {
        self.transmissibility.last().copied().unwrap_or(f64::NAN)
    }
}

/// One case: occupant, temperature, control, characterization temperature and friction.
type CaseSpec = (Occupant, f64, SeatControl, f64, bool);

impl SeatStudy {
    /// Checks the settings once, naming the first one out of range.
    pub fn check(&self) -> Result<(), SeatStudyError> {
        let bad = |m: String| Err(SeatStudyError::Setting(m));
        let (lo, hi) = (self.freq_min_hz, self.freq_max_hz);
        if !(lo > 0.0 && hi > lo && hi.is_finite()) {
            return bad(format!(
                "need 0 < lowest frequency < highest frequency, got {lo} and {hi} Hz"
            ));
        }
        if !(2..=MAX_POINTS).contains(&self.points) {
            return bad(format!("points must be 2 to {MAX_POINTS}, got {}", self.points));
        }
        if !(3..=MAX_CYCLES).contains(&self.max_cycles) {
            return bad(format!("max cycles must be 3 to {MAX_CYCLES}, got {}", self.max_cycles));
        }
        if self.characterization_c.is_empty() {
            return bad("at least one characterization temperature is needed".into());
        }
        let temps = self.temperatures_c.iter().chain(&self.characterization_c);
        if let Some(t) = temps.copied().find(|t| !t.is_finite()) {
            return bad(format!("temperatures must be finite, got {t}"));
        }
        Ok(())
    }

    /// The sweep's log-spaced frequencies [Hz].
    pub fn frequencies(&self) -> Vec<f64> {
        let (lo, hi, n) = (self.freq_min_hz, self.freq_max_hz, self.points);
        (0..n).map(|k| lo * (hi / lo).powf(k as f64 / (n - 1) as f64)).collect()
    }

    /// Every case in table order; Control Off only at the first characterization temperature,
    /// which it does not use.
    fn specs(&self) -> Vec<CaseSpec> {
        let mut specs = Vec::new();
        for &o in &self.occupants {
            for &t in &self.temperatures_c {
                for &c in &self.controls {
                    let chars = match c {
                        SeatControl::Skyhook => &self.characterization_c[..],
                        SeatControl::Off => &self.characterization_c[..1],
                    };
                    for &ch in chars {
                        for &fr in &self.friction {
                            specs.push((o, t, c, ch, fr));
                        }
                    }
                }
            }
        }
        specs
    }

    /// The study's cases on the damper of `set`, every (case, frequency) pair in parallel.
    pub fn cases(&self, set: &DamperDataSet) -> Result<Vec<SeatCase>, SeatStudyError> {
        self.check()?;
        let freqs = self.frequencies();
        let prepared: Vec<(SeatCase, SeatModel)> = self
            .specs()
            .into_iter()
            .map(|spec| prepare_case(set, &freqs, spec))
            .collect::<Result<_, _>>()?;
        let responses = self.responses(&prepared, &freqs)?;
        let mut out = Vec::with_capacity(prepared.len());
        for (c, (mut case, _)) in prepared.into_iter().enumerate() {
            let rs = &responses[c * freqs.len()..(c + 1) * freqs.len()];
            fill_results(&mut case, rs, &freqs, self.max_cycles);
            out.push(case);
        }
        Ok(out)
    }

    /// The harmonic response of every case at every frequency (case-major), on the study's
    /// threads.
    fn responses(
        &self,
        prepared: &[(SeatCase, SeatModel)],
        freqs: &[f64],
    ) -> Result<Vec<HarmonicResponse>, SeatStudyError> {
        // Every (case, frequency) pair is independent: spread them all over the pool.
        let jobs: Vec<(usize, f64)> =
            (0..prepared.len()).flat_map(|c| freqs.iter().map(move |&f| (c, f))).collect();
        let cycles = self.max_cycles;
        let run = || -> Vec<HarmonicResponse> {
            jobs.par_iter().map(|&(c, f)| prepared[c].1.harmonic_response(f, cycles)).collect()
        };
        Ok(match self.threads {
            Some(n) => rayon::ThreadPoolBuilder::new()
                .num_threads(n.max(1))
                .build()
                .map_err(|e| SeatStudyError::Threads(e.to_string()))?
                .install(run),
            None => run(),
        })
    }
}

/// The seat model of one case and its row, still without the sweep's results.
fn prepare_case(
    set: &DamperDataSet,
    freqs: &[f64],
    (occupant, t, c, ch, friction): CaseSpec,
) -> Result<(SeatCase, SeatModel), SeatStudyError> {
    let skyhook = c == SeatControl::Skyhook;
    let model = SeatModel::for_occupant(occupant, set, t, ch, skyhook, friction)?;
    let case = SeatCase {
        occupant: occupant.name().into(),
        temperature_c: t,
        control: if model.skyhook_gain.is_some() { "skyhook" } else { "off" }.into(),
        characterization_c: ch,
        friction: model.friction,
        sprung_mass_kg: model.mass_kg,
        skyhook_gain_n_s_per_m: model.skyhook_gain,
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

/// Fills a case's row from its responses `rs` at `freqs`: the curves, whether every frequency
/// settled within `max_cycles`, and the resonance.
fn fill_results(case: &mut SeatCase, rs: &[HarmonicResponse], freqs: &[f64], max_cycles: usize) {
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
