//! The leg FMU's state machine, its steps and its states.

use super::*;
use fmi_export::guard;

fn data_dir() -> PathBuf {
    // The folder cargo gives the running test, not the one it was compiled in: a build directory
    // shared by checkouts at different paths (as `.ci/run`'s is) keeps one test binary for all.
    PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").expect("cargo test sets CARGO_MANIFEST_DIR"))
        .join("../models/data")
}

/// An initialized instance reading the built-in data sets from `models/data`.
fn ready() -> Instance {
    let mut inst = Instance::new("leg".into(), Some(data_dir()));
    guard::setup_experiment(&mut inst, 0.0).unwrap();
    guard::enter_initialization(&mut inst).unwrap();
    guard::exit_initialization(&mut inst).unwrap();
    inst
}

fn force(inst: &mut Instance) -> f64 {
    let mut v = [0.0];
    guard::get_reals(inst, &[vr::FORCE], &mut v).unwrap();
    v[0]
}

/// FMI 2.0 (fmi2DoStep): a step starts at the instance's current communication point and
/// has a positive size; anything else is an fmi2Error naming the problem, and the
/// instance's time does not move.
#[test]
fn do_step_starts_where_the_last_step_ended() {
    let mut inst = ready();
    guard::do_step(&mut inst, 0.0, 1e-3).unwrap();
    let wrong = guard::do_step(&mut inst, 0.5, 1e-3).unwrap_err();
    assert_eq!(wrong.severity, Severity::Error);
    assert!(wrong.message.contains("is not the instance's time"), "{}", wrong.message);
    for h in [0.0, -1e-3, f64::NAN] {
        let e = guard::do_step(&mut inst, 1e-3, h).unwrap_err();
        assert!(e.message.contains("step positive"), "{}", e.message);
    }
    assert_eq!(inst.time(), 1e-3);
    // An importer's own clock (k · h) differs from the accumulated one by round-off only.
    for k in 1..1000 {
        guard::do_step(&mut inst, k as f64 * 1e-3, 1e-3).unwrap();
    }
}

/// The allowed-state table, as the C API applies it (fmi_export::guard) to this model: in each
/// phase, every call outside the phase's row is refused with a message naming the allowed
/// phases, and the refusal does not move the phase by itself (the FFI layer moves it to Error).
#[test]
fn every_call_outside_its_phases_is_refused() {
    type Attempt = fn(&mut Instance) -> Result<(), FmiError>;
    let calls: [(Call, Attempt); 8] = [
        (Call::SetupExperiment, |i| guard::setup_experiment(i, 0.0)),
        (Call::EnterInitializationMode, |i| guard::enter_initialization(i)),
        (Call::ExitInitializationMode, |i| guard::exit_initialization(i)),
        (Call::SetParameter, |i| guard::set_real(i, vr::SKYHOOK_GAIN, 5000.0)),
        (Call::SetInput, |i| guard::set_real(i, vr::STROKE, -0.07)),
        (Call::Get, |i| guard::get_integer(i, vr::CONTROL_MODE).map(|_| ())),
        (Call::DoStep, |i| guard::do_step(i, i.time(), 1e-3)),
        (Call::Terminate, |i| guard::terminate(i)),
    ];
    let instances: [(Phase, fn() -> Instance); 4] = [
        (Phase::Instantiated, || Instance::new("leg".into(), Some(data_dir()))),
        (Phase::Initialization, || {
            let mut i = Instance::new("leg".into(), Some(data_dir()));
            guard::enter_initialization(&mut i).unwrap();
            i
        }),
        (Phase::StepComplete, ready),
        (Phase::Terminated, || {
            let mut i = ready();
            guard::terminate(&mut i).unwrap();
            i
        }),
    ];
    for (phase, make) in instances {
        for (call, f) in calls {
            let mut inst = make();
            assert_eq!(inst.phase(), phase);
            let result = f(&mut inst);
            if call.allowed(fmi_export::Version::Fmi2).contains(&phase) {
                assert!(result.is_ok(), "{call:?} in {phase:?}: {result:?}");
            } else {
                let e = result.expect_err(&format!("{call:?} must be refused in {phase:?}"));
                assert!(e.message.contains("is not allowed in state"), "{}", e.message);
                assert_eq!(inst.phase(), phase);
            }
        }
    }
}

/// After an error only the get functions, fmi2SetFMUstate and fmi2Reset remain (FMI 2.0,
/// 2.1.3); a state saved before the error restores the instance, which then steps exactly
/// as an instance that never failed.
#[test]
fn an_error_ends_the_instance_until_restored_or_reset() {
    let mut inst = ready();
    let saved = guard::snapshot(&inst).unwrap();
    inst.fail();
    assert_eq!(inst.phase(), Phase::Error);
    assert!(guard::do_step(&mut inst, 0.0, 1e-3).is_err());
    assert!(guard::snapshot(&inst).is_err());
    assert!(guard::get_integer(&mut inst, vr::CONTROL_MODE).is_ok());
    guard::restore(&mut inst, &saved).unwrap();
    assert_eq!(inst.phase(), Phase::StepComplete);
    let mut fresh = ready();
    for inst in [&mut inst, &mut fresh] {
        guard::set_real(inst, vr::STROKE_VELOCITY, 0.05).unwrap();
        guard::set_real(inst, vr::UPPER_VELOCITY_Z, 0.05).unwrap();
        guard::do_step(inst, 0.0, 1e-3).unwrap();
    }
    assert_eq!(force(&mut inst).to_bits(), force(&mut fresh).to_bits());
    inst.fail();
    inst.reset();
    assert_eq!(inst.phase(), Phase::Instantiated);
}

/// Outputs read during initialization follow the parameters set so far: a parameter set
/// after a read changes the next read (no stale leg), and the leg that initialization ends
/// with is the one the last parameters describe; a step is refused until then.
#[test]
fn parameters_set_after_an_initialization_read_take_effect() {
    let mut inst = Instance::new("leg".into(), Some(data_dir()));
    guard::enter_initialization(&mut inst).unwrap();
    guard::set_real(&mut inst, vr::STROKE_VELOCITY, 0.1).unwrap();
    guard::set_integer(&mut inst, vr::CONTROL_MODE, ControlModeValue::PassiveOn as i32).unwrap();
    guard::set_real(&mut inst, vr::PHI_MAX, 2.5).unwrap();
    guard::do_step(&mut inst, 0.0, 1e-3).unwrap_err();
    let first = force(&mut inst);
    guard::set_string(&mut inst, vr::DATASET, "efv").unwrap();
    let second = force(&mut inst);
    assert_ne!(first, second, "the EFV damper's force differs from the GSE damper's (4.22)");
    // A Real parameter too: an invalid φ_max set after a read fails the next read.
    guard::set_real(&mut inst, vr::PHI_MAX, -1.0).unwrap();
    assert!(guard::get_reals(&mut inst, &[vr::FORCE], &mut [0.0]).is_err());
    guard::set_real(&mut inst, vr::PHI_MAX, 2.5).unwrap();
    guard::exit_initialization(&mut inst).unwrap();
    assert_eq!(force(&mut inst).to_bits(), second.to_bits());
}

/// The data set is read once per instance: a restore after the file is gone still works.
#[test]
fn a_restore_does_not_read_the_data_set_again() {
    let dir = std::env::temp_dir().join(format!("mrsim-fmu-cache-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("copy.toml");
    std::fs::copy(data_dir().join("gse.toml"), &file).unwrap();
    let mut inst = Instance::new("leg".into(), None);
    guard::set_string(&mut inst, vr::DATASET, file.to_str().unwrap()).unwrap();
    guard::enter_initialization(&mut inst).unwrap();
    guard::exit_initialization(&mut inst).unwrap();
    let saved = guard::snapshot(&inst).unwrap();
    std::fs::remove_file(&file).unwrap();
    guard::restore(&mut inst, &saved).unwrap();
    guard::do_step(&mut inst, 0.0, 1e-3).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
}
