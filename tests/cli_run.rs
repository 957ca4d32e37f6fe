//! End-to-end checks of `mrsim run`: the co-simulation through the FMU equals the in-process
//! cross-check bit for bit, for decentralized and centralized control, and keeps its JSON contract.

mod common;

use common::{mrsim, scratch};

fn run(extra: &[&str], name: &str) -> serde_json::Value {
    let json = scratch("cli_run", name);
    let mut args = vec!["run", "--json", json.to_str().unwrap()];
    args.extend_from_slice(extra);
    if !extra.contains(&"--duration") {
        args.extend_from_slice(&["--duration", "5"]);
    }
    let out = mrsim(&args);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_str(&std::fs::read_to_string(json).unwrap()).unwrap()
}

/// The FMU path (one instance per leg, loaded through the fmi crate) and the in-process path give
/// identical metrics: the FMU adds nothing and loses nothing.
#[test]
fn fmu_and_in_process_runs_are_identical() {
    for control in ["skyhook", "central-skyhook", "smc"] {
        let fmu =
            run(&["--control", control, "--config", "trapezoid"], &format!("{control}_fmu.json"));
        let lib = run(
            &["--control", control, "--config", "trapezoid", "--in-process"],
            &format!("{control}_lib.json"),
        );
        assert_eq!(fmu["metrics"], lib["metrics"], "{control}");
        for key in ["scenario", "metrics", "metrics_display", "events", "wall_time_s", "sim_time_s"]
        {
            assert!(!fmu[key].is_null(), "JSON lacks {key}");
        }
        for k in 1..=10 {
            assert!(fmu["metrics"][format!("m{k}")].as_f64().unwrap().is_finite());
        }
    }
}

/// Skyhook isolates the vertical mode better than Control Off in the co-simulation too (5.6.2).
#[test]
fn skyhook_beats_control_off_on_the_vertical_mode() {
    let off = run(&["--control", "off", "--config", "trapezoid"], "off.json");
    let sky = run(&["--control", "skyhook", "--config", "trapezoid"], "sky.json");
    assert!(sky["metrics"]["m5"].as_f64() < off["metrics"]["m5"].as_f64());
    let bad = mrsim(&["run", "--config", "nosuch"]);
    assert!(
        !bad.status.success()
            && String::from_utf8_lossy(&bad.stderr).contains("unknown configuration")
    );
}

/// The limits of 5.5.3 are reported as events instead of being clipped silently: none in the
/// first two seconds, while the Colored floor over a minute drives the lightly damped Pyramid
/// beyond the springs' 5.68 in deflection limit.
#[test]
fn limits_are_reported_as_events() {
    let short = run(&["--duration", "2"], "short.json");
    assert_eq!(short["events"].as_array().unwrap().len(), 0);
    let long = run(&["--duration", "60", "--in-process"], "long.json");
    let events = long["events"].as_array().unwrap();
    assert!(
        events.iter().any(|e| e["kind"].as_str().unwrap().contains("spring deflection")),
        "{events:?}"
    );
    for e in events {
        assert!(e["time_s"].as_f64().unwrap() > 2.0 && e["element"].is_string());
    }
}

/// A TOML scenario sets the options by name and the command line overrides it; an unknown key
/// is an error naming it.
#[test]
fn scenario_file_and_overrides() {
    let file = scratch("cli_run", "case.toml");
    std::fs::write(&file, "config = \"trapezoid\"\ncontrol = \"off\"\nduration = 3.0\nkind = \"launch\"\nmass = 272.0\n").unwrap();
    let v = run(
        &[
            "--scenario",
            file.to_str().unwrap(),
            "--control",
            "skyhook",
            "--in-process",
            "--duration",
            "3",
        ],
        "scenario.json",
    );
    let s = &v["scenario"];
    assert_eq!(
        (s["config"].as_str(), s["control"].as_str(), s["disturbance"].as_str()),
        (Some("trapezoid"), Some("skyhook"), Some("launch"))
    );
    assert_eq!(s["payload"][0].as_f64(), Some(272.0));
    let bad = scratch("cli_run", "bad.toml");
    std::fs::write(&bad, "confg = \"vee\"\n").unwrap();
    let out = mrsim(&["run", "--scenario", bad.to_str().unwrap()]);
    assert!(
        !out.status.success()
            && String::from_utf8_lossy(&out.stderr).contains("unknown field `confg`")
    );
}
