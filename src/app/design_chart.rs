//! The brace-stiffness design chart: RMS at #1, #2, #3 over 1e5–1e10 N/m, everything else as set,
//! recomputed a few points per frame whenever another setting changes.

use web_time::Duration;

use super::live::Live;
use super::quantity::Quantity;
use super::sweep::StiffnessSweep;
use super::sweep_chart::{SweepAxis, sweep_chart_ui};

/// The design-chart view.
#[derive(Debug, Default)]
pub struct DesignChart {
    sweep: StiffnessSweep,
    quantity: Quantity,
}

impl DesignChart {
    /// Computes more of the sweep within `budget` (call every frame the chart is shown).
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
                id: "design_chart",
                title: "Both braces swept over 1e5–1e10 N/m:",
                label: "brace stiffness [N/m]",
                now: "current stiffness",
                log: true,
            },
            &self.sweep.0,
            &mut self.quantity,
            live,
            live.scenario.braces.front.stiffness,
            height,
        );
    }
}
