//! `mrsim study`: the 6-DOF studies of chapter 6 on the reference model — damper
//! configurations (tables 6.1–6.2), centralized vs decentralized control (fig. 6.8), payload and
//! temperature perturbations (tables 6.4–6.6) and the passive baseline (table 6.3).

use crate::cli::disturbance::Kind;
use crate::{config, metrics_table, plot};
use anyhow::{Context, Result, ensure};
use clap::{Args, Subcommand};
use cosim::study::{self, Case, CaseResult, Control, Settings};
use rayon::prelude::*;
use std::path::{Path, PathBuf};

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

/// The cases of a study.
pub fn cases(study: &Study) -> Result<Vec<Case>> {
    Ok(match study {
        Study::Configurations(_) => ["pyramid", "vertical", "trapezoid", "vee", "hexapod"]
            .iter()
            .map(|c| {
                let mut case = Case::new(*c, c, Control::Skyhook);
                // 6.2.3: the Hexapod's forces are scaled by 4/6 against the four-damper layouts.
                if *c == "hexapod" {
                    case.force_scale = 4.0 / 6.0;
                }
                case
            })
            .collect(),
        Study::Control(_) => vec![
            Case::new("decentralized Skyhook", "trapezoid", Control::Skyhook),
            Case::new("centralized Skyhook", "trapezoid", Control::CentralSkyhook),
        ],
        Study::Perturbations(_) => {
            let mut v = Vec::new();
            for control in [Control::Off, Control::Skyhook] {
                let name = if control == Control::Off { "Control Off" } else { "Skyhook" };
                for (label, mass, frac) in [
                    ("1200 lb, CG 1/3", 544.0, 1.0 / 3.0),
                    ("600 lb, CG 1/3", 272.0, 1.0 / 3.0),
                    ("1200 lb, CG 1/2", 544.0, 0.5),
                ] {
                    let mut c = Case::new(format!("{name}, {label}"), "trapezoid", control);
                    let inertia = config::dissertation_inertia(mass, frac)
                        .expect("the dissertation's variants");
                    c.payload = Some((mass, frac, inertia));
                    v.push(c);
                }
                for t in [0.0, 100.0] {
                    let mut c = Case::new(format!("{name}, {t} °C"), "trapezoid", control);
                    c.temperature_c = t;
                    v.push(c);
                }
            }
            v
        }
        Study::Baseline(_) => {
            // Klembczyk–Mosher (6.2.3, [47]): vertical 3.5 Hz and ζ = 0.22 adapted to this cabinet,
            // built here on the Trapezoid geometry with linear viscous dampers and stiffer springs.
            let base = config::suspension("trapezoid", 25.0)?;
            let m = base.payload.mass_kg;
            let k_springs: f64 = base
                .springs
                .iter()
                .map(|s| {
                    s.axial_n_per_m * s.axis[2].powi(2)
                        + s.lateral_n_per_m * (1.0 - s.axis[2].powi(2))
                })
                .sum();
            let wn = 2.0 * std::f64::consts::PI * 3.5;
            let scale = m * wn * wn / k_springs;
            let uz2: f64 = base.dampers.iter().map(|d| d.axis().z.powi(2)).sum();
            let c = 2.0 * 0.22 * (m * wn * wn * m).sqrt() / uz2;
            let mut k = Case::new("Klembczyk, Control Off", "trapezoid", Control::Off);
            k.spring_scale = scale;
            k.damper_override = Some(study::linear_damper(0.0, c)?);
            vec![
                k,
                Case::new("Trapezoid, Control Off", "trapezoid", Control::Off),
                Case::new("Trapezoid, Skyhook", "trapezoid", Control::Skyhook),
                Case::new("Trapezoid, SMC", "trapezoid", Control::Smc),
            ]
        }
    })
}

fn args(study: &Study) -> &StudyArgs {
    match study {
        Study::Configurations(a)
        | Study::Control(a)
        | Study::Perturbations(a)
        | Study::Baseline(a) => a,
    }
}

fn name(study: &Study) -> &'static str {
    match study {
        Study::Configurations(_) => "configurations",
        Study::Control(_) => "control",
        Study::Perturbations(_) => "perturbations",
        Study::Baseline(_) => "baseline",
    }
}

/// Runs every case of `study` (in parallel) and returns the results.
pub fn results(study: &Study) -> Result<(Settings, Vec<CaseResult>)> {
    let a = args(study);
    ensure!(a.duration.is_finite() && a.duration >= 5.0, "--duration must be at least 5 s");
    ensure!(a.dt > 0.0 && a.dt <= 5e-3, "--dt must be positive and at most 5 ms");
    let settings = Settings {
        duration_s: a.duration,
        dt: a.dt,
        seed: a.seed,
        disturbance: a.disturbance.model(),
    };
    let floor = study::floor(&settings);
    let cases = cases(study)?;
    let results = cases
        .par_iter()
        .map(|c| study::run_case(c, &settings, &floor).with_context(|| c.label.clone()))
        .collect::<Result<Vec<_>>>()?;
    Ok((settings, results))
}

/// The centralized Skyhook gain diagonal (4.111) as JSON, each key naming its unit.
pub fn central_gains_json(g: &[f64; 6]) -> serde_json::Value {
    serde_json::json!({
        "x_n_s_per_m": g[0],
        "y_n_s_per_m": g[1],
        "z_n_s_per_m": g[2],
        "phi_n_m_s_per_rad": g[3],
        "theta_n_m_s_per_rad": g[4],
        "psi_n_m_s_per_rad": g[5],
    })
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
        v.extend((7..10).map(|k| {
            (
                metrics_table::NAMES[k].0.to_string(),
                results.iter().map(|r| r.metrics.display()[k]).collect(),
            )
        }));
        v
    } else {
        (0..10)
            .map(|k| {
                (
                    metrics_table::NAMES[k].0.to_string(),
                    results.iter().map(|r| r.metrics.display()[k]).collect(),
                )
            })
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
    study: &Study,
    settings: &Settings,
    results: &[CaseResult],
) -> Result<()> {
    let cases: Vec<serde_json::Value> = results
        .iter()
        .map(|r| {
            let case = serde_json::json!({
                "label": r.label,
                "mode_frequencies_hz": r.mode_frequencies_hz,
                "effectiveness_mean": r.effectiveness_mean,
                "central_gains": r.central_gains.as_ref().map(central_gains_json),
            });
            metrics_table::with_metrics(case, &r.metrics)
        })
        .collect();
    let v = serde_json::json!({"study": name(study), "engine": "reference", "settings": settings, "cases": cases});
    super::write_json(path, &v)
}

/// Runs `mrsim study …`.
pub fn run(study: &Study) -> Result<()> {
    let a = args(study);
    if let Some(p) = &a.radar {
        super::ensure_svg(p)?;
    }
    let (settings, results) = results(study)?;
    let hats = matches!(study, Study::Perturbations(_));
    say!(
        "study `{}` on the reference model: {} disturbance, {} s at {} s steps, seed {}",
        name(study),
        a.disturbance.model().spectrum().name,
        settings.duration_s,
        settings.dt,
        settings.seed
    );
    let width = results.iter().map(|r| r.label.len()).max().unwrap_or(10).max(10);
    print_header(&results, width);
    let rows = metric_rows(&results, hats);
    print_rows(&results, &rows, width);
    if let Some(path) = &a.json {
        write_results(path, study, &settings, &results)?;
    }
    if let Some(path) = &a.radar {
        let labels: Vec<&str> = rows.iter().map(|(l, _)| l.as_str()).collect();
        let sets: Vec<(&str, Vec<f64>)> = results
            .iter()
            .enumerate()
            .map(|(i, r)| (r.label.as_str(), rows.iter().map(|(_, v)| v[i]).collect()))
            .collect();
        plot::radar(path, &format!("study: {}", name(study)), &labels, &sets)?;
    }
    Ok(())
}
