//! A leg with its IC box (models::control::ic_box): the command held between the box's samples,
//! determinism under its seed, and its snapshot.

use models::control::ic_box::{IcBoxSpec, Sensing, SensingSettings};
use models::control::{ControlMode, Skyhook};
use models::leg::{DamperLeg, LegConfig, LegInputs};
use models::units::G;

const H: f64 = 1e-3;

fn leg(sensing: Sensing) -> DamperLeg {
    let mode = ControlMode::Skyhook(Skyhook::default());
    DamperLeg::new(LegConfig { sensing, ..LegConfig::with_defaults(mode).unwrap() }).unwrap()
}

/// A leg stroking at 2 Hz under an upper attachment moving at 1.3 Hz, as an accelerometer reads it.
fn inputs(t: f64) -> LegInputs {
    let (w, wz) = (2.0 * std::f64::consts::PI * 2.0, 2.0 * std::f64::consts::PI * 1.3);
    LegInputs {
        stroke_m: -0.0762 + 0.006 * (w * t).sin(),
        stroke_velocity_mps: 0.006 * w * (w * t).cos(),
        stroke_acceleration_mps2: -0.006 * w * w * (w * t).sin(),
        upper_velocity_z_mps: 0.05 * (wz * t).sin(),
        temperature_c: 25.0,
        accel_body_mps2: [0.0, 0.0, G + 0.05 * wz * (wz * t).cos()],
        ..Default::default()
    }
}

fn commands(leg: &mut DamperLeg, steps: usize) -> Vec<f64> {
    (0..steps)
        .map(|k| {
            leg.step(&inputs(k as f64 * H), H).unwrap();
            leg.state().current_cmd_a
        })
        .collect()
}

/// At 250 Hz and 1 ms steps the box decides every fourth step and holds its command between
/// (the microcontroller's sample-and-hold), on the converter's grid of φ_max / 4096.
#[test]
fn the_command_is_held_between_samples() {
    let spec = IcBoxSpec { sample_rate_hz: 250.0, ..IcBoxSpec::datasheet(0.1524) };
    let c = commands(&mut leg(Sensing::IcBox(spec)), 400);
    for k in 0..400 {
        if k % 4 != 0 {
            assert_eq!(c[k], c[k - 1], "step {k} holds the command of step {}", k - k % 4);
        }
        let levels = c[k] / (2.5 / 4096.0);
        assert!((levels - levels.round()).abs() < 1e-9, "{} A is off the converter's grid", c[k]);
    }
    assert!(c.iter().any(|&a| a > 0.1), "the law commands current");
}

/// The same seed gives the same run bit for bit, another seed another; ideal sensing ignores the
/// accelerometer.
#[test]
fn the_box_is_deterministic_under_its_seed() {
    let ic_box = |seed| SensingSettings { seed, ..SensingSettings::ic_box() }.for_leg(0.1524, 0);
    let a = commands(&mut leg(ic_box(1)), 2000);
    assert_eq!(a, commands(&mut leg(ic_box(1)), 2000));
    assert_ne!(a, commands(&mut leg(ic_box(2)), 2000));
    assert_ne!(a, commands(&mut leg(Sensing::Ideal), 2000), "the box is not ideal sensing");
}

/// A leg's state taken mid-run and laid back continues the run bit for bit, the box's clock,
/// estimator and noise stream included.
#[test]
fn a_restored_leg_continues_its_run() {
    let sensing = SensingSettings { sample_rate_hz: 300.0, ..SensingSettings::ic_box() };
    let mut straight = leg(sensing.for_leg(0.1524, 0));
    let a = commands(&mut straight, 1000);
    let mut resumed = leg(sensing.for_leg(0.1524, 0));
    commands(&mut resumed, 500);
    let saved = resumed.state();
    let json = serde_json::to_string(&saved).unwrap();
    for k in 500..700 {
        resumed.step(&inputs(k as f64 * H + 1.0), H).unwrap();
    }
    let mut fresh = leg(sensing.for_leg(0.1524, 0));
    fresh.set_state(serde_json::from_str(&json).unwrap());
    let b: Vec<f64> = (500..1000)
        .map(|k| {
            fresh.step(&inputs(k as f64 * H), H).unwrap();
            fresh.state().current_cmd_a
        })
        .collect();
    assert_eq!(a[500..], b[..]);
}
