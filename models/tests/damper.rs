//! Physics checks of the lumped damper model, its data sets, its inverse and the coil lag.

use models::damper::{
    CoilLag, DamperDataSet, DataSetError, InverseOutcome, LumpedDamper, LumpedParameters,
    StrokeState, loop_energy,
};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::f64::consts::PI;

/// Samples one cycle of x = X sin ωt through the rig force (2.16).
fn rig_loop(
    p: &LumpedParameters,
    amp: f64,
    omega: f64,
    n: usize,
) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let (mut t, mut x, mut f) = (vec![], vec![], vec![]);
    for k in 0..=n {
        let tk = 2.0 * PI / omega * k as f64 / n as f64;
        let (xk, vk, ak) = (
            amp * (omega * tk).sin(),
            amp * omega * (omega * tk).cos(),
            -amp * omega * omega * (omega * tk).sin(),
        );
        t.push(tk);
        x.push(xk);
        f.push(p.rig_force(xk, vk, ak));
    }
    (t, x, f)
}

/// A purely viscous damper dissipates E = π c ω X² per cycle (2.23 with f = c ẋ), and the
/// stiffness, inertia and offset terms are conservative: adding them leaves E unchanged.
#[test]
fn viscous_loop_dissipates_pi_c_omega_x_squared() {
    let (c, amp, omega) = (500.0, 0.00635, 2.0 * PI * 2.0);
    let viscous = LumpedParameters {
        f0: 0.0,
        k_d: 0.0,
        c_po: c,
        m_f: 0.0,
        f_y: 0.0,
        lambda1: 0.0,
        lambda2: 0.0,
    };
    let (_, x, f) = rig_loop(&viscous, amp, omega, 4000);
    let e = loop_energy(&x, &f, omega);
    let exact = PI * c * omega * amp * amp;
    assert!((e.energy_j - exact).abs() < 1e-6 * exact, "{} vs {exact}", e.energy_j);
    assert!((e.equivalent_damping_n_s_per_m - c).abs() < 1e-6 * c);

    let conservative = LumpedParameters { f0: 300.0, k_d: 1e4, m_f: 5.0, ..viscous };
    let (_, x, f) = rig_loop(&conservative, amp, omega, 4000);
    assert!((loop_energy(&x, &f, omega).energy_j - exact).abs() < 1e-6 * exact);
}

/// A Coulomb-like yield force f_y (λ2 → large, λ1 = 0) dissipates 4 f_y X per cycle, so its
/// equivalent damping is 4 f_y / (π ω X) (3.15).
#[test]
fn yield_force_loop_dissipates_four_fy_x() {
    let (fy, amp, omega) = (150.0, 0.00635, 2.0 * PI * 2.0);
    let p = LumpedParameters {
        f0: 0.0,
        k_d: 0.0,
        c_po: 0.0,
        m_f: 0.0,
        f_y: fy,
        lambda1: 0.0,
        lambda2: 1e5,
    };
    let (_, x, f) = rig_loop(&p, amp, omega, 200_000);
    let e = loop_energy(&x, &f, omega);
    assert!((e.energy_j - 4.0 * fy * amp).abs() < 1e-3 * 4.0 * fy * amp, "{}", e.energy_j);
}

/// Time of the peak force relative to the peak velocity (t = 0 in the cycle) [rad of phase],
/// searched on the extension half where the force is positive.
fn peak_force_phase(p: &LumpedParameters, amp: f64, omega: f64) -> f64 {
    let n = 20_000;
    (0..n)
        .map(|k| -PI / 2.0 + PI * k as f64 / n as f64)
        .map(|ph| {
            let (x, v, a) =
                (amp * ph.sin(), amp * omega * ph.cos(), -amp * omega * omega * ph.sin());
            (ph, p.rig_force(x, v, a))
        })
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap()
        .0
}

/// (2.29): with γ = k_d − ω² m_f < 0 (cold, high field) the force peaks before the peak velocity
/// (overshoot, figs. 2.8 and 2.14); with γ > 0 (hot) after it. Uses the efv data at the 4 Hz,
/// 0.3 in test of 2.3.
#[test]
fn overshoot_follows_the_sign_of_gamma() {
    let efv = DamperDataSet::builtin("efv").unwrap();
    let (amp, omega) = (0.00762, 2.0 * PI * 4.0);
    let cold = efv.model_at(0.0).unwrap().at(2.5);
    let hot = efv.model_at(100.0).unwrap().at(2.5);
    assert!(cold.gamma(omega) < 0.0 && hot.gamma(omega) > 0.0);
    for (p, leads) in [(cold, true), (hot, false)] {
        let phase = peak_force_phase(&p, amp, omega);
        assert_eq!(phase < 0.0, leads, "peak force phase {phase} rad");
        // With the yield term saturated the peak of γx + c_po ẋ sits at atan(γ / (c_po ω)).
        let expected = (p.gamma(omega) / (p.c_po * omega)).atan();
        assert!((phase - expected).abs() < 0.1 * expected.abs(), "{phase} vs {expected}");
    }
}

/// Branch separation at 80 % of the peak velocity: decelerating (x > 0) minus accelerating
/// (x < 0) force. For the model it is 2γ|x| plus a vanishing tanh difference (2.29).
fn high_velocity_thickness(p: &LumpedParameters, amp: f64, omega: f64) -> f64 {
    let ph = (0.8f64).acos();
    let at = |ph: f64| {
        p.rig_force(amp * ph.sin(), amp * omega * ph.cos(), -amp * omega * omega * ph.sin())
    };
    at(ph) - at(-ph)
}

/// Thicker high-velocity hysteresis when k_d dominates (γ > 0), inverted when m_f dominates:
/// the separation has the sign of γ and grows with it (2.29, fig. 2.18).
#[test]
fn high_velocity_hysteresis_thickens_with_gamma() {
    let efv = DamperDataSet::builtin("efv").unwrap();
    let (amp, omega) = (0.00762, 2.0 * PI * 4.0);
    let mut last = f64::NEG_INFINITY;
    for t in [0.0, 25.0, 50.0, 75.0, 100.0] {
        let p = efv.model_at(t).unwrap().at(0.25);
        let thick = high_velocity_thickness(&p, amp, omega);
        let x = amp * 0.6;
        assert!((thick - 2.0 * p.gamma(omega) * x).abs() < 0.05 * thick.abs().max(10.0), "{t} °C");
        assert!(thick > last, "thickness must grow with temperature as k_d rises");
        last = thick;
    }
}

/// The data sets keep the numbers and trends the dissertation states.
#[test]
fn data_sets_follow_the_stated_numbers_and_trends() {
    let efv = DamperDataSet::builtin("efv").unwrap();
    let at = |t: f64, phi: f64| efv.model_at(t).unwrap().at(phi);
    // 2.3: 4.3 kN maximum yield force and 1.0 kN s/m field-off damping at 50 °C (quadratic fit).
    assert!((at(50.0, 2.5).f_y - 4300.0).abs() < 0.03 * 4300.0);
    assert!((at(50.0, 0.0).c_po - 1000.0).abs() < 0.05 * 1000.0);
    // 2.5.2.1: k_d rises about 300 %; 2.5.2.3: c_po decays 80–85 %; 2.5.2.4: f_y falls up to 30 %.
    let kd_rise = at(100.0, 1.0).k_d / at(0.0, 1.0).k_d - 1.0;
    assert!((kd_rise - 3.0).abs() < 0.1, "{kd_rise}");
    for phi in [0.0, 2.5] {
        let decay = 1.0 - at(100.0, phi).c_po / at(0.0, phi).c_po;
        assert!((0.78..=0.87).contains(&decay), "c_po decay {decay} at {phi} A");
    }
    let fy_drop = 1.0 - at(100.0, 2.5).f_y / at(0.0, 2.5).f_y;
    assert!((0.25..=0.31).contains(&fy_drop), "{fy_drop}");
    let fy_low = 1.0 - at(100.0, 0.0).f_y / at(0.0, 0.0).f_y;
    assert!(fy_low.abs() < 0.1, "f_y nearly constant at 0 A: {fy_low}");
    // λ2 falls with current, λ1 rises with it (2.5.2.5).
    assert!(at(50.0, 2.5).lambda2 < at(50.0, 0.0).lambda2);
    assert!(at(50.0, 2.5).lambda1 > at(50.0, 0.0).lambda1);

    let gse = DamperDataSet::builtin("gse").unwrap();
    let g = |phi: f64| gse.model_at(25.0).unwrap().at(phi);
    // 5.2.1.2: k_d ≈ 10 kN/m at every current, c_po ≈ 500 N s/m and f_y ≈ 150 N at 0 A.
    for phi in [0.0, 1.0, 2.5] {
        assert!((g(phi).k_d - 1e4).abs() < 100.0);
    }
    assert!((g(0.0).c_po - 500.0).abs() < 25.0);
    assert!((g(0.0).f_y - 150.0).abs() < 30.0);
    assert!(g(2.5).c_po > g(0.0).c_po && g(2.5).f_y > g(0.0).f_y && g(2.5).m_f > g(0.0).m_f);
    assert_eq!((gse.phi_max_a, gse.coil_lag_s), (2.5, 0.025));
}

/// Parameters are continuous in temperature, including across tabulated temperatures.
#[test]
fn parameters_are_continuous_in_temperature() {
    let efv = DamperDataSet::builtin("efv").unwrap();
    for t in [25.0, 50.0, 75.0] {
        let below = efv.model_at(t - 1e-9).unwrap().at(1.3).to_array();
        let above = efv.model_at(t + 1e-9).unwrap().at(1.3).to_array();
        for (a, b) in below.iter().zip(above) {
            assert!((a - b).abs() < 1e-6 * a.abs().max(1.0));
        }
    }
    assert!(matches!(efv.model_at(120.0), Err(DataSetError::TemperatureOutOfRange { .. })));
}

/// Malformed data sets are rejected with a message naming the problem.
#[test]
fn malformed_data_sets_are_named_errors() {
    let good = include_str!("../data/gse.toml");
    let cases = [
        (
            good.replacen("f0_n = [0.0, 0.0, 0.0, 0.0]", "f0_n = [0.0, 0.0, 0.0]", 1),
            "`f0_n` has 3 values",
        ),
        (good.replacen("m_f_kg = [0.000, 0.400", "m_f_kg = [-1.0, 0.400", 1), "`m_f_kg` = -1"),
        (good.replacen("phi_max_a = 2.5", "phi_max_a = -2.5", 1), "phi_max_a"),
        (good.replacen("lambda2_s_per_m", "lambda3", 1), "lambda"),
    ];
    for (text, needle) in cases {
        let err = DamperDataSet::from_toml("case.toml", &text).unwrap_err().to_string();
        assert!(err.contains(needle) && err.contains("case.toml"), "{err}");
    }
    assert!(DamperDataSet::builtin("nope").unwrap_err().to_string().contains("gse, efv"));
}

/// The inverse model (4.53–4.56) returns a current whose model force (with λ1⁻, λ2⁻ frozen, as
/// the inverse assumes) equals the request to 1e-9 relative, over random states, currents and
/// temperatures of both data sets.
#[test]
fn inverse_model_meets_the_request_exactly_when_unsaturated() {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    for name in ["gse", "efv"] {
        let set = DamperDataSet::builtin(name).unwrap();
        let mut exact = 0;
        for _ in 0..2000 {
            let t = rng.random_range(0.0..100.0);
            let d = LumpedDamper::new(set.model_at(t).unwrap(), -0.0762);
            let s = StrokeState {
                q: -0.0762 + rng.random_range(-0.07..0.07),
                q_dot: rng.random_range(-0.5..0.5),
                q_ddot: rng.random_range(-20.0..20.0),
            };
            let prev = d.model.at(rng.random_range(0.0..2.5));
            let lam = (prev.lambda1, prev.lambda2);
            let phi = rng.random_range(0.0..2.5);
            let want = d.force_with_shape(&s, &d.model.at(phi), lam.0, lam.1);
            let sol = d.command_current(want, &s, lam, 2.5);
            if sol.outcome == InverseOutcome::Exact {
                exact += 1;
                let got = d.force_with_shape(&s, &d.model.at(sol.current_a), lam.0, lam.1);
                assert!(
                    (got - want).abs() <= 1e-9 * want.abs().max(1.0),
                    "{name}: {got} vs {want}"
                );
            }
        }
        assert!(exact > 1900, "{name}: only {exact} of 2000 requests met exactly");
    }
}

/// Saturation (4.56): a request beyond the φ_max force gives φ_max; a request the passive
/// force already exceeds gives 0 A.
#[test]
fn inverse_model_saturates_by_4_56() {
    let set = DamperDataSet::builtin("gse").unwrap();
    let d = LumpedDamper::new(set.model_at(25.0).unwrap(), -0.0762);
    let s = StrokeState { q: -0.0762, q_dot: 0.1, q_ddot: 0.0 };
    let p0 = d.model.at(0.0);
    let lam = (p0.lambda1, p0.lambda2);
    let at_max = d.force_with_shape(&s, &d.model.at(2.5), lam.0, lam.1);
    let high = d.command_current(1.5 * at_max, &s, lam, 2.5);
    assert_eq!((high.current_a, high.outcome), (2.5, InverseOutcome::SaturatedHigh));
    // Field only makes the force of an extending damper more negative: asking for more than
    // the field-off force needs a negative current, so 0 A.
    let passive = d.force_with_shape(&s, &p0, lam.0, lam.1);
    let low = d.command_current(passive + 100.0, &s, lam, 2.5);
    assert_eq!(low.current_a, 0.0);
    assert!(matches!(low.outcome, InverseOutcome::SaturatedLow | InverseOutcome::NoRealRoot));
}

/// The discrete lag is the exact solution of φ̇ = (φ̂ − φ)/τ (4.42) for a held command:
/// any sequence of steps reproduces φ̂ (1 − e^{−t/τ}).
#[test]
fn coil_lag_matches_the_analytic_step_response() {
    let tau = 0.025;
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let mut lag = CoilLag::new(tau, 0.0);
    let mut t = 0.0;
    for _ in 0..200 {
        let h = rng.random_range(1e-5..5e-3);
        lag.step(2.5, h);
        t += h;
        let exact = 2.5 * (1.0 - (-t / tau).exp());
        assert!((lag.current() - exact).abs() < 1e-12, "t = {t}");
    }
    let mut instant = CoilLag::new(0.0, 1.0);
    assert_eq!(instant.step(2.0, 1e-3), 2.0);
}

#[test]
fn a_scattered_leg_scales_the_dampers_force_terms_while_its_controller_stays_nominal() {
    use models::control::{ControlMode, Skyhook};
    use models::damper::DamperScatter;
    use models::leg::{DamperLeg, LegConfig, LegInputs};
    let nominal = LegConfig::with_defaults(ControlMode::Skyhook(Skyhook::default())).unwrap();
    // Only c_po (index 2) departs: +10 %.
    let mut factors = [1.0; 7];
    factors[2] = 1.1;
    let scattered = LegConfig { scatter: DamperScatter { factors }, ..nominal.clone() };
    let (mut a, mut b) =
        (DamperLeg::new(nominal.clone()).unwrap(), DamperLeg::new(scattered).unwrap());
    let u = LegInputs {
        stroke_m: nominal.q_star_m,
        stroke_velocity_mps: 0.2,
        upper_velocity_z_mps: 0.1,
        temperature_c: 25.0,
        ..Default::default()
    };
    for _ in 0..50 {
        a.step(&u, 1e-3).unwrap();
        b.step(&u, 1e-3).unwrap();
    }
    let (fa, fb) = (a.outputs(&u).unwrap(), b.outputs(&u).unwrap());
    assert_eq!(fa.current_cmd_a, fb.current_cmd_a, "the controller's model is nominal");
    // At q = q* and q̈ = 0 the force of (4.22) differs only by the extra c_po q̇.
    let model = nominal.dataset.model_at(25.0).unwrap();
    let c_po = model.at(fa.current_a).c_po;
    assert!(
        (fb.force_n - (fa.force_n - 0.1 * c_po * 0.2)).abs() < 1e-9 * fa.force_n.abs().max(1.0)
    );
}
