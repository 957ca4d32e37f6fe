//! What the step loop reports to besides its metrics: a run's Rerun recording ([`Recording`], an
//! [`Observer`]) and the watch over the working limits ([`Limits`]).

use crate::builder::Observer;
use crate::error::Result;
use crate::plant::Plant;
use models::signals::FloorRecord;
use models::suspension::Suspension;
use models::suspension::limits::{Event, LimitMonitor, LimitSample};

/// Logs every `every`-th state of a run, and each limit event, into a Rerun recording
/// ([`viewer::RunRecorder`]).
///
/// ```no_run
/// use cosim::observers::Recording;
/// use cosim::study::Control;
/// use cosim::{CoSim, Scenario};
/// use models::signals::{DisturbanceKind, synthesize};
///
/// let floor = synthesize(&DisturbanceKind::ColoredDelivered.spectrum(), 5.0, 1e-3, 1);
/// let scenario = Scenario::new("pyramid", Control::Skyhook)?;
/// let layout = cosim::run::layout(&scenario.suspension)?;
/// let mut recorder = viewer::RunRecorder::create("run.rrd", &layout)?;
/// let sim = CoSim::builder(&scenario).floor(&floor).build()?;
/// sim.run(&mut Recording::new(&mut recorder, 10))?;
/// recorder.finish("metrics")?;
/// # Ok::<(), cosim::CoSimError>(())
/// ```
pub struct Recording<'r> {
    recorder: &'r mut viewer::RunRecorder,
    every: usize,
}

impl<'r> Recording<'r> {
    /// Records into `recorder` every `every` steps (at least 1).
    pub fn new(recorder: &'r mut viewer::RunRecorder, every: usize) -> Self {
        Self { recorder, every: every.max(1) }
    }
}

impl Observer for Recording<'_> {
    fn frame_every(&self) -> usize {
        self.every
    }

    fn frame(&mut self, frame: &viewer::Frame) -> Result<()> {
        Ok(self.recorder.log_frame(frame)?)
    }

    fn event(&mut self, event: &Event) -> Result<()> {
        Ok(self.recorder.log_event(event.time_s, &event.element, &event.kind)?)
    }
}

/// Watches a plant's working limits after every step — the damper end stops (5.2.1.1), the
/// spring deflection and the CG perimeter (5.5.3) — and keeps the events; the loop hands each
/// new one to the run's [`Observer`].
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

    /// The events, in order of occurrence.
    pub fn into_events(self) -> Vec<Event> {
        self.monitor.into_events()
    }
}
