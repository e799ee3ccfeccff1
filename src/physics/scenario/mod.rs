//! The scenario: every parameter of the beam-vehicle model in one serialisable struct.
//!
//! Defaults are the paper's Table 1 with the errata of `docs/model.md` applied. Every user-facing
//! value (CLI flags, TOML files, the URL fragment, the sliders) ends up here and is checked by
//! [`Scenario::validate`], the one validation step of the project.

use serde::{Deserialize, Serialize};

mod validation;

use super::bound::Bound;
use super::error::{ScenarioError, plain_words};
use super::road_class::RoadClass;
use super::section::{SectionParams, SnCurve};

/// Standard gravity, m/s².
pub const GRAVITY: f64 = 9.81;

/// The beam-shaped package: a free-free Euler-Bernoulli beam.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BeamParams {
    /// Beam length `L`, m.
    pub length: f64,
    /// Flexural rigidity `EI`, N·m².
    pub flexural_rigidity: f64,
    /// Mass per unit length `ρA`, kg/m.
    pub mass_per_length: f64,
    /// Number of equal Hermite-cubic elements (paper: 4).
    pub elements: usize,
    /// Rayleigh damping ratio `ζ` at the first two modes of the beam on its braces (paper: 0.02).
    pub damping_ratio: f64,
    /// The cross-section and material, for stress (default: the assumed concrete rectangle
    /// fitted to `EI` and `ρA`).
    pub section: SectionParams,
}

impl Default for BeamParams {
    fn default() -> Self {
        Self {
            length: 8.66,
            flexural_rigidity: 3.0e7,
            mass_per_length: 230.95,
            elements: 4,
            damping_ratio: 0.02,
            section: SectionParams::default(),
        }
    }
}

/// One brace: a spring-damper between a point of the beam and a point of the vehicle body.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Brace {
    /// Where the brace holds the beam, measured from the beam's left end (`l1`, `l2`), m.
    pub beam_position: f64,
    /// Brace stiffness `k`, N/m.
    pub stiffness: f64,
    /// Brace damping `c`, N·s/m (paper: 0).
    pub damping: f64,
    /// Distance from the body's centre of mass as a fraction of `L0` (`b1` ahead, `b2` behind).
    pub body_ratio: f64,
}

/// The two braces.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BraceParams {
    /// Brace 1, the front one (ahead of the body's centre of mass).
    pub front: Brace,
    /// Brace 2, the rear one.
    pub rear: Brace,
    /// Reference length `L0` on the vehicle body, m (brace 1 sits `b1·L0` ahead of the centre of
    /// mass, brace 2 `b2·L0` behind it).
    pub body_length: f64,
}

impl Default for BraceParams {
    fn default() -> Self {
        Self {
            front: Brace {
                beam_position: 7.05,
                stiffness: 1.0e8,
                damping: 0.0,
                body_ratio: 0.519,
            },
            rear: Brace {
                beam_position: 3.577,
                stiffness: 1.0e8,
                damping: 0.0,
                body_ratio: 0.481,
            },
            body_length: 4.0,
        }
    }
}

/// A tie-down strap: holds a point of the beam down to the truck bed under it; pulls, never
/// pushes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Strap {
    /// Where it holds the beam, from the beam's left end, m.
    pub beam_position: f64,
    /// Its stiffness `k`, N/m (a webbing strap of a few metres: some 1e5–1e6 N/m).
    pub stiffness: f64,
    /// Its damping `c`, N·s/m.
    #[serde(default)]
    pub damping: f64,
    /// The tension it is tightened to with the beam at rest, N (≥ 0).
    pub pretension: f64,
}

/// One axle of the vehicle: unsprung mass, suspension and tyre.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Axle {
    /// Distance of the axle ahead of the body's centre of mass, m (negative behind). The paper's
    /// `a1·S` for the front axle and `−a2·S` for the rear one.
    pub position: f64,
    /// Unsprung (axle) mass `m`, kg.
    pub mass: f64,
    /// Suspension stiffness `Ks`, N/m.
    pub suspension_stiffness: f64,
    /// Suspension damping `Cs`, N·s/m.
    pub suspension_damping: f64,
    /// Tyre stiffness `Kt`, N/m.
    pub tyre_stiffness: f64,
    /// Tyre damping `Ct`, N·s/m.
    pub tyre_damping: f64,
}

/// The vehicle: a rigid body (bounce and pitch) on its axles, listed front to rear. The paper's
/// half-car has two.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct VehicleParams {
    /// Sprung (body) mass `mv`, kg.
    pub body_mass: f64,
    /// Body pitch moment of inertia `Iv`, kg·m².
    pub body_pitch_inertia: f64,
    /// The axles, front first; at least two.
    pub axles: Vec<Axle>,
}

/// The paper's wheelbase `S`, m, and axle positions `a1 = 0.519`, `a2 = 0.481` as fractions of it.
const PAPER_WHEELBASE: f64 = 4.27;
const PAPER_FRONT_RATIO: f64 = 0.519;
const PAPER_REAR_RATIO: f64 = 0.481;

impl Default for VehicleParams {
    fn default() -> Self {
        Self {
            body_mass: 1.7735e4,
            body_pitch_inertia: 1.47e5,
            axles: vec![
                Axle {
                    position: PAPER_FRONT_RATIO * PAPER_WHEELBASE,
                    mass: 1500.0,
                    suspension_stiffness: 2.47e6,
                    suspension_damping: 3.0e4,
                    tyre_stiffness: 3.74e6,
                    tyre_damping: 3.9e3,
                },
                Axle {
                    position: -(PAPER_REAR_RATIO * PAPER_WHEELBASE),
                    mass: 1000.0,
                    suspension_stiffness: 4.23e6,
                    suspension_damping: 4.0e4,
                    tyre_stiffness: 4.6e6,
                    tyre_damping: 4.3e3,
                },
            ],
        }
    }
}

impl VehicleParams {
    /// Distance from the first to the last axle, m (the paper's wheelbase `S` for two axles).
    pub fn wheelbase(&self) -> f64 {
        match (self.axles.first(), self.axles.last()) {
            (Some(f), Some(r)) => f.position - r.position,
            _ => 0.0,
        }
    }
}

/// A point of the beam at which the motion and the bending moment are reported.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointParams {
    /// Label, e.g. `#4`; empty gives `x=<x>`.
    #[serde(default)]
    pub name: String,
    /// Position from the beam's left end, m.
    pub x: f64,
}

/// How the tyre meets the road.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ContactModel {
    /// Point contact (paper Eqs. 7–8): the tyre spring sees the road at one point.
    Point,
    /// Patch contact (paper Eqs. 9, 16–20): the road averaged over the footprint.
    #[default]
    Patch,
}

impl std::fmt::Display for ContactModel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::Point => "point",
            Self::Patch => "patch",
        })
    }
}

/// Tyre data for deriving the footprint length (paper Eqs. 11–15).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TyreData {
    /// Tyre width `lb`, m.
    pub width: f64,
    /// Total number of tyres on the vehicle `n`.
    pub count: usize,
    /// Standard inflation pressure `P`, Pa (paper: 280 kPa).
    pub pressure: f64,
}

impl Default for TyreData {
    fn default() -> Self {
        Self {
            width: 0.3,
            count: 6,
            pressure: 2.8e5,
        }
    }
}

/// The tyre-road contact.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ContactParams {
    /// Point or patch contact.
    pub model: ContactModel,
    /// Footprint (patch contact) length `lc` shared by both tyres, m (paper: 0.16). Ignored for
    /// point contact.
    pub length: f64,
    /// Tyre radius `R`, m (paper: 0.45).
    pub tyre_radius: f64,
    /// Ratio `γ` of the real to the rectangular contact area (paper: 0.577).
    pub area_ratio: f64,
    /// When set, the footprint length is derived from these tyre data and the static axle loads
    /// (paper Eqs. 11–15) instead of taken from `length`.
    pub tyre: Option<TyreData>,
}

impl Default for ContactParams {
    fn default() -> Self {
        Self {
            model: ContactModel::Patch,
            length: 0.16,
            tyre_radius: 0.45,
            area_ratio: 0.577,
            tyre: None,
        }
    }
}

impl ContactParams {
    /// The longest footprint a tyre of this radius allows, m: Eq. 15 with the tyre flattened to
    /// its centre, `2γR`.
    pub fn max_length(&self) -> f64 {
        2.0 * self.area_ratio * self.tyre_radius
    }
}

/// A deterministic obstacle on the road: a smooth (1 − cos) bump, or a pothole if `height < 0`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Obstacle {
    /// Peak height, m (negative for a pothole).
    pub height: f64,
    /// Length along the road, m.
    pub length: f64,
    /// Road coordinate of its start, m (the rear wheel starts at 0, the front at `S`).
    pub position: f64,
}

impl Default for Obstacle {
    fn default() -> Self {
        Self {
            height: 0.05,
            length: 0.5,
            position: 50.0,
        }
    }
}

/// The road: ISO 8608 roughness on a band of spatial frequencies, one seeded realisation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RoadParams {
    /// ISO 8608 class A–H.
    pub grade: RoadClass,
    /// Lowest spatial frequency of the band `nmin`, cycles/m.
    pub band_min: f64,
    /// Highest spatial frequency of the band `nmax`, cycles/m.
    pub band_max: f64,
    /// Seed of the random phases.
    pub seed: u64,
    /// Optional bump or pothole.
    pub obstacle: Option<Obstacle>,
}

impl Default for RoadParams {
    fn default() -> Self {
        Self {
            grade: RoadClass::B,
            band_min: 0.011,
            band_max: 2.83,
            seed: 1,
            obstacle: None,
        }
    }
}

/// How the vehicle drives and how long a time run lasts.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RunParams {
    /// Vehicle speed `v`, m/s.
    pub speed: f64,
    /// Newmark time step, s. `None` picks one: 1/200 s (the paper's), or finer when the road
    /// band at this speed needs it (at least 7 steps per period of `v·nmax`).
    pub time_step: Option<f64>,
    /// Length of the measured part of a time run, s.
    pub duration: f64,
    /// Time run before the measurement starts, so the start-up transient dies out, s.
    pub warm_up: f64,
    /// Time runs let the tyres leave the road and the beam lift off its braces (unilateral
    /// contacts), instead of the linear model's contacts that also pull.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub nonlinear: bool,
}

impl Default for RunParams {
    fn default() -> Self {
        Self {
            speed: 10.0,
            time_step: None,
            duration: 200.0,
            warm_up: 20.0,
            nonlinear: false,
        }
    }
}

/// A level of a channel's dynamic value whose exceedance during the trip is reported.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Threshold {
    /// Channel id, e.g. `p2.moment`, `brace1.force` (see `beamride rms --json`'s `channels`).
    pub channel: String,
    /// The level, in the channel's SI unit (N·m, N, m, m/s, m/s²), > 0: the report gives the
    /// chance that the trip's largest dynamic value exceeds it.
    pub level: f64,
}

/// The trip the statistics are for: a duration or a distance (not both); one hour when neither
/// is given.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TripParams {
    /// Length of the trip in time, s.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub duration: Option<f64>,
    /// Length of the trip on the road, m (the duration is `distance / run.speed`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub distance: Option<f64>,
    /// Levels whose exceedance during the trip is reported.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub thresholds: Vec<Threshold>,
}

/// The trip's duration when neither `trip.duration` nor `trip.distance` is given, s.
pub const DEFAULT_TRIP_DURATION: f64 = 3600.0;
/// Longest trip accepted, s (about 116 days).
pub const MAX_TRIP_DURATION: f64 = 1e7;
/// Most thresholds a trip may carry.
pub const MAX_THRESHOLDS: usize = 64;

/// Every parameter of one transport scenario.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Scenario {
    /// The package.
    pub beam: BeamParams,
    /// The braces between package and vehicle body.
    pub braces: BraceParams,
    /// The half-car.
    pub vehicle: VehicleParams,
    /// Tyre-road contact.
    pub contact: ContactParams,
    /// Road roughness.
    pub road: RoadParams,
    /// Speed and time stepping.
    pub run: RunParams,
    /// Observation points on the beam; empty means the paper's #1 (`x = L`), #2 (`L/4`) and
    /// #3 (`L/2`), which follow the beam's length.
    pub points: Vec<PointParams>,
    /// The trip the peak and crossing statistics are for.
    pub trip: TripParams,
    /// The S–N curve fatigue damage is computed for; none: no damage.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fatigue: Option<SnCurve>,
    /// Tie-down straps (none by default: the paper's beam rests on its braces).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub straps: Vec<Strap>,
}

/// The paper's time step, s.
pub const PAPER_TIME_STEP: f64 = 1.0 / 200.0;
/// Largest automatic time step of a run whose contacts may separate, s. A landing on a stiff
/// brace lasts a few ms; at the road's 1/200 s its impacts are not resolved and the beam's
/// acceleration RMS comes out twice the converged value (paper's truck, grade C: 58 m/s² at
/// 5 ms, 32.5 at 2.5 ms, 29.1–29.6 from 1 ms to 0.25 ms; `docs/model.md` section 15).
pub const NONLINEAR_TIME_STEP: f64 = 1e-3;

/// Fewest steps per period of the highest road frequency that [`Scenario::time_step`] picks.
pub const AUTO_STEPS_PER_PERIOD: f64 = 7.0;
/// Fewest steps per period of the highest road frequency that a user's time step may give:
/// below this the road input itself is sampled too coarsely to mean anything.
pub const MIN_STEPS_PER_PERIOD: f64 = 4.0;
/// Most beam elements accepted (a desk-size limit; 4 reproduce the paper).
pub const MAX_ELEMENTS: usize = 64;
/// Most axles accepted.
pub const MAX_AXLES: usize = 8;
/// Most observation points accepted.
pub const MAX_POINTS: usize = 32;
/// Most tie-down straps accepted.
pub const MAX_STRAPS: usize = 4;

impl Scenario {
    /// Parses and validates a scenario from TOML text; missing fields take the paper's
    /// defaults.
    pub fn from_toml(text: &str) -> Result<Self, ScenarioError> {
        let scenario = Self::parse_toml(text)?;
        scenario.validate()?;
        Ok(scenario)
    }

    /// Parses and validates a scenario from TOML text, with every problem of it: the parse
    /// error alone if it does not parse, else each section's first problem
    /// ([`Scenario::problems`]).
    pub fn from_toml_all(text: &str) -> Result<Self, Vec<ScenarioError>> {
        let scenario = Self::parse_toml(text).map_err(|e| vec![e])?;
        let problems = scenario.problems();
        if problems.is_empty() {
            Ok(scenario)
        } else {
            Err(problems)
        }
    }

    /// Parses a scenario from TOML text without validating it (for callers that override some
    /// fields first and validate after).
    ///
    /// Missing fields at any depth take the paper's defaults: the file is laid over the default
    /// scenario table by table, so `[braces.rear] stiffness = 2e8` keeps the rear brace's
    /// position.
    ///
    /// The two-axle form of earlier versions (`vehicle.wheelbase`, `[vehicle.front]` and
    /// `[vehicle.rear]` with `wheelbase_ratio`) is read too, as the list `[[vehicle.axles]]`.
    pub fn parse_toml(text: &str) -> Result<Self, ScenarioError> {
        let mut user: toml::Table =
            toml::from_str(text).map_err(|e| ScenarioError::Parse(e.to_string()))?;
        upgrade_two_axle_form(&mut user)?;
        let mut merged = toml::Table::try_from(Self::default())
            .map_err(|e| ScenarioError::Parse(e.to_string()))?;
        overlay(&mut merged, user);
        merged
            .try_into()
            .map_err(|e: toml::de::Error| ScenarioError::Parse(plain_words(&e.to_string())))
    }

    /// The scenario as TOML text (what [`Scenario::from_toml`] reads back).
    pub fn to_toml(&self) -> String {
        // Serialising plain structs of numbers cannot fail.
        toml::to_string_pretty(self).unwrap_or_default()
    }

    /// Highest temporal frequency of the road input, `v·nmax`, Hz.
    pub fn top_frequency(&self) -> f64 {
        self.run.speed * self.road.band_max
    }

    /// The Newmark time step in use, s: the user's, or the automatic choice (at most
    /// [`NONLINEAR_TIME_STEP`] when contacts may separate).
    pub fn time_step(&self) -> f64 {
        self.run.time_step.unwrap_or_else(|| {
            let road = PAPER_TIME_STEP.min(1.0 / (AUTO_STEPS_PER_PERIOD * self.top_frequency()));
            if self.run.nonlinear {
                road.min(NONLINEAR_TIME_STEP)
            } else {
                road
            }
        })
    }

    /// The trip's duration, s: `trip.duration`, or `trip.distance / run.speed`, or one hour.
    pub fn trip_duration(&self) -> f64 {
        match (self.trip.duration, self.trip.distance) {
            (Some(d), _) => d,
            (None, Some(x)) => x / self.run.speed,
            (None, None) => DEFAULT_TRIP_DURATION,
        }
    }

    /// The trip's distance on the road, m.
    pub fn trip_distance(&self) -> f64 {
        self.trip
            .distance
            .unwrap_or_else(|| self.trip_duration() * self.run.speed)
    }

    /// The shortest road period a time run of this scenario needs, m: `run.speed ·
    /// run.duration`, so the measured record covers one period when it is at least `10/nmin`
    /// (the road `simulate`, `rms --method newmark` and `road` drive on; `docs/model.md` §9).
    pub fn run_road_length(&self) -> f64 {
        self.run.speed * self.run.duration
    }

    /// Whether `other` has the same structure (beam, braces, vehicle), and so the same `M`, `K`
    /// and `C`: only the road input (speed, road, contact, run) may differ. The one answer to
    /// "does this edit need a new solver?".
    pub fn same_structure(&self, other: &Self) -> bool {
        // The section turns moments into stresses; it changes none of M, K, C.
        let bare = |b: &BeamParams| BeamParams {
            section: SectionParams::default(),
            ..b.clone()
        };
        bare(&self.beam) == bare(&other.beam)
            && self.braces == other.braces
            && self.vehicle == other.vehicle
            && self.straps == other.straps
    }

    /// The observation points in use, `(label, x)`: the scenario's, or the paper's #1 (`x = L`),
    /// #2 (`L/4`) and #3 (`L/2`) when it lists none.
    pub fn observation_points(&self) -> Vec<(String, f64)> {
        if self.points.is_empty() {
            let l = self.beam.length;
            return vec![
                ("#1".to_owned(), l),
                ("#2".to_owned(), l / 4.0),
                ("#3".to_owned(), l / 2.0),
            ];
        }
        self.points
            .iter()
            .map(|p| {
                let name = if p.name.is_empty() {
                    format!("x={}", p.x)
                } else {
                    p.name.clone()
                };
                (name, p.x)
            })
            .collect()
    }

    /// Adds observation points after the ones in use (the paper's three when none are listed),
    /// each labelled `x=<x>`.
    pub fn add_points(&mut self, xs: &[f64]) {
        if xs.is_empty() {
            return;
        }
        if self.points.is_empty() {
            self.points = self
                .observation_points()
                .into_iter()
                .map(|(name, x)| PointParams { name, x })
                .collect();
        }
        self.points.extend(xs.iter().map(|&x| PointParams {
            name: String::new(),
            x,
        }));
    }

    /// Sets both brace stiffnesses, N/m.
    pub fn set_brace_stiffness(&mut self, stiffness: f64) {
        self.braces.front.stiffness = stiffness;
        self.braces.rear.stiffness = stiffness;
    }

    /// Sets the front brace's stiffness to `front`, N/m, and scales the rear one with it, so
    /// their ratio stays (equal braces stay equal, bit for bit).
    pub fn scale_brace_stiffness(&mut self, front: f64) {
        let ratio = self.braces.rear.stiffness / self.braces.front.stiffness;
        self.braces.front.stiffness = front;
        self.braces.rear.stiffness = if ratio.is_finite() {
            front * ratio
        } else {
            front
        };
    }
}

/// Lays `top` over `base`, recursing into tables present in both, and into arrays of tables
/// entry by entry (the array then has `top`'s length).
fn overlay(base: &mut toml::Table, top: toml::Table) {
    for (key, value) in top {
        match (base.get_mut(&key), value) {
            (Some(toml::Value::Table(b)), toml::Value::Table(t)) => overlay(b, t),
            (Some(toml::Value::Array(b)), toml::Value::Array(t)) => {
                let len = t.len();
                for (i, item) in t.into_iter().enumerate() {
                    match (b.get_mut(i), item) {
                        (Some(toml::Value::Table(bt)), toml::Value::Table(tt)) => overlay(bt, tt),
                        (Some(slot), item) => *slot = item,
                        (None, item) => b.push(item),
                    }
                }
                b.truncate(len);
            }
            (_, v) => {
                base.insert(key, v);
            }
        }
    }
}

/// Rewrites the two-axle form of earlier versions in a user's table: `vehicle.wheelbase` `S`,
/// `[vehicle.front]` and `[vehicle.rear]` with `wheelbase_ratio` `a1`, `a2` become
/// `[[vehicle.axles]]` at positions `a1·S` and `−a2·S`; their other fields carry over.
fn upgrade_two_axle_form(user: &mut toml::Table) -> Result<(), ScenarioError> {
    let Some(toml::Value::Table(v)) = user.get_mut("vehicle") else {
        return Ok(());
    };
    if !["front", "rear", "wheelbase"]
        .iter()
        .any(|k| v.contains_key(*k))
    {
        return Ok(());
    }
    if v.contains_key("axles") {
        return Err(ScenarioError::Inconsistent {
            field: "vehicle.axles".into(),
            message: "give either the list [[vehicle.axles]] or the two-axle form \
                      ([vehicle.front], [vehicle.rear], vehicle.wheelbase), not both"
                .into(),
        });
    }
    let number = |value: toml::Value, field: &str| -> Result<f64, ScenarioError> {
        match value {
            toml::Value::Float(x) => Ok(x),
            toml::Value::Integer(i) => Ok(i as f64),
            other => Err(ScenarioError::Parse(format!(
                "{field} must be a number, not {other}"
            ))),
        }
    };
    let wheelbase = match v.remove("wheelbase") {
        None => PAPER_WHEELBASE,
        Some(x) => number(x, "vehicle.wheelbase")?,
    };
    Bound::positive("m").check("vehicle.wheelbase", wheelbase)?;
    let mut axles = toml::value::Array::new();
    for (side, default_ratio) in [("front", PAPER_FRONT_RATIO), ("rear", PAPER_REAR_RATIO)] {
        let mut table = match v.remove(side) {
            None => toml::Table::new(),
            Some(toml::Value::Table(t)) => t,
            Some(other) => {
                return Err(ScenarioError::Parse(format!(
                    "vehicle.{side} must be a table, not {other}"
                )));
            }
        };
        let field = format!("vehicle.{side}.wheelbase_ratio");
        let ratio = match table.remove("wheelbase_ratio") {
            None => default_ratio,
            Some(x) => number(x, &field)?,
        };
        Bound::closed(0.0, 10.0, "").check(field, ratio)?;
        let position = if side == "front" {
            ratio * wheelbase
        } else {
            -(ratio * wheelbase)
        };
        table.insert("position".into(), toml::Value::Float(position));
        axles.push(toml::Value::Table(table));
    }
    v.insert("axles".into(), toml::Value::Array(axles));
    Ok(())
}
