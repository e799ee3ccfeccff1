//! The paper's studies as physics: what each sweep must show whatever the printed numbers.
#![allow(clippy::unwrap_used)]

use std::f64::consts::PI;

use beamride::physics::Model;
use beamride::physics::contact::footprint_filter;
use beamride::physics::integrator::Simulation;
use beamride::physics::modal::undamped_modes;
use beamride::physics::rayleigh::Rayleigh;
use beamride::physics::report::{Method, Report};
use beamride::physics::road::{REFERENCE_FREQUENCY, RoadClass, RoadProfile};
use beamride::physics::scenario::{Obstacle, Scenario};
use beamride::physics::statics::Statics;
use beamride::physics::studies::{Study, Sweep, run_study, study_row};
use nalgebra::DMatrix;
use num_complex::Complex64;

/// Every RMS a report carries, in a fixed order, except the bending moment at the beam's free
/// ends, which is exactly 0 whatever the input (checked here).
fn all_rms(r: &Report) -> Vec<f64> {
    let length = Scenario::default().beam.length;
    let mut v = Vec::new();
    for p in &r.points {
        v.extend([p.disp, p.vel, p.acc]);
        if p.x == 0.0 || p.x == length {
            assert_eq!(p.moment, 0.0, "moment at the free end {}", p.name);
        } else {
            v.push(p.moment);
        }
    }
    v.extend(r.braces.iter().chain(&r.tyres).map(|f| f.rms));
    v
}

fn short_run() -> Scenario {
    let mut s = Scenario::default();
    s.run.duration = 20.0;
    s.run.warm_up = 5.0;
    s
}

/// RMS ∝ √Gd(n0) in a linear model, and the classes step Gd(n0) by 4: every RMS doubles from
/// one grade to the next, by either method (the time runs use the same road realisation).
#[test]
fn grade_study_doubles_every_rms_per_grade() {
    let sweep = Study::Grade.sweep(0.0, 3.0, 4).unwrap();
    for (method, base) in [
        (Method::Spectral, Scenario::default()),
        (Method::Newmark, short_run()),
    ] {
        let rows = run_study(Study::Grade, &base, &sweep, method).unwrap();
        assert_eq!(rows.len(), 4);
        for pair in rows.windows(2) {
            let (a, b) = (all_rms(&pair[0].report), all_rms(&pair[1].report));
            for (x, y) in a.iter().zip(&b) {
                assert!(*x > 0.0);
                assert!((y / x - 2.0).abs() < 1e-9, "{method:?}: {y} / {x} ≠ 2");
            }
            // Peaks of a time run scale the same way.
            for (p, q) in pair[0].report.points.iter().zip(&pair[1].report.points) {
                if let (Some(a), Some(b)) = (p.max_disp, q.max_disp) {
                    assert!((b / a - 2.0).abs() < 1e-9);
                }
            }
            // The margins shrink: contact loss grows more likely on a rougher road.
            for (f, g) in pair[0].report.tyres.iter().zip(&pair[1].report.tyres) {
                assert!(g.separation_probability >= f.separation_probability);
            }
        }
    }
}

/// Both tyres share the footprint, so the footprint filter `sinc(π·n·lc)` multiplies the whole
/// transfer function: every variance is `∫ |H0|²·sinc²(π·n·lc)·Sr df`. On `n·lc ≤ 1` every
/// `sinc²` falls as `lc` grows, so for `lc ≤ 1/nmax` every RMS must fall strictly.
#[test]
fn contact_length_study_falls_where_the_filter_falls() {
    let base = Scenario::default();
    let lc_max = 1.0 / base.road.band_max;
    let sweep = Study::ContactLength.sweep(0.0, lc_max, 12).unwrap();
    let rows = run_study(Study::ContactLength, &base, &sweep, Method::Spectral).unwrap();
    for pair in rows.windows(2) {
        let (a, b) = (all_rms(&pair[0].report), all_rms(&pair[1].report));
        for (k, (x, y)) in a.iter().zip(&b).enumerate() {
            assert!(
                y < x,
                "component {k} rose from lc = {} to {}: {x} → {y}",
                pair[0].value,
                pair[1].value
            );
        }
    }
    // The filter itself: monotone on [0, 1], and the same at lc and on a pure harmonic.
    let mut last = f64::INFINITY;
    for i in 0..=50 {
        let f = footprint_filter(2.83, lc_max * i as f64 / 50.0).powi(2);
        assert!(f < last);
        last = f;
    }
    // lc = 0 is point contact.
    let mut point = base.clone();
    point.contact.model = beamride::physics::ContactModel::Point;
    let p = study_row(Study::Speed, &point, 10.0, Method::Spectral, None).unwrap();
    for (x, y) in all_rms(&p.report).iter().zip(all_rms(&rows[0].report)) {
        assert!((x / y - 1.0).abs() < 1e-6);
    }
}

/// A null-space basis of the rows of `a`, as orthonormal columns.
fn null_space(a: &DMatrix<f64>) -> DMatrix<f64> {
    let ata = a.transpose() * a;
    let eig = ata.clone().symmetric_eigen();
    let scale = eig.eigenvalues.amax();
    let cols: Vec<_> = (0..ata.nrows())
        .filter(|&i| eig.eigenvalues[i].abs() < 1e-10 * scale)
        .map(|i| eig.eigenvectors.column(i).into_owned())
        .collect();
    assert_eq!(cols.len(), a.ncols() - a.nrows());
    DMatrix::from_columns(&cols)
}

/// Stationary variances of displacement and acceleration at `points` for the system
/// `(M, C, K)` in the coordinates `q`, `Z = T·q`, by direct complex solves on a fine grid in
/// `ln f` (Simpson) — independent of the modal spectral solver.
fn direct_variances(
    model: &Model,
    t: &DMatrix<f64>,
    damping: &DMatrix<f64>,
    points: &[f64],
) -> Vec<[f64; 2]> {
    let s = &model.scenario;
    let (m, c, k) = (
        t.transpose() * &model.mass * t,
        t.transpose() * damping * t,
        t.transpose() * &model.stiffness * t,
    );
    let v = s.run.speed;
    let (f0, f1) = (v * s.road.band_min, v * s.road.band_max);
    let steps = 6000;
    let h = (f1.ln() - f0.ln()) / steps as f64;
    let axles = model.vehicle.axle_dofs();
    let tyres = model.vehicle.tyres();
    let shapes: Vec<_> = points
        .iter()
        .map(|&x| model.beam.shape_functions(x))
        .collect();
    let mut out = vec![[0.0; 2]; points.len()];
    let c64 = |x: f64| Complex64::new(x, 0.0);
    for i in 0..=steps {
        let f = (f0.ln() + h * i as f64).exp();
        let w = 2.0 * PI * f;
        let filter = footprint_filter(f / v, model.contact_length);
        let u = [
            Complex64::from_polar(filter, w * s.vehicle.wheelbase / v),
            c64(filter),
        ];
        let mut p = nalgebra::DVector::<Complex64>::zeros(model.dofs.total);
        for wheel in 0..2 {
            p[axles[wheel]] =
                (c64(tyres[wheel].0) + Complex64::new(0.0, w * tyres[wheel].1)) * u[wheel];
        }
        let dynamic =
            k.map(c64) - m.map(|x| c64(w * w * x)) + c.map(|x| Complex64::new(0.0, w * x));
        let rhs = t.map(c64).transpose() * p;
        let q = dynamic.lu().solve(&rhs).unwrap();
        let z = t.map(c64) * q;
        let weight = s.road.grade.roughness() * (f / v / REFERENCE_FREQUENCY).powi(-2) / v * f;
        let simpson = if i == 0 || i == steps {
            1.0
        } else if i % 2 == 1 {
            4.0
        } else {
            2.0
        } * h
            / 3.0;
        for (j, sh) in shapes.iter().enumerate() {
            let y: Complex64 = (0..4).map(|a| z[sh.first_dof + a] * sh.value[a]).sum();
            let d2 = y.norm_sqr() * weight * simpson;
            out[j][0] += d2;
            out[j][1] += d2 * w.powi(4);
        }
    }
    out
}

/// As the braces stiffen, the response tends to that of a separate rigid-brace model: the
/// brace elongations constrained to zero (`Z = T·q` with `T` spanning their null space, so no
/// brace spring enters), and the beam's Rayleigh damping fitted, as the model's rule says, to
/// the first two modes of the beam on its braces fixed to the ground — here rigid supports.
/// The direct solver is first checked against the spectral solver on the spring model.
#[test]
fn brace_stiffness_study_tends_to_the_rigid_brace_limit() {
    let base = Scenario::default();
    let model = Model::new(&base).unwrap();
    let l = base.beam.length;
    let points = [l, l / 4.0, l / 2.0];
    let n = model.dofs.total;
    let nb = model.dofs.beam;

    // The direct solver reproduces the spectral solver on the spring model (k = 1e8).
    let identity = DMatrix::<f64>::identity(n, n);
    let direct = direct_variances(&model, &identity, &model.damping, &points);
    let spectral = study_row(Study::BraceStiffness, &base, 1e8, Method::Spectral, None).unwrap();
    for (d, p) in direct.iter().zip(&spectral.report.points) {
        assert!(
            (d[0].sqrt() / p.disp - 1.0).abs() < 2e-3,
            "{} vs {}",
            d[0].sqrt(),
            p.disp
        );
        assert!(
            (d[1].sqrt() / p.acc - 1.0).abs() < 2e-3,
            "{} vs {}",
            d[1].sqrt(),
            p.acc
        );
    }

    // The rigid-brace model.
    let mut constraint = DMatrix::zeros(2, n);
    for (row, b) in model.braces.iter().enumerate() {
        for &(j, a) in &b.elongation {
            constraint[(row, j)] += a;
        }
    }
    let t = null_space(&constraint);
    // Rayleigh damping of the beam on rigid supports at l1, l2.
    let (mb, kb) = (model.beam.mass_matrix(), model.beam.stiffness());
    let tb = null_space(&constraint.view((0, 0), (2, nb)).into_owned());
    let pinned =
        undamped_modes(&(tb.transpose() * &mb * &tb), &(tb.transpose() * &kb * &tb)).unwrap();
    let w = &pinned.angular_frequencies;
    let rigid = Rayleigh::fit(w[0], w[1], base.beam.damping_ratio);
    let mut damping = model.damping.clone();
    let old = &model.rayleigh;
    let beam_damping = |r: &Rayleigh| &mb * r.alpha + &kb * r.beta;
    let change = beam_damping(&rigid) - beam_damping(old);
    let mut block = damping.view_mut((0, 0), (nb, nb));
    block += change;
    let limit = direct_variances(&model, &t, &damping, &points);

    let mut last_error = f64::INFINITY;
    for k in [1e8, 1e9, 1e10, 1e11] {
        let row = study_row(Study::BraceStiffness, &base, k, Method::Spectral, None).unwrap();
        let error = row
            .report
            .points
            .iter()
            .zip(&limit)
            .map(|(p, r)| {
                (p.disp / r[0].sqrt() - 1.0)
                    .abs()
                    .max((p.acc / r[1].sqrt() - 1.0).abs())
            })
            .fold(0.0, f64::max);
        assert!(error < last_error, "k = {k:e}: error {error} did not fall");
        last_error = error;
    }
    assert!(
        last_error < 5e-3,
        "at 1e11 N/m still {last_error} from the rigid limit"
    );
    // Soft braces are far from it (the sweep is not trivially flat).
    let soft = study_row(Study::BraceStiffness, &base, 1e5, Method::Spectral, None).unwrap();
    assert!((soft.report.points[0].acc / limit[0][1].sqrt() - 1.0).abs() > 0.1);
}

/// The braces carry the beam's weight and the tyres the whole weight; the margins are the
/// Gaussian tail of the stationary RMS.
#[test]
fn static_loads_and_margins_are_consistent() {
    let s = Scenario::default();
    let model = Model::new(&s).unwrap();
    let st = Statics::solve(&model).unwrap();
    let g = beamride::physics::scenario::GRAVITY;
    let beam_weight = model.beam.mass() * g;
    assert!(((st.brace_loads[0] + st.brace_loads[1]) / beam_weight - 1.0).abs() < 1e-9);
    assert!(((st.tyre_loads[0] + st.tyre_loads[1]) / model.total_weight(g) - 1.0).abs() < 1e-9);
    let r = study_row(Study::Grade, &s, 7.0, Method::Spectral, None).unwrap();
    for f in r.report.braces.iter().chain(&r.report.tyres) {
        let expected = 0.5 * libm::erfc(f.static_load / (f.rms * std::f64::consts::SQRT_2));
        assert!((f.separation_probability - expected).abs() <= 1e-12 + 1e-9 * expected);
        assert!(f.separation_probability > 0.0 && f.separation_probability < 0.5);
    }
}

/// Histories of the beam's displacement and acceleration at #1 and the front tyre force over
/// `road`.
fn history(model: &Model, road: &RoadProfile, steps: usize, dt: f64) -> Vec<[f64; 3]> {
    let mut sim = Simulation::new(model, dt, road, -20.0).unwrap();
    let sh = model.beam.shape_functions(model.beam.length);
    (0..steps)
        .map(|_| {
            sim.step(road);
            let [d, _, a] = sim.beam_point(&sh);
            [d, a, sim.tyre_forces()[0]]
        })
        .collect()
}

/// The model is linear in the road: the response to a road with a bump is the response to the
/// road without it plus the response to the bump alone. The bump alone is obtained as the
/// difference of two runs on grade-A roads (with and without it) and must equal the difference
/// on grade-D roads (the same realisation, eight times rougher), and it must be the bump's own
/// signature: nothing before the front wheel reaches it.
#[test]
fn obstacle_response_is_the_linear_superposition() {
    let mut s = Scenario::default();
    s.run.speed = 15.0;
    let model = Model::new(&s).unwrap();
    let bump = Obstacle {
        height: -0.04,
        length: 0.6,
        position: 30.0,
    };
    let dt = s.time_step();
    let steps = (8.0 / dt) as usize;
    let run = |grade: RoadClass, obstacle: Option<Obstacle>| {
        let mut p = s.road.clone();
        p.grade = grade;
        p.obstacle = obstacle;
        history(&model, &RoadProfile::generate(&p, 500.0), steps, dt)
    };
    let (a_with, a_without) = (
        run(RoadClass::A, Some(bump.clone())),
        run(RoadClass::A, None),
    );
    let (d_with, d_without) = (
        run(RoadClass::D, Some(bump.clone())),
        run(RoadClass::D, None),
    );
    let alone_a: Vec<[f64; 3]> = a_with
        .iter()
        .zip(&a_without)
        .map(|(x, y)| [x[0] - y[0], x[1] - y[1], x[2] - y[2]])
        .collect();
    for c in 0..3 {
        let peak = alone_a.iter().map(|x| x[c].abs()).fold(0.0, f64::max);
        let rough = d_without.iter().map(|x| x[c].abs()).fold(0.0, f64::max);
        assert!(peak > 0.0);
        for (i, ((x, y), z)) in d_with.iter().zip(&d_without).zip(&alone_a).enumerate() {
            let alone_d = x[c] - y[c];
            assert!(
                (alone_d - z[c]).abs() <= 1e-9 * (peak + rough),
                "component {c}, step {i}: {alone_d} vs {}",
                z[c]
            );
        }
        // Quiet until the front wheel's footprint reaches the bump (rear wheel starts at −20 m).
        let t_front =
            (bump.position + 20.0 - s.vehicle.wheelbase - 0.5 * model.contact_length) / s.run.speed;
        let before = (t_front / dt) as usize - 1;
        assert!(alone_a[..before].iter().all(|x| x[c] == 0.0));
    }
    // A 4 cm pothole at 15 m/s shakes the beam more than the whole grade-A road does.
    let peak_acc = alone_a.iter().map(|x| x[1].abs()).fold(0.0, f64::max);
    let road_acc = a_without.iter().map(|x| x[1].abs()).fold(0.0, f64::max);
    assert!(peak_acc > 1.5 * road_acc, "{peak_acc} vs {road_acc}");
}

/// Newmark rows carry the peaks; the sweep helpers keep the order of the values.
#[test]
fn time_run_rows_carry_peaks_in_order() {
    let mut base = short_run();
    base.road.obstacle = Some(Obstacle::default());
    let sweep = Sweep {
        from: 1e7,
        to: 1e9,
        steps: 3,
        spacing: beamride::physics::studies::Spacing::Geometric,
    };
    let rows = run_study(Study::BraceStiffness, &base, &sweep, Method::Newmark).unwrap();
    assert_eq!(rows.len(), 3);
    assert!((rows[1].value / 1e8 - 1.0).abs() < 1e-12);
    for r in &rows {
        for p in &r.report.points {
            let m = p.max_disp.unwrap();
            assert!(m >= p.disp, "a peak below the RMS");
        }
        assert!(r.report.tyres.iter().all(|f| f.peak.unwrap() > f.rms));
    }
}
