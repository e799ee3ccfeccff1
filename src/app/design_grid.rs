//! The advisor tab's grid: every design of a one- or two-variable [`DesignSpace`] judged for the
//! live scenario (or its route) by `physics::evaluate_design`, filled in from the first design
//! on: in the page's Web Worker (the sweeps' worker, `sweep_worker`), so the page's thread only
//! draws; natively, in tests, or where the worker could not start, a few designs per frame
//! within the frame's budget. A change of the scenario other than in the varied variables
//! restarts it (a new generation: late designs of the old one are dropped); applying one of its
//! designs does not.

use web_time::Instant;

use crate::physics::{DesignPoint, DesignSpace, Scenario, apply_design, best_judged};

use super::sweep::Work;
use super::sweep_worker::{DesignJob, DesignRow, DesignTask, ProfilePoints};

/// A design space's grid, evaluated progressively.
#[derive(Clone, Debug)]
pub struct DesignGrid {
    space: DesignSpace,
    /// Each grid design's values, the first variable varying fastest (as `advise`'s grid).
    designs: Vec<Vec<f64>>,
    /// Each design's verdict, once judged for the current key.
    points: Vec<Option<DesignPoint>>,
    /// Designs judged for the current key.
    judged: usize,
    /// The scenario with the varied variables at the first design: what the points are for.
    key: Option<Scenario>,
    /// Restarts so far.
    generation: u64,
    /// The designs judged in the frame, when not by a worker.
    local: Option<DesignTask>,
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
            judged: 0,
            key: None,
            generation: 0,
            local: None,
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

    /// Restarts if `scenario` differs from the one judged other than in the varied variables
    /// (posting the new job to the worker, if there is one); then takes the designs the worker
    /// has judged, or judges designs in the frame until `work.budget` is spent (at least one per
    /// call while any is left).
    pub fn advance(&mut self, scenario: &Scenario, work: Work<'_>) {
        let worker = work.worker.filter(|w| w.running());
        let key = self.key_of(scenario);
        // A job the worker was given but cannot finish (it stopped) is judged here instead.
        let stranded = worker.is_none() && self.local.is_none() && !self.done();
        if self.key.as_ref() != Some(&key) || stranded {
            self.key = Some(key);
            self.points.fill(None);
            self.judged = 0;
            self.generation += 1;
            let job = DesignJob {
                generation: self.generation,
                base: scenario.clone(),
                space: self.space.clone(),
                designs: self.designs.clone(),
                profile: ProfilePoints::of(scenario),
            };
            match worker {
                Some(w) => {
                    w.post_design(&job);
                    self.local = None;
                }
                None => self.local = Some(DesignTask::new(job)),
            }
        }
        if let Some(w) = worker {
            for row in w.take_designs() {
                self.receive(row);
            }
            return;
        }
        let start = Instant::now();
        while let Some(row) = self.local.as_mut().and_then(DesignTask::step) {
            self.receive(row);
            if start.elapsed() >= work.budget {
                break;
            }
        }
    }

    /// Stores a judged design, unless it is of an older generation.
    pub fn receive(&mut self, row: DesignRow) {
        if row.generation != self.generation {
            return;
        }
        if let Some(slot) = self.points.get_mut(row.index) {
            if slot.is_none() {
                self.judged += 1;
            }
            *slot = Some(row.point);
        }
    }

    /// Whether every design is judged.
    pub fn done(&self) -> bool {
        self.judged >= self.designs.len()
    }

    /// The fraction of designs judged.
    pub fn progress(&self) -> f64 {
        self.judged as f64 / self.designs.len().max(1) as f64
    }

    /// Every grid design's values and verdict (once judged), the first variable fastest.
    pub fn points(&self) -> impl Iterator<Item = (&[f64], Option<&DesignPoint>)> + '_ {
        self.designs
            .iter()
            .zip(&self.points)
            .map(|(v, p)| (v.as_slice(), p.as_ref()))
    }

    /// The grid design judged best so far: the least objective among the feasible ones, or
    /// the most margin where the objective does not care (`best_judged`).
    pub fn best(&self) -> Option<&DesignPoint> {
        best_judged(self.points.iter().flatten())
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
    use crate::app::sweep_worker::{Row, WorkerQueue, parse_message};
    use crate::physics::{Criterion, DesignAxis, DesignLimit, advise};
    use web_time::Duration;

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
            grid.advance(&s, Work::in_frame(Duration::ZERO));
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
        assert_eq!(grid.best(), best_judged(advice.grid.iter()));
    }

    /// Applying a grid design (a change of the varied variable only) keeps the verdicts;
    /// another edit restarts the grid.
    #[test]
    fn only_an_edit_outside_the_space_restarts_it() {
        let mut s = Scenario::default();
        let mut grid = DesignGrid::new(space(&["brace-stiffness=1e6..1e8:3"]));
        grid.advance(&s, Work::in_frame(Duration::from_secs(60)));
        assert!(grid.done());
        s.set_brace_stiffness(1e7);
        grid.advance(&s, Work::in_frame(Duration::ZERO));
        assert!(
            grid.done(),
            "the design applied is one of the grid's variables"
        );
        s.run.speed = 15.0;
        grid.advance(&s, Work::in_frame(Duration::ZERO));
        assert!(!grid.done(), "another speed is another question");
        assert!((grid.progress() - 1.0 / 3.0).abs() < 1e-12);
    }

    /// Through the worker's queue (as text both ways, as the page and its worker exchange it)
    /// the grid receives the designs judged in the frame, bit for bit; a row of an older
    /// generation is dropped.
    #[test]
    fn designs_from_the_worker_equal_designs_judged_in_the_frame() {
        let s = Scenario::default();
        let space = space(&["brace-stiffness=1e6..1e8:3"]);
        let mut in_frame = DesignGrid::new(space.clone());
        in_frame.advance(&s, Work::in_frame(Duration::from_secs(60)));
        let mut remote = DesignGrid::new(space.clone());
        remote.key = Some(remote.key_of(&s));
        remote.generation = 5;
        let job = DesignJob {
            generation: 5,
            base: s.clone(),
            space,
            designs: remote.designs.clone(),
            profile: None,
        };
        let mut queue = WorkerQueue::default();
        queue
            .post(&serde_json::to_string(&crate::app::sweep_worker::Job::Design(job)).unwrap())
            .unwrap();
        while let Some(text) = queue.step() {
            match parse_message(&text).unwrap() {
                Row::Design(row) => remote.receive(row),
                Row::Sweep(_) => panic!("no sweep was posted"),
            }
        }
        assert!(remote.done());
        for ((_, a), (_, b)) in in_frame.points().zip(remote.points()) {
            let (a, b) = (a.unwrap(), b.unwrap());
            assert_eq!(a.objective.to_bits(), b.objective.to_bits());
            assert_eq!(a.margins.len(), b.margins.len());
            for (x, y) in a.margins.iter().zip(&b.margins) {
                assert_eq!(x.to_bits(), y.to_bits());
            }
        }
        let stale = DesignRow {
            generation: 4,
            index: 0,
            point: remote.points[1].clone().unwrap(),
            took_ms: 0.0,
        };
        let before = remote.points[0].clone();
        remote.receive(stale);
        assert_eq!(remote.points[0], before, "a stale design is dropped");
    }
}
