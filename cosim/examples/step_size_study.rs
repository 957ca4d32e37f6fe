//! The step-size study behind the scene's leg formulation (issue 18): the default experiment
//! (Pyramid, Skyhook, the delivered Colored floor, legs in process) on the Rapier scene with
//! the legs as cylinder–rod chains (12 joint rows each) and as rigid struts (6 rows), each at
//! 1, 0.5 and 0.25 ms. The floor is one record, synthesized at 1 ms and resampled (as `mrsim run
//! --record` resamples), so only the step and the formulation change. Prints m1–m10 and each
//! one's difference from the chain at 0.25 ms: the chain's own error at 1 ms is the yardstick
//! for the strut's change.
//!
//! Run from the repository root: `cargo run -p mrsim-cosim --example step_size_study [SECONDS]`
//! (default 60).

use anyhow::Result;
use cosim::study::Control;
use cosim::{CoSim, Scenario};
use models::signals::{DisturbanceKind, FloorRecord, RecordQuantity, synthesize};
use scene::{LegChain, SceneOptions};

/// The 1 ms record resampled to `dt` from its displacement.
fn resampled(floor: &FloorRecord, dt: f64) -> Result<FloorRecord> {
    let times: Vec<f64> = (0..floor.len()).map(|k| k as f64 * floor.dt).collect();
    let values: Vec<[f64; 3]> =
        (0..floor.len()).map(|k| std::array::from_fn(|a| floor.disp[a][k])).collect();
    let columns = ["disp_x_m", "disp_y_m", "disp_z_m"];
    Ok(FloorRecord::from_samples(&times, &values, RecordQuantity::Displacement, dt, columns)?)
}

fn main() -> Result<()> {
    let seconds: f64 = std::env::args().nth(1).map_or(Ok(60.0), |s| s.parse())?;
    let base = synthesize(&DisturbanceKind::ColoredDelivered.spectrum(), seconds, 1e-3, 1);
    let scenario = Scenario::new("pyramid", Control::Skyhook)?;
    let mut rows = Vec::new();
    for (name, chain) in [("chain", LegChain::ImpulseJoints), ("strut", LegChain::Strut)] {
        for dt in [1e-3, 5e-4, 2.5e-4] {
            let floor = resampled(&base, dt)?;
            let options = SceneOptions { leg_chain: chain, ..SceneOptions::default() };
            let sim = CoSim::builder(&scenario)
                .scene_options(options)
                .floor(&floor)
                .duration(floor.duration())
                .build()?;
            let metrics = sim.run(&mut ())?.metrics.m;
            rows.push((format!("{name} {:.2} ms", dt * 1e3), metrics));
        }
    }
    let reference = rows[2].1;
    print!("{:>6}", "");
    for (name, _) in &rows {
        print!("{name:>16}");
    }
    println!();
    for k in 0..10 {
        print!("{:>6}", format!("m{}", k + 1));
        for (_, m) in &rows {
            print!("{:>9.4} {:>+5.2}%", m[k], 100.0 * (m[k] / reference[k] - 1.0));
        }
        println!();
    }
    println!("(SI units; the percentage is against the chain at 0.25 ms)");
    Ok(())
}
