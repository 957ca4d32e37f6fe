//! A co-simulation from Rust through the library: the Pyramid under Skyhook on the Colored floor
//! as the shake table delivered it, on both plants, with the legs in process, reporting progress
//! to an observer and printing the metrics of table 5.1.
//!
//! Run with `cargo run --example pyramid_cosim [SECONDS]` (default 10 s).

use anyhow::Result;
use cosim::plant::Engine;
use cosim::run::Legs;
use cosim::study::Control;
use cosim::{CoSim, Observer, Scenario};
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
            CoSim::builder(&scenario).legs(Legs::InProcess).plant(engine).floor(&floor).build()?;
        let mut progress = Progress { dt, steps_seen: 0 };
        let outcome = sim.run(&mut progress)?;
        anyhow::ensure!(progress.steps_seen == sim.steps(), "the observer missed steps");
        let m = outcome.metrics.display();
        println!(
            "  m1 {:.3} g, m5 {:.3} g, m7 {:.3} g, m8 {:.3} g, m10 {:.2} in; {} limit events",
            m[0],
            m[4],
            m[6],
            m[7],
            m[9],
            outcome.events.len()
        );
    }
    Ok(())
}
