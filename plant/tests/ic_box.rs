//! The plants' accelerometer readings against their own velocities, through an IC box that
//! measures exactly (models::control::ic_box): what separates IC-box sensing from ideal sensing
//! once noise, range, converters, the high-pass and the sample rate are taken away.

use models::control::ControlMode;
use models::control::ic_box::{IcBox, IcBoxSpec};
use models::leg::{DamperLeg, LegConfig};
use models::signals::{DisturbanceKind, synthesize};
use plant::engine::{Engine, make_plant};

/// The largest error of the exact box's ż and q̇ against the plant's over `seconds` at step
/// `dt`, the legs passive (Control Off), and the largest |ż| and |q̇|.
fn errors(engine: Engine, seconds: f64, dt: f64, highpass_hz: f64) -> ([f64; 2], [f64; 2]) {
    let scenario = plant::Scenario::new("pyramid", plant::Control::Off).unwrap();
    let floor = synthesize(&DisturbanceKind::ColoredDelivered.spectrum(), seconds + 1.0, dt, 1);
    let mut p = make_plant(engine, &scenario, scene::SceneOptions::default()).unwrap();
    p.start_on(&floor);
    let legs = scenario.suspension.dampers.len();
    let mut boxes: Vec<IcBox> = (0..legs)
        .map(|_| IcBox::new(IcBoxSpec { highpass_hz, ..IcBoxSpec::exact(1.0 / dt) }))
        .collect();
    let off = LegConfig::with_defaults(ControlMode::Off).unwrap();
    let mut dampers: Vec<DamperLeg> =
        (0..legs).map(|_| DamperLeg::new(off.clone()).unwrap()).collect();
    let (mut worst, mut peak) = ([0.0f64; 2], [0.0f64; 2]);
    let mut inputs = Vec::new();
    for k in 0..(seconds / dt).round() as usize {
        p.all_leg_inputs(legs, &floor, 25.0, &mut inputs);
        for (b, u) in boxes.iter_mut().zip(&inputs) {
            let s = b.sample(u);
            if k > 0 {
                worst[0] = worst[0].max((s.vel_z_mps - u.upper_velocity_z_mps).abs());
                worst[1] = worst[1].max((s.stroke.q_dot - u.stroke_velocity_mps).abs());
            }
            peak[0] = peak[0].max(u.upper_velocity_z_mps.abs());
            peak[1] = peak[1].max(u.stroke_velocity_mps.abs());
        }
        let mut forces = Vec::with_capacity(legs);
        for (leg, u) in dampers.iter_mut().zip(&inputs) {
            forces.push(leg.outputs(u).unwrap().force_n);
            leg.step(u, dt).unwrap();
        }
        p.step(&forces, &floor, dt).unwrap();
    }
    (worst, peak)
}

/// On the reference plant (first order in the angles, 4.41) the accelerometer's reading is the
/// derivative of the ideal ż, and an exact box differs from ideal sensing by its discretization
/// alone: first order in the step, halving with it. The integral's error comes from the legs'
/// forces held over each step (the sampled acceleration jumps at each communication point), the
/// difference's from the backward difference lagging by half a step (h/2 · q̈).
#[test]
fn an_exact_box_on_the_reference_plant_differs_by_its_discretization() {
    let (coarse, peak) = errors(Engine::Reference, 10.0, 1e-3, 0.0);
    let (fine, _) = errors(Engine::Reference, 10.0, 5e-4, 0.0);
    for k in 0..2 {
        let ratio = fine[k] / coarse[k];
        assert!((0.4..0.6).contains(&ratio), "signal {k}: {} → {} (×{ratio})", coarse[k], fine[k]);
        assert!(coarse[k] < 0.02 * peak[k], "signal {k}: {} of {}", coarse[k], peak[k]);
    }
}

/// In the scene the cabinet's axes turn, and the integral of the body-axis acceleration is not
/// the body-axis velocity (d/dt ᴮv = ᴮa − ω × ᴮv), nor is gravity's share of the reading exactly
/// g (g cos θ): an exact box's ż drifts by those terms' means whatever the step — the drift
/// 4.3.2 warns of, which the high-pass is for. The stroke's difference still converges.
#[test]
fn in_the_scene_the_integral_drifts_and_the_highpass_holds_it() {
    let (coarse, peak) = errors(Engine::Scene, 10.0, 1e-3, 0.0);
    let (fine, _) = errors(Engine::Scene, 10.0, 5e-4, 0.0);
    let ratio = fine[1] / coarse[1];
    assert!((0.4..0.6).contains(&ratio), "q̇: {} → {} (×{ratio})", coarse[1], fine[1]);
    assert!(coarse[1] < 1e-3 * peak[1], "q̇: {} of {}", coarse[1], peak[1]);
    assert!(
        fine[0] / coarse[0] > 0.9,
        "ż's drift does not shrink with the step: {coarse:?} {fine:?}"
    );
    assert!(coarse[0] > 0.1 * peak[0], "ż drifts: {} of {}", coarse[0], peak[0]);
    let (held, _) = errors(Engine::Scene, 10.0, 1e-3, models::control::ic_box::HIGHPASS_HZ);
    assert!(
        held[0] < 0.5 * coarse[0],
        "the high-pass holds the drift: {} against {}",
        held[0],
        coarse[0]
    );
}
