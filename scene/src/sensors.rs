//! What the scene's sensors read (4.58, 4.89): the cabinet's motion at any of its points and
//! each leg's stroke and upper-attachment motion.

use crate::world::{Scene, from_glam, to_glam};
use models::leg::LegInputs;
use nalgebra::{Isometry3, Vector3};

/// What one leg's sensors read (4.58): stroke, stroke rate and acceleration, and the upper
/// attachment's absolute motion in the cabinet's body frame.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LegReading {
    /// Stroke q [m] from full extension (q* at rest).
    pub stroke_m: f64,
    /// q̇ [m/s].
    pub stroke_velocity_mps: f64,
    /// q̈ [m/s²] (over the last step).
    pub stroke_acceleration_mps2: f64,
    /// Upper attachment velocity in body axes [m/s].
    pub upper_velocity_body_mps: [f64; 3],
    /// Upper attachment acceleration in body axes [m/s²].
    pub upper_acceleration_body_mps2: [f64; 3],
    /// Upper attachment displacement from its equilibrium position, in body axes [m].
    pub upper_displacement_body_m: [f64; 3],
    /// What an accelerometer at the upper attachment reads, in body axes: the specific force
    /// ᴮ(a − g) [m/s²] (+g on the body vertical at rest).
    pub accelerometer_body_mps2: [f64; 3],
    /// Damper axis in world coordinates (unit, floor to cabinet).
    pub axis: [f64; 3],
}

impl Scene {
    /// CG position in world coordinates [m].
    pub fn cg_position(&self) -> Vector3<f64> {
        from_glam(self.body(self.cabinet).center_of_mass())
    }

    /// CG velocity and angular velocity, world axes: the generalized velocity [v; ω] of 4.89.
    pub fn velocity(&self) -> [f64; 6] {
        let b = self.body(self.cabinet);
        let (v, w) = (b.linvel(), b.angvel());
        [v.x, v.y, v.z, w.x, w.y, w.z]
    }

    /// CG acceleration and angular acceleration over the last step, world axes.
    pub fn acceleration(&self) -> [f64; 6] {
        let (a, al) = self.cabinet_accel;
        [a.x, a.y, a.z, al.x, al.y, al.z]
    }

    /// Absolute acceleration of cabinet point `p` (cabinet frame) [m/s²], world axes.
    pub fn point_acceleration(&self, p: &Vector3<f64>) -> Vector3<f64> {
        self.point_acceleration_at(&self.cabinet_pose(), p)
    }

    fn point_acceleration_at(&self, pose: &Isometry3<f64>, p: &Vector3<f64>) -> Vector3<f64> {
        let r = pose.rotation * (p - self.cg);
        let w = from_glam(self.body(self.cabinet).angvel());
        let (a, al) = self.cabinet_accel;
        a + al.cross(&r) + w.cross(&w.cross(&r))
    }

    /// Absolute velocity of cabinet point `p` (cabinet frame) [m/s], world axes.
    pub fn point_velocity(&self, p: &Vector3<f64>) -> Vector3<f64> {
        self.point_velocity_at(&self.cabinet_pose(), p)
    }

    fn point_velocity_at(&self, pose: &Isometry3<f64>, p: &Vector3<f64>) -> Vector3<f64> {
        let at = pose.transform_point(&(*p).into()).coords;
        from_glam(self.body(self.cabinet).velocity_at_point(to_glam(&at)))
    }

    /// Displacement of cabinet point `p` (cabinet frame) from its equilibrium position [m].
    pub fn point_displacement(&self, p: &Vector3<f64>) -> Vector3<f64> {
        point_displacement_at(&self.cabinet_pose(), p)
    }

    /// A named accelerometer's location in the cabinet frame (`top_corner`, `cg`, …) — the
    /// frame [`Scene::point_acceleration`] takes (unlike `Suspension::accelerometer`, which is
    /// from the CG).
    pub fn accelerometer_in_cabinet(&self, name: &str) -> Option<Vector3<f64>> {
        self.accelerometers.iter().find(|(n, _)| n == name).map(|(_, p)| *p)
    }

    /// Current floor displacement w̄ [m].
    pub fn floor_displacement(&self) -> Vector3<f64> {
        self.floor_offset
    }

    /// What leg `i`'s sensors read now.
    pub fn leg_reading(&self, i: usize) -> LegReading {
        self.readings[i]
    }

    /// Re-reads every leg's sensors from the bodies (after any change of state).
    pub(crate) fn refresh_readings(&mut self) {
        // One cabinet pose for every leg's reading, written in place.
        let pose = self.cabinet_pose();
        self.readings.resize(self.legs.len(), LegReading::default());
        for i in 0..self.legs.len() {
            self.readings[i] = self.read_leg(i, &pose);
        }
    }

    fn read_leg(&self, i: usize, pose: &Isometry3<f64>) -> LegReading {
        let l = &self.legs[i];
        let cyl = self.body(l.cylinder);
        let (d, p) = (from_glam(cyl.position().translation), self.pin_position(l, pose));
        let span = p - d;
        let u = span.normalize();
        let pin_body = self.body(self.pin_body(l));
        let rel = from_glam(pin_body.velocity_at_point(to_glam(&p)))
            - from_glam(cyl.velocity_at_point(to_glam(&d)));
        let to_body = pose.rotation.inverse();
        let accel = self.point_acceleration_at(pose, &l.pin);
        let specific_force = accel + Vector3::new(0.0, 0.0, models::units::G);
        LegReading {
            stroke_m: l.q_star + span.norm() - l.length_eq,
            stroke_velocity_mps: rel.dot(&u),
            stroke_acceleration_mps2: self.stroke_accel[i],
            upper_velocity_body_mps: (to_body * self.point_velocity_at(pose, &l.pin)).into(),
            upper_acceleration_body_mps2: (to_body * accel).into(),
            accelerometer_body_mps2: (to_body * specific_force).into(),
            upper_displacement_body_m: (to_body * point_displacement_at(pose, &l.pin)).into(),
            axis: u.into(),
        }
    }

    /// Leg `i`'s inputs as the damper unit takes them, at `temperature_c`.
    pub fn leg_inputs(&self, i: usize, temperature_c: f64) -> LegInputs {
        let r = self.leg_reading(i);
        LegInputs {
            stroke_m: r.stroke_m,
            stroke_velocity_mps: r.stroke_velocity_mps,
            stroke_acceleration_mps2: r.stroke_acceleration_mps2,
            upper_velocity_z_mps: r.upper_velocity_body_mps[2],
            upper_displacement_z_m: r.upper_displacement_body_m[2],
            force_command_n: 0.0,
            temperature_c,
            accel_body_mps2: r.accelerometer_body_mps2,
        }
    }
}

/// Displacement of cabinet point `p` (cabinet frame) from its equilibrium position at `pose`.
fn point_displacement_at(pose: &Isometry3<f64>, p: &Vector3<f64>) -> Vector3<f64> {
    pose.transform_point(&(*p).into()).coords - p
}
