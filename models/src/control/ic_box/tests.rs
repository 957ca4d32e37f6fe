use super::*;
use std::f64::consts::PI;

const H: f64 = 1e-3;

/// Inputs of an upper attachment moving as z = amp (w t − sin wt) (at rest and unaccelerated at
/// t = 0, where the box zeroes itself) on a damper stroking as q = q* + amp_q (1 − cos w_q t),
/// read by a level accelerometer; with the exact ż and q̇.
fn harmonic(t: f64) -> (LegInputs, f64, f64) {
    let (amp, w) = (0.01, 2.0 * PI * 1.5);
    let (amp_q, w_q) = (0.004, 2.0 * PI * 2.5);
    let u = LegInputs {
        stroke_m: -0.0762 + amp_q * (1.0 - (w_q * t).cos()),
        accel_body_mps2: [0.0, 0.0, G + amp * w * w * (w * t).sin()],
        ..Default::default()
    };
    (u, amp * w * (1.0 - (w * t).cos()), amp_q * w_q * (w_q * t).sin())
}

/// With no noise, range, converter steps or high-pass and a sample every step, the box's
/// estimates are the exact signals up to its discretization: the trapezoidal integral of the
/// acceleration is off the velocity by h²/12 (ä(t) − ä(0)), at most amp w³ h² / 6 = 1.4e-6 m/s,
/// and the backward difference of the stroke lags by half a sample (amp_q w_q² h / 2 =
/// 5e-4 m/s).
#[test]
fn an_exact_box_measures_the_exact_signals() {
    let mut b = IcBox::new(IcBoxSpec::exact(1.0 / H));
    let (mut worst_v, mut worst_q) = (0.0f64, 0.0f64);
    for k in 0..2000 {
        let t = k as f64 * H;
        let (u, vel_z, q_dot) = harmonic(t);
        assert_eq!(b.samples_in(H), Some(1));
        let s = b.sample(&u);
        worst_v = worst_v.max((s.vel_z_mps - vel_z).abs());
        if k > 0 {
            worst_q = worst_q.max((s.stroke.q_dot - q_dot).abs());
        }
        assert_eq!(s.stroke.q, u.stroke_m, "an exact stroke sensor reads the stroke");
    }
    let (amp, w) = (0.01, 2.0 * PI * 1.5);
    assert!(worst_v <= amp * w.powi(3) * H * H / 6.0 * 1.01, "velocity off by {worst_v} m/s");
    let (amp_q, w_q) = (0.004, 2.0 * PI * 2.5);
    assert!(worst_q <= 0.5 * amp_q * w_q * w_q * H * 1.01, "stroke rate off by {worst_q} m/s");
}

/// A bias the accelerometer takes on after the box zeroed itself: integrated purely, the
/// velocity grows as bias·t; behind the high-pass (4.3.2) it settles at bias/ω_c and stays.
#[test]
fn the_highpass_rejects_a_constant_bias() {
    let bias = 0.05;
    let run = |highpass_hz: f64, seconds: f64| {
        let spec = IcBoxSpec { highpass_hz, ..IcBoxSpec::exact(1.0 / H) };
        let mut b = IcBox::new(spec);
        let at_rest = LegInputs { accel_body_mps2: [0.0, 0.0, G], ..Default::default() };
        b.sample(&at_rest);
        let biased = LegInputs { accel_body_mps2: [0.0, 0.0, G + bias], ..at_rest };
        let steps = (seconds / H).round() as usize;
        (0..steps).map(|_| b.sample(&biased).vel_z_mps).last().unwrap()
    };
    let pure = run(0.0, 100.0);
    assert!((pure - bias * (100.0 - 0.5 * H)).abs() < 1e-9, "pure integral {pure}");
    let settled = bias / (2.0 * PI * HIGHPASS_HZ);
    let (at_50, at_100) = (run(HIGHPASS_HZ, 50.0), run(HIGHPASS_HZ, 100.0));
    assert!((at_100 / settled - 1.0).abs() < 0.01, "{at_100} against {settled}");
    assert!((at_100 - at_50).abs() < 1e-3 * settled, "still drifting: {at_50} → {at_100}");
}

/// The first sample starts the estimator from the plant's own state (a run starts mid-motion)
/// and the next ones integrate from there: at rest, unaccelerated, the velocity stays.
#[test]
fn the_first_sample_starts_from_the_plant_state() {
    let mut b = IcBox::new(IcBoxSpec::exact(1.0 / H));
    let u = LegInputs {
        stroke_m: -0.07,
        stroke_velocity_mps: 0.1,
        upper_velocity_z_mps: 0.3,
        upper_displacement_z_m: 0.002,
        accel_body_mps2: [0.0, 0.0, G],
        ..Default::default()
    };
    let first = b.sample(&u);
    assert_eq!(first, u.signals());
    let next = b.sample(&u);
    assert_eq!(next.vel_z_mps, 0.3);
    assert!((next.disp_z_m - (0.002 + 0.3 * H)).abs() < 1e-15);
}

/// Readings beyond ±6 g clip (5.4's "6 g MEMS accelerometer"): 10 g on top of gravity is seen
/// as 6 g, 5 g once the zero (1 g) is taken off, and integrates as such.
#[test]
fn the_accelerometer_clips_at_six_g() {
    let spec = IcBoxSpec {
        accelerometer: Accelerometer {
            range_mps2: ACCELEROMETER_RANGE_MPS2,
            ..IcBoxSpec::exact(1.0).accelerometer
        },
        ..IcBoxSpec::exact(1.0 / H)
    };
    let mut b = IcBox::new(spec);
    b.sample(&LegInputs { accel_body_mps2: [0.0, 0.0, G], ..Default::default() });
    let shock = LegInputs { accel_body_mps2: [0.0, 0.0, 11.0 * G], ..Default::default() };
    let n = 100;
    let v = (0..n).map(|_| b.sample(&shock).vel_z_mps).last().unwrap();
    let expected = 5.0 * G * H * (n as f64 - 0.5);
    assert!((v - expected).abs() < 1e-9 * expected, "{v} against {expected}");
}

/// The box samples on its own clock and holds between samples: at 250 Hz and 1 ms steps, one
/// step in four holds a sample; a step shorter than the period by a rounding error does not
/// lose one.
#[test]
fn the_box_samples_on_its_own_clock() {
    let mut b = IcBox::new(IcBoxSpec::exact(250.0));
    let pattern: Vec<u32> = (0..8).map(|_| b.samples_in(H).unwrap()).collect();
    assert_eq!(pattern, [1, 0, 0, 0, 1, 0, 0, 0]);
    let mut b = IcBox::new(IcBoxSpec::exact(1.0 / H));
    let total: u32 = (0..10_000).map(|_| b.samples_in(H).unwrap()).sum();
    assert_eq!(total, 10_000);
    let mut b = IcBox::new(IcBoxSpec::exact(1000.0));
    assert_eq!(b.samples_in(4.5e-3), Some(5), "instants 0, 1, 2, 3 and 4 ms");
    assert_eq!(b.samples_in(100.0), None, "1e5 samples in one step are refused");
}

/// The noise comes from the box's seeded stream: the same seed gives the same readings, another
/// seed others, and a state taken mid-run continues bit for bit (FMU snapshots).
#[test]
fn the_noise_is_seeded_and_restorable() {
    let spec = IcBoxSpec::datasheet(0.1524);
    let run = |from: usize, to: usize, b: &mut IcBox| -> Vec<LegSignals> {
        (from..to).map(|k| b.sample(&harmonic(k as f64 * H).0)).collect()
    };
    let straight = |spec: IcBoxSpec| run(0, 400, &mut IcBox::new(spec));
    let a = straight(spec);
    assert_eq!(a, straight(spec));
    assert_ne!(a, straight(IcBoxSpec { seed: 2, ..spec }));
    let mut b = IcBox::new(spec);
    run(0, 200, &mut b);
    let saved = b.state();
    run(200, 250, &mut b);
    b.set_state(saved);
    assert_eq!(a[200..], run(200, 400, &mut b), "the run resumed from its snapshot");
}

/// The data-sheet box's noise is what its spec says: the stroke's scatter about a fixed stroke
/// lies between the sensor's RMS and that RMS with the converter's step²/12 added (where between
/// depends on where the stroke sits on the converter's grid), and every reading is on the grid.
#[test]
fn the_stroke_noise_has_its_rms() {
    let spec = IcBoxSpec::datasheet(0.1524);
    let mut b = IcBox::new(spec);
    let u = LegInputs { stroke_m: -0.0762, accel_body_mps2: [0.0, 0.0, G], ..Default::default() };
    let q: Vec<f64> = (0..20_000).map(|_| b.sample(&u).stroke.q).collect();
    let mean = q.iter().sum::<f64>() / q.len() as f64;
    let rms = (q.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / q.len() as f64).sqrt();
    let s = &spec.stroke;
    let expected = (s.noise_m.powi(2) + s.resolution_m.powi(2) / 12.0).sqrt();
    assert!(rms > 0.98 * s.noise_m && rms < 1.02 * expected, "{rms} against {expected}");
    assert!(q.iter().all(|x| ((x / s.resolution_m).round() * s.resolution_m - x).abs() < 1e-15));
}

/// Parameters out of range are refused by name.
#[test]
fn bad_parameters_are_named() {
    let ok = IcBoxSpec::datasheet(0.1524);
    assert!(ok.check().is_ok());
    for (spec, name) in [
        (IcBoxSpec { sample_rate_hz: 0.0, ..ok }, "ic_box_sample_rate_hz"),
        (IcBoxSpec { sample_rate_hz: f64::NAN, ..ok }, "ic_box_sample_rate_hz"),
        (IcBoxSpec { highpass_hz: 400.0, ..ok }, "ic_box_highpass_hz"),
        (IcBoxSpec { derivative_corner_hz: -1.0, ..ok }, "ic_box_derivative_corner_hz"),
        (ok.with_noise_scale(f64::INFINITY), "accelerometer noise density"),
    ] {
        assert_eq!(spec.check().unwrap_err().0, name);
    }
}

/// The converter puts the command on its grid of φ_max/4096 and within [0, φ_max].
#[test]
fn the_current_is_converted() {
    let b = IcBox::new(IcBoxSpec::datasheet(0.1524));
    let step = 2.5 / 4096.0;
    let c = b.convert_current(1.0001, 2.5);
    assert!(((c / step).round() - c / step).abs() < 1e-9 && (c - 1.0001).abs() <= 0.5 * step);
    assert_eq!(b.convert_current(3.0, 2.5), 2.5);
    assert_eq!(b.convert_current(-0.1, 2.5), 0.0);
}
