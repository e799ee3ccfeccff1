//! The tyre footprint of the paper's Eqs. 11–15 against a hand calculation, and its wiring into
//! the model.
#![allow(clippy::unwrap_used)]

use beamride::physics::{ContactModel, Model, Scenario, TyreData, footprint, structure_footprint};

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs()
}

/// Hand calculation (by calculator, step by step) for G = 200 kN, n = 8 tyres of lb = 0.25 m,
/// R = 0.5 m, P = 250 kPa, γ = 0.577, axle loads 120 and 80 kN:
///
/// - Eq. 11: 12.5·200/(8·0.25·0.5·250000) = 2500/250000 = 0.01;
///   Δ = (1 − √(1 − 0.0001))·0.5 = 2.500063e-5 m;
/// - Eq. 12: √(2Δ/R) = √(1.000025e-4) = 0.01000013; −a·b = 22.54·21.54 = 485.5116;
///   √(485.5116/0.01000013) = 220.3419, so P_w1 = 220.3419·Q_1/(lb·R);
/// - Eq. 13: α = 1/220.3419 = 0.00453840; β = 22.54·e^(−21.54·0.00453840) = 22.54·e^(−0.0977572)
///   = 20.44083; α·β = 0.0927687;
/// - Eq. 14: Δ_i = (1 − √(1 − 0.0927687²))·0.5 = 0.00215616 m;
/// - Eq. 15: l = 2·0.577·√(2·0.5·0.00215616 − 0.00215616²) = 1.154·√0.00215151 = 0.0535275 m.
#[test]
fn footprint_matches_a_hand_calculation() {
    let tyre = TyreData {
        width: 0.25,
        count: 8,
        pressure: 2.5e5,
    };
    let f = footprint(&tyre, 0.5, 0.577, 200e3, &[120e3, 80e3]).unwrap();
    assert!(close(f.eq11_argument, 0.01, 1e-12));
    assert!(close(f.mean_deflection, 2.500063e-5, 1e-6));
    for i in 0..2 {
        assert!(close(f.alpha[i], 0.00453840, 1e-5), "α = {}", f.alpha[i]);
        assert!(close(f.beta[i], 20.44083, 1e-6), "β = {}", f.beta[i]);
        assert!(close(f.deflections[i], 0.00215616, 1e-5));
        assert!(close(f.lengths[i], 0.0535275, 1e-5), "l = {}", f.lengths[i]);
    }
    // Eq. 12 per tyre: Q_1 = 120 kN / 4 tyres = 30 kN; P_w1 = 220.3419·30000/0.125.
    assert!(close(
        f.practical_pressures[0],
        220.3419 * 30e3 / 0.125,
        1e-6
    ));
    assert!(close(
        f.practical_pressures[1],
        220.3419 * 20e3 / 0.125,
        1e-6
    ));
}

/// Eqs. 12–13 are homogeneous in the loads: how the weight is shared between the axles does not
/// change the footprint, only Eq. 11 (total weight, tyres, pressure) does.
#[test]
fn footprint_depends_on_the_loads_only_through_eq_11() {
    let tyre = TyreData::default();
    let a = footprint(&tyre, 0.45, 0.577, 2.2e5, &[1.2e5, 1.0e5]).unwrap();
    let b = footprint(&tyre, 0.45, 0.577, 2.2e5, &[0.5e5, 1.7e5]).unwrap();
    assert!(close(a.lengths[0], b.lengths[1], 1e-12));
    assert!(close(a.lengths[0], a.lengths[1], 1e-12));
    // A heavier vehicle on the same tyres flattens them more.
    let heavy = footprint(&tyre, 0.45, 0.577, 4.4e5, &[2.4e5, 2.0e5]).unwrap();
    assert!(heavy.lengths[0] > a.lengths[0]);
    // More tyres share the weight: shorter footprints.
    let more = TyreData {
        count: 12,
        ..TyreData::default()
    };
    let spread = footprint(&more, 0.45, 0.577, 2.2e5, &[1.2e5, 1.0e5]).unwrap();
    assert!(spread.lengths[0] < a.lengths[0]);
}

#[test]
fn overloaded_tyres_are_refused() {
    // 12.5·G/(n·lb·R·P) with G in kN ≥ 1.
    let tiny = TyreData {
        width: 0.01,
        count: 1,
        pressure: 1e4,
    };
    let e = footprint(&tiny, 0.45, 0.577, 2.2e5, &[1.2e5, 1.0e5]).unwrap_err();
    assert!(e.to_string().contains("Eq. 11"), "{e}");
    assert!(footprint(&TyreData::default(), 0.45, 0.577, 2.2e5, &[0.0, 1.0e5]).is_err());
}

/// With tyre data the model uses the derived footprint; the paper's truck on six 0.3 m tyres at
/// 280 kPa gets about 5 cm (the paper prints 16 cm from unstated tyre data).
#[test]
fn model_uses_the_derived_footprint() {
    let mut s = Scenario::default();
    s.contact.tyre = Some(TyreData::default());
    let model = Model::new(&s).unwrap();
    let f = structure_footprint(&model.structure, &s.contact, &TyreData::default()).unwrap();
    assert!(close(model.contact_length(), f.lengths[0], 1e-12));
    assert!(
        model.contact_length() > 0.04 && model.contact_length() < 0.07,
        "{}",
        model.contact_length()
    );
    // Point contact ignores the tyre data.
    s.contact.model = ContactModel::Point;
    assert_eq!(Model::new(&s).unwrap().contact_length(), 0.0);
}
