//! The FMI 3.0 `modelDescription.xml` of the same interface (FMI 3.0, 2.4): the variables typed
//! Float64, Int32 and String, the independent variable `time`, the instantiation token (the
//! GUID of the 2.0 description: one binary serves both), and the Co-Simulation capabilities of
//! an FMU without event mode, early return or intermediate update.

use super::{Causality, Interface, Kind, Variable, fmt_real};
use crate::ffi3::TIME_VR;
use quick_xml::Writer;
use quick_xml::events::{BytesDecl, Event};
use std::io;

impl Interface {
    /// `modelDescription.xml` for FMI 3.0.
    pub fn model_description_fmi3(&self) -> String {
        assert!(self.by_vr(TIME_VR).is_none(), "value reference {TIME_VR} is `time`'s");
        let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
        self.write_fmi3(&mut w).expect("writing to memory cannot fail");
        String::from_utf8(w.into_inner()).expect("quick-xml writes UTF-8")
    }

    fn write_fmi3(&self, w: &mut Writer<Vec<u8>>) -> io::Result<()> {
        let token = self.guid();
        w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
        w.create_element("fmiModelDescription")
            .with_attributes([
                ("fmiVersion", "3.0"),
                ("modelName", self.identifier),
                ("instantiationToken", token.as_str()),
                ("description", self.description),
                ("generationTool", self.generation_tool),
                ("variableNamingConvention", "flat"),
            ])
            .write_inner_content(|w| {
                self.write_co_simulation_fmi3(w)?;
                self.write_unit_definitions(w)?;
                self.write_log_categories(w)?;
                self.write_default_experiment(w)?;
                self.write_model_variables_fmi3(w)?;
                self.write_model_structure_fmi3(w)?;
                Ok(())
            })?;
        Ok(())
    }

    /// The `CoSimulation` element: variable steps, FMU states, no event mode, early return or
    /// intermediate update.
    fn write_co_simulation_fmi3(&self, w: &mut Writer<Vec<u8>>) -> io::Result<()> {
        w.create_element("CoSimulation")
            .with_attributes([
                ("modelIdentifier", self.identifier),
                ("canHandleVariableCommunicationStepSize", "true"),
                ("canBeInstantiatedOnlyOncePerProcess", "false"),
                ("canGetAndSetFMUState", "true"),
                ("canSerializeFMUState", "true"),
                ("providesDirectionalDerivatives", "false"),
                ("providesAdjointDerivatives", "false"),
                ("hasEventMode", "false"),
                ("canReturnEarlyAfterIntermediateUpdate", "false"),
                ("providesIntermediateUpdate", "false"),
                ("maxOutputDerivativeOrder", "0"),
            ])
            .write_empty()?;
        Ok(())
    }

    /// `ModelVariables`: `time` first, then every variable by its type.
    fn write_model_variables_fmi3(&self, w: &mut Writer<Vec<u8>>) -> io::Result<()> {
        w.create_element("ModelVariables").write_inner_content(|w| {
            let vr = TIME_VR.to_string();
            let mut time = vec![
                ("name", "time"),
                ("valueReference", vr.as_str()),
                ("causality", "independent"),
                ("variability", "continuous"),
                ("description", "simulation time"),
            ];
            // A unit must be one the unit definitions declare.
            if self.units.iter().any(|(name, ..)| *name == "s") {
                time.push(("unit", "s"));
            }
            w.create_element("Float64").with_attributes(time).write_empty()?;
            for v in &self.variables {
                write_variable_fmi3(w, v)?;
            }
            Ok(())
        })?;
        Ok(())
    }

    /// `ModelStructure`: every output as an output and an initial unknown, by value reference.
    fn write_model_structure_fmi3(&self, w: &mut Writer<Vec<u8>>) -> io::Result<()> {
        let outputs: Vec<String> = self
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .map(|v| v.vr.to_string())
            .collect();
        w.create_element("ModelStructure").write_inner_content(|w| {
            for tag in ["Output", "InitialUnknown"] {
                for vr in &outputs {
                    w.create_element(tag)
                        .with_attribute(("valueReference", vr.as_str()))
                        .write_empty()?;
                }
            }
            Ok(())
        })?;
        Ok(())
    }
}

/// One variable: its type element with causality, variability, initial, unit, range and start
/// (a String's start is a `Start` child, FMI 3.0, 2.4.7.5).
fn write_variable_fmi3(w: &mut Writer<Vec<u8>>, v: &Variable) -> io::Result<()> {
    let (causality, variability, initial) = super::causality_attributes(v);
    let vr = v.vr.to_string();
    let mut attrs: Vec<(&str, String)> = vec![
        ("name", v.name.clone()),
        ("valueReference", vr),
        ("description", v.description.clone()),
        ("causality", causality.into()),
        ("variability", variability.into()),
    ];
    if let Some(i) = initial {
        attrs.push(("initial", i.into()));
    }
    let tag = match &v.kind {
        Kind::Real { unit, start } => {
            if !unit.is_empty() {
                attrs.push(("unit", unit.to_string()));
            }
            attrs.extend(start.map(|s| ("start", fmt_real(s))));
            "Float64"
        }
        Kind::Integer { start, range } => {
            if let Some((lo, hi)) = range {
                attrs.extend([("min", lo.to_string()), ("max", hi.to_string())]);
            }
            attrs.extend(start.map(|s| ("start", s.to_string())));
            "Int32"
        }
        Kind::String { .. } => "String",
    };
    let element =
        w.create_element(tag).with_attributes(attrs.iter().map(|(a, b)| (*a, b.as_str())));
    match &v.kind {
        Kind::String { start } => {
            element.write_inner_content(|w| {
                w.create_element("Start").with_attribute(("value", *start)).write_empty()?;
                Ok(())
            })?;
        }
        _ => {
            element.write_empty()?;
        }
    }
    Ok(())
}
