//! End-to-end checks of `mrsim run`: the co-simulation through the FMU equals the in-process
//! cross-check bit for bit, for decentralized and centralized control, on both engines; its JSON
//! contract; its Rerun recording read back by the Python rerun-sdk; the modes recording; errors.
//!
//! Exact comparisons here are right on any CPU: both sides are computed by this build in this test
//! run, on one machine (two runs of our code, not a file written elsewhere).

mod common;

use common::{mrsim, python, root, run_tool, scratch};
use std::process::Command;

fn run(extra: &[&str], name: &str) -> serde_json::Value {
    let json = scratch("cli_run", name);
    let mut args = vec!["run", "--json", json.to_str().unwrap()];
    if !extra.contains(&"--rrd") {
        args.push("--no-rrd");
    }
    args.extend_from_slice(extra);
    if !extra.contains(&"--duration") {
        args.extend_from_slice(&["--duration", "5"]);
    }
    let out = mrsim(&args);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    common::read_json(&json)
}

/// The FMU path (one instance per leg, loaded through the fmi crate) and the in-process path give
/// identical metrics and cabinet trajectories on the Rapier scene and on the reference plant:
/// the FMU adds nothing and loses nothing (equality is exact, stronger than 1e-12 relative).
#[test]
fn fmu_and_in_process_runs_are_identical() {
    for (control, engine) in [
        ("skyhook", "scene"),
        ("central-skyhook", "scene"),
        ("smc", "scene"),
        ("skyhook", "reference"),
    ] {
        let base = ["--control", control, "--config", "trapezoid", "--engine", engine];
        let fmu = run(&base, &format!("{control}_{engine}_fmu.json"));
        let mut with_lib = base.to_vec();
        with_lib.push("--in-process");
        let lib = run(&with_lib, &format!("{control}_{engine}_lib.json"));
        assert_eq!(fmu["metrics"], lib["metrics"], "{control} on {engine}");
        assert_eq!(fmu["trajectory"], lib["trajectory"], "{control} on {engine}");
        assert_eq!(fmu["engine"].as_str(), Some(engine));
        for key in ["scenario", "metrics", "metrics_display", "events", "wall_time_s", "sim_time_s"]
        {
            assert!(!fmu[key].is_null(), "JSON lacks {key}");
        }
        for k in 1..=10 {
            assert!(fmu["metrics"][format!("m{k}")].as_f64().unwrap().is_finite());
        }
        // The centralized law reports the gains it ran with (4.111); the leg laws have none.
        let theta_gain = fmu["central_gains"]["theta_n_m_s_per_rad"].as_f64();
        assert_eq!(theta_gain.is_some_and(|g| g > 0.0), control == "central-skyhook", "{control}");
    }
}

/// With IC-box sensing (`--sensing ic-box`) the FMU path and the in-process path are the same
/// bit for bit too, the scenario file's `sensing` key gives the command line's run, and the box
/// changes the run (it is not ideal sensing) while its seed decides its noise.
#[test]
fn ic_box_runs_through_the_fmu_like_in_process() {
    let base = ["--control", "skyhook", "--sensing", "ic-box"];
    let fmu = run(&base, "icbox_fmu.json");
    let lib = run(&[&base[..], &["--in-process"]].concat(), "icbox_lib.json");
    assert_eq!(fmu["metrics"], lib["metrics"]);
    assert_eq!(fmu["trajectory"], lib["trajectory"]);
    assert_eq!(fmu["scenario"]["sensing"]["kind"].as_str(), Some("ic-box"), "{}", fmu["scenario"]);
    let ideal = run(&["--control", "skyhook"], "icbox_ideal.json");
    assert_ne!(fmu["metrics"], ideal["metrics"], "the box is not ideal sensing");
    let seeded = run(&[&base[..], &["--ic-box-seed", "9"]].concat(), "icbox_seed9.json");
    assert_ne!(fmu["metrics"], seeded["metrics"], "another seed, other noise");
    let file = scratch("cli_run", "icbox.toml");
    std::fs::write(&file, "control = \"skyhook\"\nsensing = \"ic-box\"\n").unwrap();
    let from_file = run(&["--scenario", file.to_str().unwrap()], "icbox_file.json");
    assert_eq!(from_file["metrics"], fmu["metrics"]);
    let bad = mrsim(&["run", "--sensing", "ic-box", "--ic-box-rate", "0", "--no-rrd"]);
    let err = String::from_utf8_lossy(&bad.stderr);
    assert!(!bad.status.success() && err.contains("ic_box_sample_rate_hz"), "{err}");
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

/// An FMU's failure is reported with the FMU's own reason and where its input came from: a
/// floor scaled by 1e150 (finite) drives the scene to non-finite signals, which the leg FMU
/// refuses (fmi2SetReal); the error names the plant's signal and carries the FMU's message. A
/// scale whose floor is no longer finite (1e308) is refused where it enters, naming the option.
#[test]
fn an_fmu_failure_carries_the_fmus_own_message() {
    let out = mrsim(&["run", "--scale", "1e150", "--duration", "2", "--no-rrd"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "{err}");
    assert!(err.contains("fmi2SetReal") && err.contains("the FMU says:"), "{err}");
    assert!(err.contains("is not a finite number"), "{err}");
    assert!(err.contains("the plant diverged on its floor"), "{err}");
    let out = mrsim(&["run", "--scale", "1e308", "--duration", "2", "--no-rrd"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && err.contains("--scale 1e308"), "{err}");
    assert!(err.contains("not finite after resampling or scaling"), "{err}");
}

/// The default experiment (`scripts/run`: the Pyramid on the delivered Colored floor, Skyhook,
/// 60 s, seed 1, the scene with the leg FMUs) stays inside the suspension's working range: no
/// end-stop, spring-deflection or CG-perimeter event of 5.5.3. The limits are reported as events
/// instead of being clipped silently: the Colored floor as specified (0.70 g per axis, far more
/// power below 3 Hz than the shake table delivered) drives the same Pyramid beyond the springs'
/// 5.68 in deflection limit within a minute; its recording logs the events and marks them.
#[test]
fn limits_are_reported_as_events() {
    let default = run(&["--duration", "60"], "default.json");
    assert_eq!(default["events"].as_array().unwrap().len(), 0, "{}", default["events"]);
    let rrd = scratch("cli_run", "long.rrd");
    let long = run(
        &["--duration", "60", "--in-process", "--kind", "colored", "--rrd", rrd.to_str().unwrap()],
        "long.json",
    );
    let events = long["events"].as_array().unwrap();
    assert!(
        events.iter().any(|e| e["kind"].as_str().unwrap().contains("spring deflection")),
        "{events:?}"
    );
    for e in events {
        let t = e["time_s"].as_f64().unwrap();
        assert!(t > 0.0 && t <= 60.0 && e["element"].is_string(), "{e}");
    }
    // The recording logs each event on sim_time and marks where it happened.
    let text = run_tool(
        Command::new(python())
            .arg(root().join("tests/python/read_rrd.py"))
            .arg("run")
            .arg(&rrd)
            .arg(scratch("cli_run", "long.json")),
        "read_rrd.py run",
    );
    assert!(text.contains(&format!("ok: {} limit events logged", events.len())), "{text}");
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

/// The recording of a run, read back with the Python rerun-sdk of the same version: the
/// entities of the layout, one frame per 1/record-hz of simulated time, cabinet poses equal to
/// the JSON trajectory, the time series, the metrics document and the default blueprint.
#[test]
fn run_recording_reads_back_in_the_rerun_sdk() {
    let rrd = scratch("cli_run", "run.rrd");
    let v = run(&["--duration", "3", "--rrd", rrd.to_str().unwrap()], "recorded.json");
    assert_eq!(v["rrd"].as_str(), rrd.to_str());
    assert_eq!(v["trajectory"].as_array().unwrap().len(), 301);
    let json = scratch("cli_run", "recorded.json");
    let text = run_tool(
        Command::new(python())
            .arg(root().join("tests/python/read_rrd.py"))
            .arg("run")
            .arg(&rrd)
            .arg(&json),
        "read_rrd.py run",
    );
    assert!(text.contains("301 cabinet poses match"), "{text}");
}

/// `mrsim modes --rrd`: six animated modes, one 3D view each titled with frequency and ε, all
/// driven by one looping phase timeline — for both sources of modes.
#[test]
fn modes_recording_animates_six_modes() {
    for source in ["reference", "scene"] {
        let rrd = scratch("cli_run", &format!("modes_{source}.rrd"));
        let out = mrsim(&["modes", "--source", source, "--rrd", rrd.to_str().unwrap()]);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let text = run_tool(
            Command::new(python())
                .arg(root().join("tests/python/read_rrd.py"))
                .arg("modes")
                .arg(&rrd)
                .arg("6"),
            "read_rrd.py modes",
        );
        assert!(text.contains("6 animated modes"), "{text}");
    }
}

/// Bad input is a clear error with a non-zero exit, and a failed run leaves no output that looks
/// complete: a stale recording and JSON of an earlier run are removed, no partial file remains.
#[test]
fn failed_runs_leave_no_outputs() {
    let rrd = scratch("cli_run", "failed.rrd");
    let json = scratch("cli_run", "failed.json");
    std::fs::write(&rrd, "stale").unwrap();
    std::fs::write(&json, "stale").unwrap();
    let fmu = scratch("cli_run", "not_an.fmu");
    std::fs::write(&fmu, "not a zip").unwrap();
    let out = mrsim(&[
        "run",
        "--duration",
        "1",
        "--damper-fmu",
        fmu.to_str().unwrap(),
        "--rrd",
        rrd.to_str().unwrap(),
        "--json",
        json.to_str().unwrap(),
    ]);
    assert!(!out.status.success());
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("not_an.fmu"),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(!rrd.exists() && !json.exists(), "stale outputs survived a failed run");
    let mut partial = rrd.clone().into_os_string();
    partial.push(".partial");
    assert!(!std::path::Path::new(&partial).exists());
    // Also when the failure comes before any simulation (an invalid step).
    std::fs::write(&rrd, "stale").unwrap();
    std::fs::write(&json, "stale").unwrap();
    let out = mrsim(&[
        "run",
        "--dt",
        "0.1",
        "--rrd",
        rrd.to_str().unwrap(),
        "--json",
        json.to_str().unwrap(),
    ]);
    assert!(!out.status.success() && String::from_utf8_lossy(&out.stderr).contains("--dt"));
    assert!(!rrd.exists() && !json.exists(), "stale outputs survived an early failure");
    for (args, needle) in [
        (vec!["run", "--engine", "bullet"], "bullet"),
        (vec!["run", "--record-hz", "0", "--no-rrd"], "--record-hz"),
        (vec!["modes", "--source", "scene", "--gravity-stiffness"], "gravity"),
    ] {
        let out = mrsim(&args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success() && err.contains(needle), "{args:?}: {err}");
    }
}

/// `mrsim compare`: every configuration × control as co-simulations on one floor, in one table
/// and JSON; on each configuration Skyhook isolates the vertical mode better than Control Off
/// (5.6.2), and a compared case equals the same case run alone (the parallel runs share nothing).
#[test]
fn compare_runs_every_case_on_one_floor() {
    let json = scratch("cli_run", "compare.json");
    let radar = scratch("cli_run", "compare.svg");
    let out = mrsim(&[
        "compare",
        "--configs",
        "vertical,trapezoid",
        "--controls",
        "off,skyhook",
        "--duration",
        "5",
        "--json",
        json.to_str().unwrap(),
        "--radar",
        radar.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = common::read_json(&json);
    let cases = v["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 4);
    let m5 = |config: &str, control: &str| {
        cases.iter().find(|c| c["config"] == config && c["control"] == control).unwrap()["metrics"]
            ["m5"]
            .as_f64()
            .unwrap()
    };
    for config in ["vertical", "trapezoid"] {
        assert!(m5(config, "skyhook") < m5(config, "off"), "{config}");
    }
    for control in ["off", "skyhook"] {
        assert!(radar.with_file_name(format!("compare-{control}.svg")).exists());
    }
    let alone = run(&["--config", "trapezoid", "--control", "skyhook"], "alone.json");
    let together =
        cases.iter().find(|c| c["config"] == "trapezoid" && c["control"] == "skyhook").unwrap();
    assert_eq!(alone["metrics"], together["metrics"]);
}

/// What a user sees: both recordings opened in the Rerun web viewer of our rerun-sdk, in headless
/// Chromium with software rendering (`scripts/screenshot`), and pictured: the 3D views are drawn
/// (at least 4 % of their pixels differ from the background gradient, against about 1 % for an
/// empty view). Skipped, saying so, only where Chromium is not installed.
#[test]
fn recordings_are_pictured_in_the_web_viewer() {
    if Command::new("sh")
        .args(["-c", "command -v chromium"])
        .output()
        .is_ok_and(|o| !o.status.success())
    {
        eprintln!(
            "SKIPPED: Chromium is not installed (scripts/system-packages --screenshot installs it)"
        );
        return;
    }
    let run_rrd = scratch("cli_run", "pictured_run.rrd");
    run(&["--duration", "3", "--rrd", run_rrd.to_str().unwrap()], "pictured.json");
    let modes_rrd = scratch("cli_run", "pictured_modes.rrd");
    let out = mrsim(&["modes", "--config", "pyramid", "--rrd", modes_rrd.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    // The 3D region of each blueprint: the scene left of the plots, the grid of modes.
    for (rrd, region) in
        [(&run_rrd, ["0", "0.58", "0.06", "0.84"]), (&modes_rrd, ["0", "1", "0.06", "0.84"])]
    {
        let png = rrd.with_extension("png");
        run_tool(
            Command::new(root().join("scripts/screenshot"))
                .arg(rrd)
                .arg(&png)
                // A loaded CI machine renders slowly: allow four minutes per picture.
                .args(["--timeout", "240"])
                .env("MRSIM_VENV", python().parent().unwrap().parent().unwrap()),
            "scripts/screenshot",
        );
        let text = run_tool(
            Command::new(python())
                .arg(root().join("tests/python/screenshot_check.py"))
                .arg(&png)
                .args(region)
                .arg("0.04"),
            "screenshot_check.py",
        );
        assert!(text.contains("ok: the 3D views are drawn"), "{}: {text}", png.display());
    }
}

/// The band metrics are stable to the record length (the Welch segments always span the whole
/// record, models::signals::spectrum): the default experiment of 59.999 s and of 60 s — one
/// sample apart — give m1–m7 within 0.5 % (they moved by up to 8 % when the last segment fell
/// off). And a floor written by `mrsim disturbance --csv` and read back by `--record` runs as
/// many steps as the synthesized floor it came from.
#[test]
fn band_metrics_do_not_jump_with_one_sample() {
    let a = run(&["--duration", "60"], "len_60.json");
    let b = run(&["--duration", "59.999"], "len_59999.json");
    for k in 1..=7 {
        let m = format!("m{k}");
        let (x, y) = (a["metrics"][&m].as_f64().unwrap(), b["metrics"][&m].as_f64().unwrap());
        assert!((y / x - 1.0).abs() < 5e-3, "{m}: {x} at 60 s, {y} at 59.999 s");
    }
    let floor = scratch("cli_run", "floor_20s.csv");
    let out = mrsim(&["disturbance", "--duration", "20", "--csv", floor.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let fast = ["--engine", "reference", "--in-process"];
    let synthesized = run(&[&fast[..], &["--duration", "20"]].concat(), "synth_20s.json");
    let read_back =
        run(&[&fast[..], &["--record", floor.to_str().unwrap()]].concat(), "record_20s.json");
    assert_eq!(synthesized["sim_time_s"], read_back["sim_time_s"]);
    // Not to the bit: the reader takes the record's displacement and derives the velocity and
    // acceleration from it (a measured record has no others), which moves the band metrics by
    // up to about 0.6 % against the synthesized floor's own acceleration.
    for k in 1..=7 {
        let m = format!("m{k}");
        let (x, y) = (&synthesized["metrics"][&m], &read_back["metrics"][&m]);
        let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
        assert!((y / x - 1.0).abs() < 1e-2, "{m}: synthesized {x}, read back {y}");
    }
}
