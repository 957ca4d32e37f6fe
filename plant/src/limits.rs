//! The watch over a plant's working limits after every step.

use crate::engine::Plant;
use models::signals::FloorRecord;
use models::suspension::Suspension;
use models::suspension::limits::{Event, LimitMonitor, LimitSample};

/// Watches a plant's working limits after every step — the damper end stops (5.2.1.1), the
/// spring deflection and the CG perimeter (5.5.3) — and keeps the events; the loop hands each
/// new one to the run's observer.
#[derive(Debug, Clone)]
pub struct Limits {
    monitor: LimitMonitor,
    sample: LimitSample,
}

impl Limits {
    /// The watch over `sus`'s limits.
    pub fn new(sus: &Suspension) -> Self {
        Self { monitor: LimitMonitor::new(sus), sample: LimitSample::default() }
    }

    /// Checks `plant` after a step; returns the limits crossed for the first time.
    pub fn check(&mut self, plant: &dyn Plant, floor: &FloorRecord) -> &[Event] {
        let before = self.monitor.events().len();
        plant.limit_sample(floor, &mut self.sample);
        self.monitor.check(plant.time(), &self.sample.reading());
        &self.monitor.events()[before..]
    }

    /// The events so far, in order of occurrence.
    pub fn events(&self) -> &[Event] {
        self.monitor.events()
    }

    /// Replaces the events by a saved state's ([`LimitMonitor::set_events`]).
    pub fn set_events(&mut self, events: Vec<Event>) -> Result<(), String> {
        self.monitor.set_events(events)
    }

    /// The events, in order of occurrence.
    pub fn into_events(self) -> Vec<Event> {
        self.monitor.into_events()
    }
}
