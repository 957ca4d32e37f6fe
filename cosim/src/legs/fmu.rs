//! A damper-leg FMU loaded through the `fmi` crate: ours or any third-party FMU with the
//! documented inputs and outputs, of FMI 2.0 or FMI 3.0 ([`super::coupling`]).

use super::LegUnit;
use super::coupling::{Coupling, Imported};
use super::fmu_log::call_error;
use crate::error::{CoSimError, Result};
use ::fmu::variables::parameter;
use models::control::ic_box::{SensingKind, SensingSettings};
use models::leg::{LegInputs, LegOutputs};
use models::suspension::DamperLink;
use std::cell::RefCell;
use std::collections::HashMap;
use std::path::Path;
use std::rc::Rc;

/// The inputs a damper-leg FMU must declare, in [`LegInputs`] order.
pub const INPUTS: [&str; 7] = LegInputs::NAMES;

/// The accelerometer's inputs an FMU must declare to serve with IC-box sensing, in axis order.
pub const ACCEL_INPUTS: [&str; 3] = LegInputs::ACCEL_NAMES;

/// The outputs it must declare, in [`LegOutputs`] order.
pub const OUTPUTS: [&str; 5] = LegOutputs::NAMES;

/// Instances set free by their legs, by instance name, for the next legs of the same names.
type Spares = Rc<RefCell<HashMap<String, Vec<Box<dyn Coupling>>>>>;

/// A loaded damper-leg FMU (FMI 2.0 or FMI 3.0), ready to instantiate one instance per leg.
///
/// An instance outlives its leg: a dropped leg leaves its instance here, and the next leg of
/// the same name gets it back through fmi2Reset (fmi3Reset) rather than a new fmi2Instantiate,
/// so that a sweep's cases reuse their legs' instances — and the data sets they have read.
pub struct DamperFmu {
    import: Imported,
    spares: Spares,
    inputs: [u32; 7],
    /// The accelerometer's inputs, if the FMU declares them.
    accel_inputs: Option<[u32; 3]>,
    outputs: [u32; 5],
    parameters: HashMap<String, u32>,
}

/// The value references of the documented inputs and outputs in `vars` (name → causality, as
/// the model description spells it, and value reference), or every missing or wrongly-caused
/// one, named.
pub(crate) fn leg_variables(
    path: &Path,
    vars: &HashMap<String, (String, u32)>,
) -> Result<([u32; 7], [u32; 5])> {
    let mut problems = Vec::new();
    let mut find = |name: &str, want: &str| -> u32 {
        match vars.get(name) {
            None => {
                problems.push(format!("missing {want} `{name}`"));
                0
            }
            Some((c, vr)) if c != want => {
                problems.push(format!("`{name}` has causality {c}, expected {want}"));
                *vr
            }
            Some((_, vr)) => *vr,
        }
    };
    let inputs = INPUTS.map(|n| find(n, "input"));
    let outputs = OUTPUTS.map(|n| find(n, "output"));
    if !problems.is_empty() {
        return Err(fmu_error(format!(
            "{} cannot serve as a damper leg: {}",
            path.display(),
            problems.join("; ")
        )));
    }
    Ok((inputs, outputs))
}

/// Parameters to set on an instance before initialization: reals and integers by name, the
/// control mode (enumeration value) and the data set.
#[derive(Debug, Clone, Default)]
pub struct LegParameters {
    /// Real parameters by name.
    pub reals: Vec<(String, f64)>,
    /// Integer parameters by name (besides the control mode).
    pub integers: Vec<(String, i32)>,
    /// `control_mode` enumeration value, if set.
    pub control_mode: Option<i32>,
    /// `dataset`, if set.
    pub dataset: Option<String>,
}

impl DamperFmu {
    /// An instance of this FMU as leg `index`, of damper `d`: its static stroke, current limit
    /// and coil lag, the control law `mode_value` (models::control::mode_value), the temperature
    /// the controller's inverse model was characterized at [°C] and the legs' sensing.
    pub(crate) fn leg_unit(
        &self,
        d: &DamperLink,
        mode_value: i32,
        characterization_c: f64,
        sensing: &SensingSettings,
        index: usize,
    ) -> Result<Box<dyn LegUnit>> {
        let set = &d.dataset;
        let mut params = LegParameters {
            reals: vec![
                (parameter::Q_STAR_M.into(), d.q_star_m),
                (parameter::PHI_MAX_A.into(), set.phi_max_a),
                (parameter::COIL_LAG_S.into(), set.coil_lag_s),
                (parameter::CHARACTERIZATION_TEMPERATURE_C.into(), characterization_c),
            ],
            control_mode: Some(mode_value),
            dataset: Some(d.dataset_source.clone()),
            ..Default::default()
        };
        if sensing.kind == SensingKind::IcBox {
            params.add_sensing(sensing, index)?;
        }
        Ok(Box::new(self.instantiate(&d.name, &params)?))
    }

    /// Loads the FMU at `path` (FMI 2.0 or FMI 3.0, by its model description) and checks that it
    /// declares every documented input and output with the right causality; the error lists
    /// everything missing or wrong.
    pub fn load(path: &Path) -> Result<Self> {
        let cannot =
            |e: String| CoSimError::Fmu(format!("cannot load the FMU {}: {e}", path.display()));
        let import = Imported::from_path(path).map_err(cannot)?;
        if !import.has_co_simulation() {
            return Err(fmu_error(format!(
                "{}: the FMU has no Co-Simulation interface",
                path.display()
            )));
        }
        let vars = import.causalities();
        let (inputs, outputs) = leg_variables(path, &vars)?;
        let accel: Option<Vec<u32>> = ACCEL_INPUTS
            .iter()
            .map(|n| vars.get(*n).filter(|(c, _)| c == "input").map(|(_, vr)| *vr))
            .collect();
        let accel_inputs = accel.map(|v| [v[0], v[1], v[2]]);
        let parameters = vars
            .into_iter()
            .filter(|(_, (c, _))| c == "parameter")
            .map(|(name, (_, vr))| (name, vr))
            .collect();
        let spares = Spares::default();
        Ok(Self { import, spares, inputs, accel_inputs, outputs, parameters })
    }

    /// Parameterizes and initializes one leg named `name`: on the instance a leg of that name
    /// left (reset first), or on a new one. An instance whose reset fails is freed and a new one
    /// made.
    pub fn instantiate(&self, name: &str, params: &LegParameters) -> Result<FmuLeg> {
        let named = |e: String| call_error(name, format!("{name}: {e}"));
        let accel = self.accel_inputs_for(name, params)?;
        let spare = self.spares.borrow_mut().get_mut(name).and_then(Vec::pop);
        let mut inst = match spare.map(|mut inst| inst.reset().map(|()| inst)) {
            Some(Ok(inst)) => inst,
            Some(Err(_)) | None => self.import.instantiate(name).map_err(named)?,
        };
        self.configure(inst.as_mut(), name, params)?;
        let mut inputs = [0; 10];
        inputs[..7].copy_from_slice(&self.inputs);
        let count = match accel {
            Some(vrs) => {
                inputs[7..].copy_from_slice(&vrs);
                10
            }
            None => 7,
        };
        let home = Rc::clone(&self.spares);
        Ok(FmuLeg {
            inst: Some(inst),
            home,
            name: name.into(),
            inputs,
            count,
            outputs: self.outputs,
        })
    }

    /// Instances kept for reuse: left by dropped legs, not yet taken by new ones.
    pub fn spare_instances(&self) -> usize {
        self.spares.borrow().values().map(Vec::len).sum()
    }

    /// Sets `params` on the instance `inst` of leg `name` and initializes it.
    fn configure(&self, inst: &mut dyn Coupling, name: &str, params: &LegParameters) -> Result<()> {
        let vr = |n: &str| {
            self.parameters
                .get(n)
                .copied()
                .ok_or_else(|| fmu_error(format!("{name}: the FMU has no parameter `{n}`")))
        };
        for (n, v) in &params.reals {
            inst.set_reals(&[vr(n)?], &[*v])
                .map_err(|e| call_error(name, format!("{name}: setting `{n}` = {v}: {e}")))?;
        }
        for (n, v) in &params.integers {
            inst.set_integer(vr(n)?, *v)
                .map_err(|e| call_error(name, format!("{name}: setting `{n}` = {v}: {e}")))?;
        }
        if let Some(mode) = params.control_mode {
            inst.set_integer(vr(parameter::CONTROL_MODE)?, mode)
                .map_err(|e| call_error(name, format!("{name}: control_mode = {mode}: {e}")))?;
        }
        if let Some(ds) = &params.dataset {
            let value = std::ffi::CString::new(ds.as_str())
                .map_err(|_| fmu_error(format!("{name}: dataset `{ds}` contains a NUL byte")))?;
            inst.set_text(vr(parameter::DATASET)?, value)
                .map_err(|e| call_error(name, format!("{name}: dataset = {ds}: {e}")))?;
        }
        inst.initialize().map_err(|e| call_error(name, format!("{name}: {e}")))
    }

    /// The accelerometer inputs leg `name` sets each step: the FMU's with IC-box sensing (an
    /// error if it declares none), none otherwise.
    fn accel_inputs_for(&self, name: &str, params: &LegParameters) -> Result<Option<[u32; 3]>> {
        let ic_box = params
            .integers
            .iter()
            .any(|(n, v)| n == parameter::SENSING && *v == SensingKind::IcBox.value());
        match (ic_box, self.accel_inputs) {
            (false, _) => Ok(None),
            (true, Some(vrs)) => Ok(Some(vrs)),
            (true, None) => Err(fmu_error(format!(
                "{name}: sensing = ic-box needs the FMU's accelerometer inputs {}, which it does not declare",
                ACCEL_INPUTS.join(", ")
            ))),
        }
    }
}

impl LegParameters {
    /// The IC box's parameters for leg `index` under `sensing`: its kind, rate, high-pass, noise
    /// scale and the leg's own seed.
    pub fn add_sensing(&mut self, sensing: &SensingSettings, index: usize) -> Result<()> {
        let (integers, reals) =
            ::fmu::variables::sensing_values(sensing, index).map_err(CoSimError::Options)?;
        self.integers.extend(integers.map(|(n, v)| (n.to_string(), v)));
        self.reals.extend(reals.map(|(n, v)| (n.to_string(), v)));
        Ok(())
    }
}

/// One FMU instance (of either version) driven as a leg; dropped, it leaves its instance to its
/// [`DamperFmu`] for the next leg of its name.
pub struct FmuLeg {
    /// The instance (taken back home on drop).
    inst: Option<Box<dyn Coupling>>,
    home: Spares,
    name: String,
    /// The inputs set each step: the first `count` of them (the accelerometer's only with
    /// IC-box sensing).
    inputs: [u32; 10],
    count: usize,
    outputs: [u32; 5],
}

impl FmuLeg {
    fn inst(&mut self) -> &mut dyn Coupling {
        self.inst.as_deref_mut().expect("an FmuLeg holds its instance until it is dropped")
    }
}

impl Drop for FmuLeg {
    fn drop(&mut self) {
        if let Some(inst) = self.inst.take() {
            self.home.borrow_mut().entry(std::mem::take(&mut self.name)).or_default().push(inst);
        }
    }
}

impl LegUnit for FmuLeg {
    fn set_inputs(&mut self, u: &LegInputs) -> Result<()> {
        let mut values = [0.0; 10];
        values[..7].copy_from_slice(&u.to_array());
        values[7..].copy_from_slice(&u.accel_body_mps2);
        let n = self.count;
        let inputs = self.inputs;
        self.inst()
            .set_reals(&inputs[..n], &values[..n])
            .map_err(|e| call_error(&self.name, format!("{}: {e}", self.name)))
    }

    fn outputs(&mut self) -> Result<LegOutputs> {
        let (mut v, outputs) = ([0.0; 5], self.outputs);
        self.inst()
            .get_reals(&outputs, &mut v)
            .map_err(|e| call_error(&self.name, format!("{}: {e}", self.name)))?;
        Ok(LegOutputs::from_array(v))
    }

    fn step(&mut self, t: f64, h: f64) -> Result<()> {
        let stepped = self.inst().step(t, h);
        stepped.map_err(|e| call_error(&self.name, format!("{}: {e}", self.name)))
    }
}

/// An FMU error with its message.
pub(crate) fn fmu_error(message: String) -> CoSimError {
    CoSimError::Fmu(message)
}
