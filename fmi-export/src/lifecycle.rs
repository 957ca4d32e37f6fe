//! The Co-Simulation state machines of FMI 2.0 (2.2.7, figure 7) and FMI 3.0 (4.2, figure 34,
//! without event mode), each as one allowed-state table shared by every FMU (Reference-FMUs'
//! masks). The phases are the same in both: FMI 3.0 names Initialization Mode and Step Mode what
//! FMI 2.0 calls initialization and the step-complete state.

use crate::error::FmiError;
use serde::{Deserialize, Serialize};

/// The FMI version an instance was created through.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Version {
    /// fmi2Instantiate.
    Fmi2,
    /// fmi3InstantiateCoSimulation.
    Fmi3,
}

/// The Co-Simulation states an FMU distinguishes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Phase {
    /// After instantiation or a reset.
    Instantiated,
    /// Between entering and exiting initialization mode.
    Initialization,
    /// Ready for a step (FMI 3.0: Step Mode).
    StepComplete,
    /// After terminate.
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

impl Phase {
    /// The phase's name in `version`'s standard.
    pub const fn name(self, version: Version) -> &'static str {
        match (self, version) {
            (Phase::Instantiated, _) => "Instantiated",
            (Phase::Initialization, Version::Fmi2) => "Initialization",
            (Phase::Initialization, Version::Fmi3) => "Initialization Mode",
            (Phase::StepComplete, Version::Fmi2) => "StepComplete",
            (Phase::StepComplete, Version::Fmi3) => "Step Mode",
            (Phase::Terminated, _) => "Terminated",
            (Phase::Error, _) => "Error",
        }
    }
}

impl Call {
    /// The phases each FMI 2.0 call is allowed in: the table of the FMI 2.0 state machine (4.2.4;
    /// Reference-FMUs' masks). fmi2Reset, fmi2FreeInstance and the state (de)serialization
    /// calls are allowed in every phase.
    #[inline]
    pub const fn allowed_fmi2(self) -> &'static [Phase] {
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

    /// The phases each FMI 3.0 call is allowed in: the table of the FMI 3.0 Co-Simulation state
    /// machine without event mode (4.2; Reference-FMUs' masks `MASK_fmi3…`). Where it differs
    /// from FMI 2.0's: the start time comes with fmi3EnterInitializationMode (the
    /// [`Call::SetupExperiment`] check runs inside it); inputs may also be set once Terminated;
    /// getters answer in Initialization Mode, Step Mode and Terminated but not after an error;
    /// FMU states are taken and laid back in every phase. fixed parameters are set before
    /// initialization ends, as in FMI 2.0. fmi3Reset, fmi3FreeInstance and the state
    /// (de)serialization calls are allowed in every phase.
    #[inline]
    pub const fn allowed_fmi3(self) -> &'static [Phase] {
        use Phase::*;
        match self {
            Call::SetupExperiment | Call::EnterInitializationMode => &[Instantiated],
            Call::ExitInitializationMode => &[Initialization],
            Call::SetParameter => &[Instantiated, Initialization],
            Call::SetInput => &[Instantiated, Initialization, StepComplete, Terminated],
            Call::Get => &[Initialization, StepComplete, Terminated],
            Call::DoStep | Call::Terminate => &[StepComplete],
            Call::GetFmuState | Call::SetFmuState => {
                &[Instantiated, Initialization, StepComplete, Terminated, Error]
            }
        }
    }

    /// The phases the call is allowed in under `version`.
    #[inline]
    pub const fn allowed(self, version: Version) -> &'static [Phase] {
        match version {
            Version::Fmi2 => self.allowed_fmi2(),
            Version::Fmi3 => self.allowed_fmi3(),
        }
    }

    /// Checks that the call is allowed in `phase` under `version`; `what` names what is refused
    /// (the C API prefixes the call's own name).
    #[inline]
    pub fn require(
        self,
        phase: Phase,
        version: Version,
        what: impl FnOnce() -> String,
    ) -> Result<(), FmiError> {
        let allowed = self.allowed(version);
        if allowed.contains(&phase) {
            return Ok(());
        }
        let names: Vec<&str> = allowed.iter().map(|p| p.name(version)).collect();
        Err(FmiError::error(format!(
            "{} is not allowed in state {} (allowed: {})",
            what(),
            phase.name(version),
            names.join(", ")
        )))
    }
}

#[cfg(test)]
mod tests {
    use super::{Call, Phase, Version};

    /// The two tables differ exactly where FMI 3.0 changed the rules (Reference-FMUs' masks):
    /// inputs may be set once Terminated, values are not read after an error, FMU states are taken
    /// in the error state too; every other call is allowed in the same phases.
    #[test]
    fn the_fmi3_table_differs_from_fmi2s_where_the_standard_does() {
        use Phase::*;
        let calls = [
            Call::SetupExperiment,
            Call::EnterInitializationMode,
            Call::ExitInitializationMode,
            Call::SetParameter,
            Call::SetInput,
            Call::Get,
            Call::DoStep,
            Call::Terminate,
            Call::GetFmuState,
            Call::SetFmuState,
        ];
        let mut differences = Vec::new();
        for call in calls {
            for phase in [Instantiated, Initialization, StepComplete, Terminated, Error] {
                let (two, three) = (
                    call.allowed(Version::Fmi2).contains(&phase),
                    call.allowed(Version::Fmi3).contains(&phase),
                );
                if two != three {
                    differences.push((call, phase, three));
                }
            }
        }
        assert_eq!(
            differences,
            [
                (Call::SetInput, Terminated, true),
                (Call::Get, Error, false),
                (Call::GetFmuState, Error, true),
            ]
        );
        let e = Call::DoStep.require(Instantiated, Version::Fmi3, || "this call".into());
        assert!(e.unwrap_err().message.contains("(allowed: Step Mode)"));
    }
}
