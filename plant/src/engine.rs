//! The plants the master can couple to the damper legs, behind one interface: the Rapier scene
//! (`scene`, the default) and the small-angle reference plant of chapter 4 (`reference`). Both
//! take held axial damper forces and give the sensor readings of 4.58/4.89 and table 5.1.

use crate::error::{CoSimError, Result, singular_mass};
use crate::scenario::Scenario;
use models::leg::LegInputs;
use models::suspension::Suspension;
use models::suspension::limits::LimitSample;
use models::suspension::plant::RigidPlant;
use models::suspension::reference::FloorMotion;
use nalgebra::{Isometry3, Vector3};
use serde::Serialize;

/// Which plant a run couples to the legs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Engine {
    /// The Rapier multibody scene built from the URDF (large motion, gravity on the tilted
    /// cabinet, leg masses).
    Scene,
    /// The small-angle reference plant of chapter 4 (4.41).
    Reference,
}

models::named_enum!(Engine, "engine" {
    Scene => "scene",
        "The Rapier multibody scene built from the URDF (large motion, gravity on the tilted cabinet, leg masses)";
    Reference => "reference", "The small-angle reference plant of chapter 4 (4.41)";
});

/// An engine is written by its name (`scene`, `reference`).
impl Serialize for Engine {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        s.serialize_str(self.name())
    }
}

/// Where the bodies are, for the recording.
#[derive(Debug, Clone)]
pub struct Geometry {
    /// The cabinet frame's pose (identity at equilibrium).
    pub cabinet: Isometry3<f64>,
    /// Floor displacement w̄ [m].
    pub floor_offset: Vector3<f64>,
    /// Each leg's floor pivot and cabinet pin, world [m].
    pub legs: Vec<(Vector3<f64>, Vector3<f64>)>,
    /// Each spring's free end and seat, world [m], and its force magnitude [N].
    pub springs: Vec<(Vector3<f64>, Vector3<f64>, f64)>,
}

/// A plant as the master drives it. Points are in the cabinet frame.
pub trait Plant {
    /// Time [s].
    fn time(&self) -> f64;
    /// Starts at equilibrium relative to where `floor` begins (before the first step).
    fn start_on(&mut self, floor: &dyn FloorMotion);
    /// Leg `i`'s sensor readings.
    fn leg_inputs(&self, i: usize, floor: &dyn FloorMotion, temperature_c: f64) -> LegInputs;
    /// Every leg's inputs into `out` (`legs` of them), as [`Plant::leg_inputs`] gives them.
    fn all_leg_inputs(
        &self,
        legs: usize,
        floor: &dyn FloorMotion,
        temperature_c: f64,
        out: &mut Vec<LegInputs>,
    ) {
        out.clear();
        out.extend((0..legs).map(|i| self.leg_inputs(i, floor, temperature_c)));
    }
    /// Generalized velocity [v_CG; ω] (4.89).
    fn velocity(&self) -> [f64; 6];
    /// Advances by `h` with the damper forces held.
    fn step(&mut self, forces: &[f64], floor: &dyn FloorMotion, h: f64) -> Result<()>;
    /// Absolute acceleration of point `p` [m/s²], world axes.
    fn point_acceleration(&self, p: &Vector3<f64>) -> Vector3<f64>;
    /// Absolute acceleration of point `p` [m/s²] along the cabinet's body-fixed axes: what an
    /// accelerometer mounted there reads (5.3, table 5.1), gravity aside.
    fn point_acceleration_in_cabinet(&self, p: &Vector3<f64>) -> Vector3<f64>;
    /// Displacement of point `p` from equilibrium [m].
    fn point_displacement(&self, p: &Vector3<f64>) -> Vector3<f64>;
    /// The readings of the limit checks (end stops, 5.5.3) after the last step, into `out`'s
    /// buffers.
    fn limit_sample(&self, floor: &dyn FloorMotion, out: &mut LimitSample);
    /// Body positions for the recording.
    fn geometry(&self, floor: &dyn FloorMotion) -> Geometry;
    /// The cabinet frame's pose (identity at equilibrium): [`Geometry::cabinet`] without the
    /// rest of the geometry.
    fn cabinet_pose(&self, floor: &dyn FloorMotion) -> Isometry3<f64>;
    /// A copy that steps on exactly as this plant would: an FMU state held in memory, whose
    /// cost does not grow with the steps taken.
    fn clone_box(&self) -> Box<dyn Plant>;
    /// The evolving state as numbers (a serialized FMU state): [`Plant::set_state`] lays it
    /// onto a plant built from the same scenario.
    fn state(&self) -> Result<Vec<f64>>;
    /// Lays a state from [`Plant::state`] back, after checking it (its length, finite values).
    fn set_state(&mut self, state: &[f64]) -> Result<()>;
}

/// The reference plant with the suspension it was built from.
#[derive(Clone)]
pub struct ReferencePlant {
    plant: RigidPlant,
    sus: Suspension,
    /// The springs preloaded for this payload's equilibrium (the plant's own assumption), for
    /// the limit checks and the recording.
    springs: Vec<scene::statics::Spring>,
}

impl ReferencePlant {
    /// The reference plant of `sus` whose dampers rest with `rest_forces`, with the gravity
    /// (preload) stiffness that the scene has by construction, so that the two engines model the
    /// same physics and differ only where the small-angle assumptions fail.
    pub fn new(sus: &Suspension, rest_forces: Vec<f64>) -> Result<Self> {
        let chain = scene::SceneOptions::default().leg_chain;
        let (springs, _) = scene::statics::balanced_springs(sus, &rest_forces, chain)?;
        Ok(Self {
            plant: RigidPlant::new(sus, rest_forces, true).ok_or_else(singular_mass)?,
            sus: sus.clone(),
            springs,
        })
    }

    fn pose(&self) -> Isometry3<f64> {
        models::suspension::cabinet_pose(&self.sus.cg(), &self.plant.displacement())
    }

    fn floor_pose(&self, floor: &dyn FloorMotion) -> Isometry3<f64> {
        let w = floor.at(self.time()).0;
        Isometry3::translation(w[0], w[1], w[2])
    }
}

impl Plant for ReferencePlant {
    fn time(&self) -> f64 {
        self.plant.time()
    }

    fn start_on(&mut self, floor: &dyn FloorMotion) {
        self.plant.start_on(floor);
    }

    fn leg_inputs(&self, i: usize, floor: &dyn FloorMotion, temperature_c: f64) -> LegInputs {
        self.plant.leg_inputs(i, floor, temperature_c)
    }

    fn all_leg_inputs(
        &self,
        _legs: usize,
        floor: &dyn FloorMotion,
        temperature_c: f64,
        out: &mut Vec<LegInputs>,
    ) {
        self.plant.all_leg_inputs(floor, temperature_c, out);
    }

    fn velocity(&self) -> [f64; 6] {
        self.plant.velocity()
    }

    fn step(&mut self, forces: &[f64], floor: &dyn FloorMotion, h: f64) -> Result<()> {
        self.plant.step(forces, floor, h);
        Ok(())
    }

    fn limit_sample(&self, floor: &dyn FloorMotion, out: &mut LimitSample) {
        // The floor is read once for every leg and spring (this runs after every step).
        let f = self.floor_pose(floor);
        let w = f.translation.vector.into();
        out.stroke_from_mid_m.clear();
        out.stroke_from_mid_m.extend(
            self.sus.dampers.iter().enumerate().map(|(i, d)| self.plant.stroke(i, &w) - d.q_star_m),
        );
        let c = self.pose();
        out.spring_compression_m.clear();
        out.spring_compression_m.extend(self.springs.iter().map(|s| s.compression(&f, &c)));
        let cg_rel = self.point_displacement(&self.sus.cg()) - f.translation.vector;
        out.cg_offset_m = [cg_rel.x, cg_rel.y];
    }

    fn point_acceleration(&self, p: &Vector3<f64>) -> Vector3<f64> {
        self.plant.point_acceleration(&(p - self.sus.cg()))
    }

    fn point_acceleration_in_cabinet(&self, p: &Vector3<f64>) -> Vector3<f64> {
        self.pose().rotation.inverse_transform_vector(&self.point_acceleration(p))
    }

    fn point_displacement(&self, p: &Vector3<f64>) -> Vector3<f64> {
        self.plant.point_displacement(&(p - self.sus.cg()))
    }

    fn cabinet_pose(&self, _floor: &dyn FloorMotion) -> Isometry3<f64> {
        self.pose()
    }

    fn clone_box(&self) -> Box<dyn Plant> {
        Box::new(self.clone())
    }

    fn state(&self) -> Result<Vec<f64>> {
        Ok(self.plant.state())
    }

    fn set_state(&mut self, state: &[f64]) -> Result<()> {
        self.plant.set_state(state).ok_or_else(|| {
            CoSimError::Configuration(format!(
                "a reference plant's state is 19 finite numbers, not these {}",
                state.len()
            ))
        })
    }

    fn geometry(&self, floor: &dyn FloorMotion) -> Geometry {
        let (f, pose) = (self.floor_pose(floor), self.pose());
        Geometry {
            cabinet: pose,
            floor_offset: f.translation.vector,
            legs: self
                .sus
                .dampers
                .iter()
                .map(|d| {
                    (
                        f.transform_point(&d.floor_point).coords,
                        pose.transform_point(&d.body_point).coords,
                    )
                })
                .collect(),
            springs: self
                .springs
                .iter()
                .map(|s| {
                    (
                        f.transform_point(&s.free_end.into()).coords,
                        pose.transform_point(&s.seat.into()).coords,
                        s.force(&f, &pose).norm(),
                    )
                })
                .collect(),
        }
    }
}

/// The Rapier scene.
#[derive(Clone)]
pub struct ScenePlant {
    scene: scene::Scene,
}

impl ScenePlant {
    /// The scene of `sus` whose dampers rest with `rest_forces`, built and integrated with
    /// `options`.
    pub fn new(
        sus: &Suspension,
        rest_forces: &[f64],
        options: scene::SceneOptions,
    ) -> Result<Self> {
        Ok(Self { scene: scene::Scene::new(sus, rest_forces, options)? })
    }
}

impl Plant for ScenePlant {
    fn time(&self) -> f64 {
        self.scene.time()
    }

    fn start_on(&mut self, floor: &dyn FloorMotion) {
        self.scene.start_on(floor);
    }

    fn leg_inputs(&self, i: usize, _floor: &dyn FloorMotion, temperature_c: f64) -> LegInputs {
        self.scene.leg_inputs(i, temperature_c)
    }

    fn velocity(&self) -> [f64; 6] {
        self.scene.velocity()
    }

    fn step(&mut self, forces: &[f64], floor: &dyn FloorMotion, h: f64) -> Result<()> {
        Ok(self.scene.step(forces, floor, h)?)
    }

    fn point_acceleration(&self, p: &Vector3<f64>) -> Vector3<f64> {
        self.scene.point_acceleration(p)
    }

    fn point_acceleration_in_cabinet(&self, p: &Vector3<f64>) -> Vector3<f64> {
        self.scene
            .cabinet_pose()
            .rotation
            .inverse_transform_vector(&self.scene.point_acceleration(p))
    }

    fn point_displacement(&self, p: &Vector3<f64>) -> Vector3<f64> {
        self.scene.point_displacement(p)
    }

    fn limit_sample(&self, _floor: &dyn FloorMotion, out: &mut LimitSample) {
        self.scene.limit_sample(out)
    }

    fn cabinet_pose(&self, _floor: &dyn FloorMotion) -> Isometry3<f64> {
        self.scene.cabinet_pose()
    }

    fn clone_box(&self) -> Box<dyn Plant> {
        Box::new(self.clone())
    }

    fn state(&self) -> Result<Vec<f64>> {
        Ok(self.scene.state()?)
    }

    fn set_state(&mut self, state: &[f64]) -> Result<()> {
        Ok(self.scene.set_state(state)?)
    }

    fn geometry(&self, _floor: &dyn FloorMotion) -> Geometry {
        let forces = self.scene.spring_forces();
        Geometry {
            cabinet: self.scene.cabinet_pose(),
            floor_offset: self.scene.floor_displacement(),
            legs: (0..self.scene.leg_count()).map(|i| self.scene.leg_ends(i)).collect(),
            springs: (0..self.scene.spring_count())
                .map(|j| {
                    let (a, c) = self.scene.spring_ends(j);
                    (a, c, forces[j].norm())
                })
                .collect(),
        }
    }
}

/// Each damper's zero-field static force at q* at the temperature `sus` was resolved at, which
/// the springs' preload balances.
pub fn rest_forces(sus: &Suspension) -> Vec<f64> {
    sus.dampers
        .iter()
        .map(|d| models::damper::LumpedDamper::new(d.model, d.q_star_m).rest_force(0.0))
        .collect()
}

/// The reference plant of `scenario` (for the benchmark's export of its matrices).
pub fn plant_for(scenario: &Scenario) -> Result<RigidPlant> {
    let sus = &scenario.suspension;
    RigidPlant::new(sus, rest_forces(sus), false).ok_or_else(singular_mass)
}

/// The plant of `scenario` on `engine`, a scene built with `options`.
pub fn make_plant(
    engine: Engine,
    scenario: &Scenario,
    options: scene::SceneOptions,
) -> Result<Box<dyn Plant>> {
    let sus = &scenario.suspension;
    let rest = rest_forces(sus);
    Ok(match engine {
        Engine::Scene => Box::new(ScenePlant::new(sus, &rest, options)?),
        Engine::Reference => Box::new(ReferencePlant::new(sus, rest)?),
    })
}
