//! `xtask`: mrsim's developer tools, apart from the user's `mrsim` — the validation report that
//! regenerates (or checks) docs/validation.md, and the benchmarks measured side by side.
//!
//! Run after a workspace build, from the repository root: `target/debug/xtask report --check`,
//! `scripts/bench` (which runs `xtask bench`).

/// Prints a line to standard output, ignoring a closed pipe (`xtask … | head`).
macro_rules! say {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stdout(), $($arg)*);
    }};
}

mod bench;
mod report;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// mrsim's developer tools: the validation report and the benchmarks.
#[derive(Debug, Parser)]
#[command(name = "xtask", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Regenerate docs/validation.md from the studies: the dissertation's tables beside ours,
    /// with every difference explained (`--check` compares instead of writing).
    Report(report::ReportArgs),
    /// Speed figures measured side by side: the default experiment as `mrsim run` makes it (with
    /// its breakdown), FMU steps from Rust and fmpy, the fmpy-driven co-simulation, Drake, the
    /// seat sweep against SciPy, leg-count scaling, sweep throughput and the SSP tools.
    Bench(bench::BenchArgs),
}

fn main() -> ExitCode {
    // FMUs log why a call failed; their messages go into the errors that report the failure.
    cosim::legs::fmu_log::install();
    let result = match Cli::parse().command {
        Command::Report(a) => report::run(&a),
        Command::Bench(a) => bench::run(&a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            eprintln!("error: {err:#}");
            ExitCode::FAILURE
        }
    }
}

/// Writes `value` as pretty JSON to `path` (`cosim::output`).
fn write_json(path: &std::path::Path, value: &impl serde::Serialize) -> anyhow::Result<()> {
    Ok(cosim::output::write_json(path, value)?)
}
