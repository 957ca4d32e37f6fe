//! The Rapier (f64) multibody scene of a suspension, built from the same [`Suspension`] (read
//! from the URDF files of `urdf/`) as the reference model of chapter 4.
//!
//! - [`Scene`]: a kinematic floor moved by the floor motion w̄(t), the cabinet, each damper leg
//!   as a rigid strut on a universal joint at the floor, sliding and turning freely at its
//!   cabinet pin (by default; a cylinder–prismatic–rod chain of impulse joints or a
//!   reduced-coordinate multibody on request, [`LegChain`]), the coil springs as three-axis
//!   linear springs (4.12), gravity. It
//!   starts at the static equilibrium of (5.8)–(5.10): springs preloaded, dampers at mid-stroke.
//! - Sensors ([`LegReading`], [`Scene::point_acceleration`], [`Scene::velocity`]) for the leg
//!   controllers (4.58), centralized control (4.89) and the metrics of table 5.1; actuators: an
//!   axial force per damper, equal and opposite at its two ends ([`Scene::step`]).
//! - Limits as readings instead of clipping: [`Scene::limit_sample`] fills the end-stop and 5.5.3
//!   readings that `models::suspension::limits::LimitMonitor` turns into events.
//! - [`Scene::linearize`]: the engine's own linearization, whose modes are compared with the
//!   reference model's.
//!
//! ```no_run
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! use models::suspension::{SuspensionSpec, reference::StillFloor};
//! let text = std::fs::read_to_string("urdf/pyramid.urdf")?;
//! let sus = SuspensionSpec::from_urdf("pyramid.urdf", &text)?
//!     .resolve(25.0, models::damper::DamperDataSet::builtin)?;
//! let rest = vec![0.0; sus.dampers.len()];
//! let mut scene = scene::Scene::new(&sus, &rest, scene::SceneOptions::default())?;
//! for _ in 0..1000 {
//!     scene.step(&rest, &StillFloor, 1e-3)?;
//! }
//! # Ok(()) }
//! ```
//!
//! [`Suspension`]: models::suspension::Suspension

mod energy;
mod error;
mod linearize;
mod sensors;
mod state;
pub mod statics;
mod world;

pub use energy::Energy;
pub use error::SceneError;
pub use linearize::Linearization;
pub use sensors::LegReading;
pub use world::{LegChain, Scene, SceneOptions};
