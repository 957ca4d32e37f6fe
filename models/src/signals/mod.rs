//! Signals: floor disturbances synthesized from a PSD (5.5.3) or taken from a record, and the
//! spectral estimates (Welch PSD, H1 transmissibility) the metrics of table 5.1 are built on.

pub mod delivered;
mod disturbance;
mod grid;
mod record;
mod spectrum;

pub use disturbance::{DisturbanceKind, FloorSpectrum, synthesize};
pub use grid::{FloorGrid, FloorGridError, MAX_STEP_S, check_scale, check_step};
pub use record::{FloorRecord, MAX_SAMPLES, MIN_SPAN_S, RecordError, RecordQuantity, grid_samples};
pub use spectrum::{Spectrum, WelchOptions, band_rms, cross_spectrum, h1_transmissibility, welch};
