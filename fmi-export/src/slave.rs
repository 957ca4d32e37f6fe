//! The safe side of an FMU: what an instance must do for the C API of [`crate::ffi`].

use crate::description::Interface;
use crate::error::FmiError;
use crate::lifecycle::{Phase, Version};
use std::path::PathBuf;

/// One FMU instance as safe Rust: its physics, its phase and its variables. The C API calls it
/// through [`crate::guard`], which checks each call against the allowed-state table
/// ([`crate::lifecycle::Call::allowed`]) in [`Slave::phase`] first, so a method may assume its
/// call is allowed and checks only its arguments; an [`FmiError`] it returns becomes a logged
/// fmi2Error or fmi2Discard.
pub trait Slave: Sized {
    /// Everything an FMU state (get/set/serialize) restores.
    type Snapshot;

    /// The FMU's interface: variables, units, log categories; its GUID is checked at
    /// instantiation.
    fn interface() -> &'static Interface;
    /// fmi2Instantiate or fmi3InstantiateCoSimulation (`version`); `resources` is the resources
    /// folder, if the importer gave one.
    fn instantiate(name: String, resources: Option<PathBuf>, version: Version) -> Self;
    /// The phase of the state machine the instance is in.
    fn phase(&self) -> Phase;
    /// The FMI version the instance was created through: its calls are checked against that
    /// version's allowed-state table.
    fn version(&self) -> Version;
    /// Moves the instance to its error phase: a call returned fmi2Error (FMI 2.0, 2.1.3).
    fn fail(&mut self);
    /// fmi2SetupExperiment, with a finite start time.
    fn setup_experiment(&mut self, start_time: f64) -> Result<(), FmiError>;
    /// fmi2EnterInitializationMode.
    fn enter_initialization(&mut self) -> Result<(), FmiError>;
    /// fmi2ExitInitializationMode.
    fn exit_initialization(&mut self) -> Result<(), FmiError>;
    /// fmi2Terminate.
    fn terminate(&mut self) -> Result<(), FmiError>;
    /// fmi2Reset.
    fn reset(&mut self);
    /// Time reached by the last step.
    fn time(&self) -> f64;
    /// fmi2DoStep, from the instance's time and of a positive size ([`crate::guard::check_step`]).
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), FmiError>;
    /// fmi2GetReal.
    fn get_reals(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), FmiError>;
    /// fmi2SetReal of one variable.
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), FmiError>;
    /// fmi2GetInteger of one variable (`&mut`: an output read during initialization may build
    /// the model from the parameters so far).
    fn get_integer(&mut self, vr: u32) -> Result<i32, FmiError>;
    /// fmi2SetInteger of one variable.
    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), FmiError>;
    /// fmi2GetString of one variable.
    fn get_string(&self, vr: u32) -> Result<&str, FmiError>;
    /// fmi2SetString of one variable.
    fn set_string(&mut self, vr: u32, value: &str) -> Result<(), FmiError>;
    /// fmi2GetFMUstate.
    fn snapshot(&self) -> Result<Self::Snapshot, FmiError>;
    /// fmi2SetFMUstate.
    fn restore(&mut self, s: &Self::Snapshot) -> Result<(), FmiError>;
    /// fmi2SerializeFMUstate (and its size).
    fn serialize(s: &Self::Snapshot) -> Result<Vec<u8>, FmiError>;
    /// fmi2DeSerializeFMUstate.
    fn deserialize(bytes: &[u8]) -> Result<Self::Snapshot, FmiError>;
}
