//! The ISO 8608 description of a measured PSD: the straight line `Gd(n) = Gd(n0)·(n/n0)^−w`
//! fitted in log–log to its band averages, and the class its `Gd(n0)` falls in
//! (`docs/model.md` §17).

use serde::Serialize;

use super::welch::BandAverage;
use crate::physics::road_class::{REFERENCE_FREQUENCY, RoadClass};

/// The fitted roughness of a road.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct RoughnessFit {
    /// `Gd(n0)` at `n0 = 0.1` cycles/m, m³.
    pub roughness: f64,
    /// Waviness `w` (2 for ISO 8608's classes).
    pub waviness: f64,
    /// The class whose range holds `roughness`.
    pub class: RoadClass,
    /// `Gd(n0)` with the waviness held at 2 (ISO 8608's classification), m³.
    pub roughness_at_waviness_2: f64,
    /// The band the fit spans, cycles/m (the outer edges of the bands used).
    pub band: (f64, f64),
    /// Band averages the fit used.
    pub bands: usize,
}

/// Least squares of `log Gd = log Gd(n0) − w·log(n/n0)` over `bands`, each band one point at
/// its geometric centre (where a `−2` slope's band average is exact). `None` below two bands.
pub fn fit_roughness(bands: &[BandAverage]) -> Option<RoughnessFit> {
    let points: Vec<(f64, f64)> = bands
        .iter()
        .filter(|b| b.density > 0.0)
        .map(|b| ((b.centre / REFERENCE_FREQUENCY).ln(), b.density.ln()))
        .collect();
    if points.len() < 2 {
        return None;
    }
    let m = points.len() as f64;
    let (sx, sy) = points
        .iter()
        .fold((0.0, 0.0), |(a, b), (x, y)| (a + x, b + y));
    let (mx, my) = (sx / m, sy / m);
    let (sxy, sxx) = points.iter().fold((0.0, 0.0), |(a, b), (x, y)| {
        (a + (x - mx) * (y - my), b + (x - mx) * (x - mx))
    });
    let slope = sxy / sxx;
    let roughness = (my - slope * mx).exp();
    // With w fixed at 2 the least-squares intercept is the mean of log Gd + 2·log(n/n0).
    let roughness_at_waviness_2 = (my + 2.0 * mx).exp();
    let used: Vec<&BandAverage> = bands.iter().filter(|b| b.density > 0.0).collect();
    Some(RoughnessFit {
        roughness,
        waviness: -slope,
        class: RoadClass::of_roughness(roughness_at_waviness_2),
        roughness_at_waviness_2,
        band: (used[0].low, used[used.len() - 1].high),
        bands: used.len(),
    })
}
