//! End-to-end checks of `mrsim fit`: a record made from a known data set comes back as a data
//! set every command loads, with the parameters it was made from; bad records are errors.

mod common;

use common::mrsim;
use models::damper::DamperDataSet;
use std::f64::consts::PI;
use std::path::PathBuf;

fn scratch(name: &str) -> PathBuf {
    common::scratch("cli_fit", name)
}

/// A rig record of the efv damper at 100 °C: currents 0, 1 and 2.5 A, each at 1, 2.5 and 4 Hz
/// with a 1 in stroke, sampled 1000 times per cycle, segments separated by pauses.
fn write_record(path: &PathBuf) {
    let model = DamperDataSet::builtin("efv").unwrap().model_at(100.0).unwrap();
    let mut text = String::from("time_s,displacement_m,force_n,temperature_c,current_a\n");
    let mut t0 = 0.0;
    for phi in [0.0, 1.0, 2.5] {
        let p = model.at(phi);
        for hz in [1.0, 2.5, 4.0] {
            let w = 2.0 * PI * hz;
            let dt = 1.0 / (1000.0 * hz);
            for k in 0..4000 {
                let t = k as f64 * dt;
                let (x, v, a) = (
                    0.0254 * (w * t).sin(),
                    0.0254 * w * (w * t).cos(),
                    -0.0254 * w * w * (w * t).sin(),
                );
                text.push_str(&format!(
                    "{:?},{x:?},{:?},100.0,{phi:?}\n",
                    t0 + t,
                    p.rig_force(x, v, a)
                ));
            }
            t0 += 4000.0 * dt + 1.0;
        }
    }
    std::fs::write(path, text).unwrap();
}

#[test]
fn fitted_data_set_loads_everywhere_and_matches() {
    let (record, out, json) = (scratch("rig.csv"), scratch("fitted.toml"), scratch("fit.json"));
    write_record(&record);
    let o = mrsim(&[
        "fit",
        "--record",
        record.to_str().unwrap(),
        "--dataset-out",
        out.to_str().unwrap(),
        "--json",
        json.to_str().unwrap(),
        "--plot-loops",
        scratch("loops.svg").to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = common::read_json(&json);
    let truth = DamperDataSet::builtin("efv").unwrap().model_at(100.0).unwrap();
    for g in v["groups"].as_array().unwrap() {
        let want = truth.at(g["current_a"].as_f64().unwrap()).to_array();
        let p = &g["params"];
        let got = ["f0", "k_d", "c_po", "m_f", "f_y", "lambda1", "lambda2"]
            .map(|k| p[k].as_f64().unwrap());
        for (k, (a, b)) in got.iter().zip(want).enumerate() {
            // m_f is zero at 0 A (2.5.2.2): compare it absolutely.
            let ok = if b.abs() < 1e-3 { a.abs() < 0.05 } else { (a / b - 1.0).abs() < 0.02 };
            assert!(ok, "group {g}: parameter {k}: {a} vs {b}");
        }
        assert!(
            g["energy_error_percent"].as_f64().unwrap() < 1.0 && g["ccf"].as_f64().unwrap() > 0.99
        );
    }
    let loaded =
        DamperDataSet::from_toml("fitted", &std::fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(loaded.table.len(), 1);
    let o = mrsim(&[
        "damper",
        "--dataset",
        out.to_str().unwrap(),
        "--current",
        "1.0",
        "--temperature",
        "100",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

#[test]
fn bad_records_are_errors() {
    let cases = [
        ("nan.csv", "time_s,displacement_m,force_n\n0,0,0\n0.001,NaN,0\n", "not a finite number"),
        (
            "backwards.csv",
            "time_s,displacement_m,force_n\n0,0,0\n0.002,0,0\n0.001,0,0\n",
            "does not increase",
        ),
        (
            "short.csv",
            "time_s,displacement_m,force_n\n0,0,0\n0.001,0.1,1\n0.002,0.2,2\n",
            "complete cycle",
        ),
        ("columns.csv", "time_s,x,force_n\n0,0,0\n", "missing column `displacement_m`"),
    ];
    for (name, text, needle) in cases {
        let p = scratch(name);
        std::fs::write(&p, text).unwrap();
        let o = mrsim(&["fit", "--record", p.to_str().unwrap()]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success() && err.contains(needle), "{name}: {err}");
    }
}
