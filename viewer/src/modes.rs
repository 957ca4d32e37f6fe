//! Mode shapes as animations: each mode in its own 3D view of a grid, the cabinet (with its
//! springs and dampers) oscillating in the mode's shape over a translucent undeformed cabinet,
//! all views driven by one looping `phase` timeline, each titled with the mode's name,
//! frequency, effectiveness ε (6.4) and the scale it is drawn at, each view's camera framing the
//! cabinet and its legs.

use crate::blueprint::{Eye, Layout, Node, TimePanel, View};
use crate::{ViewerError, commit, open, paths, rerun_err};
use re_sdk::{RecordingStream, RecordingStreamError};
use re_sdk_types::archetypes::{Boxes3D, LineStrips3D, Transform3D, ViewCoordinates};
use re_sdk_types::blueprint::components::ContainerKind;
use re_sdk_types::components::FillMode;
use re_sdk_types::datatypes::Quaternion;
use std::path::{Path, PathBuf};

/// The suspension at rest, for drawing its modes (world axes = cabinet frame at equilibrium).
#[derive(Debug, Clone, PartialEq)]
pub struct ModesLayout {
    /// Configuration name.
    pub name: String,
    /// Cabinet box size [m].
    pub cabinet_size_m: [f64; 3],
    /// Box centre in the cabinet frame [m].
    pub cabinet_box_center_m: [f64; 3],
    /// CG in the cabinet frame [m].
    pub cg_m: [f64; 3],
    /// Each damper leg's floor pivot and cabinet pin [m].
    pub legs: Vec<([f64; 3], [f64; 3])>,
    /// Each spring's free end (floor) and seat (cabinet) [m].
    pub springs: Vec<([f64; 3], [f64; 3])>,
    /// Largest displacement of a box corner in the animation [m].
    pub amplitude_m: f64,
    /// Frames per cycle on the `phase` timeline.
    pub frames_per_cycle: usize,
}

/// One mode to animate.
#[derive(Debug, Clone, PartialEq)]
pub struct ModeShape {
    /// Mode name ("1st rocking x", …).
    pub name: String,
    /// Frequency [Hz].
    pub frequency_hz: f64,
    /// Effectiveness factor ε (6.4).
    pub effectiveness: f64,
    /// Shape [x, y, z, φ, θ, ψ] at the CG [m, rad].
    pub shape: [f64; 6],
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

fn norm(a: [f64; 3]) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

/// Rotates `p` by the rotation vector `r` (Rodrigues).
fn rotate(r: [f64; 3], p: [f64; 3]) -> [f64; 3] {
    let a = norm(r);
    if a < 1e-15 {
        return p;
    }
    let k = r.map(|c| c / a);
    let kxp = cross(k, p);
    let kdp = k[0] * p[0] + k[1] * p[1] + k[2] * p[2];
    std::array::from_fn(|i| p[i] * a.cos() + kxp[i] * a.sin() + k[i] * kdp * (1.0 - a.cos()))
}

fn quaternion(r: [f64; 3]) -> [f32; 4] {
    let a = norm(r);
    if a < 1e-15 {
        return [0.0, 0.0, 0.0, 1.0];
    }
    let s = (a / 2.0).sin() / a;
    [(r[0] * s) as f32, (r[1] * s) as f32, (r[2] * s) as f32, (a / 2.0).cos() as f32]
}

/// Entity of mode `k` (0-based).
pub fn mode_entity(k: usize) -> String {
    format!("{}/mode{}", paths::MODES, k + 1)
}

/// A mode view's title: the mode, its frequency and ε, and the scale it is drawn at.
fn title(m: &ModeShape, layout: &ModesLayout) -> String {
    format!(
        "{} — {:.2} Hz, ε = {:.2} (corner motion drawn at {:.0} cm)",
        m.name,
        m.frequency_hz,
        m.effectiveness,
        100.0 * layout.amplitude_m
    )
}

/// The blueprint of the modes: one 3D view per mode in a grid, each with a camera that frames
/// the whole cabinet and its legs, all played on the looping `phase` timeline.
fn modes_blueprint(layout: &ModesLayout, modes: &[ModeShape]) -> Layout {
    let columns = (modes.len() as f64).sqrt().ceil().max(1.0) as u32;
    let (center, size) = extent(layout);
    let eye = Eye::framing(center, size);
    let views = modes
        .iter()
        .enumerate()
        .map(|(k, m)| {
            Node::View(
                View::new("3D", title(m, layout), format!("/{}", mode_entity(k))).with_eye(eye),
            )
        })
        .collect();
    Layout {
        root: Node::Container {
            kind: ContainerKind::Grid,
            children: views,
            column_shares: None,
            row_shares: None,
            grid_columns: Some(columns),
        },
        time_panel: TimePanel {
            timeline: paths::PHASE,
            looping: true,
            fps: Some(layout.frames_per_cycle as f64),
        },
    }
}

/// Centre and size of the box that holds the cabinet and every leg and spring end at rest [m].
fn extent(layout: &ModesLayout) -> ([f64; 3], [f64; 3]) {
    let (c, s) = (layout.cabinet_box_center_m, layout.cabinet_size_m);
    let mut lo: [f64; 3] = std::array::from_fn(|i| c[i] - s[i] / 2.0);
    let mut hi: [f64; 3] = std::array::from_fn(|i| c[i] + s[i] / 2.0);
    let ends = layout.legs.iter().chain(&layout.springs).flat_map(|(a, b)| [*a, *b]);
    for p in ends {
        for i in 0..3 {
            (lo[i], hi[i]) = (lo[i].min(p[i]), hi[i].max(p[i]));
        }
    }
    (std::array::from_fn(|i| 0.5 * (lo[i] + hi[i])), std::array::from_fn(|i| hi[i] - lo[i]))
}

/// The eight corners of the cabinet box relative to the CG [m].
fn box_corners(layout: &ModesLayout) -> Vec<[f64; 3]> {
    let cg = layout.cg_m;
    (0..8)
        .map(|b| {
            std::array::from_fn(|i| {
                let sign = if b >> i & 1 == 1 { 1.0 } else { -1.0 };
                layout.cabinet_box_center_m[i] + sign * layout.cabinet_size_m[i] / 2.0 - cg[i]
            })
        })
        .collect()
}

/// Logs the static parts of the mode at `root`: its axes, the translucent undeformed box and
/// the titled cabinet box.
fn log_mode_static(
    rec: &RecordingStream,
    err: &impl Fn(RecordingStreamError) -> ViewerError,
    root: &str,
    m: &ModeShape,
    center: [f32; 3],
    half: [f32; 3],
) -> Result<(), ViewerError> {
    rec.log_static(root, &ViewCoordinates::RIGHT_HAND_Z_UP()).map_err(err)?;
    rec.log_static(
        format!("{root}/undeformed"),
        &Boxes3D::from_centers_and_half_sizes([center], [half])
            .with_colors([[200u8, 200, 210, 60]])
            .with_fill_mode(FillMode::Solid),
    )
    .map_err(err)?;
    rec.log_static(
        format!("{root}/cabinet/box"),
        &Boxes3D::from_centers_and_half_sizes([center], [half])
            .with_colors([[255u8, 140, 30, 255]])
            .with_labels([m.name.clone()]),
    )
    .map_err(err)?;
    Ok(())
}

/// The factor that makes the largest box-corner displacement of the shape (`t`, `r`) the
/// layout's amplitude.
fn mode_scale(layout: &ModesLayout, corners: &[[f64; 3]], t: [f64; 3], r: [f64; 3]) -> f64 {
    let biggest = corners
        .iter()
        .map(|c| {
            let rc = cross(r, *c);
            norm([t[0] + rc[0], t[1] + rc[1], t[2] + rc[2]])
        })
        .fold(0.0, f64::max);
    layout.amplitude_m / biggest.max(1e-12)
}

/// Logs one cycle of the mode at `root` on the `phase` timeline: the cabinet, legs and springs
/// displaced by the translation `t` and rotation `r` of its shape, scaled by `scale`.
fn log_mode_frames(
    rec: &RecordingStream,
    err: &impl Fn(RecordingStreamError) -> ViewerError,
    layout: &ModesLayout,
    root: &str,
    t: [f64; 3],
    r: [f64; 3],
    scale: f64,
) -> Result<(), ViewerError> {
    let cg = layout.cg_m;
    for j in 0..layout.frames_per_cycle {
        let s =
            scale * (2.0 * std::f64::consts::PI * j as f64 / layout.frames_per_cycle as f64).sin();
        let rot = r.map(|c| c * s);
        let moved = |p: [f64; 3]| -> [f32; 3] {
            let rel = [p[0] - cg[0], p[1] - cg[1], p[2] - cg[2]];
            let q = rotate(rot, rel);
            std::array::from_fn(|i| (cg[i] + t[i] * s + q[i]) as f32)
        };
        rec.set_time_sequence(paths::PHASE, j as i64);
        let origin = moved([0.0; 3]);
        rec.log(
            format!("{root}/cabinet"),
            &Transform3D::from_translation_rotation(origin, Quaternion::from_xyzw(quaternion(rot))),
        )
        .map_err(err)?;
        let f32s = |p: [f64; 3]| p.map(|c| c as f32);
        rec.log(
            format!("{root}/legs"),
            &LineStrips3D::new(layout.legs.iter().map(|(a, b)| vec![f32s(*a), moved(*b)]))
                .with_colors([[255u8, 120, 0, 255]])
                .with_radii([0.012f32]),
        )
        .map_err(err)?;
        rec.log(
            format!("{root}/springs"),
            &LineStrips3D::new(layout.springs.iter().map(|(a, b)| vec![f32s(*a), moved(*b)]))
                .with_colors([[60u8, 110, 230, 255]])
                .with_radii([0.02f32]),
        )
        .map_err(err)?;
    }
    Ok(())
}

/// Writes the animated `modes` of `layout` to `path` (via `path.partial`).
pub fn record_modes(
    path: impl AsRef<Path>,
    layout: &ModesLayout,
    modes: &[ModeShape],
) -> Result<PathBuf, ViewerError> {
    let path = path.as_ref().to_path_buf();
    let (rec, partial) = open(&path, "mrsim-modes", &modes_blueprint(layout, modes))?;
    let err = rerun_err(&path);
    let half = layout.cabinet_size_m.map(|s| (s / 2.0) as f32);
    let center = layout.cabinet_box_center_m.map(|c| c as f32);
    let corners = box_corners(layout);
    for (k, m) in modes.iter().enumerate() {
        let root = mode_entity(k);
        log_mode_static(&rec, &err, &root, m, center, half)?;
        let t = [m.shape[0], m.shape[1], m.shape[2]];
        let r = [m.shape[3], m.shape[4], m.shape[5]];
        let scale = mode_scale(layout, &corners, t, r);
        log_mode_frames(&rec, &err, layout, &root, t, r, scale)?;
    }
    commit(rec, &partial, &path)?;
    Ok(path)
}
