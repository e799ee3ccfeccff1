//! The speed chart: RMS at #1, #2, #3 over 0.5–40 m/s for the current vehicle, beam and road.

use web_time::Duration;

use super::live::Live;
use super::quantity::Quantity;
use super::sweep::SpeedSweep;
use super::sweep_chart::{SweepAxis, sweep_chart_ui};

/// The speed-chart view.
#[derive(Debug, Default)]
pub struct SpeedChart {
    sweep: SpeedSweep,
    quantity: Quantity,
}

impl SpeedChart {
    /// Computes more of the sweep within `budget`.
    pub fn advance(&mut self, live: &Live, budget: Duration) {
        self.sweep.advance(live, budget);
    }

    /// Whether the sweep is complete.
    pub fn done(&self) -> bool {
        self.sweep.0.done()
    }

    /// Shows the chart.
    pub fn ui(&mut self, ui: &mut egui::Ui, live: &Live, height: f32) {
        sweep_chart_ui(
            ui,
            &SweepAxis {
                id: "speed_chart",
                title: "Stationary RMS over speed:",
                label: "speed [m/s]",
                now: "current speed",
                log: false,
            },
            &self.sweep.0,
            &mut self.quantity,
            live,
            live.scenario.run.speed,
            height,
        );
    }
}
