//! The beam's static shape under its own weight on its supports, exactly: the bending moment
//! from equilibrium ([`Statics::bending_moment`], exact for any mesh), integrated twice as
//! Euler–Bernoulli's `w'' = M/EI` and measured from the chord through the outermost supports.
//! What a support layout does to the beam at rest, free of the mesh's error (a brace between
//! two nodes is not at a node of the elements): the design advisor's static criteria and their
//! known answers (the supports of least moment, of least deflection, the Airy and the Bessel
//! points; `docs/model.md` §19).

use super::Structure;
use super::statics::Statics;

/// Intervals of the integration grid (the supports are added as nodes).
pub const STATIC_SHAPE_INTERVALS: usize = 4000;

/// The beam's static shape, sampled.
#[derive(Clone, Debug, PartialEq)]
pub struct StaticShape {
    /// Positions from the left end, m, the supports among them.
    pub x: Vec<f64>,
    /// Bending moment, N·m (sagging positive).
    pub moment: Vec<f64>,
    /// Slope relative to the chord through the outermost supports, rad.
    pub slope: Vec<f64>,
    /// Deflection relative to that chord, m (upward positive).
    pub deflection: Vec<f64>,
}

impl StaticShape {
    /// The shape of `structure`'s beam under the loads of `statics`.
    pub fn of(structure: &Structure, statics: &Statics) -> Self {
        let beam = &structure.beam;
        let supports: Vec<f64> = structure
            .braces
            .iter()
            .map(|b| b.brace.beam_position)
            .collect();
        let n = STATIC_SHAPE_INTERVALS;
        let mut x: Vec<f64> = (0..=n)
            .map(|i| beam.length * i as f64 / n as f64)
            .chain(supports.iter().copied())
            .collect();
        x.sort_by(f64::total_cmp);
        x.dedup_by(|a, b| (*a - *b).abs() < 1e-12 * beam.length);
        let moment: Vec<f64> = x
            .iter()
            .map(|&x| statics.bending_moment(structure, x))
            .collect();
        // w'' = M/EI twice by the trapezoidal rule, from w(0) = w'(0) = 0.
        let ei = beam.flexural_rigidity;
        let mut slope = vec![0.0; x.len()];
        let mut deflection = vec![0.0; x.len()];
        for i in 1..x.len() {
            let h = x[i] - x[i - 1];
            slope[i] = slope[i - 1] + 0.5 * h * (moment[i] + moment[i - 1]) / ei;
            deflection[i] = deflection[i - 1] + 0.5 * h * (slope[i] + slope[i - 1]);
        }
        // Measured from the chord through the outermost supports.
        let (lo, hi) = supports
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &s| {
                (lo.min(s), hi.max(s))
            });
        let at = |s: f64| x.iter().position(|&p| (p - s).abs() < 1e-12 * beam.length);
        if let (Some(a), Some(b)) = (at(lo), at(hi))
            && hi > lo
        {
            let chord = (deflection[b] - deflection[a]) / (hi - lo);
            let base = deflection[a];
            for ((w, t), &p) in deflection.iter_mut().zip(&mut slope).zip(&x) {
                *w -= base + chord * (p - lo);
                *t -= chord;
            }
        }
        Self {
            x,
            moment,
            slope,
            deflection,
        }
    }

    /// Largest bending moment in magnitude, N·m.
    pub fn largest_moment(&self) -> f64 {
        self.moment.iter().fold(0.0, |m, v| m.max(v.abs()))
    }

    /// Where the moment's magnitude is locally largest, m from the left end: the supports
    /// (hogging) and the sagging maxima between them — the sections a largest stress is at.
    pub fn moment_peaks(&self) -> Vec<f64> {
        let m: Vec<f64> = self.moment.iter().map(|v| v.abs()).collect();
        let tiny = 1e-9 * self.largest_moment();
        (1..m.len().saturating_sub(1))
            .filter(|&i| m[i] > tiny && m[i] >= m[i - 1] && m[i] > m[i + 1])
            .map(|i| self.x[i])
            .collect()
    }

    /// Largest deflection from the supports' chord in magnitude, m.
    pub fn largest_deflection(&self) -> f64 {
        self.deflection.iter().fold(0.0, |m, v| m.max(v.abs()))
    }

    /// The larger of the two ends' slopes from the chord in magnitude, rad (zero at both ends:
    /// the Airy points).
    pub fn end_slope(&self) -> f64 {
        let (first, last) = (self.slope[0], self.slope[self.slope.len() - 1]);
        first.abs().max(last.abs())
    }

    /// How much shorter the beam's neutral axis is end to end than its length, m:
    /// `½∫(w' − s̄)² dx`, `s̄` the slope of the line through its ends (least at the Bessel
    /// points).
    pub fn length_change(&self) -> f64 {
        let n = self.x.len() - 1;
        let span = self.x[n] - self.x[0];
        let mean = (self.deflection[n] - self.deflection[0]) / span;
        let mut sum = 0.0;
        for i in 1..=n {
            let (a, b) = (self.slope[i - 1] - mean, self.slope[i] - mean);
            sum += 0.5 * (self.x[i] - self.x[i - 1]) * (a * a + b * b);
        }
        0.5 * sum
    }
}
