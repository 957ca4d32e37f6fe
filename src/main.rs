//! `mrsim`: the command-line interface of the mrsim toolkit.
//!
//! Each subcommand lives in its own module under `cli/`; `mrsim --help` lists them.

/// Prints a line to standard output, ignoring a closed pipe (`mrsim … | head`): output files
/// are still written and the command still succeeds.
macro_rules! say {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stdout(), $($arg)*);
    }};
}

mod cli;
mod config;
mod floor;
mod metrics_table;

use clap::{CommandFactory, FromArgMatches};
use std::process::ExitCode;

fn main() -> ExitCode {
    // FMUs log why a call failed; their messages go into the errors that report the failure.
    cosim::legs::fmu_log::install();
    let matches = cli::Cli::command().get_matches();
    let args = cli::Cli::from_arg_matches(&matches).unwrap_or_else(|e| e.exit());
    match cli::run(args, &matches) {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            eprintln!("error: {err:#}");
            ExitCode::FAILURE
        }
    }
}
