//! End-to-end checks of `mrsim modes`: the JSON contract, every configuration, and errors.

mod common;

use common::{mrsim, root};
use std::path::PathBuf;

fn scratch(name: &str) -> PathBuf {
    common::scratch("cli_modes", name)
}

/// Every configuration yields six modes with the contract's fields; shapes are normalized to a
/// largest component of 1, and ε is the mean of the ε_j (6.5).
#[test]
fn json_contract_for_every_configuration() {
    for config in ["pyramid", "vertical", "trapezoid", "vee", "hexapod"] {
        let json = scratch(&format!("{config}.json"));
        let out = mrsim(&["modes", "--config", config, "--json", json.to_str().unwrap()]);
        assert!(out.status.success(), "{config}: {}", String::from_utf8_lossy(&out.stderr));
        let v = common::read_json(&json);
        assert!(v["config"].as_str().unwrap().contains(config));
        let modes = v["modes"].as_array().unwrap();
        assert_eq!(modes.len(), 6);
        let mut sum = 0.0;
        for m in modes {
            for key in
                ["name", "frequency_hz", "damping_ratio", "shape", "effectiveness", "controllable"]
            {
                assert!(!m[key].is_null(), "{config}: mode lacks {key}");
            }
            let shape: Vec<f64> =
                m["shape"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
            let largest = shape.iter().fold(0.0f64, |a, b| a.max(b.abs()));
            assert!((largest - 1.0).abs() < 1e-9, "{config}: {shape:?}");
            let eps = m["effectiveness"].as_f64().unwrap();
            assert!((0.0..=1.0).contains(&eps));
            sum += eps;
        }
        assert!((v["effectiveness_mean"].as_f64().unwrap() - sum / 6.0).abs() < 1e-12);
    }
}

/// The preload (gravity) stiffness lowers the rocking frequencies of the Pyramid (5.7) and, being
/// a rotational effect, leaves its vertical mode almost unchanged.
#[test]
fn gravity_stiffness_lowers_the_rocking_modes() {
    let freqs = |extra: &[&str], name: &str| {
        let json = scratch(name);
        let mut args = vec!["modes", "--config", "pyramid", "--json", json.to_str().unwrap()];
        args.extend_from_slice(extra);
        assert!(mrsim(&args).status.success());
        let v = common::read_json(&json);
        v["modes"]
            .as_array()
            .unwrap()
            .iter()
            .map(|m| m["frequency_hz"].as_f64().unwrap())
            .collect::<Vec<_>>()
    };
    let plain = freqs(&[], "plain.json");
    let gravity = freqs(&["--gravity-stiffness"], "gravity.json");
    for k in 0..4 {
        assert!(gravity[k] < plain[k], "mode {k}: {} vs {}", gravity[k], plain[k]);
    }
    assert!((gravity[4] - plain[4]).abs() < 0.05 * plain[4]);
}

/// Payload variants are overrides; unknown inertia, a missing file and a malformed file are clear
/// errors with a non-zero exit.
#[test]
fn variants_and_errors() {
    assert!(
        mrsim(&["modes", "--config", "trapezoid", "--mass", "272", "--cg-fraction", "0.333333"])
            .status
            .success()
    );
    let cases: [(&[&str], &str); 3] = [
        (&["modes", "--mass", "300"], "give --inertia"),
        (&["modes", "--config", "nosuch"], "unknown configuration `nosuch`"),
        (&["modes", "--config", "/nonexistent/x.urdf"], "unknown configuration"),
    ];
    for (args, needle) in cases {
        let out = mrsim(args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success() && err.contains(needle), "{args:?}: {err}");
    }
    let bad = scratch("bad.urdf");
    let text = std::fs::read_to_string(root().join("urdf/vee.urdf")).unwrap();
    std::fs::write(&bad, text.replacen("<mass value=\"544\"/>", "<mass value=\"0\"/>", 1)).unwrap();
    let out = mrsim(&["modes", "--config", bad.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success()
            && err.contains("bad.urdf")
            && err.contains("<link name=\"cabinet\">"),
        "{err}"
    );
}
