//! Decentralized Skyhook, eqs. (4.64)–(4.65).

use super::{clip, sensors::LegSignals};
use crate::suspension::Suspension;
use nalgebra::{Matrix6, RowVector6};
use serde::{Deserialize, Serialize};

/// Decentralized Skyhook: damp the absolute vertical velocity of the upper attachment point.
///
/// Desired input ν = −G ᴮż_d (4.64), clipped to zero when q̇ ᴮż_d < 0 (4.65).
///
/// ```
/// use models::control::{Skyhook, sensors::LegSignals};
/// use models::damper::StrokeState;
/// let sky = Skyhook::default(); // G = 7000 N s/m (5.4)
/// let s = LegSignals { stroke: StrokeState { q: 0.0, q_dot: 0.05, q_ddot: 0.0 }, vel_z_mps: 0.1, disp_z_m: 0.0 };
/// assert_eq!(sky.desired_force(&s), -700.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Skyhook {
    /// Gain G = C_sky [N s/m].
    pub gain_n_s_per_m: f64,
}

impl Default for Skyhook {
    /// G = 7000 N s/m, the experimentally selected gain of 5.4.
    fn default() -> Self {
        Self { gain_n_s_per_m: 7000.0 }
    }
}

impl Skyhook {
    /// The desired input ν of (4.64) before clipping [N].
    pub fn control_input(&self, s: &LegSignals) -> f64 {
        -self.gain_n_s_per_m * s.vel_z_mps
    }

    /// The clipped desired force on the body of (4.65) [N].
    pub fn desired_force(&self, s: &LegSignals) -> f64 {
        clip(self.control_input(s), s.stroke.q_dot, s.vel_z_mps)
    }

    /// The generalized damping matrix this law exerts on the body of `sus` when no damper is
    /// clipped (4.64 without 4.65): damper i pushes along its axis, f̄ = Λ_iᵀ f (4.24, 4.97),
    /// with −G times the vertical velocity of its top point, e_zᵀ [I −P_di] ẋ̄ (4.23), so
    /// D = G Σ Λ_iᵀ e_zᵀ [I −P_di] and ν̄ = −D ẋ̄. D is not symmetric: it couples x with θ
    /// and y with φ.
    pub fn generalized_damping(&self, sus: &Suspension) -> Matrix6<f64> {
        let cg = sus.cg();
        sus.dampers
            .iter()
            .map(|d| {
                let p = d.body_point.coords - cg;
                // e_zᵀ [I −P] ẋ̄ = ż + φ̇ p_y − θ̇ p_x.
                let vertical = RowVector6::new(0.0, 0.0, 1.0, p.y, -p.x, 0.0);
                d.lambda(&cg).transpose() * vertical * self.gain_n_s_per_m
            })
            .sum()
    }
}
