//! The Rapier scene against the reference model of chapter 4 and against mechanics: static
//! equilibrium (5.8), the six frequencies (linearization and FFT of a free response), energy
//! conservation, forced response at small amplitude, and malformed scenes.

mod common;

use common::{setup, urdf_text, zero_field_forces};
use models::suspension::limits::{LimitMonitor, LimitSample};
use models::suspension::reference::{FloorMotion, StillFloor};
use models::suspension::{Suspension, SuspensionSpec};
use nalgebra::DMatrix;
use scene::statics::G;
use scene::{Scene, SceneError, SceneOptions};

/// The elastic part of the zero-field damper (rest force and k_d,0, no damping).
fn elastic_forces(scene: &Scene, sus: &Suspension, rest: &[f64]) -> Vec<f64> {
    (0..scene.leg_count())
        .map(|i| {
            rest[i]
                - sus.dampers[i].k_d0 * (scene.leg_reading(i).stroke_m - sus.dampers[i].q_star_m)
        })
        .collect()
}

/// Static equilibrium (5.8)–(5.10): started at the drawn pose with the real zero-field dampers,
/// the cabinet does not move, every damper stays at mid-stroke q*, and each spring's sag is
/// the one (5.8) gives for its share of the load: the payload's weight, less the dampers'
/// static push, plus what the leg links' weight hangs on the cabinet (their moment about the
/// floor pivot, computed here from the leg masses independently of the scene; a riding rod's
/// weight along the axis too), for both leg formulations.
#[test]
fn starts_in_static_equilibrium_with_the_sag_of_5_8() {
    for chain in [scene::LegChain::Strut, scene::LegChain::ImpulseJoints] {
        for name in ["pyramid", "vertical", "trapezoid", "vee", "hexapod"] {
            static_equilibrium(name, chain);
        }
    }
}

/// The static-equilibrium check of configuration `name` with its legs built as `chain`.
fn static_equilibrium(name: &str, chain: scene::LegChain) {
    let (sus, dampers, rest) = setup(name);
    let options = SceneOptions { leg_chain: chain, ..SceneOptions::default() };
    let mut scene = Scene::new(&sus, &rest, options).unwrap();
    let riding = |rod_kg: f64| if chain.rod_rides_the_stroke() { rod_kg } else { 0.0 };
    let mut worst: f64 = 0.0;
    // The working limits are watched from outside the scene, after every step.
    let (mut limits, mut sample) = (LimitMonitor::new(&sus), LimitSample::default());
    for _ in 0..2000 {
        let f = zero_field_forces(&scene, &dampers);
        scene.step(&f, &StillFloor, 1e-3).unwrap();
        worst = worst.max(scene.point_displacement(&sus.cg()).norm());
        scene.limit_sample(&mut sample);
        limits.check(scene.time(), &sample.reading());
    }
    // Vertical balance of (5.8), summed over the N identical springs.
    let mut load = sus.payload.mass_kg * G;
    for (d, f) in sus.dampers.iter().zip(&rest) {
        let (pivot, pin) = (d.floor_point.coords, d.body_point.coords);
        let len = (pin - pivot).norm();
        let u = (pin - pivot) / len;
        let axial = f - riding(d.rod.mass_kg) * G * u.z;
        let arm = d.cylinder.mass_kg * d.cylinder.com_m + d.rod.mass_kg * (len + d.rod.com_m);
        // Weight moment about the pivot, carried at the pin across the axis.
        let across_z = -G * arm * (1.0 - u.z * u.z) / len;
        load -= axial * u.z + across_z;
    }
    let k_a: f64 = sus.springs.iter().map(|s| s.axial_n_per_m).sum();
    let sag = load / k_a;
    for (j, c) in scene.spring_compressions().iter().enumerate() {
        assert!(
            (c - sag).abs() < 1e-4 * sag,
            "{name} {chain:?} spring {j}: sag {c} m vs (5.8) {sag} m"
        );
    }
    for i in 0..scene.leg_count() {
        let q = scene.leg_reading(i).stroke_m;
        let q_star = sus.dampers[i].q_star_m;
        assert!(
            (q - q_star).abs() < 1e-4 * q_star.abs(),
            "{name} leg {i}: stroke {q} vs q* {q_star}"
        );
    }
    assert!(worst < 1e-4 * sag, "{name}: the cabinet moved {worst} m from its start (sag {sag} m)");
    assert!(limits.events().is_empty(), "{name}: {:?}", limits.events());
}

/// The reference model's undamped frequencies — M̄ + m̄_f,0 and K̄ + k̄_d,0 of (4.33)/(4.44)
/// with the preload (gravity) stiffness — and its mode shapes as the columns of Φ. The leg
/// links' mass, which chapter 4 leaves out, is accounted for by adding each leg's effective
/// mass at its pin (the rod sliding with it, both links swinging about the pivot).
fn reference_undamped(sus: &Suspension) -> (Vec<f64>, DMatrix<f64>) {
    let cg = sus.cg();
    let mut mass = sus.mass_matrix() + sus.damper_inertia();
    for d in &sus.dampers {
        let (pivot, pin) = (d.floor_point.coords, d.body_point.coords);
        let len = (pin - pivot).norm();
        let legs = scene::statics::LegMass::of(d, scene::SceneOptions::default().leg_chain);
        let mut e = nalgebra::Matrix3x6::zeros();
        e.fixed_view_mut::<3, 3>(0, 0).copy_from(&nalgebra::Matrix3::identity());
        e.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-models::suspension::skew(&(pin - cg))));
        mass += e.transpose() * legs.pin_mass(&((pin - pivot) / len), len) * e;
    }
    let k = sus.spring_stiffness() + sus.damper_stiffness() + sus.geometric_stiffness();
    let mi = mass.try_inverse().unwrap();
    let mut a = DMatrix::zeros(12, 12);
    a.view_mut((0, 6), (6, 6)).fill_with_identity();
    a.view_mut((6, 0), (6, 6)).copy_from(&(-mi * k));
    let modes = sus.modes_of(&a);
    let freqs = modes.iter().map(|m| m.frequency_hz).collect();
    let phi = DMatrix::from_fn(6, modes.len(), |r, c| modes[c].shape[r]);
    (freqs, phi)
}

fn peak_near(x: &[f64], fs: f64, f0: f64) -> f64 {
    use realfft::RealFftPlanner;
    let n = (x.len() * 4).next_power_of_two();
    let mut buf = vec![0.0; n];
    let len = x.len() as f64;
    for (k, v) in x.iter().enumerate() {
        let w = 0.5 - 0.5 * (2.0 * std::f64::consts::PI * k as f64 / (len - 1.0)).cos();
        buf[k] = v * w;
    }
    let fft = RealFftPlanner::<f64>::new().plan_fft_forward(n);
    let mut spec = fft.make_output_vec();
    fft.process(&mut buf, &mut spec).unwrap();
    let df = fs / n as f64;
    let (lo, hi) = (((f0 * 0.9) / df) as usize, ((f0 * 1.1) / df) as usize + 1);
    let (k, _) = (lo..=hi).map(|k| (k, spec[k].norm())).max_by(|a, b| a.1.total_cmp(&b.1)).unwrap();
    let (a, b, c) = (spec[k - 1].norm().ln(), spec[k].norm().ln(), spec[k + 1].norm().ln());
    (k as f64 + 0.5 * (a - c) / (a - 2.0 * b + c)) * df
}

/// Free vibration at small amplitude, zero current (the dampers' elastic zero-field part, no
/// damping): the scene's linearization (leg masses included) and the FFT of its free response
/// (projected on the reference mode shapes) both give the reference model's six frequencies,
/// gravity stiffness included, within 1 %. Also, with damping off and the floor at rest, the
/// mechanical energy — scene bodies, springs, gravity and the dampers' elastic potential —
/// drifts by less than 0.1 % over 60 s.
#[test]
fn six_frequencies_and_energy_agree_with_the_reference_model() {
    for name in ["pyramid", "vertical", "trapezoid", "vee", "hexapod"] {
        free_vibration(name);
    }
}

fn free_vibration(name: &str) {
    let (sus, _, rest) = setup(name);
    let (f_ref, phi) = reference_undamped(&sus);
    assert_eq!(f_ref.len(), 6);
    let options = SceneOptions { substeps: 1, ..SceneOptions::default() };
    let mut scene = Scene::new(&sus, &rest, options).unwrap();
    let mut f_lin = scene.linearize().undamped_frequencies_hz().unwrap();
    f_lin.sort_by(f64::total_cmp);
    let mut sorted = f_ref.clone();
    sorted.sort_by(f64::total_cmp);
    for (a, b) in f_lin.iter().zip(&sorted) {
        assert!(
            (a - b).abs() < 0.01 * b,
            "{name}: linearization {a} Hz vs reference {b} Hz ({f_lin:?} vs {sorted:?})"
        );
    }

    let dt = 1e-3;
    let damper_energy = |scene: &Scene| -> f64 {
        (0..scene.leg_count())
            .map(|i| {
                let dq = scene.leg_reading(i).stroke_m - sus.dampers[i].q_star_m;
                -rest[i] * dq + 0.5 * sus.dampers[i].k_d0 * dq * dq
            })
            .sum()
    };
    // A 20 ms blow in all six directions, then free vibration.
    scene.set_external_wrench([60.0, 50.0, 120.0], [25.0, 30.0, 15.0]);
    for _ in 0..20 {
        let f = elastic_forces(&scene, &sus, &rest);
        scene.step(&f, &StillFloor, dt).unwrap();
    }
    scene.set_external_wrench([0.0; 3], [0.0; 3]);
    let steps = 60_000;
    let mut x: Vec<[f64; 6]> = Vec::with_capacity(steps);
    let mut energy = Vec::with_capacity(steps);
    let cg = sus.cg();
    for _ in 0..steps {
        let f = elastic_forces(&scene, &sus, &rest);
        scene.step(&f, &StillFloor, dt).unwrap();
        let pose = scene.cabinet_pose();
        let d = scene.point_displacement(&cg);
        let r = pose.rotation.scaled_axis();
        x.push([d.x, d.y, d.z, r.x, r.y, r.z]);
        energy.push(scene.energy().total_j() + damper_energy(&scene));
    }
    // Drift: the mean energy over the first and the last second (the symplectic integrator's
    // energy oscillates within a step; it must not trend).
    let mean = |s: &[f64]| s.iter().sum::<f64>() / s.len() as f64;
    let (first, last) = (mean(&energy[..1000]), mean(&energy[steps - 1000..]));
    assert!(first > 0.0);
    assert!((last - first).abs() < 1e-3 * first, "{name}: energy {first} J → {last} J over 60 s");

    let phi_inv = phi.clone().try_inverse().unwrap();
    for (k, f0) in f_ref.iter().enumerate() {
        let eta: Vec<f64> =
            x.iter().map(|s| (0..6).map(|c| phi_inv[(k, c)] * s[c]).sum::<f64>()).collect();
        let f = peak_near(&eta, 1.0 / dt, *f0);
        assert!(
            (f - f0).abs() < 0.01 * f0,
            "{name} mode {k}: free response {f} Hz vs reference {f0} Hz"
        );
    }
}

/// A floor motion scaled by `scale`.
struct Scaled<'a>(&'a dyn FloorMotion, f64);

impl FloorMotion for Scaled<'_> {
    fn at(&self, t: f64) -> ([f64; 3], [f64; 3], [f64; 3]) {
        let (w, v, a) = self.0.at(t);
        let s = self.1;
        (w.map(|x| x * s), v.map(|x| x * s), a.map(|x| x * s))
    }
}

/// Forced response at 1 % of the Colored amplitude, Control Off: the top-corner RMS
/// acceleration per axis agrees with the reference ODE of (4.41) (with its preload stiffness)
/// within 3 %.
#[test]
fn small_forced_response_matches_the_reference_ode() {
    use models::control::{ControlMode, LegController};
    use models::signals::{DisturbanceKind, synthesize};
    use models::suspension::reference::{Controllers, ReferenceSimulation};
    let (sus, dampers, rest) = setup("pyramid");
    let dt = 1e-3;
    let duration = 20.0;
    let record = synthesize(&DisturbanceKind::Colored.spectrum(), duration + 1.0, dt, 7);
    let floor = Scaled(&record, 0.01);
    let corner = sus.accelerometer("top_corner").unwrap();
    let off = dampers.iter().map(|p| LegController::new(ControlMode::Off, *p, 2.5)).collect();
    let mut reference =
        ReferenceSimulation::new(&sus, dampers.clone(), Controllers::Decentralized(off), dt, true);
    let mut scene = Scene::new(&sus, &rest, SceneOptions::default()).unwrap();
    // Both start at equilibrium on the floor where it begins (the record starts off zero).
    reference.start_on(&floor);
    scene.start_on(&floor);
    let steps = (duration / dt) as usize;
    let (mut ss_ref, mut ss_scene) = ([0.0; 3], [0.0; 3]);
    for k in 0..steps {
        reference.step(&floor).unwrap();
        let f = zero_field_forces(&scene, &dampers);
        scene.step(&f, &floor, dt).unwrap();
        if k >= 2000 {
            let a_ref = reference.point_acceleration(&corner);
            let a_scene = scene.point_acceleration(&(corner + sus.cg()));
            for ax in 0..3 {
                ss_ref[ax] += a_ref[ax] * a_ref[ax];
                ss_scene[ax] += a_scene[ax] * a_scene[ax];
            }
        }
    }
    for ax in 0..3 {
        let (r, s) = (ss_ref[ax].sqrt(), ss_scene[ax].sqrt());
        assert!((s - r).abs() < 0.03 * r, "axis {ax}: scene RMS {s} vs reference {r}");
    }
}

/// Malformed scenes are errors that name the element: a zero-length leg, a massless link, a
/// leg naming an unknown link (caught where the URDF is read).
#[test]
fn malformed_scenes_name_the_element() {
    let (sus, _, rest) = setup("pyramid");
    let mut s = sus.clone();
    s.dampers[1].body_point = s.dampers[1].floor_point;
    let e = Scene::new(&s, &rest, SceneOptions::default()).err().unwrap();
    assert!(matches!(&e, SceneError::ZeroLengthLeg { leg } if leg == &sus.dampers[1].name), "{e}");
    let mut s = sus.clone();
    s.dampers[2].rod.mass_kg = 0.0;
    let e = Scene::new(&s, &rest, SceneOptions::default()).err().unwrap().to_string();
    assert!(e.contains(&sus.dampers[2].name) && e.contains("rod") && e.contains("mass"), "{e}");
    let mut scene = Scene::new(&sus, &rest, SceneOptions::default()).unwrap();
    let e = scene.step(&rest[..1], &StillFloor, 1e-3).err().unwrap().to_string();
    assert!(e.contains("damper forces"), "{e}");
    let mut s = sus.clone();
    s.payload.mass_kg = 0.0;
    let e = Scene::new(&s, &rest, SceneOptions::default()).err().unwrap().to_string();
    assert!(e.contains("cabinet") && e.contains("mass"), "{e}");

    let (path, text) = urdf_text("pyramid");
    let bad = text.replacen("<parent link=\"leg1_cross\"/>", "<parent link=\"leg1_crosss\"/>", 1);
    let e = SuspensionSpec::from_urdf(&path, &bad).err().unwrap().to_string();
    assert!(e.contains("leg1_crosss"), "{e}");
    let bad = text.replacen("<mass value=\"2.5\"/>", "<mass value=\"0\"/>", 1);
    let e = SuspensionSpec::from_urdf(&path, &bad).err().unwrap().to_string();
    assert!(e.contains("leg1_cylinder") && e.contains("mass"), "{e}");
}
