//! What the scene's test binaries share: the Pyramid (or another configuration) with its
//! zero-field dampers, and their forces at the scene's strokes.
#![allow(dead_code)]

use models::damper::{DamperDataSet, LumpedDamper, StrokeState};
use models::suspension::{Suspension, SuspensionSpec};
use scene::Scene;

/// The damper temperature of the tests [°C].
pub const TEMPERATURE_C: f64 = 25.0;

/// This package's folder.
// The folder cargo gives the running test, not the one it was compiled in: a build directory
// shared by checkouts at different paths (as `.ci/run`'s is) keeps one test binary for all.
fn manifest_dir() -> String {
    std::env::var("CARGO_MANIFEST_DIR").expect("cargo test sets CARGO_MANIFEST_DIR")
}

pub fn dataset() -> DamperDataSet {
    let path = format!("{}/../models/data/gse.toml", manifest_dir());
    DamperDataSet::from_toml("gse", &std::fs::read_to_string(path).unwrap()).unwrap()
}

pub fn urdf_text(name: &str) -> (String, String) {
    let path = format!("{}/../urdf/{name}.urdf", manifest_dir());
    let text = std::fs::read_to_string(&path).unwrap();
    (path, text)
}

/// The configuration with its zero-field damper parameters, its dampers and their rest forces.
pub fn setup(name: &str) -> (Suspension, Vec<LumpedDamper>, Vec<f64>) {
    let (path, text) = urdf_text(name);
    let set = dataset();
    let sus = SuspensionSpec::from_urdf(&path, &text)
        .unwrap()
        .resolve(TEMPERATURE_C, |_| Ok::<_, models::damper::DataSetError>(set.clone()))
        .unwrap();
    let dampers: Vec<LumpedDamper> = sus
        .dampers
        .iter()
        .map(|d| LumpedDamper::new(set.model_at(TEMPERATURE_C).unwrap(), d.q_star_m))
        .collect();
    let rest = dampers.iter().map(|d| d.rest_force(0.0)).collect();
    (sus, dampers, rest)
}

/// Zero-field damper forces for the scene's current stroke states.
pub fn zero_field_forces(scene: &Scene, dampers: &[LumpedDamper]) -> Vec<f64> {
    (0..scene.leg_count())
        .map(|i| {
            let r = scene.leg_reading(i);
            let s = StrokeState {
                q: r.stroke_m,
                q_dot: r.stroke_velocity_mps,
                q_ddot: r.stroke_acceleration_mps2,
            };
            dampers[i].force_on_body(&s, 0.0)
        })
        .collect()
}
