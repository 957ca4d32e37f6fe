//! A scene's state, copied (`Clone`) or written out and laid onto a newly built scene
//! (`state`/`set_state`), steps on exactly as the original does: the two paths an FMU state
//! takes must agree bit for bit with never having been saved.

mod common;

use common::zero_field_forces;
use models::damper::LumpedDamper;
use models::signals::{DisturbanceKind, FloorRecord, synthesize};
use scene::{LegChain, Scene, SceneOptions};

fn setup() -> (models::suspension::Suspension, Vec<LumpedDamper>, Vec<f64>) {
    common::setup("pyramid")
}

/// One step with the zero-field dampers at the scene's own strokes, and every reading after it.
fn step(scene: &mut Scene, dampers: &[LumpedDamper], floor: &FloorRecord) -> Vec<u64> {
    let forces = zero_field_forces(scene, dampers);
    scene.step(&forces, floor, 1e-3).unwrap();
    let mut bits: Vec<u64> = scene.velocity().iter().map(|v| v.to_bits()).collect();
    for i in 0..scene.leg_count() {
        let r = scene.leg_reading(i);
        bits.extend(
            [r.stroke_m, r.stroke_velocity_mps, r.stroke_acceleration_mps2].map(f64::to_bits),
        );
    }
    bits
}

#[test]
fn a_copied_or_relaid_state_steps_on_bit_for_bit() {
    let (sus, dampers, rest) = setup();
    let floor = synthesize(&DisturbanceKind::Colored.spectrum(), 2.0, 1e-3, 3);
    for chain in [LegChain::Strut, LegChain::ImpulseJoints] {
        let options = SceneOptions { leg_chain: chain, ..SceneOptions::default() };
        let mut scene = Scene::new(&sus, &rest, options).unwrap();
        scene.start_on(&floor);
        for _ in 0..300 {
            step(&mut scene, &dampers, &floor);
        }
        let mut copy = scene.clone();
        let mut relaid = Scene::new(&sus, &rest, options).unwrap();
        relaid.set_state(&scene.state().unwrap()).unwrap();
        assert_eq!(relaid.state().unwrap(), scene.state().unwrap(), "{chain:?}");
        for k in 0..300 {
            let original = step(&mut scene, &dampers, &floor);
            assert_eq!(step(&mut copy, &dampers, &floor), original, "{chain:?} copy, step {k}");
            assert_eq!(step(&mut relaid, &dampers, &floor), original, "{chain:?} relaid, step {k}");
        }
    }
}

/// A state of the wrong length, with a NaN or with a rotation that is not a unit quaternion is
/// refused before it touches a body; a multibody chain refuses to give one.
#[test]
fn a_forged_state_is_refused() {
    let (sus, _, rest) = setup();
    let mut scene = Scene::new(&sus, &rest, SceneOptions::default()).unwrap();
    let good = scene.state().unwrap();
    let mut nan = good.clone();
    nan[5] = f64::NAN;
    let mut skew = good.clone();
    // The cabinet's rotation: after the scalars (18 and one per leg) and the floor's pose.
    let first_rotation = 18 + 4 + 7 + 3;
    skew[first_rotation] += 0.5;
    for (what, bad) in [("short", good[1..].to_vec()), ("NaN", nan), ("rotation", skew)] {
        let e = scene.set_state(&bad).expect_err(what);
        assert!(e.to_string().contains("scene state"), "{what}: {e}");
    }
    assert_eq!(scene.state().unwrap(), good, "a refused state changed the scene");
    let options = SceneOptions { leg_chain: LegChain::Multibody, ..SceneOptions::default() };
    let multibody = Scene::new(&sus, &rest, options).unwrap();
    assert!(multibody.state().unwrap_err().to_string().contains("multibody"));
}
