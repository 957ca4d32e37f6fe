//! A run as the master hands it to the viewer and to its observers: plain numbers (SI, world
//! axes, Z up), no physics and no recording library, so that anything stepping a suspension can
//! produce them and anything recording one can consume them (the data flows one way: plant and
//! legs -> master -> observers).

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
    /// Half extents (x, y) of the footprint on the floor — leg pivots and spring free ends —
    /// about the cabinet frame's origin [m].
    pub footprint_half_m: [f64; 2],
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
    /// Top corner absolute acceleration [m/s²] along the cabinet's body-fixed axes (the table 5.1
    /// accelerometer).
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

/// The spectra of a run, in SI.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Spectra {
    /// Bin frequencies [Hz], shared by every spectrum.
    pub frequency_hz: Vec<f64>,
    /// Top-corner acceleration PSD per axis x, y, z [(m/s²)²/Hz].
    pub top_corner: [Vec<f64>; 3],
    /// Floor acceleration PSD per axis x, y, z [(m/s²)²/Hz].
    pub floor: [Vec<f64>; 3],
    /// The metric bands: name (`m1` …) and range [Hz].
    pub bands: Vec<(String, f64, f64)>,
}
