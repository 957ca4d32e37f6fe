//! The Rapier (f64) world of one suspension: a kinematic floor moved by the prescribed floor
//! motion w̄(t), the cabinet as a dynamic body with the URDF's mass, CG and inertia, each damper
//! leg hung from the floor by a universal joint — by default a rigid strut sliding and turning
//! freely at its cabinet pin, on request a two-link chain (cylinder, prismatic stroke, rod)
//! closed onto the cabinet by a spherical joint ([`LegChain`]) — and the coil springs as
//! three-axis linear springs (4.12) applied as forces. Gravity acts on every body.

use crate::SceneError;
use crate::sensors::LegReading;
use crate::statics::{G, LegMass, Spring};
use models::suspension::limits::LimitSample;
use models::suspension::reference::FloorMotion;
use models::suspension::{DamperLink, LegLink, Suspension};
use nalgebra::{Isometry3, Matrix3, Translation3, UnitQuaternion, Vector3};
use rapier3d_f64::prelude::*;

/// How a damper leg's cylinder and rod are joined at the stroke.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LegChain {
    /// A prismatic impulse joint, like the leg's universal and spherical joints (12 constraint
    /// rows per leg). Energy is conserved (0.07 % of the vibration energy in 10 s at 1 ms, `cargo
    /// run -p mrsim-scene --example energy_drift`; the 60 s energy test ran on it while it was the
    /// default). The default until the seventh session; `cargo run -p mrsim-cosim --example step_size_study` compares it with
    /// the strut.
    ImpulseJoints,
    /// A reduced-coordinate multibody (cylinder root, prismatic link). Rapier 0.36's multibody
    /// integration dissipates energy at this step size — about 14 % of the vibration energy in
    /// 10 s at 1 ms (`cargo run -p mrsim-scene --example energy_drift`) — damping the physics
    /// does not have, so it is not the default.
    Multibody,
    /// Cylinder and rod as one rigid strut: the universal joint at the floor (4 constraint rows)
    /// and, at the cabinet pin, a generic joint that leaves the stroke and every rotation free
    /// (2 rows) — 6 rows per leg against the chain's 12, which is what the solver's cost
    /// follows. The rod's mass then swings with the strut instead of riding with the pin along
    /// the stroke: the cabinet no longer carries the rod's axial inertia or the axial part of its
    /// weight (a few kg against the payload's 544; [`crate::statics::LegMass::pin_force`] and
    /// `pin_mass` model both formulations). The default: it steps the scene 1.5× faster, and
    /// the table 5.1 metrics move by less than the chain's own 1 ms discretization error
    /// (`cargo run -p mrsim-cosim --example step_size_study`; README, Performance).
    #[default]
    Strut,
}

impl LegChain {
    /// Whether the rod is a body of its own, riding with the pin along the stroke.
    pub fn rod_rides_the_stroke(self) -> bool {
        !matches!(self, LegChain::Strut)
    }
}

/// How the scene integrates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SceneOptions {
    /// The stroke joint's formulation.
    pub leg_chain: LegChain,
    /// Rapier steps per communication step. The springs' forces are re-evaluated at each one,
    /// the damper forces are held (they come from outside); semi-implicit Euler with fresh
    /// forces is symplectic, so with one substep — every force fresh — it adds no numerical
    /// damping. Held damper stiffness over several substeps slowly feeds energy in.
    pub substeps: usize,
    /// Projected Gauss–Seidel sweeps per Rapier step for the impulse joints that close the legs.
    pub joint_iterations: usize,
}

impl Default for SceneOptions {
    fn default() -> Self {
        Self { leg_chain: LegChain::Strut, substeps: 1, joint_iterations: 2 }
    }
}

/// One damper leg's bodies and geometry.
#[derive(Debug, Clone)]
pub(crate) struct LegBodies {
    pub(crate) name: String,
    /// The cylinder, or the whole strut of [`LegChain::Strut`].
    pub(crate) cylinder: RigidBodyHandle,
    /// The rod, riding with the pin along the stroke; none in a strut.
    pub(crate) rod: Option<RigidBodyHandle>,
    /// Floor pivot D in the floor frame [m].
    pub(crate) pivot: Vector3<f64>,
    /// Pin d on the cabinet, in the cabinet frame [m].
    pub(crate) pin: Vector3<f64>,
    /// Length at mid-stroke (equilibrium) [m].
    pub(crate) length_eq: f64,
    /// q* [m].
    pub(crate) q_star: f64,
    pub(crate) mass: LegMass,
}

/// The Rapier scene of one suspension.
pub struct Scene {
    pub(crate) world: PhysicsWorld,
    pub(crate) options: SceneOptions,
    pub(crate) floor: RigidBodyHandle,
    pub(crate) cabinet: RigidBodyHandle,
    pub(crate) legs: Vec<LegBodies>,
    pub(crate) springs: Vec<Spring>,
    pub(crate) cg: Vector3<f64>,
    pub(crate) mass_kg: f64,
    pub(crate) inertia: Matrix3<f64>,
    pub(crate) rest_forces: Vec<f64>,
    pub(crate) damper_stiffness: Vec<f64>,
    pub(crate) damper_damping: Vec<f64>,
    pub(crate) accelerometers: Vec<(String, Vector3<f64>)>,
    pub(crate) preload_correction_m: f64,
    pub(crate) time: f64,
    pub(crate) floor_offset: Vector3<f64>,
    pub(crate) cabinet_accel: (Vector3<f64>, Vector3<f64>),
    pub(crate) stroke_accel: Vec<f64>,
    pub(crate) equilibrium_energy: (f64, f64),
    pub(crate) external: (Vector3<f64>, Vector3<f64>),
    pub(crate) readings: Vec<LegReading>,
    pub(crate) work: StepWorkspace,
}

/// Buffers a step reuses, so that stepping allocates nothing once they have grown.
#[derive(Debug, Default)]
pub(crate) struct StepWorkspace {
    /// Each leg's stroke velocity at the start of the step.
    qd0: Vec<f64>,
    /// Each spring's force on the cabinet and its seat, world [N, m].
    spring: Vec<(Vector3<f64>, Vector3<f64>)>,
    /// Each leg's floor pivot and cabinet pin, world [m].
    ends: Vec<(Vector3<f64>, Vector3<f64>)>,
}

pub(crate) fn to_glam(v: &Vector3<f64>) -> Vector {
    Vector::new(v.x, v.y, v.z)
}

pub(crate) fn from_glam(v: Vector) -> Vector3<f64> {
    Vector3::new(v.x, v.y, v.z)
}

pub(crate) fn iso_from_pose(p: &Pose) -> Isometry3<f64> {
    let q = p.rotation;
    Isometry3::from_parts(
        Translation3::from(from_glam(p.translation)),
        UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(q.w, q.x, q.y, q.z)),
    )
}

fn pose_from_iso(i: &Isometry3<f64>) -> Pose {
    let q = i.rotation.quaternion();
    Pose::from_parts(to_glam(&i.translation.vector), Rotation::from_xyzw(q.i, q.j, q.k, q.w))
}

/// The cabinet and every leg link.
pub(crate) fn dynamic_handles(
    cabinet: RigidBodyHandle,
    legs: &[LegBodies],
) -> impl Iterator<Item = RigidBodyHandle> + '_ {
    std::iter::once(cabinet)
        .chain(legs.iter().flat_map(|l| std::iter::once(l.cylinder).chain(l.rod)))
}

fn positive(element: &str, mass_kg: f64) -> Result<(), SceneError> {
    if mass_kg.is_finite() && mass_kg > 0.0 {
        Ok(())
    } else {
        Err(SceneError::Mass { element: element.into(), mass_kg })
    }
}

/// A damper leg checked for construction: its URDF entry, floor pivot D and cabinet pin d [m],
/// length at mid-stroke [m] and mass distribution.
type CheckedLeg<'a> = (&'a DamperLink, Vector3<f64>, Vector3<f64>, f64, LegMass);

/// Checks the scene's inputs and returns the cabinet's inertia tensor.
fn validated_inertia(
    sus: &Suspension,
    rest_forces: &[f64],
    options: SceneOptions,
) -> Result<Matrix3<f64>, SceneError> {
    positive("cabinet", sus.payload.mass_kg)?;
    if rest_forces.len() != sus.dampers.len() {
        return Err(SceneError::Invalid {
            element: "dampers".into(),
            message: format!("{} rest forces for {} dampers", rest_forces.len(), sus.dampers.len()),
        });
    }
    if options.substeps == 0 || options.joint_iterations == 0 {
        return Err(SceneError::Invalid {
            element: "scene options".into(),
            message: "substeps and joint iterations must be at least 1".into(),
        });
    }
    let inertia = Matrix3::from(sus.payload.inertia_kg_m2).transpose();
    if inertia.symmetric_eigenvalues().iter().any(|&e| e.is_nan() || e <= 0.0) {
        return Err(SceneError::Invalid {
            element: "cabinet".into(),
            message: "inertia tensor must be positive definite".into(),
        });
    }
    Ok(inertia)
}

/// Every damper leg's geometry and masses, checked for a nonzero length and positive masses.
fn checked_legs(sus: &Suspension, chain: LegChain) -> Result<Vec<CheckedLeg<'_>>, SceneError> {
    let mut legs_geo = Vec::new();
    for d in &sus.dampers {
        let pivot = d.floor_point.coords;
        let pin = d.body_point.coords;
        let len = (pin - pivot).norm();
        if len.is_nan() || len <= 1e-6 {
            return Err(SceneError::ZeroLengthLeg { leg: d.name.clone() });
        }
        positive(&format!("damper leg `{}` cylinder", d.name), d.cylinder.mass_kg)?;
        positive(&format!("damper leg `{}` rod", d.name), d.rod.mass_kg)?;
        legs_geo.push((d, pivot, pin, len, LegMass::of(d, chain)));
    }
    Ok(legs_geo)
}

/// Inserts the kinematic floor, then the cabinet with the URDF's mass, CG and inertia; returns
/// their handles (floor, cabinet).
fn insert_floor_and_cabinet(
    world: &mut PhysicsWorld,
    sus: &Suspension,
    cg: &Vector3<f64>,
    inertia: &Matrix3<f64>,
) -> (RigidBodyHandle, RigidBodyHandle) {
    let floor =
        world.insert_body(RigidBodyBuilder::kinematic_position_based().can_sleep(false).build());
    let cabinet = world.insert_body(
        RigidBodyBuilder::dynamic()
            .can_sleep(false)
            .additional_mass_properties(MassProperties::with_inertia_matrix(
                to_glam(cg),
                sus.payload.mass_kg,
                Matrix::from_cols_array(&[
                    inertia[(0, 0)],
                    inertia[(1, 0)],
                    inertia[(2, 0)],
                    inertia[(0, 1)],
                    inertia[(1, 1)],
                    inertia[(2, 1)],
                    inertia[(0, 2)],
                    inertia[(1, 2)],
                    inertia[(2, 2)],
                ]),
            ))
            .build(),
    );
    (floor, cabinet)
}

/// A leg link as a dynamic body at `at`, oriented by `rot`, with the URDF link's mass properties.
fn leg_link(at: Vector3<f64>, rot: UnitQuaternion<f64>, l: &LegLink) -> RigidBody {
    RigidBodyBuilder::dynamic()
        .can_sleep(false)
        .pose(pose_from_iso(&Isometry3::from_parts(at.into(), rot)))
        .additional_mass_properties(MassProperties::new(
            Vector::new(0.0, 0.0, l.com_m),
            l.mass_kg,
            Vector::new(l.inertia_kg_m2[0], l.inertia_kg_m2[0], l.inertia_kg_m2[1].max(1e-9)),
        ))
        .build()
}

/// Joins leg `d`'s cylinder and rod by the prismatic stroke joint, formulated as `leg_chain` says.
fn insert_stroke_joint(
    world: &mut PhysicsWorld,
    cylinder: RigidBodyHandle,
    rod: RigidBodyHandle,
    len: f64,
    leg_chain: LegChain,
    d: &DamperLink,
) -> Result<(), SceneError> {
    let stroke = PrismaticJointBuilder::new(Vector::Z)
        .local_anchor1(Vector::new(0.0, 0.0, len))
        .local_anchor2(Vector::ZERO)
        .build();
    match leg_chain {
        LegChain::ImpulseJoints => {
            world.insert_impulse_joint(cylinder, rod, stroke);
        }
        LegChain::Strut => {
            return Err(SceneError::Invalid {
                element: format!("damper leg `{}`", d.name),
                message: "a strut has no stroke joint".into(),
            });
        }
        LegChain::Multibody => {
            let handle = world.insert_multibody_joint(cylinder, rod, stroke).ok_or_else(|| {
                SceneError::Invalid {
                    element: format!("damper leg `{}`", d.name),
                    message: "its stroke joint would close a loop".into(),
                }
            })?;
            if let Some((mb, _)) = world.multibody_joints.get_mut(handle) {
                // Rapier damps free angular DOFs by default; the physics has none.
                mb.damping_mut().fill(0.0);
            }
        }
    }
    Ok(())
}

/// The universal joint at the floor pivot `pivot` of a leg oriented by `rot`.
fn universal_joint(pivot: Vector3<f64>, rot: UnitQuaternion<f64>) -> GenericJoint {
    // Universal joint at the floor: the leg swings freely but cannot spin about its
    // axis (the joint frames' X axis is the leg axis).
    let x_to_z =
        UnitQuaternion::rotation_between(&Vector3::x(), &Vector3::z()).expect("not opposite");
    let frame_floor = Isometry3::from_parts(pivot.into(), rot * x_to_z);
    GenericJointBuilder::new(JointAxesMask::LIN_AXES | JointAxesMask::ANG_X)
        .local_frame1(pose_from_iso(&frame_floor))
        .local_frame2(pose_from_iso(&Isometry3::from_parts(Translation3::identity(), x_to_z)))
        .contacts_enabled(false)
        .build()
}

/// Leg `d`'s cylinder and rod as one strut body at the pivot, oriented by `rot`: both masses,
/// the combined centre of mass and the transverse inertia about it (parallel axes).
fn strut_link(
    pivot: Vector3<f64>,
    rot: UnitQuaternion<f64>,
    d: &DamperLink,
    len: f64,
) -> RigidBody {
    let (c, r) = (&d.cylinder, &d.rod);
    let mass = c.mass_kg + r.mass_kg;
    let (zc, zr) = (c.com_m, len + r.com_m);
    let com = (c.mass_kg * zc + r.mass_kg * zr) / mass;
    let transverse = c.inertia_kg_m2[0]
        + c.mass_kg * (zc - com).powi(2)
        + r.inertia_kg_m2[0]
        + r.mass_kg * (zr - com).powi(2);
    let axial = (c.inertia_kg_m2[1] + r.inertia_kg_m2[1]).max(1e-9);
    leg_link(pivot, rot, &LegLink { mass_kg: mass, com_m: com, inertia_kg_m2: [transverse, axial] })
}

/// The joint at the cabinet pin of a strut of length `len` oriented by `rot`: the pin slides
/// along the strut (the stroke) and turns freely; only the two directions across it are held.
fn slider_joint(pin: Vector3<f64>, rot: UnitQuaternion<f64>, len: f64) -> GenericJoint {
    let x_to_z =
        UnitQuaternion::rotation_between(&Vector3::x(), &Vector3::z()).expect("not opposite");
    let on_strut = Isometry3::from_parts(Translation3::new(0.0, 0.0, len), x_to_z);
    let on_cabinet = Isometry3::from_parts(pin.into(), rot * x_to_z);
    GenericJointBuilder::new(JointAxesMask::LIN_Y | JointAxesMask::LIN_Z)
        .local_frame1(pose_from_iso(&on_strut))
        .local_frame2(pose_from_iso(&on_cabinet))
        .contacts_enabled(false)
        .build()
}

/// Inserts one damper leg: its cylinder and rod (or its strut), the universal joint to the
/// floor and the joint at the cabinet pin.
fn insert_leg(
    world: &mut PhysicsWorld,
    floor: RigidBodyHandle,
    cabinet: RigidBodyHandle,
    geo: CheckedLeg<'_>,
    leg_chain: LegChain,
) -> Result<LegBodies, SceneError> {
    let (d, pivot, pin, len, mass) = geo;
    let u = (pin - pivot) / len;
    let rot = UnitQuaternion::rotation_between(&Vector3::z(), &u).unwrap_or_else(|| {
        UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI)
    });
    // The joints in the chain's original order (stroke, universal, then the pin), which the
    // solver's sweeps follow.
    let (cylinder, rod) = if leg_chain.rod_rides_the_stroke() {
        let cylinder = world.insert_body(leg_link(pivot, rot, &d.cylinder));
        let rod = world.insert_body(leg_link(pin, rot, &d.rod));
        insert_stroke_joint(world, cylinder, rod, len, leg_chain, d)?;
        (cylinder, Some(rod))
    } else {
        (world.insert_body(strut_link(pivot, rot, d, len)), None)
    };
    world.insert_impulse_joint(floor, cylinder, universal_joint(pivot, rot));
    match rod {
        Some(rod) => {
            let ball = SphericalJointBuilder::new()
                .local_anchor1(Vector::ZERO)
                .local_anchor2(to_glam(&pin))
                .contacts_enabled(false)
                .build();
            world.insert_impulse_joint(rod, cabinet, ball);
        }
        None => {
            world.insert_impulse_joint(cylinder, cabinet, slider_joint(pin, rot, len));
        }
    }
    Ok(LegBodies {
        name: d.name.clone(),
        cylinder,
        rod,
        pivot,
        pin,
        length_eq: len,
        q_star: d.q_star_m,
        mass,
    })
}

/// Sets the solver: one outer iteration of `joint_iterations` warm-started PGS sweeps, no CCD.
fn configure_solver(world: &mut PhysicsWorld, joint_iterations: usize) {
    world.integration_parameters.num_solver_iterations = 1;
    world.integration_parameters.num_internal_pgs_iterations = joint_iterations;
    world.integration_parameters.warmstart_joints = true;
    world.integration_parameters.max_ccd_substeps = 0;
}

/// Folds the additional mass properties of the cabinet and leg links into their bodies.
fn fold_mass_properties(world: &mut PhysicsWorld, cabinet: RigidBodyHandle, legs: &[LegBodies]) {
    // Fold the additional mass properties in before anything reads them.
    for h in dynamic_handles(cabinet, legs).collect::<Vec<_>>() {
        let colliders = &world.colliders;
        if let Some(rb) = world.bodies.get_mut(h) {
            rb.recompute_mass_properties_from_colliders(colliders);
        }
    }
}

impl Scene {
    /// The scene of `sus` at its static equilibrium, where damper `i` exerts `rest_forces[i]`
    /// (its zero-field force at q*, [`models::damper::LumpedDamper::rest_force`]). The damper
    /// parameters of `sus` (resolved by [`models::suspension::SuspensionSpec::resolve`]) serve
    /// the linearization.
    ///
    /// The URDF's spring free ends come from (5.8)–(5.10) for the payload alone; the leg links'
    /// own weight shifts that balance slightly, so the free ends are moved by the smallest
    /// amount that makes the drawn pose (dampers at mid-stroke) the exact equilibrium — what
    /// choosing the mounting height l_b of (5.10) does for the real legs.
    pub fn new(
        sus: &Suspension,
        rest_forces: &[f64],
        options: SceneOptions,
    ) -> Result<Self, SceneError> {
        let inertia = validated_inertia(sus, rest_forces, options)?;
        let cg = sus.cg();
        let legs_geo = checked_legs(sus, options.leg_chain)?;
        let (springs, preload_correction_m) =
            crate::statics::balanced_springs(sus, rest_forces, options.leg_chain)?;

        let mut world = PhysicsWorld::new();
        world.gravity = Vector::new(0.0, 0.0, -G);
        let (floor, cabinet) = insert_floor_and_cabinet(&mut world, sus, &cg, &inertia);
        let mut legs = Vec::new();
        for geo in legs_geo {
            legs.push(insert_leg(&mut world, floor, cabinet, geo, options.leg_chain)?);
        }
        configure_solver(&mut world, options.joint_iterations);
        fold_mass_properties(&mut world, cabinet, &legs);
        let n_legs = legs.len();
        let mut scene = Self {
            world,
            options,
            floor,
            cabinet,
            legs,
            springs,
            cg,
            mass_kg: sus.payload.mass_kg,
            inertia,
            rest_forces: rest_forces.to_vec(),
            damper_stiffness: sus.dampers.iter().map(|d| d.k_d0).collect(),
            damper_damping: sus.dampers.iter().map(|d| d.c_po0).collect(),
            accelerometers: sus.accelerometers.iter().map(|(n, p)| (n.clone(), p.coords)).collect(),
            preload_correction_m,
            time: 0.0,
            floor_offset: Vector3::zeros(),
            cabinet_accel: (Vector3::zeros(), Vector3::zeros()),
            stroke_accel: vec![0.0; n_legs],
            equilibrium_energy: (0.0, 0.0),
            external: (Vector3::zeros(), Vector3::zeros()),
            readings: Vec::new(),
            work: StepWorkspace::default(),
        };
        scene.equilibrium_energy = scene.raw_energies();
        scene.refresh_readings();
        Ok(scene)
    }

    /// The options the scene was built with.
    pub fn options(&self) -> SceneOptions {
        self.options
    }

    /// Time [s].
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Largest move of a spring free end that the exact static balance needed [m].
    pub fn preload_correction_m(&self) -> f64 {
        self.preload_correction_m
    }

    /// Number of damper legs.
    pub fn leg_count(&self) -> usize {
        self.legs.len()
    }

    pub(crate) fn body(&self, h: RigidBodyHandle) -> &RigidBody {
        &self.world.bodies[h]
    }

    /// Pose of the floor frame.
    pub fn floor_pose(&self) -> Isometry3<f64> {
        iso_from_pose(self.body(self.floor).position())
    }

    /// Pose of the cabinet frame (the identity at equilibrium).
    pub fn cabinet_pose(&self) -> Isometry3<f64> {
        iso_from_pose(self.body(self.cabinet).position())
    }

    /// Poses of every body, by name: `floor`, `cabinet`, then each leg's `<leg>_cylinder` and
    /// `<leg>_rod`.
    pub fn body_poses(&self) -> Vec<(String, Isometry3<f64>)> {
        let mut v = vec![
            ("floor".to_string(), self.floor_pose()),
            ("cabinet".to_string(), self.cabinet_pose()),
        ];
        let cabinet = self.cabinet_pose();
        for l in &self.legs {
            let cylinder = iso_from_pose(self.body(l.cylinder).position());
            // A strut's rod is drawn where a rod would be: at the pin, along the strut.
            let rod = match l.rod {
                Some(rod) => iso_from_pose(self.body(rod).position()),
                None => Isometry3::from_parts(
                    cabinet.transform_point(&l.pin.into()).coords.into(),
                    cylinder.rotation,
                ),
            };
            v.push((format!("{}_cylinder", l.name), cylinder));
            v.push((format!("{}_rod", l.name), rod));
        }
        v
    }

    /// Leg `i`'s floor pivot and cabinet pin in world coordinates [m].
    pub fn leg_ends(&self, i: usize) -> (Vector3<f64>, Vector3<f64>) {
        self.leg_ends_at(i, &self.cabinet_pose())
    }

    /// [`Scene::leg_ends`] with the cabinet at `cabinet` (the pose the caller already holds).
    fn leg_ends_at(&self, i: usize, cabinet: &Isometry3<f64>) -> (Vector3<f64>, Vector3<f64>) {
        let l = &self.legs[i];
        (from_glam(self.body(l.cylinder).position().translation), self.pin_position(l, cabinet))
    }

    /// Leg `l`'s cabinet pin in world coordinates [m] with the cabinet at `cabinet`: its rod's
    /// origin, or the cabinet's point.
    pub(crate) fn pin_position(&self, l: &LegBodies, cabinet: &Isometry3<f64>) -> Vector3<f64> {
        match l.rod {
            Some(rod) => from_glam(self.body(rod).position().translation),
            None => cabinet.transform_point(&l.pin.into()).coords,
        }
    }

    /// The body the damper pushes at leg `l`'s pin: its rod, or the cabinet.
    pub(crate) fn pin_body(&self, l: &LegBodies) -> RigidBodyHandle {
        l.rod.unwrap_or(self.cabinet)
    }

    /// Spring `j`'s free end (on the floor) and seat (on the cabinet) in world coordinates [m].
    pub fn spring_ends(&self, j: usize) -> (Vector3<f64>, Vector3<f64>) {
        let s = &self.springs[j];
        (
            self.floor_pose().transform_point(&s.free_end.into()).coords,
            self.cabinet_pose().transform_point(&s.seat.into()).coords,
        )
    }

    /// Number of coil springs.
    pub fn spring_count(&self) -> usize {
        self.springs.len()
    }

    /// Each spring's axial compression from its free length [m].
    pub fn spring_compressions(&self) -> Vec<f64> {
        let (f, c) = (self.floor_pose(), self.cabinet_pose());
        self.springs.iter().map(|s| s.compression(&f, &c)).collect()
    }

    /// Each spring's force on the cabinet [N] (world axes).
    pub fn spring_forces(&self) -> Vec<Vector3<f64>> {
        let (f, c) = (self.floor_pose(), self.cabinet_pose());
        self.springs.iter().map(|s| s.force(&f, &c)).collect()
    }

    /// Starts at equilibrium relative to the floor where `floor` begins: every body shifted by
    /// w̄(0) and moving with ẇ̄(0) (a record need not start at rest or at zero). Call before the
    /// first step.
    pub fn start_on(&mut self, floor: &dyn FloorMotion) {
        let (w, wd, _) = floor.at(self.time);
        let (w, wd) = (Vector3::from(w), Vector3::from(wd));
        if let Some(b) = self.world.bodies.get_mut(self.floor) {
            b.set_position(Pose::from_translation(to_glam(&w)), true);
        }
        let bodies = &mut self.world.bodies;
        for h in dynamic_handles(self.cabinet, &self.legs) {
            if let Some(b) = bodies.get_mut(h) {
                let p = *b.position();
                b.set_position(Pose::from_parts(p.translation + to_glam(&w), p.rotation), true);
                b.set_linvel(to_glam(&wd), true);
                b.set_angvel(Vector::ZERO, true);
            }
        }
        self.floor_offset = w;
        self.equilibrium_energy = self.raw_energies();
        self.refresh_readings();
    }

    /// Sets an external force [N] and torque [N m] at the CG (world axes), applied on top of
    /// the springs and dampers at every following step until changed — a shaker or a hammer
    /// blow for free-response and static-load experiments.
    pub fn set_external_wrench(&mut self, force: [f64; 3], torque: [f64; 3]) {
        self.external = (Vector3::from(force), Vector3::from(torque));
    }

    /// Advances the scene by `h` [s] with damper `i` pushing its two ends apart with `forces[i]`
    /// [N] (positive pushes the cabinet away from the floor), held over the step, the floor
    /// following `floor`. Returns an error if the state stops being finite.
    pub fn step(
        &mut self,
        forces: &[f64],
        floor: &dyn FloorMotion,
        h: f64,
    ) -> Result<(), SceneError> {
        if forces.len() != self.legs.len() {
            return Err(SceneError::Invalid {
                element: "damper forces".into(),
                message: format!("{} forces for {} damper legs", forces.len(), self.legs.len()),
            });
        }
        let n = self.options.substeps;
        let dt = h / n as f64;
        self.world.integration_parameters.dt = dt;
        let v0 = self.velocity();
        // The workspace's buffers are reused from step to step: no allocation per step.
        let mut work = std::mem::take(&mut self.work);
        work.qd0.clear();
        work.qd0.extend((0..self.legs.len()).map(|i| self.leg_reading(i).stroke_velocity_mps));
        for s in 0..n {
            let t1 = self.time + (s + 1) as f64 * dt;
            let (w, _, _) = floor.at(t1);
            if let Some(b) = self.world.bodies.get_mut(self.floor) {
                b.set_next_kinematic_translation(Vector::new(w[0], w[1], w[2]));
            }
            self.apply_forces(forces, &mut work);
            self.world.step();
            self.floor_offset = Vector3::from(w);
        }
        self.time += h;
        let v1 = self.velocity();
        let acc: [f64; 6] = std::array::from_fn(|k| (v1[k] - v0[k]) / h);
        self.cabinet_accel =
            (Vector3::new(acc[0], acc[1], acc[2]), Vector3::new(acc[3], acc[4], acc[5]));
        // Read every leg once: the stroke acceleration is the change of its rate over the step.
        self.refresh_readings();
        for (i, qd) in work.qd0.iter().enumerate() {
            let a = (self.readings[i].stroke_velocity_mps - qd) / h;
            self.stroke_accel[i] = a;
            self.readings[i].stroke_acceleration_mps2 = a;
        }
        self.work = work;
        if !acc.iter().chain(&v1).all(|x| x.is_finite()) {
            return Err(SceneError::Diverged {
                time_s: self.time,
                what: "cabinet velocity".into(),
            });
        }
        Ok(())
    }

    /// The limit checks' readings after the last step (5.5.3, 5.2.1.1): strokes from mid-stroke,
    /// spring compressions, the CG's horizontal offset from the floor; into `out`'s buffers.
    pub fn limit_sample(&self, out: &mut LimitSample) {
        out.stroke_from_mid_m.clear();
        out.stroke_from_mid_m.extend(
            (0..self.legs.len()).map(|i| self.leg_reading(i).stroke_m - self.legs[i].q_star),
        );
        let (f, c) = (self.floor_pose(), self.cabinet_pose());
        out.spring_compression_m.clear();
        out.spring_compression_m.extend(self.springs.iter().map(|s| s.compression(&f, &c)));
        let cg_rel = self.cg_position() - self.cg - self.floor_offset;
        out.cg_offset_m = [cg_rel.x, cg_rel.y];
    }

    /// Sets the spring, damper and external forces of one substep, through `work`'s buffers.
    fn apply_forces(&mut self, damper: &[f64], work: &mut StepWorkspace) {
        let floor = self.floor_pose();
        let cabinet = self.cabinet_pose();
        work.spring.clear();
        work.spring.extend(
            self.springs.iter().map(|s| {
                (s.force(&floor, &cabinet), cabinet.transform_point(&s.seat.into()).coords)
            }),
        );
        work.ends.clear();
        work.ends.extend((0..self.legs.len()).map(|i| self.leg_ends_at(i, &cabinet)));
        let (spring, ends) = (&work.spring, &work.ends);
        // Every dynamic body carries user forces only from this step (Rapier keeps them).
        let bodies = &mut self.world.bodies;
        for h in dynamic_handles(self.cabinet, &self.legs) {
            if let Some(b) = bodies.get_mut(h) {
                b.reset_forces(false);
                b.reset_torques(false);
            }
        }
        let cg = self.cg_position();
        if let Some(b) = self.world.bodies.get_mut(self.cabinet) {
            for (f, at) in spring {
                b.add_force_at_point(to_glam(f), to_glam(at), false);
            }
            b.add_force_at_point(to_glam(&self.external.0), to_glam(&cg), false);
            b.add_torque(to_glam(&self.external.1), false);
        }
        for (i, l) in self.legs.iter().enumerate() {
            let (d, p) = ends[i];
            let u = (p - d).normalize();
            let f = damper[i];
            // The damper acts along its own axis between the rod (or, on a strut, the cabinet)
            // at the pin and the cylinder at the pivot: equal and opposite, so it does no net
            // work on the leg pair's rigid motion.
            if let Some(b) = self.world.bodies.get_mut(self.pin_body(l)) {
                b.add_force_at_point(to_glam(&(u * f)), to_glam(&p), false);
            }
            if let Some(b) = self.world.bodies.get_mut(l.cylinder) {
                b.add_force_at_point(to_glam(&(-u * f)), to_glam(&d), false);
            }
        }
    }
}
