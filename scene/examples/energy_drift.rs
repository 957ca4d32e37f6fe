//! Energy drift of the free Pyramid scene with each leg formulation (strut, impulse-joint
//! chain, multibody chain), side by side: a 20 ms blow, then 10 s of free vibration with the
//! dampers' elastic zero-field part only (no damping), floor at rest. Prints the mean vibration
//! energy over the first and the last half second. Run from the repository root:
//! `cargo run -p mrsim-scene --example energy_drift`.

use models::damper::{DamperDataSet, LumpedDamper};
use models::suspension::SuspensionSpec;
use models::suspension::reference::StillFloor;
use scene::{LegChain, Scene, SceneOptions};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let set = DamperDataSet::from_toml("gse", &std::fs::read_to_string("models/data/gse.toml")?)?;
    let sus =
        SuspensionSpec::from_urdf("pyramid.urdf", &std::fs::read_to_string("urdf/pyramid.urdf")?)?
            .resolve(25.0, |_| Ok::<_, models::damper::DataSetError>(set.clone()))?;
    let model = set.model_at(25.0)?;
    let rest: Vec<f64> =
        sus.dampers.iter().map(|d| LumpedDamper::new(model, d.q_star_m).rest_force(0.0)).collect();
    let dq = |scene: &Scene, i: usize| scene.leg_reading(i).stroke_m - sus.dampers[i].q_star_m;
    let elastic = |scene: &Scene| -> Vec<f64> {
        (0..scene.leg_count()).map(|i| rest[i] - sus.dampers[i].k_d0 * dq(scene, i)).collect()
    };
    let damper_energy = |scene: &Scene| -> f64 {
        (0..scene.leg_count())
            .map(|i| -rest[i] * dq(scene, i) + 0.5 * sus.dampers[i].k_d0 * dq(scene, i).powi(2))
            .sum()
    };
    let dt = 1e-3;
    for chain in [LegChain::Strut, LegChain::ImpulseJoints, LegChain::Multibody] {
        let options = SceneOptions { leg_chain: chain, ..SceneOptions::default() };
        let mut scene = Scene::new(&sus, &rest, options)?;
        scene.set_external_wrench([60.0, 50.0, 120.0], [25.0, 30.0, 15.0]);
        for _ in 0..20 {
            let f = elastic(&scene);
            scene.step(&f, &StillFloor, dt)?;
        }
        scene.set_external_wrench([0.0; 3], [0.0; 3]);
        let mut e = Vec::new();
        for _ in 0..10_000 {
            let f = elastic(&scene);
            scene.step(&f, &StillFloor, dt)?;
            e.push(scene.energy().total_j() + damper_energy(&scene));
        }
        let mean = |s: &[f64]| s.iter().sum::<f64>() / s.len() as f64;
        let (first, last) = (mean(&e[..500]), mean(&e[e.len() - 500..]));
        println!(
            "{chain:?}: {first:.6} J -> {last:.6} J in 10 s ({:+.3} %)",
            100.0 * (last - first) / first
        );
    }
    Ok(())
}
