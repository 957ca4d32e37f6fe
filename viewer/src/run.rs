//! The recording of one co-simulation run: the 3D scene (floor slab, cabinet box, dampers as
//! cylinder and rod capsules and axis lines coloured by current, springs coloured by force, leg
//! labels, damper force arrows, the top-corner trail), limit events as a text log and 3D markers,
//! time series (top-corner accelerations, strokes, forces, currents), all on the `sim_time`
//! timeline; static PSD and m̂-radar plots and the metrics as markdown; and a default blueprint,
//! with a camera that frames cabinet and legs, that arranges them.

use crate::blueprint::{Eye, Layout, Node, TimePanel, View};
use crate::{ViewerError, color, commit, open, paths, rerun_err};
use models::frame::{Frame, RunLayout};
use re_sdk::log::TimeColumn;
use re_sdk::{RecordingStream, RecordingStreamError};
use re_sdk_types::SerializationResult;
use re_sdk_types::archetypes::{
    Arrows3D, Boxes3D, Capsules3D, LineStrips3D, Points3D, Scalars, SeriesLines, TextDocument,
    TextLog, Transform3D, ViewCoordinates,
};
use re_sdk_types::blueprint::components::ContainerKind;
use re_sdk_types::components::{FillMode, TextLogLevel};
use re_sdk_types::datatypes::Quaternion;
use std::path::{Path, PathBuf};

fn f32s(v: [f64; 3]) -> [f32; 3] {
    v.map(|x| x as f32)
}

/// The distance between two points [m].
fn distance(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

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

/// Writes a run's recording. The frames are kept as they come and sent as columns when the
/// recording is finished — one chunk per entity instead of one log call per entity and frame,
/// which keeps recording cheap beside the simulation.
pub struct RunRecorder {
    rec: RecordingStream,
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

/// Radius of a damper's cylinder as drawn [m].
const CYLINDER_RADIUS_M: f32 = 0.035;
/// Radius of a damper's rod as drawn [m].
const ROD_RADIUS_M: f32 = 0.015;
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

impl RunRecorder {
    /// Creates the recording at `path` (written as `path.partial` until [`RunRecorder::finish`])
    /// and logs the static parts: axes, floor slab, cabinet box, line widths, labels, series
    /// styles.
    pub fn create(path: impl AsRef<Path>, layout: &RunLayout) -> Result<Self, ViewerError> {
        let path = path.as_ref().to_path_buf();
        let (rec, partial) = open(&path, "mrsim", &blueprint(layout))?;
        let err = rerun_err(&path);
        log_static_scene(&rec, &err, layout)?;
        log_series_styles(&rec, &err, layout)?;
        let n = layout.legs.len();
        Ok(Self {
            rec,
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
        })
    }

    /// Adds one frame at its simulation time. Every frame must have the layout's legs and
    /// springs.
    pub fn log_frame(&mut self, f: &Frame) -> Result<(), ViewerError> {
        let l = &self.layout;
        if f.legs.len() != l.legs.len() || f.springs.len() != l.springs {
            return Err(ViewerError::Rerun {
                path: self.path.display().to_string(),
                message: format!(
                    "a frame with {} legs and {} springs in a layout of {} and {}",
                    f.legs.len(),
                    f.springs.len(),
                    l.legs.len(),
                    l.springs
                ),
            });
        }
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
        Ok(())
    }

    /// Frames logged so far.
    pub fn frames(&self) -> usize {
        self.times.len()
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
    pub fn abandon(self) {
        drop(self.rec);
        let _ = std::fs::remove_file(&self.partial);
    }

    /// Sends the frames as columns, logs the metrics document and closes the file, moving it
    /// into place; on an error the partial file is deleted.
    pub fn finish(self, metrics_markdown: &str) -> Result<PathBuf, ViewerError> {
        let partial = self.partial.clone();
        let result = self.finish_inner(metrics_markdown);
        if result.is_err() {
            let _ = std::fs::remove_file(&partial);
        }
        result
    }

    /// Sends the legs' columns: axes, cylinders, rods and labels.
    fn send_legs(&self, time: &TimeColumn, frames: usize) -> Result<(), ViewerError> {
        let per_frame = || std::iter::repeat_n(self.layout.legs.len(), frames);
        self.send(
            time,
            paths::LEGS,
            LineStrips3D::new(self.legs.0.iter().copied())
                .with_colors(self.legs.1.iter().copied())
                .columns(per_frame()),
        )?;
        let capsules = |c: &[Capsule]| {
            Capsules3D::update_fields()
                .with_lengths(c.iter().map(|c| c.0))
                .with_translations(c.iter().map(|c| c.1))
                .with_quaternions(c.iter().map(|c| Quaternion::from_xyzw(c.2)))
        };
        let cylinders = capsules(&self.cylinders).with_colors(self.legs.1.iter().copied());
        self.send(time, paths::CYLINDERS, cylinders.columns(per_frame()))?;
        self.send(time, paths::RODS, capsules(&self.rods).columns(per_frame()))?;
        let labels = Points3D::update_fields().with_positions(self.pins.iter().copied());
        self.send(time, paths::LEG_LABELS, labels.columns(per_frame()))
    }

    /// Logs a limit event at `time_s`: a warning in the events log, and a marker where it
    /// happened — the leg's pin, the spring's seat, or the cabinet's centre — in the frame last
    /// logged (the first event of an element only; later ones go to the log alone).
    pub fn log_event(&mut self, time_s: f64, element: &str, kind: &str) -> Result<(), ViewerError> {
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
    pub fn log_spectra(&self, spectra: &crate::Spectra) -> Result<(), ViewerError> {
        crate::spectra::log_spectra(&self.rec, &rerun_err(&self.path), spectra)
    }

    /// Logs the radar of the pseudo-transmissibility areas m̂1–m̂7 (6.4) [Hz], relative to a
    /// rigid mount's areas `rigid_hz`.
    pub fn log_radar(&self, areas_hz: &[f64; 7], rigid_hz: &[f64; 7]) -> Result<(), ViewerError> {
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

    fn finish_inner(self, metrics_markdown: &str) -> Result<PathBuf, ViewerError> {
        let frames = self.times.len();
        let time = TimeColumn::new_duration_secs(paths::SIM_TIME, self.times.iter().copied());
        let per_frame = |n: usize| std::iter::repeat_n(n, frames);
        let (legs, springs) = (self.layout.legs.len(), self.layout.springs);
        self.send(
            &time,
            paths::CABINET,
            Transform3D::update_fields()
                .with_many_translation(self.cabinet.0.iter().copied())
                .with_many_quaternion(self.cabinet.1.iter().map(|q| Quaternion::from_xyzw(*q)))
                .columns_of_unit_batches(),
        )?;
        self.send(
            &time,
            paths::FLOOR,
            Transform3D::update_fields()
                .with_many_translation(self.floor.iter().copied())
                .columns_of_unit_batches(),
        )?;
        self.send_legs(&time, frames)?;
        self.send(
            &time,
            paths::FORCES,
            Arrows3D::from_vectors(self.force_arrows.iter().copied())
                .with_origins(self.force_origins.iter().copied())
                .with_colors(self.force_colors.iter().copied())
                .columns(per_frame(legs)),
        )?;
        self.send(
            &time,
            paths::SPRINGS,
            LineStrips3D::new(self.springs.0.iter().copied())
                .with_colors(self.springs.1.iter().copied())
                .columns(per_frame(springs)),
        )?;
        self.send(
            &time,
            paths::TRAIL,
            // Each frame's trail is the last TRAIL_FRAMES magnified corner positions.
            LineStrips3D::new(
                (0..frames).map(|k| self.trail[k.saturating_sub(TRAIL_FRAMES - 1)..=k].to_vec()),
            )
            .columns(per_frame(1)),
        )?;
        for (k, axis) in ["x", "y", "z"].iter().enumerate() {
            self.send(
                &time,
                &format!("{}/{axis}", paths::ACCEL),
                Scalars::new(self.accel[k].iter().copied()).columns_of_unit_batches(),
            )?;
        }
        for (i, leg) in self.layout.legs.iter().enumerate() {
            for (root, values) in [
                (paths::STROKE, &self.stroke[i]),
                (paths::FORCE, &self.force[i]),
                (paths::CURRENT, &self.current[i]),
            ] {
                self.send(
                    &time,
                    &format!("{root}/{leg}"),
                    Scalars::new(values.iter().copied()).columns_of_unit_batches(),
                )?;
            }
        }
        self.rec
            .log_static(paths::METRICS, &TextDocument::from_markdown(metrics_markdown))
            .map_err(rerun_err(&self.path))?;
        commit(self.rec, &self.partial, &self.path)?;
        Ok(self.path)
    }
}
