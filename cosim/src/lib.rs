//! The mrsim co-simulation engine: a suspension plant (the Rapier scene or the small-angle
//! reference plant of chapter 4) stepped together with one damper leg per MR damper — each leg an
//! FMU loaded through the `fmi` crate, as any importer would, or the library in process — plus the
//! chapter 6 studies on the reference model. Every `mrsim` command that simulates calls this
//! crate; the binary only parses arguments and prints.
//!
//! ```no_run
//! use cosim::prelude::*;
//! use models::signals::{DisturbanceKind, synthesize};
//!
//! let floor = synthesize(&DisturbanceKind::ColoredDelivered.spectrum(), 10.0, 1e-3, 1);
//! let scenario = Scenario::new("pyramid", Control::Skyhook)?;
//! let sim = CoSim::builder(&scenario)
//!     .legs(Legs::InProcess)
//!     .engine(Engine::Scene)
//!     .floor(&floor)
//!     .build()?;
//! let outcome = sim.run(&mut ())?;
//! println!("m8 = {:.3} g", outcome.metrics.shown(Metric::M8));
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
//! Modules: [`scenario`] ([`Scenario`]: what is simulated), [`control`] ([`Control`]: the law),
//! [`builder`] (the [`CoSim`] builder; [`CoSim::start`] for a caller who steps it), [`run`] (the step loop, [`run::Running`]), [`plant`] (the Rapier scene and
//! the reference plant behind one trait), [`legs`] (a leg as an FMU through the `fmi` crate or
//! in process), [`record`] (the table 5.1 top corner and its series), [`observers`]
//! ([`Observer`], a run's Rerun recording, the limit watch), [`error`] ([`CoSimError`]),
//! [`study`] (the chapter 6 studies on the reference model), [`configurations`] (the built-in
//! URDFs and damper data sets), [`floor_csv`] (floor records as CSV), [`sweep`] (robustness
//! sweeps) and `ssp` (the SSP master).

// In layers, each module using only those above it in this list (ARCHITECTURE.md draws them):
// the errors; the control law, the configurations, the floor records; the scenario; the plants,
// the legs and the corner record; the observers; the step loop; the co-simulation builder and
// the studies; the sweeps and the SSP master.
pub use ::plant::{configurations, control, error, floor_csv, payload, record, scenario};

/// The plants behind one trait: the `plant` crate's [`::plant::engine`].
pub mod plant {
    pub use ::plant::engine::*;
}

pub mod output;
pub mod scenario_file;

pub mod legs;

pub mod observers;

pub mod run;

pub mod builder;
pub mod study;

#[cfg(feature = "fmi-import")]
pub mod ssp;
pub mod sweep;

/// What a co-simulation user needs in one import: `use cosim::prelude::*;`.
pub mod prelude {
    pub use crate::builder::{CoSim, CoSimBuilder};
    pub use crate::control::Control;
    pub use crate::error::{CoSimError, Result};
    pub use crate::observers::Observer;
    pub use crate::plant::Engine;
    pub use crate::run::{Legs, RunOutcome, Running, StepReport};
    pub use crate::scenario::Scenario;
    pub use models::metrics::{Metric, Metrics};
}

pub use builder::{CoSim, CoSimBuilder};
pub use control::Control;
pub use error::{CoSimError, Result};
pub use observers::Observer;
pub use scenario::Scenario;
