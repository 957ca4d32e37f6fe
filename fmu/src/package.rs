//! The leg FMU's archive: its model description, documentation and the damper data sets as
//! resources, written by [`fmi_export::package`].

use crate::variables;
use fmi_export::Version;
use fmi_export::package::{CompressionMethod, FmuContents, PackageError, library_next_to_exe};
use std::path::{Path, PathBuf};

/// The shared library cargo builds for this crate.
pub const LIBRARY_FILE: &str = "libmrdamperleg.so";
/// The crate that builds it.
pub const CRATE: &str = "mrsim-fmu";

/// The archive's contents besides the binary, for FMI `version`.
pub fn contents(version: Version) -> FmuContents {
    FmuContents {
        identifier: variables::MODEL_IDENTIFIER,
        model_description: match version {
            Version::Fmi2 => variables::model_description(),
            Version::Fmi3 => variables::interface().model_description_fmi3(),
        },
        version,
        documentation: variables::documentation_html(),
        resources: models::damper::DamperDataSet::builtin_sources()
            .map(|(name, text)| (format!("{name}.toml"), text.as_bytes().to_vec()))
            .collect(),
        guid: variables::guid(),
    }
}

/// The library next to the running executable (a workspace build puts it there).
pub fn built_library() -> Result<PathBuf, PackageError> {
    library_next_to_exe(LIBRARY_FILE, CRATE)
}

/// Writes `MRDamperLeg.fmu` for FMI `version` to `out` from the shared library `binary` (one
/// library serves both versions); returns the GUID.
pub fn write(
    out: &Path,
    binary: &Path,
    method: CompressionMethod,
    version: Version,
) -> Result<String, PackageError> {
    contents(version).write(out, binary, |_| method)
}
