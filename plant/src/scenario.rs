//! What a co-simulation simulates: a [`Scenario`] — a resolved suspension, its control law and
//! temperatures — and the scenario of a plant given by parameters ([`plant_scenario`]).

use crate::configurations::suspension;
use crate::control::Control;
use crate::error::{CoSimError, Result};
use crate::payload::{InertiaRule, Payload};
use models::control::ic_box::SensingSettings;
use models::leg::defaults;
use models::suspension::Suspension;

/// What a co-simulation simulates: a resolved suspension (its URDF read once, its dampers' data
/// sets at the operating temperature, its payload), the control law, and the temperature the
/// controller's inverse model was characterized at.
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// The suspension, its dampers resolved at [`Scenario::temperature_c`].
    pub suspension: Suspension,
    /// The control law.
    pub control: Control,
    /// Damper operating temperature [°C].
    pub temperature_c: f64,
    /// Temperature the controller's inverse model was characterized at [°C] (3.5.3).
    pub characterization_c: f64,
    /// What the leg controllers work from: exact signals, or the IC boxes of 5.4.
    pub sensing: SensingSettings,
}

impl Scenario {
    /// `config` (a built-in name such as `pyramid`, or a URDF path) under `control` with the
    /// dissertation's defaults: 544 kg, CG at 1/3, dampers at 25 °C characterized at 50 °C
    /// (5.5.2, 3.5.3).
    pub fn new(config: &str, control: Control) -> Result<Self> {
        let temperature_c = defaults::TEMPERATURE_C;
        let suspension = crate::configurations::suspension(config, temperature_c)?;
        Ok(Self::from_suspension(suspension, control, temperature_c))
    }

    /// `suspension` (resolved at `temperature_c`) under `control`, the controller characterized
    /// at 50 °C (3.5.3).
    pub fn from_suspension(suspension: Suspension, control: Control, temperature_c: f64) -> Self {
        Self {
            suspension,
            control,
            temperature_c,
            characterization_c: defaults::CHARACTERIZATION_TEMPERATURE_C,
            sensing: SensingSettings::default(),
        }
    }

    /// The same scenario at another damper temperature [°C] (the dampers re-resolved from the
    /// data sets they own).
    pub fn with_temperature(mut self, temperature_c: f64) -> Result<Self> {
        self.suspension = self.suspension.at_temperature(temperature_c)?;
        self.temperature_c = temperature_c;
        Ok(self)
    }

    /// The same scenario with the controller characterized at `characterization_c` [°C].
    pub fn with_characterization(mut self, characterization_c: f64) -> Self {
        self.characterization_c = characterization_c;
        self
    }

    /// The same scenario with the legs sensing as `sensing` says.
    pub fn with_sensing(mut self, sensing: SensingSettings) -> Self {
        self.sensing = sensing;
        self
    }

    /// The same scenario with another payload (6.4).
    pub fn with_payload(mut self, payload: &Payload) -> Self {
        self.suspension = payload.apply(&self.suspension);
        self
    }
}

/// The scenario of a plant given by parameters, as the SuspensionPlant FMU and `mrsim run
/// --ssp` read them: `config` (a built-in name or a URDF path) at `temperature_c`, with the
/// payload's mass [kg] and CG height fraction where given and different from the
/// configuration's own (the inertia then from [`payload_inertia`], reconstructed off the
/// dissertation's variants, as the sweeps take it). The control law is the legs' business: the
/// scenario carries Control Off.
pub fn plant_scenario(
    config: &str,
    temperature_c: f64,
    mass_kg: Option<f64>,
    cg_fraction: Option<f64>,
) -> Result<Scenario> {
    let sus = suspension(config, temperature_c)?;
    let mass = mass_kg.unwrap_or(sus.payload.mass_kg);
    let fraction = cg_fraction.unwrap_or(sus.cg_fraction());
    let same = mass == sus.payload.mass_kg && (fraction - sus.cg_fraction()).abs() < 1e-12;
    let payload = (!same)
        .then(|| {
            Payload::overriding(&sus, Some(mass), Some(fraction), None, InertiaRule::Reconstructed)
        })
        .transpose()
        .map_err(|e| {
            CoSimError::Options(format!("mass_kg = {mass}, cg_fraction = {fraction}: {e}"))
        })?
        .flatten();
    let scenario = Scenario::from_suspension(sus, Control::Off, temperature_c);
    Ok(match payload {
        Some(p) => scenario.with_payload(&p),
        None => scenario,
    })
}
