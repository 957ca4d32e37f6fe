//! FMI 3.0 archives as the `fmi` crate 0.8's FMI 3.0 importer can read them (see
//! [`readable_archive`]): for the leg path and the SSP master ([`super::coupling`]).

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
