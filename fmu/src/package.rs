//! The leg FMU's archive: its model description, documentation and the damper data sets as
//! resources, written by [`fmi_export::package`].

use crate::variables;
use fmi_export::package::{CompressionMethod, FmuContents, PackageError, library_next_to_exe};
use std::path::{Path, PathBuf};

/// The shared library cargo builds for this crate.
pub const LIBRARY_FILE: &str = "libmrdamperleg.so";
/// The crate that builds it.
pub const CRATE: &str = "mrsim-fmu";

/// The archive's contents besides the binary.
pub fn contents() -> FmuContents {
    FmuContents {
        identifier: variables::MODEL_IDENTIFIER,
        model_description: variables::model_description(),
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

/// Writes `MRDamperLeg.fmu` to `out` from the shared library `binary`; returns the GUID.
pub fn write(out: &Path, binary: &Path, method: CompressionMethod) -> Result<String, PackageError> {
    contents().write(out, binary, method)
}
