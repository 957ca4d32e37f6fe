//! The scene's own linearization about its static equilibrium: finite differences of the
//! generalized forces on the cabinet (springs, gravity, the legs with their weight and their
//! zero-field damper law) with respect to the cabinet's pose and velocity, and the mass matrix
//! of the cabinet plus the leg links moving with it. Its modes come from the engine's
//! geometry — nonlinear kinematics, finite rotations — not from the small-angle matrices of
//! chapter 4, so comparing the two checks both.

use crate::Scene;
use crate::statics::G;
use models::suspension::skew;
use nalgebra::{DMatrix, Isometry3, Matrix3, Matrix3x6, Matrix6, Vector3, Vector6};

/// M, K and C of `M ẍ + C ẋ + K x = 0` about the equilibrium, in the coordinates of (4.1):
/// CG displacement and small rotation [x, y, z, φ, θ, ψ], global axes.
#[derive(Debug, Clone, PartialEq)]
pub struct Linearization {
    /// Mass matrix [kg, kg m²].
    pub mass: Matrix6<f64>,
    /// Stiffness −∂f/∂x̄.
    pub stiffness: Matrix6<f64>,
    /// Damping −∂f/∂ẋ̄.
    pub damping: Matrix6<f64>,
}

impl Linearization {
    /// The 12 × 12 state matrix [[0, I], [−M⁻¹K, −M⁻¹C]] (the form of 4.44), or None if M is
    /// singular.
    pub fn state_matrix(&self) -> Option<DMatrix<f64>> {
        let mi = self.mass.try_inverse()?;
        let mut a = DMatrix::zeros(12, 12);
        a.view_mut((0, 6), (6, 6)).fill_with_identity();
        a.view_mut((6, 0), (6, 6)).copy_from(&(-mi * self.stiffness));
        a.view_mut((6, 6), (6, 6)).copy_from(&(-mi * self.damping));
        Some(a)
    }

    /// The undamped natural frequencies [Hz], ascending (eigenvalues of M⁻¹K).
    pub fn undamped_frequencies_hz(&self) -> Option<Vec<f64>> {
        let mi = self.mass.try_inverse()?;
        let mut f: Vec<f64> = (mi * self.stiffness)
            .complex_eigenvalues()
            .iter()
            .map(|l| l.re.max(0.0).sqrt() / (2.0 * std::f64::consts::PI))
            .collect();
        f.sort_by(f64::total_cmp);
        Some(f)
    }
}

impl Scene {
    /// The generalized force [F; M] on the cabinet about its CG with the cabinet displaced by
    /// `x` (CG translation, rotation vector) and moving with `v` = [v_CG; ω], the floor at rest
    /// and each leg quasi-static.
    fn generalized_force(&self, x: &Vector6<f64>, v: &Vector6<f64>) -> Vector6<f64> {
        let pose = models::suspension::cabinet_pose(&self.cg, &(*x).into());
        let cg = self.cg + Vector3::new(x[0], x[1], x[2]);
        let floor = Isometry3::identity();
        let (lin, ang) = (Vector3::new(v[0], v[1], v[2]), Vector3::new(v[3], v[4], v[5]));
        let mut f = Vector3::new(0.0, 0.0, -G * self.mass_kg);
        let mut m = Vector3::zeros();
        for s in &self.springs {
            let force = s.force(&floor, &pose);
            f += force;
            m += (pose.transform_point(&s.seat.into()).coords - cg).cross(&force);
        }
        for (i, l) in self.legs.iter().enumerate() {
            let pin = pose.transform_point(&l.pin.into()).coords;
            let span = pin - l.pivot;
            let u = span.normalize();
            let q_dot = (lin + ang.cross(&(pin - cg))).dot(&u);
            let axial = self.rest_forces[i]
                - self.damper_stiffness[i] * (span.norm() - l.length_eq)
                - self.damper_damping[i] * q_dot;
            let force = l.mass.pin_force(&l.pivot, &pin, axial);
            f += force;
            m += (pin - cg).cross(&force);
        }
        Vector6::new(f.x, f.y, f.z, m.x, m.y, m.z)
    }

    /// The scene's linearization about the static equilibrium (central differences of step
    /// 1e-6 m or rad, and m/s or rad/s), with each damper's zero-field k_d,0 and c_po,0 (4.33).
    pub fn linearize(&self) -> Linearization {
        let h = 1e-6;
        let zero = Vector6::zeros();
        let jac = |by_velocity: bool| {
            let mut j = Matrix6::zeros();
            for k in 0..6 {
                let mut d = Vector6::zeros();
                d[k] = h;
                let (plus, minus) = if by_velocity {
                    (self.generalized_force(&zero, &d), self.generalized_force(&zero, &-d))
                } else {
                    (self.generalized_force(&d, &zero), self.generalized_force(&-d, &zero))
                };
                j.set_column(k, &(-(plus - minus) / (2.0 * h)));
            }
            j
        };
        let mut mass = Matrix6::zeros();
        mass.fixed_view_mut::<3, 3>(0, 0).copy_from(&(Matrix3::identity() * self.mass_kg));
        mass.fixed_view_mut::<3, 3>(3, 3).copy_from(&self.inertia);
        for l in &self.legs {
            let span = l.pin - l.pivot;
            let len = span.norm();
            let mut e = Matrix3x6::zeros();
            e.fixed_view_mut::<3, 3>(0, 0).copy_from(&Matrix3::identity());
            e.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-skew(&(l.pin - self.cg))));
            mass += e.transpose() * l.mass.pin_mass(&(span / len), len) * e;
        }
        Linearization { mass, stiffness: jac(false), damping: jac(true) }
    }
}
