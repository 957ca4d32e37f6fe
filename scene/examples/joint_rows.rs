//! The joint-row lever of the scene's cost, measured rather than assumed (issue 18): Rapier
//! stepping the Pyramid's cabinet on its four legs built two ways, side by side, with the
//! scene's solver settings (one outer iteration of two warm-started PGS sweeps, 1 ms):
//!
//! - `chain`: the scene's former legs (`LegChain::ImpulseJoints`) — cylinder and rod bodies, a
//!   universal joint at the floor (4 locked rows), a prismatic stroke (5) and a spherical joint at
//!   the cabinet (3): 12 rows;
//! - `strut`: the scene's legs since the seventh session (`LegChain::Strut`) — cylinder and rod
//!   as one body, the universal joint at the floor and a generic joint at the cabinet that leaves
//!   the stroke and all three rotations free (2 rows): 6 rows.
//!
//! Only the cost is compared here, in bare Rapier; `cargo run -p mrsim-cosim --example
//! step_size_study` compares the two formulations' results. The cabinet is held by spring-dampers in every direction (the coil
//! springs' role) and shaken laterally at 2 Hz, so every joint works. Run from the repository root:
//! `cargo run -p mrsim-scene --example joint_rows`.

use models::suspension::SuspensionSpec;
use rapier3d_f64::prelude::*;
use std::time::Instant;

/// Which leg formulation to build.
#[derive(Clone, Copy, Debug)]
enum Legs {
    Chain,
    Strut,
}

fn v(p: &nalgebra::Point3<f64>) -> Vector {
    Vector::new(p.x, p.y, p.z)
}

/// The frame whose X axis is the leg axis `u`, at `at`.
fn leg_frame(at: Vector, u: Vector) -> Pose {
    let rot = Rotation::from_rotation_arc(Vector::Z, u);
    let x_to_z = Rotation::from_rotation_arc(Vector::X, Vector::Z);
    Pose::from_parts(at, rot * x_to_z)
}

fn body(at: Vector, u: Vector, mass: f64, com: f64, inertia: f64) -> RigidBody {
    RigidBodyBuilder::dynamic()
        .can_sleep(false)
        .pose(Pose::from_parts(at, Rotation::from_rotation_arc(Vector::Z, u)))
        .additional_mass_properties(MassProperties::new(
            Vector::new(0.0, 0.0, com),
            mass,
            Vector::new(inertia, inertia, 1e-4),
        ))
        .build()
}

/// The Pyramid on `legs`, returning the world and the cabinet's handle.
fn build(sus: &models::suspension::Suspension, legs: Legs) -> (PhysicsWorld, RigidBodyHandle) {
    let mut world = PhysicsWorld::new();
    world.integration_parameters.num_solver_iterations = 1;
    world.integration_parameters.num_internal_pgs_iterations = 2;
    world.integration_parameters.warmstart_joints = true;
    world.integration_parameters.max_ccd_substeps = 0;
    let floor = world.insert_body(RigidBodyBuilder::kinematic_position_based().build());
    let i = sus.payload.inertia_kg_m2;
    let cabinet = world.insert_body(
        RigidBodyBuilder::dynamic()
            .can_sleep(false)
            .additional_mass_properties(MassProperties::new(
                v(&sus.cg().into()),
                sus.payload.mass_kg,
                Vector::new(i[0][0], i[1][1], i[2][2]),
            ))
            .build(),
    );
    for d in &sus.dampers {
        let (pivot, pin) = (v(&d.floor_point), v(&d.body_point));
        let len = (pin - pivot).length();
        let u = (pin - pivot) / len;
        let universal = GenericJointBuilder::new(JointAxesMask::LIN_AXES | JointAxesMask::ANG_X)
            .local_frame1(leg_frame(pivot, u))
            .local_frame2(leg_frame(Vector::ZERO, Vector::Z))
            .contacts_enabled(false)
            .build();
        let (c, r) = (&d.cylinder, &d.rod);
        match legs {
            Legs::Chain => {
                let cylinder =
                    world.insert_body(body(pivot, u, c.mass_kg, c.com_m, c.inertia_kg_m2[0]));
                let rod = world.insert_body(body(pin, u, r.mass_kg, r.com_m, r.inertia_kg_m2[0]));
                let stroke = PrismaticJointBuilder::new(Vector::Z)
                    .local_anchor1(Vector::new(0.0, 0.0, len))
                    .local_anchor2(Vector::ZERO)
                    .build();
                world.insert_impulse_joint(cylinder, rod, stroke);
                world.insert_impulse_joint(floor, cylinder, universal);
                let ball = SphericalJointBuilder::new()
                    .local_anchor1(Vector::ZERO)
                    .local_anchor2(pin)
                    .contacts_enabled(false)
                    .build();
                world.insert_impulse_joint(rod, cabinet, ball);
            }
            Legs::Strut => {
                let mass = c.mass_kg + r.mass_kg;
                let com = (c.mass_kg * c.com_m + r.mass_kg * (len + r.com_m)) / mass;
                let strut = world.insert_body(body(
                    pivot,
                    u,
                    mass,
                    com,
                    c.inertia_kg_m2[0] + r.inertia_kg_m2[0],
                ));
                world.insert_impulse_joint(floor, strut, universal);
                // Stroke (the frames' X, along the leg) and every rotation free.
                let slider = GenericJointBuilder::new(JointAxesMask::LIN_Y | JointAxesMask::LIN_Z)
                    .local_frame1(leg_frame(Vector::new(0.0, 0.0, len), Vector::Z))
                    .local_frame2(leg_frame(pin, u))
                    .contacts_enabled(false)
                    .build();
                world.insert_impulse_joint(strut, cabinet, slider);
            }
        }
    }
    (world, cabinet)
}

/// Microseconds per step over `steps` steps of 1 ms, and the cabinet's largest lateral
/// excursion [m] (the two builds must move alike for the comparison to mean anything).
fn time_steps(sus: &models::suspension::Suspension, legs: Legs, steps: usize) -> (f64, f64) {
    let (mut world, cabinet) = build(sus, legs);
    let (m, k, c) = (sus.payload.mass_kg, 5.0e4, 2.0e3);
    let start = Instant::now();
    let mut excursion: f64 = 0.0;
    for n in 0..steps {
        let t = n as f64 * 1e-3;
        let b = &mut world.bodies[cabinet];
        let (x, vel) = (b.translation(), b.linvel());
        let (tilt, spin) = (b.rotation().to_scaled_axis(), b.angvel());
        b.reset_forces(true);
        b.reset_torques(true);
        // Springs in every direction (the coil springs' role), a 2 Hz shake.
        let shake = 0.05 * m * 9.81 * (2.0 * std::f64::consts::PI * 2.0 * t).sin();
        b.add_force(Vector::new(shake, 0.5 * shake, m * 9.81) - x * k - vel * c, true);
        b.add_torque(-tilt * (0.3 * k) - spin * (0.3 * c), true);
        world.step();
        excursion = excursion.max(world.bodies[cabinet].translation().x.abs());
    }
    (1e6 * start.elapsed().as_secs_f64() / steps as f64, excursion)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let set = models::damper::DamperDataSet::from_toml(
        "gse",
        &std::fs::read_to_string("models/data/gse.toml")?,
    )?;
    let sus =
        SuspensionSpec::from_urdf("pyramid.urdf", &std::fs::read_to_string("urdf/pyramid.urdf")?)?
            .resolve(25.0, |_| Ok::<_, models::damper::DataSetError>(set.clone()))?;
    let steps = 20_000;
    let mut sums = [0.0; 2];
    for round in 0..5 {
        let (chain, x_chain) = time_steps(&sus, Legs::Chain, steps);
        let (strut, x_strut) = time_steps(&sus, Legs::Strut, steps);
        println!(
            "round {round}: chain (12 rows/leg) {chain:.2} µs/step, strut (6 rows/leg) {strut:.2} µs/step; \
             largest lateral excursion {:.1} mm and {:.1} mm",
            1e3 * x_chain,
            1e3 * x_strut
        );
        sums[0] += chain;
        sums[1] += strut;
    }
    println!("chain / strut cost: {:.2}x", sums[0] / sums[1]);
    Ok(())
}
