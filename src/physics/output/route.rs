//! The trip answers of a route, summed over its legs exactly (`docs/model.md` §18): each leg is
//! the scenario on its road at its speed for its distance or duration, with its own spectral
//! trip report; across legs, expected crossings add (rate × time), fatigue damage adds
//! (Miner), the chance of at least one crossing is `1 − Π(1 − Pᵢ)`, and the route's largest
//! value has the product of the legs' distributions.

use serde::Serialize;

use super::channels::Channel;
use super::fatigue::Damage;
use super::model::Model;
use super::report::spectral_report_of;
use super::trip::{EULER_GAMMA, TripChannel, TripReport};
use crate::physics::error::ScenarioError;
use crate::physics::model::Structure;
use crate::physics::scenario::Scenario;
use crate::physics::solve::spectral::SpectralSolver;

/// One leg's answers.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RouteLeg {
    /// Its name (`leg N` unless named).
    pub name: String,
    /// Speed, m/s.
    pub speed: f64,
    /// Its road in words (`grade C`, `profile FILE`).
    pub road: String,
    /// The leg's trip report (its duration and distance are the leg's).
    pub trip: TripReport,
}

/// A count of events over the route: per leg and in all.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RouteCrossings {
    /// The level crossed (the dynamic level, as each leg's), in the channel's SI unit.
    pub level: f64,
    /// Expected number over the route, `Σ rateᵢ·Tᵢ`.
    pub expected: f64,
    /// Chance of at least one over the route, `1 − Π(1 − Pᵢ)`.
    pub probability: f64,
    /// Each leg's share of the expected number (of the chance's exponent), summing to 1.
    pub shares: Vec<f64>,
}

/// A channel's answers over the whole route.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RouteChannel {
    /// Channel id.
    pub id: String,
    /// SI unit.
    pub unit: &'static str,
    /// Expected largest dynamic value over the route, from the product of the legs' peak
    /// distributions.
    pub expected_peak: Option<f64>,
    /// Its standard deviation.
    pub peak_spread: Option<f64>,
    /// The leg most likely to hold the route's largest value (largest share of the crossings
    /// of the expected peak).
    pub peak_leg: Option<usize>,
    /// Expected largest total value, `|static| + expected peak`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub expected_peak_total: Option<f64>,
    /// The critical event (slack, lift-off, over limit).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub critical_event: Option<&'static str>,
    /// Its crossings over the route.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub critical: Option<RouteCrossings>,
    /// The user's thresholds on this channel over the route.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub thresholds: Vec<RouteCrossings>,
    /// Fatigue damage over the route (Miner's sum of the legs').
    #[serde(skip_serializing_if = "Option::is_none")]
    pub damage: Option<RouteDamage>,
}

/// Fatigue damage over the route.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RouteDamage {
    /// Dirlik's damage, summed over the legs.
    pub dirlik: f64,
    /// The narrow-band damage, summed over the legs.
    pub narrow_band: f64,
    /// Each leg's share of Dirlik's damage.
    pub shares: Vec<f64>,
}

/// The answers of a route.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RouteReport {
    /// Duration of the whole route, s.
    pub duration: f64,
    /// Its length, m.
    pub distance: f64,
    /// Each leg, in order.
    pub legs: Vec<RouteLeg>,
    /// Every channel over the route, in report order.
    pub channels: Vec<RouteChannel>,
}

impl RouteReport {
    /// The channel of id `id`.
    pub fn by_id(&self, id: &str) -> Option<&RouteChannel> {
        self.channels.iter().find(|c| c.id == id)
    }
}

/// The route of `scenario` (its `route`, which must have at least one leg).
pub fn route_report(scenario: &Scenario) -> Result<RouteReport, ScenarioError> {
    route_report_of(scenario, &|_| true)
}

/// As [`route_report`] for the channels `keep` accepts only (see [`spectral_report_of`]).
pub fn route_report_of(
    scenario: &Scenario,
    keep: &(dyn Fn(&Channel) -> bool + Sync),
) -> Result<RouteReport, ScenarioError> {
    scenario.validate_route()?;
    // A leg changes only the road input (road and speed): the structure and its complex modes
    // are built once for the route.
    let structure = Structure::new(scenario)?;
    let solver = SpectralSolver::new(&structure)?;
    let leg = |i: usize| -> Result<RouteLeg, ScenarioError> {
        let s = scenario
            .leg_scenario(i)
            .ok_or_else(|| ScenarioError::Numerical(format!("route leg {i} is missing")))?;
        let model = Model::with_structure(&s, structure.clone())?;
        let report = spectral_report_of(&model, &solver, keep)?;
        let trip = report.trip.ok_or_else(|| {
            ScenarioError::Numerical(format!("route.{i}: the spectral trip statistics failed"))
        })?;
        Ok(RouteLeg {
            name: scenario.route[i].label(i),
            speed: s.run.speed,
            road: s.road.label(),
            trip,
        })
    };
    // The legs are independent: natively they run side by side (the same numbers).
    #[cfg(not(target_arch = "wasm32"))]
    let legs: Vec<RouteLeg> = {
        use rayon::prelude::*;
        (0..scenario.route.len())
            .into_par_iter()
            .map(leg)
            .collect::<Result<_, _>>()?
    };
    #[cfg(target_arch = "wasm32")]
    let legs: Vec<RouteLeg> = (0..scenario.route.len())
        .map(leg)
        .collect::<Result<_, _>>()?;
    Ok(combine(legs))
}

/// The route of legs already computed.
pub fn combine(legs: Vec<RouteLeg>) -> RouteReport {
    let channels = (0..legs[0].trip.channels.len())
        .map(|c| {
            let of: Vec<&TripChannel> = legs.iter().map(|l| &l.trip.channels[c]).collect();
            route_channel(&of, &legs)
        })
        .collect();
    RouteReport {
        duration: legs.iter().map(|l| l.trip.duration).sum(),
        distance: legs.iter().map(|l| l.trip.distance).sum(),
        legs,
        channels,
    }
}

fn route_channel(of: &[&TripChannel], legs: &[RouteLeg]) -> RouteChannel {
    let first = of[0];
    // One leg is today's trip: its own numbers, bit for bit.
    let (expected_peak, peak_spread, peak_leg) = if of.len() == 1 {
        (first.expected_peak, first.peak_spread, Some(0))
    } else {
        let crossings: Vec<(f64, f64)> = of
            .iter()
            .zip(legs)
            .map(|(c, l)| (c.zero_upcrossing_rate * l.trip.duration, c.rms))
            .collect();
        match route_peak(&crossings) {
            Some((mean, spread)) => {
                let leg = crossings
                    .iter()
                    .map(|&(n, s)| expected_crossings(n, s, mean))
                    .enumerate()
                    .max_by(|a, b| a.1.total_cmp(&b.1))
                    .map(|(i, _)| i);
                (Some(mean), Some(spread), leg)
            }
            None => (None, None, None),
        }
    };
    let critical = first.critical.as_ref().map(|c| {
        let counts: Vec<(f64, f64)> = of
            .iter()
            .map(|t| {
                t.critical
                    .as_ref()
                    .map_or((0.0, 0.0), |x| (x.expected_in_trip, x.probability_in_trip))
            })
            .collect();
        crossings(c.level, &counts)
    });
    let thresholds = first
        .thresholds
        .iter()
        .enumerate()
        .map(|(k, t)| {
            let counts: Vec<(f64, f64)> = of
                .iter()
                .map(|c| {
                    c.thresholds
                        .get(k)
                        .map_or((0.0, 0.0), |x| (x.expected_in_trip, x.probability_in_trip))
                })
                .collect();
            crossings(t.level, &counts)
        })
        .collect();
    let damage = first.damage.as_ref().map(|_| {
        let each: Vec<Damage> = of.iter().filter_map(|c| c.damage).collect();
        let dirlik: f64 = each.iter().map(|d| d.dirlik_trip).sum();
        RouteDamage {
            dirlik,
            narrow_band: each.iter().map(|d| d.narrow_band_trip).sum(),
            shares: each
                .iter()
                .map(|d| {
                    if dirlik > 0.0 {
                        d.dirlik_trip / dirlik
                    } else {
                        0.0
                    }
                })
                .collect(),
        }
    });
    RouteChannel {
        id: first.id.clone(),
        unit: first.unit,
        expected_peak,
        peak_spread,
        peak_leg,
        expected_peak_total: first
            .static_value
            .zip(expected_peak)
            .map(|(s, p)| s.abs() + p),
        critical_event: first.critical_event,
        critical,
        thresholds,
        damage,
    }
}

/// Events over the route from each leg's `(expected number, chance of at least one)`: the
/// numbers add; the chance of none is the product of the legs' (for one leg, its own).
fn crossings(level: f64, counts: &[(f64, f64)]) -> RouteCrossings {
    let expected: f64 = counts.iter().map(|c| c.0).sum();
    let probability = if counts.len() == 1 {
        counts[0].1
    } else {
        1.0 - counts.iter().map(|c| 1.0 - c.1).product::<f64>()
    };
    RouteCrossings {
        level,
        expected,
        probability,
        shares: counts
            .iter()
            .map(|c| if expected > 0.0 { c.0 / expected } else { 0.0 })
            .collect(),
    }
}

/// Expected up-crossings of `level` by a leg of `n` zero up-crossings and RMS `sigma`.
fn expected_crossings(n: f64, sigma: f64, level: f64) -> f64 {
    if sigma > 0.0 {
        n * (-level * level / (2.0 * sigma * sigma)).exp()
    } else {
        0.0
    }
}

/// The mean and standard deviation of the largest value over legs of `(n, σ)`: zero
/// up-crossings and RMS each. With Rice's crossings as Poisson arrivals the route's largest
/// value `X` has `P(X ≤ x) = exp(−g(x))`, `g(x) = Σ nᵢ·exp(−x²/2σᵢ²)`, the product of the legs'.
/// Davenport's step, generalised: `ln g` is linearised about `x0` where `g(x0) = 1`, so `X` is
/// Gumbel with mode `x0` and scale `1/a`, `a = −g'(x0)`: mean `x0 + γ/a`, spread
/// `π/(a·√6)`. For one leg this is Davenport's `√(2 ln n) + γ/√(2 ln n)` exactly.
pub fn route_peak(legs: &[(f64, f64)]) -> Option<(f64, f64)> {
    let total: f64 = legs.iter().map(|l| l.0).sum();
    let sigma_max = legs.iter().map(|l| l.1).fold(0.0, f64::max);
    if !(total > 1.0 && total.is_finite()) || sigma_max <= 0.0 {
        return None;
    }
    let g = |x: f64| -> (f64, f64) {
        legs.iter().fold((0.0, 0.0), |(v, d), &(n, s)| {
            let e = expected_crossings(n, s, x);
            let slope = if s > 0.0 { -e * x / (s * s) } else { 0.0 };
            (v + e, d + slope)
        })
    };
    // Newton on ln g(x) = 0 from the largest leg's Davenport mode; ln g is concave in x² and
    // falls monotonically, so it converges from above or below in a few steps.
    let mut x = sigma_max * (2.0 * total.ln()).sqrt();
    for _ in 0..100 {
        let (v, d) = g(x);
        if v <= 0.0 || d >= 0.0 {
            return None;
        }
        let step = v.ln() / (d / v);
        x -= step;
        if step.abs() <= 1e-14 * x.abs() {
            break;
        }
    }
    let (v, d) = g(x);
    let a = -d / v;
    (a > 0.0 && a.is_finite()).then(|| {
        (
            x + EULER_GAMMA / a,
            std::f64::consts::PI / (a * 6f64.sqrt()),
        )
    })
}
