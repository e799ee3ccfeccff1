//! Warnings where the linear model, or a time run's statistics, stop holding: a brace or tyre
//! that changes sign more than once per hour of the trip or whose dynamic RMS exceeds a third of
//! its static load (the linear model assumes it holds), a Newmark record shorter than one road
//! period (its RMS is biased) or than the slowest mode's settling time. Both methods carry
//! them, in [`super::report::Report::warnings`] and so in the JSON and the app.

use serde::Serialize;

use super::channels::{Channel, Location};
use super::trip::TripReport;
use crate::physics::model::contacts::place_name;
use crate::physics::scenario::Scenario;
use crate::physics::solve::integrator::Separation;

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
    /// The road is a measured profile: which PSD the spectral answers use.
    MeasuredRoad,
    /// A time run is longer than its measured profile, which repeats.
    ProfileRepeats,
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

/// `x` to three significant digits, plainly from 0.001 to 1e9 (thousands grouped with commas:
/// `23,900`) and in e-notation beyond.
pub fn three_digits(x: f64) -> String {
    let a = x.abs();
    if a == 0.0 || !a.is_finite() {
        return format!("{x}");
    }
    if !(1e-3..1e9).contains(&a) {
        return format!("{x:.2e}");
    }
    let magnitude = a.log10().floor() as i32;
    if magnitude < 3 {
        let decimals = (2 - magnitude).max(0) as usize;
        return format!("{x:.decimals$}");
    }
    let unit = 10f64.powi(magnitude - 2);
    let rounded = ((a / unit).round() * unit) as u64;
    let sign = if x < 0.0 { "-" } else { "" };
    format!("{sign}{}", grouped(rounded))
}

/// `n` with its thousands grouped by commas: `23,904`.
fn grouped(n: u64) -> String {
    let digits = n.to_string();
    let mut out = String::with_capacity(digits.len() + digits.len() / 3);
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push(',');
        }
        out.push(c);
    }
    out
}

/// How many times, in words: `once`, `twice`, `24 times`, `1,204 times`.
pub fn count_text(n: u64) -> String {
    match n {
        1 => "once".to_owned(),
        2 => "twice".to_owned(),
        n => format!("{} times", grouped(n)),
    }
}

/// A share of the time: `3 %`, `0.4 %`, `under 0.1 %`.
fn share_text(share: f64) -> String {
    let percent = 100.0 * share;
    if percent >= 1.0 {
        format!("{percent:.0} %")
    } else if percent >= 0.1 {
        format!("{percent:.1} %")
    } else {
        "under 0.1 %".to_owned()
    }
}

/// A stretch of time: `4.2 s`, `36 s`, `3 min`.
fn seconds_text(seconds: f64) -> String {
    if seconds < 10.0 {
        format!("{seconds:.1} s")
    } else if seconds < 120.0 {
        format!("{seconds:.0} s")
    } else {
        format!("{:.0} min", seconds / 60.0)
    }
}

/// The phrases of one kind of contact (tyres or braces, front first) given each one's `(times,
/// steps)`: `phrase(first, place, times, share)` for those that separated at all.
fn kind_phrases<'a>(
    counts: impl ExactSizeIterator<Item = (&'a u64, &'a u64)>,
    share: impl Fn(u64) -> String,
    phrase: impl Fn(bool, &str, &str, &str) -> String,
) -> Vec<String> {
    let count = counts.len();
    counts
        .enumerate()
        .filter(|(_, (times, _))| **times > 0)
        .enumerate()
        .map(|(k, (i, (&times, &steps)))| {
            phrase(
                k == 0,
                &place_name(i, count),
                &count_text(times),
                &share(steps),
            )
        })
        .collect()
}

/// What the tyres and braces did in the last `seconds` of a time run with step `time_step` s,
/// in plain words: how many times each left the road or went slack and for what share of the
/// time, those that never did left out; `None` when none did. `separating`: the run lets the
/// contacts open (the beam lifts off a brace), else it holds them (a brace goes slack, which
/// the linear model does not follow).
pub fn separation_summary(
    separation: &Separation,
    seconds: f64,
    time_step: f64,
    separating: bool,
) -> Option<String> {
    let share = |steps: u64| share_text(steps as f64 * time_step / seconds.max(time_step));
    // The first of a kind in full ("the front brace went slack twice (3 %)"), the others of
    // that kind short ("the rear brace 3 times (0.4 %)").
    let braces = separation
        .brace_slack_episodes
        .iter()
        .zip(&separation.brace_tension_steps);
    let mut phrases = kind_phrases(braces, share, |first, place, times, share| {
        match (first, separating) {
            (true, true) => format!("the beam lifted off the {place} brace {times} ({share})"),
            (true, false) => format!("the {place} brace went slack {times} ({share})"),
            (false, _) => format!("the {place} brace {times} ({share})"),
        }
    });
    let tyres = separation
        .tyre_loss_episodes
        .iter()
        .zip(&separation.tyre_loss_steps);
    phrases.extend(kind_phrases(tyres, share, |first, place, times, share| {
        if first {
            format!("the {place} tyre left the road {times} ({share})")
        } else {
            format!("the {place} tyre {times} ({share})")
        }
    }));
    if phrases.is_empty() {
        return None;
    }
    // The share is said to be of the time once, in the first phrase.
    if let Some(first) = phrases.first_mut()
        && let Some(at) = first.rfind(')')
        && !first.contains("of the time")
    {
        first.insert_str(at, " of the time");
    }
    let list = match phrases.split_last() {
        Some((last, rest)) if !rest.is_empty() => format!("{} and {last}", rest.join(", ")),
        _ => phrases.concat(),
    };
    Some(format!("in the last {}, {list}", seconds_text(seconds)))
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
            Location::Brace(_) | Location::Axle(_) | Location::Strap(_) | Location::Hitch(_)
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
            Location::Hitch(_) => (
                "lifts off",
                "the trailer would have to pull its coupling down",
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
                    "{} {event} about {} times an hour{} (Rice's rate for its static load of {} \
                     N and RMS {} N): {what}, and the linear model does not follow it",
                    name_of(c),
                    three_digits(crossing.per_hour()),
                    trip.map_or(String::new(), |t| in_the_trip(crossing.expected_in_trip, t)),
                    three_digits(static_load),
                    three_digits(t.rms),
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

/// ", about 1,200 in the 3 h trip" for a trip other than an hour long; empty for an hour (the
/// count would repeat the rate).
fn in_the_trip(expected: f64, trip: &TripReport) -> String {
    if (trip.duration - 3600.0).abs() < 1.0 {
        return String::new();
    }
    // 2 h, not 2.00 h.
    let trimmed = |x: f64| {
        let s = three_digits(x);
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_owned()
        } else {
            s
        }
    };
    let length = if trip.duration >= 3600.0 {
        format!("{} h", trimmed(trip.duration / 3600.0))
    } else {
        format!("{} min", trimmed(trip.duration / 60.0))
    };
    format!(", about {} in the {length} trip", three_digits(expected))
}

/// Which PSD the spectral answers use when the road is a measured profile (none for a
/// synthetic road).
pub fn measured_road_note(scenario: &Scenario) -> Option<Warning> {
    let profile = scenario.road.profile.as_ref()?;
    Some(Warning {
        kind: WarningKind::MeasuredRoad,
        channel: None,
        message: format!(
            "the road is the measured profile {:?}: the spectral answers use its Welch PSD \
             (Hann window, 50 % overlap) averaged in third-octave bands, not ISO 8608's line; \
             time runs drive on the profile itself, band-limited to {}..{} cycles/m",
            profile.name(),
            scenario.road.band_min,
            scenario.road.band_max
        ),
    })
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
    if let Some(profile) = &scenario.road.profile {
        let driven = run.speed * (run.warm_up + run.duration);
        if driven > road_period * (1.0 + 1e-9) {
            out.push(Warning {
                kind: WarningKind::ProfileRepeats,
                channel: None,
                message: format!(
                    "the run drives {driven:.0} m (warm-up and record) on the measured profile \
                     {:?}, which is {road_period:.0} m long: it repeats {:.1} times, joined end to \
                     start",
                    profile.name(),
                    driven / road_period
                ),
            });
        }
    }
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
        assert_eq!(three_digits(3600.0), "3,600");
        assert_eq!(three_digits(23904.0), "23,900");
        assert_eq!(three_digits(-15384.29), "-15,400");
        assert_eq!(three_digits(2.3e-5), "2.30e-5");
        assert_eq!(three_digits(0.0), "0");
    }

    #[test]
    fn counts_and_shares_in_words() {
        assert_eq!(count_text(1), "once");
        assert_eq!(count_text(2), "twice");
        assert_eq!(count_text(1204), "1,204 times");
        assert_eq!(share_text(0.03), "3 %");
        assert_eq!(share_text(0.004), "0.4 %");
        assert_eq!(share_text(1e-5), "under 0.1 %");
    }
}
