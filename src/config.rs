//! Payload-variant and sensing options of the commands that take a configuration; the
//! configurations and data sets themselves are `cosim::configurations`.

pub use cosim::configurations::*;

use anyhow::{Result, bail};
use cosim::payload::{InertiaRule, Payload};
use models::control::ic_box::{self, SensingKind, SensingSettings};
use models::suspension::Suspension;

/// The payload-variant options shared by the commands that take a configuration: mass, CG height
/// and inertia, as overrides of the URDF's payload (6.4), never copies of the file.
#[derive(Debug, Clone, Default, clap::Args)]
pub struct PayloadArgs {
    /// Payload mass [kg] (default: the file's).
    #[arg(long, value_name = "KG")]
    pub mass: Option<f64>,
    /// CG height as a fraction of the cabinet height (default: the file's).
    #[arg(long, value_name = "FRACTION")]
    pub cg_fraction: Option<f64>,
    /// Inertia diagonal about the CG "Ixx,Iyy,Izz" [kg m²]; needed with --mass or --cg-fraction
    /// unless the variant is one of the dissertation's (544 kg at 1/3 or 1/2, 272 kg at 1/3).
    #[arg(long, value_name = "IXX,IYY,IZZ", value_delimiter = ',')]
    pub inertia: Option<Vec<f64>>,
}

impl PayloadArgs {
    /// The payload these options give relative to `sus`, or None when none is given; without
    /// --inertia only the dissertation's variants have one.
    pub fn variant(&self, sus: &Suspension) -> Result<Option<Payload>> {
        let inertia = match self.inertia.as_deref() {
            None => None,
            Some(&[xx, yy, zz]) => Some([xx, yy, zz]),
            Some(other) => {
                bail!("--inertia takes three values Ixx,Iyy,Izz [kg m²], got {}", other.len())
            }
        };
        let p = Payload::overriding(
            sus,
            self.mass,
            self.cg_fraction,
            inertia,
            InertiaRule::Dissertation,
        )?;
        Ok(p)
    }
}

/// The legs' sensing options shared by `mrsim run` and `mrsim ssp`: ideal signals, or the IC
/// box of 5.4 with its reconstructed rate, high-pass and noise (`models::control::ic_box`).
#[derive(Debug, Clone, clap::Args)]
pub struct SensingArgs {
    /// What the leg controllers work from: the plant's exact signals, or each damper's IC box
    /// (accelerometer and stroke sensor sampled, integrated and differentiated).
    #[arg(long, value_enum, default_value = "ideal")]
    pub sensing: SensingKind,
    /// The IC box's sample-and-hold rate [Hz] (reconstructed; 500).
    #[arg(long, value_name = "HZ", default_value_t = ic_box::SAMPLE_RATE_HZ)]
    pub ic_box_rate: f64,
    /// The IC box's high-pass corner against integration drift [Hz] (reconstructed; 0.1).
    #[arg(long, value_name = "HZ", default_value_t = ic_box::HIGHPASS_HZ)]
    pub ic_box_highpass: f64,
    /// The IC box's sensor noise as a multiple of the data sheets' (0: noiseless).
    #[arg(long, value_name = "SCALE", default_value_t = 1.0)]
    pub ic_box_noise: f64,
    /// Seed of the first IC box's noise; leg i draws from seed + i.
    #[arg(long, value_name = "N", default_value_t = 1)]
    pub ic_box_seed: u64,
}

impl SensingArgs {
    /// The settings these options give.
    pub fn settings(&self) -> SensingSettings {
        SensingSettings {
            kind: self.sensing,
            sample_rate_hz: self.ic_box_rate,
            highpass_hz: self.ic_box_highpass,
            noise_scale: self.ic_box_noise,
            seed: self.ic_box_seed,
        }
    }
}
