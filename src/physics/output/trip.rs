//! What a whole trip does to the package: from the spectral moments of every channel, the
//! mean rate at which it crosses zero and the level that matters (Rice), the expected largest
//! value over the trip and its spread (Davenport), the chance that it passes a user's threshold,
//! and the irregularity factors that say how far a narrow-band reading is stretched.
//!
//! Every formula assumes what the spectral solution gives: a stationary, zero-mean Gaussian
//! response of the linear model on an unending ISO 8608 road (`docs/model.md`, "Trip
//! statistics", with the sources). Plain functions of the moments, then [`trip_report`] applies
//! them to each channel of a report.

use std::f64::consts::PI;

use serde::Serialize;

use super::channels::{Channel, Location, Quantity};
use crate::physics::scenario::Scenario;
use crate::physics::solve::spectral::SpectralMoments;

/// The Euler–Mascheroni constant `γ` of Davenport's mean peak factor.
pub const EULER_GAMMA: f64 = 0.577_215_664_901_532_9;

/// Seconds in an hour: rates are shown per hour.
pub const HOUR: f64 = 3600.0;

/// Rice's mean rate of up-crossings of zero, `ν0 = (1/2π)·√(m2/m0)`, Hz (0 for a channel that
/// does not move).
pub fn zero_upcrossing_rate(m: &SpectralMoments) -> f64 {
    if m.m0 > 0.0 && m.m2 > 0.0 {
        (m.m2 / m.m0).sqrt() / (2.0 * PI)
    } else {
        0.0
    }
}

/// Rice's mean rate of up-crossings of `level` (and, the process being symmetric, of
/// down-crossings of `−level`), `ν0·exp(−level²/(2·m0))`, Hz.
pub fn level_upcrossing_rate(m: &SpectralMoments, level: f64) -> f64 {
    let nu0 = zero_upcrossing_rate(m);
    if nu0 == 0.0 {
        return 0.0;
    }
    nu0 * (-level * level / (2.0 * m.m0)).exp()
}

/// The irregularity factor `α2 = m2/√(m0·m4)`: the ratio of zero up-crossings to peaks (1 for
/// a narrow-band process, towards 0 for a broad-band one); 0 for a channel that does not move.
pub fn irregularity_factor(m: &SpectralMoments) -> f64 {
    let d = (m.m0 * m.m4).sqrt();
    if d > 0.0 { m.m2 / d } else { 0.0 }
}

/// The bandwidth factor `α1 = m1/√(m0·m2)` (Vanmarcke's `q = √(1 − α1²)`); 0 for a channel that
/// does not move.
pub fn alpha1(m: &SpectralMoments) -> f64 {
    let d = (m.m0 * m.m2).sqrt();
    if d > 0.0 { m.m1 / d } else { 0.0 }
}

/// Davenport's (1964) peak factor for `n = ν0·T` mean zero up-crossings: the mean and the
/// standard deviation of the largest value over `T`, in units of the RMS,
/// `√(2 ln n) + γ/√(2 ln n)` and `(π/√6)/√(2 ln n)`. `None` when `n ≤ 1`, where the asymptotic
/// form has no meaning (it is good from a few tens of crossings on).
pub fn davenport_peak_factor(n: f64) -> Option<(f64, f64)> {
    if !(n > 1.0 && n.is_finite()) {
        return None;
    }
    let r = (2.0 * n.ln()).sqrt();
    Some((r + EULER_GAMMA / r, PI / 6f64.sqrt() / r))
}

/// The chance of at least one event in `duration` s for events at mean `rate` (Hz), counted as
/// Poisson arrivals: `1 − exp(−rate·T)`.
pub fn poisson_exceedance(rate: f64, duration: f64) -> f64 {
    -(-rate * duration).exp_m1()
}

/// The crossings of one level during the trip.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Crossing {
    /// The level of the channel's dynamic value, in its SI unit.
    pub level: f64,
    /// Mean rate of crossings (up-crossings of a positive level, down-crossings of a negative
    /// one), Hz.
    pub rate: f64,
    /// Expected number during the trip, `rate·T`.
    pub expected_in_trip: f64,
    /// Chance of at least one during the trip, `1 − exp(−rate·T)`; for a threshold, the chance
    /// that the trip's largest value passes it.
    pub probability_in_trip: f64,
}

impl Crossing {
    fn new(m: &SpectralMoments, level: f64, duration: f64) -> Self {
        let rate = level_upcrossing_rate(m, level);
        Self {
            level,
            rate,
            expected_in_trip: rate * duration,
            probability_in_trip: poisson_exceedance(rate, duration),
        }
    }

    /// Mean crossings per hour.
    pub fn per_hour(&self) -> f64 {
        self.rate * HOUR
    }
}

/// The trip statistics of one channel.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TripChannel {
    /// Channel id, e.g. `p2.moment`.
    pub id: String,
    /// What it measures.
    pub quantity: Quantity,
    /// Where.
    pub location: Location,
    /// SI unit of the channel.
    pub unit: &'static str,
    /// RMS of the dynamic part, `√m0` (the stationary value of the spectral report).
    pub rms: f64,
    /// Its spectral moments.
    pub moments: SpectralMoments,
    /// Mean rate of zero up-crossings `ν0`, Hz.
    pub zero_upcrossing_rate: f64,
    /// Bandwidth factor `α1 = m1/√(m0·m2)`.
    pub alpha1: f64,
    /// Irregularity factor `α2 = m2/√(m0·m4)`.
    pub alpha2: f64,
    /// Expected largest dynamic value over the trip (Davenport), in the channel's unit; the
    /// largest in one direction (the response is symmetric, so either).
    pub expected_peak: Option<f64>,
    /// Standard deviation of that largest value.
    pub peak_spread: Option<f64>,
    /// For a brace or a tyre, the event that its total force changes sign (`"slack"`: a brace in
    /// tension, `"lift-off"`: a tyre off the road).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub critical_event: Option<&'static str>,
    /// Its crossings: of the dynamic level `−static`, where the total changes sign.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub critical: Option<Crossing>,
    /// Crossings of the user's thresholds on this channel (`trip.thresholds`).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub thresholds: Vec<Crossing>,
}

/// The trip statistics of every channel of a report.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TripReport {
    /// Length of the trip, s.
    pub duration: f64,
    /// Length of the trip on the road, m.
    pub distance: f64,
    /// Largest estimated relative error of the spectral moments `m1`, `m2`, `m4`. Not in the
    /// JSON: an error estimate is a difference of nearly equal sums, and its last digits differ
    /// between native and WebAssembly builds by more than the browser test's 1e-6.
    #[serde(skip_serializing)]
    pub moments_relative_error: f64,
    /// Every channel, in report order.
    pub channels: Vec<TripChannel>,
}

impl TripReport {
    /// The channel of id `id`.
    pub fn by_id(&self, id: &str) -> Option<&TripChannel> {
        self.channels.iter().find(|c| c.id == id)
    }
}

/// The event of a brace's or a tyre's total force changing sign.
fn critical_event(quantity: Quantity) -> Option<&'static str> {
    match quantity {
        Quantity::BraceForce => Some("slack"),
        Quantity::TyreForce => Some("lift-off"),
        _ => None,
    }
}

/// The trip statistics of one channel with moments `m` over `duration` s; `static_value` the
/// static load a brace or tyre force rides on, `thresholds` the user's levels.
pub fn trip_channel(
    channel: &Channel,
    static_value: Option<f64>,
    m: &SpectralMoments,
    duration: f64,
    thresholds: &[f64],
) -> TripChannel {
    let nu0 = zero_upcrossing_rate(m);
    let sigma = m.m0.max(0.0).sqrt();
    let peak = if sigma > 0.0 {
        davenport_peak_factor(nu0 * duration)
    } else {
        Some((0.0, 0.0))
    };
    let event = critical_event(channel.quantity);
    let critical = match (event, static_value) {
        (Some(_), Some(s)) => Some(Crossing::new(m, -s, duration)),
        _ => None,
    };
    TripChannel {
        id: channel.id.clone(),
        quantity: channel.quantity,
        location: channel.location,
        unit: channel.unit(),
        rms: sigma,
        moments: *m,
        zero_upcrossing_rate: nu0,
        alpha1: alpha1(m),
        alpha2: irregularity_factor(m),
        expected_peak: peak.map(|(mean, _)| mean * sigma),
        peak_spread: peak.map(|(_, sd)| sd * sigma),
        critical_event: event,
        critical,
        thresholds: thresholds
            .iter()
            .map(|&a| Crossing::new(m, a, duration))
            .collect(),
    }
}

/// The trip of `scenario` for `channels` with their static values (a brace's or tyre's static
/// load, else `None`) and their spectral moments, all in the same order;
/// `moments_relative_error` the moment stage's estimated error.
pub fn trip_report(
    scenario: &Scenario,
    channels: &[Channel],
    static_values: &[Option<f64>],
    moments: &[SpectralMoments],
    moments_relative_error: f64,
) -> TripReport {
    let duration = scenario.trip_duration();
    let channels = channels
        .iter()
        .zip(static_values)
        .zip(moments)
        .map(|((c, &static_value), m)| {
            let levels: Vec<f64> = scenario
                .trip
                .thresholds
                .iter()
                .filter(|t| t.channel == c.id)
                .map(|t| t.level)
                .collect();
            trip_channel(c, static_value, m, duration, &levels)
        })
        .collect();
    TripReport {
        duration,
        distance: scenario.trip_distance(),
        moments_relative_error,
        channels,
    }
}

/// The bending-moment channel with the largest expected trip peak, if any.
pub fn largest_expected_moment(trip: &TripReport) -> Option<&TripChannel> {
    trip.channels
        .iter()
        .filter(|c| c.quantity == Quantity::BendingMoment)
        .max_by(|a, b| {
            a.expected_peak
                .unwrap_or(0.0)
                .total_cmp(&b.expected_peak.unwrap_or(0.0))
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A narrow band at `f0` Hz: `m_k = σ²·ω0^k`, so `ν0 = f0`, `α1 = α2 = 1`.
    #[test]
    fn a_narrow_band_crosses_zero_at_its_frequency() {
        let w = 2.0 * PI * 3.0;
        let m = SpectralMoments {
            m0: 4.0,
            m1: 4.0 * w,
            m2: 4.0 * w * w,
            m4: 4.0 * w.powi(4),
        };
        assert!((zero_upcrossing_rate(&m) - 3.0).abs() < 1e-12);
        assert!((alpha1(&m) - 1.0).abs() < 1e-12 && (irregularity_factor(&m) - 1.0).abs() < 1e-12);
        // Level 2σ: exp(−2).
        let r = level_upcrossing_rate(&m, 4.0);
        assert!((r - 3.0 * (-2.0f64).exp()).abs() < 1e-12);
        assert_eq!(zero_upcrossing_rate(&SpectralMoments::default()), 0.0);
    }

    /// ν0·T = e^8: √(2 ln n) = 4, mean 4 + γ/4, spread π/(4√6).
    #[test]
    fn davenport_at_a_round_number() {
        let Some((mean, sd)) = davenport_peak_factor(8f64.exp()) else {
            panic!("no peak factor at ν0T = e^8");
        };
        assert!((mean - (4.0 + EULER_GAMMA / 4.0)).abs() < 1e-12);
        assert!((sd - PI / (4.0 * 6f64.sqrt())).abs() < 1e-12);
        assert!(davenport_peak_factor(1.0).is_none());
        assert!((poisson_exceedance(1e-3, 1000.0) - (1.0 - (-1.0f64).exp())).abs() < 1e-15);
    }
}
