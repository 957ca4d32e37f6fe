//! Payload-variant options of the commands that take a configuration; the configurations and
//! data sets themselves are `cosim::configurations`.

pub use cosim::configurations::*;

use anyhow::{Result, bail};
use cosim::payload::{InertiaRule, Payload};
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
