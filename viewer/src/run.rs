//! The recording of one co-simulation run: the 3D scene (floor slab, cabinet box, dampers as
//! cylinder and rod capsules and axis lines coloured by current, springs coloured by force, leg
//! labels, damper force arrows, the top-corner trail), limit events as a text log and 3D markers,
//! time series (top-corner accelerations, strokes, forces, currents), all on the `sim_time`
//! timeline; static PSD and m̂-radar plots and the metrics as markdown; and a default blueprint,
//! with a camera that frames cabinet and legs, that arranges them.

use crate::blueprint::{Eye, Layout, Node, TimePanel, View};
use crate::{ViewerError, open, paths, rerun_err};
use columns::{CYLINDER_RADIUS_M, Columns, ROD_RADIUS_M, f32s};
use models::frame::{Frame, RunLayout};
use re_sdk::{RecordingStream, RecordingStreamError};
use re_sdk_types::archetypes::{
    Boxes3D, Capsules3D, LineStrips3D, Points3D, SeriesLines, ViewCoordinates,
};
use re_sdk_types::blueprint::components::ContainerKind;
use re_sdk_types::components::FillMode;
use std::path::{Path, PathBuf};
use std::sync::mpsc;
use std::thread::JoinHandle;

mod columns;

/// Centre and size of the box that holds the cabinet, the legs and the floor slab at rest [m].
fn scene_extent(layout: &RunLayout) -> ([f64; 3], [f64; 3]) {
    let (c, s) = (layout.cabinet_box_center_m, layout.cabinet_size_m);
    let top = c[2] + s[2] / 2.0;
    let half = [
        (s[0] / 2.0).max(layout.footprint_half_m[0]),
        (s[1] / 2.0).max(layout.footprint_half_m[1]),
    ];
    let center = [c[0], c[1], 0.5 * (layout.floor_z_m + top)];
    (center, [2.0 * half[0], 2.0 * half[1], top - layout.floor_z_m])
}

/// The default blueprint of a run: the 3D scene, its camera framing cabinet and legs, beside the
/// time series, the limit events and the metrics.
fn blueprint(layout: &RunLayout) -> Layout {
    let (center, size) = scene_extent(layout);
    let scene =
        View::new("3D", format!("{}: suspension", layout.name), format!("/{}", paths::WORLD))
            .with_eye(Eye::framing(center, size));
    let view = |class, title: &str, origin: &str| {
        Node::View(View::new(class, title, format!("/{origin}")))
    };
    let psd = View::new(
        "2D",
        "PSD [(m/s²)²/Hz] over 0.2–20 Hz: x red, y green, z blue; top corner thick, floor thin; bands of m1–m7",
        format!("/{}", paths::SPECTRA),
    );
    let radar = View::new(
        "2D",
        "m̂ per band (6.4) relative to a rigid mount (grey circle)",
        format!("/{}", paths::RADAR),
    );
    let plots = Node::Container {
        kind: ContainerKind::Horizontal,
        children: vec![Node::View(psd), Node::View(radar)],
        column_shares: Some(vec![3.0, 1.0]),
        row_shares: None,
        grid_columns: None,
    };
    let left = Node::Container {
        kind: ContainerKind::Vertical,
        children: vec![Node::View(scene), plots],
        column_shares: None,
        row_shares: Some(vec![2.0, 1.0]),
        grid_columns: None,
    };
    let side = Node::container(
        ContainerKind::Vertical,
        vec![
            view("TimeSeries", "Top-corner acceleration [m/s²]", paths::ACCEL),
            view("TimeSeries", "Damper stroke from mid-stroke [m]", paths::STROKE),
            view("TimeSeries", "Damper force [N]", paths::FORCE),
            view("TimeSeries", "Coil current [A]", paths::CURRENT),
            view("TextLog", "Limit events (5.5.3)", paths::EVENTS),
            view("TextDocument", "Metrics (table 5.1)", paths::METRICS),
        ],
    );
    Layout {
        root: Node::Container {
            kind: ContainerKind::Horizontal,
            children: vec![left, side],
            column_shares: Some(vec![3.0, 2.0]),
            row_shares: None,
            grid_columns: None,
        },
        time_panel: TimePanel { timeline: paths::SIM_TIME, looping: false, fps: None },
    }
}

/// Logs the static parts of the 3D scene: axes, cabinet box, floor slab, line widths and labels
/// of the legs, springs and top-corner trail.
fn log_static_scene(
    rec: &RecordingStream,
    err: &impl Fn(RecordingStreamError) -> ViewerError,
    layout: &RunLayout,
) -> Result<(), ViewerError> {
    rec.log_static(paths::WORLD, &ViewCoordinates::RIGHT_HAND_Z_UP()).map_err(err)?;
    let half = layout.cabinet_size_m.map(|s| (s / 2.0) as f32);
    rec.log_static(
        paths::CABINET_BOX,
        &Boxes3D::from_centers_and_half_sizes([f32s(layout.cabinet_box_center_m)], [half])
            .with_colors([[170u8, 180, 200, 255]])
            .with_labels([layout.name.clone()]),
    )
    .map_err(err)?;
    // The slab covers the footprint with a margin, never less than the cabinet's plan.
    let slab: [f32; 2] = std::array::from_fn(|k| {
        (layout.footprint_half_m[k].max(layout.cabinet_size_m[k] / 2.0) + 0.25) as f32
    });
    rec.log_static(
        format!("{}/slab", paths::FLOOR),
        &Boxes3D::from_centers_and_half_sizes(
            [[0.0f32, 0.0, layout.floor_z_m as f32 - 0.025]],
            [[slab[0], slab[1], 0.025]],
        )
        .with_colors([[90u8, 90, 90, 255]])
        .with_fill_mode(FillMode::Solid),
    )
    .map_err(err)?;
    rec.log_static(paths::LEGS, &LineStrips3D::update_fields().with_radii([0.006f32]))
        .map_err(err)?;
    rec.log_static(paths::CYLINDERS, &Capsules3D::update_fields().with_radii([CYLINDER_RADIUS_M]))
        .map_err(err)?;
    rec.log_static(
        paths::RODS,
        &Capsules3D::update_fields()
            .with_radii([ROD_RADIUS_M])
            .with_colors([[200u8, 200, 205, 255]]),
    )
    .map_err(err)?;
    rec.log_static(
        paths::LEG_LABELS,
        &Points3D::update_fields().with_radii([0.01f32]).with_labels(layout.legs.iter().cloned()),
    )
    .map_err(err)?;
    // Thick enough to read as the 5.68 in coil (5.5.3), coloured by force.
    rec.log_static(paths::SPRINGS, &LineStrips3D::update_fields().with_radii([0.05f32]))
        .map_err(err)?;
    rec.log_static(
        paths::TRAIL,
        &LineStrips3D::update_fields()
            .with_colors([[250u8, 200, 40, 255]])
            .with_labels([format!("top corner ×{}", layout.trail_scale)]),
    )
    .map_err(err)?;
    Ok(())
}

/// Logs the names and colours of the time series: the top-corner accelerations and each leg's
/// stroke, force and current.
fn log_series_styles(
    rec: &RecordingStream,
    err: &impl Fn(RecordingStreamError) -> ViewerError,
    layout: &RunLayout,
) -> Result<(), ViewerError> {
    let series = |entity: String, name: &str, rgb: [u8; 3]| {
        rec.log_static(entity, &SeriesLines::new().with_names([name]).with_colors([rgb]))
    };
    for (k, axis) in ["x", "y", "z"].iter().enumerate() {
        let rgb = [[220, 60, 60], [60, 170, 60], [60, 90, 220]][k];
        series(format!("{}/{axis}", paths::ACCEL), &format!("a_{axis} [m/s²]"), rgb)
            .map_err(err)?;
    }
    for (i, leg) in layout.legs.iter().enumerate() {
        let rgb = [
            [230, 120, 30],
            [40, 150, 200],
            [150, 80, 200],
            [90, 170, 70],
            [200, 60, 120],
            [120, 120, 40],
        ][i % 6];
        for (root, unit) in [(paths::STROKE, "m"), (paths::FORCE, "N"), (paths::CURRENT, "A")] {
            series(format!("{root}/{leg}"), &format!("{leg} [{unit}]"), rgb).map_err(err)?;
        }
    }
    Ok(())
}

/// Frames handed to the writer at a time (2.5 s at the default 100 frames per second): each
/// hand-over may wake the writer, which costs more than copying a frame.
const HAND_OVER_FRAMES: usize = 250;

/// What the recorder hands its writer thread, in the order of the run.
enum Message {
    Frames(Vec<Frame>),
    Event { time_s: f64, element: String, kind: String },
    Spectra(Box<crate::Spectra>),
    Radar { areas_hz: [f64; 7], rigid_hz: [f64; 7] },
}

/// Writes a run's recording from a thread of its own: the stepping thread hands the frames over
/// as copies, and the writer gathers them into columns and sends them to the Rerun SDK in
/// chunks as the run goes (whose encoding and writing then run beside the simulation rather than
/// after it), and closes the file when the recording is finished.
pub struct RunRecorder {
    path: PathBuf,
    layout: RunLayout,
    frames: usize,
    /// Frames not yet handed over.
    batch: Vec<Frame>,
    to_writer: Option<mpsc::Sender<Message>>,
    writer: Option<JoinHandle<Result<Columns, ViewerError>>>,
}

impl RunRecorder {
    /// Creates the recording at `path` (written as `path.partial` until [`RunRecorder::finish`]),
    /// logs the static parts — axes, floor slab, cabinet box, line widths, labels, series
    /// styles — and starts its writer thread.
    pub fn create(path: impl AsRef<Path>, layout: &RunLayout) -> Result<Self, ViewerError> {
        let path = path.as_ref().to_path_buf();
        let (rec, partial) = open(&path, "mrsim", &blueprint(layout))?;
        let err = rerun_err(&path);
        log_static_scene(&rec, &err, layout)?;
        log_series_styles(&rec, &err, layout)?;
        let columns = Columns::new(rec, path.clone(), partial, layout);
        let (to_writer, inbox) = mpsc::channel();
        let writer = std::thread::Builder::new()
            .name("rrd writer".into())
            .spawn(move || write_messages(columns, inbox))
            .map_err(|e| ViewerError::Rerun {
                path: path.display().to_string(),
                message: format!("cannot start the recording's writer thread: {e}"),
            })?;
        Ok(Self {
            path,
            layout: layout.clone(),
            frames: 0,
            batch: Vec::with_capacity(HAND_OVER_FRAMES),
            to_writer: Some(to_writer),
            writer: Some(writer),
        })
    }

    /// Adds one frame at its simulation time. Every frame must have the layout's legs and
    /// springs.
    pub fn log_frame(&mut self, f: &Frame) -> Result<(), ViewerError> {
        let l = &self.layout;
        if f.legs.len() != l.legs.len() || f.springs.len() != l.springs {
            return Err(self.error(format!(
                "a frame with {} legs and {} springs in a layout of {} and {}",
                f.legs.len(),
                f.springs.len(),
                l.legs.len(),
                l.springs
            )));
        }
        self.frames += 1;
        self.batch.push(f.clone());
        if self.batch.len() < HAND_OVER_FRAMES { Ok(()) } else { self.hand_over_frames() }
    }

    /// Frames logged so far.
    pub fn frames(&self) -> usize {
        self.frames
    }

    /// Logs a limit event at `time_s`: a warning in the events log, and a marker where it
    /// happened — the leg's pin, the spring's seat, or the cabinet's centre — in the frame last
    /// logged (the first event of an element only; later ones go to the log alone).
    pub fn log_event(&mut self, time_s: f64, element: &str, kind: &str) -> Result<(), ViewerError> {
        self.hand_over_frames()?;
        let (element, kind) = (element.to_string(), kind.to_string());
        self.hand_over(Message::Event { time_s, element, kind })
    }

    /// Logs the run's spectra: the top-corner and floor PSDs per axis with the bands of m1–m7.
    pub fn log_spectra(&mut self, spectra: &crate::Spectra) -> Result<(), ViewerError> {
        self.hand_over_frames()?;
        self.hand_over(Message::Spectra(Box::new(spectra.clone())))
    }

    /// Logs the radar of the pseudo-transmissibility areas m̂1–m̂7 (6.4) [Hz], relative to a
    /// rigid mount's areas `rigid_hz`.
    pub fn log_radar(
        &mut self,
        areas_hz: &[f64; 7],
        rigid_hz: &[f64; 7],
    ) -> Result<(), ViewerError> {
        self.hand_over_frames()?;
        self.hand_over(Message::Radar { areas_hz: *areas_hz, rigid_hz: *rigid_hz })
    }

    /// Waits for the writer to have sent every frame and message, then logs the metrics
    /// document and closes the file, moving it into place; on an error (the writer's first, if
    /// it failed earlier) the partial file is deleted.
    pub fn finish(mut self, metrics_markdown: &str) -> Result<PathBuf, ViewerError> {
        self.hand_over_frames()?;
        self.join()?.finish(metrics_markdown)
    }

    /// Gives up on the recording: stops the writer and deletes the partial file.
    pub fn abandon(mut self) {
        if let Ok(columns) = self.join() {
            columns.abandon();
        }
    }

    fn error(&self, message: String) -> ViewerError {
        ViewerError::Rerun { path: self.path.display().to_string(), message }
    }

    /// Hands the batch of frames over (before any other message, which must follow them).
    fn hand_over_frames(&mut self) -> Result<(), ViewerError> {
        if self.batch.is_empty() {
            return Ok(());
        }
        let batch = std::mem::replace(&mut self.batch, Vec::with_capacity(HAND_OVER_FRAMES));
        self.hand_over(Message::Frames(batch))
    }

    /// Hands `message` to the writer. A writer that failed drains its inbox, so this fails only
    /// once the writer thread is gone; the writer's own error comes with [`RunRecorder::finish`].
    fn hand_over(&self, message: Message) -> Result<(), ViewerError> {
        match &self.to_writer {
            Some(tx) if tx.send(message).is_ok() => Ok(()),
            _ => Err(self.error("the recording's writer thread has ended".into())),
        }
    }

    /// Closes the writer's inbox and waits for it: the columns with every message sent, or the
    /// writer's first error (its partial file then deleted).
    fn join(&mut self) -> Result<Columns, ViewerError> {
        self.to_writer = None;
        let writer =
            self.writer.take().ok_or_else(|| self.error("the recording was closed".into()))?;
        writer.join().map_err(|_| self.error("the recording's writer thread panicked".into()))?
    }
}

impl Drop for RunRecorder {
    /// A recorder dropped unfinished stops its writer, which leaves the partial file behind as
    /// a dropped recording stream does.
    fn drop(&mut self) {
        self.to_writer = None;
        if let Some(writer) = self.writer.take() {
            let _ = writer.join();
        }
    }
}

/// The writer thread: every message in order, until the recorder closes the inbox. On the first
/// error the partial file is deleted and the rest of the messages drained unsent, so that the
/// stepping thread never waits on a failed writer; the error is the writer's result.
fn write_messages(
    mut columns: Columns,
    inbox: mpsc::Receiver<Message>,
) -> Result<Columns, ViewerError> {
    for message in inbox.iter() {
        let written = match message {
            Message::Frames(frames) => frames.iter().try_for_each(|f| columns.add_frame(f)),
            Message::Event { time_s, element, kind } => columns.log_event(time_s, &element, &kind),
            Message::Spectra(s) => columns.log_spectra(&s),
            Message::Radar { areas_hz, rigid_hz } => columns.log_radar(&areas_hz, &rigid_hz),
        };
        if let Err(e) = written {
            columns.abandon();
            inbox.iter().for_each(drop);
            return Err(e);
        }
    }
    Ok(columns)
}
