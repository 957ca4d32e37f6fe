//! The scenario file `mrsim run --scenario` reads: the options of a run by name, each optional
//! (a command-line option overrides the file's). `mrsim sweep --case K --scenario-out` writes one
//! for a sweep case through the same type, so what is written is what is read.

use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// A scenario file (TOML). Names are `mrsim run`'s option names; the values of `control`,
/// `kind`, `engine` and `record_units` are the names those options take.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    /// Configuration: built-in name or URDF path.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub config: Option<String>,
    /// Control law.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub control: Option<String>,
    /// Built-in floor.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub kind: Option<String>,
    /// The same as `kind`, under the name `--disturbance` aliases.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub disturbance: Option<String>,
    /// A measured floor record (CSV).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub record: Option<PathBuf>,
    /// Units of a record whose value columns are plain x, y, z.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub record_units: Option<String>,
    /// High-pass corner of an acceleration record [Hz].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub record_highpass: Option<f64>,
    /// Duration of a synthesized floor [s].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub duration: Option<f64>,
    /// Step and floor sample period [s].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dt: Option<f64>,
    /// Floor seed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
    /// Factor on the floor motion.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub scale: Option<f64>,
    /// Payload mass [kg].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mass: Option<f64>,
    /// CG height as a fraction of the cabinet height.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cg_fraction: Option<f64>,
    /// Payload inertia diagonal about the CG [kg m²].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub inertia: Option<[f64; 3]>,
    /// Damper operating temperature [°C].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub temperature: Option<f64>,
    /// Characterization temperature of the legs' damper model [°C].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub char_temperature: Option<f64>,
    /// The legs' sensing (`ideal`, `ic-box`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sensing: Option<String>,
    /// The IC box's sample rate [Hz].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ic_box_rate: Option<f64>,
    /// The IC box's high-pass corner [Hz].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ic_box_highpass: Option<f64>,
    /// The IC box's noise scale.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ic_box_noise: Option<f64>,
    /// The IC box's noise seed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ic_box_seed: Option<u64>,
    /// A leg FMU to use.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub damper_fmu: Option<PathBuf>,
    /// The legs in process.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub in_process: Option<bool>,
    /// Where to write the run's JSON.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub json: Option<PathBuf>,
    /// The plant's engine.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub engine: Option<String>,
    /// Where to write the recording.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rrd: Option<PathBuf>,
    /// No recording.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub no_rrd: Option<bool>,
    /// Recording rate [Hz].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub record_hz: Option<f64>,
}

impl ScenarioFile {
    /// Parses a scenario file's text; `origin` names it in the error.
    pub fn parse(origin: &str, text: &str) -> crate::Result<Self> {
        toml::from_str(text)
            .map_err(|e| crate::CoSimError::Options(format!("scenario {origin}: {e}")))
    }

    /// The file's TOML text, after the comment lines `header` (each written with `# `).
    pub fn to_toml(&self, header: &[String]) -> crate::Result<String> {
        let body = toml::to_string(self)
            .map_err(|e| crate::CoSimError::Options(format!("scenario: {e}")))?;
        let comments: String = header.iter().map(|l| format!("# {l}\n")).collect();
        Ok(comments + &body)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// What is written is what is read: every field survives a round trip to the bit.
    #[test]
    fn a_scenario_written_reads_back() {
        let s = ScenarioFile {
            config: Some("pyramid".into()),
            control: Some("smc".into()),
            dt: Some(1e-3),
            scale: Some(0.1 + 0.2),
            inertia: Some([200.0, 214.0, 68.0 / 3.0]),
            in_process: Some(true),
            seed: Some(u64::from(u32::MAX)),
            ..Default::default()
        };
        let text = s.to_toml(&["a comment".into()]).unwrap();
        assert!(text.starts_with("# a comment\n"), "{text}");
        assert_eq!(ScenarioFile::parse("test", &text).unwrap(), s);
        assert!(ScenarioFile::parse("test", "contol = \"smc\"").is_err(), "an unknown key");
    }
}
