//! The FMU's variable table — the one list from which the code, `modelDescription.xml`, the GUID
//! and the documentation are all derived.

use fmi_export::description::{Interface, Unit, html_escape};
pub use models::control::mode_value::{
    CONTROL_MODES, ControlModeValue, control_mode_value, default_control_mode,
};
use models::control::{SlidingMode, SlidingModeBounds};

/// The FMI model identifier: the binary is `binaries/linux64/MRDamperLeg.so`.
pub const MODEL_IDENTIFIER: &str = "MRDamperLeg";

pub use fmi_export::{Causality, Kind, Variable};

/// Unit definitions: name and SI base-unit exponents (kg, m, s, A, K, rad) plus offset.
pub const UNITS: [Unit; 13] = [
    ("N", [1, 1, -2, 0, 0, 0], 0.0),
    ("m", [0, 1, 0, 0, 0, 0], 0.0),
    ("m/s", [0, 1, -1, 0, 0, 0], 0.0),
    ("m/s2", [0, 1, -2, 0, 0, 0], 0.0),
    ("A", [0, 0, 0, 1, 0, 0], 0.0),
    ("W", [1, 2, -3, 0, 0, 0], 0.0),
    ("degC", [0, 0, 0, 0, 1, 0], 273.15),
    ("s", [0, 0, 1, 0, 0, 0], 0.0),
    ("1/s", [0, 0, -1, 0, 0, 0], 0.0),
    ("N.s/m", [1, 0, -1, 0, 0, 0], 0.0),
    ("N/m", [1, 0, -2, 0, 0, 0], 0.0),
    ("kg", [1, 0, 0, 0, 0, 0], 0.0),
    ("rad", [0, 0, 0, 0, 0, 1], 0.0),
];

/// Value references of the inputs, outputs and parameters.
pub mod vr {
    #![allow(missing_docs)]
    pub const STROKE: u32 = 0;
    pub const STROKE_VELOCITY: u32 = 1;
    pub const STROKE_ACCELERATION: u32 = 2;
    pub const UPPER_VELOCITY_Z: u32 = 3;
    pub const UPPER_DISPLACEMENT_Z: u32 = 4;
    pub const FORCE_COMMAND: u32 = 5;
    pub const TEMPERATURE: u32 = 6;
    /// First of the accelerometer's three inputs (x, y, z body axes).
    pub const ACCEL_BODY: u32 = 7;
    pub const SKYHOOK_GAIN: u32 = 10;
    pub const SMC_GAIN: u32 = 11;
    pub const PHI_MAX: u32 = 12;
    pub const COIL_LAG: u32 = 13;
    pub const Q_STAR: u32 = 14;
    pub const CHARACTERIZATION_TEMPERATURE: u32 = 15;
    /// First of the fifteen Sliding Mode bounds (4.73), in [`super::SMC_BOUNDS`] order.
    pub const SMC_BOUNDS: u32 = 16;
    pub const IC_BOX_SAMPLE_RATE: u32 = 31;
    pub const IC_BOX_HIGHPASS: u32 = 32;
    pub const IC_BOX_NOISE_SCALE: u32 = 33;
    pub const FORCE: u32 = 50;
    pub const CURRENT_CMD: u32 = 51;
    pub const CURRENT: u32 = 52;
    pub const POWER: u32 = 53;
    pub const DESIRED_FORCE: u32 = 54;
    pub const CONTROL_MODE: u32 = 100;
    pub const SENSING: u32 = 101;
    pub const IC_BOX_SEED: u32 = 102;
    pub const DATASET: u32 = 200;
}

/// Accessor of one field of [`SlidingModeBounds`].
pub type BoundField = fn(&mut SlidingModeBounds) -> &mut f64;

/// The Sliding Mode bounds of (4.66)–(4.73) as parameters: name, unit, accessor.
pub const SMC_BOUNDS: [(&str, &str, BoundField); 15] = [
    ("smc_k_a_min_n_per_m", "N/m", |b| &mut b.k_a_min),
    ("smc_k_a_max_n_per_m", "N/m", |b| &mut b.k_a_max),
    ("smc_c_min_n_s_per_m", "N.s/m", |b| &mut b.c_min),
    ("smc_c_max_n_s_per_m", "N.s/m", |b| &mut b.c_max),
    ("smc_m_n_min_kg", "kg", |b| &mut b.m_n_min),
    ("smc_m_n_max_kg", "kg", |b| &mut b.m_n_max),
    ("smc_theta_min_rad", "rad", |b| &mut b.theta_min),
    ("smc_theta_max_rad", "rad", |b| &mut b.theta_max),
    ("smc_k_a_hat_n_per_m", "N/m", |b| &mut b.k_a_hat),
    ("smc_c_hat_n_s_per_m", "N.s/m", |b| &mut b.c_hat),
    ("smc_m_n_hat_kg", "kg", |b| &mut b.m_n_hat),
    ("smc_theta_hat_rad", "rad", |b| &mut b.theta_hat),
    ("smc_k_a_bar_n_per_m", "N/m", |b| &mut b.k_a_bar),
    ("smc_c_bar_n_s_per_m", "N.s/m", |b| &mut b.c_bar),
    ("smc_mu", "", |b| &mut b.mu),
];

fn real(
    name: &str,
    vr: u32,
    causality: Causality,
    unit: &'static str,
    start: Option<f64>,
    description: &str,
) -> Variable {
    Variable::real(name, vr, causality, unit, start, description)
}

/// The FMU's interface, built once. Start values come from the library's defaults (5.4, 4.73,
/// 3.5.3).
pub fn interface() -> &'static Interface {
    static INTERFACE: std::sync::OnceLock<Interface> = std::sync::OnceLock::new();
    INTERFACE.get_or_init(|| {
        Interface::new(
            MODEL_IDENTIFIER,
            "MR damper (lumped model 2.16/4.22, current-quadratic 4.52, temperature tables) with its decentralized leg controller and coil lag (4.42), after Semi-Active Six Degree of Freedom Vibration Control",
            concat!("mrsim-fmu ", env!("CARGO_PKG_VERSION")),
            &UNITS,
            [0.0, 1.0, 0.001],
            build(),
        )
    })
}

/// The variable table.
pub fn table() -> &'static [Variable] {
    &interface().variables
}

/// The variable with value reference `vr`, if any.
pub fn by_vr(vr: u32) -> Option<&'static Variable> {
    interface().by_vr(vr)
}

/// A copy of the variable table.
pub fn variables() -> Vec<Variable> {
    table().to_vec()
}

/// The variable table: inputs, parameters, Sliding Mode bounds, outputs, control mode, string.
fn build() -> Vec<Variable> {
    let mut v = input_variables();
    v.extend(accelerometer_inputs());
    v.extend(controller_parameters());
    v.extend(leg_parameters());
    v.extend(smc_bound_parameters());
    v.extend(sensing_parameters());
    v.extend(output_variables());
    v
}

/// The IC box's accelerometer at the upper attachment (4.58), read only with `sensing` =
/// ic-box; its start values are the reading at rest, level.
fn accelerometer_inputs() -> Vec<Variable> {
    models::leg::LegInputs::ACCEL_NAMES
        .iter()
        .zip(["x", "y", "z"])
        .enumerate()
        .map(|(k, (name, axis))| {
            let rest = if axis == "z" { models::units::G } else { 0.0 };
            real(
                name,
                vr::ACCEL_BODY + k as u32,
                Causality::Input,
                "m/s2",
                Some(rest),
                &format!(
                    "IC box: specific force a - g at the upper attachment along body {axis} (what an accelerometer reads: +g on z at rest); used with sensing = ic-box"
                ),
            )
        })
        .collect()
}

/// The sensing parameters an importer sets, by name: the Integers and the Reals.
pub type SensingValues = ([(&'static str, i32); 2], [(&'static str, f64); 3]);

/// The sensing parameters of leg `index` under `sensing`, as an importer sets them: the
/// Integers (kind, the leg's own seed) and the Reals (rate, high-pass, noise scale); or why the
/// seed does not fit the FMU's Integer.
pub fn sensing_values(
    sensing: &models::control::ic_box::SensingSettings,
    index: usize,
) -> Result<SensingValues, String> {
    let seed = sensing.seed.checked_add(index as u64).and_then(|s| i32::try_from(s).ok());
    let seed = seed.ok_or_else(|| {
        format!(
            "the IC box seed {} + leg {index} does not fit the FMU's Integer ic_box_seed (at most {})",
            sensing.seed,
            i32::MAX
        )
    })?;
    Ok((
        [(parameter::SENSING, sensing.kind.value()), (parameter::IC_BOX_SEED, seed)],
        [
            (parameter::IC_BOX_SAMPLE_RATE_HZ, sensing.sample_rate_hz),
            (parameter::IC_BOX_HIGHPASS_HZ, sensing.highpass_hz),
            (parameter::IC_BOX_NOISE_SCALE, sensing.noise_scale),
        ],
    ))
}

/// The sensing (Integer), and the IC box's rate, high-pass, noise scale and seed.
fn sensing_parameters() -> Vec<Variable> {
    use Causality::*;
    use models::control::ic_box::{self as ic, SensingKind, SensingSettings};
    let d = SensingSettings::default();
    vec![
        Variable {
            name: parameter::SENSING.into(),
            vr: vr::SENSING,
            causality: Parameter,
            kind: Kind::Integer {
                start: Some(SensingKind::Ideal.value()),
                range: Some((SensingKind::Ideal.value(), SensingKind::IcBox.value())),
            },
            description: format!(
                "what the controller works from: {} (ideal: the stroke and upper-attachment inputs as given; ic-box: the IC box of 5.4 estimates them from the accelerometer and stroke inputs)",
                SensingKind::list()
            ),
        },
        real(
            parameter::IC_BOX_SAMPLE_RATE_HZ,
            vr::IC_BOX_SAMPLE_RATE,
            Parameter,
            "1/s",
            Some(d.sample_rate_hz),
            &format!("IC box sample-and-hold rate [Hz], reconstructed ({} Hz)", ic::SAMPLE_RATE_HZ),
        ),
        real(
            parameter::IC_BOX_HIGHPASS_HZ,
            vr::IC_BOX_HIGHPASS,
            Parameter,
            "1/s",
            Some(d.highpass_hz),
            "IC box integrators' high-pass corner [Hz] against drift (4.3.2), reconstructed",
        ),
        real(
            parameter::IC_BOX_NOISE_SCALE,
            vr::IC_BOX_NOISE_SCALE,
            Parameter,
            "",
            Some(d.noise_scale),
            "IC box sensor noise as a multiple of the data sheets' (0: noiseless)",
        ),
        Variable {
            name: parameter::IC_BOX_SEED.into(),
            vr: vr::IC_BOX_SEED,
            causality: Parameter,
            kind: Kind::Integer { start: Some(d.seed as i32), range: Some((0, i32::MAX)) },
            description: "seed of the IC box's noise stream (give each leg its own)".into(),
        },
    ]
}

/// The inputs: the leg's stroke state, the upper attachment's motion, the force command and the
/// temperature.
fn input_variables() -> Vec<Variable> {
    use Causality::*;
    use models::leg::defaults;
    vec![
        real(
            "stroke_m",
            vr::STROKE,
            Input,
            "m",
            Some(defaults::Q_STAR_M),
            "damper stroke q from full extension, negative in compression (4.23)",
        ),
        real(
            "stroke_velocity_mps",
            vr::STROKE_VELOCITY,
            Input,
            "m/s",
            Some(0.0),
            "stroke velocity (4.25)",
        ),
        real(
            "stroke_acceleration_mps2",
            vr::STROKE_ACCELERATION,
            Input,
            "m/s2",
            Some(0.0),
            "stroke acceleration (4.26)",
        ),
        real(
            "upper_velocity_z_mps",
            vr::UPPER_VELOCITY_Z,
            Input,
            "m/s",
            Some(0.0),
            "absolute velocity of the upper attachment along the body vertical (4.64)",
        ),
        real(
            "upper_displacement_z_m",
            vr::UPPER_DISPLACEMENT_Z,
            Input,
            "m",
            Some(0.0),
            "absolute displacement of the upper attachment along the body vertical from static (4.75)",
        ),
        real(
            "force_command_n",
            vr::FORCE_COMMAND,
            Input,
            "N",
            Some(0.0),
            "desired force on the body in force_command mode (centralized control, 4.110)",
        ),
        real(
            "temperature_c",
            vr::TEMPERATURE,
            Input,
            "degC",
            Some(defaults::TEMPERATURE_C),
            "operating temperature of the damper",
        ),
    ]
}

/// The control-law gains (5.4).
fn controller_parameters() -> Vec<Variable> {
    use Causality::*;
    let sky = models::control::Skyhook::default();
    let smc = SlidingMode::default();
    vec![
        real(
            "skyhook_gain_n_s_per_m",
            vr::SKYHOOK_GAIN,
            Parameter,
            "N.s/m",
            Some(sky.gain_n_s_per_m),
            "Skyhook gain G (4.64), 7000 N s/m from 5.4",
        ),
        real(
            "smc_gain_per_s",
            vr::SMC_GAIN,
            Parameter,
            "1/s",
            Some(smc.gain_per_s),
            "Sliding Mode surface slope G (4.75), 7.5 1/s from 5.4",
        ),
    ]
}

/// The names of the leg's parameters, as importers set them (`mrsim run`'s legs, the SSP's
/// parameter sets): the variable table and every importer of ours spell them here.
pub mod parameter {
    /// Largest coil current φ_max [A] (4.56).
    pub const PHI_MAX_A: &str = "phi_max_a";
    /// Coil and power-supply time constant τ [s] (4.42).
    pub const COIL_LAG_S: &str = "coil_lag_s";
    /// Static stroke q* [m] (4.22).
    pub const Q_STAR_M: &str = "q_star_m";
    /// Temperature of the controller's damper model [°C] (3.5.3).
    pub const CHARACTERIZATION_TEMPERATURE_C: &str = "characterization_temperature_c";
    /// The control law, an Integer (`models::control::mode_value`).
    pub const CONTROL_MODE: &str = "control_mode";
    /// The damper data set: a resource name or an absolute path.
    pub const DATASET: &str = "dataset";
    /// The sensing, an Integer (`models::control::ic_box::SensingKind::value`).
    pub const SENSING: &str = "sensing";
    /// The IC box's sample-and-hold rate [Hz].
    pub const IC_BOX_SAMPLE_RATE_HZ: &str = "ic_box_sample_rate_hz";
    /// The IC box's high-pass corner [Hz].
    pub const IC_BOX_HIGHPASS_HZ: &str = "ic_box_highpass_hz";
    /// The IC box's noise as a multiple of the data sheets'.
    pub const IC_BOX_NOISE_SCALE: &str = "ic_box_noise_scale";
    /// The seed of the IC box's noise, an Integer.
    pub const IC_BOX_SEED: &str = "ic_box_seed";
}

/// The leg parameters: largest current, coil lag, static stroke and characterization temperature.
fn leg_parameters() -> Vec<Variable> {
    use Causality::*;
    use models::leg::defaults;
    vec![
        real(
            parameter::PHI_MAX_A,
            vr::PHI_MAX,
            Parameter,
            "A",
            Some(defaults::PHI_MAX_A),
            "largest coil current (4.56)",
        ),
        real(
            parameter::COIL_LAG_S,
            vr::COIL_LAG,
            Parameter,
            "s",
            Some(defaults::COIL_LAG_S),
            "coil and power-supply time constant tau (4.42), 25 ms from 5.4",
        ),
        real(
            parameter::Q_STAR_M,
            vr::Q_STAR,
            Parameter,
            "m",
            Some(defaults::Q_STAR_M),
            "static stroke q* (4.22), mid-stroke of the 6 in gse damper",
        ),
        real(
            parameter::CHARACTERIZATION_TEMPERATURE_C,
            vr::CHARACTERIZATION_TEMPERATURE,
            Parameter,
            "degC",
            Some(defaults::CHARACTERIZATION_TEMPERATURE_C),
            "temperature of the controller's damper model (3.5.3)",
        ),
    ]
}

/// The fifteen Sliding Mode bounds (4.66)-(4.73), in [`SMC_BOUNDS`] order.
fn smc_bound_parameters() -> Vec<Variable> {
    use Causality::*;
    let mut v = Vec::new();
    let mut bounds = SlidingModeBounds::default();
    for (k, (name, unit, field)) in SMC_BOUNDS.iter().enumerate() {
        let value = *field(&mut bounds);
        v.push(real(
            name,
            vr::SMC_BOUNDS + k as u32,
            Parameter,
            unit,
            Some(value),
            "Sliding Mode parameter range, estimate or bound (4.66)-(4.73)",
        ));
    }
    v
}

/// The outputs, the control mode (an Integer) and the data-set string.
fn output_variables() -> Vec<Variable> {
    use Causality::*;
    use models::leg::defaults;
    vec![
        real(
            "damper_force_n",
            vr::FORCE,
            Output,
            "N",
            None,
            "damper force on the body along the damper axis f_d (4.22)",
        ),
        real(
            "current_cmd_a",
            vr::CURRENT_CMD,
            Output,
            "A",
            None,
            "command current held over the last step (4.53)-(4.56)",
        ),
        real(
            "current_a",
            vr::CURRENT,
            Output,
            "A",
            None,
            "actual coil current after the lag (4.42)",
        ),
        real("power_w", vr::POWER, Output, "W", None, "mechanical power dissipated, -f_d dq/dt"),
        real(
            "desired_force_n",
            vr::DESIRED_FORCE,
            Output,
            "N",
            None,
            "desired force of the control law over the last step",
        ),
        // An Integer rather than an FMI Enumeration: libcosim drops Enumeration variables (it
        // could neither set the law nor read it), while every importer handles an Integer.
        Variable {
            name: parameter::CONTROL_MODE.into(),
            vr: vr::CONTROL_MODE,
            causality: Parameter,
            kind: Kind::Integer {
                start: Some(ControlModeValue::Skyhook as i32),
                range: Some((ControlModeValue::Off as i32, ControlModeValue::ForceCommand as i32)),
            },
            description: format!("control law: {}", ControlModeValue::list()),
        },
        Variable {
            name: parameter::DATASET.into(),
            vr: vr::DATASET,
            causality: Parameter,
            kind: Kind::String { start: defaults::DATASET },
            description: "damper data set: a file name under resources/ (gse, efv or NAME.toml) or an absolute path".into(),
        },
    ]
}

/// The GUID, derived from the interface (any change of it changes the GUID).
pub fn guid() -> String {
    interface().guid()
}

/// `modelDescription.xml`, written from the interface.
pub fn model_description() -> String {
    interface().model_description()
}

/// Log categories (FMI 2.0, 2.2.4).
pub use fmi_export::description::LOG_CATEGORIES;

/// `documentation/index.html`: the variable table and the model equations.
pub fn documentation_html() -> String {
    let esc = html_escape;
    let rows = interface().html_rows();
    let modes: String = CONTROL_MODES
        .iter()
        .map(|(n, v, d)| format!("<li><code>{n}</code> = {v}: {}</li>", esc(d)))
        .collect();
    format!(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{id} FMU</title></head>
<body>
<h1>{id}: MR damper and leg controller (FMI 2.0 Co-Simulation)</h1>
<p>GUID <code>{guid}</code>. One instance is one suspension leg: the damper, its decentralized
controller and its coil lag. Equations from <i>Semi-Active Six Degree of Freedom Vibration Control</i>.</p>
<h2>Model</h2>
<ul>
<li>Damper force on the body (4.22): f_d = f0 &minus; k_d q &minus; c_po q&#775; &minus; m_f q&#776; &minus; f_y tanh((q&#775; + &lambda;1 (q &minus; q*)) &lambda;2),
each parameter quadratic in the actual current &phi; (4.52) and interpolated in the damper temperature.</li>
<li>Control laws: Skyhook &nu; = &minus;G &zdot; clipped when q&#775; &zdot; &lt; 0 (4.64&ndash;4.65); Sliding Mode (4.79) clipped by (4.88);
Off (0 A); Passive On (&phi;_max); force command (the master's centralized decision, 4.110). The desired force is about static
equilibrium; the inverse model (4.53&ndash;4.56), using the controller's damper model at the characterization temperature and the
previous step's &lambda;1, &lambda;2, turns it into the command current &phi;&#770; in [0, &phi;_max].</li>
<li>Coil lag (4.42): &phi;&#775; = (&phi;&#770; &minus; &phi;)/&tau;, integrated exactly over each communication step with &phi;&#770; held.</li>
</ul>
<h2>Sensing</h2>
<p><code>sensing</code> = 0 (ideal): the controller works from the stroke, stroke rates and upper-attachment inputs as given.
<code>sensing</code> = 1 (ic-box): the FMU is the damper's IC box of 5.4 (fig. 5.22). The controller sees only the three
accelerometer inputs (the specific force a &minus; g at the upper attachment in body axes, +9.80665 m/s&sup2; on z at rest) and
the stroke, sampled and held at <code>ic_box_sample_rate_hz</code> with sensor noise (scaled by <code>ic_box_noise_scale</code>,
seeded by <code>ic_box_seed</code>), the &plusmn;6 g range and 12-bit converters; the vertical acceleration is integrated behind a
first-order high-pass at <code>ic_box_highpass_hz</code> (4.3.2), the stroke differentiated behind a 50 Hz low-pass, and the
command current put out through a 12-bit converter and held until the next sample. <code>upper_velocity_z_mps</code> and
<code>upper_displacement_z_m</code> then only start the estimator at the first sample; the stroke's velocity and acceleration
inputs reach only the damper's own force.</p>
<h2>Timing</h2>
<p>Outputs are evaluated at the current communication point from the inputs last set and the actual current (direct
feedthrough). <code>fmi2DoStep(t, h)</code> computes the command from the inputs at t, holds it over the step and advances the
lag to t + h. Any step size is accepted.</p>
<h2>Control modes</h2><ul>{modes}</ul>
<h2>Variables</h2>
<table border="1"><tr><th>name</th><th>value reference</th><th>causality</th><th>type</th><th>unit</th><th>start</th><th>description</th></tr>
{rows}</table>
</body></html>
"#,
        id = MODEL_IDENTIFIER,
        guid = guid()
    )
}
