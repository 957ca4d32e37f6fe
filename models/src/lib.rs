//! Pure physics and mathematics of semi-active MR-damper suspensions, after the dissertation
//! *Semi-Active Six Degree of Freedom Vibration Control* (equation numbers are cited throughout).
//!
//! - [`damper`]: the lumped MR damper model (2.16, 4.22) with parameters quadratic in current
//!   (4.52) and tabulated in temperature, its inverse (4.53–4.56), the coil lag (4.42), and the
//!   energy of a force loop (2.23, 3.15).
//! - [`control`]: the control laws of chapter 4 — Control Off, Passive On, decentralized Skyhook
//!   (4.64–4.65) and Sliding Mode (4.66–4.88), centralized Skyhook (4.104–4.111) — fed by the
//!   sensor signals real hardware measures (4.58, 4.89).
//! - [`rig`]: the damper test rig of 2.3 and 5.2.1.2, built on [`leg::DamperLeg`].
//! - [`suspension`]: the small-angle 6-DOF reference model of chapter 4 (4.9–4.20, 4.24, 4.33, 4.44).
//! - [`frame`]: a run's recorded instants and spectra as plain numbers, what a co-simulation hands
//!   its observers and the viewer.
//!
//! Everything is in SI units; the dissertation's inches and g appear only at display edges
//! ([`units`]).
//! This crate performs no I/O beyond parsing data-set text handed to it.
//!
//! ```
//! use models::damper::{DamperDataSet, LumpedDamper, StrokeState};
//! let gse = DamperDataSet::builtin("gse").unwrap();
//! let damper = LumpedDamper::new(gse.model_at(25.0).unwrap(), -0.0762);
//! let s = StrokeState { q: -0.0762, q_dot: 0.1, q_ddot: 0.0 };
//! // Extending at 0.1 m/s, the damper pulls the body back (negative force on the body).
//! assert!(damper.force_on_body(&s, 2.5) < 0.0);
//! ```

pub mod control;
pub mod damper;
pub mod frame;
pub mod leg;
pub mod metrics;
pub mod names;
pub mod rig;
pub mod seat;
pub mod signals;
pub mod suspension;
pub mod units;
