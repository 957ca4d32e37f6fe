//! The plant FMU's state machine, physics at the start, and state restore.

use super::*;
use fmi_export::guard;
use models::leg::defaults;
use std::cell::Cell;

thread_local! {
    /// Plant steps taken on this thread ([`Simulation::step`] counts them in tests): restoring a
    /// state must take none.
    pub(crate) static STEPS_TAKEN: Cell<u64> = const { Cell::new(0) };
}

fn steps_taken() -> u64 {
    STEPS_TAKEN.with(Cell::get)
}

fn resources() -> PathBuf {
    // The folder cargo gives the running test, not the one it was compiled in: a build directory
    // shared by checkouts at different paths (as `.ci/run`'s is) keeps one test binary for all.
    PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").expect("cargo test sets CARGO_MANIFEST_DIR"))
        .join("../urdf")
}

/// An initialized instance on `engine` with a short floor.
fn ready(engine: &str) -> Instance {
    ready_for(engine, 2.0)
}

/// An initialized instance on `engine` with a floor of `duration_s`.
fn ready_for(engine: &str, duration_s: f64) -> Instance {
    let mut inst = Instance::new("plant".into(), Some(resources()));
    guard::setup_experiment(&mut inst, 0.0).unwrap();
    guard::enter_initialization(&mut inst).unwrap();
    guard::set_string(&mut inst, vr::ENGINE, engine).unwrap();
    guard::set_real(&mut inst, vr::DURATION, duration_s).unwrap();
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
        Instance::deserialize(&Instance::serialize(&guard::snapshot(&inst).unwrap()).unwrap())
            .unwrap();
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
/// step past the floor's end, an unknown configuration, an output set, a floor scaled past f64
/// or a step beyond the floor's bound.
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
    // A scale that leaves the floor non-finite is refused at initialization (it once gave NaN
    // outputs with fmi2OK), and so is a step beyond the floor's bound.
    for (vr, value, says) in
        [(vr::FLOOR_SCALE, 1e308, "floor_scale = 1e308"), (vr::FLOOR_DT, 0.5, "(0, 0.05] s")]
    {
        let mut inst = Instance::new("plant".into(), None);
        guard::setup_experiment(&mut inst, 0.0).unwrap();
        guard::enter_initialization(&mut inst).unwrap();
        guard::set_real(&mut inst, vr, value).unwrap();
        let e = guard::exit_initialization(&mut inst).unwrap_err();
        assert!(e.message.contains(says), "{}", e.message);
    }
}

/// Steps of 1 ms with forces that vary.
fn drive(inst: &mut Instance, from: usize, to: usize) {
    for k in from..to {
        for n in 1..=4 {
            let f = 300.0 * ((k + n) as f64 * 0.05).sin();
            guard::set_real(inst, variables::leg_force_vr(n), f).unwrap();
        }
        guard::do_step(inst, k as f64 * 1e-3, 1e-3).unwrap();
    }
}

/// An FMU state is the plant itself, not its history: taking it, laying it back (held or
/// deserialized) replays no step, and its serialized size is the same after 1 000 steps as
/// after 50 000 but for the digits of its numbers (it holds the floor as read, whose length is
/// the run's, not the steps').
#[test]
fn a_state_costs_the_same_after_1k_and_50k_steps() {
    let mut inst = ready_for("reference", 60.0);
    let mut sizes = Vec::new();
    let mut done = 0;
    for at in [1_000, 50_000] {
        drive(&mut inst, done, at);
        done = at;
        let state = guard::snapshot(&inst).unwrap();
        let bytes = Instance::serialize(&state).unwrap();
        let before = steps_taken();
        guard::restore(&mut inst, &state).unwrap();
        guard::restore(&mut inst, &Instance::deserialize(&bytes).unwrap()).unwrap();
        let mut fresh = Instance::new("plant".into(), Some(resources()));
        guard::restore(&mut fresh, &Instance::deserialize(&bytes).unwrap()).unwrap();
        assert_eq!(steps_taken(), before, "a restore after {at} steps replayed steps");
        assert_eq!(fresh.time(), inst.time());
        sizes.push(bytes.len());
    }
    // Equal but for the digits of its numbers (JSON writes each f64 in the fewest digits that
    // round-trip, 1 to 24 characters): a record of the 49 000 steps between would add 49 000
    // times the bytes of a step at least.
    let grown = sizes[1].abs_diff(sizes[0]);
    assert!(grown < 2_000, "serialized state sizes after 1k and 50k steps: {sizes:?}");
}

/// A record read at initialization is held: a state laid back after the file changed on disk
/// restores the run it was taken from (it used to be rebuilt from the file and drift).
#[test]
fn a_restored_state_does_not_read_the_floor_record_again() {
    let dir = std::env::temp_dir().join(format!("mrsim-plant-record-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("floor.csv");
    let write = |amplitude: f64| {
        let rows: String = (0..=2000)
            .map(|k| {
                let t = k as f64 * 1e-3;
                format!("{t},{},0,0\n", amplitude * (t * 20.0).sin())
            })
            .collect();
        std::fs::write(&path, format!("time_s,disp_x_m,disp_y_m,disp_z_m\n{rows}")).unwrap();
    };
    write(0.01);
    let mut inst = Instance::new("plant".into(), Some(resources()));
    guard::setup_experiment(&mut inst, 0.0).unwrap();
    guard::enter_initialization(&mut inst).unwrap();
    guard::set_string(&mut inst, vr::ENGINE, "reference").unwrap();
    guard::set_string(&mut inst, vr::FLOOR_RECORD, path.to_str().unwrap()).unwrap();
    guard::exit_initialization(&mut inst).unwrap();
    drive(&mut inst, 0, 100);
    let state = guard::snapshot(&inst).unwrap();
    let bytes = Instance::serialize(&state).unwrap();
    drive(&mut inst, 100, 400);
    let first = reals(&mut inst, &all_outputs());
    write(0.05);
    for restored in [state, Instance::deserialize(&bytes).unwrap()] {
        let mut fresh = Instance::new("plant".into(), Some(resources()));
        guard::restore(&mut fresh, &restored).unwrap();
        drive(&mut fresh, 100, 400);
        assert_eq!(reals(&mut fresh, &all_outputs()), first);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// fmi2DeSerializeFMUstate accepts bytes from anywhere: a state this FMU could not have issued
/// (a plant missing for its phase, a time its plant is not at, the wrong number of legs, a
/// non-finite plant state, a floor of another step, an event no leg can have) is refused with
/// the reason before it is used.
#[test]
fn a_forged_state_is_refused() {
    let mut inst = ready("reference");
    drive(&mut inst, 0, 3);
    let good = guard::snapshot(&inst).unwrap();
    let json = String::from_utf8(Instance::serialize(&good).unwrap()).unwrap();
    let value: serde_json::Value = serde_json::from_str(&json).unwrap();
    let edit = |f: &dyn Fn(&mut serde_json::Value)| {
        let mut v = value.clone();
        f(&mut v);
        v.to_string()
    };
    let forged = [
        edit(&|v| v["plant"] = serde_json::Value::Null),
        edit(&|v| v["time"] = 0.5.into()),
        edit(&|v| v["forces"] = serde_json::json!([0.0])),
        edit(&|v| v["plant"]["plant"][3] = serde_json::Value::Null),
        edit(&|v| v["plant"]["plant"] = serde_json::json!([0.0, 1.0])),
        edit(&|v| v["plant"]["floor"]["dt"] = 0.002.into()),
        edit(&|v| v["plant"]["floor"]["series"][4] = "AAAA".into()),
        edit(&|v| {
            v["plant"]["events"] = serde_json::json!([{"time_s": 0.001, "limit": "end-stop",
                "kind": "forged", "element": "leg9"}])
        }),
    ];
    let mut fresh = ready("reference");
    for (k, text) in forged.iter().enumerate() {
        assert_ne!(text, &json, "forgery {k} changed nothing");
        let e = Instance::deserialize(text.as_bytes())
            .and_then(|s| guard::restore(&mut fresh, &s))
            .expect_err(&format!("forgery {k} was accepted"));
        assert!(e.message.contains("not a state of this FMU"), "{k}: {}", e.message);
    }
    guard::restore(&mut fresh, &Instance::deserialize(json.as_bytes()).unwrap()).unwrap();
    assert_eq!(fresh.time(), inst.time());
}
