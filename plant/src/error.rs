//! The engine's errors: each names the configuration, leg, file or option at fault.

use models::control::ControlError;
use models::damper::DataSetError;
use models::leg::LegError;
use models::suspension::SuspensionError;
use scene::SceneError;

/// What can go wrong setting up or running a co-simulation or a study.
#[derive(Debug, thiserror::Error)]
pub enum CoSimError {
    /// A configuration that is neither built in nor an existing URDF file.
    #[error("unknown configuration `{name}`: give one of {known} or the path of a URDF file")]
    UnknownConfiguration {
        /// What was asked for.
        name: String,
        /// The built-in names, comma-separated.
        known: String,
    },
    /// A file that cannot be read.
    #[error("cannot read {path}")]
    Read {
        /// The file.
        path: String,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// A URDF that does not describe a suspension.
    #[error(transparent)]
    Suspension(#[from] SuspensionError),
    /// A damper data set that cannot be read or used (e.g. a temperature outside its tables).
    #[error(transparent)]
    DataSet(#[from] DataSetError),
    /// The damper data set of a configuration's dampers.
    #[error("{origin}: damper data set")]
    ConfigurationDataSet {
        /// The configuration's URDF.
        origin: String,
        /// The data-set problem.
        #[source]
        source: Box<CoSimError>,
    },
    /// A leg whose parameters or inputs are invalid.
    #[error(transparent)]
    Leg(#[from] LegError),
    /// The Rapier scene cannot be built or stepped.
    #[error(transparent)]
    Scene(#[from] SceneError),
    /// A centralized control law that cannot be built or evaluated.
    #[error(transparent)]
    Control(#[from] ControlError),
    /// A recording that cannot be written (the viewer's error; this crate records nothing).
    #[error(transparent)]
    Viewer(Box<dyn std::error::Error + Send + Sync>),
    /// An FMU that cannot be loaded or serve as a leg, or an FMI call that failed.
    #[error("{0}")]
    Fmu(String),
    /// A configuration the analysis cannot use: no top-corner accelerometer, a singular mass
    /// matrix, a mode of table 5.1 missing.
    #[error("{0}")]
    Configuration(String),
    /// Options that do not make a co-simulation (no floor, a floor record too short or without a
    /// positive sample period, a non-positive duration or one the floor does not cover).
    #[error("{0}")]
    Options(String),
    /// A floor record (CSV) that cannot be read or written, naming the file, row and column.
    #[error("{0}")]
    Record(String),
    /// A sweep's result table or journal that cannot be read, written or trusted, naming the
    /// file.
    #[error("{0}")]
    Sweep(String),
    /// The simulation produced a non-finite state.
    #[error("{what} diverged at t = {time_s} s")]
    Diverged {
        /// The simulation: "the co-simulation", or a study case's label.
        what: String,
        /// Time [s].
        time_s: f64,
    },
    /// An observer's own failure, which ends the run.
    #[error("observer")]
    Observer(#[source] Box<dyn std::error::Error + Send + Sync>),
}

/// A result of the engine.
pub type Result<T, E = CoSimError> = std::result::Result<T, E>;

/// The error of a configuration without the table 5.1 accelerometer.
pub fn no_top_corner() -> CoSimError {
    CoSimError::Configuration("the configuration has no `top_corner` accelerometer".into())
}

/// The error of a configuration whose mass matrix cannot be inverted.
pub fn singular_mass() -> CoSimError {
    CoSimError::Configuration("the mass matrix is singular".into())
}
