//! Checks of the small-angle reference model (4.9–4.44) against textbook limits and identities.

use models::control::{LegGeometry, gamma_matrix};
use models::damper::DamperDataSet;
use models::suspension::{CoilSpring, DamperLink, Payload, Suspension, SuspensionSpec};
use nalgebra::{DMatrix, Point3, SymmetricEigen, Vector3};

mod common;

fn payload(m: f64) -> Payload {
    Payload {
        mass_kg: m,
        inertia_kg_m2: [[200.0, 0.0, 0.0], [0.0, 214.0, 0.0], [0.0, 0.0, 68.0]],
        cg_m: Point3::origin(),
    }
}

fn damper(body_point: [f64; 3], floor_point: [f64; 3], k_d0: f64, c_po0: f64) -> DamperLink {
    // A linear damper: k_d0 and c_po0 at every current (no field dependence, no yield force).
    let mut coefficients = [[0.0; 3]; 7];
    coefficients[1][0] = k_d0;
    coefficients[2][0] = c_po0;
    DamperLink {
        name: "leg".into(),
        dataset_source: "gse".into(),
        dataset: DamperDataSet::builtin("gse").unwrap(),
        q_star_m: -0.0762,
        body_point: body_point.into(),
        floor_point: floor_point.into(),
        k_d0,
        c_po0,
        m_f0: 0.0,
        model: models::damper::CurrentQuadratic { coefficients },
        cylinder: Default::default(),
        rod: Default::default(),
        scatter: Default::default(),
    }
}

fn suspension(m: f64, springs: Vec<CoilSpring>, dampers: Vec<DamperLink>) -> Suspension {
    Suspension {
        name: "test".into(),
        payload_size_m: [1.0, 0.7, 2.1],
        payload_box_center_m: [0.0; 3],
        accelerometers: vec![],
        payload: payload(m),
        springs,
        dampers,
    }
}

/// Four vertical corner springs and four 45° dampers in the x-z and y-z planes (a symmetric
/// pyramid-like layout).
fn symmetric() -> Suspension {
    let (a, b, h, r, l) = (0.9, 0.3, 0.33, 0.25, 0.3);
    let springs = [(a, b), (a, -b), (-a, b), (-a, -b)]
        .map(|(x, y)| CoilSpring {
            body_point: Point3::new(x, y, -h),
            axis: [0.0, 0.0, 1.0],
            axial_n_per_m: 19.6e3,
            lateral_n_per_m: 8.9e3,
            preload_compression_m: 0.04,
        })
        .to_vec();
    let s = l * std::f64::consts::FRAC_1_SQRT_2;
    let dampers = [(1.0, 0.0), (-1.0, 0.0), (0.0, 1.0), (0.0, -1.0)]
        .map(|(ux, uy)| {
            damper([r * ux, r * uy, -h], [(r + s) * ux, (r + s) * uy, -h - s], 1e4, 500.0)
        })
        .to_vec();
    suspension(544.0, springs, dampers)
}

/// One vertical spring and one vertical damper under the CG: the vertical mode has
/// ω_n = √((k + k_d)/m) and ζ = c / (2 √((k + k_d) m)), the textbook single-DOF values.
#[test]
fn one_leg_vertical_case_is_the_textbook_oscillator() {
    let (m, k, kd, c) = (136.0, 19.6e3, 1e4, 500.0);
    let spring = CoilSpring {
        body_point: Point3::new(0.0, 0.0, -0.3),
        axis: [0.0, 0.0, 1.0],
        axial_n_per_m: k,
        lateral_n_per_m: 0.0,
        preload_compression_m: 0.0,
    };
    let sus = suspension(m, vec![spring], vec![damper([0.0, 0.0, -0.3], [0.0, 0.0, -0.9], kd, c)]);
    let a = sus.passive_state_matrix().unwrap();
    let wn = ((k + kd) / m).sqrt();
    let zeta = c / (2.0 * ((k + kd) * m).sqrt());
    let expected = (-zeta * wn, wn * (1.0 - zeta * zeta).sqrt());
    let eig = a.complex_eigenvalues();
    let found = eig.iter().any(|l| {
        (l.re - expected.0).abs() < 1e-9 * wn && (l.im.abs() - expected.1).abs() < 1e-9 * wn
    });
    assert!(found, "expected {expected:?} among {eig:?}");
}

/// K̄ is symmetric and positive definite for four corner springs (4.19–4.20): every rigid-body
/// motion strains some spring.
#[test]
fn spring_stiffness_is_symmetric_positive_definite() {
    let k = symmetric().spring_stiffness();
    assert!((k - k.transpose()).amax() < 1e-9 * k.amax());
    let eig = SymmetricEigen::new(k).eigenvalues;
    assert!(eig.iter().all(|&l| l > 0.0), "{eig}");
    // The vertical entry is the sum of the axial stiffnesses.
    assert!((k[(2, 2)] - 4.0 * 19.6e3).abs() < 1e-9);
}

/// The columns of Γ (4.98) equal Λ_iᵀ (4.24), whichever path computes Γ.
#[test]
fn gamma_columns_are_lambda_transposed() {
    let sus = symmetric();
    let legs: Vec<LegGeometry> = sus
        .dampers
        .iter()
        .map(|d| LegGeometry { body_point: d.body_point, floor_point: d.floor_point })
        .collect();
    let g_control = gamma_matrix(&legs).unwrap();
    let g = sus.gamma();
    for (i, d) in sus.dampers.iter().enumerate() {
        for r in 0..6 {
            assert!((g[(r, i)] - d.lambda(&sus.cg())[r]).abs() < 1e-15);
            assert!((g_control[(r, i)] - g[(r, i)]).abs() < 1e-12);
        }
    }
}

/// In the symmetric layout the vertical (z) and yaw (ψ) coordinates couple to nothing else, in
/// stiffness and in damping, so those modes separate from the rocking modes.
#[test]
fn symmetric_layout_decouples_vertical_and_yaw() {
    let sus = symmetric();
    let k: DMatrix<f64> = DMatrix::from_column_slice(
        6,
        6,
        (sus.spring_stiffness() + sus.damper_stiffness()).as_slice(),
    );
    let c = sus.damper_damping();
    for dof in [2usize, 5] {
        for other in (0..6).filter(|&o| o != dof) {
            assert!(
                k[(dof, other)].abs() < 1e-9 * k.amax(),
                "K[{dof},{other}] = {}",
                k[(dof, other)]
            );
            assert!(c[(dof, other)].abs() < 1e-9 * c.amax(), "C[{dof},{other}]");
        }
    }
}

const CONFIGS: [(&str, usize); 5] =
    [("pyramid", 4), ("vertical", 4), ("trapezoid", 4), ("vee", 4), ("hexapod", 6)];

fn load(name: &str) -> Suspension {
    let path = common::urdf_path(name);
    let text = std::fs::read_to_string(&path).unwrap();
    SuspensionSpec::from_urdf(&path, &text).unwrap().resolve(25.0, DamperDataSet::builtin).unwrap()
}

/// Every configuration file is written at static equilibrium (5.8): the spring preloads and the
/// dampers' gas-spring forces at mid-stroke carry the weight, with no net horizontal force or
/// moment about the CG.
#[test]
fn urdf_configurations_are_in_static_equilibrium() {
    for (name, n) in CONFIGS {
        let sus = load(name);
        assert_eq!((sus.springs.len(), sus.dampers.len()), (4, n), "{name}");
        let cg = sus.cg();
        let (mut force, mut moment) = (Vector3::zeros(), Vector3::zeros());
        for s in &sus.springs {
            let f = Vector3::from(s.axis) * s.axial_n_per_m * s.preload_compression_m;
            force += f;
            moment += (s.body_point.coords - cg).cross(&f);
        }
        for d in &sus.dampers {
            let f = d.axis() * (-d.k_d0 * d.q_star_m); // (4.22) at rest, f0 = 0 for gse
            force += f;
            moment += (d.body_point.coords - cg).cross(&f);
        }
        let weight = sus.payload.mass_kg * 9.81;
        assert!((force - Vector3::new(0.0, 0.0, weight)).norm() < 1e-3 * weight, "{name}: {force}");
        assert!(moment.norm() < 1e-3 * weight, "{name}: {moment}");
    }
}

/// The computed modes satisfy A V = V Λ (6.2.1), and the symmetric Pyramid's vertical and yaw
/// modes are pure (no rocking components).
#[test]
fn modes_are_eigenpairs_and_pyramid_separates_vertical_and_yaw() {
    for (name, _) in CONFIGS {
        let sus = load(name);
        let modes = sus.modes().unwrap();
        assert_eq!(modes.len(), 6, "{name}");
        let a = sus.passive_state_matrix().unwrap();
        let ac = a.map(|v| nalgebra::Complex::new(v, 0.0));
        for m in &modes {
            let (l, v) = (m.eigenvalue, &m.eigenvector);
            let res = (&ac * v - v * l).norm() / (v.norm() * l.norm());
            assert!(res < 1e-9, "{name} {}: residual {res}", m.name);
            assert!((m.frequency_hz - l.im / (2.0 * std::f64::consts::PI)).abs() < 1e-12);
            assert!(m.phase_spread_deg < 15.0, "{name} {}: {}°", m.name, m.phase_spread_deg);
        }
    }
    let pyr = load("pyramid").modes().unwrap();
    for m in &pyr {
        let rocking = m.shape[0].abs() + m.shape[1].abs() + m.shape[3].abs() + m.shape[4].abs();
        if m.name == "vertical translation" || m.name == "yaw" {
            assert!(rocking < 1e-6, "{}: {:?}", m.name, m.shape);
        }
    }
    let names: Vec<&str> = pyr.iter().map(|m| m.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "1st rocking x",
            "1st rocking y",
            "2nd rocking x",
            "2nd rocking y",
            "vertical translation",
            "yaw"
        ]
    );
}

/// Malformed files are errors that name the file and the element.
#[test]
fn malformed_urdf_names_file_and_element() {
    let path = common::urdf_path("pyramid");
    let good = std::fs::read_to_string(&path).unwrap();
    let cases = [
        (
            good.replacen("<parent link=\"leg1_cross\"/>", "<parent link=\"leg9_cross\"/>", 1),
            "unknown link `leg9_cross`",
        ),
        (
            good.replacen(
                "name=\"spring2_seat\" link=\"cabinet\"",
                "name=\"spring2_seat\" link=\"roof\"",
                1,
            ),
            "<frame name=\"spring2_seat\">",
        ),
        (
            good.replacen("<mass value=\"544\"/>", "<mass value=\"0\"/>", 1),
            "<link name=\"cabinet\">: payload mass must be positive",
        ),
        (
            good.replacen(
                "<drake:bushing_force_stiffness value=\"",
                "<drake:bushing_force_stiffness value=\"-",
                1,
            ),
            "drake:linear_bushing_rpy",
        ),
        (good.replacen("</robot>", "", 1), "not"),
    ];
    for (text, needle) in cases {
        let err = SuspensionSpec::from_urdf("broken.urdf", &text).unwrap_err().to_string();
        assert!(err.starts_with("broken.urdf") && err.contains(needle), "{err}");
    }
}

/// Two independent paths to the preload stiffness: for a payload on four preloaded, pinned
/// struts under gravity, the finite-difference Hessian of the exact potential energy
/// Σ ½k(L − L0)² + m g z (large-rotation kinematics) equals k̄_d,0 + the geometric stiffness.
#[test]
fn geometric_stiffness_is_the_hessian_of_the_preloaded_potential() {
    let (m, k, g) = (544.0, 1e4, 9.81);
    // Mirror symmetric in x and y but not radial, so equal preloads P balance gravity with no
    // net moment, and the struts' lateral follower terms are not trivial.
    let tops = [[0.3, 0.3, -0.7], [-0.3, 0.3, -0.7], [-0.3, -0.3, -0.7], [0.3, -0.3, -0.7]];
    let floors =
        [[0.05, 0.2, -1.05], [-0.05, 0.2, -1.05], [-0.05, -0.2, -1.05], [0.05, -0.2, -1.05]];
    let u: Vec<Vector3<f64>> = tops
        .iter()
        .zip(&floors)
        .map(|(t, f)| (Vector3::from(*t) - Vector3::from(*f)).normalize())
        .collect();
    let p: Vec<f64> = u.iter().map(|u| m * g / (4.0 * u.z)).collect();
    let dampers: Vec<DamperLink> = (0..4)
        .map(|i| {
            let mut d = damper(tops[i], floors[i], k, 0.0);
            d.q_star_m = -p[i] / k;
            d
        })
        .collect();
    let sus = suspension(m, vec![], dampers);
    let analytic = sus.damper_stiffness() + sus.geometric_stiffness();

    let lengths0: Vec<f64> =
        (0..4).map(|i| (Vector3::from(tops[i]) - Vector3::from(floors[i])).norm()).collect();
    let energy = |x: &[f64; 6]| {
        let t = Vector3::new(x[0], x[1], x[2]);
        let rot = nalgebra::Rotation3::new(Vector3::new(x[3], x[4], x[5]));
        let mut v = m * g * x[2];
        for i in 0..4 {
            let top = t + rot * Vector3::from(tops[i]);
            let l = (top - Vector3::from(floors[i])).norm();
            let l0 = lengths0[i] + p[i] / k;
            v += 0.5 * k * (l - l0).powi(2);
        }
        v
    };
    let h = 1e-4;
    let mut hessian = nalgebra::Matrix6::zeros();
    for a in 0..6 {
        for b in 0..6 {
            let e = |da: f64, db: f64| {
                let mut x = [0.0; 6];
                x[a] += da;
                x[b] += db;
                energy(&x)
            };
            hessian[(a, b)] = (e(h, h) - e(h, -h) - e(-h, h) + e(-h, -h)) / (4.0 * h * h);
        }
    }
    let scale = analytic.amax();
    assert!((hessian - analytic).amax() < 1e-5 * scale, "FD\n{hessian}\nanalytic\n{analytic}");
    assert!(sus.geometric_stiffness().amax() > 1e-3 * scale, "the preload term must matter here");
}

/// (4.43)–(4.49): a uniform floor translation held still is an equilibrium of the linear model
/// when the payload has translated with it (A x + E w = 0), while a payload displaced without the
/// floor is pulled back (A x ≠ 0); B feeds each command current into its lag state (4.45).
#[test]
fn state_space_keeps_a_rigid_translation_in_equilibrium() {
    let sus = load("trapezoid");
    let (a, b, e) = sus.state_space().unwrap();
    let n = sus.dampers.len();
    assert_eq!((a.nrows(), a.ncols(), b.ncols(), e.ncols()), (12 + n, 12 + n, n, 19));
    for d in [[0.01, 0.0, 0.0], [0.0, -0.02, 0.0], [0.0, 0.0, 0.005]] {
        let mut x = nalgebra::DVector::zeros(12 + n);
        let mut w = nalgebra::DVector::zeros(19);
        for k in 0..3 {
            x[k] = d[k];
            w[k] = d[k];
        }
        w[18] = 1.0;
        let moved_together = (&a * &x + &e * &w).amax();
        assert!(moved_together < 1e-9, "{d:?}: {moved_together}");
        assert!((&a * &x).amax() > 1e-3, "a payload displaced alone must feel the springs");
    }
    for i in 0..n {
        assert!((b[(12 + i, i)] - 1.0 / 0.025).abs() < 1e-9);
    }
}

/// 6.3: "if the system experienced only the vertical translation mode … both the centralized and
/// decentralized control laws [would] command similar control inputs to each damper". With the
/// z gain of `CentralizedSkyhook::for_suspension`, pure vertical motion gives every damper of
/// every layout exactly the decentralized Skyhook force −G ż (4.64), through the delegation of
/// (4.104–4.110) on one path and leg by leg on the other.
#[test]
fn centralized_and_decentralized_skyhook_agree_in_pure_vertical_motion() {
    use models::control::{
        CentralizedSkyhook, Skyhook, sensors::CentralSignals, sensors::LegSignals,
    };
    use models::damper::StrokeState;
    let sky = Skyhook::default();
    for name in ["pyramid", "vertical", "trapezoid", "vee", "hexapod"] {
        let sus = load(name);
        let law = CentralizedSkyhook::for_suspension(&sus, sky.gain_n_s_per_m).unwrap();
        for z_dot in [0.2, -0.35] {
            let velocity = [0.0, 0.0, z_dot, 0.0, 0.0, 0.0];
            let cg = sus.cg();
            let q_dot: Vec<f64> = sus
                .dampers
                .iter()
                .map(|d| (d.lambda(&cg) * nalgebra::Vector6::from(velocity))[0])
                .collect();
            let central = law.command_forces(&CentralSignals { velocity, q_dot: q_dot.clone() });
            let central = central.unwrap().forces;
            for (i, qd) in q_dot.iter().enumerate() {
                let leg = LegSignals {
                    stroke: StrokeState { q: 0.0, q_dot: *qd, q_ddot: 0.0 },
                    vel_z_mps: z_dot,
                    disp_z_m: 0.0,
                };
                let decentral = sky.desired_force(&leg);
                assert!(
                    (central[i] - decentral).abs() < 1e-9 * decentral.abs(),
                    "{name} damper {i}: centralized {} N, decentralized {decentral} N",
                    central[i]
                );
            }
        }
    }
}

/// The decentralized Skyhook's generalized damping matrix D (ν̄ = −D ẋ̄) agrees with the leg law
/// itself: for any body velocity, each leg's unclipped input −G ż_di (4.64), with ż_di the
/// vertical velocity of its top point (4.23), pushed along its axis (4.97) sums to −D ẋ̄.
#[test]
fn decentralized_skyhook_generalized_damping_matches_the_leg_law() {
    use models::control::{Skyhook, sensors::LegSignals};
    let sky = Skyhook::default();
    for name in ["pyramid", "trapezoid", "vee", "hexapod"] {
        let sus = load(name);
        let d = sky.generalized_damping(&sus);
        let cg = sus.cg();
        for v in [[0.1, -0.2, 0.05, 0.3, -0.1, 0.2], [-0.3, 0.1, 0.2, -0.05, 0.25, -0.15]] {
            let v = nalgebra::Vector6::from(v);
            let mut sum = nalgebra::Vector6::zeros();
            for leg in &sus.dampers {
                let top = leg.body_point.coords - cg;
                let omega = Vector3::new(v[3], v[4], v[5]);
                let z_dot = v[2] + omega.cross(&top).z;
                let signals = LegSignals { vel_z_mps: z_dot, ..Default::default() };
                sum += leg.lambda(&cg).transpose() * sky.control_input(&signals);
            }
            assert!((sum + d * v).norm() < 1e-9 * sum.norm(), "{name}: {sum} vs {}", -d * v);
        }
    }
}

/// The centralized gains' rotational entries give each rotation alone the damping ratio the z
/// gain gives the vertical DOF alone (§3.4.2's sizing by ζ); invalid sizing inputs are errors.
#[test]
fn centralized_rotational_gains_share_the_vertical_damping_ratio() {
    use models::control::{CentralizedSkyhook, ControlError, Skyhook};
    let g = Skyhook::default().gain_n_s_per_m;
    for name in ["pyramid", "vertical", "trapezoid", "vee", "hexapod"] {
        let sus = load(name);
        let law = CentralizedSkyhook::for_suspension(&sus, g).unwrap();
        let c = sus.diagonal_critical_damping();
        let zeta_z = law.gains[2] / c[2];
        assert!(zeta_z > 0.5 && zeta_z < 5.0, "{name}: ζ_z = {zeta_z}");
        for (k, (gain, critical)) in law.gains.iter().zip(c).enumerate().skip(3) {
            assert!((gain / critical - zeta_z).abs() < 1e-12, "{name}: DOF {k}");
        }
    }
    let sus = load("trapezoid");
    for bad in [f64::NAN, -1.0, f64::INFINITY] {
        let err = CentralizedSkyhook::for_suspension(&sus, bad).unwrap_err();
        assert!(matches!(err, ControlError::InvalidSizing(_)), "{bad}: {err}");
    }
}
