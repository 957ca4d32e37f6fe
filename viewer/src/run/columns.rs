//! The frames of a run as Rerun columns: gathered on the recording's writer thread and sent in
//! chunks as the run goes, then closed with the metrics document.

use crate::{ViewerError, color, commit, paths, rerun_err};
use models::frame::{Frame, RunLayout};
use re_sdk::RecordingStream;
use re_sdk::log::TimeColumn;
use re_sdk_types::SerializationResult;
use re_sdk_types::archetypes::{
    Arrows3D, Capsules3D, LineStrips3D, Points3D, Scalars, TextDocument, TextLog, Transform3D,
};
use re_sdk_types::components::TextLogLevel;
use re_sdk_types::datatypes::Quaternion;
use std::path::PathBuf;

pub(super) fn f32s(v: [f64; 3]) -> [f32; 3] {
    v.map(|x| x as f32)
}

/// The distance between two points [m].
fn distance(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

/// The frames of a run as columns, on the recording's writer thread: kept as they come and sent
/// every [`FLUSH_FRAMES`] frames, and at the end, as one chunk per entity — not one log call per
/// entity and frame.
pub(super) struct Columns {
    rec: RecordingStream,
    /// Frames sent so far.
    flushed: usize,
    path: PathBuf,
    partial: PathBuf,
    layout: RunLayout,
    corner_rest: Option<[f64; 3]>,
    times: Vec<f64>,
    cabinet: (Vec<[f32; 3]>, Vec<[f32; 4]>),
    floor: Vec<[f32; 3]>,
    legs: (Vec<[[f32; 3]; 2]>, Vec<[u8; 4]>),
    /// Each leg's length at rest (from the first frame) [m].
    leg_rest_m: Vec<f64>,
    cylinders: Vec<Capsule>,
    rods: Vec<Capsule>,
    pins: Vec<[f32; 3]>,
    /// Elements that have an event marker already.
    marked: Vec<String>,
    force_arrows: Vec<[f32; 3]>,
    force_origins: Vec<[f32; 3]>,
    force_colors: Vec<[u8; 4]>,
    springs: (Vec<[[f32; 3]; 2]>, Vec<[u8; 4]>),
    /// The magnified top-corner position of every frame; each frame shows the last TRAIL_FRAMES.
    trail: Vec<[f32; 3]>,
    accel: [Vec<f64>; 3],
    stroke: Vec<Vec<f64>>,
    force: Vec<Vec<f64>>,
    current: Vec<Vec<f64>>,
}

/// Frames of trail kept (1 s at the default 100 frames per second).
const TRAIL_FRAMES: usize = 100;

/// Frames gathered before they are sent (10 s at the default 100 frames per second): the
/// Rerun SDK encodes and writes them while the run goes on, not all after it.
const FLUSH_FRAMES: usize = 1000;

/// Radius of a damper's cylinder as drawn [m].
pub(super) const CYLINDER_RADIUS_M: f32 = 0.035;
/// Radius of a damper's rod as drawn [m].
pub(super) const ROD_RADIUS_M: f32 = 0.015;
/// Length of the cylinder and of the rod as fractions of the leg's length at rest: they
/// overlap, and the overlap grows as the damper compresses.
const BARREL_FRACTION: f64 = 0.6;

/// One capsule as Rerun places it: its length along +Z, its start, and the rotation taking +Z
/// onto its axis (quaternion x, y, z, w).
type Capsule = (f32, [f32; 3], [f32; 4]);

/// The capsule of `length` from `start` along the unit vector `u`.
fn capsule(start: [f64; 3], u: [f64; 3], length: f64) -> Capsule {
    // The shortest rotation from +Z to u: axis z × u, half-angle form.
    let q = [-u[1], u[0], 0.0, 1.0 + u[2]];
    let n = (q[0] * q[0] + q[1] * q[1] + q[3] * q[3]).sqrt();
    let q = if n < 1e-9 { [1.0, 0.0, 0.0, 0.0] } else { q.map(|c| c / n) };
    (length as f32, f32s(start), q.map(|c| c as f32))
}

impl Columns {
    /// The columns of a recording `rec` being written to `partial`, to be moved to `path`.
    pub(super) fn new(
        rec: RecordingStream,
        path: PathBuf,
        partial: PathBuf,
        layout: &RunLayout,
    ) -> Self {
        let n = layout.legs.len();
        Self {
            rec,
            flushed: 0,
            path,
            partial,
            layout: layout.clone(),
            corner_rest: None,
            times: Vec::new(),
            cabinet: Default::default(),
            floor: Vec::new(),
            legs: Default::default(),
            leg_rest_m: Vec::new(),
            cylinders: Vec::new(),
            rods: Vec::new(),
            pins: Vec::new(),
            marked: Vec::new(),
            force_arrows: Vec::new(),
            force_origins: Vec::new(),
            force_colors: Vec::new(),
            springs: Default::default(),
            trail: Vec::new(),
            accel: Default::default(),
            stroke: vec![Vec::new(); n],
            force: vec![Vec::new(); n],
            current: vec![Vec::new(); n],
        }
    }

    /// Adds one frame (checked by the recorder against the layout), and sends the frames
    /// gathered once there are [`FLUSH_FRAMES`] of them.
    pub(super) fn add_frame(&mut self, f: &Frame) -> Result<(), ViewerError> {
        self.push_frame(f);
        if self.times.len() - self.flushed >= FLUSH_FRAMES { self.flush() } else { Ok(()) }
    }

    fn push_frame(&mut self, f: &Frame) {
        let l = &self.layout;
        self.times.push(f.time_s.max(0.0));
        self.cabinet.0.push(f32s(f.cabinet_translation_m));
        self.cabinet.1.push(f.cabinet_quaternion_xyzw.map(|x| x as f32));
        self.floor.push(f32s(f.floor_offset_m));
        if self.leg_rest_m.is_empty() {
            self.leg_rest_m = f.legs.iter().map(|leg| distance(leg.pivot_m, leg.pin_m)).collect();
        }
        for (i, leg) in f.legs.iter().enumerate() {
            self.legs.0.push([f32s(leg.pivot_m), f32s(leg.pin_m)]);
            self.legs.1.push(color::current(leg.current_a, l.max_current_a));
            // 0.25 m of arrow per max_force of push on the cabinet, along the leg.
            let d: [f64; 3] = std::array::from_fn(|k| leg.pin_m[k] - leg.pivot_m[k]);
            let n = distance(leg.pivot_m, leg.pin_m).max(1e-12);
            let u = d.map(|c| c / n);
            let barrel = BARREL_FRACTION * self.leg_rest_m[i];
            self.cylinders.push(capsule(leg.pivot_m, u, barrel));
            let rod_start: [f64; 3] = std::array::from_fn(|k| leg.pin_m[k] - u[k] * barrel);
            self.rods.push(capsule(rod_start, u, barrel));
            self.pins.push(f32s(leg.pin_m));
            let scale = 0.25 * leg.force_n / l.max_force_n.max(1e-9) / n;
            self.force_arrows.push(f32s(d.map(|c| c * scale)));
            self.force_origins.push(f32s(leg.pin_m));
            self.force_colors.push(color::force(leg.force_n, l.max_force_n));
        }
        for s in &f.springs {
            self.springs.0.push([f32s(s.free_end_m), f32s(s.seat_m)]);
            self.springs.1.push(color::force(s.force_n, 2.0 * l.max_force_n));
        }
        let rest = *self.corner_rest.get_or_insert(f.corner_m);
        let shown: [f32; 3] =
            std::array::from_fn(|k| (rest[k] + l.trail_scale * (f.corner_m[k] - rest[k])) as f32);
        self.trail.push(shown);
        for k in 0..3 {
            self.accel[k].push(f.corner_accel_mps2[k]);
        }
        for (i, leg) in f.legs.iter().enumerate() {
            self.stroke[i].push(leg.stroke_m);
            self.force[i].push(leg.force_n);
            self.current[i].push(leg.current_a);
        }
    }

    fn send<I>(
        &self,
        time: &TimeColumn,
        entity: &str,
        columns: SerializationResult<I>,
    ) -> Result<(), ViewerError>
    where
        I: IntoIterator<Item = re_sdk_types::SerializedComponentColumn>,
    {
        let shown = self.path.display().to_string();
        let columns = columns
            .map_err(|e| ViewerError::Rerun { path: shown.clone(), message: e.to_string() })?;
        self.rec.send_columns(entity, [time.clone()], columns).map_err(rerun_err(&self.path))
    }

    /// Gives up on the recording: closes it and deletes the partial file.
    pub(super) fn abandon(self) {
        drop(self.rec);
        let _ = std::fs::remove_file(&self.partial);
    }

    /// Sends the frames not yet sent, logs the metrics document and closes the file, moving it
    /// into place; on an error the partial file is deleted.
    pub(super) fn finish(mut self, metrics_markdown: &str) -> Result<PathBuf, ViewerError> {
        let partial = self.partial.clone();
        let result = self.flush().and_then(|()| self.close(metrics_markdown));
        if result.is_err() {
            let _ = std::fs::remove_file(&partial);
        }
        result
    }

    /// Sends the legs' columns of frames `from..` (`frames` of them): axes, cylinders, rods and
    /// labels.
    fn send_legs(&self, time: &TimeColumn, from: usize, frames: usize) -> Result<(), ViewerError> {
        let legs = self.layout.legs.len();
        let per_frame = || std::iter::repeat_n(legs, frames);
        let at = from * legs;
        let colors = &self.legs.1[at..];
        self.send(
            time,
            paths::LEGS,
            LineStrips3D::new(self.legs.0[at..].iter().copied())
                .with_colors(colors.iter().copied())
                .columns(per_frame()),
        )?;
        let capsules = |c: &[Capsule]| {
            Capsules3D::update_fields()
                .with_lengths(c.iter().map(|c| c.0))
                .with_translations(c.iter().map(|c| c.1))
                .with_quaternions(c.iter().map(|c| Quaternion::from_xyzw(c.2)))
        };
        let cylinders = capsules(&self.cylinders[at..]).with_colors(colors.iter().copied());
        self.send(time, paths::CYLINDERS, cylinders.columns(per_frame()))?;
        self.send(time, paths::RODS, capsules(&self.rods[at..]).columns(per_frame()))?;
        let labels = Points3D::update_fields().with_positions(self.pins[at..].iter().copied());
        self.send(time, paths::LEG_LABELS, labels.columns(per_frame()))
    }

    /// Logs a limit event at `time_s`: a warning in the events log, and a marker where it
    /// happened — the leg's pin, the spring's seat, or the cabinet's centre — in the frame last
    /// logged (the first event of an element only; later ones go to the log alone).
    pub(super) fn log_event(
        &mut self,
        time_s: f64,
        element: &str,
        kind: &str,
    ) -> Result<(), ViewerError> {
        let err = rerun_err(&self.path);
        self.rec.set_duration_secs(paths::SIM_TIME, time_s.max(0.0));
        let text = TextLog::new(format!("{element}: {kind}")).with_level(TextLogLevel::WARN);
        self.rec.log(paths::EVENTS, &text).map_err(&err)?;
        if self.marked.iter().any(|m| m == element) {
            return Ok(());
        }
        let Some(at) = self.element_position(element) else { return Ok(()) };
        self.marked.push(element.to_string());
        let mark = Points3D::new([at])
            .with_radii([0.06f32])
            .with_colors([[235u8, 30, 30, 255]])
            .with_labels([format!("{element} ({time_s:.2} s)")]);
        self.rec.log(format!("{}/{element}", paths::EVENT_MARKS), &mark).map_err(&err)
    }

    /// Logs the run's spectra: the top-corner and floor PSDs per axis with the bands of m1–m7.
    pub(super) fn log_spectra(&self, spectra: &crate::Spectra) -> Result<(), ViewerError> {
        crate::spectra::log_spectra(&self.rec, &rerun_err(&self.path), spectra)
    }

    /// Logs the radar of the pseudo-transmissibility areas m̂1–m̂7 (6.4) [Hz], relative to a
    /// rigid mount's areas `rigid_hz`.
    pub(super) fn log_radar(
        &self,
        areas_hz: &[f64; 7],
        rigid_hz: &[f64; 7],
    ) -> Result<(), ViewerError> {
        crate::spectra::log_radar(&self.rec, &rerun_err(&self.path), areas_hz, rigid_hz)
    }

    /// Where `element` (a leg, `springN`, or `cabinet`) is in the frame last logged.
    fn element_position(&self, element: &str) -> Option<[f32; 3]> {
        let (legs, springs) = (self.layout.legs.len(), self.layout.springs);
        if let Some(i) = self.layout.legs.iter().position(|l| l == element) {
            let start = self.pins.len().checked_sub(legs)?;
            return self.pins.get(start + i).copied();
        }
        if let Some(j) = element.strip_prefix("spring").and_then(|n| n.parse::<usize>().ok()) {
            let start = self.springs.0.len().checked_sub(springs)?;
            return self.springs.0.get(start + j.checked_sub(1)?).map(|s| s[1]);
        }
        let origin = self.cabinet.0.last()?;
        let c = self.layout.cabinet_box_center_m;
        Some(std::array::from_fn(|k| origin[k] + c[k] as f32))
    }

    /// Sends the frames gathered since the last flush as columns, one chunk per entity.
    fn flush(&mut self) -> Result<(), ViewerError> {
        let (from, to) = (self.flushed, self.times.len());
        if from == to {
            return Ok(());
        }
        let frames = to - from;
        let time =
            TimeColumn::new_duration_secs(paths::SIM_TIME, self.times[from..].iter().copied());
        let per_frame = |n: usize| std::iter::repeat_n(n, frames);
        let (legs, springs) = (self.layout.legs.len(), self.layout.springs);
        self.send(
            &time,
            paths::CABINET,
            Transform3D::update_fields()
                .with_many_translation(self.cabinet.0[from..].iter().copied())
                .with_many_quaternion(
                    self.cabinet.1[from..].iter().map(|q| Quaternion::from_xyzw(*q)),
                )
                .columns_of_unit_batches(),
        )?;
        self.send(
            &time,
            paths::FLOOR,
            Transform3D::update_fields()
                .with_many_translation(self.floor[from..].iter().copied())
                .columns_of_unit_batches(),
        )?;
        self.send_legs(&time, from, frames)?;
        self.send(
            &time,
            paths::FORCES,
            Arrows3D::from_vectors(self.force_arrows[from * legs..].iter().copied())
                .with_origins(self.force_origins[from * legs..].iter().copied())
                .with_colors(self.force_colors[from * legs..].iter().copied())
                .columns(per_frame(legs)),
        )?;
        self.send(
            &time,
            paths::SPRINGS,
            LineStrips3D::new(self.springs.0[from * springs..].iter().copied())
                .with_colors(self.springs.1[from * springs..].iter().copied())
                .columns(per_frame(springs)),
        )?;
        self.send(
            &time,
            paths::TRAIL,
            // Each frame's trail is the last TRAIL_FRAMES magnified corner positions.
            LineStrips3D::new(
                (from..to).map(|k| self.trail[k.saturating_sub(TRAIL_FRAMES - 1)..=k].to_vec()),
            )
            .columns(per_frame(1)),
        )?;
        self.send_series(&time, from)?;
        self.flushed = to;
        Ok(())
    }

    /// Sends the time series of frames `from..`: the top-corner accelerations and each leg's
    /// stroke, force and current.
    fn send_series(&self, time: &TimeColumn, from: usize) -> Result<(), ViewerError> {
        for (k, axis) in ["x", "y", "z"].iter().enumerate() {
            self.send(
                time,
                &format!("{}/{axis}", paths::ACCEL),
                Scalars::new(self.accel[k][from..].iter().copied()).columns_of_unit_batches(),
            )?;
        }
        for (i, leg) in self.layout.legs.iter().enumerate() {
            for (root, values) in [
                (paths::STROKE, &self.stroke[i]),
                (paths::FORCE, &self.force[i]),
                (paths::CURRENT, &self.current[i]),
            ] {
                self.send(
                    time,
                    &format!("{root}/{leg}"),
                    Scalars::new(values[from..].iter().copied()).columns_of_unit_batches(),
                )?;
            }
        }
        Ok(())
    }

    /// Logs the metrics document and closes the file, moving it into place.
    fn close(self, metrics_markdown: &str) -> Result<PathBuf, ViewerError> {
        self.rec
            .log_static(paths::METRICS, &TextDocument::from_markdown(metrics_markdown))
            .map_err(rerun_err(&self.path))?;
        commit(self.rec, &self.partial, &self.path)?;
        Ok(self.path)
    }
}
