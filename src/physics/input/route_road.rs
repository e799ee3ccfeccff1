//! A route's legs joined into one road for a time run (`docs/model.md` §18): each leg drives on
//! its own realisation at its own speed, and at each boundary the roughness and the speed change
//! over a transition zone centred on it, so that neither the road nor the speed jumps.
//!
//! - **The road** cross-fades with power-complementary weights, `cos θ` on the leg behind and
//!   `sin θ` on the leg ahead, `θ = (π/2)·(3f² − 2f³)` rising from 0 to π/2 as the fraction `f`
//!   of the zone goes from 0 to 1, with no kink at either end (`dθ/df = 0` there). Two
//!   independent roads of variances `σa²`, `σb²` then blend into one of variance
//!   `cos²θ·σa² + sin²θ·σb²`: the roughness moves monotonically from one to the other, with no
//!   dip in the middle (linear weights would halve the variance of two equal roads there).
//! - **The speed** changes at a constant acceleration, `v²` linear in distance, and never on
//!   the blend: the truck drives the change of road at the lower of the two speeds, as a
//!   driver does. Slowing down ends where the blend starts; speeding up starts where it ends.
//! - **The blend's length** is the longest wavelength either road has (`1/nmin`: a roughness
//!   is not defined over less), and the speed change's is what [`TRANSITION_ACCELERATION`]
//!   needs. Each zone takes at most half of either leg: the blend at most a quarter, the speed
//!   change the rest of that half (a harder acceleration, then, which the report gives).
//!
//! The truck's longitudinal acceleration itself (the pitch of braking and of pulling away) is
//! not modelled: the half-car has no longitudinal degree of freedom.

use serde::Serialize;

use crate::physics::error::ScenarioError;
use crate::physics::input::road::{Road, RoadProfile, RoadSample};
use crate::physics::scenario::Scenario;

/// The acceleration at which a route's truck changes speed between legs, m/s²: a loaded
/// heavy truck's typical pulling away and gentle braking.
pub const TRANSITION_ACCELERATION: f64 = 0.5;

/// One leg of a joined road.
#[derive(Clone, Debug)]
struct Stretch {
    /// Road coordinate where the leg starts, m.
    start: f64,
    /// Length, m.
    length: f64,
    /// Speed, m/s.
    speed: f64,
    /// The leg's road, driven from its own coordinate 0 at the leg's start.
    road: RoadProfile,
}

/// The zone around a boundary between two legs over which the road and the speed change.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Transition {
    /// Road coordinate of the boundary, m.
    pub at: f64,
    /// Length of the road's blend, centred on the boundary, m (0: the roads meet directly).
    pub length: f64,
    /// Speed before and after, m/s.
    pub speeds: (f64, f64),
    /// Where the speed change starts, m, and its length, m (0: no change).
    pub speed_change: (f64, f64),
}

impl Transition {
    /// Between a leg of `(band minimum cycles/m, speed m/s, length m)` ending at `at` and the
    /// next.
    fn between(at: f64, behind: (f64, f64, f64), ahead: (f64, f64, f64)) -> Self {
        let ((n_a, v_a, d_a), (n_b, v_b, d_b)) = (behind, ahead);
        let length = (1.0 / n_a.min(n_b)).min(0.25 * d_a.min(d_b));
        // The speed changes on the faster leg's side of the blend.
        let side = if v_b < v_a { d_a } else { d_b };
        let needed = (v_b * v_b - v_a * v_a).abs() / (2.0 * TRANSITION_ACCELERATION);
        let change = needed.min(0.5 * (side - length));
        let start = if v_b < v_a {
            at - 0.5 * length - change
        } else {
            at + 0.5 * length
        };
        Self {
            at,
            length,
            speeds: (v_a, v_b),
            speed_change: (start, change),
        }
    }

    /// Where the zone, blend and speed change together, starts and ends, m.
    pub fn span(&self) -> (f64, f64) {
        let (start, change) = self.speed_change;
        let (lo, hi) = (self.at - 0.5 * self.length, self.at + 0.5 * self.length);
        (lo.min(start), hi.max(start + change))
    }

    /// The constant acceleration of the speed change, m/s² (negative: braking).
    pub fn acceleration(&self) -> f64 {
        let (a, b) = self.speeds;
        let change = self.speed_change.1;
        if change > 0.0 {
            (b * b - a * a) / (2.0 * change)
        } else {
            0.0
        }
    }

    /// Time to drive through the zone, s: the blend at the lower speed, the speed change at
    /// the mean of the two (a constant acceleration).
    pub fn time(&self) -> f64 {
        let (a, b) = self.speeds;
        self.length / a.min(b) + 2.0 * self.speed_change.1 / (a + b)
    }

    /// How far into the blend `x` is, 0 to 1, or `None` outside it.
    fn blend_fraction(&self, x: f64) -> Option<f64> {
        let (lo, hi) = (self.at - 0.5 * self.length, self.at + 0.5 * self.length);
        (self.length > 0.0 && x > lo && x < hi).then(|| (x - lo) / self.length)
    }

    /// The speed at `x` inside the zone, m/s, or `None` outside it.
    fn speed_at(&self, x: f64) -> Option<f64> {
        let (lo, hi) = self.span();
        if x <= lo || x >= hi {
            return None;
        }
        let (a, b) = self.speeds;
        let (start, change) = self.speed_change;
        let f = if change > 0.0 {
            ((x - start) / change).clamp(0.0, 1.0)
        } else {
            f64::from(u8::from(x >= start))
        };
        Some((a * a + (b * b - a * a) * f).sqrt())
    }
}

/// A route's legs as one road, with its speed along it.
#[derive(Clone, Debug)]
pub struct RouteRoad {
    legs: Vec<Stretch>,
    transitions: Vec<Transition>,
}

impl RouteRoad {
    /// The road of `scenario`'s route (at least one leg). Each leg's road is its leg
    /// scenario's, realised over the leg's length ([`RoadProfile::generate`]: a leg longer than
    /// the longest grid repeats its road, as any run does), without the scenario's obstacle.
    pub fn new(scenario: &Scenario) -> Result<Self, ScenarioError> {
        let mut legs = Vec::with_capacity(scenario.route.len());
        for (i, leg) in scenario.route.iter().enumerate() {
            let mut s = scenario
                .leg_scenario(i)
                .ok_or_else(|| ScenarioError::Numerical(format!("route leg {i} is missing")))?;
            let speed = s.run.speed;
            let length = match (leg.distance, leg.duration) {
                (Some(d), _) => d,
                (None, Some(t)) => t * speed,
                (None, None) => {
                    return Err(ScenarioError::Inconsistent {
                        field: format!("route.{i}.distance"),
                        message: "a leg needs a distance (m) or a duration (s)".into(),
                    });
                }
            };
            s.road.obstacle = None;
            legs.push((RoadProfile::generate(&s.road, length), speed, length));
        }
        Ok(Self::from_legs(legs))
    }

    /// Joins legs given as `(road, speed m/s, length m)`, in order, from road coordinate 0.
    pub fn from_legs(legs: Vec<(RoadProfile, f64, f64)>) -> Self {
        let mut start = 0.0;
        let legs: Vec<Stretch> = legs
            .into_iter()
            .map(|(road, speed, length)| {
                let leg = Stretch {
                    start,
                    length,
                    speed,
                    road,
                };
                start += length;
                leg
            })
            .collect();
        let transitions = legs
            .windows(2)
            .map(|pair| {
                let leg = |l: &Stretch| (l.road.band().0, l.speed, l.length);
                Transition::between(pair[1].start, leg(&pair[0]), leg(&pair[1]))
            })
            .collect();
        Self { legs, transitions }
    }

    /// Number of legs.
    pub fn legs(&self) -> usize {
        self.legs.len()
    }

    /// Length of the whole route, m.
    pub fn length(&self) -> f64 {
        self.legs.last().map_or(0.0, |l| l.start + l.length)
    }

    /// Where leg `i` starts, m, and its length, m.
    pub fn leg_span(&self, i: usize) -> (f64, f64) {
        (self.legs[i].start, self.legs[i].length)
    }

    /// Leg `i`'s speed, m/s.
    pub fn leg_speed(&self, i: usize) -> f64 {
        self.legs[i].speed
    }

    /// Leg `i`'s own road.
    pub fn leg_road(&self, i: usize) -> &RoadProfile {
        &self.legs[i].road
    }

    /// The zones between the legs, in order.
    pub fn transitions(&self) -> &[Transition] {
        &self.transitions
    }

    /// The leg road coordinate `x` (m) lies on: before the start the first, past the end the
    /// last.
    pub fn leg_at(&self, x: f64) -> usize {
        self.legs[1..].partition_point(|l| l.start <= x)
    }

    /// The part of the route `x` is on: `2·i` on leg `i` outside the zones, `2·b + 1` inside
    /// the zone of boundary `b` (between legs `b` and `b + 1`).
    pub fn part_at(&self, x: f64) -> usize {
        match self.transition_at(x) {
            Some(b) => 2 * b + 1,
            None => 2 * self.leg_at(x),
        }
    }

    /// The zone `x` is inside (blend or speed change), by its boundary.
    fn transition_at(&self, x: f64) -> Option<usize> {
        let i = self.leg_at(x);
        // The zone of the boundary at leg i's start, or of the one at its end.
        [i.checked_sub(1), Some(i)]
            .into_iter()
            .flatten()
            .find(|&b| {
                self.transitions.get(b).is_some_and(|t| {
                    let (lo, hi) = t.span();
                    x > lo && x < hi
                })
            })
    }

    /// The truck's speed at road coordinate `x`, m/s.
    pub fn speed_at(&self, x: f64) -> f64 {
        self.transition_at(x)
            .and_then(|b| self.transitions[b].speed_at(x))
            .unwrap_or_else(|| self.legs[self.leg_at(x)].speed)
    }

    /// Time to drive the whole route, s: each leg at its speed, each zone as
    /// [`Transition::time`] says.
    pub fn duration(&self) -> f64 {
        let legs: f64 = self.legs.iter().map(|l| l.length / l.speed).sum();
        // Each zone's time less the time its span would take at the legs' own speeds.
        let zones: f64 = self
            .transitions
            .iter()
            .map(|t| {
                let (lo, hi) = t.span();
                t.time() - (t.at - lo) / t.speeds.0 - (hi - t.at) / t.speeds.1
            })
            .sum();
        legs + zones
    }

    /// Leg `i`'s road under a tyre at route coordinate `x`.
    #[inline(always)]
    fn leg_sample(&self, i: usize, x: f64, contact_length: f64) -> RoadSample {
        let leg = &self.legs[i];
        leg.road.under_tyre(x - leg.start, contact_length)
    }
}

impl Road for RouteRoad {
    /// Outside the zones, the leg's own road at the leg's own coordinate. Inside one, the
    /// cross-fade of the two legs' roads (each already averaged over the footprint: exact but
    /// for the weights' change across a footprint, a part in `contact_length / length`).
    fn under_tyre(&self, x: f64, contact_length: f64) -> RoadSample {
        let Some((b, f)) = self
            .transition_at(x)
            .and_then(|b| Some((b, self.transitions[b].blend_fraction(x)?)))
        else {
            return self.leg_sample(self.leg_at(x), x, contact_length);
        };
        let (behind, ahead) = (
            self.leg_sample(b, x, contact_length),
            self.leg_sample(b + 1, x, contact_length),
        );
        let half_pi = std::f64::consts::FRAC_PI_2;
        let theta = half_pi * f * f * (3.0 - 2.0 * f);
        let rate = half_pi * 6.0 * f * (1.0 - f) / self.transitions[b].length;
        let (sin, cos) = theta.sin_cos();
        RoadSample {
            height: cos * behind.height + sin * ahead.height,
            slope: cos * behind.slope
                + sin * ahead.slope
                + rate * (cos * ahead.height - sin * behind.height),
        }
    }
}
