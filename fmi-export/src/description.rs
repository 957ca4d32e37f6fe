//! An FMU's interface as one table — variables, units, log categories — from which
//! `modelDescription.xml`, the GUID and the documentation's variable table are all derived.

mod fmi3;

use quick_xml::Writer;
use quick_xml::events::{BytesDecl, Event};
use std::io;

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
        /// Unit name from the unit definitions ("" for none).
        unit: &'static str,
        /// Start value.
        start: Option<f64>,
    },
    /// An integer (None for calculated outputs), with its allowed range if it has one.
    Integer {
        /// Start value.
        start: Option<i32>,
        /// Smallest and largest allowed value (`min`, `max`).
        range: Option<(i32, i32)>,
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
    pub name: String,
    /// Value reference: unique over all types in our FMUs, so that one index finds any variable.
    pub vr: u32,
    /// Causality.
    pub causality: Causality,
    /// Type, unit and start.
    pub kind: Kind,
    /// Description, with the dissertation equation where one applies.
    pub description: String,
}

impl Variable {
    /// A Real variable.
    pub fn real(
        name: impl Into<String>,
        vr: u32,
        causality: Causality,
        unit: &'static str,
        start: Option<f64>,
        description: impl Into<String>,
    ) -> Self {
        let (name, description) = (name.into(), description.into());
        Self { name, vr, causality, kind: Kind::Real { unit, start }, description }
    }
}

/// A unit definition: name and SI base-unit exponents (kg, m, s, A, K, rad) plus offset.
pub type Unit = (&'static str, [i32; 6], f64);

/// Everything an FMU declares.
#[derive(Debug, Clone)]
pub struct Interface {
    /// The model identifier: the binary is `binaries/linux64/{identifier}.so`.
    pub identifier: &'static str,
    /// The model description's `description`.
    pub description: &'static str,
    /// The model description's `generationTool`.
    pub generation_tool: &'static str,
    /// Unit definitions.
    pub units: &'static [Unit],
    /// Log categories (FMI 2.0, 2.2.4): name, description.
    pub log_categories: &'static [(&'static str, &'static str)],
    /// Default experiment: start, stop, step [s].
    pub default_experiment: [f64; 3],
    /// The variables.
    pub variables: Vec<Variable>,
    /// Position in `variables` by value reference (built by [`Interface::new`]).
    index: Vec<Option<usize>>,
}

/// Log categories every FMU of ours offers (FMI 2.0, 2.2.4).
pub const LOG_CATEGORIES: [(&str, &str); 3] = [
    ("logStatusError", "calls that return fmi2Error, with the reason"),
    ("logStatusWarning", "calls that return fmi2Warning"),
    ("logAll", "every call"),
];

impl Interface {
    /// The interface of `variables` with its identifier, descriptions, units and default
    /// experiment (start, stop, step [s]); every FMU of ours logs [`LOG_CATEGORIES`]. No FMI
    /// Enumerations: libcosim drops Enumeration variables, so integers carry their values.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        identifier: &'static str,
        description: &'static str,
        generation_tool: &'static str,
        units: &'static [Unit],
        default_experiment: [f64; 3],
        variables: Vec<Variable>,
    ) -> Self {
        // Looked up for every value of every get and set on every step: the value references
        // are small, so a table indexed by them (no hashing) keeps the call overhead down.
        let len = variables.iter().map(|v| v.vr as usize + 1).max().unwrap_or(0);
        let mut index = vec![None; len];
        for (i, v) in variables.iter().enumerate() {
            assert!(index[v.vr as usize].is_none(), "value reference {} used twice", v.vr);
            index[v.vr as usize] = Some(i);
        }
        Self {
            identifier,
            description,
            generation_tool,
            units,
            log_categories: &LOG_CATEGORIES,
            default_experiment,
            variables,
            index,
        }
    }

    /// The variable with value reference `vr`, if any.
    #[inline]
    pub fn by_vr(&self, vr: u32) -> Option<&Variable> {
        self.index.get(vr as usize).copied().flatten().map(|i| &self.variables[i])
    }

    /// The variable named `name`, if any.
    pub fn by_name(&self, name: &str) -> Option<&Variable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// The GUID: a name-based (SHA-1, version 5) UUID of the canonical text of the interface,
    /// so that any change of it changes the GUID.
    pub fn guid(&self) -> String {
        let mut canonical = String::from(self.identifier);
        for v in &self.variables {
            canonical.push_str(&format!("|{}:{}:{:?}:{:?}", v.name, v.vr, v.causality, v.kind));
        }
        let namespace = uuid::Uuid::NAMESPACE_URL;
        format!("{{{}}}", uuid::Uuid::new_v5(&namespace, canonical.as_bytes()))
    }

    /// `modelDescription.xml`.
    pub fn model_description(&self) -> String {
        let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
        self.write_model_description(&mut w).expect("writing to memory cannot fail");
        String::from_utf8(w.into_inner()).expect("quick-xml writes UTF-8")
    }

    /// The rows of the documentation's variable table (`<tr>` elements).
    pub fn html_rows(&self) -> String {
        let mut rows = String::new();
        for v in &self.variables {
            let (ty, unit, start) = match &v.kind {
                Kind::Real { unit, start } => {
                    ("Real".to_string(), *unit, start.map(fmt_real).unwrap_or_default())
                }
                Kind::Integer { start, .. } => {
                    ("Integer".into(), "", start.map(|s| s.to_string()).unwrap_or_default())
                }
                Kind::String { start } => ("String".into(), "", start.to_string()),
            };
            rows.push_str(&format!(
                "<tr><td><code>{}</code></td><td>{}</td><td>{:?}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                v.name, v.vr, v.causality, ty, unit, html_escape(&start), html_escape(&v.description)
            ));
        }
        rows
    }

    /// Writes `modelDescription.xml` into `w`: the root element, then one section after another.
    fn write_model_description(&self, w: &mut Writer<Vec<u8>>) -> io::Result<()> {
        let guid = self.guid();
        w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
        w.create_element("fmiModelDescription")
            .with_attributes([
                ("fmiVersion", "2.0"),
                ("modelName", self.identifier),
                ("guid", guid.as_str()),
                ("description", self.description),
                ("generationTool", self.generation_tool),
                ("variableNamingConvention", "flat"),
                ("numberOfEventIndicators", "0"),
            ])
            .write_inner_content(|w| {
                self.write_co_simulation(w)?;
                self.write_unit_definitions(w)?;
                self.write_log_categories(w)?;
                self.write_default_experiment(w)?;
                self.write_model_variables(w)?;
                self.write_model_structure(w)?;
                Ok(())
            })?;
        Ok(())
    }

    /// The `CoSimulation` element: the model identifier and the capability flags.
    fn write_co_simulation(&self, w: &mut Writer<Vec<u8>>) -> io::Result<()> {
        w.create_element("CoSimulation")
            .with_attributes([
                ("modelIdentifier", self.identifier),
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

    /// The `UnitDefinitions` element.
    fn write_unit_definitions(&self, w: &mut Writer<Vec<u8>>) -> io::Result<()> {
        w.create_element("UnitDefinitions").write_inner_content(|w| {
            for (name, exps, offset) in self.units {
                let names = ["kg", "m", "s", "A", "K", "rad"];
                let vals: Vec<(String, String)> = names
                    .iter()
                    .zip(exps)
                    .filter(|(_, e)| **e != 0)
                    .map(|(n, e)| (n.to_string(), e.to_string()))
                    .chain((*offset != 0.0).then(|| ("offset".to_string(), fmt_real(*offset))))
                    .collect();
                w.create_element("Unit").with_attribute(("name", *name)).write_inner_content(
                    |w| {
                        w.create_element("BaseUnit")
                            .with_attributes(vals.iter().map(|(a, b)| (a.as_str(), b.as_str())))
                            .write_empty()?;
                        Ok(())
                    },
                )?;
            }
            Ok(())
        })?;
        Ok(())
    }

    /// The `LogCategories` element.
    fn write_log_categories(&self, w: &mut Writer<Vec<u8>>) -> io::Result<()> {
        w.create_element("LogCategories").write_inner_content(|w| {
            for (name, desc) in self.log_categories {
                w.create_element("Category")
                    .with_attributes([("name", *name), ("description", *desc)])
                    .write_empty()?;
            }
            Ok(())
        })?;
        Ok(())
    }

    /// The `DefaultExperiment` element.
    fn write_default_experiment(&self, w: &mut Writer<Vec<u8>>) -> io::Result<()> {
        let [start, stop, step] = self.default_experiment.map(fmt_real);
        w.create_element("DefaultExperiment")
            .with_attributes([
                ("startTime", start.as_str()),
                ("stopTime", stop.as_str()),
                ("stepSize", step.as_str()),
            ])
            .write_empty()?;
        Ok(())
    }

    /// The `ModelVariables` element: one `ScalarVariable` per variable.
    fn write_model_variables(&self, w: &mut Writer<Vec<u8>>) -> io::Result<()> {
        w.create_element("ModelVariables").write_inner_content(|w| {
            for v in &self.variables {
                write_scalar_variable(w, v)?;
            }
            Ok(())
        })?;
        Ok(())
    }

    /// The `ModelStructure` element: every output as an output and as an initial unknown, by
    /// its 1-based index.
    fn write_model_structure(&self, w: &mut Writer<Vec<u8>>) -> io::Result<()> {
        let outputs: Vec<String> = self
            .variables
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
}

/// A real as the model description writes it: shortest round-trip text.
pub fn fmt_real(x: f64) -> String {
    format!("{x:?}")
}

/// `s` with the HTML special characters escaped.
pub fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

/// A variable's causality, variability and initial attributes, the same in FMI 2.0 (2.2.7) and
/// FMI 3.0 (2.4.7.4): only reals may be continuous, every other input or output is discrete.
fn causality_attributes(v: &Variable) -> (&'static str, &'static str, Option<&'static str>) {
    let real = matches!(v.kind, Kind::Real { .. });
    let moving = if real { "continuous" } else { "discrete" };
    match v.causality {
        Causality::Input => ("input", moving, None),
        Causality::Output => ("output", moving, Some("calculated")),
        Causality::Parameter => ("parameter", "fixed", Some("exact")),
    }
}

/// One `ScalarVariable` element with its causality, variability and initial attributes.
fn write_scalar_variable(w: &mut Writer<Vec<u8>>, v: &Variable) -> io::Result<()> {
    let (causality, variability, initial) = causality_attributes(v);
    let vr = v.vr.to_string();
    let mut attrs = vec![
        ("name", v.name.as_str()),
        ("valueReference", vr.as_str()),
        ("description", v.description.as_str()),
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

/// The type element of a `ScalarVariable` with its start value.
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
        Kind::Integer { start, range } => {
            let bounds = range.map(|(lo, hi)| [lo.to_string(), hi.to_string()]);
            let start = start.map(|s| s.to_string());
            let mut a: Vec<(&str, &str)> = Vec::new();
            if let Some([lo, hi]) = &bounds {
                a.extend([("min", lo.as_str()), ("max", hi.as_str())]);
            }
            if let Some(s) = &start {
                a.push(("start", s.as_str()));
            }
            w.create_element("Integer").with_attributes(a).write_empty()?;
        }
        Kind::String { start } => {
            w.create_element("String").with_attribute(("start", *start)).write_empty()?;
        }
    }
    Ok(())
}
