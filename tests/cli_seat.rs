//! End-to-end checks of `mrsim seat`: the JSON contract and thread-count independence.
//!
//! Exact comparisons here are right on any CPU: both sides are computed by this build in this test
//! run, on one machine (two runs of our code, not a file written elsewhere).

mod common;

fn seat(extra: &[&str], json: &std::path::Path) -> serde_json::Value {
    let mut args = vec![
        "seat",
        "--occupants",
        "50th-male",
        "--temperatures",
        "0,100",
        "--points",
        "12",
        "--json",
        json.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let out = common::mrsim(&args);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    common::read_json(json)
}

/// The JSON keeps its contract; the passive resonance moves up with temperature as the damper
/// stiffens (3.5.1); results do not depend on the number of worker threads.
#[test]
fn json_contract_and_threads() {
    let one = seat(&["--threads", "1"], &common::scratch("cli_seat", "seat1.json"));
    let two = seat(&["--threads", "2"], &common::scratch("cli_seat", "seat2.json"));
    assert_eq!(one["cases"], two["cases"], "thread count changed the results");
    let cases = one["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 4);
    for c in cases {
        for key in [
            "occupant",
            "temperature_c",
            "control",
            "characterization_c",
            "friction",
            "resonance_hz",
            "peak_transmissibility",
            "frequencies_hz",
            "transmissibility",
            "zeta_eq",
        ] {
            assert!(!c[key].is_null(), "case lacks {key}");
        }
        assert_eq!(c["frequencies_hz"].as_array().unwrap().len(), 12);
    }
    let off =
        |t: f64| cases.iter().find(|c| c["control"] == "off" && c["temperature_c"] == t).unwrap();
    assert!(off(100.0)["resonance_hz"].as_f64() > off(0.0)["resonance_hz"].as_f64());
    let bad = common::mrsim(&["seat", "--temperatures", "150"]);
    assert!(
        !bad.status.success()
            && String::from_utf8_lossy(&bad.stderr).contains("outside the characterized range")
    );
}
