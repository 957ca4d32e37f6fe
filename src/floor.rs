//! Floor records as CSV: `cosim::floor_csv`, re-exported for the commands.

pub use cosim::floor_csv::{RecordUnits, read, write};
