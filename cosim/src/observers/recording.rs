//! A run's Rerun recording as an [`Observer`] (the `viewer` feature).

use super::Observer;
use crate::error::Result;
use models::suspension::limits::Event;

/// Logs every `every`-th state of a run, and each limit event, into a Rerun recording
/// ([`viewer::RunRecorder`]).
///
/// ```no_run
/// use cosim::observers::Recording;
/// use cosim::{CoSim, Control, Scenario};
/// use models::signals::{DisturbanceKind, synthesize};
///
/// let floor = synthesize(&DisturbanceKind::ColoredDelivered.spectrum(), 5.0, 1e-3, 1);
/// let scenario = Scenario::new("pyramid", Control::Skyhook)?;
/// let layout = cosim::observers::layout(&scenario.suspension)?;
/// let mut recorder = viewer::RunRecorder::create("run.rrd", &layout)?;
/// let sim = CoSim::builder(&scenario).floor(&floor).build()?;
/// sim.run(&mut Recording::new(&mut recorder, 10))?;
/// recorder.finish("metrics")?;
/// # Ok::<(), Box<dyn std::error::Error>>(())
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

    fn frame(&mut self, frame: &models::frame::Frame) -> Result<()> {
        self.recorder.log_frame(frame).map_err(viewer_error)
    }

    fn event(&mut self, event: &Event) -> Result<()> {
        self.recorder.log_event(event.time_s, &event.element, &event.kind).map_err(viewer_error)
    }
}

/// A recording failure as the engine's error.
fn viewer_error(e: viewer::ViewerError) -> crate::CoSimError {
    crate::CoSimError::Viewer(Box::new(e))
}
