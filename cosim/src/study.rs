//! The dissertation's 6-DOF studies of chapter 6, run on the small-angle reference model of
//! chapter 4 (the engine the dissertation itself used for chapter 6): one case is a
//! configuration, payload, damper temperature, control law and floor disturbance; its result is
//! the metric set of table 5.1 at the cabinet top corner.

mod catalog;

pub use catalog::{CONFIGURATIONS, StudyKind, central_gains_json};

use crate::configurations as config;
pub use crate::control::Control;
use crate::error::{CoSimError, Result, no_top_corner, singular_mass};
use crate::run::{Stepper, Timings, drive};
use models::control::{CentralizedSkyhook, LegController, Skyhook};
use models::damper::{DamperDataSet, LumpedDamper};
use models::leg::defaults;
use models::metrics::{Metrics, ModeFrequencies};
use models::signals::{FloorRecord, synthesize};
use models::suspension::Suspension;
use models::suspension::reference::{Controllers, ReferenceSimulation};
use nalgebra::Vector3;
use serde::Serialize;

/// One case of a study.
#[derive(Debug, Clone, Serialize)]
pub struct Case {
    /// Label for tables and plots.
    pub label: String,
    /// Configuration name or URDF path.
    pub config: String,
    /// The payload, if it overrides the configuration's.
    pub payload: Option<crate::payload::Payload>,
    /// Damper operating temperature [°C].
    pub temperature_c: f64,
    /// Controller characterization temperature [°C].
    pub characterization_c: f64,
    /// Control law.
    pub control: Control,
    /// Replace the MR dampers by this data set (e.g. a linear passive damper).
    #[serde(skip)]
    pub damper_override: Option<DamperDataSet>,
    /// Spring stiffness factor (the passive baseline scales the springs).
    pub spring_scale: f64,
    /// Damper force factor (4/6 for the Hexapod, 6.2.3).
    pub force_scale: f64,
    /// Centralized Skyhook gains replacing the sized ones of
    /// `CentralizedSkyhook::for_suspension` (to compare sizing rules; x, y, z [N s/m], φ, θ, ψ
    /// [N m s/rad]).
    pub central_gains: Option<[f64; 6]>,
}

impl Case {
    /// A case with the dissertation's defaults: 544 kg, CG at 1/3, 25 °C, characterized at 50 °C.
    pub fn new(label: impl Into<String>, config: &str, control: Control) -> Self {
        Self {
            label: label.into(),
            config: config.into(),
            payload: None,
            temperature_c: defaults::TEMPERATURE_C,
            characterization_c: defaults::CHARACTERIZATION_TEMPERATURE_C,
            control,
            damper_override: None,
            spring_scale: 1.0,
            force_scale: 1.0,
            central_gains: None,
        }
    }
}

/// Study settings shared by the cases.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Settings {
    /// Simulated time [s].
    pub duration_s: f64,
    /// Step [s].
    pub dt: f64,
    /// Disturbance seed.
    pub seed: u64,
    /// Disturbance.
    pub disturbance: models::signals::DisturbanceKind,
}

/// The result of one case.
#[derive(Debug, Clone, Serialize)]
pub struct CaseResult {
    /// The case label.
    pub label: String,
    /// Modal frequencies the bands are centred on.
    pub mode_frequencies_hz: ModeFrequencies,
    /// Mean effectiveness ε (6.5).
    pub effectiveness_mean: f64,
    /// The metrics.
    pub metrics: Metrics,
    /// The gain matrix diagonal G of centralized Skyhook (4.111), for that control law:
    /// x, y, z [N s/m], φ, θ, ψ [N m s/rad].
    pub central_gains: Option<[f64; 6]>,
}

/// Builds the case's suspension with its damper parameters.
pub fn suspension(case: &Case) -> Result<Suspension> {
    adapt(config::suspension(&case.config, case.temperature_c)?, case)
}

/// `base` (the case's configuration at its temperature) with the case's payload, spring scaling
/// and damper override applied.
pub fn adapt(mut sus: Suspension, case: &Case) -> Result<Suspension> {
    if let Some(p) = &case.payload {
        sus = p.apply(&sus);
    }
    for s in &mut sus.springs {
        s.axial_n_per_m *= case.spring_scale;
        s.lateral_n_per_m *= case.spring_scale;
    }
    if let Some(set) = &case.damper_override {
        sus = sus.with_dataset(set, case.temperature_c)?;
    }
    Ok(sus)
}

/// Runs one case on the reference model under `floor` and computes its metrics.
pub fn run_case(case: &Case, settings: &Settings, floor: &FloorRecord) -> Result<CaseResult> {
    let sus = suspension(case)?;
    let modes = sus.modes().ok_or_else(singular_mass)?;
    let freqs = ModeFrequencies::from_modes(&modes).ok_or_else(|| {
        CoSimError::Configuration(format!(
            "{}: the configuration lacks a mode of table 5.1",
            case.config
        ))
    })?;
    let effectiveness_mean =
        modes.iter().map(|m| m.effectiveness).sum::<f64>() / modes.len() as f64;
    let mut plants = Vec::new();
    let mut legs = Vec::new();
    let mode = case.control.leg_mode();
    for d in &sus.dampers {
        // The case's damper override is already each damper's data set (`adapt`).
        let set = &d.dataset;
        // The suspension is resolved at the case's temperature: its model is the plant's.
        let plant = LumpedDamper::new(d.model, d.q_star_m);
        let model = LumpedDamper::new(set.model_at(case.characterization_c)?, d.q_star_m);
        plants.push(plant);
        legs.push(LegController::new(mode, model, set.phi_max_a));
    }
    let mut central_gains = None;
    let controllers = if case.control == Control::CentralSkyhook {
        let mut law = CentralizedSkyhook::for_suspension(&sus, Skyhook::default().gain_n_s_per_m)?;
        if let Some(g) = case.central_gains {
            law.gains = g;
        }
        central_gains = Some(law.gains);
        Controllers::Centralized { law, legs }
    } else {
        Controllers::Decentralized(legs)
    };
    let sim = ReferenceSimulation::new(&sus, plants, controllers, settings.dt, false)
        .with_force_scale(case.force_scale);
    let corner = sus.accelerometer("top_corner").ok_or_else(no_top_corner)?;
    let mut system = Reference { sim, floor, corner, time_s: 0.0 };
    system.sim.start_on(floor);
    let steps = (settings.duration_s / settings.dt).round() as usize;
    let what = || format!("{}: the simulation", case.label);
    let mut timings = Timings::default();
    let record = drive(&mut system, floor, steps, &what, &mut timings, |_, _, _| Ok(()))?;
    let metrics = record.metrics(settings.dt, &freqs);
    Ok(CaseResult {
        label: case.label.clone(),
        mode_frequencies_hz: freqs,
        effectiveness_mean,
        metrics,
        central_gains,
    })
}

/// The reference simulation of chapter 4 (plant, dampers and controllers in one integrator) as
/// the step loop drives it.
struct Reference<'a> {
    sim: ReferenceSimulation,
    floor: &'a FloorRecord,
    /// The top corner relative to the CG.
    corner: Vector3<f64>,
    time_s: f64,
}

impl Stepper for Reference<'_> {
    fn advance(&mut self) -> Result<()> {
        self.time_s = self.sim.step(self.floor)?.time_s;
        Ok(())
    }

    fn time(&self) -> f64 {
        self.time_s
    }

    fn corner(&self) -> (Vector3<f64>, Vector3<f64>) {
        (self.sim.point_acceleration(&self.corner), self.sim.point_displacement(&self.corner))
    }
}

/// The floor record of the settings.
pub fn floor(settings: &Settings) -> FloorRecord {
    synthesize(
        &settings.disturbance.spectrum(),
        settings.duration_s + 1.0,
        settings.dt,
        settings.seed,
    )
}

/// A linear passive damper data set (k_d, c only), for the Klembczyk–Mosher baseline.
pub fn linear_damper(k_d: f64, c: f64) -> Result<DamperDataSet> {
    use models::damper::{DataSetLimits, TemperatureTable};
    // The same parameters at every current and at both ends of the temperature range: no field
    // dependence and no temperature dependence; λ1, λ2 keep the friction term (zero here) finite.
    let table = |temperature_c: f64| TemperatureTable {
        temperature_c,
        currents_a: vec![0.0, 1.0, 2.0],
        f0_n: vec![0.0; 3],
        k_d_n_per_m: vec![k_d; 3],
        c_po_n_s_per_m: vec![c; 3],
        m_f_kg: vec![0.0; 3],
        f_y_n: vec![0.0; 3],
        lambda1_per_s: vec![1.0; 3],
        lambda2_s_per_m: vec![100.0; 3],
    };
    let limits = DataSetLimits {
        name: "linear".into(),
        description: "linear passive damper".into(),
        phi_max_a: 2.0,
        coil_lag_s: 0.025,
        stroke_m: 0.1524,
        extended_length_m: 0.5969,
    };
    Ok(DamperDataSet::new(limits, vec![table(0.0), table(100.0)])?)
}
