//! Payload-variant options of the commands that take a configuration; the configurations and
//! data sets themselves are `cosim::configurations`.

pub use cosim::configurations::*;

use anyhow::{Result, bail};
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
    /// The variant (mass [kg], CG height fraction, inertia diagonal [kg m²]) relative to `sus`, or
    /// None when no option is given.
    pub fn variant(&self, sus: &Suspension) -> Result<Option<(f64, f64, [f64; 3])>> {
        if self.mass.is_none() && self.cg_fraction.is_none() && self.inertia.is_none() {
            return Ok(None);
        }
        let mass = self.mass.unwrap_or(sus.payload.mass_kg);
        anyhow::ensure!(mass.is_finite() && mass > 0.0, "--mass must be positive, got {mass}");
        let fraction = self.cg_fraction.unwrap_or(sus.cg_fraction());
        anyhow::ensure!(
            (0.0..=1.0).contains(&fraction),
            "--cg-fraction must be between 0 and 1, got {fraction}"
        );
        let inertia = match self.inertia.as_deref() {
            Some(&[xx, yy, zz]) => [xx, yy, zz],
            Some(other) => {
                bail!("--inertia takes three values Ixx,Iyy,Izz [kg m²], got {}", other.len())
            }
            None => match dissertation_inertia(mass, fraction) {
                Some(i) => i,
                None => bail!(
                    "no inertia is known for {mass} kg with the CG at {fraction} of the height: give --inertia IXX,IYY,IZZ"
                ),
            },
        };
        anyhow::ensure!(
            inertia.iter().all(|v| v.is_finite() && *v > 0.0),
            "--inertia values must be positive"
        );
        Ok(Some((mass, fraction, inertia)))
    }
}
