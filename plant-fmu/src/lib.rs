//! The cabinet suspension plant as a Co-Simulation FMU (`SuspensionPlant`, FMI 2.0 and 3.0): the model,
//! without the C API (which `mrsim-plant-fmu-cdylib` exports, so that `mrsim` can link this crate
//! beside the leg FMU).
//!
//! One instance is one suspension without its dampers' forces: a configuration URDF as the Rapier
//! scene or the reference plant of chapter 4 (both from [`plant::engine`]), on a floor synthesized
//! as `mrsim disturbance` does. Its inputs are each leg's damper force; its outputs are each leg's
//! sensor signals — exactly the inputs of the MRDamperLeg FMU — the cabinet pose, the table 5.1
//! top-corner response and the limit events.
//!
//! - [`variables`]: the variable table (model description, GUID, documentation).
//! - [`parameters`]: the parameter values of an instance.
//! - [`simulation`]: the plant on its floor and its outputs; [`saved`]: one written out for a
//!   serialized FMU state.
//! - [`instance`]: the FMI state machine, a [`fmi_export::Slave`].
//! - `package` (feature `package`): the archive, `SuspensionPlant.fmu`.
//!
//! ```
//! let xml = suspension_plant::variables::model_description();
//! assert!(xml.contains("modelIdentifier=\"SuspensionPlant\""));
//! assert!(xml.contains("leg1_damper_force_n"));
//! ```

pub mod instance;
#[cfg(feature = "package")]
pub mod package;
pub mod parameters;
pub mod saved;
pub mod simulation;
pub mod variables;
