//! The control law a co-simulation or a study runs (the laws themselves are in
//! `models::control`).

use models::control::{ControlMode, Skyhook, SlidingMode};
use serde::Serialize;

/// Control of a case.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[serde(rename_all = "kebab-case")]
pub enum Control {
    /// Control Off (0 A).
    Off,
    /// Passive On (φ_max).
    On,
    /// Decentralized Skyhook (4.64–4.65), G = 7000 N s/m (5.4).
    Skyhook,
    /// Decentralized Sliding Mode (4.79, 4.88), G = 7.5 1/s (5.4).
    Smc,
    /// Centralized Skyhook (4.104–4.111).
    CentralSkyhook,
}

impl Control {
    /// The law each leg runs: its own for the decentralized laws (gains of 5.4), a force
    /// command for centralized Skyhook.
    pub fn leg_mode(self) -> ControlMode {
        match self {
            Control::Off => ControlMode::Off,
            Control::On => ControlMode::PassiveOn,
            Control::Skyhook => ControlMode::Skyhook(Skyhook::default()),
            Control::Smc => ControlMode::SlidingMode(SlidingMode::default()),
            Control::CentralSkyhook => ControlMode::ForceCommand,
        }
    }
}
