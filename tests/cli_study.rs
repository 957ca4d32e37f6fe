//! End-to-end checks of `mrsim study`: the chapter 6 conclusions that must come out of the
//! physics (reference model, Colored floor).

mod common;
use common::{mrsim, scratch};

/// `mrsim study <which>` over 20 s, long enough for the conclusions these tests check.
fn study(which: &str) -> serde_json::Value {
    study_for(which, "20")
}

/// `mrsim study <which>` over `duration_s` seconds, read back from its JSON.
fn study_for(which: &str, duration_s: &str) -> serde_json::Value {
    let json = scratch("cli_study", &format!("{which}.json"));
    let radar = scratch("cli_study", &format!("{which}.svg"));
    let out = mrsim(&[
        "study",
        which,
        "--duration",
        duration_s,
        "--json",
        json.to_str().unwrap(),
        "--radar",
        radar.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(std::fs::read_to_string(&radar).unwrap().contains("<svg"), "no radar plot");
    common::read_json(&json)
}

fn case<'a>(v: &'a serde_json::Value, label: &str) -> &'a serde_json::Value {
    v["cases"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["label"] == label)
        .unwrap_or_else(|| panic!("no case {label}"))
}

fn m(c: &serde_json::Value, key: &str) -> f64 {
    c["metrics_display"][key].as_f64().unwrap()
}

/// Table 6.1: the Trapezoid's average effectiveness exceeds the Pyramid's and the cubic Hexapod's
/// is the highest; every case reports m1–m10.
#[test]
fn configurations() {
    let v = study("configurations");
    let eps = |l: &str| case(&v, l)["effectiveness_mean"].as_f64().unwrap();
    assert!(eps("trapezoid") > eps("pyramid"));
    for l in ["pyramid", "vertical", "trapezoid", "vee"] {
        assert!(eps("hexapod") > eps(l), "hexapod vs {l}");
    }
    for c in v["cases"].as_array().unwrap() {
        for k in 1..=10 {
            assert!(m(c, &format!("m{k}")).is_finite());
        }
    }
}

/// 6.4.3 and 6.4.1: with Skyhook the vertical-mode metric grows less from 0 to 100 °C than
/// without control, and a heavier payload isolates better at high frequency (m̂7).
#[test]
fn perturbations() {
    let v = study("perturbations");
    let rise = |ctrl: &str| {
        m(case(&v, &format!("{ctrl}, 100 °C")), "m5") / m(case(&v, &format!("{ctrl}, 0 °C")), "m5")
    };
    assert!(
        rise("Skyhook") < rise("Control Off"),
        "Skyhook {} vs Off {}",
        rise("Skyhook"),
        rise("Control Off")
    );
    for ctrl in ["Control Off", "Skyhook"] {
        let hat7 = |l: &str| {
            case(&v, &format!("{ctrl}, {l}"))["metrics_hat_area_hz"]["m7_hat"].as_f64().unwrap()
        };
        assert!(hat7("1200 lb, CG 1/3") < hat7("600 lb, CG 1/3"), "{ctrl}");
    }
}

/// Table 6.3: the semi-active Trapezoid beats the passive Klembczyk–Mosher suspension in overall
/// RMS, and the passive Trapezoid isolates best at high frequency.
#[test]
fn baseline() {
    let v = study("baseline");
    let k = case(&v, "Klembczyk, Control Off");
    assert!(m(case(&v, "Trapezoid, Skyhook"), "m8") < m(k, "m8"));
    assert!(m(case(&v, "Trapezoid, SMC"), "m8") < m(k, "m8"));
    let off = case(&v, "Trapezoid, Control Off");
    for other in ["Klembczyk, Control Off", "Trapezoid, Skyhook", "Trapezoid, SMC"] {
        assert!(m(off, "m7") < m(case(&v, other), "m7"), "m7 vs {other}");
    }
}

/// Fig. 6.8 and 6.3: on the Trapezoid, centralized Skyhook (4.111) attenuates every rotational
/// mode better than decentralized Skyhook (4.64) — m1–m4 and m6 — over the 60 s that
/// docs/validation.md reports. (6.3's equal m5 and m7 are not reproduced on the delivered floor
/// and the identified geometry: the conclusions table of docs/validation.md lists them with
/// their cause.) The centralized gains are reconstructed
/// (`CentralizedSkyhook::for_suspension`; validation.md compares the sizing rules considered).
#[test]
fn centralized_beats_decentralized_on_rotational_modes() {
    let v = study_for("control", "60");
    assert_eq!(v["cases"].as_array().unwrap().len(), 2);
    let dec = case(&v, "decentralized Skyhook");
    let cen = case(&v, "centralized Skyhook");
    for k in ["m1", "m2", "m3", "m4", "m6"] {
        assert!(
            m(cen, k) < m(dec, k),
            "{k}: centralized {} vs decentralized {}",
            m(cen, k),
            m(dec, k)
        );
    }
    let gains = &cen["central_gains"];
    for k in ["z_n_s_per_m", "phi_n_m_s_per_rad", "theta_n_m_s_per_rad"] {
        assert!(gains[k].as_f64().is_some_and(|g| g > 0.0), "{k} in {gains}");
    }
    assert!(dec["central_gains"].is_null());
}
