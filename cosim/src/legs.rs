//! The co-simulation master's damper legs: each leg is driven through [`LegUnit`], either as an
//! FMU loaded with the `fmi` crate exactly as any FMI importer would ([`FmuLeg`]), or — only to
//! cross-check the FMU — by calling the library in process ([`InProcessLeg`]).

pub use crate::fmu_leg::{DamperFmu, FmuLeg, LegParameters};

use crate::error::Result;
use models::leg::{DamperLeg, LegInputs, LegOutputs};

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
