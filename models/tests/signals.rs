//! Checks of disturbance synthesis, spectral estimates and the metrics of table 5.1.

use models::metrics::{MetricOptions, ModeFrequencies, compute};
use models::signals::{
    DisturbanceKind, FloorRecord, RecordError, RecordQuantity, WelchOptions, band_rms, synthesize,
    welch,
};
use models::units::G;

fn rms(x: &[f64]) -> f64 {
    (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt()
}

/// The Welch PSD of a synthesized record follows its target: ≥ 90 % of the bins between 0.5 and
/// 10 Hz within ±1.5 dB, and the RMS within 2 %, on every axis and for both spectra.
#[test]
fn synthesized_psd_follows_its_target() {
    let dt = 1e-3;
    for kind in
        [DisturbanceKind::Colored, DisturbanceKind::Launch, DisturbanceKind::ColoredDelivered]
    {
        let spec = kind.spectrum();
        let rec = synthesize(&spec, 240.0, dt, 1);
        for axis in 0..3 {
            let psd = welch(
                &rec.acc[axis],
                1.0 / dt,
                &WelchOptions { resolution_hz: 0.25, ..Default::default() },
            );
            // From 0.5 Hz, or one bin above the spectrum's own lower edge where that is higher.
            let lo = (spec.low_frequency_limit() + 0.25).max(0.5);
            let (mut inside, mut total) = (0, 0);
            for (&f, &s) in psd.frequency_hz.iter().zip(&psd.value) {
                // Bins whose width straddles a corner of the spectrum are excluded.
                if f < lo || f > 9.75 || (kind == DisturbanceKind::Launch && (f - 4.0).abs() < 0.3)
                {
                    continue;
                }
                total += 1;
                let target = spec.psd(axis, f);
                if (10.0 * (s / target).log10()).abs() <= 1.5 {
                    inside += 1;
                }
            }
            assert!(
                inside * 10 >= total * 9,
                "{kind:?} axis {axis}: {inside} of {total} bins within 1.5 dB"
            );
            let r = rms(&rec.acc[axis]);
            assert!(
                (r / spec.rms(axis) - 1.0).abs() < 0.02,
                "{kind:?} axis {axis}: RMS {r} vs {}",
                spec.rms(axis)
            );
        }
    }
}

/// The same seed gives the identical series, another seed another one; displacement
/// differentiated twice returns the acceleration (central differences, O((ωh)²)).
#[test]
fn synthesis_is_deterministic_and_consistent() {
    let spec = DisturbanceKind::Colored.spectrum();
    let a = synthesize(&spec, 20.0, 1e-3, 42);
    let b = synthesize(&spec, 20.0, 1e-3, 42);
    let c = synthesize(&spec, 20.0, 1e-3, 43);
    assert_eq!(a, b);
    assert_ne!(a.acc[0], c.acc[0]);
    let h = a.dt;
    for axis in 0..3 {
        let d = &a.disp[axis];
        let err: f64 = (1..d.len() - 1)
            .map(|k| ((d[k + 1] - 2.0 * d[k] + d[k - 1]) / (h * h) - a.acc[axis][k]).abs())
            .fold(0.0, f64::max);
        assert!(err < 2e-3 * rms(&a.acc[axis]) * 4.0, "axis {axis}: {err}");
        let v = &a.vel[axis];
        let err_v: f64 = (1..d.len() - 1)
            .map(|k| ((d[k + 1] - d[k - 1]) / (2.0 * h) - v[k]).abs())
            .fold(0.0, f64::max);
        assert!(err_v < 1e-3 * rms(v) * 4.0, "axis {axis}: {err_v}");
        // No drift: the displacement is periodic with zero mean.
        assert!(d.iter().sum::<f64>().abs() / (d.len() as f64) < 1e-9);
    }
}

/// A rigid floor-to-corner path reproduces the Rigid rows of tables 5.2 (Colored as measured on
/// the shake table) and 5.3 (Rep. Launch) within 5 % per axis, and their composite m8.
#[test]
fn rigid_path_reproduces_the_tables() {
    for (kind, table, m8) in [
        (DisturbanceKind::ColoredMeasured, [0.786, 0.608, 0.394], 1.07),
        (DisturbanceKind::ColoredDelivered, [0.786, 0.608, 0.394], 1.016),
        (DisturbanceKind::Launch, [1.59, 1.30, 0.494], 2.11),
    ] {
        let rec = synthesize(&kind.spectrum(), 60.0, 1e-3, 1);
        let f = ModeFrequencies {
            rocking1_x: 0.58,
            rocking1_y: 0.45,
            rocking2_x: 2.79,
            rocking2_y: 2.78,
            vertical: 1.93,
            yaw: 1.88,
        };
        let zero = [vec![0.0; rec.len()], vec![0.0; rec.len()], vec![0.0; rec.len()]];
        let m = compute(&rec.acc, &zero, Some(&rec.acc), 1000.0, &f, &MetricOptions::default());
        for (axis, (rms, want)) in m.rms_axis_mps2.iter().zip(table).enumerate() {
            let g = rms / G;
            assert!((g / want - 1.0).abs() < 0.05, "{kind:?} axis {axis}: {g} g vs {want}");
        }
        assert!((m.display()[7] / m8 - 1.0).abs() < 0.05, "{kind:?}: m8 {}", m.display()[7]);
        // A rigid path transmits everything: each axis' pseudo-transmissibility is 1, so m̂1–m̂5
        // are 1, and m̂6, m̂7 combine two and three axes by f of table 5.1: √2 and √3 — where
        // the floor excites the band. The Launch floor has nothing below 1 Hz (fig. 5.24), so
        // its m̂1 and m̂2 (0.58 and 0.45 Hz) are undefined, each with its reason.
        let expected = [1.0, 1.0, 1.0, 1.0, 1.0, 2f64.sqrt(), 3f64.sqrt()];
        for (k, (h, e)) in m.m_hat.unwrap().iter().zip(expected).enumerate() {
            if kind == DisturbanceKind::Launch && k < 2 {
                assert!(h.is_nan(), "{kind:?}: m̂{} = {h} on an empty band", k + 1);
                let name = format!("m̂{}", k + 1);
                assert!(m.m_hat_undefined.iter().any(|n| n.starts_with(&name)), "{name}");
            } else {
                assert!((h - e).abs() < 1e-9, "{kind:?}: m̂{} = {h}", k + 1);
            }
        }
    }
}

/// Band RMS of a sum of sines equals the analytic A/√2 of the sine inside the band; m8 equals the
/// time-domain RMS and the PSD integral equals the variance (Parseval).
#[test]
fn band_rms_and_parseval() {
    let (fs, n) = (200.0, 200_000);
    let sines = [(0.5, 0.3), (1.9, 1.0), (2.8, 0.6), (8.0, 0.2)];
    let x: Vec<f64> = (0..n)
        .map(|k| {
            let t = k as f64 / fs;
            sines.iter().map(|(f, a)| a * (2.0 * std::f64::consts::PI * f * t).sin()).sum()
        })
        .collect();
    let psd = welch(&x, fs, &WelchOptions::default());
    for (f, a) in sines {
        let b = band_rms(&psd, f - 0.2, f + 0.2);
        assert!((b - a / 2f64.sqrt()).abs() < 2e-3 * a, "{f} Hz: {b} vs {}", a / 2f64.sqrt());
    }
    let variance = x.iter().map(|v| v * v).sum::<f64>() / n as f64;
    let integral: f64 = psd.value.iter().sum::<f64>() * psd.df();
    assert!((integral / variance - 1.0).abs() < 1e-3, "{integral} vs {variance}");
    let f = ModeFrequencies {
        rocking1_x: 0.5,
        rocking1_y: 0.45,
        rocking2_x: 2.8,
        rocking2_y: 2.7,
        vertical: 1.9,
        yaw: 1.2,
    };
    let zero = vec![0.0; n];
    let m = compute(
        &[x.clone(), zero.clone(), zero.clone()],
        &[zero.clone(), zero.clone(), zero],
        None,
        fs,
        &f,
        &MetricOptions::default(),
    );
    assert!((m.m[7] - variance.sqrt()).abs() < 1e-12);
    assert!((m.m[0] - 0.3 / 2f64.sqrt()).abs() < 2e-3, "m1 {}", m.m[0]);
    assert!((m.m[2] - 0.6 / 2f64.sqrt()).abs() < 2e-3 * 0.6, "m3 {}", m.m[2]);
    assert!((m.m[6] - 0.2 / 2f64.sqrt()).abs() < 2e-3 * 0.2, "m7 {}", m.m[6]);
}

/// Measured records: resampling reproduces a smooth record; unsorted times and NaN are named.
#[test]
fn measured_records() {
    let t: Vec<f64> = (0..=400).map(|k| k as f64 * 0.005).collect();
    let w = 2.0 * std::f64::consts::PI * 1.5;
    let v: Vec<[f64; 3]> =
        t.iter().map(|t| [0.01 * (w * t).sin(), 0.0, 0.002 * (w * t).cos()]).collect();
    let rec = FloorRecord::from_samples(
        &t,
        &v,
        RecordQuantity::Displacement,
        1e-3,
        ["disp_x_m", "disp_y_m", "disp_z_m"],
    )
    .unwrap();
    assert_eq!(rec.len(), 2001);
    let (d, vel, acc) = rec.at(1.0);
    assert!((d[0] - 0.01 * (w * 1.0).sin()).abs() < 1e-5);
    assert!((vel[0] - 0.01 * w * (w * 1.0).cos()).abs() < 2e-3 * 0.01 * w);
    assert!((acc[0] + 0.01 * w * w * (w * 1.0).sin()).abs() < 0.02 * 0.01 * w * w);
    let mut bad = t.clone();
    bad.swap(10, 11);
    let err =
        FloorRecord::from_samples(&bad, &v, RecordQuantity::Displacement, 1e-3, ["a", "b", "c"])
            .unwrap_err();
    assert!(matches!(err, RecordError::Unsorted { row: 12, .. }), "{err}");
    let mut nan = v.clone();
    nan[5][2] = f64::NAN;
    let err = FloorRecord::from_samples(
        &t,
        &nan,
        RecordQuantity::Displacement,
        1e-3,
        ["x", "y", "disp_z_m"],
    )
    .unwrap_err();
    assert!(err.to_string().contains("row 6, column `disp_z_m`"), "{err}");
}

/// A record is bounded where it enters, before anything is allocated: a span under
/// MIN_SPAN_S (4 rows over 1.5 ms once panicked in the second difference), a span that would
/// need more than MAX_SAMPLES (a last time of 1e7 s once allocated 80 GB and aborted), a step
/// that is not a positive number or so small that the samples overflow, and values whose
/// differences overflow f64 are each an error naming the problem.
#[test]
fn a_record_is_bounded_where_it_enters() {
    use models::signals::{MAX_SAMPLES, MIN_SPAN_S};
    let cols = ["x", "y", "z"];
    let values = |n: usize, x: f64| vec![[x, -x, x]; n];
    let rec = |t: &[f64], v: &[[f64; 3]], dt: f64| {
        FloorRecord::from_samples(t, v, RecordQuantity::Displacement, dt, cols)
    };
    let brief = rec(&[0.0, 0.0005, 0.001, 0.0015], &values(4, 0.0), 1e-3).unwrap_err();
    assert!(matches!(brief, RecordError::TooBrief { .. }), "{brief}");
    assert!(brief.to_string().contains(&format!("at least {MIN_SPAN_S} s")), "{brief}");
    let long = rec(&[0.0, 1.0, 2.0, 1e7], &values(4, 0.0), 1e-3).unwrap_err();
    assert!(matches!(long, RecordError::TooLong { .. }), "{long}");
    assert!(long.to_string().contains(&MAX_SAMPLES.to_string()), "{long}");
    let t = [0.0, 1.0, 2.0, 3.0];
    for dt in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
        let e = rec(&t, &values(4, 0.0), dt).unwrap_err();
        assert!(matches!(e, RecordError::BadStep(_)), "dt = {dt}: {e}");
    }
    assert!(matches!(rec(&t, &values(4, 0.0), 1e-300), Err(RecordError::TooLong { .. })));
    let mut huge = values(4, 1e308);
    huge[2] = [-1e308, 1e308, -1e308];
    let e = rec(&t, &huge, 1e-3).unwrap_err();
    assert!(matches!(e, RecordError::NotFiniteMotion { .. }), "{e}");
    // The bounds themselves are accepted: one second, and a grid of exactly MAX_SAMPLES.
    assert_eq!(rec(&[0.0, 0.4, 0.7, 1.0], &values(4, 0.0), 1e-3).unwrap().len(), 1001);
    let span = (MAX_SAMPLES - 1) as f64 * 1e-3;
    assert!(rec(&[0.0, 1.0, 2.0, span], &values(4, 0.0), 1e-3).is_ok());
}

/// H1 recovers a known linear path: y = 0.4 x delayed by 3 samples has |H1| = 0.4 at every
/// frequency with input power (the delay only turns the phase).
#[test]
fn h1_recovers_a_known_gain() {
    use models::signals::h1_transmissibility;
    let rec = synthesize(&DisturbanceKind::Colored.spectrum(), 120.0, 1e-3, 3);
    let x = &rec.acc[0];
    let y: Vec<f64> = (0..x.len()).map(|k| if k >= 3 { 0.4 * x[k - 3] } else { 0.0 }).collect();
    let h = h1_transmissibility(
        x,
        &y,
        1000.0,
        &WelchOptions { resolution_hz: 0.25, ..Default::default() },
    );
    for (&f, &v) in h.frequency_hz.iter().zip(&h.value) {
        if (1.0..9.5).contains(&f) {
            assert!((v - 0.4).abs() < 0.01, "{f} Hz: |H1| = {v}");
        }
    }
}

/// The delivered floor's shaping (`signals::delivered`): its PSD integrates exactly (Simpson, on
/// a fine grid independent of the solver's) to table 5.4's Rigid row in every constrained band
/// and to the axis power, its factor is continuous and never leaves the range of its knots (no
/// overshoot between constraints), and a synthesized record keeps every phase of the
/// unconditioned draw (conditioning rescales lines only).
#[test]
fn delivered_floor_meets_its_constraints() {
    let spec = DisturbanceKind::ColoredDelivered.spectrum();
    let shaping = spec.shaping.clone().expect("the delivered floor is shaped");
    let power = |axis: usize, lo: f64, hi: f64| {
        let n = 20_000;
        let h = (hi - lo) / n as f64;
        (0..n)
            .map(|k| {
                0.5 * h
                    * (spec.psd(axis, lo + k as f64 * h) + spec.psd(axis, lo + (k + 1) as f64 * h))
            })
            .sum::<f64>()
            / (G * G)
    };
    let band = |c: f64| (c - 0.2, c + 0.2);
    let close = |got: f64, want: f64, what: &str| {
        assert!((got / want - 1.0).abs() < 1e-4, "{what}: {got} g² against {want}");
    };
    let (x1, x3, y4, z5) = (band(0.58), band(2.79), band(2.78), band(1.93));
    close(power(0, x1.0, x1.1), 0.013f64.powi(2), "m1 band");
    close(power(0, x3.0, x3.1), 0.060f64.powi(2), "m3 band");
    close(power(1, y4.0, y4.1), 0.062f64.powi(2), "m4 band");
    close(power(2, z5.0, z5.1), 0.046f64.powi(2), "m5 band");
    let (y6, h7) = (band(1.88), band(8.0));
    close(power(0, y6.0, y6.1) + power(1, y6.0, y6.1), 0.059f64.powi(2), "m6 band");
    close((0..3).map(|a| power(a, h7.0, h7.1)).sum(), 0.284f64.powi(2), "m7 band");
    let m8: f64 = (0..3).map(|a| power(a, 0.2, 10.0)).sum::<f64>().sqrt();
    // Table 5.2's axis RMS combine to 1.069 g (printed 1.07).
    let table_5_2 = (0.786f64.powi(2) + 0.608f64.powi(2) + 0.394f64.powi(2)).sqrt();
    close(m8 * m8, 1.016 * table_5_2, "m8² (the geometric mean of tables 5.4 and 5.2)");
    for s in &shaping {
        let (lo, hi) = s.knots.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), k| {
            (a.min(k.1.exp()), b.max(k.1.exp()))
        });
        let mut last = s.factor(0.2);
        for k in 1..=9800 {
            let f = 0.2 + k as f64 * 1e-3;
            let r = s.factor(f);
            assert!(r >= lo * (1.0 - 1e-12) && r <= hi * (1.0 + 1e-12), "overshoot at {f} Hz");
            assert!((r / last - 1.0).abs() < 0.01, "factor jumps at {f} Hz");
            last = r;
        }
    }
    // Conditioning rescales the lines of the drawn realization and keeps their phases.
    let conditioned = synthesize(&spec, 60.0, 1e-3, 5);
    let plain = synthesize(
        &models::signals::FloorSpectrum { realization: None, ..spec.clone() },
        60.0,
        1e-3,
        5,
    );
    let fft = |x: &[f64]| {
        let mut planner = realfft::RealFftPlanner::<f64>::new();
        let r2c = planner.plan_fft_forward(x.len());
        let mut input = x.to_vec();
        let mut out = r2c.make_output_vec();
        r2c.process(&mut input, &mut out).unwrap();
        out
    };
    let (a, b) = (fft(&conditioned.acc[0]), fft(&plain.acc[0]));
    let largest = b[1..].iter().map(|c| c.norm()).fold(0.0, f64::max);
    for (p, q) in a.iter().zip(&b).skip(1).filter(|(_, q)| q.norm() > 1e-9 * largest) {
        let turn = (p / q).arg().abs();
        assert!(turn < 1e-6, "a line's phase moved by {turn} rad");
    }
}
