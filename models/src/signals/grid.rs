//! A floor's time grid and scale, checked once: the one constructor that the command line, the
//! scenario files, the sweep's cases and the plant FMU's parameters all go through, so that a
//! floor is bounded the same way wherever it enters.

use super::record::{MIN_SPAN_S, RecordError, grid_samples};

/// The largest floor and communication step [s]: 20 samples a second still resolve the 10 Hz
/// top of table 5.1's bands.
pub const MAX_STEP_S: f64 = 0.05;

/// What is wrong with a floor's grid or scale; each message names the quantity, its value and
/// its bound (the caller names the option or key it came from).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FloorGridError {
    /// A step outside (0, [`MAX_STEP_S`]].
    #[error("the step {0:?} s must lie in (0, {MAX_STEP_S}] s")]
    Step(f64),
    /// A duration under [`MIN_SPAN_S`] or not finite.
    #[error("the duration {0:?} s must be a finite time of at least {MIN_SPAN_S} s")]
    Duration(f64),
    /// A scale that is not a positive finite factor.
    #[error("the floor scale {0:?} must be a positive finite factor")]
    Scale(f64),
    /// More samples than a floor may have.
    #[error(transparent)]
    Length(#[from] RecordError),
}

/// A floor's duration, step and scale, checked: the duration at least [`MIN_SPAN_S`], the step
/// in (0, [`MAX_STEP_S`]], at most [`super::MAX_SAMPLES`] samples, the scale positive and finite.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FloorGrid {
    duration_s: f64,
    dt_s: f64,
    scale: f64,
}

/// Checks a step on its own (a measured record's, whose duration is its own).
pub fn check_step(dt_s: f64) -> Result<f64, FloorGridError> {
    if dt_s.is_finite() && dt_s > 0.0 && dt_s <= MAX_STEP_S {
        Ok(dt_s)
    } else {
        Err(FloorGridError::Step(dt_s))
    }
}

/// Checks a scale on its own.
pub fn check_scale(scale: f64) -> Result<f64, FloorGridError> {
    if scale.is_finite() && scale > 0.0 { Ok(scale) } else { Err(FloorGridError::Scale(scale)) }
}

impl FloorGrid {
    /// The grid of a floor of `duration_s` at step `dt_s`, scaled by `scale`.
    pub fn new(duration_s: f64, dt_s: f64, scale: f64) -> Result<Self, FloorGridError> {
        check_step(dt_s)?;
        check_scale(scale)?;
        if !(duration_s.is_finite() && duration_s >= MIN_SPAN_S) {
            return Err(FloorGridError::Duration(duration_s));
        }
        grid_samples(duration_s, dt_s)?;
        Ok(Self { duration_s, dt_s, scale })
    }

    /// The duration [s].
    pub fn duration_s(&self) -> f64 {
        self.duration_s
    }

    /// The step [s].
    pub fn dt_s(&self) -> f64 {
        self.dt_s
    }

    /// The scale.
    pub fn scale(&self) -> f64 {
        self.scale
    }
}
