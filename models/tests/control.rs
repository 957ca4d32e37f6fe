//! Checks of the control laws against their defining equations (4.64–4.111).

use models::control::{
    ControlMode, LegController, LegGeometry, Skyhook, SlidingMode, SlidingModeBounds, clip,
    delegate, gamma_matrix, sensors::LegSignals,
};
use models::damper::{DamperDataSet, LumpedDamper, StrokeState};
use nalgebra::{DMatrix, DVector, Point3, Vector3, Vector6};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn random_signals(rng: &mut ChaCha8Rng) -> LegSignals {
    LegSignals {
        stroke: StrokeState {
            q: rng.random_range(-0.03..0.03),
            q_dot: rng.random_range(-0.5..0.5),
            q_ddot: rng.random_range(-10.0..10.0),
        },
        vel_z_mps: rng.random_range(-0.5..0.5),
        disp_z_m: rng.random_range(-0.03..0.03),
    }
}

/// Skyhook is ν = −G ż (4.64) exactly when q̇ ż ≥ 0 and zero otherwise (4.65); Sliding Mode
/// is ν of (4.79) or zero by the same rule (4.88).
#[test]
fn skyhook_and_sliding_mode_clip_exactly() {
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let sky = Skyhook { gain_n_s_per_m: 7000.0 };
    let smc = SlidingMode::default();
    let (mut kept, mut clipped) = (0, 0);
    for _ in 0..10_000 {
        let s = random_signals(&mut rng);
        let agree = s.stroke.q_dot * s.vel_z_mps >= 0.0;
        let nu = -7000.0 * s.vel_z_mps;
        assert_eq!(sky.desired_force(&s), if agree { nu } else { 0.0 });
        let nu_smc = smc.control_input(&s, 0.0);
        assert_eq!(smc.desired_force(&s, 0.0), if agree { nu_smc } else { 0.0 });
        if agree { kept += 1 } else { clipped += 1 }
    }
    assert!(kept > 1000 && clipped > 1000);
    assert_eq!(clip(5.0, 0.0, -1.0), 5.0, "q̇ ż = 0 keeps the force (≥ in 4.65)");
}

/// (4.74)–(4.87): on the single-leg model m_N z̈ = −k_a q / sin θ − c q̇ sin θ + ν sin θ with any
/// parameters inside (4.66)–(4.69), the input (4.79) gives σσ̇ < 0 off the surface.
#[test]
fn sliding_mode_satisfies_the_reaching_condition() {
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let smc = SlidingMode::default();
    let b: SlidingModeBounds = smc.bounds;
    b.check().expect("the bounds of (4.73) satisfy (4.83)–(4.87)");
    let g = smc.gain_per_s;
    for _ in 0..100_000 {
        let k_a = rng.random_range(b.k_a_min..=b.k_a_max);
        let c = rng.random_range(b.c_min..=b.c_max);
        let m = rng.random_range(b.m_n_min..=b.m_n_max);
        let th = rng.random_range(b.theta_min..=b.theta_max);
        let s = random_signals(&mut rng);
        let sigma = smc.sigma(&s);
        if sigma == 0.0 {
            continue;
        }
        let nu = smc.control_input(&s, 0.0);
        let z_ddot =
            (-k_a * s.stroke.q / th.sin() - c * s.stroke.q_dot * th.sin() + nu * th.sin()) / m;
        let sigma_dot = z_ddot + g * s.vel_z_mps;
        assert!(
            sigma * sigma_dot < 0.0,
            "σσ̇ = {} at k_a={k_a} c={c} m={m} θ={th}",
            sigma * sigma_dot
        );
    }
    let weak = SlidingModeBounds { mu: 0.5, ..b };
    assert!(weak.check().is_err(), "(4.86) must fail when μ is too small");
}

/// A leg controller's clipped (zero) request commands zero current at rest-like states: the
/// request is about static equilibrium, so the static gas force is not cancelled (3.5.1).
#[test]
fn clipped_request_commands_no_current() {
    let gse = DamperDataSet::builtin("gse").unwrap();
    let model = LumpedDamper::new(gse.model_at(25.0).unwrap(), -0.0762);
    let mut leg = LegController::new(ControlMode::Skyhook(Skyhook::default()), model, 2.5);
    for q_dot in [0.2, -0.2] {
        let s = LegSignals {
            stroke: StrokeState { q: -0.0762, q_dot, q_ddot: 0.0 },
            vel_z_mps: -q_dot,
            disp_z_m: 0.0,
        };
        let cmd = leg.command(&s, 0.0);
        assert_eq!((cmd.desired_force_n, cmd.current_cmd_a), (Some(0.0), 0.0));
    }
    let mut on = LegController::new(ControlMode::PassiveOn, model, 2.5);
    assert_eq!(on.command(&LegSignals::default(), 0.0).current_cmd_a, 2.5);
}

/// Brute force: least squares on the active columns by normal equations, all 2^N combinations,
/// the minimum error among those with f_i q̇_i ≤ 0 — an independent path to (4.104)–(4.110).
fn brute_force(gamma: &DMatrix<f64>, nu: &Vector6<f64>, q_dot: &[f64]) -> (f64, Vec<f64>) {
    let n = gamma.ncols();
    let nu = DVector::from_column_slice(nu.as_slice());
    let mut best: Option<(f64, Vec<f64>)> = None;
    for mask in 0..1usize << n {
        let active: Vec<usize> = (0..n).filter(|i| mask & (1 << i) != 0).collect();
        let mut f = vec![0.0; n];
        if !active.is_empty() {
            let ga = DMatrix::from_fn(6, active.len(), |r, c| gamma[(r, active[c])]);
            let x = (ga.transpose() * &ga).cholesky().unwrap().solve(&(ga.transpose() * &nu));
            for (k, &i) in active.iter().enumerate() {
                f[i] = x[k];
            }
        }
        let err = (&nu - gamma * DVector::from_column_slice(&f)).norm();
        if f.iter().zip(q_dot).all(|(a, b)| a * b <= 0.0) && best.as_ref().is_none_or(|b| err < b.0)
        {
            best = Some((err, f));
        }
    }
    best.unwrap()
}

/// The centralized search returns the minimum-error dissipative combination, for N = 4 and 6,
/// on random damper geometries, desired forces and stroke velocities.
#[test]
fn centralized_search_matches_brute_force() {
    let mut rng = ChaCha8Rng::seed_from_u64(2024);
    for n in [4usize, 6] {
        for _ in 0..300 {
            let legs: Vec<LegGeometry> = (0..n)
                .map(|_| LegGeometry {
                    body_point: Point3::from(std::array::from_fn(|_| rng.random_range(-0.6..0.6))),
                    floor_point: Point3::from(std::array::from_fn(|_| rng.random_range(-0.6..0.6))),
                })
                .collect();
            let gamma = gamma_matrix(&legs).unwrap();
            let nu = Vector6::from_fn(|_, _| rng.random_range(-1000.0..1000.0));
            let q_dot: Vec<f64> = (0..n).map(|_| rng.random_range(-0.3..0.3)).collect();
            let got = delegate(&gamma, &nu, &q_dot).unwrap();
            let (err, f) = brute_force(&gamma, &nu, &q_dot);
            assert!(
                (got.error - err).abs() < 1e-7 * err.max(1.0),
                "N={n}: {} vs {err}: {:?} {:?} {:?} {q_dot:?}",
                got.error,
                got.active,
                got.forces,
                f
            );
            for (a, b) in got.forces.iter().zip(&f) {
                assert!(
                    (a - b).abs() < 1e-6 * b.abs().max(1.0),
                    "N={n}: {:?} vs {f:?}",
                    got.forces
                );
            }
            assert!(got.forces.iter().zip(&q_dot).all(|(a, b)| a * b <= 0.0));
        }
    }
}

/// Γ's columns are the unit axis and its moment about the CG, so Γ f reproduces the resultant
/// force and moment of axial damper forces (4.96–4.98).
#[test]
fn gamma_maps_axial_forces_to_the_resultant_wrench() {
    let legs = [
        LegGeometry {
            body_point: Point3::from([0.5, 0.2, -0.4]),
            floor_point: Point3::from([0.1, 0.2, -0.8]),
        },
        LegGeometry {
            body_point: Point3::from([-0.5, -0.2, -0.4]),
            floor_point: Point3::from([-0.5, 0.3, -0.9]),
        },
    ];
    let gamma = gamma_matrix(&legs).unwrap();
    let forces = [120.0, -80.0];
    let wrench = &gamma * DVector::from_column_slice(&forces);
    let (mut f, mut m) = (Vector3::zeros(), Vector3::zeros());
    for (leg, fi) in legs.iter().zip(forces) {
        let p = leg.body_point.coords;
        let u = (p - leg.floor_point.coords).normalize();
        f += u * fi;
        m += p.cross(&(u * fi));
    }
    for k in 0..3 {
        assert!((wrench[k] - f[k]).abs() < 1e-12 && (wrench[k + 3] - m[k]).abs() < 1e-12);
    }
    let degenerate =
        [LegGeometry { body_point: Point3::from([0.0; 3]), floor_point: Point3::from([0.0; 3]) }];
    assert!(gamma_matrix(&degenerate).is_err());
}

/// Four vertical dampers at the corners of a square reach a pure vertical force with all four
/// or with either diagonal pair at the same error (4.109); the search must not let round-off
/// pick a pair, which would double each damper's load: the smallest force vector wins.
#[test]
fn centralized_ties_spread_the_load() {
    let legs: Vec<LegGeometry> = [(0.3, 0.3), (-0.3, 0.3), (-0.3, -0.3), (0.3, -0.3)]
        .iter()
        .map(|&(x, y)| LegGeometry {
            body_point: Point3::from([x, y, -0.7]),
            floor_point: Point3::from([x, y, -1.2]),
        })
        .collect();
    let gamma = gamma_matrix(&legs).unwrap();
    let nu = Vector6::new(0.0, 0.0, -1000.0, 0.0, 0.0, 0.0);
    let d = delegate(&gamma, &nu, &[0.1; 4]).unwrap();
    assert_eq!(d.active, vec![true; 4]);
    for f in &d.forces {
        assert!((f + 250.0).abs() < 1e-9, "{:?}", d.forces);
    }
}
