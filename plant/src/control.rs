//! The control law a co-simulation or a study runs (the laws themselves are in
//! `models::control`).

use models::control::{ControlMode, Skyhook, SlidingMode};

/// Control of a case.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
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

models::named_enum!(Control, "control law" {
    Off => "off", "Control Off (0 A)";
    On => "on", "Passive On (φ_max)";
    Skyhook => "skyhook", "Decentralized Skyhook (4.64–4.65), G = 7000 N s/m (5.4)";
    Smc => "smc", "Decentralized Sliding Mode (4.79, 4.88), G = 7.5 1/s (5.4)";
    CentralSkyhook => "central-skyhook", "Centralized Skyhook (4.104–4.111)";
});

/// A control law is written by its name (`skyhook`, `central-skyhook`, …).
impl serde::Serialize for Control {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.name())
    }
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
