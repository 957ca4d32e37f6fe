//! The SuspensionPlant FMU's variable table — the one list from which the code,
//! `modelDescription.xml`, the GUID and the documentation are derived.
//!
//! The leg count is not fixed per built FMU: the FMU declares [`MAX_LEGS`] legs and reports the
//! configuration's count as `leg_count`. One binary and one model description then serve every
//! configuration (the five built-in ones have 4 or 6 legs, a user's URDF up to eight), and an
//! SSP connects only the legs its configuration has; the others read zero and ignore their force.

use fmi_export::description::{Interface, Unit};
use fmi_export::{Causality, Kind, Variable};
use models::leg::defaults;

/// The FMI model identifier: the binary is `binaries/linux64/SuspensionPlant.so`.
pub const MODEL_IDENTIFIER: &str = "SuspensionPlant";

/// The most legs a configuration may have.
pub const MAX_LEGS: usize = 8;

/// Value references.
pub mod vr {
    #![allow(missing_docs)]
    pub const MASS: u32 = 0;
    pub const CG_FRACTION: u32 = 1;
    pub const TEMPERATURE: u32 = 2;
    pub const FLOOR_SCALE: u32 = 3;
    pub const DURATION: u32 = 4;
    pub const FLOOR_DT: u32 = 5;
    pub const FLOOR_SEED: u32 = 10;
    pub const CONFIG: u32 = 20;
    pub const ENGINE: u32 = 21;
    pub const FLOOR_KIND: u32 = 22;
    pub const FLOOR_RECORD: u32 = 23;
    pub const LEG_COUNT: u32 = 30;
    /// The three limit-event counters: end stops, springs, CG perimeter.
    pub const EVENTS: u32 = 31;
    /// The first of the body outputs, in [`super::BODY_OUTPUTS`] order.
    pub const BODY: u32 = 100;
    /// Leg N's (from 1) variables start at `LEG + LEG_STRIDE * (N - 1)`: the damper-force input,
    /// then the outputs in [`super::LEG_OUTPUTS`] order.
    pub const LEG: u32 = 200;
    pub const LEG_STRIDE: u32 = 10;
}

/// The body outputs: name, unit, description.
pub const BODY_OUTPUTS: [(&str, &str, &str); 18] = [
    ("cabinet_x_m", "m", "cabinet frame origin displacement from equilibrium, world x"),
    ("cabinet_y_m", "m", "cabinet frame origin displacement from equilibrium, world y"),
    ("cabinet_z_m", "m", "cabinet frame origin displacement from equilibrium, world z"),
    (
        "cabinet_roll_rad",
        "rad",
        "cabinet roll: the rotation is Rz(yaw) Ry(pitch) Rx(roll) in world axes",
    ),
    ("cabinet_pitch_rad", "rad", "cabinet pitch about y"),
    ("cabinet_yaw_rad", "rad", "cabinet yaw about z"),
    (
        "top_corner_acc_x_mps2",
        "m/s2",
        "top-corner absolute acceleration along the cabinet's body x, as its accelerometer reads it (table 5.1, 5.3)",
    ),
    ("top_corner_acc_y_mps2", "m/s2", "top-corner absolute acceleration along body y (table 5.1)"),
    ("top_corner_acc_z_mps2", "m/s2", "top-corner absolute acceleration along body z (table 5.1)"),
    (
        "top_corner_rel_disp_x_m",
        "m",
        "top-corner displacement relative to the floor, x (m10, table 5.1)",
    ),
    ("top_corner_rel_disp_y_m", "m", "top-corner displacement relative to the floor, y"),
    ("top_corner_rel_disp_z_m", "m", "top-corner displacement relative to the floor, z"),
    ("floor_disp_x_m", "m", "floor displacement, x"),
    ("floor_disp_y_m", "m", "floor displacement, y"),
    ("floor_disp_z_m", "m", "floor displacement, z"),
    ("floor_acc_x_mps2", "m/s2", "floor acceleration, x (for the effectiveness factors of 6.4)"),
    ("floor_acc_y_mps2", "m/s2", "floor acceleration, y"),
    ("floor_acc_z_mps2", "m/s2", "floor acceleration, z"),
];

/// Each leg's outputs (prefixed `legN_`): exactly the leg FMU's inputs of the same names — the
/// ideal sensing's signals, the damper temperature, and what the IC box's accelerometer reads.
pub const LEG_OUTPUTS: [(&str, &str, &str); 9] = [
    ("stroke_m", "m", "damper stroke q from full extension (4.23)"),
    ("stroke_velocity_mps", "m/s", "stroke velocity (4.25)"),
    ("stroke_acceleration_mps2", "m/s2", "stroke acceleration (4.26)"),
    (
        "upper_velocity_z_mps",
        "m/s",
        "absolute velocity of the upper attachment along the body vertical (4.64)",
    ),
    (
        "upper_displacement_z_m",
        "m",
        "absolute displacement of the upper attachment along the body vertical from static (4.75)",
    ),
    ("temperature_c", "degC", "damper operating temperature (the temperature_c parameter)"),
    (
        "accel_x_body_mps2",
        "m/s2",
        "specific force a - g at the upper attachment along body x: what the IC box's accelerometer reads (4.58)",
    ),
    ("accel_y_body_mps2", "m/s2", "specific force a - g at the upper attachment along body y"),
    (
        "accel_z_body_mps2",
        "m/s2",
        "specific force a - g at the upper attachment along body z (+g at rest)",
    ),
];

/// How many of [`LEG_OUTPUTS`] the ideal sensing's legs take: all but the accelerometer's.
pub const IDEAL_LEG_OUTPUTS: usize = 6;

/// The limit-event counters: name, description.
pub const EVENT_OUTPUTS: [(&str, &str); 3] = [
    (
        "stroke_limit_events",
        "dampers that have passed an end stop, +-3 in from mid-stroke (5.2.1.1)",
    ),
    ("spring_limit_events", "springs deflected beyond the coil's outer diameter (5.5.3)"),
    ("cg_limit_events", "1 once the CG has left the perimeter of the spring attachments (5.5.3)"),
];

/// Unit definitions: name and SI base-unit exponents (kg, m, s, A, K, rad) plus offset.
pub const UNITS: [Unit; 8] = [
    ("N", [1, 1, -2, 0, 0, 0], 0.0),
    ("m", [0, 1, 0, 0, 0, 0], 0.0),
    ("m/s", [0, 1, -1, 0, 0, 0], 0.0),
    ("m/s2", [0, 1, -2, 0, 0, 0], 0.0),
    ("degC", [0, 0, 0, 0, 1, 0], 273.15),
    ("s", [0, 0, 1, 0, 0, 0], 0.0),
    ("kg", [1, 0, 0, 0, 0, 0], 0.0),
    ("rad", [0, 0, 0, 0, 0, 1], 0.0),
];

/// Leg `n`'s (from 1) damper-force input.
pub fn leg_force_vr(n: usize) -> u32 {
    vr::LEG + vr::LEG_STRIDE * (n as u32 - 1)
}

/// A String parameter.
fn text(name: &str, vr: u32, start: &'static str, description: impl Into<String>) -> Variable {
    let (name, causality, kind) = (name.into(), Causality::Parameter, Kind::String { start });
    Variable { name, vr, causality, kind, description: description.into() }
}

/// The plant's parameters (5.5.2 defaults: the Pyramid, 544 kg, CG at 1/3, 25 °C, the Rapier
/// scene).
fn plant_parameters() -> Vec<Variable> {
    use Causality::Parameter;
    vec![
        Variable::real(
            "mass_kg",
            vr::MASS,
            Parameter,
            "kg",
            Some(544.0),
            "payload mass; unless set, the configuration's own (the start value is the Pyramid's, 5.5.2)",
        ),
        Variable::real(
            "cg_fraction",
            vr::CG_FRACTION,
            Parameter,
            "",
            Some(1.0 / 3.0),
            "CG height as a fraction of the cabinet height (6.4); unless set, the configuration's own. A payload other than the configuration's takes its inertia from the dissertation's three variants (5.5.2, 6.4.1, 6.4.2; reconstructed between them)",
        ),
        Variable::real(
            "temperature_c",
            vr::TEMPERATURE,
            Parameter,
            "degC",
            Some(defaults::TEMPERATURE_C),
            "damper operating temperature: the dampers' rest forces and the legN_temperature_c outputs",
        ),
        text(
            "config",
            vr::CONFIG,
            "pyramid",
            "configuration: a URDF under resources/ by name (pyramid, vertical, trapezoid, vee, hexapod) or an absolute path",
        ),
        text(
            "engine",
            vr::ENGINE,
            "scene",
            "plant: scene (the Rapier multibody) or reference (the small-angle model of chapter 4, 4.41)",
        ),
    ]
}

/// The floor's parameters (the delivered Colored floor of 60 s at 1 ms, seed 1).
fn floor_parameters() -> Vec<Variable> {
    use Causality::Parameter;
    let floors: Vec<&str> =
        models::signals::DisturbanceKind::ALL.iter().map(|k| k.name()).collect();
    let floors = floors.join(", ");
    vec![
        Variable::real(
            "floor_scale",
            vr::FLOOR_SCALE,
            Parameter,
            "",
            Some(1.0),
            "factor on the floor motion",
        ),
        Variable::real(
            "duration_s",
            vr::DURATION,
            Parameter,
            "s",
            Some(60.0),
            "length of the synthesized floor: the simulation may run this long",
        ),
        Variable::real(
            "floor_dt_s",
            vr::FLOOR_DT,
            Parameter,
            "s",
            Some(1e-3),
            "sample period of the synthesized floor (mrsim disturbance --dt); steps of any size interpolate it",
        ),
        Variable {
            name: "floor_seed".into(),
            vr: vr::FLOOR_SEED,
            causality: Parameter,
            kind: Kind::Integer { start: Some(1), range: Some((0, i32::MAX)) },
            description: "seed of the floor's random phases (mrsim disturbance --seed)".into(),
        },
        text(
            "floor_kind",
            vr::FLOOR_KIND,
            "colored-delivered",
            format!("built-in floor disturbance ({floors}), as mrsim disturbance --kind"),
        ),
        text(
            "floor_record",
            vr::FLOOR_RECORD,
            "",
            "a measured floor record instead (CSV whose header names its units, as mrsim run --record reads it, resampled to floor_dt_s): a file under resources/ or an absolute path; empty: synthesize floor_kind. The run then lasts the record",
        ),
    ]
}

/// The outputs other than the legs': leg count, limit counters, cabinet, top corner, floor.
fn body_outputs() -> Vec<Variable> {
    use Causality::Output;
    let mut v = vec![Variable {
        name: "leg_count".into(),
        vr: vr::LEG_COUNT,
        causality: Output,
        kind: Kind::Integer { start: None, range: None },
        description: format!(
            "legs of the configuration (at most {MAX_LEGS}); legs beyond it read zero"
        ),
    }];
    v.extend(EVENT_OUTPUTS.iter().enumerate().map(|(k, (name, description))| Variable {
        name: (*name).into(),
        vr: vr::EVENTS + k as u32,
        causality: Output,
        kind: Kind::Integer { start: None, range: None },
        description: (*description).into(),
    }));
    v.extend(BODY_OUTPUTS.iter().enumerate().map(|(k, (name, unit, description))| {
        Variable::real(*name, vr::BODY + k as u32, Output, unit, None, *description)
    }));
    v
}

/// Leg `n`'s (from 1) input and outputs.
fn leg_variables(n: usize) -> Vec<Variable> {
    let base = leg_force_vr(n);
    let mut v = vec![Variable::real(
        format!("leg{n}_damper_force_n"),
        base,
        Causality::Input,
        "N",
        Some(0.0),
        format!("leg {n}'s damper force on the body along its axis f_d (4.22), held over the step"),
    )];
    v.extend(LEG_OUTPUTS.iter().enumerate().map(|(k, (name, unit, description))| {
        Variable::real(
            format!("leg{n}_{name}"),
            base + 1 + k as u32,
            Causality::Output,
            unit,
            None,
            format!("leg {n}: {description}"),
        )
    }));
    v
}

/// The FMU's interface, built once.
pub fn interface() -> &'static Interface {
    static INTERFACE: std::sync::OnceLock<Interface> = std::sync::OnceLock::new();
    INTERFACE.get_or_init(|| {
        let mut variables = plant_parameters();
        variables.extend(floor_parameters());
        variables.extend(body_outputs());
        variables.extend((1..=MAX_LEGS).flat_map(leg_variables));
        Interface::new(
            MODEL_IDENTIFIER,
            "The cabinet suspension plant of Semi-Active Six Degree of Freedom Vibration Control: a URDF configuration as a Rapier multibody (or the small-angle model 4.41) on a synthesized floor, taking each leg's damper force and giving each leg the signals the MRDamperLeg FMU takes, and the table 5.1 top-corner response",
            concat!("mrsim-plant-fmu ", env!("CARGO_PKG_VERSION")),
            &UNITS,
            [0.0, 60.0, 0.001],
            variables,
        )
    })
}

/// The GUID, derived from the interface.
pub fn guid() -> String {
    interface().guid()
}

/// `modelDescription.xml`.
pub fn model_description() -> String {
    interface().model_description()
}

/// `documentation/index.html`: the model, its timing and the variable table.
pub fn documentation_html() -> String {
    format!(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{id} FMU</title></head>
<body>
<h1>{id}: the cabinet suspension plant (FMI 2.0 Co-Simulation)</h1>
<p>GUID <code>{guid}</code>. One instance is one suspension without its dampers' forces: the
configuration URDF (from <code>resources/</code> or an absolute path) built as the Rapier multibody
scene of mrsim, or as the small-angle reference plant of chapter 4 (4.41), on a floor synthesized
from the built-in disturbance spectra. Pair it with one MRDamperLeg FMU per leg.</p>
<h2>Timing</h2>
<p>The plant starts at static equilibrium (the springs preloaded against the dampers' rest forces at
<code>temperature_c</code>). <code>fmi2DoStep(t, h)</code> holds the damper forces set at t over the step
and advances the plant to t + h; the outputs are the state at the current communication point. The
top-corner acceleration is the absolute acceleration of the <code>top_corner</code> accelerometer along the
cabinet's body axes (table 5.1); it reads zero before the first step. FMU states hold the plant itself
(its bodies and joint impulses, or the reference plant's state vector), the floor as it was read
and the limit events: restoring one is bit-exact and costs the same at any time of the run, and it
never reads the floor's file again.</p>
<h2>Legs</h2>
<p>The FMU declares {max} legs; <code>leg_count</code> is the configuration's. Legs beyond it read zero
and their force inputs are ignored.</p>
<h2>Variables</h2>
<table border="1"><tr><th>name</th><th>value reference</th><th>causality</th><th>type</th><th>unit</th><th>start</th><th>description</th></tr>
{rows}</table>
</body></html>
"#,
        id = MODEL_IDENTIFIER,
        guid = guid(),
        max = MAX_LEGS,
        rows = interface().html_rows(),
    )
}
