//! The co-simulation as a value, built in Rapier's builder style: a [`Scenario`] says what is
//! simulated (configuration, payload, temperatures, control law), the builder says how (plant,
//! legs, floor, step), and [`CoSim::run`] steps it, handing progress, recorded frames and limit
//! events to an [`Observer`].
//!
//! A [`Scenario`] has no study-only options (force scaling, damper or gain overrides), so a
//! co-simulation cannot be asked for them: they belong to [`crate::study::Case`], a different
//! type.

use crate::error::{CoSimError, Result};
use crate::observers::Observer;
use crate::plant::Engine;
use crate::run::{Legs, RunOutcome, Running, run};
use crate::scenario::Scenario;
use models::signals::FloorRecord;

/// Builds a [`CoSim`].
#[derive(Clone, Copy)]
pub struct CoSimBuilder<'a> {
    scenario: &'a Scenario,
    legs: Legs<'a>,
    engine: Engine,
    scene_options: scene::SceneOptions,
    floor: Option<&'a FloorRecord>,
    duration_s: Option<f64>,
}

/// A validated co-simulation: a scenario on a plant with its legs, under a floor record stepped
/// at the record's sample period.
#[derive(Clone, Copy)]
pub struct CoSim<'a> {
    scenario: &'a Scenario,
    legs: Legs<'a>,
    engine: Engine,
    scene_options: scene::SceneOptions,
    floor: &'a FloorRecord,
    steps: usize,
}

impl<'a> CoSim<'a> {
    /// A builder for `scenario`: the Rapier scene with the legs in process until told otherwise;
    /// a floor is required.
    ///
    /// ```no_run
    /// use cosim::{CoSim, Scenario};
    /// use cosim::study::Control;
    /// use models::signals::{DisturbanceKind, synthesize};
    ///
    /// let floor = synthesize(&DisturbanceKind::ColoredDelivered.spectrum(), 10.0, 1e-3, 1);
    /// let scenario = Scenario::new("pyramid", Control::Skyhook)?;
    /// let outcome = CoSim::builder(&scenario).floor(&floor).build()?.run(&mut ())?;
    /// println!("m8 = {:.3} g", outcome.metrics.shown(models::metrics::Metric::M8));
    /// # Ok::<(), cosim::CoSimError>(())
    /// ```
    pub fn builder(scenario: &'a Scenario) -> CoSimBuilder<'a> {
        CoSimBuilder {
            scenario,
            legs: Legs::InProcess,
            engine: Engine::Scene,
            scene_options: scene::SceneOptions::default(),
            floor: None,
            duration_s: None,
        }
    }

    /// The number of communication steps.
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// Runs the co-simulation, reporting to `observer`.
    pub fn run(&self, observer: &mut dyn Observer) -> Result<RunOutcome> {
        run(self.start()?, observer)
    }

    /// Starts the co-simulation for a caller that drives the loop itself: its legs loaded and
    /// its plant on the floor, ready for [`Running::step`]. [`CoSim::run`] is this, stepped to
    /// the end with an observer, to the bit.
    ///
    /// ```no_run
    /// use cosim::prelude::*;
    /// use models::signals::{DisturbanceKind, synthesize};
    ///
    /// let floor = synthesize(&DisturbanceKind::ColoredDelivered.spectrum(), 10.0, 1e-3, 1);
    /// let scenario = Scenario::new("pyramid", Control::Skyhook)?;
    /// let sim = CoSim::builder(&scenario).floor(&floor).build()?;
    /// let mut running = sim.start()?;
    /// while running.taken() < running.steps() {
    ///     let step = running.step()?;
    ///     for e in &step.events {
    ///         println!("{:.3} s: {} {}", e.time_s, e.element, e.kind);
    ///     }
    /// }
    /// println!("m8 = {:.3} g", running.finish().metrics.shown(Metric::M8));
    /// # Ok::<(), cosim::CoSimError>(())
    /// ```
    pub fn start(&self) -> Result<Running<'a>> {
        let plant = (self.engine, self.scene_options);
        Running::start(self.scenario, self.floor, self.steps, self.legs, plant)
    }
}

impl<'a> CoSimBuilder<'a> {
    /// The damper legs: FMU instances or the library in process.
    pub fn legs(mut self, legs: Legs<'a>) -> Self {
        self.legs = legs;
        self
    }

    /// The engine of the plant: the Rapier scene or the reference plant of chapter 4.
    pub fn engine(mut self, engine: Engine) -> Self {
        self.engine = engine;
        self
    }

    /// How the Rapier scene is built and integrated (default: [`scene::SceneOptions::default`];
    /// the reference plant ignores it) — e.g. the legs' formulation, for a study of it.
    pub fn scene_options(mut self, options: scene::SceneOptions) -> Self {
        self.scene_options = options;
        self
    }

    /// The floor motion; the co-simulation steps at its sample period.
    pub fn floor(mut self, floor: &'a FloorRecord) -> Self {
        self.floor = Some(floor);
        self
    }

    /// Simulated time [s] (default: the whole floor record).
    pub fn duration(mut self, duration_s: f64) -> Self {
        self.duration_s = Some(duration_s);
        self
    }

    /// Checks the options and fixes the number of steps.
    pub fn build(self) -> Result<CoSim<'a>> {
        let Some(floor) = self.floor else {
            return Err(options("a co-simulation needs a floor motion (CoSimBuilder::floor)"));
        };
        if !(floor.dt.is_finite() && floor.dt > 0.0 && floor.len() >= 2) {
            return Err(options(
                "the floor record needs a positive sample period and at least two samples",
            ));
        }
        // The record is periodic over its length (models::signals::synthesize), so the run may
        // take every one of its samples.
        let available = floor.len();
        let steps = match self.duration_s {
            None => available,
            Some(d) => {
                if !(d.is_finite() && d > 0.0) {
                    return Err(options(format!("the duration must be positive, got {d} s")));
                }
                let steps = (d / floor.dt).round() as usize;
                if steps > available {
                    return Err(options(format!(
                        "the floor record lasts {} s, shorter than the {d} s asked for",
                        available as f64 * floor.dt
                    )));
                }
                steps.max(1)
            }
        };
        Ok(CoSim {
            scenario: self.scenario,
            legs: self.legs,
            engine: self.engine,
            scene_options: self.scene_options,
            floor,
            steps,
        })
    }
}

/// An options error.
fn options(message: impl Into<String>) -> CoSimError {
    CoSimError::Options(message.into())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::Control;
    use models::signals::{DisturbanceKind, synthesize};

    /// Two paths through the one loop: `run` with an observer and `start` stepped by the caller
    /// give the same metrics and events to the bit, and a step past the end is an error.
    #[test]
    fn stepping_by_hand_is_running() {
        let floor = synthesize(&DisturbanceKind::ColoredDelivered.spectrum(), 3.0, 1e-3, 1);
        let scenario = Scenario::new("pyramid", Control::Skyhook).unwrap();
        let sim =
            CoSim::builder(&scenario).engine(Engine::Reference).floor(&floor).build().unwrap();
        let whole = sim.run(&mut ()).unwrap();
        let mut running = sim.start().unwrap();
        let mut events = Vec::new();
        while running.taken() < running.steps() {
            events.extend(running.step().unwrap().events);
        }
        assert!(running.step().is_err(), "a step past the end");
        let stepped = running.finish();
        assert_eq!(stepped.metrics, whole.metrics);
        assert_eq!(events.len(), whole.events.len());
    }
}
