//! Everything Rerun: the entity layout, the default blueprints and the logging of mrsim's
//! co-simulation runs ([`RunRecorder`]) and mode shapes ([`record_modes`]) into `.rrd` files
//! that the Rerun viewer opens with their views already arranged.
//!
//! The viewer takes plain numbers (SI, world axes, Z up) from the master: it knows nothing of
//! the physics, so the data flows one way — scene and FMUs → master → viewer.
//!
//! ```no_run
//! # fn main() -> Result<(), viewer::ViewerError> {
//! use viewer::{Frame, RunLayout, RunRecorder};
//! let layout = RunLayout {
//!     name: "pyramid".into(),
//!     cabinet_size_m: [1.0, 0.7, 2.1],
//!     cabinet_box_center_m: [0.0, 0.0, 1.05],
//!     floor_z_m: -0.37,
//!     footprint_half_m: [0.8, 0.6],
//!     legs: vec!["leg1".into()],
//!     springs: 1,
//!     max_force_n: 2000.0,
//!     max_current_a: 2.5,
//!     trail_scale: 10.0,
//! };
//! let mut rec = RunRecorder::create("out/example.rrd", &layout)?;
//! rec.log_frame(&Frame::at_rest(0.0, &layout))?;
//! rec.finish("| metric | value |\n|---|---|\n| m1 | 0.1 g |")?;
//! # Ok(()) }
//! ```

mod blueprint;
mod color;
mod modes;
pub mod plot;
mod run;
mod spectra;

pub use models::frame::{Frame, LegFrame, RunLayout, Spectra, SpringFrame};
pub use modes::{ModeShape, ModesLayout, mode_entity, record_modes};
pub use run::RunRecorder;

/// Entity paths of the recordings, the contract the tests and users rely on.
pub mod paths {
    /// The 3D scene root (Z up).
    pub const WORLD: &str = "world";
    /// The floor (pose over time, slab static).
    pub const FLOOR: &str = "world/floor";
    /// The cabinet's pose over time.
    pub const CABINET: &str = "world/cabinet";
    /// The cabinet's box, child of [`CABINET`].
    pub const CABINET_BOX: &str = "world/cabinet/box";
    /// Damper legs' axes as line strips (one per leg), coloured by coil current.
    pub const LEGS: &str = "world/legs";
    /// Damper cylinders as capsules from the floor pivots, coloured by coil current.
    pub const CYLINDERS: &str = "world/legs/cylinders";
    /// Damper rods as capsules from the cabinet pins.
    pub const RODS: &str = "world/legs/rods";
    /// One label per leg, at its cabinet pin.
    pub const LEG_LABELS: &str = "world/legs/labels";
    /// Where each limit event happened: one marker per element, from the event's time on.
    pub const EVENT_MARKS: &str = "world/events";
    /// Coil springs as line strips (one per spring), coloured by force.
    pub const SPRINGS: &str = "world/springs";
    /// Damper force arrows at the cabinet pins, one per leg.
    pub const FORCES: &str = "world/forces";
    /// The top corner's recent path, its displacement magnified.
    pub const TRAIL: &str = "world/top_corner_trail";
    /// Top-corner acceleration series, children x, y, z [m/s²].
    pub const ACCEL: &str = "plots/top_corner_accel";
    /// Damper strokes from mid-stroke, one child per leg [m].
    pub const STROKE: &str = "plots/stroke";
    /// Damper forces on the cabinet, one child per leg [N].
    pub const FORCE: &str = "plots/force";
    /// Coil currents, one child per leg [A].
    pub const CURRENT: &str = "plots/current";
    /// The metrics as a markdown document.
    pub const METRICS: &str = "metrics";
    /// The limit events (5.5.3) as text-log entries on [`SIM_TIME`].
    pub const EVENTS: &str = "events";
    /// The top-corner and floor PSDs with the metric bands, a plot in a 2D view.
    pub const SPECTRA: &str = "spectra";
    /// The radar of m̂1–m̂7 relative to a rigid mount, a plot in a 2D view.
    pub const RADAR: &str = "radar";
    /// Mode-shape animations, one child per mode.
    pub const MODES: &str = "modes";
    /// Timeline of simulation time [s].
    pub const SIM_TIME: &str = "sim_time";
    /// Looping timeline of the mode animations (frame index within one cycle).
    pub const PHASE: &str = "phase";
}

/// A recording that could not be written.
#[derive(Debug, thiserror::Error)]
pub enum ViewerError {
    /// Rerun refused to log or to create the file.
    #[error("recording {path}: {message}")]
    Rerun {
        /// The file.
        path: String,
        /// Rerun's message.
        message: String,
    },
    /// The file system.
    #[error("recording {path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The cause.
        source: std::io::Error,
    },
}

/// Opens a recording stream writing to `<path>.partial`; [`commit`] renames it into place once
/// it is complete, so an interrupted run never leaves a file that looks whole.
pub(crate) fn open(
    path: &std::path::Path,
    app: &'static str,
    layout: &blueprint::Layout,
) -> Result<(re_sdk::RecordingStream, std::path::PathBuf), ViewerError> {
    let shown = path.display().to_string();
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)
            .map_err(|source| ViewerError::Io { path: shown.clone(), source })?;
    }
    let mut partial = path.as_os_str().to_owned();
    partial.push(".partial");
    let partial = std::path::PathBuf::from(partial);
    let rec = re_sdk::RecordingStreamBuilder::new(app)
        .enabled(true)
        .save(&partial)
        .map_err(|e| ViewerError::Rerun { path: shown.clone(), message: e.to_string() })?;
    blueprint::send(&rec, app, layout)
        .map_err(|e| ViewerError::Rerun { path: shown, message: e.to_string() })?;
    rec.set_log_time_enabled(false);
    Ok((rec, partial))
}

/// Flushes and closes `rec` (writing the file's footer) and moves `partial` to `path`.
pub(crate) fn commit(
    rec: re_sdk::RecordingStream,
    partial: &std::path::Path,
    path: &std::path::Path,
) -> Result<(), ViewerError> {
    let shown = path.display().to_string();
    rec.flush_blocking()
        .map_err(|e| ViewerError::Rerun { path: shown.clone(), message: e.to_string() })?;
    drop(rec);
    std::fs::rename(partial, path).map_err(|source| ViewerError::Io { path: shown, source })
}

pub(crate) fn rerun_err(
    path: &std::path::Path,
) -> impl Fn(re_sdk::RecordingStreamError) -> ViewerError + use<> {
    let path = path.display().to_string();
    move |e| ViewerError::Rerun { path: path.clone(), message: e.to_string() }
}
