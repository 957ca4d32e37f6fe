//! The plant FMU's archive: its model description, documentation, the built-in URDFs and, when
//! given, a floor record as resources, written by [`fmi_export::package`].

use crate::variables;
use fmi_export::Version;
use fmi_export::package::{FmuContents, PackageError, library_next_to_exe};
use std::path::PathBuf;

/// The shared library cargo builds for the FMU (crate [`CRATE`]).
pub const LIBRARY_FILE: &str = "libsuspensionplant.so";
/// The crate that builds it.
pub const CRATE: &str = "mrsim-plant-fmu-cdylib";
/// The name a floor record takes in the resources (the `floor_record` parameter names it).
pub const RECORD_RESOURCE: &str = "floor_record.csv";

/// The archive's contents besides the binary, for FMI `version`; `record` is a floor record's
/// CSV bytes.
pub fn contents(record: Option<&[u8]>, version: Version) -> FmuContents {
    let mut resources: Vec<(String, Vec<u8>)> = plant::configurations::BUILTIN
        .iter()
        .map(|(name, text)| (format!("{name}.urdf"), text.as_bytes().to_vec()))
        .collect();
    resources.extend(record.map(|r| (RECORD_RESOURCE.to_string(), r.to_vec())));
    FmuContents {
        identifier: variables::MODEL_IDENTIFIER,
        model_description: match version {
            Version::Fmi2 => variables::model_description(),
            Version::Fmi3 => variables::interface().model_description_fmi3(),
        },
        version,
        documentation: variables::documentation_html(),
        resources,
        guid: variables::guid(),
    }
}

/// The library next to the running executable (a workspace build puts it there).
pub fn built_library() -> Result<PathBuf, PackageError> {
    library_next_to_exe(LIBRARY_FILE, CRATE)
}
