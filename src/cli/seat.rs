//! `mrsim seat`: the 1-DOF MR seat suspension of chapter 3 — transmissibility and equivalent
//! damping ratio against frequency for occupants, temperatures, control, characterization
//! temperature and friction (figs. 3.9–3.17), in parallel over the cores.

use crate::config;
use anyhow::Result;
use clap::{Args, ValueEnum};
use models::seat::{Occupant, SeatCase as Case, SeatControl, SeatStudy};
use std::path::PathBuf;
use viewer::plot::{self, Series};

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
    #[arg(long, value_enum, value_delimiter = ',', default_values_t = [Occupant::Female5th, Occupant::Male50th, Occupant::Male95th])]
    pub occupants: Vec<Occupant>,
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

impl SeatArgs {
    /// The study these options ask for.
    pub fn study(&self) -> SeatStudy {
        SeatStudy {
            occupants: self.occupants.clone(),
            temperatures_c: self.temperatures.clone(),
            controls: self.controls.clone(),
            characterization_c: self.characterization.clone(),
            friction: self.friction.iter().map(|f| *f == FrictionArg::On).collect(),
            freq_min_hz: self.freq_min,
            freq_max_hz: self.freq_max,
            points: self.points,
            max_cycles: self.max_cycles,
            threads: self.threads,
        }
    }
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
    let cases = a.study().cases(&config::dataset(&a.dataset)?)?;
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
            Ok(plot::log_log(path, title, "frequency [Hz]", y, &series)?)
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
