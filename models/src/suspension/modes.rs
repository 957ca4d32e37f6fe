//! Modal analysis of chapter 6 (6.2.1): damped natural frequencies and mode shapes of the
//! zero-current state matrix, mode names, controllability per mode (6.2) and the damper
//! effectiveness factors (6.3)–(6.5).

use super::Suspension;
use nalgebra::{Complex, DMatrix, DVector, Vector3};
use serde::Serialize;

/// The rigid-body motion a mode is dominated by.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize)]
pub enum ModeKind {
    /// x translation coupled with rotation about y ("rocking along x").
    RockingX,
    /// y translation coupled with rotation about x ("rocking along y").
    RockingY,
    /// Vertical translation z.
    Vertical,
    /// Rotation about z.
    Yaw,
}

/// One mode of the suspension.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Mode {
    /// Name after the dissertation: "1st rocking x", …, "vertical translation", "yaw".
    pub name: String,
    /// The dominant motion.
    pub kind: ModeKind,
    /// Damped natural frequency [Hz].
    pub frequency_hz: f64,
    /// Damping ratio −Re λ / |λ|.
    pub damping_ratio: f64,
    /// Mode shape [x, y, z, φ, θ, ψ] at the CG in metres and radians, largest component 1
    /// (the real part after normalization; the phases stay within a few degrees of 0 or 180°).
    pub shape: [f64; 6],
    /// Largest phase deviation of the shape's components from 0° or 180° [deg].
    pub phase_spread_deg: f64,
    /// Effectiveness factor ε_j (6.4).
    pub effectiveness: f64,
    /// Dimension of the controllable subspace of (A, B) linearized on this mode (6.2).
    pub controllability_rank: usize,
    /// Whether that rank is full (the number of states, 12 + N).
    pub controllable: bool,
    /// The eigenvalue λ of the passive state matrix [1/s].
    #[serde(skip)]
    pub eigenvalue: Complex<f64>,
    /// The unit eigenvector [x̄; ẋ̄] of the passive state matrix.
    #[serde(skip)]
    pub eigenvector: DVector<Complex<f64>>,
}

/// Unit normal eigenvector of `a` for eigenvalue `lambda`: the right singular vector of
/// (A − λI) with the smallest singular value.
fn eigenvector(a: &DMatrix<f64>, lambda: Complex<f64>) -> DVector<Complex<f64>> {
    let n = a.nrows();
    let m = DMatrix::from_fn(n, n, |r, c| {
        Complex::new(a[(r, c)], 0.0) - if r == c { lambda } else { Complex::new(0.0, 0.0) }
    });
    let svd = m.svd(false, true);
    let v_t = svd.v_t.expect("V requested");
    let (k, _) = svd
        .singular_values
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(b.1))
        .expect("non-empty");
    v_t.row(k).adjoint()
}

/// Rank of a complex matrix by SVD with a tolerance relative to its largest singular value.
fn rank(m: &DMatrix<Complex<f64>>) -> usize {
    let sv = m.clone().svd(false, false).singular_values;
    let tol = 1e-9 * sv.max();
    sv.iter().filter(|&&s| s > tol).count()
}

impl Suspension {
    /// The six modes at zero current (6.2.1), ordered as in table 6.1: 1st rocking x, 1st rocking
    /// y, 2nd rocking x, 2nd rocking y, vertical translation, yaw (further modes of a kind follow).
    /// The dampers' data sets come with the resolved suspension ([`super::SuspensionSpec::resolve`]).
    pub fn modes(&self) -> Option<Vec<Mode>> {
        self.modes_with(false)
    }

    /// [`Suspension::modes`], optionally including the geometric (preload) stiffness.
    pub fn modes_with(&self, geometric: bool) -> Option<Vec<Mode>> {
        let a = self.passive_state_matrix_with(geometric)?;
        Some(self.modes_of(&a))
    }

    /// The modes of any 12 × 12 passive state matrix `[[0, I], [−μ⁻¹K, −μ⁻¹C]]` of this
    /// suspension's payload (the reference model's, or a physics engine's linearization), named,
    /// ordered and rated as [`Suspension::modes`] does.
    pub fn modes_of(&self, a: &DMatrix<f64>) -> Vec<Mode> {
        let a = a.clone();
        let eig = a.clone().complex_eigenvalues();
        let mut raw: Vec<(Complex<f64>, DVector<Complex<f64>>)> =
            eig.iter().filter(|l| l.im > 1e-9).map(|&l| (l, eigenvector(&a, l))).collect();
        raw.sort_by(|x, y| x.0.im.total_cmp(&y.0.im));
        let mut modes: Vec<Mode> = raw
            .into_iter()
            .map(|(lambda, full)| {
                let v: [Complex<f64>; 6] = std::array::from_fn(|k| full[k]);
                let big =
                    *v.iter().max_by(|p, q| p.norm().total_cmp(&q.norm())).expect("six entries");
                let normalized: [Complex<f64>; 6] = std::array::from_fn(|k| v[k] / big);
                let shape: [f64; 6] = std::array::from_fn(|k| normalized[k].re);
                let phase_spread_deg = normalized
                    .iter()
                    .filter(|c| c.norm() > 1e-3)
                    .map(|c| {
                        let ang = c.arg().abs().to_degrees();
                        ang.min(180.0 - ang)
                    })
                    .fold(0.0, f64::max);
                let groups = [
                    (ModeKind::RockingX, shape[0].abs() + shape[4].abs()),
                    (ModeKind::RockingY, shape[1].abs() + shape[3].abs()),
                    (ModeKind::Vertical, shape[2].abs()),
                    (ModeKind::Yaw, shape[5].abs()),
                ];
                let kind = groups.iter().max_by(|p, q| p.1.total_cmp(&q.1)).expect("four groups").0;
                let (rank, n) = self.controllability(&a, &shape);
                Mode {
                    name: String::new(),
                    kind,
                    frequency_hz: lambda.im / (2.0 * std::f64::consts::PI),
                    damping_ratio: -lambda.re / lambda.norm(),
                    shape,
                    phase_spread_deg,
                    effectiveness: self.effectiveness(&shape),
                    controllability_rank: rank,
                    controllable: rank == n,
                    eigenvalue: lambda,
                    eigenvector: full,
                }
            })
            .collect();
        // Name each kind's modes in increasing frequency (they are sorted by frequency), then
        // order as table 6.1: 1st rocking x, 1st rocking y, 2nd rocking x, 2nd rocking y,
        // vertical, yaw; further modes of a kind follow.
        let ordinal = ["1st", "2nd", "3rd", "4th", "5th", "6th"];
        let mut count = [0usize; 4];
        let mut keyed: Vec<((usize, usize), Mode)> = modes
            .drain(..)
            .map(|mut m| {
                let k = count[m.kind as usize];
                count[m.kind as usize] += 1;
                m.name = match m.kind {
                    ModeKind::RockingX => format!("{} rocking x", ordinal[k.min(5)]),
                    ModeKind::RockingY => format!("{} rocking y", ordinal[k.min(5)]),
                    ModeKind::Vertical if k == 0 => "vertical translation".into(),
                    ModeKind::Vertical => format!("vertical translation {}", k + 1),
                    ModeKind::Yaw if k == 0 => "yaw".into(),
                    ModeKind::Yaw => format!("yaw {}", k + 1),
                };
                let rank = match m.kind {
                    ModeKind::RockingX | ModeKind::RockingY => k,
                    ModeKind::Vertical | ModeKind::Yaw => 2 + k,
                };
                ((rank, m.kind as usize), m)
            })
            .collect();
        keyed.sort_by_key(|(key, _)| *key);
        modes = keyed.into_iter().map(|(_, m)| m).collect();
        modes
    }

    /// ε_j of (6.4): the mean over dampers of |v_dᵀ l*| / (|v_d| |l*|), with v_d the motion of
    /// the damper's upper point in the mode (6.3) and l* its axis at equilibrium.
    pub fn effectiveness(&self, shape: &[f64; 6]) -> f64 {
        if self.dampers.is_empty() {
            return 0.0;
        }
        let cg = self.cg();
        let t = Vector3::new(shape[0], shape[1], shape[2]);
        let r = Vector3::new(shape[3], shape[4], shape[5]);
        let sum: f64 = self
            .dampers
            .iter()
            .map(|d| {
                let p = d.body_point.coords - cg;
                let v = t + r.cross(&p); // [I  −P] V_j, (6.3)
                let l = d.body_point.coords - d.floor_point.coords;
                let n = v.norm() * l.norm();
                if n > 0.0 { v.dot(&l).abs() / n } else { 0.0 }
            })
            .sum();
        sum / self.dampers.len() as f64
    }

    /// Controllable-subspace dimension of the (12 + N)-state system (4.44)–(4.45) linearized on a
    /// mode: ẋ̄ = V_j at the static position, so β_i = Λ_iᵀ (f_o,1 − c_po,1 q̇_i − f_y,1
    /// tanh(λ2 q̇_i)) (4.35) with q̇_i = Λ_i V_j. The rank of Q_c (6.2) is found by the equivalent
    /// Popov–Belevitch–Hautus test, n − Σ_λ (n − rank[A − λI, B]), which avoids the ill-scaled
    /// powers of A. Returns (rank, n).
    fn controllability(&self, passive: &DMatrix<f64>, shape: &[f64; 6]) -> (usize, usize) {
        let nd = self.dampers.len();
        let n = 12 + nd;
        let Some(mu_inv) = (self.mass_matrix() + self.damper_inertia()).try_inverse() else {
            return (0, n);
        };
        let cg = self.cg();
        let v = nalgebra::Vector6::from_column_slice(shape);
        let mut a = DMatrix::zeros(n, n);
        a.view_mut((0, 0), (12, 12)).copy_from(passive);
        let mut b = DMatrix::zeros(n, nd);
        for (i, d) in self.dampers.iter().enumerate() {
            let lam = d.lambda(&cg);
            let q_dot = (lam * v)[0];
            let (p1, p0) = (d.model.order(1), d.model.at(0.0));
            let s = p1.f0 - p1.c_po * q_dot - p1.f_y * (q_dot * p0.lambda2).tanh();
            let beta = mu_inv * lam.transpose() * s;
            a.view_mut((6, 12 + i), (6, 1)).copy_from(&beta);
            let tau = d.dataset.coil_lag_s;
            let tau = if tau > 0.0 { tau } else { 0.025 };
            a[(12 + i, 12 + i)] = -1.0 / tau;
            b[(12 + i, i)] = 1.0 / tau;
        }
        let ac = a.map(|x| Complex::new(x, 0.0));
        let bc = b.map(|x| Complex::new(x, 0.0));
        let mut deficit = 0;
        let eig = a.clone().complex_eigenvalues();
        let mut seen: Vec<Complex<f64>> = Vec::new();
        for &l in eig.iter() {
            if seen.iter().any(|s| (s - l).norm() < 1e-8 * l.norm().max(1.0)) {
                continue;
            }
            seen.push(l);
            let mut m = DMatrix::zeros(n, n + nd);
            m.view_mut((0, 0), (n, n)).copy_from(&(&ac - DMatrix::identity(n, n) * l));
            m.view_mut((0, n), (n, nd)).copy_from(&bc);
            deficit += n - rank(&m);
        }
        (n.saturating_sub(deficit), n)
    }
}
