//! A simulation written out for fmi2SerializeFMUstate: the plant's evolving state
//! ([`plant::engine::Plant::state`]), the floor as it was read, and the limit events — so that a
//! state laid back costs the same at 1 s as at 60 s, and never reads the floor's file again (a
//! record that changed on disk since does not change a restored run).
//!
//! Bytes handed to fmi2DeSerializeFMUstate come from anywhere, so every part is checked before
//! it is used: the floor's shape and values, the plant state's length and values (by the
//! plant), the events' elements (by the limit monitor).

use crate::parameters::Parameters;
use crate::simulation::Simulation;
use base64::Engine as _;
use base64::engine::general_purpose::STANDARD;
use fmi_export::FmiError;
use models::signals::{FloorRecord, MAX_SAMPLES};
use models::suspension::limits::Event;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;
use std::sync::Arc;

/// A simulation as numbers.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SavedSimulation {
    plant: Vec<f64>,
    stepped: bool,
    events: Vec<Event>,
    floor: SavedFloor,
}

/// A floor record's nine series, each the little-endian bytes of its f64 samples in base64
/// (exact, and a third of the size of decimal text).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
struct SavedFloor {
    dt: f64,
    duration_s: f64,
    series: Vec<String>,
}

fn bad(why: impl std::fmt::Display) -> FmiError {
    FmiError::error(format!("not a state of this FMU: {why}"))
}

impl SavedFloor {
    fn of(floor: &FloorRecord, duration_s: f64) -> Self {
        let encode = |v: &Vec<f64>| {
            STANDARD.encode(v.iter().flat_map(|x| x.to_le_bytes()).collect::<Vec<u8>>())
        };
        let series = floor.disp.iter().chain(&floor.vel).chain(&floor.acc).map(encode).collect();
        Self { dt: floor.dt, duration_s, series }
    }

    /// The record, checked against the parameters' floor step: nine series of one length
    /// within the floor bounds, finite samples, a duration the floor covers.
    fn read(&self, p: &Parameters) -> Result<(FloorRecord, f64), FmiError> {
        if self.dt != p.real(crate::variables::vr::FLOOR_DT) {
            return Err(bad(format!("its floor step {} s is not floor_dt_s", self.dt)));
        }
        if self.series.len() != 9 {
            return Err(bad("its floor does not have nine series"));
        }
        let mut series = Vec::with_capacity(9);
        for text in &self.series {
            // Checked before decoding: at most MAX_SAMPLES samples of 8 bytes.
            if text.len() > (MAX_SAMPLES * 8).div_ceil(3) * 4 {
                return Err(bad("its floor is longer than a floor may be"));
            }
            let bytes = STANDARD.decode(text).map_err(|e| bad(format!("its floor: {e}")))?;
            if bytes.len() % 8 != 0 {
                return Err(bad("its floor series are not whole f64 values"));
            }
            let values: Vec<f64> = bytes
                .chunks_exact(8)
                .map(|b| f64::from_le_bytes(b.try_into().expect("chunks of 8")))
                .collect();
            if !values.iter().all(|v| v.is_finite()) {
                return Err(bad("its floor samples are not finite"));
            }
            series.push(values);
        }
        let n = series[0].len();
        if n < 4 || series.iter().any(|s| s.len() != n) {
            return Err(bad("its floor series differ in length or have under 4 samples"));
        }
        let duration_ok = self.duration_s.is_finite()
            && self.duration_s > 0.0
            && self.duration_s <= n as f64 * self.dt * (1.0 + 1e-12);
        if !duration_ok {
            return Err(bad(format!(
                "its duration {} s is not covered by its floor",
                self.duration_s
            )));
        }
        let mut it = series.into_iter();
        let mut three = || [(); 3].map(|_| it.next().expect("nine series"));
        let (disp, vel, acc) = (three(), three(), three());
        Ok((FloorRecord { dt: self.dt, disp, vel, acc }, self.duration_s))
    }
}

impl SavedSimulation {
    /// `sim` written out.
    pub fn of(sim: &Simulation) -> Result<Self, FmiError> {
        let (floor, duration_s) = sim.floor();
        Ok(Self {
            plant: sim.plant_state()?,
            stepped: sim.stepped(),
            events: sim.events().to_vec(),
            floor: SavedFloor::of(floor, duration_s),
        })
    }

    /// The simulation this describes, for the parameters `p`: `current` when it was built from
    /// them (its scenario is reused and no file is read), else a plant newly built from `p` —
    /// on the saved floor either way — with the saved state laid onto it.
    pub fn restore(
        &self,
        p: &Parameters,
        current: Option<&Simulation>,
        resources: Option<&PathBuf>,
    ) -> Result<Simulation, FmiError> {
        let (floor, duration_s) = self.floor.read(p)?;
        let mut sim = match current {
            Some(sim) => sim.clone().with_floor(Arc::new(floor), duration_s),
            None => Simulation::on_floor(p, resources, Arc::new(floor), duration_s)?,
        };
        sim.lay(&self.plant, self.stepped, self.events.clone()).map_err(bad)?;
        Ok(sim)
    }
}
