//! Playing a route in the app: the live run drives one leg at a time (the leg's road and
//! speed: its scenario, [`Scenario::leg_scenario`]) for [`LEG_PLAY_SECONDS`] of simulated time
//! or the leg's own time if shorter, then moves on to the next, round and round. The readouts
//! are the current leg's exact values; the route's totals come from the route report, kept
//! until the route or the structure changes.
//!
//! A change of leg is an edit of the road input, as a slider's is: the road and the speed change
//! at once under the truck and its motion carries on. The command line's time run
//! (`beamride trip --route --time-run`) drives the legs on one continuous road instead.

use std::borrow::Cow;

use crate::physics::{RouteReport, Scenario, route_report};

/// Simulated seconds the app plays of each leg before it moves to the next.
pub const LEG_PLAY_SECONDS: f64 = 20.0;

/// Which leg plays, since when, and the route's totals.
#[derive(Debug, Default)]
pub struct RoutePlayer {
    current: usize,
    /// Simulated time the current leg started playing at, s (none: at the next frame).
    entered_at: Option<f64>,
    /// The route report and the scenario it is of (the route's legs and the structure).
    report: Option<(Scenario, Result<RouteReport, String>)>,
}

impl RoutePlayer {
    /// The leg playing, from 0 (0 without a route).
    pub fn current(&self, s: &Scenario) -> usize {
        self.current.min(s.route.len().saturating_sub(1))
    }

    /// The scenario the live run drives: `s` itself without a route, else its current leg's.
    pub fn effective<'a>(&self, s: &'a Scenario) -> Cow<'a, Scenario> {
        if s.route.is_empty() {
            return Cow::Borrowed(s);
        }
        s.leg_scenario(self.current(s))
            .map_or(Cow::Borrowed(s), Cow::Owned)
    }

    /// Plays leg `i` from now.
    pub fn jump(&mut self, i: usize) {
        self.current = i;
        self.entered_at = None;
    }

    /// Seconds of leg `i` the app plays: [`LEG_PLAY_SECONDS`], or the leg's own time if
    /// shorter.
    pub fn play_seconds(s: &Scenario, i: usize) -> f64 {
        s.leg_scenario(i).map_or(LEG_PLAY_SECONDS, |leg| {
            leg.trip_duration().min(LEG_PLAY_SECONDS)
        })
    }

    /// How far the current leg has played, 0 to 1, at simulated time `now` (s).
    pub fn progress(&self, s: &Scenario, now: f64) -> f64 {
        let Some(start) = self.entered_at else {
            return 0.0;
        };
        ((now - start) / Self::play_seconds(s, self.current(s))).clamp(0.0, 1.0)
    }

    /// Moves on to the next leg once the current one has played; `now` is the simulated time
    /// (s). Returns whether the leg changed.
    pub fn advance(&mut self, s: &Scenario, now: f64) -> bool {
        if s.route.is_empty() {
            self.current = 0;
            self.entered_at = None;
            return false;
        }
        let start = match self.entered_at {
            // A restart takes the time back: the leg plays again from there.
            Some(start) if start <= now => start,
            _ => {
                self.entered_at = Some(now);
                now
            }
        };
        let current = self.current(s);
        if now - start < Self::play_seconds(s, current) {
            return false;
        }
        self.current = (current + 1) % s.route.len();
        self.entered_at = Some(now);
        true
    }

    /// The route's totals for `s` (none without a route), computed again only when `s`
    /// changes.
    pub fn report(&mut self, s: &Scenario) -> Option<&Result<RouteReport, String>> {
        if s.route.is_empty() {
            self.report = None;
            return None;
        }
        let stale = self.report.as_ref().is_none_or(|(of, _)| of != s);
        if stale {
            let report = route_report(s).map_err(|e| e.to_string());
            self.report = Some((s.clone(), report));
        }
        self.report.as_ref().map(|(_, r)| r)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::{Leg, RoadClass};

    fn route() -> Scenario {
        let leg = |grade, speed: f64, distance: f64| Leg {
            grade: Some(grade),
            speed: Some(speed),
            distance: Some(distance),
            ..Leg::default()
        };
        Scenario {
            route: vec![
                leg(RoadClass::C, 12.0, 3000.0),
                leg(RoadClass::A, 25.0, 10e3),
                // 50 m at 5 m/s: 10 s.
                leg(RoadClass::E, 5.0, 50.0),
            ],
            ..Scenario::default()
        }
    }

    #[test]
    fn each_leg_plays_its_time_then_the_next_round_and_round() {
        let s = route();
        let mut p = RoutePlayer::default();
        assert_eq!(p.effective(&s).run.speed, 12.0);
        assert!(!p.advance(&s, 5.0));
        assert!(!p.advance(&s, 24.9));
        assert!((p.progress(&s, 15.0) - 0.5).abs() < 1e-12);
        assert!(p.advance(&s, 25.0));
        assert_eq!(p.current(&s), 1);
        let leg = p.effective(&s);
        assert_eq!((leg.run.speed, leg.road.grade), (25.0, RoadClass::A));
        assert!(leg.route.is_empty());
        assert!(p.advance(&s, 45.0));
        // The site leg is shorter than the play time: all of it plays.
        assert_eq!(RoutePlayer::play_seconds(&s, 2), 10.0);
        assert!(!p.advance(&s, 54.9));
        assert!(p.advance(&s, 55.0));
        assert_eq!(p.current(&s), 0);
        // A restart takes the time back: the leg plays again from there.
        assert!(!p.advance(&s, 1.0));
        assert!(!p.advance(&s, 20.9));
        assert!(p.advance(&s, 21.0));
    }

    #[test]
    fn without_a_route_the_scenario_itself_plays() {
        let s = Scenario::default();
        let mut p = RoutePlayer::default();
        assert!(matches!(p.effective(&s), Cow::Borrowed(_)));
        assert!(!p.advance(&s, 100.0));
        assert!(p.report(&s).is_none());
    }
}
