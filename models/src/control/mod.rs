//! Control laws of chapter 4: each turns sensor signals into a desired damper force and, through
//! the inverse model (4.53–4.56), into a command current.
//!
//! - Decentralized, one controller per leg ([`LegController`]): Control Off (0 A), Passive On
//!   (φ_max), [`Skyhook`] (4.64–4.65), [`SlidingMode`] (4.79, 4.88), or a force commanded from
//!   outside (centralized control run by a master).
//! - Centralized: [`CentralizedSkyhook`] (4.111) with the clipping-combination delegation
//!   [`delegate`] (4.104–4.110).
//!
//! Controllers read only what hardware measures (4.58, 4.89) through [`sensors`]; a leg's
//! [`ic_box`] is that hardware as the rig of 5.4 built it.

mod centralized;
pub mod ic_box;
mod leg;
pub mod mode_value;
pub mod sensors;
mod skyhook;
mod sliding_mode;

pub use centralized::{
    CentralizedSkyhook, ControlError, Delegation, Delegator, LegGeometry, delegate, gamma_matrix,
};
pub use leg::{ControlMode, LegCommand, LegController};
pub use skyhook::Skyhook;
pub use sliding_mode::{SlidingMode, SlidingModeBounds};

/// Semi-active clipping shared by (4.65) and (4.88): keep the desired force `nu` while the stroke
/// velocity and the absolute vertical velocity agree in sign, otherwise command zero force.
pub fn clip(nu: f64, q_dot: f64, vel_z: f64) -> f64 {
    if q_dot * vel_z >= 0.0 { nu } else { 0.0 }
}
