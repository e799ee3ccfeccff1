//! The automatic motion exaggeration: how much the scene magnifies the rigid motion (the road,
//! the body and axles, the braces and the beam on them) so that the truck stays in frame and
//! upright-looking on any road.
//!
//! A fixed ×20 read well on grade B but drew the truck pitching 20–50° on grade D, the cab
//! under the road and the beam standing up like a pole. The factor now follows the scenario's
//! exact stationary RMS: the body's pitch is drawn with an RMS of at most [`PITCH_LIMIT`] (its
//! peaks, about three RMS, near 15°), and the largest vertical rigid motion (the road under the
//! tyres, the body over each axle, each axle, the beam at its braces) with an RMS of at most
//! [`VERTICAL_LIMIT`], rounded down to a 1-2-5 number within [`AUTO_RANGE`]. On the paper's
//! defaults (grade B, 10 m/s: pitch RMS 0.22°, largest vertical RMS 13 mm) that is ×20, the
//! fixed factor it replaces; on grade D at 20 m/s it is ×2. In a run whose contacts separate,
//! the largest gap seen since the last change is also drawn at most [`GAP_LIMIT`].

use super::bending::nice_at_most;
use crate::physics::{Functional, RoadInput, Scenario, SpectralSolver, Structure};

/// Largest RMS of the body's drawn pitch, rad (5°).
pub const PITCH_LIMIT: f64 = 5.0 * std::f64::consts::PI / 180.0;
/// Largest RMS of the drawn vertical rigid motion, m (the truck's body is drawn about 1.5 m
/// deep).
pub const VERTICAL_LIMIT: f64 = 0.3;
/// Largest drawn gap of a contact that has opened, m.
pub const GAP_LIMIT: f64 = 0.5;
/// The automatic factor's range, ×.
pub const AUTO_RANGE: (f64, f64) = (1.0, 50.0);
/// Relative accuracy of the RMS: they only scale the picture.
const RMS_TOLERANCE: f64 = 1e-2;

/// The exact RMS that set the automatic motion exaggeration, and the factor.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MotionScale {
    /// Largest RMS of the bodies' pitch, rad.
    pub pitch_rms: f64,
    /// Largest RMS of the vertical rigid motions, m.
    pub vertical_rms: f64,
    /// Largest gap seen since [`MotionScale::clear_peak`] in a run whose contacts separate, m.
    pub peak_gap: f64,
}

impl MotionScale {
    /// The scale of `structure` driven by `input` over the road of `scenario`.
    pub fn of(
        structure: &Structure,
        solver: &SpectralSolver,
        input: &RoadInput,
        scenario: &Scenario,
    ) -> Self {
        let dofs = &structure.dofs;
        let of = |form: Vec<(usize, f64)>| Functional::of_displacement(form);
        // Every body's pitch, then each axle's body point and the axle itself.
        let mut functionals: Vec<Functional> = dofs
            .body_ids()
            .map(|b| of(vec![(dofs.body(b).pitch, 1.0)]))
            .collect();
        let bodies = functionals.len();
        let vehicle = &structure.vehicle;
        for (i, axle) in vehicle.params.axles.iter().enumerate() {
            let body = vehicle.axle_body(i);
            functionals.push(of(vehicle.point(body, axle.position, 1.0).into()));
            functionals.push(of(vec![(dofs.axle(i), 1.0)]));
        }
        for b in &structure.braces {
            functionals.push(structure.beam_deflection(b.brace.beam_position));
        }
        let result = solver.variances(input, &functionals, RMS_TOLERANCE);
        let rms = |v: f64| {
            if v.is_finite() {
                v.max(0.0).sqrt()
            } else {
                0.0
            }
        };
        let pitch_rms = result.variances[..bodies]
            .iter()
            .copied()
            .map(rms)
            .fold(0.0, f64::max);
        let road = &scenario.road;
        let road_rms = rms(road.height_variance());
        let vertical_rms = result
            .variances
            .iter()
            .skip(bodies)
            .copied()
            .map(rms)
            .fold(road_rms, f64::max);
        Self {
            pitch_rms,
            vertical_rms,
            peak_gap: 0.0,
        }
    }

    /// The automatic motion exaggeration, ×: from the RMS, and no more than draws the largest
    /// gap seen at [`GAP_LIMIT`].
    pub fn auto(&self) -> f64 {
        let factor = auto_factor(self.pitch_rms, self.vertical_rms);
        if self.peak_gap > 0.0 {
            factor
                .min(nice_at_most(GAP_LIMIT / self.peak_gap))
                .max(AUTO_RANGE.0)
        } else {
            factor
        }
    }

    /// Takes a gap now into the largest seen, m.
    pub fn observe_gap(&mut self, gap: f64) {
        self.peak_gap = self.peak_gap.max(gap);
    }

    /// Forgets the largest gap seen (a change or a restart).
    pub fn clear_peak(&mut self) {
        self.peak_gap = 0.0;
    }
}

/// The largest 1-2-5 factor within [`AUTO_RANGE`] that draws the pitch's RMS within
/// [`PITCH_LIMIT`] and the vertical motion's within [`VERTICAL_LIMIT`].
pub fn auto_factor(pitch_rms: f64, vertical_rms: f64) -> f64 {
    let (lo, hi) = AUTO_RANGE;
    let limit = |allowed: f64, rms: f64| {
        if rms > 0.0 {
            allowed / rms
        } else {
            f64::INFINITY
        }
    };
    let most = limit(PITCH_LIMIT, pitch_rms).min(limit(VERTICAL_LIMIT, vertical_rms));
    if !most.is_finite() {
        return hi;
    }
    nice_at_most(most).clamp(lo, hi)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::{Model, RoadClass};

    fn scale(s: &Scenario) -> MotionScale {
        let Ok(model) = Model::new(s) else {
            panic!("the scenario builds");
        };
        let Ok(solver) = SpectralSolver::new(&model.structure) else {
            panic!("the solver builds");
        };
        MotionScale::of(&model.structure, &solver, &model.input, s)
    }

    /// The paper's defaults keep the ×20 they were drawn at; each rougher grade draws the
    /// truck no larger than the limits, so the factor falls, and within them it is the
    /// largest 1-2-5 number.
    #[test]
    fn the_factor_keeps_the_truck_upright_and_in_frame_on_every_grade() {
        let mut s = Scenario::default();
        assert_eq!(scale(&s).auto(), 20.0, "{:?}", scale(&s));
        s.run.speed = 20.0;
        s.road.grade = RoadClass::D;
        assert_eq!(scale(&s).auto(), 2.0, "{:?}", scale(&s));
        s = Scenario::default();
        let mut last = f64::INFINITY;
        for grade in [
            RoadClass::A,
            RoadClass::B,
            RoadClass::C,
            RoadClass::D,
            RoadClass::E,
        ] {
            s.road.grade = grade;
            s.run.speed = 20.0;
            let m = scale(&s);
            let drawn_pitch = m.pitch_rms * m.auto();
            let drawn_vertical = m.vertical_rms * m.auto();
            assert!(m.auto() <= last, "{grade}: {m:?}");
            if m.auto() > AUTO_RANGE.0 {
                assert!(drawn_pitch <= PITCH_LIMIT * (1.0 + 1e-9), "{grade}: {m:?}");
                assert!(
                    drawn_vertical <= VERTICAL_LIMIT * (1.0 + 1e-9),
                    "{grade}: {m:?}"
                );
                // The next 1-2-5 step up would break a limit (or the range's top).
                let mantissa = m.auto() / 10f64.powf(m.auto().log10().floor());
                let next = m.auto()
                    * if (mantissa - 2.0).abs() < 1e-9 {
                        2.5
                    } else {
                        2.0
                    };
                assert!(
                    next > AUTO_RANGE.1
                        || m.pitch_rms * next > PITCH_LIMIT
                        || m.vertical_rms * next > VERTICAL_LIMIT,
                    "{grade}: {m:?}"
                );
            }
            last = m.auto();
        }
        assert!(
            last < 20.0,
            "grade E at 20 m/s is drawn smaller than the defaults"
        );
    }

    /// A gap seen in a separating run lowers the factor until it is drawn within
    /// [`GAP_LIMIT`]; forgetting it restores the factor of the RMS.
    #[test]
    fn a_gap_seen_is_drawn_within_its_limit() {
        let mut m = scale(&Scenario::default());
        assert_eq!(m.auto(), 20.0);
        m.observe_gap(0.012);
        m.observe_gap(0.004);
        assert_eq!(m.auto(), 20.0, "0.24 m drawn at ×20");
        m.observe_gap(0.1);
        assert_eq!(m.auto(), 5.0, "0.5 m drawn at ×5");
        m.observe_gap(2.0);
        assert_eq!(m.auto(), AUTO_RANGE.0, "never under the range");
        m.clear_peak();
        assert_eq!(m.auto(), 20.0);
    }
}
