//! The road input at a speed: what the road does to the structure, apart from the structure.

use super::contact;
use crate::physics::error::ScenarioError;
use crate::physics::model::Structure;
use crate::physics::road_class::{REFERENCE_FREQUENCY, RoadClass};
use crate::physics::scenario::{ContactModel, Scenario};

/// The stationary road input: speed, roughness, band and footprint.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RoadInput {
    /// Vehicle speed, m/s.
    pub speed: f64,
    /// Roughness coefficient `Gd(n0)`, m³.
    pub roughness: f64,
    /// Band `(nmin, nmax)`, cycles/m.
    pub band: (f64, f64),
    /// Footprint length of every tyre, m (0 for point contact).
    pub contact_length: f64,
}

impl RoadInput {
    /// The input of a scenario driven by `structure` (built from the same scenario: a footprint
    /// derived from tyre data needs its static axle loads).
    pub fn new(scenario: &Scenario, structure: &Structure) -> Result<Self, ScenarioError> {
        let c = &scenario.contact;
        let contact_length = match c.model {
            ContactModel::Point => 0.0,
            ContactModel::Patch => match &c.tyre {
                None => c.length,
                Some(tyre) => contact::derived_footprint_length(structure, c, tyre)?,
            },
        };
        Ok(Self {
            speed: scenario.run.speed,
            roughness: scenario.road.grade.roughness(),
            band: (scenario.road.band_min, scenario.road.band_max),
            contact_length,
        })
    }

    /// With another grade.
    pub fn with_grade(self, grade: RoadClass) -> Self {
        Self {
            roughness: grade.roughness(),
            ..self
        }
    }

    /// With another speed, m/s.
    pub fn with_speed(self, speed: f64) -> Self {
        Self { speed, ..self }
    }

    /// Road PSD in time, `Sr(f) = Gd(f/v)/v`, m²/Hz.
    pub fn time_psd(&self, f: f64) -> f64 {
        let n = f / self.speed;
        self.roughness * (n / REFERENCE_FREQUENCY).powi(-2) / self.speed
    }

    /// Temporal frequency band `[v·nmin, v·nmax]`, Hz.
    pub fn frequency_band(&self) -> (f64, f64) {
        (self.speed * self.band.0, self.speed * self.band.1)
    }
}
