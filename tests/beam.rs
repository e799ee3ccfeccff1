//! The beam alone: element matrices and free-free frequencies against closed forms.
#![allow(clippy::unwrap_used, clippy::needless_range_loop)]

use beamride::physics::{Beam, BeamParams, undamped_modes};
use nalgebra::DVector;

fn beam(elements: usize) -> Beam {
    Beam::new(&BeamParams {
        elements,
        ..BeamParams::default()
    })
}

/// Free-free Euler-Bernoulli frequencies `(βnL)²·√(EI/ρA)/(2πL²)`.
fn exact_free_free(n: usize) -> f64 {
    let beta_l = [4.730_040_745, 7.853_204_624, 10.995_607_838][n];
    let p = BeamParams::default();
    beta_l * beta_l * (p.flexural_rigidity / p.mass_per_length).sqrt()
        / (2.0 * std::f64::consts::PI * p.length * p.length)
}

#[test]
fn free_free_frequencies_converge_to_the_closed_form() {
    let mut previous_error = f64::INFINITY;
    for elements in [4, 8, 16, 32] {
        let b = beam(elements);
        let modes = undamped_modes(&b.mass_matrix(), &b.stiffness()).unwrap();
        let f = modes.frequencies_hz();
        // Two rigid-body modes (bounce and pitch) at zero frequency.
        assert!(
            f[0].abs() < 1e-3 && f[1].abs() < 1e-3,
            "rigid modes: {:?}",
            &f[..2]
        );
        let error: f64 = (0..3)
            .map(|n| (f[n + 2] - exact_free_free(n)).abs() / exact_free_free(n))
            .fold(0.0, f64::max);
        // Consistent-mass Hermite elements converge from above, at a rate h⁴.
        for n in 0..3 {
            assert!(f[n + 2] >= exact_free_free(n) * (1.0 - 1e-9));
        }
        // Pre-asymptotic from 4 to 8 elements (the third mode has barely 1.5 elements per
        // half-wave at 4), then the h⁴ rate: 16× per halving.
        let rate = if elements == 8 { 3.0 } else { 12.0 };
        assert!(
            error < previous_error / rate,
            "{elements}: {error} vs {previous_error}"
        );
        previous_error = error;
    }
    assert!(previous_error < 1e-5, "32 elements: {previous_error}");
}

#[test]
fn mass_matrix_carries_the_beam_mass_and_stiffness_has_rigid_body_null_space() {
    let b = beam(5);
    let m = b.mass_matrix();
    let k = b.stiffness();
    let n = b.dofs();
    // Rigid translation: w = 1, φ = 0. Rigid rotation about x = 0: w = x, φ = 1.
    let translation = DVector::from_fn(n, |i, _| if i % 2 == 0 { 1.0 } else { 0.0 });
    let l = b.element_length();
    let rotation = DVector::from_fn(n, |i, _| if i % 2 == 0 { (i / 2) as f64 * l } else { 1.0 });
    let mass = (translation.transpose() * &m * &translation)[(0, 0)];
    assert!((mass - b.mass()).abs() < 1e-9 * b.mass());
    // Second moment of mass about x = 0: ρA·L³/3.
    let inertia = (rotation.transpose() * &m * &rotation)[(0, 0)];
    let exact = b.mass_per_length * b.length.powi(3) / 3.0;
    assert!((inertia - exact).abs() < 1e-9 * exact);
    assert!((&k * &translation).norm() < 1e-6);
    assert!((&k * &rotation).norm() < 1e-6);
    assert!((&m - m.transpose()).norm() < 1e-12 * m.norm());
    assert!((&k - k.transpose()).norm() < 1e-12 * k.norm());
}

#[test]
fn interpolation_reproduces_a_cubic_and_its_derivatives() {
    // Hermite cubics are exact for a cubic deflection: w = x³ − 2x² + 0.5x.
    let b = beam(3);
    let w = |x: f64| x.powi(3) - 2.0 * x * x + 0.5 * x;
    let dw = |x: f64| 3.0 * x * x - 4.0 * x + 0.5;
    let ddw = |x: f64| 6.0 * x - 4.0;
    let l = b.element_length();
    let z: Vec<f64> = (0..=3)
        .flat_map(|node| {
            let x = node as f64 * l;
            [w(x), dw(x)]
        })
        .collect();
    for i in 0..=40 {
        let x = b.length * i as f64 / 40.0;
        assert!((b.deflection(&z, x) - w(x)).abs() < 1e-10);
        let moment = b.bending_moment(&z, x) / b.flexural_rigidity;
        assert!((moment - ddw(x)).abs() < 1e-8, "x = {x}");
    }
}

#[test]
fn weight_load_sums_to_the_beam_weight() {
    let b = beam(4);
    let f = b.weight_load(9.81);
    let total: f64 = f.iter().step_by(2).sum();
    assert!((total + b.mass() * 9.81).abs() < 1e-9 * b.mass());
}
