//! A scenario built: its structure and its road input side by side, and its observation
//! points. What the reports, studies, the CLI and the app start from.

use super::channels::{Channel, ObservationPoint, standard_channels};
use crate::physics::error::ScenarioError;
use crate::physics::input::excitation::RoadInput;
use crate::physics::model::Structure;
use crate::physics::scenario::Scenario;

/// A validated scenario with its structure (`M`, `K`, `C`) and its road input.
#[derive(Clone, Debug)]
pub struct Model {
    /// The (validated) scenario it was built from.
    pub scenario: Scenario,
    /// Beam, braces and vehicle.
    pub structure: Structure,
    /// The road input at the scenario's speed.
    pub input: RoadInput,
    /// The observation points in use.
    pub points: Vec<ObservationPoint>,
}

impl Model {
    /// Validates `scenario` and builds its structure and road input.
    pub fn new(scenario: &Scenario) -> Result<Self, ScenarioError> {
        // `Structure::new` has validated the scenario.
        let structure = Structure::new(scenario)?;
        Self::assemble(scenario, structure)
    }

    /// As [`Model::new`] with the structure already built for a scenario of the same structure
    /// ([`Scenario::same_structure`]).
    pub fn with_structure(
        scenario: &Scenario,
        structure: Structure,
    ) -> Result<Self, ScenarioError> {
        scenario.validate()?;
        Self::assemble(scenario, structure)
    }

    /// The model of a validated `scenario` on its `structure`.
    fn assemble(scenario: &Scenario, structure: Structure) -> Result<Self, ScenarioError> {
        let input = RoadInput::new(scenario, &structure)?;
        let points = scenario
            .observation_points()
            .into_iter()
            .map(|(name, x)| ObservationPoint { name, x })
            .collect();
        let model = Self {
            scenario: scenario.clone(),
            structure,
            input,
            points,
        };
        model.check_thresholds()?;
        Ok(model)
    }

    /// Every `trip.thresholds` entry names one of the model's channels.
    fn check_thresholds(&self) -> Result<(), ScenarioError> {
        let thresholds = &self.scenario.trip.thresholds;
        if thresholds.is_empty() {
            return Ok(());
        }
        let ids: Vec<String> = self.channels().into_iter().map(|c| c.id).collect();
        for (i, t) in thresholds.iter().enumerate() {
            if !ids.contains(&t.channel) {
                return Err(ScenarioError::Inconsistent {
                    field: format!("trip.thresholds[{i}].channel"),
                    message: format!(
                        "there is no channel {:?}; the channels are {}",
                        t.channel,
                        ids.join(", ")
                    ),
                });
            }
        }
        Ok(())
    }

    /// Footprint length used for every tyre, m (0 for point contact).
    pub fn contact_length(&self) -> f64 {
        self.input.contact_length
    }

    /// Every channel the standard report carries.
    pub fn channels(&self) -> Vec<Channel> {
        standard_channels(&self.structure, &self.points)
    }
}
