//! The reference simulation: a fixed-step integrator of the full small-angle equation of motion
//! (4.41) with the nonlinear damper force (4.22), the coil lag (4.42) and any controller of
//! [`crate::control`], driven by a prescribed floor motion w̄(t).
//!
//! The state is the deviation from static equilibrium: the spring preloads and the dampers'
//! zero-field static forces f0 − k_d q* balance gravity there (5.8), so those static terms of
//! (4.41) cancel and the remaining damper force is `f_d(q, φ) − f_d(q*, 0)` with
//! q = q* + Λ(x̄ − w̄) (4.23). Γ and Λ are constant (small angles, 4.3.2). The fluid-inertia
//! term m_f q̈ depends on the acceleration being solved for, so each evaluation solves
//! `(M̄ + Σ m_f,i Λᵢᵀ Λᵢ) ẍ̄ = …` exactly. Positions and velocities advance by classic RK4; the
//! currents follow the exact lag solution inside the step for the command held over it.

use super::Suspension;
use crate::control::sensors::{CentralSignals, LegSignals};
use crate::control::{CentralizedSkyhook, ControlError, LegController};
use crate::damper::{CoilLag, LumpedDamper, StrokeState};
use nalgebra::{Matrix6, RowVector6, Vector3, Vector6};

/// Prescribed translational floor motion w̄(t): displacement, velocity and acceleration [m, m/s,
/// m/s²] (the floor does not rotate, 4.2.1).
pub trait FloorMotion {
    /// (w, ẇ, ẅ) at time `t` [s].
    fn at(&self, t: f64) -> ([f64; 3], [f64; 3], [f64; 3]);
}

/// A floor at rest.
#[derive(Debug, Clone, Copy, Default)]
pub struct StillFloor;

impl FloorMotion for StillFloor {
    fn at(&self, _t: f64) -> ([f64; 3], [f64; 3], [f64; 3]) {
        ([0.0; 3], [0.0; 3], [0.0; 3])
    }
}

impl FloorMotion for crate::signals::FloorRecord {
    fn at(&self, t: f64) -> ([f64; 3], [f64; 3], [f64; 3]) {
        crate::signals::FloorRecord::at(self, t)
    }
}

/// Harmonic floor motion w = A sin(ω t) per axis.
#[derive(Debug, Clone, Copy)]
pub struct HarmonicFloor {
    /// Displacement amplitude per axis [m].
    pub amplitude_m: [f64; 3],
    /// Frequency [Hz].
    pub frequency_hz: f64,
}

impl FloorMotion for HarmonicFloor {
    fn at(&self, t: f64) -> ([f64; 3], [f64; 3], [f64; 3]) {
        let w = 2.0 * std::f64::consts::PI * self.frequency_hz;
        let (s, c) = (w * t).sin_cos();
        let a = self.amplitude_m;
        (a.map(|x| x * s), a.map(|x| x * w * c), a.map(|x| -x * w * w * s))
    }
}

/// How the dampers are commanded.
#[derive(Debug, Clone)]
pub enum Controllers {
    /// One decentralized controller per leg (Off, Passive On, Skyhook, Sliding Mode).
    Decentralized(Vec<LegController>),
    /// Centralized Skyhook (4.111) delegating forces to legs run in force-command mode.
    Centralized {
        /// The centralized law.
        law: CentralizedSkyhook,
        /// One leg controller per damper, each in [`crate::control::ControlMode::ForceCommand`].
        legs: Vec<LegController>,
    },
}

/// What one step reports.
#[derive(Debug, Clone, PartialEq)]
pub struct StepReport {
    /// Time at the end of the step [s].
    pub time_s: f64,
    /// Generalized displacement from equilibrium x̄ [m, rad].
    pub displacement: [f64; 6],
    /// Generalized velocity [m/s, rad/s].
    pub velocity: [f64; 6],
    /// Generalized acceleration at the end of the step [m/s², rad/s²].
    pub acceleration: [f64; 6],
    /// Stroke of each damper q [m].
    pub stroke_m: Vec<f64>,
    /// Force of each damper on the body f_d [N] (4.22), static part included.
    pub damper_force_n: Vec<f64>,
    /// Command current of each damper over the step just taken [A].
    pub current_cmd_a: Vec<f64>,
    /// Actual current at the end of the step [A].
    pub current_a: Vec<f64>,
}

/// The integrator of (4.41).
#[derive(Debug, Clone)]
pub struct ReferenceSimulation {
    mass: Matrix6<f64>,
    stiffness: Matrix6<f64>,
    lambda: Vec<RowVector6<f64>>,
    points: Vec<Vector3<f64>>,
    plants: Vec<LumpedDamper>,
    static_force: Vec<f64>,
    force_scale: f64,
    lags: Vec<CoilLag>,
    controllers: Controllers,
    dt: f64,
    time: f64,
    x: Vector6<f64>,
    v: Vector6<f64>,
    a: Vector6<f64>,
}

impl ReferenceSimulation {
    /// A simulation of `sus` whose dampers behave as `plants` (the damper models at the operating
    /// temperature, with their q*), commanded by `controllers`, stepping by `dt` [s]; with
    /// `geometric` the preload stiffness of [`Suspension::geometric_stiffness`] is included.
    /// It starts at rest in static equilibrium with zero current.
    pub fn new(
        sus: &Suspension,
        plants: Vec<LumpedDamper>,
        controllers: Controllers,
        dt: f64,
        geometric: bool,
    ) -> Self {
        let cg = sus.cg();
        let lambda: Vec<_> = sus.dampers.iter().map(|d| d.lambda(&cg)).collect();
        let points = sus.dampers.iter().map(|d| d.body_point.coords - cg).collect();
        let static_force = plants.iter().map(|p| p.rest_force(0.0)).collect();
        let lags = sus.dampers.iter().map(|d| CoilLag::new(d.dataset.coil_lag_s, 0.0)).collect();
        let mut stiffness = sus.spring_stiffness();
        if geometric {
            stiffness += sus.geometric_stiffness();
        }
        Self {
            mass: sus.mass_matrix(),
            stiffness,
            lambda,
            points,
            plants,
            static_force,
            force_scale: 1.0,
            lags,
            controllers,
            dt,
            time: 0.0,
            x: Vector6::zeros(),
            v: Vector6::zeros(),
            a: Vector6::zeros(),
        }
    }

    /// Scales every damper's dynamic force (6.2.3 scales the Hexapod's six dampers by 4/6 to
    /// compare it with the four-damper layouts).
    pub fn with_force_scale(mut self, scale: f64) -> Self {
        self.force_scale = scale;
        self
    }

    /// Starts at equilibrium relative to the floor where `floor` begins: displaced with w̄(0)
    /// and moving with ẇ̄(0) (a record need not start at rest or at zero).
    pub fn start_on(&mut self, floor: &dyn FloorMotion) {
        let (w, wd, _) = floor.at(self.time);
        self.set_state([w[0], w[1], w[2], 0.0, 0.0, 0.0], [wd[0], wd[1], wd[2], 0.0, 0.0, 0.0]);
    }

    /// Sets the initial displacement and velocity from equilibrium.
    pub fn set_state(&mut self, displacement: [f64; 6], velocity: [f64; 6]) {
        self.x = Vector6::from(displacement);
        self.v = Vector6::from(velocity);
    }

    /// Generalized acceleration for state (x, v), currents φ and floor (w, ẇ, ẅ); also returns
    /// each damper's stroke state and force.
    fn acceleration(
        &self,
        x: &Vector6<f64>,
        v: &Vector6<f64>,
        phi: &[f64],
        floor: &([f64; 3], [f64; 3], [f64; 3]),
    ) -> (Vector6<f64>, Vec<StrokeState>, Vec<f64>) {
        let lift = |t: &[f64; 3]| Vector6::new(t[0], t[1], t[2], 0.0, 0.0, 0.0);
        let (w, wd, wdd) = (lift(&floor.0), lift(&floor.1), lift(&floor.2));
        let mut lhs = self.mass;
        let mut rhs = self.stiffness * (w - x);
        let mut strokes = Vec::with_capacity(self.plants.len());
        for (i, plant) in self.plants.iter().enumerate() {
            let l = &self.lambda[i];
            let q = plant.q_star + (l * (x - w))[0];
            let q_dot = (l * (v - wd))[0];
            let s = StrokeState { q, q_dot, q_ddot: 0.0 };
            let p = plant.model.at(phi[i]);
            // f_d without its m_f q̈ term; that term moves to the left-hand side.
            let f = (plant.force_on_body(&s, phi[i]) - self.static_force[i]) * self.force_scale;
            let m_f = p.m_f * self.force_scale;
            lhs += l.transpose() * l * m_f;
            rhs += l.transpose() * (f + m_f * (l * wdd)[0]);
            strokes.push(s);
        }
        let acc = lhs.lu().solve(&rhs).unwrap_or_else(Vector6::zeros);
        let mut forces = Vec::with_capacity(strokes.len());
        for (i, s) in strokes.iter_mut().enumerate() {
            s.q_ddot = (self.lambda[i] * (acc - wdd))[0];
            let dynamic = self.plants[i].force_on_body(s, phi[i]) - self.static_force[i];
            forces.push(self.static_force[i] + dynamic * self.force_scale);
        }
        (acc, strokes, forces)
    }

    fn leg_signals(&self, strokes: &[StrokeState]) -> Vec<LegSignals> {
        let (t, r) = (self.x.fixed_rows::<3>(0), self.x.fixed_rows::<3>(3));
        let (vt, vr) = (self.v.fixed_rows::<3>(0), self.v.fixed_rows::<3>(3));
        strokes
            .iter()
            .zip(&self.points)
            .map(|(s, p)| LegSignals {
                stroke: *s,
                vel_z_mps: (vt + vr.cross(p))[2],
                disp_z_m: (t + r.cross(p))[2],
            })
            .collect()
    }

    /// Advances one step under `floor`; the controllers act on the state at the step's start
    /// (ideal sensors: true stroke states and attachment-point velocities, small angles).
    pub fn step(&mut self, floor: &dyn FloorMotion) -> Result<StepReport, ControlError> {
        let (t0, h) = (self.time, self.dt);
        let phi0: Vec<f64> = self.lags.iter().map(CoilLag::current).collect();
        let f0 = floor.at(t0);
        let (a0, strokes, _) = self.acceleration(&self.x, &self.v, &phi0, &f0);
        let signals = self.leg_signals(&strokes);
        let commands: Vec<f64> = match &mut self.controllers {
            Controllers::Decentralized(legs) => legs
                .iter_mut()
                .zip(&signals)
                .map(|(c, s)| c.command(s, 0.0).current_cmd_a)
                .collect(),
            Controllers::Centralized { law, legs } => {
                let central = CentralSignals {
                    velocity: self.v.into(),
                    q_dot: strokes.iter().map(|s| s.q_dot).collect(),
                };
                let forces = law.command_forces(&central)?.forces;
                legs.iter_mut()
                    .zip(&signals)
                    .zip(forces)
                    .map(|((c, s), f)| c.command(s, f).current_cmd_a)
                    .collect()
            }
        };
        // Currents inside the step follow the exact lag solution for the held command (4.42).
        let phi_at = |lags: &[CoilLag], frac: f64| -> Vec<f64> {
            lags.iter()
                .zip(&commands)
                .map(|(l, &c)| {
                    let mut l = *l;
                    l.step(c, frac * h)
                })
                .collect()
        };
        let (phi_half, phi_end) = (phi_at(&self.lags, 0.5), phi_at(&self.lags, 1.0));
        let (fh, f1) = (floor.at(t0 + 0.5 * h), floor.at(t0 + h));
        let (x, v) = (self.x, self.v);
        let k1 = (v, a0);
        let k2v = v + k1.1 * (0.5 * h);
        let k2 = (k2v, self.acceleration(&(x + k1.0 * (0.5 * h)), &k2v, &phi_half, &fh).0);
        let k3v = v + k2.1 * (0.5 * h);
        let k3 = (k3v, self.acceleration(&(x + k2.0 * (0.5 * h)), &k3v, &phi_half, &fh).0);
        let k4v = v + k3.1 * h;
        let k4 = (k4v, self.acceleration(&(x + k3.0 * h), &k4v, &phi_end, &f1).0);
        self.x = x + (k1.0 + k2.0 * 2.0 + k3.0 * 2.0 + k4.0) * (h / 6.0);
        self.v = v + (k1.1 + k2.1 * 2.0 + k3.1 * 2.0 + k4.1) * (h / 6.0);
        for (l, &c) in self.lags.iter_mut().zip(&commands) {
            l.step(c, h);
        }
        self.time = t0 + h;
        let (acc, strokes, forces) = self.acceleration(&self.x, &self.v, &phi_end, &f1);
        self.a = acc;
        Ok(StepReport {
            time_s: self.time,
            displacement: self.x.into(),
            velocity: self.v.into(),
            acceleration: acc.into(),
            stroke_m: strokes.iter().map(|s| s.q).collect(),
            damper_force_n: forces,
            current_cmd_a: commands,
            current_a: phi_end,
        })
    }

    /// Displacement of a body point `p` (from the CG, small angles) from its equilibrium
    /// position [m]: x_t + x_r × p.
    pub fn point_displacement(&self, p: &Vector3<f64>) -> Vector3<f64> {
        let (xt, xr) = (self.x.fixed_rows::<3>(0), self.x.fixed_rows::<3>(3));
        xt + xr.cross(p)
    }

    /// Absolute acceleration of a body point `p` (from the CG, small angles) [m/s²], e.g. the
    /// cabinet top corner of table 5.1, at the end of the last step: ẍ_t + ẍ_r × p.
    pub fn point_acceleration(&self, p: &Vector3<f64>) -> Vector3<f64> {
        let (at, ar) = (self.a.fixed_rows::<3>(0), self.a.fixed_rows::<3>(3));
        at + ar.cross(p)
    }
}
