//! The speed chart: the RMS at each point over 0.5–40 m/s for the current vehicle, beam and
//! road (one spectral solver for every speed).

use super::sweep::StudySweep;
use super::sweep_chart::{SweepChart, SweepChartSpec};

/// The speed chart.
pub fn speed_chart() -> SweepChart {
    SweepChart::new(
        SweepChartSpec {
            key: "speed",
            name: "Speed chart",
            id: "speed_chart",
            title: "Stationary RMS over speed:",
            now: "current speed",
            value: |s| s.run.speed,
        },
        StudySweep::speed(),
    )
}
