//! A co-simulation whose legs are FMUs, recorded for the Rerun viewer: the Pyramid under Skyhook
//! on the delivered Colored floor, the Rapier scene stepped with one instance per leg of the FMU
//! given (any FMI 2.0 or 3.0 Co-Simulation FMU that declares the leg interface: `mrsim fmu --out` makes
//! ours), every 10th state logged into a `.rrd`, the metrics table closing the recording.
//!
//! Run with `cargo run --example fmu_recording -- FMU OUT.rrd [SECONDS]`
//! (default 5 s), then `rerun OUT.rrd`.

use anyhow::{Context, Result};
use cosim::observers::Recording;
use cosim::plant::Engine;
use cosim::run::Legs;
use cosim::study::Control;
use cosim::{CoSim, Scenario};
use models::signals::{DisturbanceKind, synthesize};
use std::path::PathBuf;

fn main() -> Result<()> {
    // The FMUs' own messages in the errors that report their failures.
    cosim::legs::fmu_log::install();
    let mut args = std::env::args().skip(1);
    let usage = "usage: fmu_recording FMU OUT.rrd [SECONDS]";
    let fmu = PathBuf::from(args.next().context(usage)?);
    let rrd = PathBuf::from(args.next().context(usage)?);
    let seconds: f64 = args.next().map_or(Ok(5.0), |s| s.parse()).context(usage)?;
    let floor = synthesize(&DisturbanceKind::ColoredDelivered.spectrum(), seconds, 1e-3, 1);
    let scenario = Scenario::new("pyramid", Control::Skyhook)?;
    let sus = &scenario.suspension;
    let mut recorder = viewer::RunRecorder::create(&rrd, &cosim::observers::layout(sus)?)?;
    let sim = CoSim::builder(&scenario)
        .legs(Legs::Fmu(&fmu))
        .engine(Engine::Scene)
        .floor(&floor)
        .build()?;
    let outcome = sim.run(&mut Recording::new(&mut recorder, 10))?;
    let m = outcome.metrics.display();
    let table = format!(
        "| metric | value |\n|---|---|\n| m1 [g] | {:.3} |\n| m8 [g] | {:.3} |\n| m10 [in] | {:.2} |\n",
        m[0], m[7], m[9]
    );
    recorder.log_spectra(&outcome.record.spectra(floor.dt, &outcome.mode_frequencies))?;
    let written = recorder.finish(&table)?;
    println!(
        "{}: {} steps through {} legs of {}; m8 {:.3} g, {} limit events",
        written.display(),
        sim.steps(),
        sus.dampers.len(),
        fmu.display(),
        m[7],
        outcome.events.len()
    );
    Ok(())
}
