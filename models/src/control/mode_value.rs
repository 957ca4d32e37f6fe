//! The leg control laws as the values of the leg FMU's `control_mode` Integer: the one
//! numbering the FMU and every importer of it (the co-simulation, the SSP parameter sets) share,
//! as [`crate::leg::LegInputs::NAMES`] is the one list of its inputs.

use super::{ControlMode, Skyhook, SlidingMode};

/// The values of the leg FMU's `control_mode` Integer: one per leg control law.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(i32)]
pub enum ControlModeValue {
    /// Control Off: 0 A (5.4).
    Off = 1,
    /// Passive On: φ_max.
    PassiveOn = 2,
    /// Decentralized Skyhook (4.64–4.65).
    Skyhook = 3,
    /// Decentralized Sliding Mode (4.79, 4.88).
    SlidingMode = 4,
    /// Force commanded by the master (centralized control, 4.110).
    ForceCommand = 5,
}

impl ControlModeValue {
    /// Every value, in order.
    pub const ALL: [Self; 5] =
        [Self::Off, Self::PassiveOn, Self::Skyhook, Self::SlidingMode, Self::ForceCommand];

    /// The law's name (in the variable's description and the documentation).
    pub const fn name(self) -> &'static str {
        match self {
            Self::Off => "off",
            Self::PassiveOn => "passive_on",
            Self::Skyhook => "skyhook",
            Self::SlidingMode => "sliding_mode",
            Self::ForceCommand => "force_command",
        }
    }

    /// The law's description in the documentation.
    pub const fn description(self) -> &'static str {
        match self {
            Self::Off => "Control Off: 0 A (5.4)",
            Self::PassiveOn => "Passive On: phi_max",
            Self::Skyhook => "decentralized Skyhook (4.64-4.65)",
            Self::SlidingMode => "decentralized Sliding Mode (4.79, 4.88)",
            Self::ForceCommand => "force commanded by the master (centralized control, 4.110)",
        }
    }

    /// "1=off, 2=passive_on, …" for error messages.
    pub fn list() -> String {
        Self::ALL
            .iter()
            .map(|m| format!("{}={}", *m as i32, m.name()))
            .collect::<Vec<_>>()
            .join(", ")
    }
}

impl TryFrom<i32> for ControlModeValue {
    type Error = i32;

    /// The law of `value`, or `value` back when it is none.
    fn try_from(value: i32) -> Result<Self, i32> {
        Self::ALL.into_iter().find(|m| *m as i32 == value).ok_or(value)
    }
}

impl From<&ControlMode> for ControlModeValue {
    fn from(mode: &ControlMode) -> Self {
        match mode {
            ControlMode::Off => Self::Off,
            ControlMode::PassiveOn => Self::PassiveOn,
            ControlMode::Skyhook(_) => Self::Skyhook,
            ControlMode::SlidingMode(_) => Self::SlidingMode,
            ControlMode::ForceCommand => Self::ForceCommand,
        }
    }
}

/// The values of `control_mode`: (name, value, description), from
/// [`ControlModeValue`].
pub const CONTROL_MODES: [(&str, i32, &str); 5] = {
    const fn row(m: ControlModeValue) -> (&'static str, i32, &'static str) {
        (m.name(), m as i32, m.description())
    }
    let all = ControlModeValue::ALL;
    [row(all[0]), row(all[1]), row(all[2]), row(all[3]), row(all[4])]
};

/// The leg control law of the `control_mode` value `value` with the gains at their
/// default values (5.4); `None` for a value outside 1..=5.
pub fn default_control_mode(value: i32) -> Option<ControlMode> {
    Some(match ControlModeValue::try_from(value).ok()? {
        ControlModeValue::Off => ControlMode::Off,
        ControlModeValue::PassiveOn => ControlMode::PassiveOn,
        ControlModeValue::Skyhook => ControlMode::Skyhook(Skyhook::default()),
        ControlModeValue::SlidingMode => ControlMode::SlidingMode(SlidingMode::default()),
        ControlModeValue::ForceCommand => ControlMode::ForceCommand,
    })
}

/// The `control_mode` value of a leg control law.
pub fn control_mode_value(mode: &ControlMode) -> i32 {
    ControlModeValue::from(mode) as i32
}
