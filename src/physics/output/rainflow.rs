//! Rainflow cycle counting of a time history (ASTM E1049-85 (2017), §5.4.4), as the
//! four-point method: keep the reversals not yet closed on a stack; whenever the inner range of
//! the last four is no larger than both of its neighbours, it is a full cycle and its two
//! reversals leave the stack. What is left at the end, the residue, counts as half cycles, one
//! per range between neighbours, which gives ASTM's counts (its worked example is a test).
//!
//! Streaming: [`Rainflow::push`] takes one sample at a time, so a long time run is counted
//! without keeping its history.

use serde::Serialize;

use crate::physics::section::SnCurve;

/// A counted cycle.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Cycle {
    /// Range, peak to valley, in the history's unit.
    pub range: f64,
    /// Mean of its peak and valley.
    pub mean: f64,
    /// 1 for a full cycle, 0.5 for a half cycle of the residue.
    pub count: f64,
}

/// A streaming rainflow counter.
#[derive(Clone, Debug, Default)]
pub struct Rainflow {
    /// Reversals not yet closed, oldest first.
    stack: Vec<f64>,
    /// The full cycles closed so far.
    full: Vec<Cycle>,
    /// The last sample, and the sign of the last non-zero change (0 before any).
    last: Option<f64>,
    trend: i8,
}

impl Rainflow {
    /// An empty counter.
    pub fn new() -> Self {
        Self::default()
    }

    /// Takes the next sample of the history.
    pub fn push(&mut self, x: f64) {
        let Some(prev) = self.last else {
            // The first sample counts as a reversal.
            self.reversal(x);
            self.last = Some(x);
            return;
        };
        let d = x - prev;
        if d == 0.0 {
            return;
        }
        let sign = if d > 0.0 { 1 } else { -1 };
        if self.trend != 0 && sign != self.trend {
            self.reversal(prev);
        }
        self.trend = sign;
        self.last = Some(x);
    }

    /// Adds a reversal and closes the full cycles it completes.
    fn reversal(&mut self, r: f64) {
        close_cycles(&mut self.stack, &mut self.full, r);
    }

    /// The full cycles closed so far (the residue not counted).
    pub fn full_cycles(&self) -> &[Cycle] {
        &self.full
    }

    /// Every cycle of the history so far: the full cycles, then the residue's half cycles with
    /// the last sample taken as the final reversal. The counter itself is unchanged, so more
    /// samples may follow.
    pub fn cycles(&self) -> Vec<Cycle> {
        let mut stack = self.stack.clone();
        let mut out = self.full.clone();
        if let Some(last) = self.last
            && self.trend != 0
        {
            close_cycles(&mut stack, &mut out, last);
        }
        out.extend(stack.windows(2).map(|w| Cycle {
            range: (w[1] - w[0]).abs(),
            mean: 0.5 * (w[0] + w[1]),
            count: 0.5,
        }));
        out
    }

    /// Palmgren–Miner damage of every cycle so far (residue included) on `curve`, with the
    /// history in Pa: `Σ n_i/N(S_i)`.
    pub fn damage(&self, curve: &SnCurve) -> f64 {
        miner_damage(&self.cycles(), curve)
    }
}

/// Pushes reversal `r` and moves every full cycle it completes from `stack` to `full`.
fn close_cycles(stack: &mut Vec<f64>, full: &mut Vec<Cycle>, r: f64) {
    stack.push(r);
    while stack.len() >= 4 {
        let n = stack.len();
        let (a, b, c, d) = (stack[n - 4], stack[n - 3], stack[n - 2], stack[n - 1]);
        let inner = (b - c).abs();
        if inner <= (a - b).abs() && inner <= (c - d).abs() {
            full.push(Cycle {
                range: inner,
                mean: 0.5 * (b + c),
                count: 1.0,
            });
            stack.drain(n - 3..n - 1);
        } else {
            break;
        }
    }
}

/// Every rainflow cycle of `history` (full cycles, then the residue's half cycles).
pub fn rainflow(history: &[f64]) -> Vec<Cycle> {
    let mut counter = Rainflow::new();
    for &x in history {
        counter.push(x);
    }
    counter.cycles()
}

/// Palmgren–Miner damage of `cycles` (ranges in Pa) on `curve`, `Σ n_i/N(S_i)`.
pub fn miner_damage(cycles: &[Cycle], curve: &SnCurve) -> f64 {
    cycles
        .iter()
        .filter(|c| c.range > 0.0)
        .map(|c| c.count * curve.damage_per_cycle(c.range))
        .sum::<f64>()
        // An empty sum is −0.
        + 0.0
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, clippy::expect_used)]

    use super::*;

    /// Counts by range, `(range, cycles)`, sorted by range.
    fn histogram(cycles: &[Cycle]) -> Vec<(f64, f64)> {
        let mut out: Vec<(f64, f64)> = Vec::new();
        for c in cycles {
            match out.iter_mut().find(|(r, _)| *r == c.range) {
                Some((_, n)) => *n += c.count,
                None => out.push((c.range, c.count)),
            }
        }
        out.sort_by(|a, b| a.0.total_cmp(&b.0));
        out
    }

    /// ASTM E1049's worked example of rainflow counting (its Fig. 6 history, A to I):
    /// range 3: ½, 4: 1½, 6: ½, 8: 1, 9: ½ cycles, 4 cycles in all.
    #[test]
    fn the_astm_e1049_example() {
        let history = [-2.0, 1.0, -3.0, 5.0, -1.0, 3.0, -4.0, 4.0, -2.0];
        let counts = histogram(&rainflow(&history));
        assert_eq!(
            counts,
            vec![(3.0, 0.5), (4.0, 1.5), (6.0, 0.5), (8.0, 1.0), (9.0, 0.5)]
        );
        // The same history sampled finely, with plateaus: reversals are found from the
        // samples, so the counts do not change.
        let mut fine = Vec::new();
        for w in history.windows(2) {
            for i in 0..10 {
                fine.push(w[0] + (w[1] - w[0]) * i as f64 / 10.0);
            }
            fine.push(w[1]);
        }
        assert_eq!(histogram(&rainflow(&fine)), counts);
    }

    /// A sine of amplitude `a` gives one full cycle of range `2a` per period (plus the start's
    /// and end's halves), and streaming in two parts equals counting at once.
    #[test]
    fn a_sine_counts_one_cycle_per_period() {
        let (a, periods, per) = (3.0, 50, 40);
        let xs: Vec<f64> = (0..=periods * per)
            .map(|i| a * (2.0 * std::f64::consts::PI * i as f64 / per as f64).sin())
            .collect();
        let cycles = rainflow(&xs);
        let full: f64 = cycles
            .iter()
            .filter(|c| (c.range - 2.0 * a).abs() < 1e-9)
            .map(|c| c.count)
            .sum();
        assert!((full - (periods as f64 - 0.5)).abs() <= 1.0, "{full}");
        let mut counter = Rainflow::new();
        for &x in &xs {
            counter.push(x);
            let _ = counter.cycles();
        }
        assert_eq!(counter.cycles(), cycles);
        let curve = SnCurve {
            slope: 3.0,
            reference_range: 6.0,
            reference_cycles: 1.0,
        };
        // Each full cycle of range 2a does damage 1; the residue adds at most a cycle's worth.
        let d = counter.damage(&curve);
        assert!(
            d >= full - 1e-9 && d <= full + 1.0,
            "damage {d}, full cycles {full}"
        );
    }
}
