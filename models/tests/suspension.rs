//! Checks of the small-angle reference model (4.9–4.44) against textbook limits and identities.

use models::control::{LegGeometry, gamma_matrix};
use models::suspension::{CoilSpring, DamperLink, Payload, Suspension};
use nalgebra::{DMatrix, SymmetricEigen};

fn payload(m: f64) -> Payload {
    Payload { mass_kg: m, inertia_kg_m2: [[200.0, 0.0, 0.0], [0.0, 214.0, 0.0], [0.0, 0.0, 68.0]] }
}

/// Four vertical corner springs and four 45° dampers in the x-z and y-z planes (a symmetric
/// pyramid-like layout).
fn symmetric() -> Suspension {
    let (a, b, h, r, l) = (0.9, 0.3, 0.33, 0.25, 0.3);
    let springs = [(a, b), (a, -b), (-a, b), (-a, -b)]
        .map(|(x, y)| CoilSpring {
            body_point: [x, y, -h],
            axis: [0.0, 0.0, 1.0],
            axial_n_per_m: 19.6e3,
            lateral_n_per_m: 8.9e3,
        })
        .to_vec();
    let s = l * std::f64::consts::FRAC_1_SQRT_2;
    let dampers = [(1.0, 0.0), (-1.0, 0.0), (0.0, 1.0), (0.0, -1.0)]
        .map(|(ux, uy)| DamperLink {
            body_point: [r * ux, r * uy, -h],
            floor_point: [(r + s) * ux, (r + s) * uy, -h - s],
            k_d0: 1e4,
            c_po0: 500.0,
            m_f0: 0.0,
        })
        .to_vec();
    Suspension { payload: payload(544.0), springs, dampers }
}

/// One vertical spring and one vertical damper under the CG: the vertical mode has
/// ω_n = √((k + k_d)/m) and ζ = c / (2 √((k + k_d) m)), the textbook single-DOF values.
#[test]
fn one_leg_vertical_case_is_the_textbook_oscillator() {
    let (m, k, kd, c) = (136.0, 19.6e3, 1e4, 500.0);
    let sus = Suspension {
        payload: payload(m),
        springs: vec![CoilSpring {
            body_point: [0.0, 0.0, -0.3],
            axis: [0.0, 0.0, 1.0],
            axial_n_per_m: k,
            lateral_n_per_m: 0.0,
        }],
        dampers: vec![DamperLink {
            body_point: [0.0, 0.0, -0.3],
            floor_point: [0.0, 0.0, -0.9],
            k_d0: kd,
            c_po0: c,
            m_f0: 0.0,
        }],
    };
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
            assert!((g[(r, i)] - d.lambda()[r]).abs() < 1e-15);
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
