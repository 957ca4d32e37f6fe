//! The plant FMU's state machine, physics at the start, and state restore.

use super::*;
use fmi_export::guard;
use models::leg::defaults;

fn resources() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../urdf")
}

/// An initialized instance on the reference engine (fast) with a short floor.
fn ready(engine: &str) -> Instance {
    let mut inst = Instance::new("plant".into(), Some(resources()));
    guard::setup_experiment(&mut inst, 0.0).unwrap();
    guard::enter_initialization(&mut inst).unwrap();
    guard::set_string(&mut inst, vr::ENGINE, engine).unwrap();
    guard::set_real(&mut inst, vr::DURATION, 2.0).unwrap();
    guard::exit_initialization(&mut inst).unwrap();
    inst
}

fn reals(inst: &mut Instance, vrs: &[u32]) -> Vec<f64> {
    let mut v = vec![0.0; vrs.len()];
    guard::get_reals(inst, vrs, &mut v).unwrap();
    v
}

/// Every leg-signal and body output.
fn all_outputs() -> Vec<u32> {
    variables::interface()
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output && matches!(v.kind, Kind::Real { .. }))
        .map(|v| v.vr)
        .collect()
}

/// Statics (4.41 with the springs' preload): the plant starts at equilibrium, so every leg of the
/// Pyramid reads its static stroke q* with no motion, and the legs beyond the configuration's
/// four read zero.
#[test]
fn the_plant_starts_at_equilibrium() {
    for engine in ["reference", "scene"] {
        let mut inst = ready(engine);
        assert_eq!(guard::get_integer(&mut inst, vr::LEG_COUNT).unwrap(), 4);
        for n in 1..=MAX_LEGS {
            let base = variables::leg_force_vr(n);
            let v = reals(&mut inst, &[base + 1, base + 2, base + 6]);
            if n <= 4 {
                assert!((v[0] - defaults::Q_STAR_M).abs() < 1e-6, "{engine} leg {n}: {v:?}");
                assert!(v[1].abs() < 1e-9, "{engine} leg {n}: {v:?}");
                assert_eq!(v[2], defaults::TEMPERATURE_C);
            } else {
                assert_eq!(v, [0.0; 3], "leg {n}");
            }
        }
    }
}

/// fmi2GetFMUstate / fmi2SetFMUstate and their serialization: restoring a state taken mid-run and
/// stepping on with the same forces reproduces the run bit for bit.
#[test]
fn a_restored_state_continues_bit_for_bit() {
    let mut inst = ready("reference");
    let outputs = all_outputs();
    let force = |k: usize| 300.0 * (k as f64 * 0.05).sin();
    let step = |inst: &mut Instance, k: usize| {
        for n in 1..=4 {
            guard::set_real(inst, variables::leg_force_vr(n), force(k + n)).unwrap();
        }
        guard::do_step(inst, k as f64 * 1e-3, 1e-3).unwrap();
    };
    for k in 0..100 {
        step(&mut inst, k);
    }
    let saved =
        Instance::deserialize(&Instance::serialize(&guard::snapshot(&inst).unwrap())).unwrap();
    for k in 100..200 {
        step(&mut inst, k);
    }
    let first = reals(&mut inst, &outputs);
    guard::restore(&mut inst, &saved).unwrap();
    assert_eq!(inst.time(), 0.1);
    for k in 100..200 {
        step(&mut inst, k);
    }
    assert_eq!(reals(&mut inst, &outputs), first);
    assert!(first.iter().any(|v| *v != 0.0));
}

/// Misuse is an error naming the problem: a parameter after initialization, NaN on an input, a
/// step past the floor's end, an unknown configuration, an output set.
#[test]
fn misuse_is_named() {
    let mut inst = ready("reference");
    let e = guard::set_real(&mut inst, vr::MASS, 300.0).unwrap_err();
    assert!(e.message.contains("not allowed in state StepComplete"), "{}", e.message);
    let e = guard::set_real(&mut inst, variables::leg_force_vr(1), f64::NAN).unwrap_err();
    assert!(e.message.contains("leg1_damper_force_n") && e.message.contains("not a finite"));
    let e = guard::set_real(&mut inst, vr::BODY, 1.0).unwrap_err();
    assert!(e.message.contains("is an output"), "{}", e.message);
    let e = guard::do_step(&mut inst, 0.0, 2.5).unwrap_err();
    assert!(e.message.contains("past the floor's end"), "{}", e.message);

    let mut bad = Instance::new("plant".into(), None);
    guard::setup_experiment(&mut bad, 0.0).unwrap();
    guard::enter_initialization(&mut bad).unwrap();
    guard::set_string(&mut bad, vr::CONFIG, "tripod").unwrap();
    let e = guard::exit_initialization(&mut bad).unwrap_err();
    assert!(e.message.contains("tripod") && e.message.contains("pyramid"), "{}", e.message);
    assert!(
        guard::set_integer(&mut bad, vr::FLOOR_SEED, -1).unwrap_err().message.contains("outside")
    );
}

/// fmi2DeSerializeFMUstate accepts bytes from anywhere: a state this FMU could not have issued
/// (a plant missing for its phase, steps not ending at its time, a step of another leg count, a
/// negative step) is refused with the reason, not replayed.
#[test]
fn a_forged_state_is_refused() {
    let mut inst = ready("reference");
    for k in 0..3 {
        guard::do_step(&mut inst, k as f64 * 1e-3, 1e-3).unwrap();
    }
    let good = guard::snapshot(&inst).unwrap();
    let json = String::from_utf8(Instance::serialize(&good)).unwrap();
    let forged = [
        json.replace("\"built\":true", "\"built\":false"),
        json.replace("\"time\":0.003", "\"time\":0.5"),
        json.replacen("\"forces\":[0.0,0.0,0.0,0.0]", "\"forces\":[0.0]", 1),
        json.replacen("\"h\":0.001", "\"h\":-0.001", 1),
    ];
    let mut fresh = ready("reference");
    for (k, text) in forged.iter().enumerate() {
        assert_ne!(text, &json, "forgery {k} changed nothing");
        let e = Instance::deserialize(text.as_bytes())
            .and_then(|s| guard::restore(&mut fresh, &s))
            .expect_err(&format!("forgery {k} was accepted"));
        assert!(
            e.message.contains("fmi2SetFMUstate") || e.message.contains("fmi2DoStep"),
            "{k}: {}",
            e.message
        );
    }
    guard::restore(&mut fresh, &good).unwrap();
    assert_eq!(fresh.time(), inst.time());
}
