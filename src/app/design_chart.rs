//! The brace-stiffness design chart: the RMS at each point with both braces swept over
//! 1e5–1e10 N/m, everything else as set, recomputed a few rows per frame whenever another
//! setting changes.

use super::sweep::StudySweep;
use super::sweep_chart::{SweepChart, SweepChartSpec};

/// The design chart.
pub fn design_chart() -> SweepChart {
    SweepChart::new(
        SweepChartSpec {
            key: "design",
            name: "Brace stiffness chart",
            id: "design_chart",
            title: "Both braces swept over 1e5–1e10 N/m:",
            now: "current stiffness",
            value: |s| s.braces.front.stiffness,
        },
        StudySweep::brace_stiffness(),
    )
}
