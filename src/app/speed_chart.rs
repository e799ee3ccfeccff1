//! The speed chart: the RMS over 0.5–40 m/s for the current vehicle, beam and road (one
//! spectral solver for every speed).

use super::sweep::{SPEED_RANGE, StudySweep};
use super::sweep_chart::{SweepChart, SweepChartSpec};

/// The speed chart.
pub fn speed_chart() -> SweepChart {
    SweepChart::new(
        SweepChartSpec {
            key: "speed",
            name: "Speed chart",
            id: "speed_chart",
            title: |_| {
                format!(
                    "Stationary RMS over speed, {}–{} m/s:",
                    SPEED_RANGE.0, SPEED_RANGE.1
                )
            },
            axis: |_| "vehicle speed v [m/s]".to_owned(),
            value_text: |v| format!("v = {v:.1} m/s"),
            value: |s| s.run.speed,
        },
        StudySweep::speed(),
    )
}
