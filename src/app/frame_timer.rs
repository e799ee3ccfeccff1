//! The frame-time readout: how long the app's own work takes per frame (simulation steps,
//! charts, building the UI), over the last frames: mean and worst; and apart, the frames drawn
//! while a chart's sweep was computing (what a sweep costs the page's thread).

use web_time::Instant;

/// Frames the statistics cover.
const WINDOW: usize = 120;
/// Frames during sweeps the sweep statistics cover.
pub const SWEEP_WINDOW: usize = 300;

/// Frame-time statistics over the last `WINDOW` (120) frames.
#[derive(Debug)]
pub struct FrameTimer {
    started: Option<Instant>,
    frames: [f64; WINDOW],
    simulation: [f64; WINDOW],
    sweeps: [f64; WINDOW],
    next: usize,
    count: usize,
    sim_now: f64,
    sweep_now: f64,
    /// Whether this frame a chart's sweep had rows left and the model was not edited.
    sweeping_now: bool,
    /// Frame times while sweeping, the last [`SWEEP_WINDOW`].
    sweeping: Vec<f64>,
    /// Frames while sweeping, in all.
    sweeping_count: usize,
}

impl Default for FrameTimer {
    fn default() -> Self {
        Self {
            started: None,
            frames: [0.0; WINDOW],
            simulation: [0.0; WINDOW],
            sweeps: [0.0; WINDOW],
            next: 0,
            count: 0,
            sim_now: 0.0,
            sweep_now: 0.0,
            sweeping_now: false,
            sweeping: Vec::new(),
            sweeping_count: 0,
        }
    }
}

impl FrameTimer {
    /// Marks the start of a frame.
    pub fn begin(&mut self) {
        self.started = Some(Instant::now());
        self.sim_now = 0.0;
        self.sweep_now = 0.0;
        self.sweeping_now = false;
    }

    /// Counts this frame among those drawn while a sweep computes (call it for a frame in
    /// which the shown chart's sweep has rows left and the model was not edited: an edit's
    /// own cost is the model's rebuild, not the sweep's).
    pub fn sweeping(&mut self) {
        self.sweeping_now = true;
    }

    /// Records the chart sweeps' share of this frame, s.
    pub fn sweep_took(&mut self, seconds: f64) {
        self.sweep_now += seconds;
    }

    /// Records the simulation's share of this frame, s.
    pub fn simulation_took(&mut self, seconds: f64) {
        self.sim_now += seconds;
    }

    /// Marks the end of a frame.
    pub fn end(&mut self) {
        let Some(start) = self.started.take() else {
            return;
        };
        self.frames[self.next] = start.elapsed().as_secs_f64();
        self.simulation[self.next] = self.sim_now;
        self.sweeps[self.next] = self.sweep_now;
        self.next = (self.next + 1) % WINDOW;
        self.count = (self.count + 1).min(WINDOW);
        if self.sweeping_now {
            if self.sweeping.len() == SWEEP_WINDOW {
                self.sweeping.remove(0);
            }
            self.sweeping
                .push(self.frames[(self.next + WINDOW - 1) % WINDOW]);
            self.sweeping_count += 1;
        }
    }

    /// Frames drawn while a sweep computed, in all.
    pub fn sweep_frames(&self) -> usize {
        self.sweeping_count
    }

    /// The last [`SWEEP_WINDOW`] frame times drawn while a sweep computed, oldest first, s.
    pub fn while_sweeping(&self) -> &[f64] {
        &self.sweeping
    }

    fn window<'a>(&self, v: &'a [f64; WINDOW]) -> &'a [f64] {
        &v[..self.count]
    }

    /// Mean frame time over the window, s.
    pub fn mean(&self) -> f64 {
        mean(self.window(&self.frames))
    }

    /// Worst frame time over the window, s.
    pub fn worst(&self) -> f64 {
        self.window(&self.frames)
            .iter()
            .copied()
            .fold(0.0, f64::max)
    }

    /// Median frame time over the window, s.
    pub fn median(&self) -> f64 {
        median(&self.frames[..self.count]).unwrap_or(0.0)
    }

    /// Mean simulation time per frame over the window, s.
    pub fn simulation(&self) -> f64 {
        mean(self.window(&self.simulation))
    }

    /// Mean sweep time per frame over the window, s.
    pub fn sweeps(&self) -> f64 {
        mean(self.window(&self.sweeps))
    }

    /// Frames in the window.
    pub fn frames(&self) -> usize {
        self.count
    }
}

/// The median of `values` (the upper one of an even count), `None` when there are none.
pub fn median(values: &[f64]) -> Option<f64> {
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    sorted.get(sorted.len() / 2).copied()
}

fn mean(v: &[f64]) -> f64 {
    if v.is_empty() {
        0.0
    } else {
        v.iter().sum::<f64>() / v.len() as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn median_of_odd_even_and_no_values() {
        assert_eq!(median(&[3.0, 1.0, 2.0]), Some(2.0));
        assert_eq!(median(&[4.0, 1.0, 3.0, 2.0]), Some(3.0));
        assert_eq!(median(&[]), None);
    }
}
