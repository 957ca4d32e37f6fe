//! What the step loop reports to besides its metrics: a run's Rerun recording ([`Recording`], an
//! [`crate::Observer`], with the `viewer` feature) and the watch over the working limits
//! ([`Limits`]).

#[cfg(feature = "viewer")]
mod recording;
#[cfg(feature = "viewer")]
pub use recording::Recording;

pub use ::plant::limits::Limits;

use crate::error::Result;
use models::suspension::Suspension;
use models::suspension::limits::Event;

/// What a running co-simulation reports to: progress, recorded frames, limit events. Every method has a
/// default that ignores the report, so an observer implements only what it needs.
pub trait Observer {
    /// Every this many steps the run builds a [`models::frame::Frame`] and calls [`Observer::frame`]
    /// (0: never, the default: no frame is built).
    fn frame_every(&self) -> usize {
        0
    }

    /// Called after step `step` (from 0) of `steps`.
    fn progress(&mut self, _step: usize, _steps: usize) {}

    /// A recorded state; an error ends the run with it.
    fn frame(&mut self, _frame: &models::frame::Frame) -> Result<()> {
        Ok(())
    }

    /// A working limit crossed for the first time (5.5.3, 5.2.1.1), as it happens; an error
    /// ends the run with it.
    fn event(&mut self, _event: &Event) -> Result<()> {
        Ok(())
    }
}

/// The observer that ignores everything.
impl Observer for () {}

/// The recording layout of a suspension (colours saturate at the largest φ_max of its dampers
/// and at the payload's weight shared by the legs).
pub fn layout(sus: &Suspension) -> Result<models::frame::RunLayout> {
    let mut phi_max: f64 = 0.0;
    for d in &sus.dampers {
        phi_max = phi_max.max(d.dataset.phi_max_a);
    }
    let floor_z = sus.dampers.iter().map(|d| d.floor_point[2]).fold(f64::INFINITY, f64::min);
    let weight = sus.payload.mass_kg * models::units::G;
    let ends = sus
        .dampers
        .iter()
        .map(|d| d.floor_point.coords)
        .chain(sus.springs.iter().map(|s| s.free_end()));
    let footprint_half_m =
        ends.fold([0.0f64; 2], |h, p| [h[0].max(p.x.abs()), h[1].max(p.y.abs())]);
    Ok(models::frame::RunLayout {
        name: sus.name.clone(),
        cabinet_size_m: sus.payload_size_m,
        cabinet_box_center_m: sus.payload_box_center_m,
        floor_z_m: if floor_z.is_finite() { floor_z } else { 0.0 },
        footprint_half_m,
        legs: sus.dampers.iter().map(|d| d.name.clone()).collect(),
        springs: sus.springs.len(),
        max_force_n: (weight / sus.dampers.len().max(1) as f64).max(1.0),
        max_current_a: phi_max,
        trail_scale: 10.0,
    })
}
