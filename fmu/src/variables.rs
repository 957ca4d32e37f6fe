//! The FMU's variable table — the one list from which the code, `modelDescription.xml`, the GUID
//! and the documentation are all derived.

use models::control::{ControlMode, Skyhook, SlidingMode, SlidingModeBounds};
use quick_xml::Writer;
use quick_xml::events::{BytesDecl, Event};
use std::io;

/// The FMI model identifier: the binary is `binaries/linux64/MRDamperLeg.so`.
pub const MODEL_IDENTIFIER: &str = "MRDamperLeg";

/// Causality of a variable (FMI 2.0, 2.2.7).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Set by the importer every step.
    Input,
    /// Computed by the FMU.
    Output,
    /// Fixed before initialization ends.
    Parameter,
}

/// Type and start value of a variable.
#[derive(Debug, Clone, PartialEq)]
pub enum Kind {
    /// A real with its unit and start value (None for calculated outputs).
    Real {
        /// Unit name from the unit definitions.
        unit: &'static str,
        /// Start value.
        start: Option<f64>,
    },
    /// The control-mode enumeration.
    ControlMode {
        /// Start value.
        start: i32,
    },
    /// A string.
    String {
        /// Start value.
        start: &'static str,
    },
}

/// One scalar variable.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// Name.
    pub name: &'static str,
    /// Value reference (unique within its type).
    pub vr: u32,
    /// Causality.
    pub causality: Causality,
    /// Type, unit and start.
    pub kind: Kind,
    /// Description, with the dissertation equation where one applies.
    pub description: &'static str,
}

/// The `control_mode` enumeration of the FMU: one value per leg control law.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(i32)]
pub enum ControlModeValue {
    /// Control Off: 0 A (5.4).
    Off = 1,
    /// Passive On: φ_max.
    PassiveOn = 2,
    /// Decentralized Skyhook (4.64–4.65).
    Skyhook = 3,
    /// Decentralized Sliding Mode (4.79, 4.88).
    SlidingMode = 4,
    /// Force commanded by the master (centralized control, 4.110).
    ForceCommand = 5,
}

impl ControlModeValue {
    /// Every value, in enumeration order.
    pub const ALL: [Self; 5] =
        [Self::Off, Self::PassiveOn, Self::Skyhook, Self::SlidingMode, Self::ForceCommand];

    /// The enumeration item's name in the model description.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Off => "off",
            Self::PassiveOn => "passive_on",
            Self::Skyhook => "skyhook",
            Self::SlidingMode => "sliding_mode",
            Self::ForceCommand => "force_command",
        }
    }

    /// The enumeration item's description in the model description.
    pub const fn description(self) -> &'static str {
        match self {
            Self::Off => "Control Off: 0 A (5.4)",
            Self::PassiveOn => "Passive On: phi_max",
            Self::Skyhook => "decentralized Skyhook (4.64-4.65)",
            Self::SlidingMode => "decentralized Sliding Mode (4.79, 4.88)",
            Self::ForceCommand => "force commanded by the master (centralized control, 4.110)",
        }
    }

    /// "1=off, 2=passive_on, …" for error messages.
    pub fn list() -> String {
        Self::ALL
            .iter()
            .map(|m| format!("{}={}", *m as i32, m.name()))
            .collect::<Vec<_>>()
            .join(", ")
    }
}

impl TryFrom<i32> for ControlModeValue {
    type Error = i32;

    /// The enumeration item of `value`, or `value` back when it is none.
    fn try_from(value: i32) -> Result<Self, i32> {
        Self::ALL.into_iter().find(|m| *m as i32 == value).ok_or(value)
    }
}

impl From<&ControlMode> for ControlModeValue {
    fn from(mode: &ControlMode) -> Self {
        match mode {
            ControlMode::Off => Self::Off,
            ControlMode::PassiveOn => Self::PassiveOn,
            ControlMode::Skyhook(_) => Self::Skyhook,
            ControlMode::SlidingMode(_) => Self::SlidingMode,
            ControlMode::ForceCommand => Self::ForceCommand,
        }
    }
}

/// The control modes of the `control_mode` enumeration: (name, value, description), from
/// [`ControlModeValue`].
pub const CONTROL_MODES: [(&str, i32, &str); 5] = {
    const fn row(m: ControlModeValue) -> (&'static str, i32, &'static str) {
        (m.name(), m as i32, m.description())
    }
    let all = ControlModeValue::ALL;
    [row(all[0]), row(all[1]), row(all[2]), row(all[3]), row(all[4])]
};

/// The leg control law of the `control_mode` enumeration value `value` with the gains at their
/// default values (5.4); `None` for a value outside the enumeration.
pub fn default_control_mode(value: i32) -> Option<ControlMode> {
    Some(match ControlModeValue::try_from(value).ok()? {
        ControlModeValue::Off => ControlMode::Off,
        ControlModeValue::PassiveOn => ControlMode::PassiveOn,
        ControlModeValue::Skyhook => ControlMode::Skyhook(Skyhook::default()),
        ControlModeValue::SlidingMode => ControlMode::SlidingMode(SlidingMode::default()),
        ControlModeValue::ForceCommand => ControlMode::ForceCommand,
    })
}

/// The `control_mode` enumeration value of a leg control law.
pub fn control_mode_value(mode: &ControlMode) -> i32 {
    ControlModeValue::from(mode) as i32
}

/// Unit definitions: name and SI base-unit exponents (kg, m, s, A, K, rad) plus offset.
pub const UNITS: [(&str, [i32; 6], f64); 13] = [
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
    pub const SKYHOOK_GAIN: u32 = 10;
    pub const SMC_GAIN: u32 = 11;
    pub const PHI_MAX: u32 = 12;
    pub const COIL_LAG: u32 = 13;
    pub const Q_STAR: u32 = 14;
    pub const CHARACTERIZATION_TEMPERATURE: u32 = 15;
    /// First of the fifteen Sliding Mode bounds (4.73), in [`super::SMC_BOUNDS`] order.
    pub const SMC_BOUNDS: u32 = 16;
    pub const FORCE: u32 = 50;
    pub const CURRENT_CMD: u32 = 51;
    pub const CURRENT: u32 = 52;
    pub const POWER: u32 = 53;
    pub const DESIRED_FORCE: u32 = 54;
    pub const CONTROL_MODE: u32 = 100;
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
    name: &'static str,
    vr: u32,
    causality: Causality,
    unit: &'static str,
    start: Option<f64>,
    description: &'static str,
) -> Variable {
    Variable { name, vr, causality, kind: Kind::Real { unit, start }, description }
}

/// The variable table, built once. Start values come from the library's defaults (5.4, 4.73,
/// 3.5.3).
pub fn table() -> &'static [Variable] {
    static TABLE: std::sync::OnceLock<Vec<Variable>> = std::sync::OnceLock::new();
    TABLE.get_or_init(build)
}

/// The variable with value reference `vr`, if any.
pub fn by_vr(vr: u32) -> Option<&'static Variable> {
    // Looked up for every value of every get and set on every step: the value references are
    // small, so a table indexed by them (no hashing) keeps the FMU's call overhead down.
    static INDEX: std::sync::OnceLock<Vec<Option<usize>>> = std::sync::OnceLock::new();
    let index = INDEX.get_or_init(|| {
        let len = table().iter().map(|v| v.vr as usize + 1).max().unwrap_or(0);
        let mut index = vec![None; len];
        for (i, v) in table().iter().enumerate() {
            index[v.vr as usize] = Some(i);
        }
        index
    });
    index.get(vr as usize).copied().flatten().map(|i| &table()[i])
}

/// A copy of the variable table.
pub fn variables() -> Vec<Variable> {
    table().to_vec()
}

/// The variable table: inputs, parameters, Sliding Mode bounds, outputs, enumeration, string.
fn build() -> Vec<Variable> {
    let mut v = input_variables();
    v.extend(controller_parameters());
    v.extend(leg_parameters());
    v.extend(smc_bound_parameters());
    v.extend(output_variables());
    v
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

/// The leg parameters: largest current, coil lag, static stroke and characterization temperature.
fn leg_parameters() -> Vec<Variable> {
    use Causality::*;
    use models::leg::defaults;
    vec![
        real(
            "phi_max_a",
            vr::PHI_MAX,
            Parameter,
            "A",
            Some(defaults::PHI_MAX_A),
            "largest coil current (4.56)",
        ),
        real(
            "coil_lag_s",
            vr::COIL_LAG,
            Parameter,
            "s",
            Some(defaults::COIL_LAG_S),
            "coil and power-supply time constant tau (4.42), 25 ms from 5.4",
        ),
        real(
            "q_star_m",
            vr::Q_STAR,
            Parameter,
            "m",
            Some(defaults::Q_STAR_M),
            "static stroke q* (4.22), mid-stroke of the 6 in gse damper",
        ),
        real(
            "characterization_temperature_c",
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

/// The outputs, the control-mode enumeration and the data-set string.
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
        Variable {
            name: "control_mode",
            vr: vr::CONTROL_MODE,
            causality: Parameter,
            kind: Kind::ControlMode { start: ControlModeValue::Skyhook as i32 },
            description: "control law",
        },
        Variable {
            name: "dataset",
            vr: vr::DATASET,
            causality: Parameter,
            kind: Kind::String { start: defaults::DATASET },
            description: "damper data set: a file name under resources/ (gse, efv or NAME.toml) or an absolute path",
        },
    ]
}

/// The GUID: a name-based (SHA-1, version 5) UUID of the canonical text of the variable table,
/// so that any change of the interface changes it.
pub fn guid() -> String {
    let mut canonical = String::from(MODEL_IDENTIFIER);
    for v in variables() {
        canonical.push_str(&format!("|{}:{}:{:?}:{:?}", v.name, v.vr, v.causality, v.kind));
    }
    for (n, value, _) in CONTROL_MODES {
        canonical.push_str(&format!("|mode {n}={value}"));
    }
    let namespace = uuid::Uuid::NAMESPACE_URL;
    format!("{{{}}}", uuid::Uuid::new_v5(&namespace, canonical.as_bytes()))
}

fn fmt_real(x: f64) -> String {
    format!("{x:?}")
}

/// `modelDescription.xml`, written from [`variables`].
pub fn model_description() -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    write_model_description(&mut w).expect("writing to memory cannot fail");
    String::from_utf8(w.into_inner()).expect("quick-xml writes UTF-8")
}

/// Writes `modelDescription.xml` into `w`: the root element, then one section after another.
fn write_model_description(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    let vars = variables();
    let guid = guid();
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    w.create_element("fmiModelDescription")
        .with_attributes([
            ("fmiVersion", "2.0"),
            ("modelName", MODEL_IDENTIFIER),
            ("guid", guid.as_str()),
            ("description", "MR damper (lumped model 2.16/4.22, current-quadratic 4.52, temperature tables) with its decentralized leg controller and coil lag (4.42), after Semi-Active Six Degree of Freedom Vibration Control"),
            ("generationTool", concat!("mrsim-fmu ", env!("CARGO_PKG_VERSION"))),
            ("variableNamingConvention", "flat"),
            ("numberOfEventIndicators", "0"),
        ])
        .write_inner_content(|w| {
            write_co_simulation(w)?;
            write_unit_definitions(w)?;
            write_type_definitions(w)?;
            write_log_categories(w)?;
            write_default_experiment(w)?;
            write_model_variables(w, &vars)?;
            write_model_structure(w, &vars)?;
            Ok(())
        })?;
    Ok(())
}

/// The `CoSimulation` element: the model identifier and the capability flags.
fn write_co_simulation(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    w.create_element("CoSimulation")
        .with_attributes([
            ("modelIdentifier", MODEL_IDENTIFIER),
            ("canHandleVariableCommunicationStepSize", "true"),
            ("canInterpolateInputs", "false"),
            ("canBeInstantiatedOnlyOncePerProcess", "false"),
            ("canNotUseMemoryManagementFunctions", "true"),
            ("canGetAndSetFMUstate", "true"),
            ("canSerializeFMUstate", "true"),
            ("providesDirectionalDerivative", "false"),
        ])
        .write_empty()?;
    Ok(())
}

/// The `UnitDefinitions` element, from [`UNITS`].
fn write_unit_definitions(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    w.create_element("UnitDefinitions").write_inner_content(|w| {
        for (name, exps, offset) in UNITS {
            let names = ["kg", "m", "s", "A", "K", "rad"];
            let vals: Vec<(String, String)> = names
                .iter()
                .zip(exps)
                .filter(|(_, e)| *e != 0)
                .map(|(n, e)| (n.to_string(), e.to_string()))
                .chain((offset != 0.0).then(|| ("offset".to_string(), fmt_real(offset))))
                .collect();
            w.create_element("Unit").with_attribute(("name", name)).write_inner_content(|w| {
                w.create_element("BaseUnit")
                    .with_attributes(vals.iter().map(|(a, b)| (a.as_str(), b.as_str())))
                    .write_empty()?;
                Ok(())
            })?;
        }
        Ok(())
    })?;
    Ok(())
}

/// The `TypeDefinitions` element: the `ControlMode` enumeration, from [`CONTROL_MODES`].
fn write_type_definitions(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    w.create_element("TypeDefinitions").write_inner_content(|w| {
        w.create_element("SimpleType")
            .with_attribute(("name", "ControlMode"))
            .write_inner_content(|w| {
                w.create_element("Enumeration").write_inner_content(|w| {
                    for (name, value, desc) in CONTROL_MODES {
                        let value = value.to_string();
                        w.create_element("Item")
                            .with_attributes([
                                ("name", name),
                                ("value", value.as_str()),
                                ("description", desc),
                            ])
                            .write_empty()?;
                    }
                    Ok(())
                })?;
                Ok(())
            })?;
        Ok(())
    })?;
    Ok(())
}

/// The `LogCategories` element, from [`LOG_CATEGORIES`].
fn write_log_categories(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    w.create_element("LogCategories").write_inner_content(|w| {
        for (name, desc) in LOG_CATEGORIES {
            w.create_element("Category")
                .with_attributes([("name", name), ("description", desc)])
                .write_empty()?;
        }
        Ok(())
    })?;
    Ok(())
}

/// The `DefaultExperiment` element.
fn write_default_experiment(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    w.create_element("DefaultExperiment")
        .with_attributes([("startTime", "0.0"), ("stopTime", "1.0"), ("stepSize", "0.001")])
        .write_empty()?;
    Ok(())
}

/// The `ModelVariables` element: one `ScalarVariable` per entry of `vars`.
fn write_model_variables(w: &mut Writer<Vec<u8>>, vars: &[Variable]) -> io::Result<()> {
    w.create_element("ModelVariables").write_inner_content(|w| {
        for v in vars {
            write_scalar_variable(w, v)?;
        }
        Ok(())
    })?;
    Ok(())
}

/// One `ScalarVariable` element with its causality, variability and initial attributes.
fn write_scalar_variable(w: &mut Writer<Vec<u8>>, v: &Variable) -> io::Result<()> {
    let (causality, variability, initial) = match (v.causality, &v.kind) {
        (Causality::Input, _) => ("input", "continuous", None),
        (Causality::Output, _) => ("output", "continuous", Some("calculated")),
        (Causality::Parameter, _) => ("parameter", "fixed", Some("exact")),
    };
    let vr = v.vr.to_string();
    let mut attrs = vec![
        ("name", v.name),
        ("valueReference", vr.as_str()),
        ("description", v.description),
        ("causality", causality),
        ("variability", variability),
    ];
    if let Some(i) = initial {
        attrs.push(("initial", i));
    }
    w.create_element("ScalarVariable")
        .with_attributes(attrs)
        .write_inner_content(|w| write_variable_type(w, &v.kind))?;
    Ok(())
}

/// The type element of a `ScalarVariable` (`Real`, `Enumeration` or `String`) with its start.
fn write_variable_type(w: &mut Writer<Vec<u8>>, kind: &Kind) -> io::Result<()> {
    match kind {
        Kind::Real { unit, start } => {
            let s = start.map(fmt_real);
            let mut a = Vec::new();
            if !unit.is_empty() {
                a.push(("unit", *unit));
            }
            if let Some(s) = &s {
                a.push(("start", s.as_str()));
            }
            w.create_element("Real").with_attributes(a).write_empty()?;
        }
        Kind::ControlMode { start } => {
            let s = start.to_string();
            w.create_element("Enumeration")
                .with_attributes([("declaredType", "ControlMode"), ("start", s.as_str())])
                .write_empty()?;
        }
        Kind::String { start } => {
            w.create_element("String").with_attribute(("start", *start)).write_empty()?;
        }
    }
    Ok(())
}

/// The `ModelStructure` element: every output as an output and as an initial unknown, by its
/// 1-based index in `vars`.
fn write_model_structure(w: &mut Writer<Vec<u8>>, vars: &[Variable]) -> io::Result<()> {
    let outputs: Vec<String> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, _)| (i + 1).to_string())
        .collect();
    w.create_element("ModelStructure").write_inner_content(|w| {
        for tag in ["Outputs", "InitialUnknowns"] {
            w.create_element(tag).write_inner_content(|w| {
                for index in &outputs {
                    w.create_element("Unknown")
                        .with_attribute(("index", index.as_str()))
                        .write_empty()?;
                }
                Ok(())
            })?;
        }
        Ok(())
    })?;
    Ok(())
}

/// Log categories (FMI 2.0, 2.2.4).
pub const LOG_CATEGORIES: [(&str, &str); 3] = [
    ("logStatusError", "calls that return fmi2Error, with the reason"),
    ("logStatusWarning", "calls that return fmi2Warning"),
    ("logAll", "every call"),
];

/// `documentation/index.html`: the variable table and the model equations.
pub fn documentation_html() -> String {
    let esc = |s: &str| s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;");
    let mut rows = String::new();
    for v in variables() {
        let (ty, unit, start) = match &v.kind {
            Kind::Real { unit, start } => ("Real", *unit, start.map(fmt_real).unwrap_or_default()),
            Kind::ControlMode { start } => ("Enumeration ControlMode", "", start.to_string()),
            Kind::String { start } => ("String", "", start.to_string()),
        };
        rows.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{:?}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            v.name, v.vr, v.causality, ty, unit, esc(&start), esc(v.description)
        ));
    }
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
