//! The MR damper and its leg controller as an FMI 2.0 Co-Simulation FMU (`MRDamperLeg`).
//!
//! One instance is one suspension leg — the lumped damper (4.22) with current-quadratic (4.52)
//! and temperature-tabulated parameters, the decentralized controller with its inverse model
//! (4.53–4.56), and the coil lag (4.42) — wrapping [`models::leg::DamperLeg`], the same code the
//! co-simulation's in-process mode calls.
//!
//! - [`variables`]: the variable table from which `modelDescription.xml`, the GUID and the HTML
//!   documentation are generated.
//! - [`instance`]: the FMI state machine as safe Rust.
//! - `ffi`: the exported C API (the only unsafe code of the project).
//!
//! ```
//! let xml = mrdamperleg::variables::model_description();
//! assert!(xml.contains(&mrdamperleg::variables::guid()));
//! assert!(xml.contains("modelIdentifier=\"MRDamperLeg\""));
//! ```
#![deny(unsafe_code)]

#[allow(unsafe_code)]
mod ffi;
pub mod instance;
pub mod variables;
