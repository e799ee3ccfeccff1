//! What the scene needs to show the beam bend: the beam's motion split into its rigid part on
//! the braces (the straight line through its deflection at the front and the rear brace) and
//! its elastic deflection about that line, each drawn with its own exaggeration; the bending
//! moment along the beam as functionals of the physics, built once per structure; and the exact
//! (spectral) RMS of both along the beam, which sets the default bending exaggeration and the
//! colour scale of the moment.
//!
//! Everything here combines the physics' own functionals ([`Structure::beam_deflection`],
//! [`Structure::bending_moment`]); nothing is modelled anew.

use crate::physics::{Functional, RoadInput, Simulation, SpectralSolver, Structure};

/// Samples along the beam per element for the drawn curve and its colours.
pub const SAMPLES_PER_ELEMENT: usize = 16;
/// Fewest samples along the beam.
const MIN_SAMPLES: usize = 64;
/// Positions along the beam at which the exact RMS is computed (evenly spaced, ends included).
const RMS_POSITIONS: usize = 17;
/// Relative accuracy of those RMS: they only scale the picture (and are rounded to a nice
/// number), so a coarse one keeps an edit's rebuild cheap.
const RMS_TOLERANCE: f64 = 1e-2;
/// Drawn RMS of the largest elastic deflection under the automatic bending exaggeration, as a
/// fraction of the beam length: its peaks reach a few times that, "a few per cent of L".
pub const BENDING_TARGET: f64 = 0.025;
/// The colour scale of the moment spans this many RMS of the largest one (±): the common
/// moments take half of it, a peak of more saturates.
const MOMENT_SPAN: f64 = 2.0;
/// Range of the bending exaggeration (automatic or set), ×.
pub const BENDING_RANGE: (f64, f64) = (1.0, 1e5);
/// In a run whose contacts separate, the largest elastic deflection seen since the last change
/// is drawn at most this fraction of the beam length. The landings bend the beam far more than
/// the linear RMS foresees (on grade D, ×50 from the RMS drew the beam standing at 30°), so
/// the factor there also yields to what the run has shown.
pub const BENDING_PEAK: f64 = 0.1;

/// The beam's rigid motion on its braces: the straight line through its deflection at the
/// front and at the rear brace (a constant if they sit at the same point).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidLine {
    /// Beam position of the front brace, m.
    pub front: f64,
    /// Beam position of the rear brace, m.
    pub rear: f64,
}

impl RigidLine {
    /// The line of `structure`'s front and rear brace.
    pub fn of(structure: &Structure) -> Self {
        let at = |i: usize| {
            structure
                .braces
                .get(i)
                .map_or(0.0, |b| b.brace.beam_position)
        };
        Self {
            front: at(0),
            rear: at(structure.braces.len().saturating_sub(1)),
        }
    }

    /// The weights `(a, b)` of the line at `x`: rigid(x) = a·w(front) + b·w(rear).
    pub fn weights(&self, x: f64) -> (f64, f64) {
        let span = self.front - self.rear;
        if span.abs() < 1e-9 {
            return (1.0, 0.0);
        }
        let t = (x - self.rear) / span;
        (t, 1.0 - t)
    }

    /// The line at `x` given the deflection at the front and the rear brace.
    pub fn at(&self, x: f64, w_front: f64, w_rear: f64) -> f64 {
        let (a, b) = self.weights(x);
        a * w_front + b * w_rear
    }
}

/// The elastic deflection at `x` as a functional: `w(x)` minus the [`RigidLine`] there.
pub fn elastic_deflection(structure: &Structure, line: &RigidLine, x: f64) -> Functional {
    let (a, b) = line.weights(x);
    let mut f = structure.beam_deflection(x);
    for (weight, at) in [(a, line.front), (b, line.rear)] {
        let w = structure.beam_deflection(at);
        f.displacement
            .extend(w.displacement.iter().map(|&(j, c)| (j, -weight * c)));
    }
    f
}

/// The smallest "nice" number (1, 2 or 5 times a power of ten) at least `min` (> 0).
pub fn nice_at_least(min: f64) -> f64 {
    let decade = 10f64.powf(min.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * decade)
        .find(|&step| step >= min)
        .unwrap_or(10.0 * decade)
}

/// The largest "nice" number (1, 2 or 5 times a power of ten) at most `max` (> 0).
pub fn nice_at_most(max: f64) -> f64 {
    let decade = 10f64.powf(max.log10().floor());
    [5.0, 2.0, 1.0]
        .into_iter()
        .map(|m| m * decade)
        .find(|&step| step <= max * (1.0 + 1e-12))
        .unwrap_or(decade)
}

/// "Nice" numbers: 1, 2 or 5 times a power of ten, the nearest to `x` on a log scale.
pub fn nice(x: f64) -> f64 {
    if !(x.is_finite() && x > 0.0) {
        return 1.0;
    }
    let decade = 10f64.powf(x.log10().floor());
    let m = x / decade;
    // Geometric midpoints between 1, 2, 5 and 10.
    let step = if m < 2f64.sqrt() {
        1.0
    } else if m < 10f64.sqrt() {
        2.0
    } else if m < 50f64.sqrt() {
        5.0
    } else {
        10.0
    };
    step * decade
}

/// The beam sampled for drawing: the positions, the bending moment there as functionals, and
/// the exact RMS that scale the picture.
#[derive(Clone, Debug)]
pub struct BeamSamples {
    /// Sample positions along the beam, m from its left end, ascending, both ends included.
    pub xs: Vec<f64>,
    /// The (dynamic) bending moment at each of `xs`.
    pub moment: Vec<Functional>,
    /// The beam's rigid line on its braces.
    pub line: RigidLine,
    /// Beam length, m.
    pub length: f64,
    /// Largest exact RMS of the elastic deflection along the beam, m.
    pub elastic_rms: f64,
    /// Largest exact RMS of the bending moment along the beam, N·m.
    pub moment_rms: f64,
    /// The elastic deflection at the RMS positions, observed in runs whose contacts separate.
    elastic: Vec<Functional>,
    /// Largest elastic deflection seen since [`BeamSamples::clear_peak`] in such a run, m.
    peak_elastic: f64,
}

impl BeamSamples {
    /// The samples of `structure`'s beam (the RMS still 0: see [`BeamSamples::update_rms`]).
    pub fn new(structure: &Structure) -> Self {
        let beam = &structure.beam;
        let n = (SAMPLES_PER_ELEMENT * beam.elements).max(MIN_SAMPLES);
        let xs: Vec<f64> = (0..=n).map(|i| beam.length * i as f64 / n as f64).collect();
        let moment = xs.iter().map(|&x| structure.bending_moment(x)).collect();
        let line = RigidLine::of(structure);
        let elastic = rms_positions(beam.length)
            .map(|x| elastic_deflection(structure, &line, x))
            .collect();
        Self {
            xs,
            moment,
            line,
            length: beam.length,
            elastic_rms: 0.0,
            moment_rms: 0.0,
            elastic,
            peak_elastic: 0.0,
        }
    }

    /// Takes the elastic deflection of `sim` now into the largest seen (a run whose contacts
    /// separate calls it each frame).
    pub fn observe(&mut self, sim: &Simulation) {
        for f in &self.elastic {
            self.peak_elastic = self.peak_elastic.max(sim.observe(f).abs());
        }
    }

    /// Forgets the largest elastic deflection seen (a change or a restart).
    pub fn clear_peak(&mut self) {
        self.peak_elastic = 0.0;
    }

    /// Computes the exact RMS of the elastic deflection and of the moment along the beam for
    /// the road input `input` (to [`RMS_TOLERANCE`]).
    pub fn update_rms(
        &mut self,
        structure: &Structure,
        solver: &SpectralSolver,
        input: &RoadInput,
    ) {
        let at: Vec<f64> = rms_positions(self.length).collect();
        let mut functionals = self.elastic.clone();
        functionals.extend(at.iter().map(|&x| structure.bending_moment(x)));
        let result = solver.variances(input, &functionals, RMS_TOLERANCE);
        let largest = |v: &[f64]| {
            v.iter()
                .copied()
                .filter(|v| v.is_finite())
                .fold(0.0, f64::max)
                .sqrt()
        };
        let (elastic, moment) = result
            .variances
            .split_at(at.len().min(result.variances.len()));
        self.elastic_rms = largest(elastic);
        self.moment_rms = largest(moment);
    }

    /// The automatic bending exaggeration: the largest elastic RMS drawn as [`BENDING_TARGET`]
    /// of the beam length, rounded to a [`nice`] number within [`BENDING_RANGE`]; after a
    /// separating run has shown a larger deflection, at most [`BENDING_PEAK`] of it.
    pub fn auto_bending(&self) -> f64 {
        let (lo, hi) = BENDING_RANGE;
        if self.elastic_rms <= 0.0 {
            return lo;
        }
        let mut factor = nice(BENDING_TARGET * self.length / self.elastic_rms);
        if self.peak_elastic > 0.0 {
            factor = factor.min(nice_at_most(BENDING_PEAK * self.length / self.peak_elastic));
        }
        factor.clamp(lo, hi)
    }

    /// Half the span of the moment's colour scale, N·m: [`MOMENT_SPAN`] RMS of the largest
    /// moment, rounded up to a [`nice`] number.
    pub fn moment_scale(&self) -> f64 {
        let m = MOMENT_SPAN * self.moment_rms;
        if !(m.is_finite() && m > 0.0) {
            return 1.0;
        }
        nice_at_least(m)
    }
}

/// The positions of the exact RMS along a beam of `length` m.
fn rms_positions(length: f64) -> impl Iterator<Item = f64> {
    (0..RMS_POSITIONS).map(move |i| length * i as f64 / (RMS_POSITIONS - 1) as f64)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::{Model, Scenario};

    #[test]
    fn nice_at_least_rounds_up_to_one_two_five() {
        let cases = [
            (0.003, 0.005),
            (1.0, 1.0),
            (1.01, 2.0),
            (2.0, 2.0),
            (2.5, 5.0),
            (7.0, 10.0),
            (12.0, 20.0),
            (430.0, 500.0),
        ];
        for (min, step) in cases {
            let got = nice_at_least(min);
            assert!((got / step - 1.0).abs() < 1e-12, "{min}: {got}, not {step}");
        }
    }

    #[test]
    fn nice_at_most_rounds_down_to_one_two_five() {
        for (x, nice) in [
            (1.0, 1.0),
            (1.9, 1.0),
            (2.0, 2.0),
            (4.99, 2.0),
            (5.0, 5.0),
            (23.0, 20.0),
        ] {
            assert_eq!(nice_at_most(x), nice, "{x}");
        }
    }

    #[test]
    fn nice_numbers() {
        assert_eq!(nice(1.0), 1.0);
        assert_eq!(nice(1.3), 1.0);
        assert_eq!(nice(1.5), 2.0);
        assert_eq!(nice(4.0), 5.0);
        assert_eq!(nice(8.0), 10.0);
        assert!((nice(0.031) - 0.02).abs() < 1e-12);
        assert_eq!(nice(f64::NAN), 1.0);
    }

    #[test]
    fn the_elastic_deflection_vanishes_at_the_braces_and_the_rigid_line_is_straight() {
        let Ok(model) = Model::new(&Scenario::default()) else {
            panic!("the default scenario builds");
        };
        let s = &model.structure;
        let line = RigidLine::of(s);
        // Any beam motion: the elastic part is 0 at both braces.
        let z: Vec<f64> = (0..s.dofs.total).map(|i| (i as f64 * 0.7).sin()).collect();
        for x in [line.front, line.rear] {
            let f = elastic_deflection(s, &line, x);
            let e = f.evaluate(&z, &z, &z, &[]);
            assert!(e.abs() < 1e-12, "{e}");
        }
        // A rigid motion of the beam (w = a + b·x, φ = b) has no elastic part anywhere.
        let mut rigid = vec![0.0; s.dofs.total];
        let h = s.beam.element_length();
        for node in 0..=s.beam.elements {
            rigid[2 * node] = 0.3 + 0.05 * node as f64 * h;
            rigid[2 * node + 1] = 0.05;
        }
        for x in [0.0, 1.0, 4.0, s.beam.length] {
            let e = elastic_deflection(s, &line, x).evaluate(&rigid, &rigid, &rigid, &[]);
            assert!(e.abs() < 1e-12, "{x}: {e}");
        }
    }

    #[test]
    fn the_automatic_exaggeration_draws_the_bending_at_a_few_per_cent_of_the_length() {
        let Ok(model) = Model::new(&Scenario::default()) else {
            panic!("the default scenario builds");
        };
        let Ok(solver) = SpectralSolver::new(&model.structure) else {
            panic!("the solver builds");
        };
        let mut samples = BeamSamples::new(&model.structure);
        samples.update_rms(&model.structure, &solver, &model.input);
        // The bending is about a millimetre at the overhanging end (a tenth of one between the
        // braces), far below the body's 18 mm.
        assert!(
            samples.elastic_rms > 1e-4 && samples.elastic_rms < 5e-3,
            "{}",
            samples.elastic_rms
        );
        let drawn = samples.auto_bending() * samples.elastic_rms / samples.length;
        assert!((0.015..0.04).contains(&drawn), "{drawn}");
        assert!(samples.moment_rms > 0.0);
        assert!(samples.moment_scale() >= MOMENT_SPAN * samples.moment_rms);
        assert_eq!(samples.moment.len(), samples.xs.len());
    }
}
