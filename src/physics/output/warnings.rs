//! Warnings where the linear model, or a time run's statistics, stop holding: a brace or tyre
//! that changes sign more than once per hour of the trip or whose dynamic RMS exceeds a third of
//! its static load (the linear model assumes it holds), a Newmark record shorter than one road
//! period (its RMS is biased) or than the slowest mode's settling time. Both methods carry
//! them, in [`super::report::Report::warnings`] and so in the JSON and the app.

use serde::Serialize;

use super::channels::{Channel, Location};
use super::trip::TripReport;
use crate::physics::scenario::Scenario;

/// Sign changes per hour of a brace or tyre above which it is warned about.
pub const SIGN_CHANGES_PER_HOUR: f64 = 1.0;
/// Dynamic RMS over static load above which a brace or tyre is warned about.
pub const RMS_OVER_STATIC: f64 = 1.0 / 3.0;
/// Decay rates a mode's settling takes: `exp(−4) ≈ 2 %` of a start transient is left.
pub const SETTLING_DECAYS: f64 = 4.0;

/// What a warning is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum WarningKind {
    /// A brace's or tyre's total force is expected to change sign more than once an hour.
    SignChanges,
    /// A brace's or tyre's dynamic RMS exceeds a third of its static load.
    LargeDynamicLoad,
    /// A time run's record covers less than one road period: its RMS is biased.
    ShortRecord,
    /// A time run's measured duration is below the slowest mode's settling time.
    UnsettledRecord,
    /// A time run's warm-up is below the slowest mode's settling time.
    UnsettledWarmUp,
    /// The spectral solver, and so the trip statistics, failed.
    NoTripStatistics,
}

/// One warning: what, about which channel, in words.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Warning {
    /// What it is about.
    pub kind: WarningKind,
    /// The channel it concerns, if one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub channel: Option<String>,
    /// The warning, for people.
    pub message: String,
}

/// `x` to three significant digits, plainly from 0.001 to 1e6 and in e-notation beyond.
pub fn three_digits(x: f64) -> String {
    let a = x.abs();
    if a == 0.0 || !a.is_finite() {
        return format!("{x}");
    }
    if !(1e-3..1e6).contains(&a) {
        return format!("{x:.2e}");
    }
    let decimals = (2 - a.log10().floor() as i32).max(0) as usize;
    format!("{x:.decimals$}")
}

/// A brace's or tyre's name for people: `brace 1`, `tyre 2`.
fn name_of(c: &Channel) -> String {
    c.label.trim_end_matches(" force").to_owned()
}

/// Warnings on the braces and tyres of a report: sign changes (from the trip's Rice rates) and
/// a dynamic RMS large against the static load (from the report's own RMS). `rms` and
/// `static_values` are the report's, in the order of `channels`.
pub fn load_warnings(
    channels: &[Channel],
    rms: &[f64],
    static_values: &[Option<f64>],
    trip: Option<&TripReport>,
) -> Vec<Warning> {
    let mut out = Vec::new();
    for ((c, &rms), &static_value) in channels.iter().zip(rms).zip(static_values) {
        if !matches!(
            c.location,
            Location::Brace(_) | Location::Axle(_) | Location::Strap(_)
        ) {
            continue;
        }
        let Some(static_load) = static_value else {
            continue;
        };
        let (event, what) = match c.location {
            Location::Brace(_) => (
                "goes slack",
                "the beam would lift off a brace that can only push",
            ),
            Location::Strap(_) => (
                "goes slack",
                "the strap would have to push the beam up, which a strap cannot",
            ),
            _ => ("leaves the road", "the tyre would have to pull the road"),
        };
        if let Some(t) = trip.and_then(|t| t.by_id(&c.id))
            && let Some(crossing) = &t.critical
            && crossing.per_hour() > SIGN_CHANGES_PER_HOUR
        {
            out.push(Warning {
                kind: WarningKind::SignChanges,
                channel: Some(c.id.clone()),
                message: format!(
                    "{} {event} {} times an hour ({} times in the {} s trip; Rice's rate for its \
                     static load of {static_load:.0} N and RMS {:.0} N): {what}, and the linear \
                     model does not follow it",
                    name_of(c),
                    three_digits(crossing.per_hour()),
                    three_digits(crossing.expected_in_trip),
                    three_digits(trip.map_or(0.0, |t| t.duration)),
                    t.rms,
                ),
            });
        }
        if rms > RMS_OVER_STATIC * static_load.abs() {
            out.push(Warning {
                kind: WarningKind::LargeDynamicLoad,
                channel: Some(c.id.clone()),
                message: format!(
                    "{}: dynamic RMS {:.0} N is {:.2} of its static load {static_load:.0} N \
                     (more than 1/3): its total force comes near zero",
                    name_of(c),
                    rms,
                    rms / static_load.abs().max(f64::MIN_POSITIVE),
                ),
            });
        }
    }
    out
}

/// Warnings on a Newmark run of `scenario` on a road of period `road_period` m, with
/// `slowest_decay` the smallest decay rate `|Re λ|` of the complex modes (1/s), when known.
pub fn run_warnings(
    scenario: &Scenario,
    road_period: f64,
    slowest_decay: Option<f64>,
) -> Vec<Warning> {
    let mut out = Vec::new();
    let run = &scenario.run;
    let covered = run.speed * run.duration;
    if covered < road_period * (1.0 - 1e-9) {
        out.push(Warning {
            kind: WarningKind::ShortRecord,
            channel: None,
            message: format!(
                "the measured {} s at {} m/s cover {covered:.1} m of a road of period \
                 {road_period:.1} m: a record shorter than one period gives an RMS biased from \
                 the stationary value (run.duration ≥ {:.1} s covers one period)",
                run.duration,
                run.speed,
                road_period / run.speed
            ),
        });
    }
    if let Some(rate) = slowest_decay.filter(|r| *r > 0.0 && r.is_finite()) {
        let settling = settling_time(rate);
        if run.duration < settling {
            out.push(Warning {
                kind: WarningKind::UnsettledRecord,
                channel: None,
                message: format!(
                    "the measured duration {} s is below the slowest mode's settling time \
                     4/|Re λ|min = {settling:.1} s: the record holds few independent samples of \
                     that mode and its RMS scatters",
                    run.duration
                ),
            });
        }
        if run.warm_up < settling {
            out.push(Warning {
                kind: WarningKind::UnsettledWarmUp,
                channel: None,
                message: format!(
                    "the warm-up {} s is below the slowest mode's settling time 4/|Re λ|min = \
                     {settling:.1} s: some of the start transient is still in the measured record",
                    run.warm_up
                ),
            });
        }
    }
    out
}

/// The smallest decay rate `min |Re λ|` of a set of complex eigenvalues, 1/s.
pub fn slowest_decay(eigenvalues: &[num_complex::Complex64]) -> Option<f64> {
    eigenvalues
        .iter()
        .map(|l| l.re.abs())
        .filter(|r| r.is_finite())
        .min_by(f64::total_cmp)
}

/// The settling time of a mode decaying at `slowest_decay` (1/s): `4/|Re λ|`, s.
pub fn settling_time(slowest_decay: f64) -> f64 {
    SETTLING_DECAYS / slowest_decay
}

/// A warning that the trip statistics could not be computed.
pub fn no_trip_statistics(why: &str) -> Warning {
    Warning {
        kind: WarningKind::NoTripStatistics,
        channel: None,
        message: format!("no trip statistics: the spectral solution failed ({why})"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn three_significant_digits() {
        assert_eq!(three_digits(593.208), "593");
        assert_eq!(three_digits(2.583), "2.58");
        assert_eq!(three_digits(0.01234), "0.0123");
        assert_eq!(three_digits(3600.0), "3600");
        assert_eq!(three_digits(2.3e-5), "2.30e-5");
        assert_eq!(three_digits(0.0), "0");
    }
}
