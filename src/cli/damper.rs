//! `mrsim damper`: one damper on a test rig (2.3, 5.2.1.2) under the stroke
//! q(t) = q* + X sin(2π f t), at a constant current or under a control law.

use anyhow::{Result, bail, ensure};
use clap::{Args, ValueEnum};
use models::control::{ControlMode, Skyhook, SlidingMode};
use models::damper::{DamperDataSet, loop_energy};
use models::rig::{Rig, RigDrive, RigSample, RigStroke};
use serde::Serialize;
use std::path::PathBuf;
use viewer::plot::{self, Series};

/// Control laws selectable on the rig.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum RigControl {
    /// Control Off: 0 A.
    Off,
    /// Passive On: φ_max.
    On,
    /// Decentralized Skyhook (4.64–4.65); the rig's upper end moves with the stroke.
    Skyhook,
    /// Decentralized Sliding Mode (4.79, 4.88).
    Smc,
}

/// Options of `mrsim damper`.
#[derive(Debug, Args)]
#[command(
    after_help = "Example:\n  mrsim damper --dataset gse --current 2.5 --freq 2 --amp 0.00635 --csv loop.csv\n\n\
The rig holds the lower end still and strokes the upper end vertically, so the absolute velocity a\n\
controller sees equals the stroke velocity. CSV columns: time_s, stroke_m, velocity_mps, force_n,\n\
current_cmd_a, current_a, acceleration_mps2, force_on_body_n, desired_force_n. force_n is the force the\n\
damper resists the stroke with, bias removed as in 2.3: k_d x + c_po x' + m_f x'' + f_y tanh((x' + l1 x) l2)\n\
with x = q - q* (2.16, 5.5); force_on_body_n is f_d of (4.22) including the static gas force."
)]
pub struct DamperArgs {
    /// Damper data set: a built-in name (gse, efv) or the path of a data-set TOML file.
    #[arg(long, default_value = "gse", value_name = "NAME|PATH")]
    pub dataset: String,
    /// Stroke amplitude X [m] about q* (0.00635 m = 0.25 in, the 5.2.1.2 characterization).
    #[arg(long, default_value_t = 0.00635, value_name = "M", allow_negative_numbers = true)]
    pub amp: f64,
    /// Stroke frequency [Hz] (2 Hz: the 5.2.1.2 characterization).
    #[arg(long, default_value_t = 2.0, value_name = "HZ", allow_negative_numbers = true)]
    pub freq: f64,
    /// Constant command current [A], between 0 and the data set's phi_max. Default: 0 A unless
    /// --control is given.
    #[arg(long, value_name = "A", conflicts_with = "control", allow_negative_numbers = true)]
    pub current: Option<f64>,
    /// A control law instead of a constant current.
    #[arg(long, value_enum, value_name = "LAW")]
    pub control: Option<RigControl>,
    /// Gain of the control law: Skyhook G [N s/m] (default 7000, 5.4), Sliding Mode G [1/s]
    /// (default 7.5, 5.4).
    #[arg(long, value_name = "G", requires = "control", allow_negative_numbers = true)]
    pub gain: Option<f64>,
    /// Operating temperature of the damper [°C].
    #[arg(long, default_value_t = 25.0, value_name = "DEGC", allow_negative_numbers = true)]
    pub temperature: f64,
    /// Temperature at which the controller's damper model was characterized [°C] (3.5.3).
    #[arg(long, default_value_t = 50.0, value_name = "DEGC", allow_negative_numbers = true)]
    pub char_temperature: f64,
    /// Static stroke q* [m] from full extension (negative). Default: mid-stroke.
    #[arg(long, value_name = "M", allow_negative_numbers = true)]
    pub q_star: Option<f64>,
    /// Number of cycles to simulate; the energy is taken over the last one.
    #[arg(long, default_value_t = 3, value_name = "N")]
    pub cycles: usize,
    /// Time steps per cycle.
    #[arg(long, default_value_t = 2000, value_name = "N")]
    pub steps_per_cycle: usize,
    /// Write the time series of every cycle as CSV.
    #[arg(long, value_name = "PATH")]
    pub csv: Option<PathBuf>,
    /// Write the summary (energy, equivalent damping, peaks) as JSON.
    #[arg(long, value_name = "PATH")]
    pub json: Option<PathBuf>,
    /// Draw force vs velocity of the last cycle (SVG).
    #[arg(long, value_name = "PATH.svg")]
    pub plot_velocity: Option<PathBuf>,
    /// Draw force vs displacement of the last cycle (SVG).
    #[arg(long, value_name = "PATH.svg")]
    pub plot_displacement: Option<PathBuf>,
}

/// The summary printed and written as JSON.
#[derive(Debug, Serialize)]
struct Summary {
    dataset: String,
    temperature_c: f64,
    frequency_hz: f64,
    amplitude_m: f64,
    control: String,
    energy_per_cycle_j: f64,
    equivalent_damping_n_s_per_m: f64,
    peak_force_n: f64,
    rms_current_a: f64,
}

fn positive(name: &str, v: f64) -> Result<()> {
    ensure!(v.is_finite() && v > 0.0, "--{name} must be a positive number, got {v}");
    Ok(())
}

/// Checks the stroke, cycle and step options and the plot paths.
fn validate(a: &DamperArgs) -> Result<()> {
    positive("amp", a.amp)?;
    positive("freq", a.freq)?;
    ensure!(a.cycles >= 1, "--cycles must be at least 1");
    ensure!(a.steps_per_cycle >= 16, "--steps-per-cycle must be at least 16");
    for p in [&a.plot_velocity, &a.plot_displacement].into_iter().flatten() {
        super::ensure_svg(p)?;
    }
    Ok(())
}

/// The control mode of the rig and its label, from --control, --gain and --current.
fn control_mode(a: &DamperArgs, set: &DamperDataSet) -> Result<(ControlMode, String)> {
    Ok(match (a.control, a.current) {
        (Some(RigControl::Off), _) => (ControlMode::Off, "off".to_string()),
        (Some(RigControl::On), _) => (ControlMode::PassiveOn, "on".to_string()),
        (Some(RigControl::Skyhook), _) => {
            let g = a.gain.unwrap_or(Skyhook::default().gain_n_s_per_m);
            positive("gain", g)?;
            (ControlMode::Skyhook(Skyhook { gain_n_s_per_m: g }), format!("skyhook G={g} N s/m"))
        }
        (Some(RigControl::Smc), _) => {
            let g = a.gain.unwrap_or(SlidingMode::default().gain_per_s);
            positive("gain", g)?;
            let smc = SlidingMode { gain_per_s: g, ..SlidingMode::default() };
            (ControlMode::SlidingMode(smc), format!("sliding mode G={g} 1/s"))
        }
        (None, current) => {
            let c = current.unwrap_or(0.0);
            if !(c.is_finite() && (0.0..=set.phi_max_a).contains(&c)) {
                bail!(
                    "--current must be between 0 and {} A (phi_max of `{}`), got {c}",
                    set.phi_max_a,
                    set.name
                );
            }
            (ControlMode::Off, format!("constant {c} A"))
        }
    })
}

/// Summarizes the last cycle: energy, equivalent damping, peak force and rms current.
fn summarize(
    a: &DamperArgs,
    set: &DamperDataSet,
    label: String,
    last: &[RigSample],
    omega: f64,
) -> Summary {
    let q: Vec<f64> = last.iter().map(|s| s.stroke_m).collect();
    let resist: Vec<f64> = last.iter().map(|s| -s.force_on_body_n).collect();
    let energy = loop_energy(&q, &resist, omega);
    Summary {
        dataset: set.name.clone(),
        temperature_c: a.temperature,
        frequency_hz: a.freq,
        amplitude_m: a.amp,
        control: label,
        energy_per_cycle_j: energy.energy_j,
        equivalent_damping_n_s_per_m: energy.equivalent_damping_n_s_per_m,
        peak_force_n: last.iter().map(|s| s.force_n.abs()).fold(0.0, f64::max),
        rms_current_a: (last.iter().map(|s| s.current_a * s.current_a).sum::<f64>()
            / last.len() as f64)
            .sqrt(),
    }
}

/// Writes the CSV, the JSON summary and the force-loop plots that were asked for.
fn write_outputs(
    a: &DamperArgs,
    set: &DamperDataSet,
    samples: &[RigSample],
    last: &[RigSample],
    summary: &Summary,
    q_star: f64,
) -> Result<()> {
    if let Some(path) = &a.csv {
        cosim::output::write_csv(path, samples)?;
    }
    if let Some(path) = &a.json {
        super::write_json(path, summary)?;
    }
    let caption =
        format!("{} damper, {}, {} Hz, {} °C", set.name, summary.control, a.freq, a.temperature);
    if let Some(path) = &a.plot_velocity {
        let pts = last.iter().map(|s| (s.velocity_mps, s.force_n)).collect();
        plot::xy(
            path,
            &caption,
            "velocity [m/s]",
            "force [N]",
            &[Series { label: "model", points: pts }],
        )?;
    }
    if let Some(path) = &a.plot_displacement {
        let pts = last.iter().map(|s| (s.stroke_m - q_star, s.force_n)).collect();
        plot::xy(
            path,
            &caption,
            "displacement from q* [m]",
            "force [N]",
            &[Series { label: "model", points: pts }],
        )?;
    }
    Ok(())
}

/// Prints the run and its summary figures.
fn print_summary(a: &DamperArgs, set: &DamperDataSet, summary: &Summary) {
    say!(
        "{} damper ({}), {} at {} °C, stroke {} m at {} Hz",
        set.name,
        set.description,
        summary.control,
        a.temperature,
        a.amp,
        a.freq
    );
    say!("  energy per cycle (2.23)       {:>10.3} J", summary.energy_per_cycle_j);
    say!("  equivalent damping (3.15)     {:>10.1} N s/m", summary.equivalent_damping_n_s_per_m);
    say!("  peak force                    {:>10.1} N", summary.peak_force_n);
    say!("  rms actual current            {:>10.3} A", summary.rms_current_a);
}

/// Runs `mrsim damper`.
pub fn run(a: &DamperArgs) -> Result<()> {
    validate(a)?;
    let set = cosim::configurations::dataset(&a.dataset)?;
    let q_star = a.q_star.unwrap_or(-0.5 * set.stroke_m);
    ensure!(
        q_star <= 0.0 && q_star - a.amp >= -set.stroke_m && q_star + a.amp <= 0.0,
        "the stroke q* ± amp = {q_star} ± {} m leaves the damper's 0 to -{} m stroke",
        a.amp,
        set.stroke_m
    );
    let (mode, label) = control_mode(a, &set)?;
    let drive = match a.control {
        Some(_) => RigDrive::Law(mode),
        None => RigDrive::Constant(a.current.unwrap_or(0.0)),
    };
    let stroke = RigStroke { amplitude_m: a.amp, frequency_hz: a.freq, q_star_m: q_star };
    let omega = stroke.omega();
    let mut rig = Rig::new(&set, stroke, drive, a.temperature, a.char_temperature)?;
    let samples = rig.run(a.cycles, a.steps_per_cycle)?;

    let total = a.cycles * a.steps_per_cycle;
    let last = &samples[total - a.steps_per_cycle..];
    let summary = summarize(a, &set, label, last, omega);

    write_outputs(a, &set, &samples, last, &summary, q_star)?;
    print_summary(a, &set, &summary);
    Ok(())
}
