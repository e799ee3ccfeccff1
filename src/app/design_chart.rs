//! The brace-stiffness design chart: the RMS with the braces swept over 1e5–1e10 N/m,
//! everything else as set, recomputed a few rows per frame whenever another setting changes.
//! Braces set apart are swept together at their ratio: the front brace's stiffness on the
//! axis, the rear one in proportion, so the scenario as set lies on the curves.

use crate::physics::Scenario;

use super::sweep::{STIFFNESS_RANGE, StudySweep};
use super::sweep_chart::{SweepChart, SweepChartSpec};

/// The rear brace's stiffness over the front one's.
fn ratio(s: &Scenario) -> f64 {
    s.braces.rear.stiffness / s.braces.front.stiffness
}

fn apart(s: &Scenario) -> bool {
    s.braces.rear.stiffness != s.braces.front.stiffness
}

/// The design chart.
pub fn design_chart() -> SweepChart {
    SweepChart::new(
        SweepChartSpec {
            key: "design",
            name: "Brace stiffness chart",
            id: "design_chart",
            title: |s| {
                let (lo, hi) = STIFFNESS_RANGE;
                if apart(s) {
                    format!(
                        "Front brace k1 swept over {lo:.0e}–{hi:.0e} N/m, the rear one at \
                         k2 = {:.3} × k1:",
                        ratio(s)
                    )
                } else {
                    format!("Both braces swept over {lo:.0e}–{hi:.0e} N/m:")
                }
            },
            axis: |s| {
                if apart(s) {
                    format!(
                        "front brace stiffness k1 [N/m] (rear k2 = {:.3} × k1)",
                        ratio(s)
                    )
                } else {
                    "brace stiffness k1 = k2 [N/m]".to_owned()
                }
            },
            value_text: |k| format!("k1 = {k:.2e} N/m"),
            value: |s| s.braces.front.stiffness,
        },
        StudySweep::brace_stiffness(),
    )
}
