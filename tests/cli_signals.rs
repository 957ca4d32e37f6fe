//! End-to-end checks of `mrsim disturbance` and `mrsim metrics`: CSV contract, determinism,
//! round trip, errors, and the metrics of a rigid path.
//!
//! Exact comparisons here are right on any CPU: both sides are computed by this build in this test
//! run, on one machine (two runs of our code, not a file written elsewhere).

mod common;

use common::mrsim;
use std::path::PathBuf;
use std::process::Output;

fn scratch(name: &str) -> PathBuf {
    common::scratch("cli_signals", name)
}

fn ok(out: &Output) -> String {
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// The documented example writes the contract's columns, the same seed gives byte-identical
/// files, and the file reads back as a measured record with the same RMS.
#[test]
fn disturbance_csv_contract_determinism_and_round_trip() {
    let (a, b, plot) = (scratch("a.csv"), scratch("b.csv"), scratch("psd.svg"));
    for f in [&a, &b] {
        ok(&mrsim(&[
            "disturbance",
            "--kind",
            "colored",
            "--duration",
            "60",
            "--seed",
            "1",
            "--csv",
            f.to_str().unwrap(),
            "--plot",
            plot.to_str().unwrap(),
        ]));
    }
    let text = std::fs::read_to_string(&a).unwrap();
    assert_eq!(
        text.lines().next().unwrap(),
        "time_s,disp_x_m,disp_y_m,disp_z_m,vel_x_mps,vel_y_mps,vel_z_mps,acc_x_mps2,acc_y_mps2,acc_z_mps2"
    );
    assert_eq!(text, std::fs::read_to_string(&b).unwrap(), "same seed, same bytes");
    assert!(std::fs::read_to_string(&plot).unwrap().contains("<svg"));
    let first = ok(&mrsim(&["disturbance", "--kind", "colored"]));
    let back = ok(&mrsim(&["disturbance", "--record", a.to_str().unwrap()]));
    // The RMS (g) of each axis agrees within 0.1 % (the record's acceleration is recovered from
    // its displacement by second differences, accurate to (ωh)²/12 = 3e-4 at 10 Hz).
    let rms = |s: &str| -> Vec<f64> {
        s.lines()
            .skip(2)
            .take(3)
            .map(|l| l.split_whitespace().nth(1).unwrap().parse().unwrap())
            .collect()
    };
    for (a, b) in rms(&first).iter().zip(rms(&back)) {
        assert!((a - b).abs() <= 1e-3 * a + 1.5e-3, "{first}\n{back}");
    }
}

/// Bad records and options are clear errors naming the problem.
#[test]
fn disturbance_errors() {
    let unsorted = scratch("unsorted.csv");
    std::fs::write(&unsorted, "time_s,disp_x_m,disp_y_m,disp_z_m\n0,0,0,0\n0.002,0,0,0\n0.001,0,0,0\n0.003,0,0,0\n0.004,0,0,0\n").unwrap();
    let missing = scratch("missing.csv");
    std::fs::write(&missing, "time_s,disp_x_m,disp_y_m\n0,0,0\n").unwrap();
    let nan = scratch("nan.csv");
    std::fs::write(&nan, "time_s,acc_x_g,acc_y_g,acc_z_g\n0,0,0,0\n0.001,0,NaN,0\n0.002,0,0,0\n0.003,0,0,0\n0.004,0,0,0\n").unwrap();
    let plain = scratch("plain.csv");
    std::fs::write(&plain, "time_s,x,y,z\n0,0,0,0\n0.001,0,0,0\n0.5,0,0,0\n1.0,0,0,0\n").unwrap();
    let brief = scratch("brief.csv");
    std::fs::write(
        &brief,
        "time_s,disp_x_m,disp_y_m,disp_z_m\n0,0,0,0\n0.0005,0,0,0\n0.001,0,0,0\n0.0015,0,0,0\n",
    )
    .unwrap();
    let cases: [(Vec<&str>, &str); 12] = [
        (
            vec!["disturbance", "--record", unsorted.to_str().unwrap()],
            "times must increase strictly: row 3",
        ),
        (vec!["disturbance", "--record", missing.to_str().unwrap()], "missing value columns"),
        (vec!["disturbance", "--record", nan.to_str().unwrap()], "column `acc_y_g`"),
        (vec!["disturbance", "--record", plain.to_str().unwrap()], "--record-units"),
        (
            vec!["disturbance", "--duration", "0.1"],
            "the duration 0.1 s must be a finite time of at least 1 s",
        ),
        (vec!["disturbance", "--dt", "0.5"], "--dt: the step 0.5 s must lie in (0, 0.05] s"),
        (
            vec!["disturbance", "--scale", "1e308"],
            "--scale 1e308: the floor's acceleration is not finite",
        ),
        (vec!["disturbance", "--plot", "x.png"], "must end in .svg"),
        (vec!["disturbance", "--record", brief.to_str().unwrap()], "must span at least 1 s"),
        (vec!["disturbance", "--record", "/dev/zero"], "/dev/zero is not a regular file"),
        // A duration or step whose floor would not fit memory (they aborted on allocation).
        (vec!["disturbance", "--duration", "1e9"], "more than the 2000000 a floor may have"),
        (vec!["disturbance", "--dt", "1e-300"], "more than the 2000000 a floor may have"),
    ];
    for (args, needle) in cases {
        let out = mrsim(&args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success() && err.contains(needle), "{args:?}: {err}");
    }
    ok(&mrsim(&["disturbance", "--record", plain.to_str().unwrap(), "--record-units", "mm"]));
}

/// For a rigid path (the corner moves with the floor) the JSON keeps its contract, m8 equals the
/// time-domain RMS of the response computed here independently, and every single-axis m̂ is 1.
#[test]
fn metrics_of_a_rigid_path() {
    let floor = scratch("floor.csv");
    ok(&mrsim(&[
        "disturbance",
        "--kind",
        "launch",
        "--duration",
        "30",
        "--csv",
        floor.to_str().unwrap(),
    ]));
    // The time-domain RMS of the response, computed here independently of `mrsim metrics`.
    let text = std::fs::read_to_string(&floor).unwrap();
    let mut sum = 0.0;
    let mut n = 0;
    for line in text.lines().skip(1) {
        let v: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        sum += v[7] * v[7] + v[8] * v[8] + v[9] * v[9];
        n += 1;
    }
    let radar = scratch("r.svg");
    let v = rigid_path_metrics(
        &floor,
        "m",
        &["--config", "pyramid", "--radar", radar.to_str().unwrap()],
    );
    for k in 1..=10 {
        assert!(
            v["metrics"][format!("m{k}")].is_number()
                && v["metrics_display"][format!("m{k}")].is_number()
        );
    }
    let m8 = v["metrics"]["m8"].as_f64().unwrap();
    assert!((m8 - (sum / n as f64).sqrt()).abs() < 1e-9 * m8);
    assert!((v["metrics_display"]["m8"].as_f64().unwrap() - m8 / 9.80665).abs() < 1e-12);
    // The Launch floor has nothing below 1 Hz (fig. 5.24): m̂1 and m̂2 (the Pyramid's 0.49 and
    // 0.18 Hz) are undefined, null with their reasons; the bands it excites transmit 1.
    for k in 1..=2 {
        assert!(v["metrics_hat"][format!("m{k}_hat")].is_null());
        let notes = v["metrics_hat_undefined"].as_array().unwrap();
        assert!(notes.iter().any(|n| n.as_str().unwrap().starts_with(&format!("m̂{k}"))));
    }
    for k in 3..=5 {
        let h = v["metrics_hat"][format!("m{k}_hat")].as_f64().unwrap();
        assert!((h - 1.0).abs() < 0.02, "m{k}_hat = {h}");
    }
    assert_eq!(v["metrics"]["m10"].as_f64().unwrap(), 0.0);
}

/// Writes the floor of `mrsim disturbance` as the response of a rigid path (the corner moves
/// with the floor): the response CSV of `mrsim metrics`.
fn rigid_response(floor: &std::path::Path, response: &std::path::Path) {
    let text = std::fs::read_to_string(floor).unwrap();
    let mut resp = String::from(
        "time_s,acc_x_mps2,acc_y_mps2,acc_z_mps2,rel_disp_x_m,rel_disp_y_m,rel_disp_z_m\n",
    );
    for line in text.lines().skip(1) {
        let v: Vec<&str> = line.split(',').collect();
        resp.push_str(&format!("{},{},{},{},0,0,0\n", v[0], v[7], v[8], v[9]));
    }
    std::fs::write(response, resp).unwrap();
}

/// `mrsim metrics` on the floor record `floor` taken as a rigid path, with the floor for m̂ and
/// the band options `bands`: the JSON it writes (scratch files named after `name`).
fn rigid_path_metrics(floor: &std::path::Path, name: &str, bands: &[&str]) -> serde_json::Value {
    let response = scratch(&format!("{name}_resp.csv"));
    let json = scratch(&format!("{name}.json"));
    rigid_response(floor, &response);
    let (r, f, j) = (response.to_str().unwrap(), floor.to_str().unwrap(), json.to_str().unwrap());
    let mut args = vec!["metrics", "--response", r, "--floor", f, "--json", j];
    args.extend_from_slice(bands);
    ok(&mrsim(&args));
    common::read_json(&json)
}

/// Table 5.4's Rigid experiment row [g]: (metric index from 1, value), and table 5.2's Rigid
/// per-axis RMS [g].
const RIGID_ROW: [(usize, f64); 7] =
    [(1, 0.013), (3, 0.060), (4, 0.062), (5, 0.046), (6, 0.059), (7, 0.284), (8, 1.016)];
const RIGID_AXIS_RMS: [f64; 3] = [0.786, 0.608, 0.394];

/// The delivered Colored floor (issue: the floor as the shake table delivered it), taken as a
/// rigid path and evaluated by `mrsim metrics` with the (6.1) band centres, reproduces table 5.4's
/// Rigid experiment row and table 5.2's axis RMS within 5 % for several seeds; SciPy's Welch
/// estimate of the same record agrees with ours (tests/python/delivered_floor.py).
#[test]
fn delivered_floor_reproduces_the_rigid_row() {
    for seed in 1..=4 {
        let floor = scratch(&format!("delivered_{seed}.csv"));
        let s = seed.to_string();
        ok(&mrsim(&[
            "disturbance",
            "--kind",
            "colored-delivered",
            "--duration",
            "60",
            "--seed",
            &s,
            "--csv",
            floor.to_str().unwrap(),
        ]));
        let name = format!("delivered_{seed}");
        let v = rigid_path_metrics(
            &floor,
            &name,
            &["--mode-frequencies", "0.58,0.45,2.79,2.78,1.93,1.88"],
        );
        for (k, want) in RIGID_ROW {
            let got = v["metrics_display"][format!("m{k}")].as_f64().unwrap();
            assert!((got / want - 1.0).abs() < 0.05, "seed {seed}: m{k} = {got} g, table {want}");
        }
        // A rigid path: every area m̂ is the band width per axis (0.4 Hz), combined by f (the
        // floor is read back through its displacement, hence not to round-off).
        for (k, want) in [(1, 0.4), (5, 0.4), (6, 0.4 * 2f64.sqrt()), (7, 0.4 * 3f64.sqrt())] {
            let got = v["metrics_hat_area_hz"][format!("m{k}_hat")].as_f64().unwrap();
            assert!((got / want - 1.0).abs() < 1e-3, "seed {seed}: m̂{k} area = {got}");
        }
        if seed == 1 {
            let text = common::run_tool(
                std::process::Command::new(common::python())
                    .arg(common::root().join("tests/python/delivered_floor.py"))
                    .arg(&floor)
                    .arg(scratch(&format!("{name}.json"))),
                "delivered_floor.py",
            );
            assert!(text.contains("SciPy agrees"), "{text}");
        }
    }
    // The axis RMS (table 5.2) from the record itself.
    let text = std::fs::read_to_string(scratch("delivered_1.csv")).unwrap();
    let mut sum = [0.0; 3];
    let mut n = 0.0;
    for line in text.lines().skip(1) {
        let v: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        for a in 0..3 {
            sum[a] += v[7 + a] * v[7 + a];
        }
        n += 1.0;
    }
    for (a, want) in RIGID_AXIS_RMS.iter().enumerate() {
        let got = (sum[a] / n).sqrt() / 9.80665;
        assert!((got / want - 1.0).abs() < 0.05, "axis {a}: {got} g against table 5.2's {want}");
    }
}

/// Two paths to one result (issue: one rule for the band centres): a run's exported response
/// (`mrsim run --response-csv`) fed to `mrsim metrics` with no band option gives the run's
/// band centres and m1–m10 and m̂ — the same numbers from the same series, except for the
/// sample period that `mrsim metrics` recovers from the time column (a relative 1e-12 at most).
#[test]
fn a_runs_exported_response_remeasures_to_its_metrics() {
    let (json, response, again) = (scratch("run.json"), scratch("resp.csv"), scratch("again.json"));
    let run = ok(&mrsim(&[
        "run",
        "--engine",
        "reference",
        "--in-process",
        "--no-rrd",
        "--duration",
        "20",
        "--json",
        json.to_str().unwrap(),
        "--response-csv",
        response.to_str().unwrap(),
    ]));
    assert!(run.contains("bands of m1–m6 centred at"), "{run}");
    let printed = ok(&mrsim(&[
        "metrics",
        "--response",
        response.to_str().unwrap(),
        "--json",
        again.to_str().unwrap(),
    ]));
    assert!(printed.contains("preload stiffness"), "{printed}");
    let (a, b) = (common::read_json(&json), common::read_json(&again));
    let close = |x: &serde_json::Value, y: &serde_json::Value, what: &str| {
        let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
        assert!((x - y).abs() <= 1e-9 * x.abs().max(1e-12), "{what}: run {x}, metrics {y}");
    };
    for (key, f) in a["mode_frequencies_hz"].as_object().unwrap() {
        close(f, &b["mode_frequencies_hz"][key], key);
    }
    for k in 1..=10 {
        let m = format!("m{k}");
        close(&a["metrics"][&m], &b["metrics"][&m], &m);
    }
    for k in 1..=7 {
        let m = format!("m{k}_hat");
        close(&a["metrics_hat_area_hz"][&m], &b["metrics_hat_area_hz"][&m], &m);
    }
}

/// `launch-delivered` (issue: the Rep. Launch floor as the shake table delivered it): as a rigid
/// path it carries table 5.3's Rigid RMS per axis within 2 % (the realization's spread; the
/// spectrum itself is scaled to it exactly), and it holds less of its power below 4 Hz than the
/// specification `launch` does on every axis — the table's delivery factor, identified on the
/// Colored floor, falls below 4 Hz.
#[test]
fn the_delivered_launch_floor_keeps_table_5_3_rigid_rms() {
    let mut low_share = Vec::new();
    for kind in ["launch", "launch-delivered"] {
        let csv = scratch(&format!("{kind}.csv"));
        ok(&mrsim(&["disturbance", "--kind", kind, "--csv", csv.to_str().unwrap()]));
        let text = std::fs::read_to_string(&csv).unwrap();
        let rows: Vec<Vec<f64>> = text
            .lines()
            .skip(1)
            .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
            .collect();
        let rms =
            |c: usize| (rows.iter().map(|r| r[c] * r[c]).sum::<f64>() / rows.len() as f64).sqrt();
        for (c, table) in [(7, 1.59), (8, 1.30), (9, 0.494)] {
            let g = rms(c) / 9.80665;
            assert!((g / table - 1.0).abs() < 0.02, "{kind} axis {c}: {g} g against {table}");
        }
        // The power below 4 Hz of x: the record's acceleration low-passed by a 4 Hz moving
        // average of 250 samples (a crude filter, the same for both floors).
        let x: Vec<f64> = rows.iter().map(|r| r[7]).collect();
        let smooth: Vec<f64> = x.windows(250).map(|w| w.iter().sum::<f64>() / 250.0).collect();
        let low = smooth.iter().map(|v| v * v).sum::<f64>() / smooth.len() as f64;
        low_share.push(low / rms(7).powi(2));
    }
    assert!(low_share[1] < 0.8 * low_share[0], "below 4 Hz: {low_share:?}");
}
