//! Suspension configurations: the built-in URDF files of `urdf/` or a user's file, and damper
//! data sets by name or path.

use crate::error::{CoSimError, Result};
use models::damper::DamperDataSet;
use models::suspension::{Suspension, SuspensionSpec};
use std::path::{Path, PathBuf};

/// The configurations of chapters 5–6, compiled in from `urdf/`.
pub const BUILTIN: [(&str, &str); 5] = [
    ("pyramid", include_str!("../../urdf/pyramid.urdf")),
    ("vertical", include_str!("../../urdf/vertical.urdf")),
    ("trapezoid", include_str!("../../urdf/trapezoid.urdf")),
    ("vee", include_str!("../../urdf/vee.urdf")),
    ("hexapod", include_str!("../../urdf/hexapod.urdf")),
];

/// Where a damper data set comes from: a built-in one by name, or a TOML file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum DataSetSource {
    /// A built-in data set (`gse`, `efv`).
    Builtin(String),
    /// A data-set file.
    File(PathBuf),
}

impl std::str::FromStr for DataSetSource {
    type Err = CoSimError;

    /// A built-in name, else a path: one ending in `.toml`, holding a `/`, or naming a file
    /// that exists; anything else is an unknown name, with the built-in names in the error.
    fn from_str(spec: &str) -> Result<Self> {
        if DamperDataSet::builtin_names().any(|n| n == spec) {
            return Ok(Self::Builtin(spec.into()));
        }
        if spec.ends_with(".toml") || spec.contains('/') || Path::new(spec).is_file() {
            return Ok(Self::File(spec.into()));
        }
        Err(models::damper::DataSetError::Unknown(spec.into()).into())
    }
}

impl std::fmt::Display for DataSetSource {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Builtin(name) => f.write_str(name),
            Self::File(path) => write!(f, "{}", path.display()),
        }
    }
}

impl DataSetSource {
    /// Reads the data set.
    pub fn load(&self) -> Result<DamperDataSet> {
        match self {
            Self::Builtin(name) => Ok(DamperDataSet::builtin(name)?),
            Self::File(path) => {
                let text = std::fs::read_to_string(path).map_err(|source| CoSimError::Read {
                    path: format!("damper data set {}", path.display()),
                    source,
                })?;
                Ok(DamperDataSet::from_toml(&path.display().to_string(), &text)?)
            }
        }
    }
}

/// A damper data set: a built-in name, or the path of a TOML file ([`DataSetSource`]).
pub fn dataset(spec: &str) -> Result<DamperDataSet> {
    spec.parse::<DataSetSource>()?.load()
}

/// Where a suspension configuration comes from: a built-in URDF by name, or a URDF file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ConfigSource {
    /// One of [`BUILTIN`]: its name and text.
    Builtin(&'static str, &'static str),
    /// A URDF file.
    File(PathBuf),
}

impl std::str::FromStr for ConfigSource {
    type Err = CoSimError;

    /// A built-in name, else an existing file; anything else is an unknown configuration, with
    /// the built-in names in the error.
    fn from_str(spec: &str) -> Result<Self> {
        if let Some((name, text)) = BUILTIN.iter().find(|(n, _)| *n == spec) {
            return Ok(Self::Builtin(name, text));
        }
        if Path::new(spec).exists() {
            return Ok(Self::File(spec.into()));
        }
        let names: Vec<&str> = BUILTIN.iter().map(|(n, _)| *n).collect();
        Err(CoSimError::UnknownConfiguration { name: spec.into(), known: names.join(", ") })
    }
}

impl std::fmt::Display for ConfigSource {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Builtin(name, _) => f.write_str(name),
            Self::File(path) => write!(f, "{}", path.display()),
        }
    }
}

/// A suspension by built-in name or URDF path, with its dampers' zero-field parameters at
/// `temperature_c`.
pub fn suspension(spec: &str, temperature_c: f64) -> Result<Suspension> {
    let (origin, text, base) = match spec.parse::<ConfigSource>()? {
        ConfigSource::Builtin(name, text) => (format!("urdf/{name}.urdf"), text.to_string(), None),
        ConfigSource::File(path) => {
            let text = std::fs::read_to_string(&path)
                .map_err(|source| CoSimError::Read { path: path.display().to_string(), source })?;
            (path.display().to_string(), text, path.parent().map(Path::to_path_buf))
        }
    };
    let mut sus = SuspensionSpec::from_urdf(&origin, &text)?;
    // A data-set path in the URDF is relative to the URDF's folder: resolve it once here, so
    // every later lookup (plants, legs, the FMU's parameter) reads the same file.
    if let Some(b) = &base {
        for d in &mut sus.dampers {
            let is_file = matches!(d.dataset.parse(), Ok(DataSetSource::File(_)));
            if is_file && Path::new(&d.dataset).is_relative() {
                d.dataset = b.join(&d.dataset).display().to_string();
            }
        }
    }
    sus.resolve(temperature_c, dataset)
        .map_err(|e| CoSimError::ConfigurationDataSet { origin, source: Box::new(e) })
}

/// Inertia about the CG of the GSE cabinet for the payload variants of 5.5.2 and 6.4:
/// (mass [kg], CG height as a fraction of the cabinet height) → diag(Ixx, Iyy, Izz) [kg m²].
pub fn dissertation_inertia(mass_kg: f64, cg_fraction: f64) -> Option<[f64; 3]> {
    let close = |a: f64, b: f64| (a - b).abs() < 1e-6 * b.abs().max(1.0);
    [
        (544.0, 1.0 / 3.0, [200.0, 214.0, 68.0]), // 5.5.2
        (544.0, 0.5, [311.0, 325.0, 68.0]),       // 6.4.2
        (272.0, 1.0 / 3.0, [162.0, 176.0, 51.0]), // 6.4.1
    ]
    .into_iter()
    .find(|(m, f, _)| close(*m, mass_kg) && (f - cg_fraction).abs() < 1e-3)
    .map(|(_, _, i)| i)
}

/// The payload inertia about the CG [kg m²] for any mass [kg] and CG height fraction: the
/// dissertation's value for its variants ([`dissertation_inertia`]), otherwise
/// reconstructed: the plane in (mass, CG fraction) through its three variants (5.5.2, 6.4.1,
/// 6.4.2), so a sweep's payloads vary their inertia as the dissertation's do. Valid near the
/// variants; `mrsim sweep` refuses plans where it is not positive.
pub fn payload_inertia(mass_kg: f64, cg_fraction: f64) -> [f64; 3] {
    if let Some(i) = dissertation_inertia(mass_kg, cg_fraction) {
        return i;
    }
    let (base, raised, light) = ([200.0, 214.0, 68.0], [311.0, 325.0, 68.0], [162.0, 176.0, 51.0]);
    std::array::from_fn(|k| {
        let per_fraction = (raised[k] - base[k]) / (0.5 - 1.0 / 3.0);
        let per_kg = (base[k] - light[k]) / (544.0 - 272.0);
        base[k] + per_kg * (mass_kg - 544.0) + per_fraction * (cg_fraction - 1.0 / 3.0)
    })
}
