//! The road input at a speed: what the road does to the structure, apart from the structure.

use std::sync::Arc;

use super::contact;
use super::roughness_fit::fit_roughness;
use super::welch::{BandAverage, welch};
use crate::physics::error::ScenarioError;
use crate::physics::measured_profile::MeasuredProfile;
use crate::physics::model::Structure;
use crate::physics::road_class::{REFERENCE_FREQUENCY, RoadClass};
use crate::physics::scenario::{ContactModel, Scenario};

/// The road's displacement PSD `Gd(n)`.
#[derive(Clone, Debug, PartialEq)]
pub enum RoadSpectrum {
    /// ISO 8608's `Gd(n0)·(n/n0)^−2` with roughness `Gd(n0)`, m³.
    Iso8608 {
        /// `Gd(n0)`, m³.
        roughness: f64,
    },
    /// A measured profile's Welch PSD averaged in third-octave bands, interpolated log–log
    /// between band centres and carried beyond the end bands at the fitted waviness
    /// (`docs/model.md` §17).
    Measured {
        /// The profile's file.
        source: String,
        /// `(n, Gd(n))` at the band centres, cycles/m and m³, ascending.
        bands: Arc<[(f64, f64)]>,
        /// The waviness fitted to the bands, for frequencies beyond them.
        waviness: f64,
    },
}

impl RoadSpectrum {
    /// The smoothed PSD of a measured profile on `band` (cycles/m): the third-octave bands
    /// wholly inside it (a band that straddles an edge of a band-limited road would average in
    /// its empty part), carried to its edges at their fitted waviness. The Welch estimate is
    /// made once per profile.
    pub fn of_measured(profile: &MeasuredProfile, band: (f64, f64)) -> Self {
        let all = profile.spectrum_with(|p| {
            let psd = welch(p.heights(), p.spacing());
            psd.band_averages(psd.resolved)
                .iter()
                .map(|b| [b.low, b.high, b.centre, b.density])
                .collect()
        });
        let inside: Vec<BandAverage> = all
            .iter()
            .filter(|b| {
                b[0] >= band.0 * (1.0 - 1e-9) && b[1] <= band.1 * (1.0 + 1e-9) && b[3] > 0.0
            })
            .map(|b| BandAverage {
                low: b[0],
                high: b[1],
                centre: b[2],
                density: b[3],
                lines: 1,
            })
            .collect();
        let waviness = fit_roughness(&inside).map_or(2.0, |f| f.waviness);
        Self::Measured {
            source: profile.source().to_owned(),
            bands: inside.iter().map(|b| (b.centre, b.density)).collect(),
            waviness,
        }
    }

    /// `Gd(n)`, m³, at spatial frequency `n`, cycles/m.
    pub fn density(&self, n: f64) -> f64 {
        match self {
            Self::Iso8608 { roughness } => roughness * (n / REFERENCE_FREQUENCY).powi(-2),
            Self::Measured {
                bands, waviness, ..
            } => {
                let (Some(&first), Some(&last)) = (bands.first(), bands.last()) else {
                    return 0.0;
                };
                if n <= first.0 {
                    return first.1 * (n / first.0).powf(-waviness);
                }
                if n >= last.0 {
                    return last.1 * (n / last.0).powf(-waviness);
                }
                let j = bands
                    .partition_point(|b| b.0 <= n)
                    .clamp(1, bands.len() - 1);
                let ((n0, g0), (n1, g1)) = (bands[j - 1], bands[j]);
                let t = (n / n0).ln() / (n1 / n0).ln();
                g0 * (g1 / g0).powf(t)
            }
        }
    }

    /// What a harmonic of a realisation of this road is scaled by, squared: `Gd(n0)` for a
    /// synthetic road's unit-roughness harmonics, 1 for a measured road's own.
    pub fn harmonic_power(&self) -> f64 {
        match self {
            Self::Iso8608 { roughness } => *roughness,
            Self::Measured { .. } => 1.0,
        }
    }
}

/// The stationary road input: speed, roughness, band and footprint.
#[derive(Clone, Debug, PartialEq)]
pub struct RoadInput {
    /// Vehicle speed, m/s.
    pub speed: f64,
    /// The road's displacement PSD.
    pub spectrum: RoadSpectrum,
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
        let spectrum = match scenario.road.profile.as_ref().and_then(|p| p.profile()) {
            Some(profile) => {
                RoadSpectrum::of_measured(profile, (scenario.road.band_min, scenario.road.band_max))
            }
            None => RoadSpectrum::Iso8608 {
                roughness: scenario.road.grade.roughness(),
            },
        };
        Ok(Self {
            speed: scenario.run.speed,
            spectrum,
            band: (scenario.road.band_min, scenario.road.band_max),
            contact_length,
        })
    }

    /// With another grade (the synthetic road's PSD of that grade).
    pub fn with_grade(&self, grade: RoadClass) -> Self {
        Self {
            spectrum: RoadSpectrum::Iso8608 {
                roughness: grade.roughness(),
            },
            ..self.clone()
        }
    }

    /// With another speed, m/s.
    pub fn with_speed(&self, speed: f64) -> Self {
        Self {
            speed,
            ..self.clone()
        }
    }

    /// Road PSD in time, `Sr(f) = Gd(f/v)/v`, m²/Hz.
    pub fn time_psd(&self, f: f64) -> f64 {
        let n = f / self.speed;
        self.spectrum.density(n) / self.speed
    }

    /// Temporal frequency band `[v·nmin, v·nmax]`, Hz.
    pub fn frequency_band(&self) -> (f64, f64) {
        (self.speed * self.band.0, self.speed * self.band.1)
    }
}
