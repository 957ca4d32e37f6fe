//! Command-line parsing and dispatch.

mod compare;
mod damper;
pub mod disturbance;
mod fit;
pub mod fmu;
mod metrics;
mod modes;
mod run;
pub mod seat;
pub mod ssp;
mod study;
mod sweep;

use clap::{Parser, Subcommand};

/// Semi-active 6-DOF MR-damper isolation suspensions: damper models, control laws and studies
/// after *Semi-Active Six Degree of Freedom Vibration Control*.
#[derive(Debug, Parser)]
#[command(name = "mrsim", version, about, long_about = None, propagate_version = true)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Co-simulate a suspension: the Rapier scene (or the reference plant) with one damper-leg
    /// FMU per leg; metrics of table 5.1, JSON and a Rerun recording.
    Run(run::RunArgs),
    /// One MR damper on a test rig under a sinusoidal stroke: force, command and actual current,
    /// energy per cycle and equivalent damping; CSV and force-loop plots.
    Damper(damper::DamperArgs),
    /// Synthesize a floor disturbance (Colored, Rep. Launch) or resample a measured record; CSV
    /// and PSD plot.
    Disturbance(disturbance::DisturbanceArgs),
    /// Performance metrics of table 5.1 from a recorded top-corner response.
    Metrics(metrics::MetricsArgs),
    /// The 1-DOF MR seat study of chapter 3: transmissibility and equivalent damping against
    /// frequency for occupants, temperatures, control and characterization temperature.
    Seat(seat::SeatArgs),
    /// Identify the lumped damper parameters (2.16) from a measured force/displacement record and
    /// write a data set.
    Fit(fit::FitArgs),
    /// The 6-DOF studies of chapter 6 on the reference model.
    #[command(subcommand)]
    Study(study::Study),
    /// Package the MR damper + leg controller (or the plant) as an FMI 2.0 or 3.0 Co-Simulation FMU.
    Fmu(fmu::FmuArgs),
    /// The whole suspension as an SSP 1.0 archive: the SuspensionPlant FMU, one MRDamperLeg FMU
    /// per damper, their connections and the experiment's parameter sets, for libcosim, FMPy and
    /// other SSP tools.
    Ssp(ssp::SspArgs),
    /// Modal analysis of a suspension configuration: frequencies, mode shapes, controllability
    /// and damper effectiveness (chapter 6), from the reference model or the Rapier scene;
    /// optionally animated in a Rerun recording.
    Modes(modes::ModesArgs),
    /// Every configuration under every control law on one disturbance, as co-simulations side
    /// by side (table 6.2's shape) with radar plots; parallel over the cores.
    Compare(compare::CompareArgs),
    /// A robustness sweep over a plan's factors (payload, temperatures, floor realizations,
    /// damper scatter, …): one co-simulation per case, parallel, resumable and shardable; the
    /// table as Parquet, its summary as JSON and box plots.
    Sweep(sweep::SweepArgs),
}

/// Runs the parsed command.
pub fn run(cli: Cli, matches: &clap::ArgMatches) -> anyhow::Result<()> {
    match cli.command {
        Command::Run(mut args) => {
            // Options given on the command line override a scenario file's values.
            let sub = matches.subcommand_matches("run").expect("the run subcommand was parsed");
            run::apply_scenario(&mut args, sub)?;
            run::run(&args)
        }
        Command::Damper(args) => damper::run(&args),
        Command::Modes(args) => modes::run(&args),
        Command::Fmu(args) => fmu::run(&args),
        Command::Ssp(args) => ssp::run(&args),
        Command::Disturbance(args) => disturbance::run(&args),
        Command::Metrics(args) => metrics::run(&args),
        Command::Seat(args) => seat::run(&args),
        Command::Fit(args) => fit::run(&args),
        Command::Study(s) => study::run(&s),
        Command::Compare(args) => compare::run(&args),
        Command::Sweep(args) => sweep::run(&args),
    }
}

/// Writes `value` as pretty JSON to `path` (`cosim::output`).
fn write_json(path: &std::path::Path, value: &impl serde::Serialize) -> anyhow::Result<()> {
    Ok(cosim::output::write_json(path, value)?)
}

/// Fails unless `path` names an SVG file: plots are written as SVG.
fn ensure_svg(path: &std::path::Path) -> anyhow::Result<()> {
    anyhow::ensure!(
        path.extension().is_some_and(|e| e == "svg"),
        "plots are written as SVG: {} must end in .svg",
        path.display()
    );
    Ok(())
}
