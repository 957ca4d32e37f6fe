//! End-to-end checks of `mrsim damper`: its output contract, its physics and its errors.

mod common;

use common::mrsim;
use std::path::PathBuf;

fn scratch(name: &str) -> PathBuf {
    common::scratch("cli_damper", name)
}

/// Reads a CSV as its header and rows of numbers.
fn read_csv(path: &PathBuf) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap().split(',').map(str::to_string).collect();
    let rows =
        lines.map(|l| l.split(',').map(|v| v.parse().unwrap_or(f64::NAN)).collect()).collect();
    (header, rows)
}

/// The CSV keeps its documented columns, and the energy per cycle the command reports equals
/// ∮ f dx (2.23) integrated independently from the CSV's last cycle.
#[test]
fn reported_energy_equals_the_loop_integral_of_the_csv() {
    let csv = scratch("loop.csv");
    let json = scratch("loop.json");
    let out = mrsim(&[
        "damper",
        "--dataset",
        "gse",
        "--current",
        "2.5",
        "--freq",
        "2",
        "--amp",
        "0.00635",
        "--csv",
        csv.to_str().unwrap(),
        "--json",
        json.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let (header, rows) = read_csv(&csv);
    assert_eq!(
        header[..6],
        ["time_s", "stroke_m", "velocity_mps", "force_n", "current_cmd_a", "current_a"]
    );
    let last = &rows[rows.len() - 2001..];
    let energy: f64 =
        last.windows(2).map(|w| 0.5 * (w[0][3] + w[1][3]) * (w[1][1] - w[0][1])).sum();
    let summary: serde_json::Value = common::read_json(&json);
    let reported = summary["energy_per_cycle_j"].as_f64().unwrap();
    assert!((energy - reported).abs() < 1e-9 * reported, "{energy} vs {reported}");
    // (3.15): C_eq = E / (π ω X²).
    let c_eq = summary["equivalent_damping_n_s_per_m"].as_f64().unwrap();
    let omega = 2.0 * std::f64::consts::PI * 2.0;
    assert!(
        (c_eq - reported / (std::f64::consts::PI * omega * 0.00635f64.powi(2))).abs() < 1e-6 * c_eq
    );
}

/// More field dissipates more energy (yield force and post-yield damping rise with current,
/// 5.2.1.2), and the same inputs give bit-identical output.
#[test]
fn energy_rises_with_current_and_runs_are_deterministic() {
    let energy = |current: &str, name: &str| {
        let json = scratch(name);
        let out = mrsim(&["damper", "--current", current, "--json", json.to_str().unwrap()]);
        assert!(out.status.success());
        let v = common::read_json(&json);
        v["energy_per_cycle_j"].as_f64().unwrap()
    };
    let e: Vec<f64> = ["0", "0.25", "1.0", "2.5"]
        .iter()
        .enumerate()
        .map(|(i, c)| energy(c, &format!("e{i}.json")))
        .collect();
    assert!(e.windows(2).all(|w| w[1] > w[0]), "{e:?}");
    let a = mrsim(&["damper", "--control", "skyhook", "--dataset", "efv"]);
    let b = mrsim(&["damper", "--control", "skyhook", "--dataset", "efv"]);
    assert_eq!(a.stdout, b.stdout);
}

/// `--help` documents every option; bad values are clear errors with a non-zero exit.
#[test]
fn help_and_errors() {
    let help = String::from_utf8(mrsim(&["damper", "--help"]).stdout).unwrap();
    for opt in [
        "--dataset",
        "--amp",
        "--freq",
        "--current",
        "--control",
        "--gain",
        "--temperature",
        "--char-temperature",
        "--q-star",
        "--cycles",
        "--steps-per-cycle",
        "--csv",
        "--json",
        "--plot-velocity",
        "--plot-displacement",
    ] {
        assert!(help.contains(opt), "--help lacks {opt}");
    }
    let cases: [(&[&str], &str); 6] = [
        (&["damper", "--freq", "-2"], "--freq must be a positive number"),
        (&["damper", "--dataset", "nosuch"], "unknown damper data set `nosuch`"),
        (&["damper", "--current", "3"], "--current must be between 0 and 2.5 A"),
        (&["damper", "--temperature", "150"], "outside the characterized range"),
        (&["damper", "--amp", "0.1"], "leaves the damper's"),
        (&["damper", "--plot-velocity", "x.png"], "must end in .svg"),
    ];
    for (args, needle) in cases {
        let out = mrsim(args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success() && err.contains(needle), "{args:?}: {err}");
    }
    let out = mrsim(&["damper", "--control", "fuzzy"]);
    assert_eq!(out.status.code(), Some(2), "clap rejects an unknown value");
}

/// A user's data-set file loads by path, and a malformed one names the file and the problem.
#[test]
fn dataset_by_path() {
    let good = scratch("mine.toml");
    std::fs::write(&good, include_str!("../models/data/gse.toml")).unwrap();
    assert!(mrsim(&["damper", "--dataset", good.to_str().unwrap()]).status.success());
    let bad = scratch("bad.toml");
    std::fs::write(&bad, include_str!("../models/data/gse.toml").replace("k_d_n_per_m", "kd"))
        .unwrap();
    let out = mrsim(&["damper", "--dataset", bad.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && err.contains("bad.toml"), "{err}");
}
