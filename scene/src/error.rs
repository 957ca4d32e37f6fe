//! Errors building a scene.

/// A suspension that cannot be built into a scene; the message names the element.
#[derive(Debug, thiserror::Error)]
pub enum SceneError {
    /// A body or link with a mass that is not positive and finite.
    #[error("{element}: mass must be positive and finite, got {mass_kg} kg")]
    Mass {
        /// The element (cabinet, or a leg's link).
        element: String,
        /// The offending mass.
        mass_kg: f64,
    },
    /// A damper leg whose two attachments coincide.
    #[error("damper leg `{leg}`: zero-length leg (floor and cabinet attachments coincide)")]
    ZeroLengthLeg {
        /// The leg.
        leg: String,
    },
    /// An element whose geometry or parameters are unusable.
    #[error("{element}: {message}")]
    Invalid {
        /// The element.
        element: String,
        /// What is wrong.
        message: String,
    },
    /// The static equilibrium cannot be reached by preloading the springs.
    #[error("static equilibrium: {0}")]
    Equilibrium(String),
    /// A step produced a non-finite state.
    #[error("the scene diverged at t = {time_s} s ({what})")]
    Diverged {
        /// Time [s].
        time_s: f64,
        /// What became non-finite.
        what: String,
    },
}
