//! `mrsim`: the command-line interface of the mrsim toolkit.
//!
//! Each subcommand lives in its own module under `cli/`; `mrsim --help` lists them.

mod cli;
mod config;
mod plot;

use clap::Parser;
use std::process::ExitCode;

fn main() -> ExitCode {
    let args = cli::Cli::parse();
    match cli::run(args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            eprintln!("error: {err:#}");
            ExitCode::FAILURE
        }
    }
}
