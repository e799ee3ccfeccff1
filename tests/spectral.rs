//! The spectral (stationary) RMS against an independent dense frequency-response integral, and
//! its scaling laws.
#![allow(clippy::unwrap_used, clippy::needless_range_loop)]

use std::f64::consts::PI;

use beamride::physics::{
    ContactModel, DEFAULT_TOLERANCE, Functional, Model, RoadClass, RoadProfile, Scenario,
    SpectralSolver, Weighting, footprint_filter,
};
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

/// `∫ g(Z(ω), ω)·Sr(f) df` over the band, with `Z` from solving `(K − ω²M + iωC)·Z = F` densely
/// at each of many log-spaced frequencies, integrated by the trapezoid rule in `ln f`. Each axle
/// meets the road its distance ahead of the last axle (from the scenario's axle positions) over
/// `v` earlier.
fn dense_integral<const K: usize>(
    model: &Model,
    points: usize,
    g: impl Fn(&DVector<Complex64>, f64) -> [f64; K],
) -> [f64; K] {
    let input = &model.input;
    let structure = &model.structure;
    let (f_lo, f_hi) = input.frequency_band();
    let n = structure.dofs.total;
    let axles = &model.scenario.vehicle.axles;
    let last = axles[axles.len() - 1].position;
    let to_c = |m: &DMatrix<f64>| m.map(|v| Complex64::new(v, 0.0));
    let (m, c, k) = (
        to_c(&structure.mass),
        to_c(&structure.damping),
        to_c(&structure.stiffness),
    );
    let density = |f: f64| -> [f64; K] {
        let w = 2.0 * PI * f;
        let iw = Complex64::new(0.0, w);
        let a = &k - &m * Complex64::new(w * w, 0.0) + &c * iw;
        let filter = footprint_filter(f / input.speed, input.contact_length);
        let mut rhs = DVector::from_element(n, Complex64::new(0.0, 0.0));
        for (i, axle) in axles.iter().enumerate() {
            let u = Complex64::from_polar(filter, w * (axle.position - last) / input.speed);
            rhs[structure.dofs.axle(i)] = (axle.tyre_stiffness + iw * axle.tyre_damping) * u;
        }
        let z = a.lu().solve(&rhs).unwrap();
        g(&z, w).map(|v| v * input.time_psd(f) * f)
    };
    let (a, b) = (f_lo.ln(), f_hi.ln());
    let h = (b - a) / (points - 1) as f64;
    let mut sum = [0.0; K];
    for i in 0..points {
        let weight = if i == 0 || i == points - 1 { 0.5 } else { 1.0 };
        let d = density((a + h * i as f64).exp());
        for q in 0..K {
            sum[q] += weight * h * d[q];
        }
    }
    sum
}

/// σ² of the deflection at `x` and of its two rates, densely.
fn dense_reference(model: &Model, x: f64, points: usize) -> [f64; 3] {
    let shape = model.structure.beam.shape_functions(x);
    dense_integral(model, points, |z, w| {
        let y: Complex64 = (0..4)
            .map(|i| z[shape.first_dof + i] * shape.value[i])
            .sum();
        let base = y.norm_sqr();
        [base, base * w * w, base * w.powi(4)]
    })
}

/// σ² of a functional without road terms or weighting, `cᵀZ + iω·dᵀZ − ω²·eᵀZ`, densely.
fn dense_functional(model: &Model, o: &Functional, points: usize) -> f64 {
    assert!(o.road.iter().all(|&(e, g)| e == 0.0 && g == 0.0));
    assert_eq!(o.weighting, Weighting::None);
    let form = |f: &[(usize, f64)], z: &DVector<Complex64>| -> Complex64 {
        f.iter().map(|&(j, c)| z[j] * c).sum()
    };
    dense_integral(model, points, |z, w| {
        let y = form(&o.displacement, z) + Complex64::new(0.0, w) * form(&o.velocity, z)
            - w * w * form(&o.acceleration, z);
        [y.norm_sqr()]
    })[0]
}

/// Deflection, velocity and acceleration at `x`: the deflection functional and its weightings.
fn motion_at(model: &Model, x: f64) -> [Functional; 3] {
    let w = model.structure.beam_deflection(x);
    [
        Weighting::None,
        Weighting::Derivative(1),
        Weighting::Derivative(2),
    ]
    .map(|k| w.clone().weighted(k))
}

/// Every channel's functional.
fn channel_functionals(model: &Model) -> Vec<Functional> {
    model.channels().into_iter().map(|c| c.functional).collect()
}

#[test]
fn the_bending_moment_matches_a_dense_solve() {
    // The moment is taken from equilibrium, with coefficients on Z, Ż and Z̈: this checks the
    // modal solver's acceleration path against the dense solve.
    let model = Model::new(&Scenario::default()).unwrap();
    let solver = SpectralSolver::new(&model.structure).unwrap();
    let l = model.structure.beam.length;
    let xs = [l / 4.0, l / 2.0, 0.7 * l];
    let functionals: Vec<_> = xs
        .iter()
        .map(|&x| model.structure.bending_moment(x))
        .collect();
    assert!(functionals.iter().all(|f| !f.acceleration.is_empty()));
    let result = solver.variances(&model.input, &functionals, DEFAULT_TOLERANCE);
    assert_eq!(result.variances.len(), functionals.len());
    for ((o, v), x) in functionals.iter().zip(&result.variances).zip(xs) {
        let reference = dense_functional(&model, o, 60_000);
        let rel = (v - reference).abs() / reference;
        assert!(rel < 2e-4, "moment at {x}: {v} vs {reference}: {rel:e}");
    }
}

fn check_against_dense(s: &Scenario) {
    let model = Model::new(s).unwrap();
    let solver = SpectralSolver::new(&model.structure).unwrap();
    assert_eq!(model.points.len(), 3);
    let functionals: Vec<_> = model
        .points
        .iter()
        .flat_map(|p| motion_at(&model, p.x))
        .collect();
    let result = solver.variances(&model.input, &functionals, DEFAULT_TOLERANCE);
    assert!(result.relative_error <= DEFAULT_TOLERANCE);
    for (i, p) in model.points.iter().enumerate() {
        let reference = dense_reference(&model, p.x, 60_000);
        for q in 0..3 {
            let ours = result.variances[3 * i + q];
            let rel = (ours - reference[q]).abs() / reference[q];
            // 0.1 % on the RMS is the bar; the variances agree far better.
            assert!(
                rel < 2e-4,
                "point {i} order {q}: {ours} vs {}: {rel:e}",
                reference[q]
            );
        }
    }
}

#[test]
fn modal_superposition_matches_a_dense_solve_on_the_paper_scenario() {
    check_against_dense(&Scenario::default());
}

#[test]
fn modal_superposition_matches_a_dense_solve_with_stiff_light_braces_and_point_contact() {
    let mut s = Scenario::default();
    s.set_brace_stiffness(1e10);
    s.contact.model = ContactModel::Point;
    s.run.speed = 25.0;
    s.braces.front.damping = 2e3;
    check_against_dense(&s);
    let mut s = Scenario::default();
    s.set_brace_stiffness(1e5);
    s.run.speed = 3.0;
    check_against_dense(&s);
}

#[test]
fn rms_scales_with_the_square_root_of_the_roughness() {
    let model = Model::new(&Scenario::default()).unwrap();
    let solver = SpectralSolver::new(&model.structure).unwrap();
    let functionals = channel_functionals(&model);
    let base = &model.input;
    let rms = |g: RoadClass| -> Vec<f64> {
        solver
            .variances(&base.with_grade(g), &functionals, DEFAULT_TOLERANCE)
            .rms()
    };
    let reference = rms(RoadClass::A);
    assert_eq!(reference.len(), functionals.len());
    assert!(reference.iter().filter(|a| **a > 0.0).count() > functionals.len() / 2);
    for (k, g) in RoadClass::ALL.iter().enumerate().skip(1) {
        let r = rms(*g);
        for (a, b) in reference.iter().zip(&r) {
            if *a > 0.0 {
                let ratio = b / a;
                assert!(
                    (ratio - 2f64.powi(k as i32)).abs() < 1e-9 * ratio,
                    "{g}: {ratio}"
                );
            } else {
                assert_eq!(*b, 0.0);
            }
        }
    }
}

#[test]
fn a_longer_footprint_filters_the_acceleration_more() {
    let mut previous = f64::INFINITY;
    for lc in [0.0, 0.05, 0.1, 0.16, 0.25] {
        let mut s = Scenario::default();
        s.contact.length = lc;
        let model = Model::new(&s).unwrap();
        let solver = SpectralSolver::new(&model.structure).unwrap();
        let [_, _, acceleration] = motion_at(&model, s.beam.length / 4.0);
        let acc = solver
            .variances(&model.input, &[acceleration], DEFAULT_TOLERANCE)
            .rms()[0];
        assert!(acc < previous, "lc {lc}: {acc} !< {previous}");
        previous = acc;
    }
}

#[test]
fn the_discrete_sum_on_a_long_road_tends_to_the_integral() {
    let s = Scenario::default();
    let model = Model::new(&s).unwrap();
    let solver = SpectralSolver::new(&model.structure).unwrap();
    let functionals = channel_functionals(&model);
    let exact = solver.variances(&model.input, &functionals, 1e-6).variances;
    let road = RoadProfile::generate(&s.road, 20_000.0);
    let discrete = solver.discrete_variances(&model.input, &functionals, road.harmonics());
    assert_eq!(discrete.len(), exact.len());
    for (e, d) in exact.iter().zip(&discrete) {
        if *e > 0.0 {
            let rel = (d - e).abs() / e;
            assert!(rel < 5e-3, "{rel:e}");
        }
    }
}
