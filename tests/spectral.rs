//! The spectral (stationary) RMS against an independent dense frequency-response integral, and
//! its scaling laws.
#![allow(clippy::unwrap_used, clippy::needless_range_loop)]

use std::f64::consts::PI;

use beamride::physics::contact::footprint_filter;
use beamride::physics::observables::{Observable, paper_points};
use beamride::physics::road::RoadClass;
use beamride::physics::spectral::{DEFAULT_TOLERANCE, RoadInput, SpectralSolver};
use beamride::physics::{ContactModel, Model, Scenario};
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

/// `∫ g(Z(ω), ω)·Sr(f) df` over the band, with `Z` from solving `(K − ω²M + iωC)·Z = F` densely
/// at each of many log-spaced frequencies, integrated by the trapezoid rule in `ln f`.
fn dense_integral<const K: usize>(
    model: &Model,
    points: usize,
    g: impl Fn(&DVector<Complex64>, f64) -> [f64; K],
) -> [f64; K] {
    let input = RoadInput::of(model);
    let (f_lo, f_hi) = input.frequency_band();
    let n = model.dofs.total;
    let tyres = model.vehicle.tyres();
    let axles = model.vehicle.axle_dofs();
    let wheelbase = model.vehicle.params.wheelbase;
    let to_c = |m: &DMatrix<f64>| m.map(|v| Complex64::new(v, 0.0));
    let (m, c, k) = (
        to_c(&model.mass),
        to_c(&model.damping),
        to_c(&model.stiffness),
    );
    let density = |f: f64| -> [f64; K] {
        let w = 2.0 * PI * f;
        let iw = Complex64::new(0.0, w);
        let a = &k - &m * Complex64::new(w * w, 0.0) + &c * iw;
        let filter = footprint_filter(f / input.speed, input.contact_length);
        let u = [
            Complex64::from_polar(filter, w * wheelbase / input.speed),
            Complex64::new(filter, 0.0),
        ];
        let mut rhs = DVector::from_element(n, Complex64::new(0.0, 0.0));
        for i in 0..2 {
            rhs[axles[i]] = (tyres[i].0 + iw * tyres[i].1) * u[i];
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
    let shape = model.beam.shape_functions(x);
    dense_integral(model, points, |z, w| {
        let y: Complex64 = (0..4)
            .map(|i| z[shape.first_dof + i] * shape.value[i])
            .sum();
        let base = y.norm_sqr();
        [base, base * w * w, base * w.powi(4)]
    })
}

/// σ² of an observable without road terms, `cᵀZ + iω·dᵀZ − ω²·eᵀZ`, densely.
fn dense_observable(model: &Model, o: &Observable, points: usize) -> f64 {
    assert_eq!(o.road, [(0.0, 0.0); 2]);
    let form = |f: &[(usize, f64)], z: &DVector<Complex64>| -> Complex64 {
        f.iter().map(|&(j, c)| z[j] * c).sum()
    };
    dense_integral(model, points, |z, w| {
        let y = form(&o.displacement, z) + Complex64::new(0.0, w) * form(&o.velocity, z)
            - w * w * form(&o.acceleration, z);
        [y.norm_sqr()]
    })[0]
}

#[test]
fn the_bending_moment_matches_a_dense_solve() {
    // The moment is taken from equilibrium, with coefficients on Z, Ż and Z̈: this checks the
    // modal solver's acceleration path against the dense solve.
    let model = Model::new(&Scenario::default()).unwrap();
    let solver = SpectralSolver::new(&model).unwrap();
    let l = model.beam.length;
    let observables: Vec<_> = [l / 4.0, l / 2.0, 0.7 * l]
        .iter()
        .map(|&x| model.bending_moment_at("", x))
        .collect();
    let result = solver.variances(&RoadInput::of(&model), &observables, DEFAULT_TOLERANCE);
    for (o, v) in observables.iter().zip(&result.variances) {
        let reference = dense_observable(&model, o, 60_000);
        let rel = (v.value[0] - reference).abs() / reference;
        assert!(
            rel < 2e-4,
            "{:?}: {} vs {reference}: {rel:e}",
            o.quantity,
            v.value[0]
        );
    }
}

fn check_against_dense(s: &Scenario) {
    let model = Model::new(s).unwrap();
    let solver = SpectralSolver::new(&model).unwrap();
    let points = paper_points(s.beam.length);
    let observables: Vec<_> = points
        .iter()
        .map(|(n, x)| model.beam_deflection(n, *x))
        .collect();
    let result = solver.variances(&RoadInput::of(&model), &observables, DEFAULT_TOLERANCE);
    assert!(result.relative_error <= DEFAULT_TOLERANCE);
    for (i, (_, x)) in points.iter().enumerate() {
        let reference = dense_reference(&model, *x, 60_000);
        for q in 0..3 {
            let ours = result.variances[i].value[q];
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
    let solver = SpectralSolver::new(&model).unwrap();
    let obs = model.standard_observables(&paper_points(model.beam.length));
    let base = RoadInput::of(&model);
    let rms = |g: RoadClass| -> Vec<[f64; 3]> {
        solver
            .variances(&base.with_grade(g), &obs, DEFAULT_TOLERANCE)
            .variances
            .iter()
            .map(|v| v.rms())
            .collect()
    };
    let reference = rms(RoadClass::A);
    for (k, g) in RoadClass::ALL.iter().enumerate().skip(1) {
        let r = rms(*g);
        for (a, b) in reference.iter().zip(&r) {
            for q in 0..3 {
                if a[q] > 0.0 {
                    let ratio = b[q] / a[q];
                    assert!(
                        (ratio - 2f64.powi(k as i32)).abs() < 1e-9 * ratio,
                        "{g}: {ratio}"
                    );
                }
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
        let solver = SpectralSolver::new(&model).unwrap();
        let obs = [model.beam_deflection("#2", s.beam.length / 4.0)];
        let acc = solver
            .variances(&RoadInput::of(&model), &obs, DEFAULT_TOLERANCE)
            .variances[0]
            .rms()[2];
        assert!(acc < previous, "lc {lc}: {acc} !< {previous}");
        previous = acc;
    }
}

#[test]
fn the_discrete_sum_on_a_long_road_tends_to_the_integral() {
    use beamride::physics::road::RoadProfile;
    let s = Scenario::default();
    let model = Model::new(&s).unwrap();
    let solver = SpectralSolver::new(&model).unwrap();
    let obs = model.standard_observables(&paper_points(s.beam.length));
    let input = RoadInput::of(&model);
    let exact = solver.variances(&input, &obs, 1e-6).variances;
    let road = RoadProfile::generate(&s.road, 20_000.0);
    let discrete = solver.discrete_variances(&input, &obs, road.harmonics());
    for (e, d) in exact.iter().zip(&discrete) {
        for q in 0..3 {
            if e.value[q] > 0.0 {
                let rel = (d.value[q] - e.value[q]).abs() / e.value[q];
                assert!(rel < 5e-3, "{rel:e}");
            }
        }
    }
}
