//! The recording of one co-simulation run: the 3D scene (floor, cabinet box, springs and dampers
//! as lines coloured by force and current, damper force arrows, the top-corner trail), time
//! series (top-corner accelerations, strokes, forces, currents) and the metrics as markdown,
//! all on the `sim_time` timeline, with a default blueprint that arranges them.

use crate::{ViewerError, color, commit, open, paths, rerun_err};
use re_sdk::RecordingStream;
use re_sdk::blueprint::{
    Blueprint, Horizontal, Spatial3DView, TextDocumentView, TimePanel, TimeSeriesView, Vertical,
};
use re_sdk_types::archetypes::{
    Arrows3D, Boxes3D, LineStrips3D, Scalars, SeriesLines, TextDocument, Transform3D,
    ViewCoordinates,
};
use re_sdk_types::components::FillMode;
use re_sdk_types::datatypes::Quaternion;
use std::collections::VecDeque;
use std::path::{Path, PathBuf};

/// What the recording needs to know of the suspension once.
#[derive(Debug, Clone, PartialEq)]
pub struct RunLayout {
    /// Configuration name.
    pub name: String,
    /// Cabinet box size [m].
    pub cabinet_size_m: [f64; 3],
    /// Box centre in the cabinet frame [m].
    pub cabinet_box_center_m: [f64; 3],
    /// Height of the floor surface in world coordinates at rest [m].
    pub floor_z_m: f64,
    /// Leg names.
    pub legs: Vec<String>,
    /// Number of springs.
    pub springs: usize,
    /// Force at which colours saturate [N].
    pub max_force_n: f64,
    /// Current at which colours saturate [A].
    pub max_current_a: f64,
    /// Magnification of the top-corner trail's displacement.
    pub trail_scale: f64,
}

/// One damper leg at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LegFrame {
    /// Floor pivot [m], world.
    pub pivot_m: [f64; 3],
    /// Cabinet pin [m], world.
    pub pin_m: [f64; 3],
    /// Axial force on the cabinet [N] (positive pushes it away from the floor).
    pub force_n: f64,
    /// Coil current [A].
    pub current_a: f64,
    /// Stroke from mid-stroke [m].
    pub stroke_m: f64,
}

/// One coil spring at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SpringFrame {
    /// Free end on the floor [m], world.
    pub free_end_m: [f64; 3],
    /// Seat on the cabinet [m], world.
    pub seat_m: [f64; 3],
    /// Magnitude of its force [N].
    pub force_n: f64,
}

/// The state of a run at one logged instant.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Frame {
    /// Simulation time [s].
    pub time_s: f64,
    /// Cabinet frame origin [m], world.
    pub cabinet_translation_m: [f64; 3],
    /// Cabinet orientation, unit quaternion [x, y, z, w].
    pub cabinet_quaternion_xyzw: [f64; 4],
    /// Floor displacement w̄ [m].
    pub floor_offset_m: [f64; 3],
    /// The legs.
    pub legs: Vec<LegFrame>,
    /// The springs.
    pub springs: Vec<SpringFrame>,
    /// Top corner position [m], world.
    pub corner_m: [f64; 3],
    /// Top corner absolute acceleration [m/s²], world.
    pub corner_accel_mps2: [f64; 3],
}

impl Frame {
    /// A frame with everything at the origin and at rest (for examples and tests).
    pub fn at_rest(time_s: f64, layout: &RunLayout) -> Self {
        Self {
            time_s,
            cabinet_quaternion_xyzw: [0.0, 0.0, 0.0, 1.0],
            legs: vec![LegFrame::default(); layout.legs.len()],
            springs: vec![SpringFrame::default(); layout.springs],
            ..Self::default()
        }
    }
}

fn f32s(v: [f64; 3]) -> [f32; 3] {
    v.map(|x| x as f32)
}

/// The default blueprint of a run: the 3D scene beside the time series and the metrics.
fn blueprint(name: &str) -> Blueprint {
    Blueprint::new(
        Horizontal::new([
            Spatial3DView::new(format!("{name}: suspension"))
                .with_origin(format!("/{}", paths::WORLD))
                .into(),
            Vertical::new([
                TimeSeriesView::new("Top-corner acceleration [m/s²]")
                    .with_origin(format!("/{}", paths::ACCEL))
                    .into(),
                TimeSeriesView::new("Damper stroke from mid-stroke [m]")
                    .with_origin(format!("/{}", paths::STROKE))
                    .into(),
                TimeSeriesView::new("Damper force [N]")
                    .with_origin(format!("/{}", paths::FORCE))
                    .into(),
                TimeSeriesView::new("Coil current [A]")
                    .with_origin(format!("/{}", paths::CURRENT))
                    .into(),
                TextDocumentView::new("Metrics (table 5.1)")
                    .with_origin(format!("/{}", paths::METRICS))
                    .into(),
            ])
            .into(),
        ])
        .with_column_shares([3.0f32, 2.0]),
    )
    .with_auto_layout(false)
    .with_auto_views(false)
    .with_time_panel(TimePanel::new().with_timeline(paths::SIM_TIME))
}

/// Writes a run's recording frame by frame.
pub struct RunRecorder {
    rec: RecordingStream,
    path: PathBuf,
    partial: PathBuf,
    layout: RunLayout,
    trail: VecDeque<[f32; 3]>,
    corner_rest: Option<[f64; 3]>,
    frames: usize,
}

impl RunRecorder {
    /// Creates the recording at `path` (written as `path.partial` until [`RunRecorder::finish`])
    /// and logs the static parts: axes, floor slab, cabinet box, series styles.
    pub fn create(path: impl AsRef<Path>, layout: &RunLayout) -> Result<Self, ViewerError> {
        let path = path.as_ref().to_path_buf();
        let (rec, partial) = open(&path, "mrsim", blueprint(&layout.name))?;
        let err = rerun_err(&path);
        rec.log_static(paths::WORLD, &ViewCoordinates::RIGHT_HAND_Z_UP()).map_err(&err)?;
        let half = layout.cabinet_size_m.map(|s| (s / 2.0) as f32);
        rec.log_static(
            paths::CABINET_BOX,
            &Boxes3D::from_centers_and_half_sizes([f32s(layout.cabinet_box_center_m)], [half])
                .with_colors([[170u8, 180, 200, 255]])
                .with_labels([layout.name.clone()]),
        )
        .map_err(&err)?;
        let slab = (layout.cabinet_size_m[0].max(layout.cabinet_size_m[1]) * 1.5) as f32;
        rec.log_static(
            format!("{}/slab", paths::FLOOR),
            &Boxes3D::from_centers_and_half_sizes(
                [[0.0f32, 0.0, layout.floor_z_m as f32 - 0.025]],
                [[slab, slab, 0.025]],
            )
            .with_colors([[90u8, 90, 90, 255]])
            .with_fill_mode(FillMode::Solid),
        )
        .map_err(&err)?;
        let series = |entity: String, name: &str, rgb: [u8; 3]| {
            rec.log_static(entity, &SeriesLines::new().with_names([name]).with_colors([rgb]))
        };
        for (k, axis) in ["x", "y", "z"].iter().enumerate() {
            let rgb = [[220, 60, 60], [60, 170, 60], [60, 90, 220]][k];
            series(format!("{}/{axis}", paths::ACCEL), &format!("a_{axis} [m/s²]"), rgb)
                .map_err(&err)?;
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
                series(format!("{root}/{leg}"), &format!("{leg} [{unit}]"), rgb).map_err(&err)?;
            }
        }
        Ok(Self {
            rec,
            path,
            partial,
            layout: layout.clone(),
            trail: VecDeque::new(),
            corner_rest: None,
            frames: 0,
        })
    }

    /// Logs one frame at its simulation time.
    pub fn log_frame(&mut self, f: &Frame) -> Result<(), ViewerError> {
        let err = rerun_err(&self.path);
        let rec = &self.rec;
        rec.set_duration_secs(paths::SIM_TIME, f.time_s.max(0.0));
        let q = f.cabinet_quaternion_xyzw.map(|x| x as f32);
        rec.log(
            paths::CABINET,
            &Transform3D::from_translation_rotation(
                f32s(f.cabinet_translation_m),
                Quaternion::from_xyzw(q),
            ),
        )
        .map_err(&err)?;
        rec.log(paths::FLOOR, &Transform3D::from_translation(f32s(f.floor_offset_m)))
            .map_err(&err)?;
        let l = &self.layout;
        for (name, leg) in l.legs.iter().zip(&f.legs) {
            rec.log(
                format!("{}/{name}", paths::LEGS),
                &LineStrips3D::new([[f32s(leg.pivot_m), f32s(leg.pin_m)]])
                    .with_colors([color::current(leg.current_a, l.max_current_a)])
                    .with_radii([0.012f32]),
            )
            .map_err(&err)?;
            let u = {
                let d: Vec<f64> = (0..3).map(|k| leg.pin_m[k] - leg.pivot_m[k]).collect();
                let n = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt().max(1e-12);
                [d[0] / n, d[1] / n, d[2] / n]
            };
            // 0.25 m of arrow per max_force of push on the cabinet.
            let scale = 0.25 * leg.force_n / l.max_force_n.max(1e-9);
            rec.log(
                format!("{}/{name}", paths::FORCES),
                &Arrows3D::from_vectors([f32s(u.map(|c| c * scale))])
                    .with_origins([f32s(leg.pin_m)])
                    .with_colors([color::force(leg.force_n, l.max_force_n)]),
            )
            .map_err(&err)?;
            rec.log(format!("{}/{name}", paths::STROKE), &Scalars::single(leg.stroke_m))
                .map_err(&err)?;
            rec.log(format!("{}/{name}", paths::FORCE), &Scalars::single(leg.force_n))
                .map_err(&err)?;
            rec.log(format!("{}/{name}", paths::CURRENT), &Scalars::single(leg.current_a))
                .map_err(&err)?;
        }
        for (j, s) in f.springs.iter().enumerate() {
            rec.log(
                format!("{}/spring{}", paths::SPRINGS, j + 1),
                &LineStrips3D::new([[f32s(s.free_end_m), f32s(s.seat_m)]])
                    .with_colors([color::force(s.force_n, 2.0 * l.max_force_n)])
                    .with_radii([0.02f32]),
            )
            .map_err(&err)?;
        }
        for (k, axis) in ["x", "y", "z"].iter().enumerate() {
            rec.log(format!("{}/{axis}", paths::ACCEL), &Scalars::single(f.corner_accel_mps2[k]))
                .map_err(&err)?;
        }
        let rest = *self.corner_rest.get_or_insert(f.corner_m);
        let shown: [f32; 3] =
            std::array::from_fn(|k| (rest[k] + l.trail_scale * (f.corner_m[k] - rest[k])) as f32);
        self.trail.push_back(shown);
        if self.trail.len() > 200 {
            self.trail.pop_front();
        }
        rec.log(
            paths::TRAIL,
            &LineStrips3D::new([self.trail.iter().copied().collect::<Vec<_>>()])
                .with_colors([[250u8, 200, 40, 255]])
                .with_labels([format!("top corner ×{}", l.trail_scale)]),
        )
        .map_err(&err)?;
        self.frames += 1;
        Ok(())
    }

    /// Frames logged so far.
    pub fn frames(&self) -> usize {
        self.frames
    }

    /// Gives up on the recording: closes it and deletes the partial file.
    pub fn abandon(self) {
        drop(self.rec);
        let _ = std::fs::remove_file(&self.partial);
    }

    /// Logs the metrics document and closes the file, moving it into place.
    pub fn finish(self, metrics_markdown: &str) -> Result<PathBuf, ViewerError> {
        let err = rerun_err(&self.path);
        self.rec
            .log_static(paths::METRICS, &TextDocument::from_markdown(metrics_markdown))
            .map_err(&err)?;
        commit(self.rec, &self.partial, &self.path)?;
        Ok(self.path)
    }
}
