//! `mrsim study`: the 6-DOF studies of chapter 6 on the reference model — damper
//! configurations (tables 6.1–6.2), centralized vs decentralized control (fig. 6.8), payload and
//! temperature perturbations (tables 6.4–6.6) and the passive baseline (table 6.3).

use crate::cli::disturbance::Kind;
use crate::metrics_table::Metric;
use anyhow::Result;
use clap::{Args, Subcommand};
use cosim::study::{CaseResult, Settings, StudyKind};
use std::path::{Path, PathBuf};
use viewer::plot;

/// The studies.
#[derive(Debug, Subcommand)]
pub enum Study {
    /// The five damper configurations under Skyhook (tables 6.1–6.2, fig. 6.6).
    Configurations(StudyArgs),
    /// Decentralized vs centralized Skyhook on the Trapezoid (fig. 6.8).
    Control(StudyArgs),
    /// Mass, CG and temperature perturbations of the Trapezoid, Control Off vs Skyhook (tables 6.4–6.6).
    Perturbations(StudyArgs),
    /// The passive Klembczyk–Mosher suspension (3.5 Hz, ζ = 0.22 vertical) vs the Trapezoid (table 6.3).
    Baseline(StudyArgs),
}

/// Options shared by the studies.
#[derive(Debug, Args)]
pub struct StudyArgs {
    /// Floor disturbance (5.5.3).
    #[arg(long, value_enum, default_value = "colored-delivered")]
    pub disturbance: Kind,
    /// Simulated time per case [s].
    #[arg(long, default_value_t = 60.0, value_name = "S")]
    pub duration: f64,
    /// Time step [s].
    #[arg(long, default_value_t = 1e-3, value_name = "S")]
    pub dt: f64,
    /// Disturbance seed.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Write the results as JSON.
    #[arg(long, value_name = "PATH")]
    pub json: Option<PathBuf>,
    /// Draw the metric sets as a radar plot (SVG).
    #[arg(long, value_name = "PATH.svg")]
    pub radar: Option<PathBuf>,
}

impl Study {
    /// The study of the library this subcommand runs.
    pub fn kind(&self) -> StudyKind {
        match self {
            Study::Configurations(_) => StudyKind::Configurations,
            Study::Control(_) => StudyKind::Control,
            Study::Perturbations(_) => StudyKind::Perturbations,
            Study::Baseline(_) => StudyKind::Baseline,
        }
    }

    fn args(&self) -> &StudyArgs {
        match self {
            Study::Configurations(a)
            | Study::Control(a)
            | Study::Perturbations(a)
            | Study::Baseline(a) => a,
        }
    }
}

impl StudyArgs {
    /// The settings these options give.
    pub fn settings(&self) -> Settings {
        Settings {
            duration_s: self.duration,
            dt: self.dt,
            seed: self.seed,
            disturbance: self.disturbance,
        }
    }
}

/// The metric rows of the table and radar plot: m1…m7 as m̂ and m8…m10 for the perturbation
/// study (`hats`), m1…m10 otherwise.
fn metric_rows(results: &[CaseResult], hats: bool) -> Vec<(String, Vec<f64>)> {
    if hats {
        let mut v: Vec<(String, Vec<f64>)> = (0..7)
            .map(|k| {
                (
                    format!("m{}_hat", k + 1),
                    results.iter().map(|r| r.metrics.m_hat.map_or(f64::NAN, |h| h[k])).collect(),
                )
            })
            .collect();
        v.extend(Metric::ALL[7..].iter().map(|&k| {
            (k.name().to_string(), results.iter().map(|r| r.metrics.shown(k)).collect())
        }));
        v
    } else {
        Metric::ALL
            .iter()
            .map(|&k| (k.name().to_string(), results.iter().map(|r| r.metrics.shown(k)).collect()))
            .collect()
    }
}

/// Prints the table's header line: one column per case.
fn print_header(results: &[CaseResult], width: usize) {
    let mut head = format!("  {:<8}", "metric");
    for r in results {
        head.push_str(&format!(" {:>w$}", r.label, w = width));
    }
    say!("{head}");
}

/// Prints the metric rows, the mean effectiveness and the centralized gains of each case.
fn print_rows(results: &[CaseResult], rows: &[(String, Vec<f64>)], width: usize) {
    for (label, values) in rows {
        let unit = if label == "m10" {
            "in"
        } else if label.ends_with("_hat") {
            "-"
        } else {
            "g"
        };
        let mut line = format!("  {:<5}{unit:<3}", label);
        for v in values {
            line.push_str(&format!(" {:>w$.3}", v, w = width));
        }
        say!("{line}");
    }
    let mut line = format!("  {:<8}", "eps");
    for r in results {
        line.push_str(&format!(" {:>w$.2}", r.effectiveness_mean, w = width));
    }
    say!("{line}");
    for r in results {
        if let Some(g) = r.central_gains {
            say!(
                "  {} gains (4.111): x, y, z {:.0}, {:.0}, {:.0} N s/m; φ, θ, ψ {:.0}, {:.0}, {:.0} N m s/rad",
                r.label,
                g[0],
                g[1],
                g[2],
                g[3],
                g[4],
                g[5]
            );
        }
    }
}

/// Writes the study's settings and every case's metrics as JSON to `path`.
fn write_results(
    path: &Path,
    kind: StudyKind,
    settings: &Settings,
    results: &[CaseResult],
) -> Result<()> {
    let cases: Vec<serde_json::Value> = results.iter().map(CaseResult::to_json).collect();
    let v = serde_json::json!({"study": kind.name(), "engine": "reference", "settings": settings, "cases": cases});
    super::write_json(path, &v)
}

/// Runs `mrsim study …`.
pub fn run(study: &Study) -> Result<()> {
    let (a, kind) = (study.args(), study.kind());
    if let Some(p) = &a.radar {
        super::ensure_svg(p)?;
    }
    let settings = a.settings();
    let results = kind.run(&settings)?;
    let hats = kind.compares_shifted_modes();
    say!(
        "study `{}` on the reference model: {} disturbance, {} s at {} s steps, seed {}",
        kind.name(),
        a.disturbance.spectrum().name,
        settings.duration_s,
        settings.dt,
        settings.seed
    );
    let width = results.iter().map(|r| r.label.len()).max().unwrap_or(10).max(10);
    print_header(&results, width);
    let rows = metric_rows(&results, hats);
    print_rows(&results, &rows, width);
    let rule = models::metrics::Stiffness::WithoutPreload.describe();
    say!("  band centres of m1–m6 [Hz] per case ({rule}):");
    for r in &results {
        say!(
            "  {:<width$} {}",
            r.label,
            crate::metrics_table::centres_text(&r.mode_frequencies_hz)
        );
    }
    if let Some(path) = &a.json {
        write_results(path, kind, &settings, &results)?;
    }
    if let Some(path) = &a.radar {
        let labels: Vec<&str> = rows.iter().map(|(l, _)| l.as_str()).collect();
        let sets: Vec<(&str, Vec<f64>)> = results
            .iter()
            .enumerate()
            .map(|(i, r)| (r.label.as_str(), rows.iter().map(|(_, v)| v[i]).collect()))
            .collect();
        plot::radar(path, &format!("study: {}", kind.name()), &labels, &sets)?;
    }
    Ok(())
}
