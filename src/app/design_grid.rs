//! The advisor tab's grid: every design of a one- or two-variable [`DesignSpace`] judged for the
//! live scenario (or its route) by `physics::evaluate_design`, a few designs per frame within
//! the frame's budget so that the animation keeps its frames, and filled in from the first
//! design on. A change of the scenario other than in the varied variables restarts it;
//! applying one of its designs does not.

use web_time::{Duration, Instant};

use crate::physics::{DesignPoint, DesignSpace, Scenario, apply_design, evaluate_design};

/// A design space's grid, evaluated progressively.
#[derive(Clone, Debug)]
pub struct DesignGrid {
    space: DesignSpace,
    /// Each grid design's values, the first variable varying fastest (as `advise`'s grid).
    designs: Vec<Vec<f64>>,
    /// Each design's verdict, once judged for the current key.
    points: Vec<Option<DesignPoint>>,
    /// The next design to judge.
    next: usize,
    /// The scenario with the varied variables at the first design: what the points are for.
    key: Option<Scenario>,
}

impl DesignGrid {
    /// The grid of `space` (its axes' values), nothing judged yet.
    pub fn new(space: DesignSpace) -> Self {
        let columns = space.axes.first().map(|a| a.values()).unwrap_or_default();
        let designs: Vec<Vec<f64>> = match space.axes.get(1) {
            None => columns.iter().map(|&x| vec![x]).collect(),
            Some(b) => b
                .values()
                .iter()
                .flat_map(|&y| columns.iter().map(move |&x| vec![x, y]))
                .collect(),
        };
        Self {
            points: vec![None; designs.len()],
            designs,
            space,
            next: 0,
            key: None,
        }
    }

    /// The space searched.
    pub fn space(&self) -> &DesignSpace {
        &self.space
    }

    fn key_of(&self, scenario: &Scenario) -> Scenario {
        match self.designs.first() {
            Some(first) => apply_design(scenario, &self.space.axes, first),
            None => scenario.clone(),
        }
    }

    /// Restarts if `scenario` differs from the one judged other than in the varied variables,
    /// then judges designs until `budget` is spent (at least one per call while any is left).
    pub fn advance(&mut self, scenario: &Scenario, budget: Duration) {
        let key = self.key_of(scenario);
        if self.key.as_ref() != Some(&key) {
            self.key = Some(key);
            self.points.fill(None);
            self.next = 0;
        }
        let start = Instant::now();
        while let Some(values) = self.designs.get(self.next) {
            self.points[self.next] = Some(evaluate_design(scenario, &self.space, values));
            self.next += 1;
            if start.elapsed() >= budget {
                break;
            }
        }
    }

    /// Whether every design is judged.
    pub fn done(&self) -> bool {
        self.next >= self.designs.len()
    }

    /// The fraction of designs judged.
    pub fn progress(&self) -> f64 {
        self.next as f64 / self.designs.len().max(1) as f64
    }

    /// Every grid design's values and verdict (once judged), the first variable fastest.
    pub fn points(&self) -> impl Iterator<Item = (&[f64], Option<&DesignPoint>)> + '_ {
        self.designs
            .iter()
            .zip(&self.points)
            .map(|(v, p)| (v.as_slice(), p.as_ref()))
    }

    /// The grid design judged best so far: the least objective among the feasible ones.
    pub fn best(&self) -> Option<&DesignPoint> {
        self.points
            .iter()
            .flatten()
            .filter(|p| p.feasible && p.objective.is_finite())
            .min_by(|a, b| a.objective.total_cmp(&b.objective))
    }

    /// The number of values of each axis (columns, rows; one row for a curve).
    pub fn shape(&self) -> (usize, usize) {
        let steps = |i: usize| self.space.axes.get(i).map_or(1, |a| a.steps);
        (steps(0), steps(1))
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]

    use super::*;
    use crate::physics::{Criterion, DesignAxis, DesignLimit, advise};

    fn space(axes: &[&str]) -> DesignSpace {
        DesignSpace {
            axes: axes.iter().map(|a| DesignAxis::parse(a).unwrap()).collect(),
            objective: Criterion::Stress,
            limits: vec![DesignLimit::parse("total:brace2.force<=6e4").unwrap()],
        }
    }

    /// Judged a little per call, the grid ends with the verdicts `advise` gives its own grid,
    /// design by design, bit for bit.
    #[test]
    fn the_grid_is_advise_s_grid() {
        let s = Scenario::default();
        let space = space(&["brace-stiffness=1e6..1e8:4", "support-overhang=0.5..3.5:3"]);
        let mut grid = DesignGrid::new(space.clone());
        assert_eq!(grid.shape(), (4, 3));
        let mut calls = 0;
        while !grid.done() {
            grid.advance(&s, Duration::ZERO);
            calls += 1;
        }
        assert_eq!(calls, 12, "one design per call at a zero budget");
        let advice = advise(&s, &space).unwrap();
        let ours: Vec<&DesignPoint> = grid.points().map(|(_, p)| p.unwrap()).collect();
        assert_eq!(ours.len(), advice.grid.len());
        for (a, b) in ours.iter().zip(&advice.grid) {
            assert_eq!(a.values, b.values);
            assert_eq!(a.objective.to_bits(), b.objective.to_bits());
            assert_eq!(a.feasible, b.feasible);
        }
        let best = advice
            .grid
            .iter()
            .filter(|p| p.feasible)
            .min_by(|a, b| a.objective.total_cmp(&b.objective));
        assert_eq!(grid.best(), best);
    }

    /// Applying a grid design (a change of the varied variable only) keeps the verdicts;
    /// another edit restarts the grid.
    #[test]
    fn only_an_edit_outside_the_space_restarts_it() {
        let mut s = Scenario::default();
        let mut grid = DesignGrid::new(space(&["brace-stiffness=1e6..1e8:3"]));
        grid.advance(&s, Duration::from_secs(60));
        assert!(grid.done());
        s.set_brace_stiffness(1e7);
        grid.advance(&s, Duration::ZERO);
        assert!(
            grid.done(),
            "the design applied is one of the grid's variables"
        );
        s.run.speed = 15.0;
        grid.advance(&s, Duration::ZERO);
        assert!(!grid.done(), "another speed is another question");
        assert!((grid.progress() - 1.0 / 3.0).abs() < 1e-12);
    }
}
