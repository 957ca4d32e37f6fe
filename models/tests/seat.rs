//! The dissertation's chapter 3 conclusions must come out of the seat physics (3.5.1, 3.5.3).

use models::damper::DamperDataSet;
use models::seat::{Occupant, SeatModel};

fn seat(temperature: f64, characterization: f64, skyhook: bool, occupant: Occupant) -> SeatModel {
    let efv = DamperDataSet::builtin("efv").unwrap();
    let m = occupant.sprung_mass_kg();
    SeatModel {
        mass_kg: m,
        k_a: 55e3,
        plant: efv.model_at(temperature).unwrap(),
        controller_model: efv.model_at(characterization).unwrap(),
        skyhook_gain: skyhook.then(|| SeatModel::critical_skyhook_gain(55e3, m)),
        phi_max_a: efv.phi_max_a,
        coil_lag_s: efv.coil_lag_s,
        friction: true,
    }
}

/// Peak transmissibility and its frequency over a sweep.
fn peak(model: &SeatModel) -> (f64, f64) {
    let mut best = (0.0, 0.0);
    for k in 0..70 {
        let f = 1.0 * (12.0f64).powf(k as f64 / 69.0);
        let r = model.harmonic_response(f, 400);
        if r.transmissibility > best.1 {
            best = (f, r.transmissibility);
        }
    }
    best
}

/// 3.5.1: from 0 to 100 °C the passive resonant peak rises by more than a factor of two while
/// the Skyhook peak rises by less than 30 %.
#[test]
fn skyhook_is_robust_to_temperature_and_passive_is_not() {
    let o = Occupant::Male50th;
    let passive = (peak(&seat(0.0, 50.0, false, o)), peak(&seat(100.0, 50.0, false, o)));
    let sky = (peak(&seat(0.0, 50.0, true, o)), peak(&seat(100.0, 50.0, true, o)));
    println!("passive {passive:?} skyhook {sky:?}");
    assert!(passive.1.1 > 2.0 * passive.0.1, "passive peak {passive:?}");
    assert!(sky.1.1 < 1.3 * sky.0.1, "skyhook peak {sky:?}");
    assert!(passive.1.0 > passive.0.0, "the hot damper's stiffness raises the passive resonance");
}

/// 3.5.3: characterizing the controller's damper model at 0 °C and operating at 100 °C isolates
/// worse at resonance than characterizing at 50 °C.
#[test]
fn characterize_hot() {
    let o = Occupant::Male50th;
    let cold = peak(&seat(100.0, 0.0, true, o));
    let warm = peak(&seat(100.0, 50.0, true, o));
    println!("char 0 °C {cold:?}, char 50 °C {warm:?}");
    assert!(cold.1 > warm.1, "characterized at 0 °C {cold:?} vs 50 °C {warm:?}");
}
