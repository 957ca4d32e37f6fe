//! The small-angle 6-DOF reference model of chapter 4 for N suspension legs: generalized mass
//! (4.9–4.10), coil-spring stiffness (4.12–4.20), damper projections Λ_i (4.24), the zero-field
//! damper matrices (4.33) and the passive state matrix (4.44).
//!
//! Coordinates are global with the origin at the payload's CG at static equilibrium; body and
//! global frames share their orientation there, so `T_BO = I` in (4.10). The generalized
//! displacement is x̄ = [x, y, z, φ, θ, ψ] (4.1).

use nalgebra::{DMatrix, Matrix3, Matrix6, RowVector6, Vector3};
use serde::{Deserialize, Serialize};

/// The rigid payload.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Payload {
    /// Mass m [kg].
    pub mass_kg: f64,
    /// Inertia tensor about the CG in body axes [kg m²] (the I_ij of 4.9).
    pub inertia_kg_m2: [[f64; 3]; 3],
}

/// One coil spring: constant axial and lateral stiffness in its own frame (4.12).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CoilSpring {
    /// Attachment k_i on the body, relative to the CG [m].
    pub body_point: [f64; 3],
    /// Spring axis k̂₃ in global coordinates (unit vector).
    pub axis: [f64; 3],
    /// Axial stiffness k_a [N/m].
    pub axial_n_per_m: f64,
    /// Lateral stiffness k_l [N/m].
    pub lateral_n_per_m: f64,
}

/// One MR damper's attachment geometry and its zero-field linear parameters.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DamperLink {
    /// Upper attachment d_i on the body, relative to the CG [m].
    pub body_point: [f64; 3],
    /// Lower attachment D_i on the floor, relative to the CG at equilibrium [m].
    pub floor_point: [f64; 3],
    /// Zero-field stiffness k_d,0 [N/m] (4.33).
    pub k_d0: f64,
    /// Zero-field post-yield damping c_po,0 [N s/m] (4.33).
    pub c_po0: f64,
    /// Zero-field fluid inertia m_f,0 [kg] (4.33).
    pub m_f0: f64,
}

impl DamperLink {
    /// Unit vector d̂₃ from D_i to d_i, the damper axis.
    pub fn axis(&self) -> Vector3<f64> {
        (Vector3::from(self.body_point) - Vector3::from(self.floor_point)).normalize()
    }

    /// Λ_i = [0 0 1] T_DO [I  −P_d] (4.24): the stroke of a generalized displacement (4.23).
    pub fn lambda(&self) -> RowVector6<f64> {
        let u = self.axis();
        let moment = Vector3::from(self.body_point).cross(&u);
        RowVector6::new(u.x, u.y, u.z, moment.x, moment.y, moment.z)
    }
}

/// Skew-symmetric cross-product matrix P of (4.4): `P v = p × v`.
pub fn skew(p: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -p.z, p.y, p.z, 0.0, -p.x, -p.y, p.x, 0.0)
}

/// A suspension: payload, coil springs and damper legs — the linear reference model's input.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Suspension {
    /// The payload.
    pub payload: Payload,
    /// The coil springs.
    pub springs: Vec<CoilSpring>,
    /// The dampers.
    pub dampers: Vec<DamperLink>,
}

impl Suspension {
    /// Generalized mass matrix M̄ (4.9) in the global frame (4.10, with T_BO = I).
    pub fn mass_matrix(&self) -> Matrix6<f64> {
        let mut m = Matrix6::zeros();
        for k in 0..3 {
            m[(k, k)] = self.payload.mass_kg;
        }
        let i = Matrix3::from(self.payload.inertia_kg_m2).transpose();
        m.fixed_view_mut::<3, 3>(3, 3).copy_from(&i);
        m
    }

    /// Generalized spring stiffness K̄ = Σ K̄_i (4.19–4.20), with ᴼK_i = T diag(k_l, k_l, k_a) Tᵀ
    /// (4.12–4.13) for a spring frame whose k̂₃ is the spring axis.
    pub fn spring_stiffness(&self) -> Matrix6<f64> {
        let mut total = Matrix6::zeros();
        for s in &self.springs {
            let a = Vector3::from(s.axis).normalize();
            // diag(k_l, k_l, k_a) in any frame with k̂₃ = a: k_l I + (k_a − k_l) a aᵀ.
            let k = Matrix3::identity() * s.lateral_n_per_m
                + a * a.transpose() * (s.axial_n_per_m - s.lateral_n_per_m);
            let p = skew(&Vector3::from(s.body_point));
            let mut ki = Matrix6::zeros();
            ki.fixed_view_mut::<3, 3>(0, 0).copy_from(&k);
            ki.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-k * p));
            ki.fixed_view_mut::<3, 3>(3, 0).copy_from(&(-p.transpose() * k));
            ki.fixed_view_mut::<3, 3>(3, 3).copy_from(&(p.transpose() * k * p));
            total += ki;
        }
        total
    }

    /// Σ Λ_iᵀ w_i Λ_i of (4.33) for per-damper weights `w` (k_d,0, c_po,0 or m_f,0).
    fn damper_sum(&self, w: impl Fn(&DamperLink) -> f64) -> Matrix6<f64> {
        self.dampers.iter().map(|d| d.lambda().transpose() * d.lambda() * w(d)).sum()
    }

    /// Zero-field damper stiffness k̄_d,0 (4.33).
    pub fn damper_stiffness(&self) -> Matrix6<f64> {
        self.damper_sum(|d| d.k_d0)
    }

    /// Zero-field damper damping c̄_po,0 (4.33).
    pub fn damper_damping(&self) -> Matrix6<f64> {
        self.damper_sum(|d| d.c_po0)
    }

    /// Zero-field damper inertia m̄_f,0 (4.33).
    pub fn damper_inertia(&self) -> Matrix6<f64> {
        self.damper_sum(|d| d.m_f0)
    }

    /// Damper Jacobian Γ (4.98), whose columns are Λ_iᵀ.
    pub fn gamma(&self) -> DMatrix<f64> {
        DMatrix::from_fn(6, self.dampers.len(), |r, c| self.dampers[c].lambda()[r])
    }

    /// The passive (zero-current) 12 × 12 state matrix of (4.44) without the current states:
    /// `[[0, I], [−μ̄⁻¹(K̄ + k̄_d,0), −μ̄⁻¹ c̄_po,0]]` with μ̄ = M̄ + m̄_f,0. None if μ̄ is singular.
    pub fn passive_state_matrix(&self) -> Option<DMatrix<f64>> {
        let mu_inv = (self.mass_matrix() + self.damper_inertia()).try_inverse()?;
        let k = -mu_inv * (self.spring_stiffness() + self.damper_stiffness());
        let c = -mu_inv * self.damper_damping();
        let mut a = DMatrix::zeros(12, 12);
        a.view_mut((0, 6), (6, 6)).fill_with_identity();
        a.view_mut((6, 0), (6, 6)).copy_from(&k);
        a.view_mut((6, 6), (6, 6)).copy_from(&c);
        Some(a)
    }
}
