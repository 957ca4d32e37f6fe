//! Quasi-static force elements of the scene, shared by the Rapier stepping, the static
//! equilibrium and the scene's own linearization: the three-axis linear coil spring (4.12) and
//! the damper leg as a pinned strut with its own weight.

use crate::SceneError;
use models::suspension::Suspension;
use nalgebra::{DMatrix, DVector, Isometry3, Matrix3, Vector3};

/// Standard gravity [m/s²] (the one of `models`).
pub use models::units::G;

/// A coil spring as a three-axis linear spring (4.12): `K = k_l I + (k_a − k_l) a aᵀ` in the
/// floor's axes, between a free-end point fixed to the floor and a seat fixed to the cabinet. The
/// force on the cabinet is `K (A − C)`; it stores `½ (A − C)ᵀ K (A − C)` and dissipates nothing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spring {
    /// Free end A in the floor frame [m]: the seat moved along the axis by the URDF's static
    /// compression (the offset of its frames A and C), then by the scene's preload solution.
    pub free_end: Vector3<f64>,
    /// Seat C in the cabinet frame [m].
    pub seat: Vector3<f64>,
    /// Spring axis in the floor frame (unit).
    pub axis: Vector3<f64>,
    /// Stiffness matrix in the floor frame [N/m].
    pub k: Matrix3<f64>,
}

impl Spring {
    /// A spring of axial stiffness `k_a` and lateral `k_l` along `axis`.
    pub fn new(
        free_end: Vector3<f64>,
        seat: Vector3<f64>,
        axis: Vector3<f64>,
        k_a: f64,
        k_l: f64,
    ) -> Self {
        let a = axis.normalize();
        let k = Matrix3::identity() * k_l + a * a.transpose() * (k_a - k_l);
        Self { free_end, seat, axis: a, k }
    }

    /// Stretch `A − C` in world coordinates for floor and cabinet poses.
    pub fn stretch(&self, floor: &Isometry3<f64>, cabinet: &Isometry3<f64>) -> Vector3<f64> {
        floor.transform_point(&self.free_end.into()).coords
            - cabinet.transform_point(&self.seat.into()).coords
    }

    /// Force on the cabinet at its seat [N] (world axes; the floor does not rotate).
    pub fn force(&self, floor: &Isometry3<f64>, cabinet: &Isometry3<f64>) -> Vector3<f64> {
        self.k * self.stretch(floor, cabinet)
    }

    /// Axial compression from the free length [m] (positive: compressed).
    pub fn compression(&self, floor: &Isometry3<f64>, cabinet: &Isometry3<f64>) -> f64 {
        self.stretch(floor, cabinet).dot(&self.axis)
    }

    /// Stored energy [J].
    pub fn energy(&self, floor: &Isometry3<f64>, cabinet: &Isometry3<f64>) -> f64 {
        let d = self.stretch(floor, cabinet);
        0.5 * d.dot(&(self.k * d))
    }
}

/// A damper leg's mass distribution along its axis, for its weight and inertia.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LegMass {
    /// Cylinder mass [kg] (the universal joint's cross lumped in).
    pub cylinder_kg: f64,
    /// Cylinder centre of mass from the floor pivot along the axis [m].
    pub cylinder_com_m: f64,
    /// Cylinder transverse inertia about its centre of mass [kg m²].
    pub cylinder_inertia: f64,
    /// Rod mass [kg].
    pub rod_kg: f64,
    /// Rod centre of mass from the cabinet pin along the axis [m] (negative: toward the floor).
    pub rod_com_m: f64,
    /// Rod transverse inertia about its centre of mass [kg m²].
    pub rod_inertia: f64,
    /// Whether the rod rides with the pin along the stroke (a cylinder–rod chain) or is fixed to
    /// the cylinder (a strut, [`crate::LegChain::Strut`]).
    pub rod_rides_stroke: bool,
    /// The leg's length at rest [m]: where a strut's rod stays, whatever the stroke.
    pub rest_length_m: f64,
}

impl LegMass {
    /// The mass distribution of a damper leg read from the URDF, built as `chain`.
    pub fn of(d: &models::suspension::DamperLink, chain: crate::LegChain) -> Self {
        Self {
            cylinder_kg: d.cylinder.mass_kg,
            cylinder_com_m: d.cylinder.com_m,
            cylinder_inertia: d.cylinder.inertia_kg_m2[0],
            rod_kg: d.rod.mass_kg,
            rod_com_m: d.rod.com_m,
            rod_inertia: d.rod.inertia_kg_m2[0],
            rod_rides_stroke: chain.rod_rides_the_stroke(),
            rest_length_m: (d.body_point - d.floor_point).norm(),
        }
    }

    /// Force on the cabinet at the pin [N] of a leg from floor pivot `pivot` to pin `pin` whose
    /// damper pushes the two apart with `axial` [N], in static balance with gravity: a rod that
    /// rides the stroke reduces the push along the axis by its weight (a strut's rod weighs on
    /// the pivot instead), and the moment of both links' weight about the pivot is carried by a
    /// force across the axis at the pin (the universal joint carries no swing moment).
    pub fn pin_force(&self, pivot: &Vector3<f64>, pin: &Vector3<f64>, axial: f64) -> Vector3<f64> {
        let span = pin - pivot;
        let len = span.norm();
        let u = span / len;
        let g = Vector3::new(0.0, 0.0, -G);
        // Moment arm-weighted weight G of the whole leg about the pivot: M = u × G.
        let weight_moment =
            g * (self.cylinder_kg * self.cylinder_com_m + self.rod_kg * self.rod_arm(len));
        let across = (weight_moment - u * u.dot(&weight_moment)) / len;
        let riding = if self.rod_rides_stroke { self.rod_kg } else { 0.0 };
        u * (axial + riding * g.dot(&u)) + across
    }

    /// The rod's centre of mass from the pivot [m] for a leg of length `len`: it rides with the
    /// pin, or on a strut stays where it was built.
    fn rod_arm(&self, len: f64) -> f64 {
        let length = if self.rod_rides_stroke { len } else { self.rest_length_m };
        length + self.rod_com_m
    }

    /// Effective mass of the leg at its pin [kg], as a 3 × 3 matrix in world axes for a leg of
    /// length `len` along `u`: a riding rod moves with the pin along the axis (a strut's does
    /// not), and both links swing about the pivot with the pin's motion across it.
    pub fn pin_mass(&self, u: &Vector3<f64>, len: f64) -> Matrix3<f64> {
        let across = (self.rod_kg * self.rod_arm(len).powi(2)
            + self.rod_inertia
            + self.cylinder_kg * self.cylinder_com_m.powi(2)
            + self.cylinder_inertia)
            / (len * len);
        let axial = u * u.transpose();
        let riding = if self.rod_rides_stroke { self.rod_kg } else { 0.0 };
        axial * riding + (Matrix3::identity() - axial) * across
    }
}

/// The coil springs of `sus` preloaded so that the drawn pose — dampers at mid-stroke, each
/// exerting `rest_forces[i]` — is the exact static equilibrium with gravity on the payload and
/// on the leg links (5.8)–(5.10), and the largest move of a free end from the URDF's [m]. The
/// URDF's free ends balance the payload alone; the least-norm move of the free ends cancels the
/// wrench about the CG the legs' weight leaves (choosing the mounting heights l_b of 5.10). The
/// legs are built as `chain` (which decides where the rod's weight goes).
pub fn balanced_springs(
    sus: &Suspension,
    rest_forces: &[f64],
    chain: crate::LegChain,
) -> Result<(Vec<Spring>, f64), SceneError> {
    let cg = sus.cg();
    let mut springs: Vec<Spring> = sus
        .springs
        .iter()
        .map(|s| {
            let axis = Vector3::from(s.axis).normalize();
            let seat = s.body_point.coords;
            Spring::new(s.free_end(), seat, axis, s.axial_n_per_m, s.lateral_n_per_m)
        })
        .collect();
    let id = Isometry3::identity();
    let mut force = Vector3::new(0.0, 0.0, -G * sus.payload.mass_kg);
    let mut moment = Vector3::zeros();
    for s in &springs {
        let f = s.force(&id, &id);
        force += f;
        moment += (s.seat - cg).cross(&f);
    }
    for (d, &rest) in sus.dampers.iter().zip(rest_forces) {
        let (pivot, pin) = (d.floor_point.coords, d.body_point.coords);
        let f = LegMass::of(d, chain).pin_force(&pivot, &pin, rest);
        force += f;
        moment += (pin - cg).cross(&f);
    }
    let residual = DVector::from_iterator(6, force.iter().chain(moment.iter()).copied());
    let mut jac = DMatrix::zeros(6, 3 * springs.len());
    for (j, s) in springs.iter().enumerate() {
        let r = models::suspension::skew(&(s.seat - cg));
        jac.view_mut((0, 3 * j), (3, 3)).copy_from(&s.k);
        jac.view_mut((3, 3 * j), (3, 3)).copy_from(&(r * s.k));
    }
    let jjt = &jac * jac.transpose();
    let shift =
        jjt.cholesky().map(|c| jac.transpose() * c.solve(&(-&residual))).ok_or_else(|| {
            SceneError::Equilibrium(
                "the springs cannot balance the payload in all six directions".into(),
            )
        })?;
    let mut correction: f64 = 0.0;
    for (j, s) in springs.iter_mut().enumerate() {
        let d = Vector3::new(shift[3 * j], shift[3 * j + 1], shift[3 * j + 2]);
        correction = correction.max(d.norm());
        s.free_end += d;
    }
    Ok((springs, correction))
}
