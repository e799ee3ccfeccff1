//! Rayleigh damping: ζ = 0.02 at the two modes it is fitted to.
#![allow(clippy::unwrap_used, clippy::needless_range_loop)]

use beamride::physics::{
    ComplexModes, Model, Rayleigh, Scenario, beam_on_fixed_braces, undamped_modes,
};

#[test]
fn fitted_modes_get_exactly_the_target_damping_ratio() {
    for k in [1e5, 1e7, 1e8, 1e10] {
        let mut s = Scenario::default();
        s.set_brace_stiffness(k);
        let model = Model::new(&s).unwrap();
        let structure = &model.structure;
        let r = structure.rayleigh;
        let zeta = s.beam.damping_ratio;
        assert!((r.damping_ratio(r.omega1) - zeta).abs() < 1e-12);
        assert!((r.damping_ratio(r.omega2) - zeta).abs() < 1e-12);
        // Between the two modes the Rayleigh curve dips below ζ, outside it rises above.
        let mid = (r.omega1 * r.omega2).sqrt();
        assert!(r.damping_ratio(mid) < zeta);
        assert!(r.damping_ratio(3.0 * r.omega2) > zeta);

        // The damped modes of the beam on fixed braces with C = αM + βK have, mode by mode,
        // the ratio ζ(ω) of the Rayleigh curve: checks the fit, the modal analysis and the
        // complex eigen-solver together.
        let mb = structure.beam.mass_matrix();
        let ksub = beam_on_fixed_braces(&structure.beam, &structure.braces);
        let c = &mb * r.alpha + &ksub * r.beta;
        let undamped = undamped_modes(&mb, &ksub).unwrap();
        assert!((undamped.angular_frequencies[0] - r.omega1).abs() < 1e-9 * r.omega1);
        assert!((undamped.angular_frequencies[1] - r.omega2).abs() < 1e-9 * r.omega2);
        let damped = ComplexModes::new(&mb, &c, &ksub).unwrap();
        let mut by_natural: Vec<(f64, f64)> = damped
            .eigenvalues
            .iter()
            .filter(|l| l.im > 0.0)
            .map(|l| (l.norm(), -l.re / l.norm()))
            .collect();
        by_natural.sort_by(|a, b| a.0.total_cmp(&b.0));
        for (i, (omega, z)) in by_natural.iter().take(2).enumerate() {
            let w = [r.omega1, r.omega2][i];
            assert!((omega - w).abs() < 1e-7 * w, "mode {i}: {omega} vs {w}");
            assert!((z - zeta).abs() < 1e-7, "k = {k:e}, mode {i}: ζ = {z}");
        }
        for (omega, z) in &by_natural {
            assert!(
                (z - r.damping_ratio(*omega)).abs() < 1e-6,
                "ζ({omega}) = {z}"
            );
        }
    }
}

#[test]
fn fit_formula_matches_the_closed_form() {
    let r = Rayleigh::fit(10.0, 30.0, 0.05);
    assert!((r.alpha - 2.0 * 0.05 * 300.0 / 40.0).abs() < 1e-15);
    assert!((r.beta - 0.1 / 40.0).abs() < 1e-15);
}
