//! The small-angle 6-DOF reference model of chapter 4 for N suspension legs: generalized mass
//! (4.9–4.10), coil-spring stiffness (4.12–4.20), damper projections Λ_i (4.24), the zero-field
//! damper matrices (4.33) and the passive state matrix (4.44).
//!
//! Points are given in the payload (cabinet) link frame at static equilibrium, whose axes are the
//! global axes there (so `T_BO = I` in 4.10); the model works relative to the CG. The generalized
//! displacement is x̄ = [x, y, z, φ, θ, ψ] (4.1). The URDF files in `urdf/` are read as a
//! [`SuspensionSpec`] by [`SuspensionSpec::from_urdf`] and resolved into a [`Suspension`] by
//! [`SuspensionSpec::resolve`].

pub mod limits;
mod modes;
pub mod plant;
pub mod reference;
mod urdf;

pub use modes::{Mode, ModeKind};
pub use urdf::SuspensionError;

use nalgebra::{DMatrix, Isometry3, Matrix3, Matrix6, Point3, RowVector6, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

/// The rigid payload.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Payload {
    /// Mass m [kg].
    pub mass_kg: f64,
    /// Inertia tensor about the CG in body axes [kg m²] (the I_ij of 4.9).
    pub inertia_kg_m2: [[f64; 3]; 3],
    /// Position of the CG in the payload link frame [m].
    pub cg_m: Point3<f64>,
}

/// One coil spring: constant axial and lateral stiffness in its own frame (4.12).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CoilSpring {
    /// Seat k_i on the body, in the payload frame [m].
    pub body_point: Point3<f64>,
    /// Spring axis k̂₃ in global coordinates (unit vector).
    pub axis: [f64; 3],
    /// Axial stiffness k_a [N/m].
    pub axial_n_per_m: f64,
    /// Lateral stiffness k_l [N/m].
    pub lateral_n_per_m: f64,
    /// Static compression δ_s along the axis at equilibrium [m] (5.8).
    pub preload_compression_m: f64,
}

impl CoilSpring {
    /// The spring's free end in the payload frame [m]: the seat moved along the axis by the
    /// static compression δ_s (5.8), where the floor holds the spring.
    pub fn free_end(&self) -> Vector3<f64> {
        let axis = Vector3::from(self.axis).normalize();
        self.body_point.coords + axis * self.preload_compression_m
    }
}

/// The cabinet frame's pose for the generalized displacement x̄ = [x, y, z, φ, θ, ψ] (4.1) of a
/// CG at `cg` (payload frame): the CG translated by [x, y, z], the cabinet turned about it by the
/// rotation vector [φ, θ, ψ] — the small-angle coordinates read as a finite rotation.
pub fn cabinet_pose(cg: &Vector3<f64>, x: &[f64; 6]) -> Isometry3<f64> {
    let rot = UnitQuaternion::from_scaled_axis(Vector3::new(x[3], x[4], x[5]));
    Isometry3::from_parts((cg + Vector3::new(x[0], x[1], x[2]) - rot * cg).into(), rot)
}

/// Mass properties of one rigid link of a damper leg (the cylinder or the rod), in the link's
/// joint frame whose z axis is the damper axis.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct LegLink {
    /// Mass [kg].
    pub mass_kg: f64,
    /// Centre of mass along the damper axis from the link frame's origin [m]: the floor pivot
    /// for the cylinder, the rod end at the cabinet for the rod (negative: toward the floor).
    pub com_m: f64,
    /// Inertia about the centre of mass [kg m²]: transverse (ixx = iyy) and axial (izz).
    pub inertia_kg_m2: [f64; 2],
}

/// One MR damper as the configuration gives it: attachment geometry, leg links and its data set
/// by name. [`SuspensionSpec::resolve`] turns it into a [`DamperLink`].
#[derive(Debug, Clone, PartialEq)]
pub struct DamperSpec {
    /// Name of the leg.
    pub name: String,
    /// Name or path of the damper data set.
    pub dataset: String,
    /// Static stroke q* [m] (4.22).
    pub q_star_m: f64,
    /// Upper attachment d_i on the body, in the payload frame [m].
    pub body_point: Point3<f64>,
    /// Lower attachment D_i on the floor, in the payload frame at equilibrium [m].
    pub floor_point: Point3<f64>,
    /// The leg's cylinder link (with its universal joint's cross lumped in), from the URDF.
    pub cylinder: LegLink,
    /// The leg's rod link, from the URDF.
    pub rod: LegLink,
}

/// One MR damper of a resolved suspension: its geometry, the data set it owns, and its
/// current-quadratic model and zero-field linear parameters at the suspension's temperature.
#[derive(Debug, Clone, PartialEq)]
pub struct DamperLink {
    /// Name of the leg.
    pub name: String,
    /// The data set's name or path as the configuration gives it (the FMU's `dataset`).
    pub dataset_source: String,
    /// The damper's data set.
    pub dataset: crate::damper::DamperDataSet,
    /// Static stroke q* [m] (4.22).
    pub q_star_m: f64,
    /// Upper attachment d_i on the body, in the payload frame [m].
    pub body_point: Point3<f64>,
    /// Lower attachment D_i on the floor, in the payload frame at equilibrium [m].
    pub floor_point: Point3<f64>,
    /// Zero-field stiffness k_d,0 [N/m] (4.33).
    pub k_d0: f64,
    /// Zero-field post-yield damping c_po,0 [N s/m] (4.33).
    pub c_po0: f64,
    /// Zero-field fluid inertia m_f,0 [kg] (4.33).
    pub m_f0: f64,
    /// The damper's current-quadratic model (4.52) at the suspension's temperature; the
    /// controllability analysis (6.2) needs its first-order coefficients (4.35).
    pub model: crate::damper::CurrentQuadratic,
    /// The leg's cylinder link (with its universal joint's cross lumped in), from the URDF.
    pub cylinder: LegLink,
    /// The leg's rod link, from the URDF.
    pub rod: LegLink,
    /// The damper's departure from its data set; [`DamperLink::model`] and the zero-field
    /// parameters include it.
    pub scatter: crate::damper::DamperScatter,
}

impl DamperSpec {
    /// The damper with data set `dataset` (read from [`DamperSpec::dataset`]) at
    /// `temperature_c`: its zero-field k_d,0, c_po,0, m_f,0 (4.33) and model (4.52).
    pub fn resolve(
        &self,
        dataset: crate::damper::DamperDataSet,
        temperature_c: f64,
    ) -> Result<DamperLink, crate::damper::DataSetError> {
        let model = dataset.model_at(temperature_c)?;
        let p = model.at(0.0);
        Ok(DamperLink {
            name: self.name.clone(),
            dataset_source: self.dataset.clone(),
            dataset,
            q_star_m: self.q_star_m,
            body_point: self.body_point,
            floor_point: self.floor_point,
            k_d0: p.k_d,
            c_po0: p.c_po,
            m_f0: p.m_f.max(0.0),
            model,
            cylinder: self.cylinder,
            rod: self.rod,
            scatter: crate::damper::DamperScatter::NOMINAL,
        })
    }
}

impl DamperLink {
    /// The same damper departing from its data set by `scatter` (replacing any earlier
    /// scatter): its model and zero-field parameters (4.33) scaled. Exact for a nominal damper;
    /// an earlier scatter is divided out, to rounding (resolve afresh for an exact nominal).
    pub fn with_scatter(mut self, scatter: crate::damper::DamperScatter) -> Self {
        let nominal = self.model.scattered(&crate::damper::DamperScatter {
            factors: self.scatter.factors.map(|f| 1.0 / f),
        });
        self.model = nominal.scattered(&scatter);
        let p = self.model.at(0.0);
        (self.k_d0, self.c_po0, self.m_f0) = (p.k_d, p.c_po, p.m_f.max(0.0));
        self.scatter = scatter;
        self
    }

    /// The damper as its configuration gives it.
    pub fn spec(&self) -> DamperSpec {
        DamperSpec {
            name: self.name.clone(),
            dataset: self.dataset_source.clone(),
            q_star_m: self.q_star_m,
            body_point: self.body_point,
            floor_point: self.floor_point,
            cylinder: self.cylinder,
            rod: self.rod,
        }
    }

    /// Unit vector d̂₃ from D_i to d_i, the damper axis.
    pub fn axis(&self) -> Vector3<f64> {
        (self.body_point.coords - self.floor_point.coords).normalize()
    }

    /// Λ_i = [0 0 1] T_DO [I  −P_d] (4.24) for a CG at `cg`: the stroke of a generalized
    /// displacement (4.23).
    pub fn lambda(&self, cg: &Vector3<f64>) -> RowVector6<f64> {
        let u = self.axis();
        let moment = (self.body_point.coords - cg).cross(&u);
        RowVector6::new(u.x, u.y, u.z, moment.x, moment.y, moment.z)
    }
}

/// Skew-symmetric cross-product matrix P of (4.4): `P v = p × v`.
pub fn skew(p: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -p.z, p.y, p.z, 0.0, -p.x, -p.y, p.x, 0.0)
}

/// A suspension: payload, coil springs and damper legs — the one description every consumer uses.
/// `D` is [`DamperLink`] once the dampers' data sets are resolved (the default, what every
/// analysis takes) and [`DamperSpec`] as the URDF gives it ([`SuspensionSpec`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Suspension<D = DamperLink> {
    /// Configuration name (the URDF robot name).
    pub name: String,
    /// Outer size of the payload box [m] (x, y, z), from the payload's visual box.
    pub payload_size_m: [f64; 3],
    /// Centre of the payload's visual box in the payload frame [m].
    pub payload_box_center_m: [f64; 3],
    /// Named accelerometer locations in the payload frame [m] (`top_corner`, `cg`, …).
    pub accelerometers: Vec<(String, Point3<f64>)>,
    /// The payload.
    pub payload: Payload,
    /// The coil springs.
    pub springs: Vec<CoilSpring>,
    /// The dampers.
    pub dampers: Vec<D>,
}

/// A suspension as its URDF describes it, before the dampers' data sets are read.
pub type SuspensionSpec = Suspension<DamperSpec>;

impl SuspensionSpec {
    /// The suspension with each damper's data set, found by `resolve` from its name or path,
    /// at `temperature_c` ([`DamperSpec::resolve`]).
    pub fn resolve<E>(
        self,
        temperature_c: f64,
        mut resolve: impl FnMut(&str) -> Result<crate::damper::DamperDataSet, E>,
    ) -> Result<Suspension, E>
    where
        E: From<crate::damper::DataSetError>,
    {
        let dampers = self
            .dampers
            .iter()
            .map(|d| Ok(d.resolve(resolve(&d.dataset)?, temperature_c)?))
            .collect::<Result<Vec<_>, E>>()?;
        Ok(self.with_dampers(dampers))
    }
}

impl<D> Suspension<D> {
    /// The same payload and springs with other dampers.
    fn with_dampers<T>(self, dampers: Vec<T>) -> Suspension<T> {
        Suspension {
            name: self.name,
            payload_size_m: self.payload_size_m,
            payload_box_center_m: self.payload_box_center_m,
            accelerometers: self.accelerometers,
            payload: self.payload,
            springs: self.springs,
            dampers,
        }
    }

    /// The CG in the payload frame.
    pub fn cg(&self) -> Vector3<f64> {
        self.payload.cg_m.coords
    }

    /// The CG height as a fraction of the cabinet height (the payload variants of 6.4).
    pub fn cg_fraction(&self) -> f64 {
        self.payload.cg_m[2] / self.payload_size_m[2]
    }

    /// The same suspension with another payload: mass [kg], CG height above the payload frame
    /// origin [m] and inertia diagonal about the CG [kg m²] (a scenario override, 6.4).
    pub fn with_payload(&self, mass_kg: f64, cg_height_m: f64, inertia_diag: [f64; 3]) -> Self
    where
        D: Clone,
    {
        let mut s = self.clone();
        s.payload.mass_kg = mass_kg;
        s.payload.cg_m[2] = cg_height_m;
        s.payload.inertia_kg_m2 =
            [[inertia_diag[0], 0.0, 0.0], [0.0, inertia_diag[1], 0.0], [0.0, 0.0, inertia_diag[2]]];
        s
    }

    /// A named accelerometer location relative to the CG [m].
    pub fn accelerometer(&self, name: &str) -> Option<Vector3<f64>> {
        self.accelerometers.iter().find(|(n, _)| n == name).map(|(_, p)| p.coords - self.cg())
    }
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
            let p = skew(&(s.body_point.coords - self.cg()));
            let mut ki = Matrix6::zeros();
            ki.fixed_view_mut::<3, 3>(0, 0).copy_from(&k);
            ki.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-k * p));
            ki.fixed_view_mut::<3, 3>(3, 0).copy_from(&(-p.transpose() * k));
            ki.fixed_view_mut::<3, 3>(3, 3).copy_from(&(p.transpose() * k * p));
            total += ki;
        }
        total
    }

    /// The critical damping 2 √(K_kk μ_kk) of each generalized coordinate taken alone, with
    /// K = K̄ + k̄_d,0 and μ = M̄ + m̄_f,0 (4.33, zero field, no gravity stiffness) [N s/m for
    /// x, y, z; N m s/rad for φ, θ, ψ]. A non-positive stiffness or mass gives 0; a non-finite
    /// entry gives NaN.
    pub fn diagonal_critical_damping(&self) -> [f64; 6] {
        let k = self.spring_stiffness() + self.damper_stiffness();
        let m = self.mass_matrix() + self.damper_inertia();
        std::array::from_fn(|i| {
            let (k, m) = (k[(i, i)], m[(i, i)]);
            if k.is_nan() || m.is_nan() { f64::NAN } else { 2.0 * (k.max(0.0) * m.max(0.0)).sqrt() }
        })
    }

    /// Σ Λ_iᵀ w_i Λ_i of (4.33) for per-damper weights `w` (k_d,0, c_po,0 or m_f,0).
    fn damper_sum(&self, w: impl Fn(&DamperLink) -> f64) -> Matrix6<f64> {
        let cg = self.cg();
        self.dampers.iter().map(|d| d.lambda(&cg).transpose() * d.lambda(&cg) * w(d)).sum()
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
        let cg = self.cg();
        DMatrix::from_fn(6, self.dampers.len(), |r, c| self.dampers[c].lambda(&cg)[r])
    }

    /// The linear state space of (4.43)–(4.49) at zero current, about the static equilibrium:
    /// A ((12 + N)², 4.44, with β̄ = 0 since the field-dependent forces vanish at rest), B
    /// ((12 + N) × N, 4.45) and E ((12 + N) × 19, 4.46) for w = [w̄; ẇ̄; ẅ̄; 1] (4.49). States are
    /// deviations from equilibrium, where the static forces of 4.46's last column (f̄_o,0 − f̄_y,0
    /// + f̄_g) are balanced by the preloads, so that column is zero. Each lag τ is the damper's (4.42).
    pub fn state_space(&self) -> Option<(DMatrix<f64>, DMatrix<f64>, DMatrix<f64>)> {
        let n = self.dampers.len();
        let mu_inv = (self.mass_matrix() + self.damper_inertia()).try_inverse()?;
        let k = self.spring_stiffness() + self.damper_stiffness();
        let c = self.damper_damping();
        let mut a = DMatrix::zeros(12 + n, 12 + n);
        a.view_mut((0, 6), (6, 6)).fill_with_identity();
        a.view_mut((6, 0), (6, 6)).copy_from(&(-mu_inv * k));
        a.view_mut((6, 6), (6, 6)).copy_from(&(-mu_inv * c));
        let mut b = DMatrix::zeros(12 + n, n);
        for (i, d) in self.dampers.iter().enumerate() {
            let tau = d.dataset.coil_lag_s;
            let tau = if tau > 0.0 { tau } else { f64::INFINITY };
            a[(12 + i, 12 + i)] = -1.0 / tau;
            b[(12 + i, i)] = 1.0 / tau;
        }
        let mut e = DMatrix::zeros(12 + n, 19);
        e.view_mut((6, 0), (6, 6)).copy_from(&(mu_inv * k));
        e.view_mut((6, 6), (6, 6)).copy_from(&(mu_inv * c));
        e.view_mut((6, 12), (6, 6)).copy_from(&(mu_inv * self.damper_inertia()));
        Some((a, b, e))
    }

    /// The damper attachment geometry relative to the CG, for [`crate::control::gamma_matrix`].
    pub fn leg_geometry(&self) -> Vec<crate::control::LegGeometry> {
        let cg = self.cg();
        self.dampers
            .iter()
            .map(|d| crate::control::LegGeometry {
                body_point: (d.body_point.coords - cg).into(),
                floor_point: (d.floor_point.coords - cg).into(),
            })
            .collect()
    }

    /// The same suspension with every damper's data set replaced by `dataset` at
    /// `temperature_c` (a study's damper override, e.g. the passive baseline of 6.4).
    pub fn with_dataset(
        &self,
        dataset: &crate::damper::DamperDataSet,
        temperature_c: f64,
    ) -> Result<Self, crate::damper::DataSetError> {
        self.re_resolved(temperature_c, |d| {
            (DamperSpec { dataset: dataset.name.clone(), ..d.spec() }, dataset.clone())
        })
    }

    /// The same suspension with its dampers as their data sets describe them (no scatter),
    /// resolved afresh at `temperature_c`.
    pub fn nominal_at(&self, temperature_c: f64) -> Result<Self, crate::damper::DataSetError> {
        let mut s = self.clone();
        for d in &mut s.dampers {
            *d = d.spec().resolve(d.dataset.clone(), temperature_c)?;
        }
        Ok(s)
    }

    /// The same suspension with each damper departing from its data set by the scatter of the
    /// same index (damper-to-damper scatter), applied to nominal dampers.
    ///
    /// # Panics
    /// If `scatter` does not have one entry per damper.
    pub fn with_damper_scatter(&self, scatter: &[crate::damper::DamperScatter]) -> Self {
        assert_eq!(scatter.len(), self.dampers.len(), "one scatter per damper");
        let mut s = self.clone();
        for (d, sc) in s.dampers.iter_mut().zip(scatter) {
            *d = d.clone().with_scatter(*sc);
        }
        s
    }

    /// The same suspension with each damper's model at `temperature_c`, from the data set it
    /// owns.
    pub fn at_temperature(&self, temperature_c: f64) -> Result<Self, crate::damper::DataSetError> {
        self.re_resolved(temperature_c, |d| (d.spec(), d.dataset.clone()))
    }

    /// Every damper resolved again at `temperature_c` from the spec and data set `source` gives.
    fn re_resolved(
        &self,
        temperature_c: f64,
        source: impl Fn(&DamperLink) -> (DamperSpec, crate::damper::DamperDataSet),
    ) -> Result<Self, crate::damper::DataSetError> {
        let mut s = self.clone();
        for d in &mut s.dampers {
            let (spec, dataset) = source(d);
            *d = spec.resolve(dataset, temperature_c)?.with_scatter(d.scatter);
        }
        Ok(s)
    }

    /// Static axial force of each damper on the body at rest at q* and zero field,
    /// `f0 − k_d q*` of (4.22) [N] (positive: pushing the body away from the floor).
    pub fn damper_static_forces(&self) -> Vec<f64> {
        self.dampers.iter().map(|d| d.model.at(0.0).f0 - d.k_d0 * d.q_star_m).collect()
    }

    /// Geometric (preload) stiffness the linear model of chapter 4 leaves out: the static forces
    /// that balance gravity change direction or lever arm as the payload moves.
    ///
    /// - Each load F_i (spring preload k_a δ_s along its axis, damper static force along its
    ///   axis) applied at p_i (from the CG) adds `(F_i·p_i) I − p_i F_iᵀ` to the rotational block:
    ///   the second-order change of its moment, δM = (r × p) × F. For vertical springs below the
    ///   CG this is the classic −W h loss of rocking stiffness. Gravity acts at the CG and adds
    ///   nothing.
    /// - A damper is pinned at both ends, so its force follows its axis: a strut of length L
    ///   pushing with P adds `−(P/L)(I − u uᵀ)` at its upper point (mapped by [I −P_d]).
    /// - A coil spring's measured lateral stiffness k_l was taken under its working load
    ///   (5.2.2.1), so its own P-delta effect is already in k_l and is not added again.
    pub fn geometric_stiffness(&self) -> Matrix6<f64> {
        let cg = self.cg();
        let mut k = Matrix6::zeros();
        let mut rotational = |f: Vector3<f64>, p: Vector3<f64>| {
            let block = Matrix3::identity() * f.dot(&p) - p * f.transpose();
            let mut r = k.fixed_view_mut::<3, 3>(3, 3);
            r += block;
        };
        for s in &self.springs {
            let f = Vector3::from(s.axis).normalize() * s.axial_n_per_m * s.preload_compression_m;
            rotational(f, s.body_point.coords - cg);
        }
        for (d, p_axial) in self.dampers.iter().zip(self.damper_static_forces()) {
            rotational(d.axis() * p_axial, d.body_point.coords - cg);
        }
        for (d, p_axial) in self.dampers.iter().zip(self.damper_static_forces()) {
            let u = d.axis();
            let len = (d.body_point.coords - d.floor_point.coords).norm();
            let lateral = (Matrix3::identity() - u * u.transpose()) * (-p_axial / len);
            let p = skew(&(d.body_point.coords - cg));
            let mut map = nalgebra::Matrix3x6::zeros();
            map.fixed_view_mut::<3, 3>(0, 0).copy_from(&Matrix3::identity());
            map.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-p));
            k += map.transpose() * lateral * map;
        }
        k
    }

    /// The passive (zero-current) 12 × 12 state matrix of (4.44) without the current states:
    /// `[[0, I], [−μ̄⁻¹(K̄ + k̄_d,0), −μ̄⁻¹ c̄_po,0]]` with μ̄ = M̄ + m̄_f,0. None if μ̄ is singular.
    pub fn passive_state_matrix(&self) -> Option<DMatrix<f64>> {
        self.passive_state_matrix_with(false)
    }

    /// [`Suspension::passive_state_matrix`], optionally with the geometric stiffness
    /// [`Suspension::geometric_stiffness`] added to K̄ + k̄_d,0.
    pub fn passive_state_matrix_with(&self, geometric: bool) -> Option<DMatrix<f64>> {
        let mu_inv = (self.mass_matrix() + self.damper_inertia()).try_inverse()?;
        let kg = if geometric { self.geometric_stiffness() } else { Matrix6::zeros() };
        let k = -mu_inv * (self.spring_stiffness() + self.damper_stiffness() + kg);
        let c = -mu_inv * self.damper_damping();
        let mut a = DMatrix::zeros(12, 12);
        a.view_mut((0, 6), (6, 6)).fill_with_identity();
        a.view_mut((6, 0), (6, 6)).copy_from(&k);
        a.view_mut((6, 6), (6, 6)).copy_from(&c);
        Some(a)
    }
}
