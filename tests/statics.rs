//! Static equilibrium under gravity.
#![allow(clippy::unwrap_used, clippy::needless_range_loop)]

use beamride::physics::{GRAVITY, Model, Scenario, Statics};

#[test]
fn tyre_loads_carry_the_total_weight_and_braces_the_moment_balance() {
    for k in [1e5, 1e7, 1e8, 1e10] {
        let mut s = Scenario::default();
        s.set_brace_stiffness(k);
        let model = Model::new(&s).unwrap();
        let structure = &model.structure;
        let st = Statics::solve(structure).unwrap();
        let total = structure.total_weight(GRAVITY);
        assert_eq!(st.tyre_loads.len(), 2);
        let tyres: f64 = st.tyre_loads.iter().sum();
        assert!((tyres - total).abs() < 1e-8 * total, "{tyres} vs {total}");
        // Two braces are a statically determinate support of the beam: Eq. 5 as corrected.
        let b = &s.beam;
        let w = b.mass_per_length * b.length * GRAVITY;
        let (l1, l2) = (s.braces.front.beam_position, s.braces.rear.beam_position);
        let fs1 = w * (b.length / 2.0 - l2) / (l1 - l2);
        let fs2 = w * (l1 - b.length / 2.0) / (l1 - l2);
        assert!(
            (st.brace_loads[0] - fs1).abs() < 1e-7 * w,
            "{} vs {fs1}",
            st.brace_loads[0]
        );
        assert!(
            (st.brace_loads[1] - fs2).abs() < 1e-7 * w,
            "{} vs {fs2}",
            st.brace_loads[1]
        );
        // The suspensions carry everything above the axles.
        let unsprung: f64 = s.vehicle.axles.iter().map(|a| a.mass).sum();
        let sprung = total - unsprung * GRAVITY;
        let susp: f64 = st.suspension_loads.iter().sum();
        assert!((susp - sprung).abs() < 1e-8 * total);
        // Moment balance of the sprung part about the body's centre of mass: the suspensions
        // push the body up at the axles (signed positions, ahead positive), the braces push it
        // down at their attachments.
        let moment: f64 = st
            .suspension_loads
            .iter()
            .zip(&s.vehicle.axles)
            .map(|(f, a)| f * a.position)
            .sum::<f64>()
            - st.brace_loads
                .iter()
                .zip(&structure.braces)
                .map(|(f, b)| f * b.body_offset)
                .sum::<f64>();
        assert!(moment.abs() < 1e-7 * total, "moment {moment}");
        // The front suspension is ahead of the centre of mass, the rear one behind, the braces
        // likewise: the balance is not trivially zero.
        let arm = s.vehicle.wheelbase();
        assert!(st.suspension_loads[0] * s.vehicle.axles[0].position > 0.1 * total * arm);
    }
}

#[test]
fn stiffer_braces_compress_less() {
    let sag = |k: f64| {
        let mut s = Scenario::default();
        s.set_brace_stiffness(k);
        let model = Model::new(&s).unwrap();
        let st = Statics::solve(&model.structure).unwrap();
        // Brace 2 elongation: static compression / k.
        st.brace_loads[1] / k
    };
    let soft = sag(1e6);
    let stiff = sag(1e8);
    let w = 230.95 * 8.66 * GRAVITY;
    assert!(soft > stiff && soft > 0.0);
    assert!((soft / stiff - 100.0).abs() < 1e-6 * 100.0 + 1e-9 * w);
}
