//! `xtask bench`'s rollback figure: the SuspensionPlant FMU on the Rapier scene stepped plainly,
//! against a master that rolls back every step (fmi2GetFMUstate, fmi2DoStep, fmi2SetFMUstate,
//! fmi2DoStep again — what a master with step rejection does at worst), through the instance's
//! FMI calls in process (the C API adds the same pointer checks to both), side by side.

use anyhow::{Result, anyhow};
use fmi_export::guard;
use plant_fmu::instance::Instance;
use plant_fmu::variables::{BODY_OUTPUTS, leg_force_vr, vr};
use serde_json::json;
use std::time::Instant;

/// Wall times [s] of the same communication steps, plain and rolled back every step.
#[derive(Debug, Clone, Copy)]
pub struct RollbackFigures {
    /// Steps timed.
    pub steps: usize,
    /// Plain stepping.
    pub plain_s: f64,
    /// Get state, step, set state, step again, per step.
    pub rollback_s: f64,
}

fn ready() -> Result<Instance> {
    let fmi = |e: fmi_export::FmiError| anyhow!("the plant FMU: {}", e.message);
    let mut inst = Instance::new("bench".into(), None);
    guard::setup_experiment(&mut inst, 0.0).map_err(fmi)?;
    guard::enter_initialization(&mut inst).map_err(fmi)?;
    guard::set_real(&mut inst, vr::DURATION, 10.0).map_err(fmi)?;
    guard::exit_initialization(&mut inst).map_err(fmi)?;
    Ok(inst)
}

/// Wall time [s] of `steps` of 1 ms, rolled back every step or not, and the body outputs at the
/// end.
fn timed(steps: usize, rollback: bool) -> Result<(f64, Vec<f64>)> {
    let fmi = |e: fmi_export::FmiError| anyhow!("the plant FMU: {}", e.message);
    let mut inst = ready()?;
    let h = 1e-3;
    let start = Instant::now();
    for k in 0..steps {
        let t = k as f64 * h;
        for n in 1..=4 {
            guard::set_real(&mut inst, leg_force_vr(n), 200.0 * (t * 9.0 + n as f64).sin())
                .map_err(fmi)?;
        }
        if rollback {
            let state = guard::snapshot(&inst).map_err(fmi)?;
            guard::do_step(&mut inst, t, h).map_err(fmi)?;
            guard::restore(&mut inst, &state).map_err(fmi)?;
        }
        guard::do_step(&mut inst, t, h).map_err(fmi)?;
    }
    let wall_s = start.elapsed().as_secs_f64();
    let outputs: Vec<u32> = (vr::BODY..).take(BODY_OUTPUTS.len()).collect();
    let mut values = vec![0.0; outputs.len()];
    guard::get_reals(&mut inst, &outputs, &mut values).map_err(fmi)?;
    Ok((wall_s, values))
}

/// Times `steps` of 1 ms both ways; both must end in the same outputs, bit for bit.
pub fn measure(steps: usize) -> Result<RollbackFigures> {
    let (plain_s, plain) = timed(steps, false)?;
    let (rollback_s, rolled) = timed(steps, true)?;
    anyhow::ensure!(
        plain == rolled,
        "the rolled-back run ended elsewhere: {rolled:?} against {plain:?}"
    );
    Ok(RollbackFigures { steps, plain_s, rollback_s })
}

impl RollbackFigures {
    /// Prints the figures as a line of `xtask bench`.
    pub fn print(&self) {
        say!(
            "  plant FMU rolled back every step: {:.1} µs per step against {:.1} µs plain ({:.2}×; the floor is 2×, each step taken twice)",
            self.rollback_s / self.steps as f64 * 1e6,
            self.plain_s / self.steps as f64 * 1e6,
            self.rollback_s / self.plain_s
        );
    }

    /// The figures as JSON (keys name their unit).
    pub fn json(&self) -> serde_json::Value {
        json!({
            "steps": self.steps,
            "plain_wall_s": self.plain_s,
            "rollback_every_step_wall_s": self.rollback_s,
            "rollback_vs_plain_ratio": self.rollback_s / self.plain_s,
        })
    }
}

#[cfg(test)]
mod tests {
    /// Rolling back every step and taking it again is stepping once: the outputs agree bit
    /// for bit (`measure` checks it).
    #[test]
    fn rolling_back_every_step_ends_where_plain_stepping_does() {
        let figures = super::measure(300).unwrap();
        println!("rollback / plain: {:.2}", figures.rollback_s / figures.plain_s);
    }
}
