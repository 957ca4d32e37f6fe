//! The scene's evolving state, copied or written out and laid back: what an FMU state of the
//! SuspensionPlant holds, so that restoring it costs the same after one step as after fifty
//! thousand (no replay).
//!
//! What evolves in a scene is the bodies' poses and velocities, the impulse joints' accumulated
//! impulses (the solver warm-starts from them), the time and the few quantities the last step
//! left (the accelerations differenced over it, the floor's offset, the external wrench). The
//! rest — the bodies' mass properties, the joints' frames, the springs — is fixed by the
//! suspension the scene was built from, so a state written out is laid onto a scene built from
//! the same suspension.

use crate::SceneError;
use crate::world::{Scene, StepWorkspace, dynamic_handles};
use nalgebra::Vector3;
use rapier3d_f64::prelude::*;

/// Numbers per pose: translation (3), rotation quaternion x, y, z, w (4).
const PER_POSE: usize = 7;
/// Numbers per dynamic body: its pose, linear and angular velocity (3 + 3). The kinematic
/// floor has its pose only: Rapier derives its velocity at each step from the next pose.
const PER_BODY: usize = PER_POSE + 6;
/// Numbers per impulse joint: its six accumulated impulses.
const PER_JOINT: usize = 6;

impl Clone for Scene {
    /// A copy that steps on exactly as the original would. Rapier's pipelines hold workspace
    /// only (their docs, `physics_pipeline/mod.rs`: "this contains only workspace data") and the
    /// CCD solver likewise, so the copy gets fresh ones; everything that evolves is cloned.
    fn clone(&self) -> Self {
        let w = &self.world;
        let world = PhysicsWorld {
            gravity: w.gravity,
            integration_parameters: w.integration_parameters,
            physics_pipeline: PhysicsPipeline::new(),
            collision_pipeline: CollisionPipeline::new(),
            islands: w.islands.clone(),
            broad_phase: w.broad_phase.clone(),
            narrow_phase: w.narrow_phase.clone(),
            bodies: w.bodies.clone(),
            colliders: w.colliders.clone(),
            impulse_joints: w.impulse_joints.clone(),
            multibody_joints: w.multibody_joints.clone(),
            soft_bodies: w.soft_bodies.clone(),
            ccd_solver: CCDSolver::new(),
        };
        Self {
            world,
            options: self.options,
            floor: self.floor,
            cabinet: self.cabinet,
            legs: self.legs.clone(),
            springs: self.springs.clone(),
            cg: self.cg,
            mass_kg: self.mass_kg,
            inertia: self.inertia,
            rest_forces: self.rest_forces.clone(),
            damper_stiffness: self.damper_stiffness.clone(),
            damper_damping: self.damper_damping.clone(),
            accelerometers: self.accelerometers.clone(),
            preload_correction_m: self.preload_correction_m,
            time: self.time,
            floor_offset: self.floor_offset,
            cabinet_accel: self.cabinet_accel,
            stroke_accel: self.stroke_accel.clone(),
            equilibrium_energy: self.equilibrium_energy,
            external: self.external,
            readings: self.readings.clone(),
            work: StepWorkspace::default(),
        }
    }
}

impl Scene {
    /// Every dynamic body in a fixed order: the cabinet, each leg's links.
    fn state_bodies(&self) -> impl Iterator<Item = RigidBodyHandle> + '_ {
        dynamic_handles(self.cabinet, &self.legs)
    }

    /// How many numbers [`Scene::state`] gives for this scene.
    pub fn state_len(&self) -> usize {
        self.scalar_state_len()
            + PER_POSE
            + PER_BODY * self.state_bodies().count()
            + PER_JOINT * self.world.impulse_joints.len()
    }

    /// The time, the floor offset, the last step's cabinet and stroke accelerations, the
    /// external wrench and the equilibrium energies, in that order.
    fn scalar_state_len(&self) -> usize {
        1 + 3 + 6 + self.legs.len() + 6 + 2
    }

    /// The evolving state as numbers ([`Scene::set_state`] lays them back). A reduced-coordinate
    /// multibody chain keeps its state in joint coordinates that Rapier does not let us set, so
    /// its scenes refuse.
    pub fn state(&self) -> Result<Vec<f64>, SceneError> {
        self.state_supported()?;
        let mut out = Vec::with_capacity(self.state_len());
        out.push(self.time);
        out.extend(self.floor_offset.iter());
        out.extend(self.cabinet_accel.0.iter().chain(self.cabinet_accel.1.iter()));
        out.extend(&self.stroke_accel);
        out.extend(self.external.0.iter().chain(self.external.1.iter()));
        out.extend([self.equilibrium_energy.0, self.equilibrium_energy.1]);
        let pose = |b: &RigidBody| {
            let (p, q) = (b.position().translation, b.position().rotation);
            [p.x, p.y, p.z, q.x, q.y, q.z, q.w]
        };
        out.extend(pose(self.body(self.floor)));
        for h in self.state_bodies() {
            let b = self.body(h);
            let (v, w) = (b.linvel(), b.angvel());
            out.extend(pose(b).into_iter().chain([v.x, v.y, v.z, w.x, w.y, w.z]));
        }
        for (_, joint) in self.world.impulse_joints.iter() {
            out.extend(joint.impulses);
        }
        Ok(out)
    }

    /// Lays a state from [`Scene::state`] of a scene built from the same suspension onto this
    /// one. The numbers are checked first (their count, finite, unit quaternions), so a forged
    /// state is refused before it touches a body.
    pub fn set_state(&mut self, state: &[f64]) -> Result<(), SceneError> {
        self.state_supported()?;
        let bad = |message: String| SceneError::Invalid { element: "scene state".into(), message };
        if state.len() != self.state_len() {
            return Err(bad(format!(
                "{} numbers for a scene whose state has {}",
                state.len(),
                self.state_len()
            )));
        }
        if let Some(k) = state.iter().position(|v| !v.is_finite()) {
            return Err(bad(format!("number {k} is {}, not finite", state[k])));
        }
        let (scalars, rest) = state.split_at(self.scalar_state_len());
        let (floor, rest) = rest.split_at(PER_POSE);
        let (bodies, joints) = rest.split_at(PER_BODY * self.state_bodies().count());
        for b in std::iter::once(floor).chain(bodies.chunks_exact(PER_BODY)) {
            let norm = (b[3] * b[3] + b[4] * b[4] + b[5] * b[5] + b[6] * b[6]).sqrt();
            if (norm - 1.0).abs() > 1e-9 {
                return Err(bad(format!("a body's rotation has norm {norm}, not 1")));
            }
        }
        self.set_scalars(scalars);
        if let Some(b) = self.world.bodies.get_mut(self.floor) {
            b.set_position(pose_of(floor), false);
        }
        self.set_bodies(bodies);
        let handles: Vec<ImpulseJointHandle> =
            self.world.impulse_joints.iter().map(|(h, _)| h).collect();
        for (h, impulses) in handles.into_iter().zip(joints.chunks_exact(PER_JOINT)) {
            if let Some(joint) = self.world.impulse_joints.get_mut(h, false) {
                joint.impulses.copy_from_slice(impulses);
            }
        }
        self.refresh_readings();
        Ok(())
    }

    fn state_supported(&self) -> Result<(), SceneError> {
        if self.world.multibody_joints.iter().next().is_some() {
            return Err(SceneError::Invalid {
                element: "scene state".into(),
                message: "a multibody leg chain keeps its state in joint coordinates, which \
                          cannot be laid back; use the strut or impulse-joint chain"
                    .into(),
            });
        }
        Ok(())
    }

    fn set_scalars(&mut self, s: &[f64]) {
        let v3 = |k: usize| Vector3::new(s[k], s[k + 1], s[k + 2]);
        let n = self.legs.len();
        self.time = s[0];
        self.floor_offset = v3(1);
        self.cabinet_accel = (v3(4), v3(7));
        self.stroke_accel.copy_from_slice(&s[10..10 + n]);
        self.external = (v3(10 + n), v3(13 + n));
        self.equilibrium_energy = (s[16 + n], s[17 + n]);
    }

    fn set_bodies(&mut self, numbers: &[f64]) {
        // The handles borrow the legs, the bodies the world: disjoint fields, no copy needed.
        for (h, b) in dynamic_handles(self.cabinet, &self.legs).zip(numbers.chunks_exact(PER_BODY))
        {
            let Some(body) = self.world.bodies.get_mut(h) else { continue };
            body.set_position(pose_of(b), false);
            body.set_linvel(Vector::new(b[7], b[8], b[9]), false);
            body.set_angvel(Vector::new(b[10], b[11], b[12]), false);
        }
    }
}

/// The pose of a state's seven numbers.
fn pose_of(b: &[f64]) -> Pose {
    Pose::from_parts(Vector::new(b[0], b[1], b[2]), Rotation::from_xyzw(b[3], b[4], b[5], b[6]))
}
