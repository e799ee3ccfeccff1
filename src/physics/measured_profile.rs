//! A measured road profile: distance and elevation read from CSV, on an even grid, with its
//! mean and slope removed (`docs/model.md` §17); and [`ProfileSource`], the scenario's
//! `road.profile`: the file's name, and its profile once read.
//!
//! The file's first row that is not a `#` comment names the columns with their units: the
//! distance first, the elevation second, each in metres or millimetres (`distance_m,
//! elevation_mm`, `x [m], z [mm]`); further columns are ignored, so what `beamride road --out`
//! writes reads back. Uneven spacing is resampled linearly onto the mean spacing.

use std::sync::{Arc, OnceLock};

use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::physics::error::ScenarioError;

/// Fewest points a profile may have.
pub const MIN_PROFILE_POINTS: usize = 2;

/// Most points a profile may have after resampling (the synthetic road's largest grid).
pub const MAX_PROFILE_POINTS: usize = 1 << 22;

/// Spacings that differ from the mean by less than this fraction count as even: the rounding
/// of distances written to a few decimals, not a profilometer's uneven sampling.
const EVEN_SPACING_TOLERANCE: f64 = 1e-3;

/// A road profile on an even grid, mean and slope removed.
#[derive(Clone, Debug)]
pub struct MeasuredProfile {
    source: String,
    spacing: f64,
    heights: Vec<f64>,
    file_points: usize,
    resampled: bool,
    removed_slope: f64,
    /// The smoothed PSD the spectral solver uses, `[low, high, centre, Gd]` of each band
    /// (cycles/m and m³), once asked (the road input computes it: see
    /// [`MeasuredProfile::spectrum_with`]).
    spectrum: OnceLock<Vec<[f64; 4]>>,
}

impl PartialEq for MeasuredProfile {
    fn eq(&self, other: &Self) -> bool {
        self.source == other.source
            && self.spacing == other.spacing
            && self.heights == other.heights
    }
}

/// A length unit of a profile's column.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Unit {
    Metre,
    Millimetre,
}

impl Unit {
    fn to_metres(self) -> f64 {
        match self {
            Self::Metre => 1.0,
            Self::Millimetre => 1e-3,
        }
    }

    /// The unit a column header names: `name_m`, `name_mm`, `name [mm]`, `name (m)`, `name m`.
    fn of_header(header: &str) -> Option<Self> {
        let h = header.trim().to_ascii_lowercase();
        let unit = if let Some(inner) = h
            .strip_suffix(']')
            .and_then(|s| s.rsplit_once('['))
            .or_else(|| h.strip_suffix(')').and_then(|s| s.rsplit_once('(')))
        {
            inner.1.trim().to_owned()
        } else {
            h.rsplit(['_', ' ']).next().unwrap_or("").to_owned()
        };
        match unit.as_str() {
            "m" => Some(Self::Metre),
            "mm" => Some(Self::Millimetre),
            _ => None,
        }
    }
}

impl MeasuredProfile {
    /// Reads a profile from CSV text; `source` names the file in messages.
    pub fn parse(source: &str, text: &str) -> Result<Self, ScenarioError> {
        let error = |line: Option<u64>, message: String| ScenarioError::Profile {
            file: source.to_owned(),
            line,
            message,
        };
        // Fields are trimmed as they are read, not by the reader: its trim rebuilds every
        // record, most of the time of a long file.
        let mut reader = csv::ReaderBuilder::new()
            .comment(Some(b'#'))
            .flexible(true)
            .has_headers(true)
            .from_reader(text.as_bytes());
        let mut headers = reader
            .headers()
            .map_err(|e| error(None, format!("cannot read the header: {e}")))?
            .clone();
        headers.trim();
        let header_line = headers.position().map_or(1, |p| p.line());
        let format = "the first row names a distance and an elevation column with their units, \
                      metres or millimetres (e.g. `distance_m,elevation_mm`)";
        if headers.len() < 2 {
            return Err(error(
                Some(header_line),
                format!("found {} column(s): {format}", headers.len()),
            ));
        }
        let mut units = [Unit::Metre; 2];
        for (c, unit) in units.iter_mut().enumerate() {
            *unit = Unit::of_header(&headers[c]).ok_or_else(|| {
                error(
                    Some(header_line),
                    format!("column {:?} gives no unit: {format}", &headers[c]),
                )
            })?;
        }
        let mut distance = Vec::new();
        let mut elevation = Vec::new();
        // One record, read into again and again: no allocation per row.
        let mut record = csv::StringRecord::new();
        loop {
            let more = reader.read_record(&mut record).map_err(|e| {
                let line = e.position().map(|p| p.line());
                error(line, format!("cannot read the row: {e}"))
            })?;
            if !more {
                break;
            }
            let line = record.position().map(|p| p.line());
            if record.iter().all(|f| f.trim().is_empty()) {
                continue;
            }
            if record.len() < 2 {
                return Err(error(
                    line,
                    "a row needs a distance and an elevation".to_owned(),
                ));
            }
            let mut values = [0.0; 2];
            for (c, value) in values.iter_mut().enumerate() {
                let text = record[c].trim();
                let v: f64 = text.parse().map_err(|_| {
                    error(line, format!("{} {text:?} is not a number", &headers[c]))
                })?;
                if !v.is_finite() {
                    return Err(error(
                        line,
                        format!(
                            "{} = {v} is not allowed: expected a finite number",
                            &headers[c]
                        ),
                    ));
                }
                *value = v * units[c].to_metres();
            }
            if let Some(&last) = distance.last()
                && values[0] <= last
            {
                return Err(error(
                    line,
                    format!(
                        "{} = {} does not increase (the row before gives {}): expected \
                         distances in increasing order",
                        &headers[0],
                        record[0].trim(),
                        last / units[0].to_metres()
                    ),
                ));
            }
            if distance.len() >= MAX_PROFILE_POINTS {
                return Err(error(
                    line,
                    format!("more than {MAX_PROFILE_POINTS} points"),
                ));
            }
            distance.push(values[0]);
            elevation.push(values[1]);
        }
        Self::from_points(source, &distance, &elevation)
    }

    /// A profile from distances (increasing) and elevations, m.
    pub fn from_points(
        source: &str,
        distance: &[f64],
        elevation: &[f64],
    ) -> Result<Self, ScenarioError> {
        let error = |message: String| ScenarioError::Profile {
            file: source.to_owned(),
            line: None,
            message,
        };
        let n = distance.len().min(elevation.len());
        if n < MIN_PROFILE_POINTS {
            return Err(error(format!(
                "{n} point(s): a profile needs at least {MIN_PROFILE_POINTS}"
            )));
        }
        if distance[..n].windows(2).any(|w| w[1] <= w[0])
            || !distance[..n]
                .iter()
                .chain(&elevation[..n])
                .all(|v| v.is_finite())
        {
            return Err(error(
                "distances must be finite and increasing, elevations finite".to_owned(),
            ));
        }
        let length = distance[n - 1] - distance[0];
        let spacing = length / (n - 1) as f64;
        let even = distance[..n]
            .windows(2)
            .all(|w| ((w[1] - w[0]) - spacing).abs() <= EVEN_SPACING_TOLERANCE * spacing);
        let mut heights: Vec<f64> = if even {
            elevation[..n].to_vec()
        } else {
            // Linear interpolation onto the mean spacing: the same number of points.
            let mut j = 0;
            (0..n)
                .map(|i| {
                    let s = distance[0] + i as f64 * spacing;
                    while j + 2 < n && distance[j + 1] < s {
                        j += 1;
                    }
                    let t = ((s - distance[j]) / (distance[j + 1] - distance[j])).clamp(0.0, 1.0);
                    elevation[j] + t * (elevation[j + 1] - elevation[j])
                })
                .collect()
        };
        let removed_slope = remove_line(&mut heights, spacing);
        Ok(Self {
            source: source.to_owned(),
            spacing,
            heights,
            file_points: n,
            resampled: !even,
            removed_slope,
            spectrum: OnceLock::new(),
        })
    }

    /// A profile already on an even grid with its line removed (what [`MeasuredProfile::heights`]
    /// gives): the same profile, bit for bit, where one is sent to another thread as numbers.
    pub fn from_even(source: &str, spacing: f64, heights: Vec<f64>) -> Result<Self, ScenarioError> {
        if heights.len() < MIN_PROFILE_POINTS
            || !(spacing.is_finite() && spacing > 0.0)
            || !heights.iter().all(|h| h.is_finite())
        {
            return Err(ScenarioError::Profile {
                file: source.to_owned(),
                line: None,
                message: format!(
                    "an even profile needs at least {MIN_PROFILE_POINTS} finite heights and a \
                     positive spacing"
                ),
            });
        }
        Ok(Self {
            source: source.to_owned(),
            spacing,
            file_points: heights.len(),
            heights,
            resampled: false,
            removed_slope: 0.0,
            spectrum: OnceLock::new(),
        })
    }

    /// Where the profile came from (a file name).
    pub fn source(&self) -> &str {
        &self.source
    }

    /// Grid spacing, m.
    pub fn spacing(&self) -> f64 {
        self.spacing
    }

    /// Elevations on the grid, mean and slope removed, m.
    pub fn heights(&self) -> &[f64] {
        &self.heights
    }

    /// Length from the first point to the last, m.
    pub fn length(&self) -> f64 {
        self.spacing * (self.heights.len() - 1) as f64
    }

    /// Points the file gave.
    pub fn file_points(&self) -> usize {
        self.file_points
    }

    /// Whether the file's spacing was uneven and the profile was resampled.
    pub fn resampled(&self) -> bool {
        self.resampled
    }

    /// The least-squares slope removed from the elevations, m/m.
    pub fn removed_slope(&self) -> f64 {
        self.removed_slope
    }

    /// Period of the road the profile makes: it repeats after its last point, one spacing on,
    /// m.
    pub fn period(&self) -> f64 {
        self.spacing * self.heights.len() as f64
    }

    /// The profile's smoothed PSD, computed by `compute` the first time it is asked: a profile
    /// is estimated once however many models are built on it.
    pub(crate) fn spectrum_with(
        &self,
        compute: impl FnOnce(&Self) -> Vec<[f64; 4]>,
    ) -> &[[f64; 4]] {
        self.spectrum.get_or_init(|| compute(self))
    }
}

/// The scenario's `road.profile`: a profile file's name, and the profile once it is read.
///
/// A scenario file or link carries the name only (TOML `road.profile = "FILE.csv"`, relative
/// to the scenario file); the command line reads the file, the app opens it. A scenario whose
/// profile has not been read does not validate.
#[derive(Clone, Debug)]
pub struct ProfileSource {
    name: String,
    profile: Option<Arc<MeasuredProfile>>,
}

impl PartialEq for ProfileSource {
    /// The same name and profile; the same shared profile is equal at once (the app compares
    /// its scenario every frame, and a profile may hold millions of heights).
    fn eq(&self, other: &Self) -> bool {
        self.name == other.name
            && match (&self.profile, &other.profile) {
                (Some(a), Some(b)) => Arc::ptr_eq(a, b) || a == b,
                (None, None) => true,
                _ => false,
            }
    }
}

impl ProfileSource {
    /// A profile named but not read.
    pub fn named(name: &str) -> Self {
        Self {
            name: name.to_owned(),
            profile: None,
        }
    }

    /// A profile that has been read, named by its source.
    pub fn read(profile: MeasuredProfile) -> Self {
        Self {
            name: profile.source.clone(),
            profile: Some(Arc::new(profile)),
        }
    }

    /// The same profile under the name a scenario gives it.
    pub fn renamed(mut self, name: &str) -> Self {
        name.clone_into(&mut self.name);
        self
    }

    /// The file's name as the scenario gives it.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The profile, once read.
    pub fn profile(&self) -> Option<&Arc<MeasuredProfile>> {
        self.profile.as_ref()
    }

    /// Reads the profile with `read` (the text of the file the name refers to, or a message),
    /// keeping the name.
    pub fn load(
        &mut self,
        read: impl FnOnce(&str) -> Result<String, String>,
    ) -> Result<(), ScenarioError> {
        let text = read(&self.name).map_err(|message| ScenarioError::Profile {
            file: self.name.clone(),
            line: None,
            message,
        })?;
        self.profile = Some(Arc::new(MeasuredProfile::parse(&self.name, &text)?));
        Ok(())
    }
}

impl Serialize for ProfileSource {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_str(&self.name)
    }
}

impl<'de> Deserialize<'de> for ProfileSource {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let name = String::deserialize(deserializer)?;
        Ok(Self::named(&name))
    }
}

/// Removes the least-squares line from `heights` on a grid of `spacing`; returns its slope.
fn remove_line(heights: &mut [f64], spacing: f64) -> f64 {
    let n = heights.len() as f64;
    let mid = 0.5 * (n - 1.0);
    let mean = heights.iter().sum::<f64>() / n;
    let (mut sxy, mut sxx) = (0.0, 0.0);
    for (i, h) in heights.iter().enumerate() {
        let x = i as f64 - mid;
        sxy += x * (h - mean);
        sxx += x * x;
    }
    let slope = if sxx > 0.0 { sxy / sxx } else { 0.0 };
    for (i, h) in heights.iter_mut().enumerate() {
        *h -= mean + slope * (i as f64 - mid);
    }
    slope / spacing
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn units_come_from_the_header() {
        for (h, u) in [
            ("distance_m", Some(Unit::Metre)),
            ("elevation_mm", Some(Unit::Millimetre)),
            ("x [mm]", Some(Unit::Millimetre)),
            ("z (m)", Some(Unit::Metre)),
            ("height m", Some(Unit::Metre)),
            ("height", None),
            ("slope", None),
        ] {
            assert_eq!(Unit::of_header(h), u, "{h}");
        }
    }

    #[test]
    fn a_line_is_removed_exactly() {
        let mut h: Vec<f64> = (0..11).map(|i| 3.0 + 0.5 * i as f64).collect();
        let slope = remove_line(&mut h, 0.25);
        assert!((slope - 2.0).abs() < 1e-12);
        assert!(h.iter().all(|v| v.abs() < 1e-12));
    }
}
