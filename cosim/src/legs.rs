//! The co-simulation master's damper legs: each leg is driven through [`LegUnit`], either as an
//! FMU loaded with the `fmi` crate exactly as any FMI importer would (`FmuLeg`, with the
//! `fmi-import` feature), or — only to cross-check the FMU — by calling the library in process
//! ([`InProcessLeg`]).

#[cfg(feature = "fmi-import")]
pub(crate) mod coupling;
#[cfg(feature = "fmi-import")]
pub(crate) mod fmi3_archive;
#[cfg(feature = "fmi-import")]
pub(crate) mod fmu;
#[cfg(feature = "fmi-import")]
pub mod fmu_log;
#[cfg(feature = "fmi-import")]
pub mod package;
#[cfg(feature = "fmi-import")]
pub use fmu::{DamperFmu, FmuLeg, LegParameters};
#[cfg(feature = "fmi-import")]
pub use package::{TemporaryFmu, cross_check};

use crate::error::Result;
use models::leg::{DamperLeg, LegInputs, LegOutputs};

/// Without the `fmi-import` feature this crate loads no FMU: [`DamperFmu::load`] refuses every
/// path with the reason, so no value of this type exists.
#[cfg(not(feature = "fmi-import"))]
#[derive(Debug)]
pub enum DamperFmu {}

#[cfg(not(feature = "fmi-import"))]
impl DamperFmu {
    /// Refuses `path`: this build has no FMU importer.
    pub fn load(path: &std::path::Path) -> Result<Self> {
        Err(crate::CoSimError::Fmu(format!(
            "cannot load the FMU {}: mrsim-cosim was built without its `fmi-import` feature",
            path.display()
        )))
    }

    pub(crate) fn leg_unit(
        &self,
        _d: &models::suspension::DamperLink,
        _mode_value: i32,
        _characterization_c: f64,
        _sensing: &models::control::ic_box::SensingSettings,
        _index: usize,
    ) -> Result<Box<dyn LegUnit>> {
        match *self {}
    }
}

/// A damper leg as the master drives it at each communication point: set the inputs, read the
/// outputs (direct feedthrough), then step.
pub trait LegUnit {
    /// Sets the inputs at the current communication point.
    fn set_inputs(&mut self, u: &LegInputs) -> Result<()>;
    /// Outputs for the inputs last set.
    fn outputs(&mut self) -> Result<LegOutputs>;
    /// Advances from `t` by `h` [s].
    fn step(&mut self, t: f64, h: f64) -> Result<()>;
}

/// The library called directly (the master's explicit in-process mode).
#[derive(Debug, Clone)]
pub struct InProcessLeg {
    leg: DamperLeg,
    inputs: LegInputs,
}

impl InProcessLeg {
    /// Wraps a leg.
    pub fn new(leg: DamperLeg) -> Self {
        Self { leg, inputs: LegInputs::default() }
    }
}

impl LegUnit for InProcessLeg {
    fn set_inputs(&mut self, u: &LegInputs) -> Result<()> {
        self.inputs = *u;
        Ok(())
    }

    fn outputs(&mut self) -> Result<LegOutputs> {
        Ok(self.leg.outputs(&self.inputs)?)
    }

    fn step(&mut self, _t: f64, h: f64) -> Result<()> {
        Ok(self.leg.step(&self.inputs, h)?)
    }
}
