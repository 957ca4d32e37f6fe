//! An SSP archive run through `cosim::ssp` from Rust, as `mrsim run --ssp` runs it: its
//! components with their parameter sets, its connections, and the table 5.1 metrics of its
//! default experiment (our master: the connections in SSD order, then every component steps).
//!
//! Run from the repository root: `cargo run --example ssp_master -- out/suspension.ssp` (write
//! the archive with `mrsim ssp --out out/suspension.ssp`).

use anyhow::{Context, Result};
use cosim::ssp::{SspArchive, run_archive};

fn main() -> Result<()> {
    // The FMUs' own messages in the errors that report their failures.
    cosim::legs::fmu_log::install();
    let path = std::env::args().nth(1).context("usage: ssp_master PATH.ssp")?;
    let path = std::path::Path::new(&path);
    let archive = SspArchive::open(path)?;
    let system = &archive.system;
    println!(
        "{}: {} components, {} connections, {} s at {} s",
        system.name,
        system.components.len(),
        system.connections.len(),
        system.stop_time_s,
        system.step_s
    );
    for c in &system.components {
        println!("  {} ({}): {} parameters", c.name, c.source, c.parameters.len());
    }
    let outcome = run_archive(path)?;
    let m = outcome.metrics.display();
    println!(
        "{} steps: m1 {:.3} g, m5 {:.3} g, m7 {:.3} g, m8 {:.3} g, m10 {:.2} in",
        outcome.steps, m[0], m[4], m[6], m[7], m[9]
    );
    Ok(())
}
