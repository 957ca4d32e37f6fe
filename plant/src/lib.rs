//! The plant layer of mrsim: what a suspension plant is and how it is built, with no
//! co-simulation master, recording or FMU importer — what the SuspensionPlant FMU links, and
//! what `cosim` steps together with its legs (it re-exports these modules under its own name).
//!
//! In layers, each module using only those above it: [`error`] ([`CoSimError`]); [`control`]
//! (the law), [`configurations`] (built-in URDFs and data sets, payload inertia), [`floor_csv`]
//! (floor records as CSV); [`scenario`] ([`Scenario`]: what is simulated); [`engine`] (the
//! Rapier scene and the reference plant behind one trait, [`engine::Plant`]), [`record`] (the
//! table 5.1 top corner and its series); [`limits`] (the working-limit watch). Control laws and
//! engines are named once (`models::named_enum!`): `Control::name`, `"smc".parse::<Control>()`.

pub mod error;

pub mod configurations;
pub mod control;
pub mod floor_csv;
pub mod payload;

pub mod scenario;

pub mod engine;
pub mod record;

pub mod limits;

pub use control::Control;
pub use error::{CoSimError, Result};
pub use scenario::Scenario;
