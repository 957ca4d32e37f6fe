//! Identification (2.22): known parameters come back from synthetic records.

use models::damper::identify::{Cycle, FitError, fit_cycles, split_cycles};
use models::damper::{DamperDataSet, LumpedParameters};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::f64::consts::PI;

/// Samples per cycle, as a 1 kHz rig records a 1 Hz cycle.
const SAMPLES: usize = 1000;

/// A record of `cycles` cycles per frequency of x = X sin ωt through `p`, with Gaussian noise of
/// `noise` times the peak force.
fn record(
    p: &LumpedParameters,
    freqs: &[f64],
    amp: f64,
    cycles: usize,
    noise: f64,
    seed: u64,
) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let (mut t, mut x, mut f) = (vec![], vec![], vec![]);
    let mut t0 = 0.0;
    for &hz in freqs {
        let w = 2.0 * PI * hz;
        let n = SAMPLES * cycles;
        let dt = 1.0 / (hz * SAMPLES as f64);
        let peak = (0..SAMPLES)
            .map(|k| {
                p.rig_force(
                    amp * (w * k as f64 * dt).sin(),
                    amp * w * (w * k as f64 * dt).cos(),
                    0.0,
                )
                .abs()
            })
            .fold(0.0, f64::max);
        for k in 0..n {
            let tk = k as f64 * dt;
            let (xs, v, a) =
                (amp * (w * tk).sin(), amp * w * (w * tk).cos(), -amp * w * w * (w * tk).sin());
            // Box–Muller from two uniforms.
            let (u1, u2): (f64, f64) = (rng.random_range(1e-12..1.0), rng.random_range(0.0..1.0));
            let gauss = (-2.0 * u1.ln()).sqrt() * (2.0 * PI * u2).cos();
            t.push(t0 + tk);
            x.push(xs);
            f.push(p.rig_force(xs, v, a) + noise * peak * gauss);
        }
        t0 += n as f64 * dt + 0.5;
    }
    (t, x, f)
}

fn truth() -> LumpedParameters {
    // The efv damper at 100 °C and 1.0 A, where the stiffness force is well above the noise.
    DamperDataSet::builtin("efv").unwrap().model_at(100.0).unwrap().at(1.0)
}

/// From 1 in stroke records at 1, 2.5 and 4 Hz with noise of 2 % of the peak force, all seven
/// parameters come back within 5 %. (Several frequencies are needed to separate k_d from m_f,
/// 2.29; the stroke must make k_d x stand above the noise.)
#[test]
fn parameters_come_back_within_five_percent() {
    let p = truth();
    let (t, x, f) = record(&p, &[1.0, 2.5, 4.0], 0.0254, 8, 0.02, 9);
    let cycles = split_cycles(&t, &x, &f, None, None).unwrap();
    assert!(cycles.len() >= 20, "{} cycles", cycles.len());
    let refs: Vec<&Cycle> = cycles.iter().collect();
    let fit = fit_cycles(&refs).unwrap();
    let names = ["f0", "k_d", "c_po", "m_f", "f_y", "lambda1", "lambda2"];
    for ((name, got), want) in names.iter().zip(fit.params.to_array()).zip(p.to_array()) {
        assert!((got / want - 1.0).abs() < 0.05, "{name}: {got} vs {want} ({fit:?})");
    }
}

/// On noise-free single-frequency cycles the model reproduces each loop: energy error below
/// 1 % and CCF above 0.99 (2.5.1), although k_d and m_f are only known through γ (2.29).
#[test]
fn noise_free_loops_are_reproduced() {
    let p = truth();
    let (t, x, f) = record(&p, &[4.0], 0.00762, 3, 0.0, 1);
    let cycles = split_cycles(&t, &x, &f, None, None).unwrap();
    let refs: Vec<&Cycle> = cycles.iter().collect();
    let fit = fit_cycles(&refs).unwrap();
    assert!(fit.energy_error_percent < 1.0, "{fit:?}");
    assert!(fit.ccf > 0.99, "{fit:?}");
    let omega = 2.0 * PI * 4.0;
    assert!(
        (fit.params.gamma(omega) / p.gamma(omega) - 1.0).abs() < 0.02,
        "γ {} vs {}",
        fit.params.gamma(omega),
        p.gamma(omega)
    );
}

/// Bad data is a clear error.
#[test]
fn bad_records() {
    let p = truth();
    let (t, x, f) = record(&p, &[4.0], 0.00762, 2, 0.0, 1);
    assert!(fit_cycles(&[]).is_err());
    let short = split_cycles(&t[..150], &x[..150], &f[..150], None, None).unwrap();
    assert!(short.is_empty(), "less than a cycle yields no complete cycle");
    let mut nan = f.clone();
    nan[10] = f64::NAN;
    assert!(matches!(
        split_cycles(&t, &x, &nan, None, None),
        Err(FitError::NonFinite { index: 10, what: "force", .. })
    ));
}
