//! A damper-leg FMU of FMI 3.0, loaded through the `fmi` crate's FMI 3.0 importer: the same
//! documented variables as an FMI 2.0 leg (Float64 for the Reals, Int32 for `control_mode`,
//! String for `dataset`), instantiated for Co-Simulation without event mode or early return.

use super::LegUnit;
use super::coupling::Coupling;
use super::fmu::{LegParameters, causality_name, fmu_error};
use super::fmu_log::call_error;
use crate::error::{CoSimError, Result};
use ::fmu::variables::parameter;
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::instance::InstanceCS;
use fmi::fmi3::schema::Causality;
use fmi::fmi3::{Fmi3Model, GetSet};
use fmi::traits::FmiImport;
use models::leg::{LegInputs, LegOutputs};
use std::collections::HashMap;
use std::path::Path;

/// An FMI 3.0 import with the value references of the leg's inputs, outputs and parameters.
pub(crate) struct Leg3Import {
    pub(crate) import: Fmi3Import,
    pub(crate) inputs: [u32; 7],
    pub(crate) outputs: [u32; 5],
    pub(crate) parameters: HashMap<String, u32>,
}

/// Loads the FMI 3.0 FMU at `path`; `check` finds each documented variable by name and
/// causality (the FMI 2.0 path's rule) and lists what is missing or wrong.
pub(crate) fn load(
    path: &Path,
    check: impl FnOnce(&HashMap<String, (String, u32)>) -> Result<([u32; 7], [u32; 5])>,
) -> Result<Leg3Import> {
    let cannot =
        |e: String| CoSimError::Fmu(format!("cannot load the FMU {}: {e}", path.display()));
    let file = std::fs::File::open(path).map_err(|e| cannot(e.to_string()))?;
    let archive = readable_archive(file).map_err(cannot)?;
    let import: Fmi3Import =
        fmi::import::new(std::io::Cursor::new(archive)).map_err(|e| cannot(e.to_string()))?;
    let md = import.model_description();
    if md.co_simulation.is_none() {
        return Err(fmu_error(format!(
            "{}: the FMU has no Co-Simulation interface",
            path.display()
        )));
    }
    // Name → (causality, value reference).
    let vars: HashMap<String, (String, u32)> = md
        .model_variables
        .iter_abstract()
        .map(|v| (v.name().to_string(), (causality_name(&v.causality()), v.value_reference())))
        .collect();
    let (inputs, outputs) = check(&vars)?;
    let parameters = md
        .model_variables
        .iter_abstract()
        .filter(|v| v.causality() == Causality::Parameter)
        .map(|v| (v.name().to_string(), v.value_reference()))
        .collect();
    Ok(Leg3Import { import, inputs, outputs, parameters })
}

/// The FMU archive `reader` with its model description readable by the `fmi` crate 0.8. Its
/// FMI 3.0 schema refuses attributes the standard defines: the ampere and kelvin exponents of
/// `BaseUnit` (`A`, `K`, FMI 3.0 2.4.3), which it spells `a` and `k`, and the unit attributes of
/// Float variables (`unit`, `displayUnit`, `quantity`, `relativeQuantity`, `unbounded`,
/// `nominal`, 2.4.7.5), which it lacks — so it cannot load an FMI 3.0 FMU with physical units,
/// ours or the Reference FMUs. The copy renames the two exponents and drops those attributes,
/// which the master does not read (it needs each variable's name, causality and value
/// reference); every other byte of the archive is unchanged.
pub(crate) fn readable_archive(
    reader: impl std::io::Read + std::io::Seek,
) -> std::result::Result<Vec<u8>, String> {
    use std::io::{Read, Write};
    let mut zip = zip::ZipArchive::new(reader).map_err(|e| e.to_string())?;
    let mut out = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let options = zip::write::SimpleFileOptions::default();
    for i in 0..zip.len() {
        let mut entry = zip.by_index(i).map_err(|e| e.to_string())?;
        let name = entry.name().map_err(|e| e.to_string())?.to_string();
        let mut bytes = Vec::new();
        // The SSP master's bound on an FMU's size holds for any entry of one.
        let limit = crate::ssp::MAX_FMU_BYTES;
        (&mut entry).take(limit + 1).read_to_end(&mut bytes).map_err(|e| format!("{name}: {e}"))?;
        if bytes.len() as u64 > limit {
            return Err(format!("{name} inflates to more than {limit} bytes"));
        }
        if name == "modelDescription.xml" {
            let text = String::from_utf8(bytes).map_err(|_| "modelDescription.xml is not UTF-8")?;
            bytes = readable_by_fmi_crate(&text).into_bytes();
        }
        out.start_file(name.as_str(), options).map_err(|e| e.to_string())?;
        out.write_all(&bytes).map_err(|e| e.to_string())?;
    }
    Ok(out.finish().map_err(|e| e.to_string())?.into_inner())
}

/// The attributes of Float variables that the `fmi` crate 0.8 does not know.
const UNKNOWN_FLOAT_ATTRIBUTES: [&str; 6] =
    ["unit", "displayUnit", "quantity", "relativeQuantity", "unbounded", "nominal"];

/// `text` with each `<BaseUnit …>` tag's ` A=` and ` K=` renamed to ` a=` and ` k=`, and each
/// `<Float64 …>` and `<Float32 …>` tag without [`UNKNOWN_FLOAT_ATTRIBUTES`].
fn readable_by_fmi_crate(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(start) = rest.find('<') {
        let end = rest[start..].find('>').map_or(rest.len(), |e| start + e);
        out.push_str(&rest[..start]);
        let tag = &rest[start..end];
        if tag.starts_with("<BaseUnit") {
            out.push_str(&tag.replace(" A=", " a=").replace(" K=", " k="));
        } else if tag.starts_with("<Float64") || tag.starts_with("<Float32") {
            out.push_str(&without_attributes(tag, &UNKNOWN_FLOAT_ATTRIBUTES));
        } else {
            out.push_str(tag);
        }
        rest = &rest[end..];
    }
    out.push_str(rest);
    out
}

/// The opening tag `tag` without the attributes `names` (quoted with `"` or `'`).
fn without_attributes(tag: &str, names: &[&str]) -> String {
    let mut out = tag.to_string();
    for name in names {
        for quote in ['"', '\''] {
            let opening = format!(" {name}={quote}");
            while let Some(at) = out.find(&opening) {
                let value = at + opening.len();
                let close = out[value..].find(quote).map_or(out.len(), |c| value + c + 1);
                out.replace_range(at..close, "");
            }
        }
    }
    out
}

impl Leg3Import {
    /// Instantiates, parameterizes and initializes one leg named `name` (start time 0).
    pub(crate) fn instantiate(&self, name: &str, params: &LegParameters) -> Result<FmuLeg3> {
        let mut inst =
            self.import.instantiate_cs(name, false, false, false, false, &[]).map_err(|e| {
                call_error(name, format!("{name}: fmi3InstantiateCoSimulation failed: {e}"))
            })?;
        let vr = |n: &str| {
            self.parameters
                .get(n)
                .copied()
                .ok_or_else(|| fmu_error(format!("{name}: the FMU has no parameter `{n}`")))
        };
        for (n, v) in &params.reals {
            inst.set_float64(&[vr(n)?], &[*v])
                .map_err(|e| call_error(name, format!("{name}: setting `{n}` = {v}: {e:?}")))?;
        }
        if let Some(mode) = params.control_mode {
            inst.set_int32(&[vr(parameter::CONTROL_MODE)?], &[mode])
                .map_err(|e| call_error(name, format!("{name}: control_mode = {mode}: {e:?}")))?;
        }
        if let Some(ds) = &params.dataset {
            let value = std::ffi::CString::new(ds.as_str())
                .map_err(|_| fmu_error(format!("{name}: dataset `{ds}` contains a NUL byte")))?;
            inst.set_string(&[vr(parameter::DATASET)?], &[value])
                .map_err(|e| call_error(name, format!("{name}: dataset = {ds}: {e:?}")))?;
        }
        Coupling::initialize(&mut inst).map_err(|e| call_error(name, format!("{name}: {e}")))?;
        Ok(FmuLeg3 { inst, name: name.into(), inputs: self.inputs, outputs: self.outputs })
    }
}

/// One FMI 3.0 instance driven as a leg.
pub struct FmuLeg3 {
    inst: InstanceCS,
    name: String,
    inputs: [u32; 7],
    outputs: [u32; 5],
}

impl LegUnit for FmuLeg3 {
    fn set_inputs(&mut self, u: &LegInputs) -> Result<()> {
        Coupling::set_reals(&mut self.inst, &self.inputs, &u.to_array())
            .map_err(|e| call_error(&self.name, format!("{}: {e}", self.name)))
    }

    fn outputs(&mut self) -> Result<LegOutputs> {
        let mut v = [0.0; 5];
        Coupling::get_reals(&mut self.inst, &self.outputs, &mut v)
            .map_err(|e| call_error(&self.name, format!("{}: {e}", self.name)))?;
        Ok(LegOutputs::from_array(v))
    }

    /// One step, which must complete (a leg has no events).
    fn step(&mut self, t: f64, h: f64) -> Result<()> {
        Coupling::step(&mut self.inst, t, h)
            .map_err(|e| call_error(&self.name, format!("{}: {e}", self.name)))
    }
}

#[cfg(test)]
mod tests {
    /// The copy the `fmi` crate reads: the exponents renamed, the unit attributes gone, the
    /// rest byte for byte.
    #[test]
    fn the_fmi_crate_reads_a_copy_without_what_its_schema_lacks() {
        let text = r#"<Unit name="degC"><BaseUnit K="1" offset="273.15"/></Unit><Unit name="A"><BaseUnit A="1"/></Unit>
<Float64 name="x" valueReference="1" causality="input" unit='m' start="0.5" nominal="2"/><Int32 name="K" start="3"/>"#;
        assert_eq!(
            super::readable_by_fmi_crate(text),
            r#"<Unit name="degC"><BaseUnit k="1" offset="273.15"/></Unit><Unit name="A"><BaseUnit a="1"/></Unit>
<Float64 name="x" valueReference="1" causality="input" start="0.5"/><Int32 name="K" start="3"/>"#
        );
    }
}
