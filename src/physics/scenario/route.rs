//! A route: legs of different roads driven at different speeds, each over a distance or a
//! duration (`[[route]]` in TOML; `docs/model.md` §18). A leg changes the road and the speed of
//! the scenario it belongs to; the vehicle, beam and braces stay
//! ([`super::Scenario::leg_scenario`]).

use serde::{Deserialize, Serialize};

use crate::physics::bound::{Bound, FieldPath};
use crate::physics::error::ScenarioError;
use crate::physics::measured_profile::ProfileSource;
use crate::physics::road_class::RoadClass;

/// Most legs a route may have.
pub const MAX_LEGS: usize = 64;

/// One leg of a route. Any road field left out is the scenario's.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Leg {
    /// A name for the tables (`city`, `motorway`); none: `leg N`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// ISO 8608 class of the leg's road.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub grade: Option<RoadClass>,
    /// Lowest spatial frequency of the band, cycles/m.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub band_min: Option<f64>,
    /// Highest spatial frequency of the band, cycles/m.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub band_max: Option<f64>,
    /// Seed of the road's phases.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
    /// A measured profile for the leg (named relative to the scenario file).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub profile: Option<ProfileSource>,
    /// Speed on the leg, m/s.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub speed: Option<f64>,
    /// Length of the leg, m (or give `duration`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub distance: Option<f64>,
    /// Time on the leg, s (or give `distance`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub duration: Option<f64>,
}

impl Leg {
    /// A leg's length: from a metre to ten times round the Earth.
    pub const DISTANCE: Bound = Bound::closed(1.0, 4e8, "m");
    /// A leg's time: from a second to a year.
    pub const DURATION: Bound = Bound::closed(1.0, 3.2e7, "s");

    /// Reads a leg from `key=value` pairs separated by commas
    /// (`grade=C,speed=15,distance=40e3`), the form of `--leg`.
    pub fn parse_pairs(text: &str) -> Result<Self, String> {
        let mut table = toml::Table::new();
        for pair in text.split(',').map(str::trim).filter(|p| !p.is_empty()) {
            let (key, value) = pair
                .split_once('=')
                .ok_or_else(|| format!("{pair:?}: expected KEY=VALUE, e.g. grade=C"))?;
            let (key, value) = (key.trim(), value.trim());
            let value =
                match key {
                    "grade" => toml::Value::String(value.to_uppercase()),
                    "name" | "profile" => toml::Value::String(value.to_owned()),
                    "seed" => toml::Value::Integer(value.parse().map_err(|_| {
                        format!("{pair:?}: the seed {value:?} is not a whole number")
                    })?),
                    _ => toml::Value::Float(
                        value
                            .parse()
                            .map_err(|_| format!("{pair:?}: {value:?} is not a number"))?,
                    ),
                };
            table.insert(key.to_owned(), value);
        }
        Leg::deserialize(toml::Value::Table(table)).map_err(|e| {
            format!(
                "{text:?}: {} (a leg takes name, grade, band_min, band_max, seed, profile, \
                 speed, and distance or duration)",
                crate::physics::error::plain_words(&e.to_string())
            )
        })
    }

    /// The leg's name in tables: its `name`, or `leg N` (from 1).
    pub fn label(&self, index: usize) -> String {
        self.name
            .clone()
            .unwrap_or_else(|| format!("leg {}", index + 1))
    }

    pub(super) fn validate(&self, at: &FieldPath) -> Result<(), ScenarioError> {
        match (self.distance, self.duration) {
            (Some(d), None) => Self::DISTANCE.check(at.key("distance"), d),
            (None, Some(t)) => Self::DURATION.check(at.key("duration"), t),
            (Some(_), Some(_)) => Err(ScenarioError::Inconsistent {
                field: at.key("distance").into(),
                message: "a leg is a distance or a duration, not both".into(),
            }),
            (None, None) => Err(ScenarioError::Inconsistent {
                field: at.key("distance").into(),
                message: "a leg needs a distance (m) or a duration (s)".into(),
            }),
        }
    }
}
