//! The mrsim co-simulation engine: a suspension plant (the Rapier scene or the small-angle
//! reference plant of chapter 4) stepped together with one damper leg per MR damper — each leg an
//! FMU loaded through the `fmi` crate, as any importer would, or the library in process — plus the
//! chapter 6 studies on the reference model. Every `mrsim` command that simulates calls this
//! crate; the binary only parses arguments and prints.
//!
//! ```no_run
//! use cosim::plant::Engine;
//! use cosim::run::Legs;
//! use cosim::study::Control;
//! use cosim::{CoSim, Scenario};
//! use models::signals::{DisturbanceKind, synthesize};
//!
//! let floor = synthesize(&DisturbanceKind::ColoredDelivered.spectrum(), 10.0, 1e-3, 1);
//! let scenario = Scenario::new("pyramid", Control::Skyhook)?;
//! let sim = CoSim::builder(&scenario)
//!     .legs(Legs::InProcess)
//!     .plant(Engine::Scene)
//!     .floor(&floor)
//!     .build()?;
//! let outcome = sim.run(&mut ())?;
//! println!("m8 = {:.3} g", outcome.metrics.display()[7]);
//! # Ok::<(), cosim::CoSimError>(())
//! ```
//!
//! Errors are [`CoSimError`]s, each naming what is at fault.
//!
//! Features (both default): `viewer` (a run's Rerun recording, `observers::Recording`) and
//! `fmi-import` (FMU legs and the SSP master through the `fmi` crate). Without them the crate is
//! the plant layer alone — what the SuspensionPlant FMU links, with no Rerun, async runtime or
//! FMU importer in its dependency tree.
//!
//! Modules: [`builder`] (the [`CoSim`] builder, [`Scenario`], [`Observer`]), [`run`] (the step
//! loop), [`plant`] (the Rapier scene and the reference plant behind one trait), [`legs`] (a leg
//! as an FMU through the `fmi` crate or in process), [`observers`] (a run's Rerun recording, the limit watch), [`error`] ([`CoSimError`]),
//! [`study`] (the chapter 6 studies on the
//! reference model) and [`configurations`] (the built-in URDFs and damper data sets).

pub mod builder;
pub mod configurations;
pub mod error;
pub mod floor_csv;
#[cfg(feature = "fmi-import")]
mod fmu_leg;
pub mod legs;
pub mod observers;
pub mod plant;
pub mod run;
#[cfg(feature = "fmi-import")]
pub mod ssp;
pub mod study;
pub mod sweep;

pub use builder::{CoSim, CoSimBuilder, Observer, Scenario};
pub use error::{CoSimError, Result};
