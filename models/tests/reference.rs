//! Checks of the reference integrator of (4.41) against two independent paths.

use models::control::{ControlMode, LegController, Skyhook};
use models::damper::{DamperDataSet, LumpedDamper, StrokeState};
use models::suspension::SuspensionSpec;
use models::suspension::reference::{Controllers, HarmonicFloor, ReferenceSimulation, StillFloor};
use nalgebra::DVector;

mod common;

/// The configuration `name`'s URDF: its path and text.
fn urdf(name: &str) -> (String, String) {
    let path = common::urdf_path(name);
    let text = std::fs::read_to_string(&path).unwrap();
    (path, text)
}

/// A damper data set whose force is linear: k_d and c_po only.
fn linear_set() -> DamperDataSet {
    let table = |t: f64| {
        format!(
            "[[table]]\ntemperature_c = {t}\ncurrents_a = [0.0, 1.0, 2.5]\nf0_n = [0.0, 0.0, 0.0]\n\
             k_d_n_per_m = [10000.0, 10000.0, 10000.0]\nc_po_n_s_per_m = [500.0, 500.0, 500.0]\n\
             m_f_kg = [0.0, 0.0, 0.0]\nf_y_n = [0.0, 0.0, 0.0]\nlambda1_per_s = [1.0, 1.0, 1.0]\n\
             lambda2_s_per_m = [100.0, 100.0, 100.0]\n"
        )
    };
    let text = format!(
        "name = \"linear\"\ndescription = \"test\"\nphi_max_a = 2.5\ncoil_lag_s = 0.025\nstroke_m = 0.1524\n\
         extended_length_m = 0.5969\n{}{}",
        table(0.0),
        table(100.0)
    );
    DamperDataSet::from_toml("linear", &text).unwrap()
}

/// With a linear damper and zero current the integrator must reproduce the passive linear
/// model exactly: x(t) = e^{At} x(0) with A of (4.44) — matrix exponential vs RK4.
#[test]
fn linear_free_decay_matches_the_matrix_exponential() {
    let (path, text) = urdf("pyramid");
    let set = linear_set();
    let sus = SuspensionSpec::from_urdf(&path, &text)
        .unwrap()
        .resolve(25.0, |_| Ok::<_, models::damper::DataSetError>(set.clone()))
        .unwrap();
    let plants: Vec<LumpedDamper> = sus
        .dampers
        .iter()
        .map(|d| LumpedDamper::new(set.model_at(25.0).unwrap(), d.q_star_m))
        .collect();
    let off = plants.iter().map(|p| LegController::new(ControlMode::Off, *p, 2.5)).collect();
    let dt = 1e-3;
    let mut sim =
        ReferenceSimulation::new(&sus, plants, Controllers::Decentralized(off), dt, false);
    let x0 = [0.01, -0.004, 0.005, 0.002, -0.003, 0.001];
    sim.set_state(x0, [0.0; 6]);
    let steps = 1500;
    let mut last = None;
    for _ in 0..steps {
        last = Some(sim.step(&StillFloor).unwrap());
    }
    let last = last.unwrap();
    let a = sus.passive_state_matrix().unwrap();
    let mut s0 = DVector::zeros(12);
    s0.rows_mut(0, 6).copy_from_slice(&x0);
    let exact = (a * (steps as f64 * dt)).exp() * s0;
    let got: Vec<f64> = last.displacement.iter().chain(&last.velocity).copied().collect();
    let err = (DVector::from_vec(got) - &exact).amax();
    assert!(err < 1e-7, "max error {err}, exact {exact}");
    assert!(exact.rows(0, 6).amax() > 1e-4, "the motion must not have died out");
}

/// In the symmetric Vertical layout under vertical floor motion the 6-DOF model stays purely
/// vertical, and its heave equals an independent single-DOF integration of
/// (m + 4 m_f) z̈ = −Σk_a (z − w) + 4 (f_d − f_d,static) − 4 m_f ẅ with the nonlinear gse damper,
/// the coil lag and Skyhook on each leg.
#[test]
fn symmetric_heave_reduces_to_the_single_dof_model() {
    let (path, text) = urdf("vertical");
    let gse = DamperDataSet::builtin("gse").unwrap();
    let sus = SuspensionSpec::from_urdf(&path, &text)
        .unwrap()
        .resolve(25.0, DamperDataSet::builtin)
        .unwrap();
    let plant = LumpedDamper::new(gse.model_at(25.0).unwrap(), -0.0762);
    let controller_model = LumpedDamper::new(gse.model_at(50.0).unwrap(), -0.0762);
    let legs = (0..4)
        .map(|_| {
            LegController::new(ControlMode::Skyhook(Skyhook::default()), controller_model, 2.5)
        })
        .collect();
    let dt = 5e-4;
    let mut sim =
        ReferenceSimulation::new(&sus, vec![plant; 4], Controllers::Decentralized(legs), dt, false);
    let floor = HarmonicFloor { amplitude_m: [0.0, 0.0, 0.01], frequency_hz: 2.0 };

    // The single-DOF path: its own state, controller and lag, RK4 with the same held command.
    let m = sus.payload.mass_kg;
    let k: f64 = sus.springs.iter().map(|s| s.axial_n_per_m).sum();
    let mut leg =
        LegController::new(ControlMode::Skyhook(Skyhook::default()), controller_model, 2.5);
    let mut lag = models::damper::CoilLag::new(0.025, 0.0);
    let rest = plant.force_on_body(&StrokeState { q: -0.0762, q_dot: 0.0, q_ddot: 0.0 }, 0.0);
    let accel = |z: f64, zd: f64, phi: f64, t: f64| {
        use models::suspension::reference::FloorMotion;
        let (w, wd, wdd) = floor.at(t);
        let mf = plant.model.at(phi).m_f;
        let s = StrokeState { q: -0.0762 + z - w[2], q_dot: zd - wd[2], q_ddot: 0.0 };
        let f = plant.force_on_body(&s, phi) - rest;
        (-k * (z - w[2]) + 4.0 * (f + mf * wdd[2])) / (m + 4.0 * mf)
    };
    let (mut z, mut zd, mut t, mut peak) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for _ in 0..4000 {
        let a0 = accel(z, zd, lag.current(), t);
        use models::suspension::reference::FloorMotion;
        let (w, wd, wdd) = floor.at(t);
        let s = StrokeState { q: -0.0762 + z - w[2], q_dot: zd - wd[2], q_ddot: a0 - wdd[2] };
        let cmd = leg
            .command(
                &models::control::sensors::LegSignals { stroke: s, vel_z_mps: zd, disp_z_m: z },
                0.0,
            )
            .current_cmd_a;
        let held = |frac: f64| {
            let mut l = lag;
            l.step(cmd, frac * dt)
        };
        let (ph, p1) = (held(0.5), held(1.0));
        let k1 = (zd, a0);
        let k2 = (
            zd + 0.5 * dt * k1.1,
            accel(z + 0.5 * dt * k1.0, zd + 0.5 * dt * k1.1, ph, t + 0.5 * dt),
        );
        let k3 = (
            zd + 0.5 * dt * k2.1,
            accel(z + 0.5 * dt * k2.0, zd + 0.5 * dt * k2.1, ph, t + 0.5 * dt),
        );
        let k4 = (zd + dt * k3.1, accel(z + dt * k3.0, zd + dt * k3.1, p1, t + dt));
        z += dt / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
        zd += dt / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
        lag.step(cmd, dt);
        t += dt;

        let r = sim.step(&floor).unwrap();
        let off_axis = [0, 1, 3, 4, 5].iter().map(|&i| r.displacement[i].abs()).fold(0.0, f64::max);
        assert!(off_axis < 1e-12, "symmetry broken at t = {t}: {:?}", r.displacement);
        assert!(
            (r.displacement[2] - z).abs() < 1e-9 * z.abs().max(1e-3),
            "t = {t}: {} vs {z}",
            r.displacement[2]
        );
        assert!(r.current_cmd_a.iter().all(|&c| (c - cmd).abs() < 1e-9));
        peak = peak.max(z.abs());
    }
    assert!(peak > 1e-3, "the floor must have moved the payload: peak {peak}");
}
