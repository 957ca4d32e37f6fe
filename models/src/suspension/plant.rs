//! The small-angle rigid-body plant for co-simulation: the payload on its coil springs, moved by a
//! prescribed floor motion and by damper forces that a master computes outside (from FMUs or in
//! process) and holds over each communication step. It is the plant half of (4.41); the damper
//! half lives in the legs.

use super::Suspension;
use super::reference::FloorMotion;
use crate::leg::LegInputs;
use nalgebra::{Matrix6, RowVector6, Vector3, Vector6};

/// The plant state and its matrices.
#[derive(Debug, Clone)]
pub struct RigidPlant {
    mass: Matrix6<f64>,
    mass_inv: Matrix6<f64>,
    stiffness: Matrix6<f64>,
    lambda: Vec<RowVector6<f64>>,
    points: Vec<Vector3<f64>>,
    q_star: Vec<f64>,
    static_force: Vec<f64>,
    time: f64,
    x: Vector6<f64>,
    v: Vector6<f64>,
    a: Vector6<f64>,
}

impl RigidPlant {
    /// The plant of `sus` at rest in static equilibrium, where each damper exerts
    /// `static_force[i]` (its zero-field force at q*, which the springs' preload balances).
    /// With `geometric` the preload stiffness is included. `None` when the generalized mass
    /// matrix (4.9) is singular (a payload without mass or inertia).
    pub fn new(sus: &Suspension, static_force: Vec<f64>, geometric: bool) -> Option<Self> {
        let cg = sus.cg();
        let mut stiffness = sus.spring_stiffness();
        if geometric {
            stiffness += sus.geometric_stiffness();
        }
        let mass = sus.mass_matrix();
        Some(Self {
            mass,
            mass_inv: mass.try_inverse()?,
            stiffness,
            lambda: sus.dampers.iter().map(|d| d.lambda(&cg)).collect(),
            points: sus.dampers.iter().map(|d| d.body_point.coords - cg).collect(),
            q_star: sus.dampers.iter().map(|d| d.q_star_m).collect(),
            static_force,
            time: 0.0,
            x: Vector6::zeros(),
            v: Vector6::zeros(),
            a: Vector6::zeros(),
        })
    }

    fn lift(t: &[f64; 3]) -> Vector6<f64> {
        Vector6::new(t[0], t[1], t[2], 0.0, 0.0, 0.0)
    }

    fn accel(&self, x: &Vector6<f64>, forces: &[f64], w: &[f64; 3]) -> Vector6<f64> {
        let mut rhs = self.stiffness * (Self::lift(w) - x);
        for (i, l) in self.lambda.iter().enumerate() {
            rhs += l.transpose() * (forces[i] - self.static_force[i]);
        }
        // M̄ is constant: its inverse is formed once.
        self.mass_inv * rhs
    }

    /// The plant's data for an outside implementation (the fmpy-driven benchmark): mass and
    /// stiffness matrices, each damper's Λ row, upper point from the CG, q* and static force.
    pub fn export(&self) -> serde_json::Value {
        let rows = |m: &Matrix6<f64>| {
            (0..6).map(|r| (0..6).map(|c| m[(r, c)]).collect::<Vec<_>>()).collect::<Vec<_>>()
        };
        serde_json::json!({
            "mass": rows(&self.mass),
            "stiffness": rows(&self.stiffness),
            "lambda": self.lambda.iter().map(|l| l.iter().copied().collect::<Vec<_>>()).collect::<Vec<_>>(),
            "points": self.points.iter().map(|p| [p.x, p.y, p.z]).collect::<Vec<_>>(),
            "q_star": self.q_star,
            "static_force": self.static_force,
        })
    }

    /// Starts at equilibrium relative to the floor where `floor` begins: displaced with w̄(0)
    /// and moving with ẇ̄(0) (a record need not start at rest or at zero).
    pub fn start_on(&mut self, floor: &dyn FloorMotion) {
        let (w, wd, _) = floor.at(self.time);
        self.x = Self::lift(&w);
        self.v = Self::lift(&wd);
    }

    /// The generalized displacement from equilibrium [x, y, z, φ, θ, ψ] (4.1) [m, rad].
    pub fn displacement(&self) -> [f64; 6] {
        self.x.into()
    }

    /// Time [s].
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The evolving state: the time, the displacement, velocity and acceleration (19 numbers);
    /// everything else is fixed by the suspension the plant was built from.
    pub fn state(&self) -> Vec<f64> {
        std::iter::once(self.time)
            .chain(self.x.iter().chain(self.v.iter()).chain(self.a.iter()).copied())
            .collect()
    }

    /// Lays a state from [`RigidPlant::state`] back; `None` (and no change) unless it is 19
    /// finite numbers.
    pub fn set_state(&mut self, state: &[f64]) -> Option<()> {
        if state.len() != 19 || !state.iter().all(|v| v.is_finite()) {
            return None;
        }
        self.time = state[0];
        self.x = Vector6::from_column_slice(&state[1..7]);
        self.v = Vector6::from_column_slice(&state[7..13]);
        self.a = Vector6::from_column_slice(&state[13..19]);
        Some(())
    }

    /// The generalized velocity [m/s, rad/s].
    pub fn velocity(&self) -> [f64; 6] {
        self.v.into()
    }

    /// Damper `i`'s stroke q (4.23) with the floor displaced by `w`.
    pub fn stroke(&self, i: usize, w: &[f64; 3]) -> f64 {
        self.q_star[i] + (self.lambda[i] * (self.x - Self::lift(w)))[0]
    }

    /// What leg `i`'s sensors read now (4.58, small angles), at `temperature_c`.
    pub fn leg_inputs(&self, i: usize, floor: &dyn FloorMotion, temperature_c: f64) -> LegInputs {
        self.leg_inputs_on(i, &floor.at(self.time), temperature_c)
    }

    /// Every leg's inputs into `out`, the floor read once.
    pub fn all_leg_inputs(
        &self,
        floor: &dyn FloorMotion,
        temperature_c: f64,
        out: &mut Vec<LegInputs>,
    ) {
        let sample = floor.at(self.time);
        out.clear();
        out.extend((0..self.lambda.len()).map(|i| self.leg_inputs_on(i, &sample, temperature_c)));
    }

    /// Leg `i`'s inputs with the floor at (displacement, velocity, acceleration) `sample`.
    fn leg_inputs_on(
        &self,
        i: usize,
        sample: &([f64; 3], [f64; 3], [f64; 3]),
        temperature_c: f64,
    ) -> LegInputs {
        let (w, wd, wdd) = *sample;
        let l = &self.lambda[i];
        let (xt, xr) = (self.x.fixed_rows::<3>(0), self.x.fixed_rows::<3>(3));
        let (vt, vr) = (self.v.fixed_rows::<3>(0), self.v.fixed_rows::<3>(3));
        let p = &self.points[i];
        LegInputs {
            stroke_m: self.stroke(i, &w),
            stroke_velocity_mps: (l * (self.v - Self::lift(&wd)))[0],
            stroke_acceleration_mps2: (l * (self.a - Self::lift(&wdd)))[0],
            upper_velocity_z_mps: (vt + vr.cross(p))[2],
            upper_displacement_z_m: (xt + xr.cross(p))[2],
            force_command_n: 0.0,
            temperature_c,
            accel_body_mps2: self.accelerometer_reading(p),
        }
    }

    /// Advances by `h` with the damper forces on the body `forces` [N] held (classic RK4).
    pub fn step(&mut self, forces: &[f64], floor: &dyn FloorMotion, h: f64) {
        let t0 = self.time;
        let (x, v) = (self.x, self.v);
        let w = |t: f64| floor.at(t).0;
        // The floor at the midpoint serves both midpoint stages.
        let w_mid = w(t0 + 0.5 * h);
        let k1 = (v, self.accel(&x, forces, &w(t0)));
        let k2v = v + k1.1 * (0.5 * h);
        let k2 = (k2v, self.accel(&(x + k1.0 * (0.5 * h)), forces, &w_mid));
        let k3v = v + k2.1 * (0.5 * h);
        let k3 = (k3v, self.accel(&(x + k2.0 * (0.5 * h)), forces, &w_mid));
        let k4v = v + k3.1 * h;
        let k4 = (k4v, self.accel(&(x + k3.0 * h), forces, &w(t0 + h)));
        self.x = x + (k1.0 + k2.0 * 2.0 + k3.0 * 2.0 + k4.0) * (h / 6.0);
        self.v = v + (k1.1 + k2.1 * 2.0 + k3.1 * 2.0 + k4.1) * (h / 6.0);
        self.time = t0 + h;
        self.a = self.accel(&self.x, forces, &w(self.time));
    }

    /// Absolute acceleration of body point `p` (from the CG) [m/s²].
    pub fn point_acceleration(&self, p: &Vector3<f64>) -> Vector3<f64> {
        self.a.fixed_rows::<3>(0) + self.a.fixed_rows::<3>(3).cross(p)
    }

    /// What an accelerometer at body point `p` (from the CG) reads in body axes: the specific
    /// force ᴮ(a − g) [m/s²], to first order in the small angles (4.41): the tilt [φ, θ, ψ]
    /// turns gravity into the body's x and y axes by (−g θ, g φ), and the body axes' turn of the
    /// acceleration itself is of second order.
    pub fn accelerometer_reading(&self, p: &Vector3<f64>) -> [f64; 3] {
        let a = self.point_acceleration(p);
        let tilt = self.x.fixed_rows::<3>(3);
        [a.x - crate::units::G * tilt[1], a.y + crate::units::G * tilt[0], a.z + crate::units::G]
    }

    /// Displacement of body point `p` from its equilibrium position [m].
    pub fn point_displacement(&self, p: &Vector3<f64>) -> Vector3<f64> {
        self.x.fixed_rows::<3>(0) + self.x.fixed_rows::<3>(3).cross(p)
    }
}
