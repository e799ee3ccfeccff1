//! The beam's three damping models (`docs/model.md` §20): each damps the modes it names at the
//! intended ratio (the complex eigenvalues of the system it is defined on), and the two that have
//! no damper to the ground apply no force when the beam and the truck move together.
#![allow(clippy::unwrap_used)]

use beamride::physics::{
    BodyId, ComplexModes, DampingModel, Scenario, Structure, beam_on_fixed_braces, undamped_modes,
};
use nalgebra::{DMatrix, DVector};

fn structure(model: DampingModel, ratios: &[f64]) -> Structure {
    let mut s = Scenario::default();
    s.beam.damping_model = model;
    s.beam.modal_damping_ratios = ratios.to_vec();
    Structure::new(&s).unwrap()
}

/// The beam's block of a system matrix.
fn beam_block(m: &DMatrix<f64>, nb: usize) -> DMatrix<f64> {
    m.view((0, 0), (nb, nb)).into_owned()
}

/// Damping ratios of the oscillating modes, ascending in frequency, with their frequencies.
fn ratios(
    mass: &DMatrix<f64>,
    damping: &DMatrix<f64>,
    stiffness: &DMatrix<f64>,
) -> Vec<(f64, f64)> {
    ComplexModes::new(mass, damping, stiffness)
        .unwrap()
        .damped_frequencies()
}

#[test]
fn both_rayleigh_models_give_the_ratio_their_fit_makes_on_grounded_braces() {
    for model in [DampingModel::Rayleigh, DampingModel::RelativeRayleigh] {
        let st = structure(model, &[]);
        let nb = st.dofs.beam;
        // The body held still: the bed is the ground, and relative velocity is absolute.
        let k = beam_on_fixed_braces(&st.beam, &st.braces);
        let m = beam_block(&st.mass, nb);
        let c = beam_block(&st.beam_damping.matrix, nb);
        let damped = ratios(&m, &c, &k);
        // The fit's ζ(ω) = α/2ω + βω/2 is that of α·M + β·K; the model's β multiplies the
        // beam's own stiffness (a brace has its own damper), so a mode whose strain energy is
        // partly in the braces gets less: ζ = (α + β·φᵀKbφ)/2ω, φ mass-normalised.
        let undamped = undamped_modes(&m, &k).unwrap();
        let kb = st.beam.stiffness();
        let (alpha, beta) = (st.rayleigh.alpha, st.rayleigh.beta);
        for (i, &(f, zeta)) in damped.iter().enumerate().take(4) {
            let phi = undamped.shapes.column(i);
            let omega = undamped.angular_frequencies[i];
            let bending = (phi.transpose() * &kb * phi)[(0, 0)];
            let expected = (alpha + beta * bending) / (2.0 * omega);
            println!("{model}: mode {i} at {f:.3} Hz: ζ = {zeta:.5} (fit's formula {expected:.5})");
            assert!(
                (zeta / expected - 1.0).abs() < 5e-3,
                "{model}: mode {i}: {zeta} against {expected}"
            );
            if i < 2 {
                // The fitted modes: the damping ratio less the braces' share, never more.
                assert!(zeta <= 0.02, "{model}: mode {i}: {zeta}");
            }
        }
    }
}

#[test]
fn the_modal_model_damps_each_elastic_mode_at_its_ratio_and_the_rigid_ones_not_at_all() {
    let listed = [0.01, 0.03, 0.05];
    let st = structure(DampingModel::Modal, &listed);
    let nb = st.dofs.beam;
    let m = beam_block(&st.mass, nb);
    let k = st.beam.stiffness();
    let c = beam_block(&st.beam_damping.matrix, nb);
    // The free beam's undamped modes: two rigid-body modes (ω = 0), then the elastic ones. Its
    // state-space matrix is defective at the rigid modes, so the complex eigenvalues are taken
    // in the elastic modes' coordinates (mass-normalised: M = I there); a damping matrix that
    // coupled them or touched the rigid modes would show.
    let free = undamped_modes(&m, &k).unwrap();
    assert!(free.angular_frequencies[1] < 1e-6 * free.angular_frequencies[2]);
    let phi = free.shapes.columns(2, nb - 2).into_owned();
    let rigid = free.shapes.columns(0, 2).into_owned();
    assert!((&c * &rigid).norm() < 1e-9 * c.norm());
    let reduce = |a: &DMatrix<f64>| phi.transpose() * a * &phi;
    let elastic = ratios(&reduce(&m), &reduce(&c), &reduce(&k));
    assert_eq!(elastic.len(), nb - 2);
    for (i, &(f, zeta)) in elastic.iter().enumerate() {
        let expected = listed[i.min(listed.len() - 1)];
        assert!(
            (zeta - expected).abs() < 1e-9,
            "mode {i} at {f} Hz: ζ = {zeta}"
        );
    }
    // Empty list: the damping ratio for every mode.
    let st = structure(DampingModel::Modal, &[]);
    assert!(st.beam_damping.modal_ratios.iter().all(|&(_, z)| z == 0.02));
}

/// A rigid motion of the beam together with its body (bounce and pitch, braces unstretched) as
/// the velocity of every DOF: the beam's nodes on the bed line.
fn rigid_with_the_body(st: &Structure) -> DVector<f64> {
    let body = st.dofs.body(BodyId(0));
    let mut v = DVector::zeros(st.dofs.total);
    v[body.bounce] = 0.3;
    v[body.pitch] = 0.2;
    // The bed under x: the relative deflection of a beam at rest is minus the bed's motion.
    let zero = vec![0.0; st.dofs.total];
    let bed = |x: f64| {
        -st.relative_deflection(x)
            .evaluate(v.as_slice(), &zero, &zero, &[])
    };
    let h = st.beam.element_length();
    let nodes: Vec<f64> = (0..=st.beam.elements).map(|n| bed(n as f64 * h)).collect();
    let slope = (bed(st.beam.length) - bed(0.0)) / st.beam.length;
    for (node, w) in nodes.into_iter().enumerate() {
        v[2 * node] = w;
        v[2 * node + 1] = slope;
    }
    v
}

#[test]
fn no_damper_to_the_ground_means_no_force_when_beam_and_truck_move_together() {
    for (model, grounded) in [
        (DampingModel::Rayleigh, true),
        (DampingModel::RelativeRayleigh, false),
        (DampingModel::Modal, false),
    ] {
        let st = structure(model, &[]);
        let v = rigid_with_the_body(&st);
        // The braces do not stretch: the motion is rigid with the body.
        for (i, b) in st.braces.iter().enumerate() {
            let rate: f64 = b.elongation.iter().map(|&(j, a)| a * v[j]).sum();
            assert!(rate.abs() < 1e-12, "brace {i}: {rate}");
        }
        let force = &st.beam_damping.matrix * &v;
        let scale = st.beam_damping.matrix.norm() * v.norm();
        if grounded {
            // The paper's α·Mb damps the beam's bounce against the ground.
            assert!(force.norm() > 1e-3 * scale, "{model}: {}", force.norm());
        } else {
            assert!(force.norm() < 1e-12 * scale, "{model}: {}", force.norm());
        }
    }
}

#[test]
fn the_paper_model_is_the_default_and_each_model_is_named_in_a_bad_file() {
    assert_eq!(
        Scenario::default().beam.damping_model,
        DampingModel::Rayleigh
    );
    let bad = Scenario::from_toml("[beam]\ndamping_model = \"viscous\"\n").unwrap_err();
    let text = bad.to_string();
    assert!(
        text.contains("beam.damping_model") && text.contains("relative-rayleigh"),
        "{text}"
    );
    let mut s = Scenario::default();
    s.beam.damping_model = DampingModel::Modal;
    s.beam.modal_damping_ratios = vec![0.02, 1.5];
    let text = s.validate().unwrap_err().to_string();
    assert!(text.contains("beam.modal_damping_ratios.1"), "{text}");
}
