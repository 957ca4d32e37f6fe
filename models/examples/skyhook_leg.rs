//! A decentralized Skyhook leg controller (4.64–4.65) driving the gse damper through the inverse
//! model (4.53–4.56) and the coil lag (4.42), on a rig stroking 0.25 in at 2 Hz.
//!
//! Run with `cargo run -p mrsim-models --example skyhook_leg`.

use models::control::{ControlMode, LegController, Skyhook, sensors::LegSignals};
use models::damper::{CoilLag, DamperDataSet, LumpedDamper, StrokeState};
use std::f64::consts::PI;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let gse = DamperDataSet::builtin("gse")?;
    let q_star = -0.5 * gse.stroke_m;
    let plant = LumpedDamper::new(gse.model_at(25.0)?, q_star);
    let model = LumpedDamper::new(gse.model_at(50.0)?, q_star);
    let mut leg =
        LegController::new(ControlMode::Skyhook(Skyhook::default()), model, gse.phi_max_a);
    let mut lag = CoilLag::new(gse.coil_lag_s, 0.0);
    let (amp, omega, dt) = (0.00635, 2.0 * PI * 2.0, 1e-3);
    println!(
        "time_s  stroke_velocity_mps  desired_force_n  current_cmd_a  current_a  force_on_body_n"
    );
    for k in 0..=500 {
        let t = k as f64 * dt;
        let v = amp * omega * (omega * t).cos();
        let s = StrokeState { q: q_star + amp * (omega * t).sin(), q_dot: v, q_ddot: 0.0 };
        let cmd = leg.command(&LegSignals { stroke: s, vel_z_mps: v, disp_z_m: 0.0 }, 0.0);
        let force = plant.force_on_body(&s, lag.current());
        if k % 50 == 0 {
            println!(
                "{t:6.3}  {v:19.4}  {:15.1}  {:13.3}  {:9.3}  {force:15.1}",
                cmd.desired_force_n.unwrap_or(0.0),
                cmd.current_cmd_a,
                lag.current()
            );
        }
        lag.step(cmd.current_cmd_a, dt);
    }
    Ok(())
}
