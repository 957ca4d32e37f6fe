//! The FMI 2.0 Co-Simulation state machine (2.2.7, figure 7) as one allowed-state table, shared
//! by every FMU (Reference-FMUs' masks).

use crate::error::FmiError;
use serde::{Deserialize, Serialize};

/// The FMI 2.0 Co-Simulation states an FMU distinguishes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Phase {
    /// After fmi2Instantiate or fmi2Reset.
    Instantiated,
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode.
    Initialization,
    /// Ready for fmi2DoStep.
    StepComplete,
    /// After fmi2Terminate.
    Terminated,
    /// After a call returned fmi2Error (FMI 2.0, 2.1.3): only the get functions, fmi2SetFMUstate,
    /// fmi2Reset and fmi2FreeInstance remain.
    Error,
}

/// The FMI calls whose phase [`crate::guard`] checks before a [`crate::Slave`] sees them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Call {
    /// fmi2SetupExperiment.
    SetupExperiment,
    /// fmi2EnterInitializationMode.
    EnterInitializationMode,
    /// fmi2ExitInitializationMode.
    ExitInitializationMode,
    /// fmi2Set… of a parameter.
    SetParameter,
    /// fmi2Set… of an input.
    SetInput,
    /// fmi2GetReal, fmi2GetInteger, fmi2GetString.
    Get,
    /// fmi2DoStep.
    DoStep,
    /// fmi2Terminate.
    Terminate,
    /// fmi2GetFMUstate.
    GetFmuState,
    /// fmi2SetFMUstate.
    SetFmuState,
}

impl Call {
    /// The phases each call is allowed in: the one table of the state machine (FMI 2.0, 4.2.4;
    /// Reference-FMUs' masks). fmi2Reset, fmi2FreeInstance and the state (de)serialization
    /// calls are allowed in every phase.
    #[inline]
    pub const fn allowed(self) -> &'static [Phase] {
        use Phase::*;
        match self {
            Call::SetupExperiment | Call::EnterInitializationMode => &[Instantiated],
            Call::ExitInitializationMode => &[Initialization],
            Call::SetParameter => &[Instantiated, Initialization],
            Call::SetInput => &[Instantiated, Initialization, StepComplete],
            Call::Get => &[Initialization, StepComplete, Terminated, Error],
            Call::DoStep | Call::Terminate => &[StepComplete],
            Call::GetFmuState => &[Instantiated, Initialization, StepComplete, Terminated],
            Call::SetFmuState => &[Instantiated, Initialization, StepComplete, Terminated, Error],
        }
    }

    /// Checks that the call is allowed in `phase`; `what` names it in the error.
    #[inline]
    pub fn require(self, phase: Phase, what: impl FnOnce() -> String) -> Result<(), FmiError> {
        let allowed = self.allowed();
        if allowed.contains(&phase) {
            Ok(())
        } else {
            Err(FmiError::error(format!(
                "{} is not allowed in state {phase:?} (allowed: {allowed:?})",
                what()
            )))
        }
    }
}
