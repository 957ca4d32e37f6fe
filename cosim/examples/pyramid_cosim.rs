//! A co-simulation from Rust through the library: the Pyramid under Skyhook on the Colored floor
//! as the shake table delivered it, on both plants, with the legs in process, reporting progress
//! to an observer and printing the metrics of table 5.1; then the scene once more, stepped by
//! this program itself (`CoSim::start`), which must give the same metrics to the bit.
//!
//! Run with `cargo run --example pyramid_cosim [SECONDS]` (default 10 s).

use anyhow::Result;
use cosim::prelude::*;
use models::signals::{DisturbanceKind, synthesize};

/// Counts the steps it is told about and prints a line every simulated second.
struct Progress {
    dt: f64,
    steps_seen: usize,
}

impl Observer for Progress {
    fn progress(&mut self, step: usize, steps: usize) {
        self.steps_seen += 1;
        let per_second = (1.0 / self.dt).round() as usize;
        if (step + 1).is_multiple_of(per_second) {
            println!("  {:>4.0} s of {:.0} s", (step + 1) as f64 * self.dt, steps as f64 * self.dt);
        }
    }
}

fn main() -> Result<()> {
    let seconds: f64 = std::env::args().nth(1).map_or(Ok(10.0), |s| s.parse())?;
    let dt = 1e-3;
    let floor = synthesize(&DisturbanceKind::ColoredDelivered.spectrum(), seconds, dt, 1);
    let scenario = Scenario::new("pyramid", Control::Skyhook)?;
    for engine in [Engine::Scene, Engine::Reference] {
        println!("{engine:?}:");
        let sim =
            CoSim::builder(&scenario).legs(Legs::InProcess).engine(engine).floor(&floor).build()?;
        let mut progress = Progress { dt, steps_seen: 0 };
        let outcome = sim.run(&mut progress)?;
        anyhow::ensure!(progress.steps_seen == sim.steps(), "the observer missed steps");
        let m = &outcome.metrics;
        println!(
            "  m1 {:.3} g, m5 {:.3} g, m7 {:.3} g, m8 {:.3} g, m10 {:.2} in; {} limit events",
            m.shown(Metric::M1),
            m.shown(Metric::M5),
            m.shown(Metric::M7),
            m.shown(Metric::M8),
            m.shown(Metric::M10),
            outcome.events.len()
        );
        if engine == Engine::Scene {
            let stepped = step_by_hand(&sim)?;
            anyhow::ensure!(stepped.metrics == outcome.metrics, "stepping by hand differs");
            println!("  stepped by hand: the same metrics to the bit");
        }
    }
    Ok(())
}

/// The co-simulation stepped one communication step at a time, counting the limit events.
fn step_by_hand(sim: &CoSim) -> Result<RunOutcome> {
    let mut running = sim.start()?;
    let mut events = 0;
    while running.taken() < running.steps() {
        events += running.step()?.events.len();
    }
    let outcome = running.finish();
    anyhow::ensure!(events == outcome.events.len(), "an event was missed");
    Ok(outcome)
}
