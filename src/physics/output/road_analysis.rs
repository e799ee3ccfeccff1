//! What a road engineer asks of a profile, measured or synthetic: its displacement PSD against
//! the ISO 8608 classes, the fitted `Gd(n0)`, waviness and class, and the IRI per 100 m and
//! over the whole (`beamride road analyse`; `docs/model.md` §17).

use serde::Serialize;

use crate::physics::input::iri::{Iri, iri};
use crate::physics::input::road::RoadProfile;
use crate::physics::input::roughness_fit::{RoughnessFit, fit_roughness};
use crate::physics::input::welch::{BandAverage, Psd, welch};
use crate::physics::measured_profile::MeasuredProfile;

/// The analysis of one road.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RoadAnalysis {
    /// What was analysed: a file, or the synthetic road's grade and seed.
    pub source: String,
    /// Length analysed, m.
    pub length_m: f64,
    /// Grid spacing, m.
    pub spacing_m: f64,
    /// Grid points.
    pub points: usize,
    /// RMS height (mean and slope removed), m.
    pub rms_height_m: f64,
    /// Welch's PSD (lines; `--out` writes them, the JSON leaves them out).
    #[serde(skip)]
    pub psd: Psd,
    /// Points per Welch segment.
    pub segment_points: usize,
    /// Welch segments averaged (Hann window, 50 % overlap).
    pub segments: usize,
    /// The band the PSD resolves, cycles/m.
    pub resolved_band: (f64, f64),
    /// Third-octave band averages of the PSD over the fit's band.
    pub bands: Vec<BandAverage>,
    /// The ISO 8608 fit over the bands, if at least two were resolved.
    pub fit: Option<RoughnessFit>,
    /// The IRI.
    pub iri: Iri,
    /// What was done to the data on the way (resampling, detrending).
    pub notes: Vec<String>,
}

/// Analyses heights on an even grid; the fit spans the part of `band` (cycles/m) the PSD
/// resolves.
pub fn analyse_heights(
    source: &str,
    heights: &[f64],
    spacing: f64,
    band: (f64, f64),
    notes: Vec<String>,
) -> RoadAnalysis {
    let psd = welch(heights, spacing);
    let fit_band = (band.0.max(psd.resolved.0), band.1.min(psd.resolved.1));
    let bands = psd.band_averages(fit_band);
    let fit = fit_roughness(&bands);
    let n = heights.len().max(1) as f64;
    let mean = heights.iter().sum::<f64>() / n;
    let rms = (heights.iter().map(|h| (h - mean).powi(2)).sum::<f64>() / n).sqrt();
    RoadAnalysis {
        source: source.to_owned(),
        length_m: spacing * heights.len().saturating_sub(1) as f64,
        spacing_m: spacing,
        points: heights.len(),
        rms_height_m: rms,
        segment_points: psd.segment_points,
        segments: psd.segments,
        resolved_band: psd.resolved,
        bands,
        fit,
        iri: iri(heights, spacing),
        psd,
        notes,
    }
}

/// Analyses a measured profile over `band` (cycles/m).
pub fn analyse_measured(profile: &MeasuredProfile, band: (f64, f64)) -> RoadAnalysis {
    let mut notes = Vec::new();
    if profile.resampled() {
        notes.push(format!(
            "uneven spacing: resampled linearly onto {} points {:.4} m apart",
            profile.heights().len(),
            profile.spacing()
        ));
    }
    notes.push(format!(
        "mean and slope removed (slope {:.3e} m/m)",
        profile.removed_slope()
    ));
    analyse_heights(
        profile.source(),
        profile.heights(),
        profile.spacing(),
        band,
        notes,
    )
}

/// Analyses one period of a synthetic road at its grid points (random part, no obstacle),
/// treated as a measured profile of those points would be.
pub fn analyse_synthetic(road: &RoadProfile) -> RoadAnalysis {
    let (distance, heights): (Vec<f64>, Vec<f64>) = road.grid_heights().unzip();
    let summary = road.summary();
    let source = format!(
        "synthetic road grade {} seed {}",
        summary.grade, summary.seed
    );
    match MeasuredProfile::from_points(&source, &distance, &heights) {
        Ok(profile) => analyse_measured(&profile, road.band()),
        // A realisation has at least 1024 increasing grid points.
        Err(_) => analyse_heights(
            &source,
            &heights,
            summary.grid_spacing_m,
            road.band(),
            vec![],
        ),
    }
}
