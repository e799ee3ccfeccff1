//! The road the app drives on when it is not synthetic: a measured profile opened with the file
//! picker or dropped on the page (a path or a dropped file natively), the way back to the
//! synthetic road, and the road's IRI and fitted ISO 8608 class shown beside the grade.

use egui::Ui;

use crate::physics::{
    MeasuredProfile, ProfileSource, RoadClass, RoughnessFit, Scenario, analyse_measured, iri,
};

use super::live::Live;

/// Whether a file's name is that of a road profile (CSV).
pub fn is_profile(name: &str) -> bool {
    name.to_ascii_lowercase().ends_with(".csv")
}

/// What the road section knows of the road (computed once per road, not per frame).
#[derive(Clone, Debug, PartialEq)]
struct RoadFacts {
    /// What the facts are for: the band, the seed and the profile's name (the grade scales
    /// them).
    key: (f64, f64, u64, Option<String>),
    /// IRI at `grade`, m/km.
    iri: f64,
    /// The grade the IRI was computed at (a synthetic road's IRI scales with `√Gd(n0)`).
    grade: RoadClass,
    /// A measured profile's ISO 8608 fit.
    fit: Option<RoughnessFit>,
}

/// The road file controls and their cache.
#[derive(Debug)]
pub struct RoadFiles {
    /// Native: the profile file to open.
    #[cfg_attr(target_arch = "wasm32", allow(dead_code))]
    path: String,
    facts: Option<RoadFacts>,
}

impl Default for RoadFiles {
    fn default() -> Self {
        Self {
            path: "tests/data/synthetic_grade_c.csv".to_owned(),
            facts: None,
        }
    }
}

impl RoadFiles {
    /// The profile line, the IRI and class, and the open and back buttons; edits the road of
    /// `s`. Returns a message when a file could not be used.
    pub fn ui(&mut self, ui: &mut Ui, s: &mut Scenario, live: &Live) -> Option<String> {
        let mut message = None;
        let shown = s.road.profile.as_ref().and_then(|p| p.profile()).map(|p| {
            format!(
                "measured {}: {:.0} m at {:.3} m, repeating",
                s.road.label(),
                p.period(),
                p.spacing()
            )
        });
        if let Some(shown) = shown {
            ui.horizontal_wrapped(|ui| {
                ui.label(shown);
                if ui
                    .button("Synthetic road")
                    .on_hover_text("Back to the ISO 8608 road of the grade and seed")
                    .clicked()
                {
                    s.road.profile = None;
                }
            });
        }
        let facts = self.facts_for(s, live);
        let mut text = format!("IRI {:.2} m/km", facts.iri);
        if let Some(f) = facts.fit {
            text += &format!(
                ", fitted class {} (Gd(n0) = {:.2e} m³, w = {:.2})",
                f.class, f.roughness, f.waviness
            );
        }
        ui.label(text).on_hover_text(
            "International Roughness Index: the average suspension stroke rate of the World \
             Bank's golden quarter car at 80 km/h over this road (ASTM E1926), in m/km; for a \
             measured profile, the ISO 8608 class its PSD fits",
        );
        if let Some(m) = self.open_ui(ui, s) {
            message = Some(m);
        }
        for (name, text) in dropped(ui.ctx()) {
            if let Some(m) = open_text(s, &name, &text) {
                message = Some(m);
            }
        }
        message
    }

    /// The facts of the live road, recomputed when it is another realisation or profile.
    fn facts_for(&mut self, s: &Scenario, live: &Live) -> RoadFacts {
        let road = live.road();
        let band = road.band();
        // Keyed without `summary()`, which sums a measured road's harmonics: this runs every
        // frame.
        let key = (
            band.0,
            band.1,
            road.seed(),
            road.measured().map(|p| p.source().to_owned()),
        );
        if self.facts.as_ref().is_none_or(|f| f.key != key) {
            self.facts = Some(match road.measured() {
                Some(p) => {
                    let analysis = analyse_measured(p, band);
                    RoadFacts {
                        key,
                        iri: analysis.iri.overall,
                        grade: road.grade(),
                        fit: analysis.fit,
                    }
                }
                None => {
                    let heights: Vec<f64> = road.grid_heights().map(|(_, h)| h).collect();
                    let spacing = road.period() / heights.len().max(1) as f64;
                    RoadFacts {
                        key,
                        iri: iri(&heights, spacing).overall,
                        grade: road.grade(),
                        fit: None,
                    }
                }
            });
        }
        let mut facts = self.facts.clone().unwrap_or(RoadFacts {
            key: (0.0, 0.0, 0, None),
            iri: 0.0,
            grade: s.road.grade,
            fit: None,
        });
        // A synthetic road's IRI is linear in its amplitude, √Gd(n0): the grade being set.
        if road.measured().is_none() {
            facts.iri *= (s.road.grade.roughness() / facts.grade.roughness()).sqrt();
        }
        facts
    }

    #[cfg(target_arch = "wasm32")]
    fn open_ui(&mut self, ui: &mut Ui, s: &mut Scenario) -> Option<String> {
        let mut message = None;
        let open = ui.button("Open road profile (CSV)…").on_hover_text(
            "Drive on a measured profile: CSV whose first row names a distance and an \
             elevation column with their units, metres or millimetres (distance_m,elevation_mm). \
             Or drop the file on the page",
        );
        super::widget_rects::note(ui, "open road profile", &open);
        if open.clicked()
            && let Err(e) = super::browser::pick_file(".csv,text/csv")
        {
            message = Some(e);
        }
        if let Some((name, text)) = super::browser::take_picked(is_profile) {
            message = open_text(s, &name, &text);
        }
        message
    }

    #[cfg(not(target_arch = "wasm32"))]
    fn open_ui(&mut self, ui: &mut Ui, s: &mut Scenario) -> Option<String> {
        let mut message = None;
        ui.horizontal(|ui| {
            let label = ui.label("profile");
            // Room for the button: a narrow panel must not widen to fit the field.
            let width = (ui.available_width() - 60.0).max(60.0);
            ui.add(egui::TextEdit::singleline(&mut self.path).desired_width(width))
                .labelled_by(label.id);
            if ui
                .button("Open")
                .on_hover_text(
                    "Drive on a measured profile: CSV whose first row names a distance and an \
                     elevation column with their units, metres or millimetres \
                     (distance_m,elevation_mm). Or drop the file on the window",
                )
                .clicked()
            {
                message = match std::fs::read_to_string(&self.path) {
                    Ok(text) => open_text(s, &self.path.clone(), &text),
                    Err(e) => Some(format!("cannot read {}: {e}", self.path)),
                };
            }
        });
        message
    }
}

/// Puts the profile of `text` (from the file `name`) on the road of `s`; a message if it
/// cannot be read or driven on (the road is then left as it was).
pub fn open_text(s: &mut Scenario, name: &str, text: &str) -> Option<String> {
    let profile = match MeasuredProfile::parse(name, text) {
        Ok(p) => p,
        Err(e) => return Some(format!("the profile was not opened: {e}")),
    };
    let mut trial = s.clone();
    trial.road.profile = Some(ProfileSource::read(profile));
    match trial.validate() {
        Ok(()) => {
            *s = trial;
            None
        }
        Err(e) => Some(format!("the profile was not opened: {e}")),
    }
}

/// Road profiles dropped on the window natively, by name and text (in the browser they arrive
/// through [`super::browser::take_picked`]).
#[cfg(not(target_arch = "wasm32"))]
fn dropped(ctx: &egui::Context) -> Vec<(String, String)> {
    let files = ctx.input(|i| i.raw.dropped_files.clone());
    files
        .iter()
        .filter_map(|f| {
            let name = f.path().display().to_string();
            if !is_profile(&name) {
                return None;
            }
            let text = match f.bytes() {
                Ok(bytes) => String::from_utf8_lossy(&bytes).into_owned(),
                Err(e) => format!("# could not read the file: {e}"),
            };
            Some((name, text))
        })
        .collect()
}

/// Files dropped on the page: each is read asynchronously and arrives through
/// [`super::browser::take_picked`] (a profile here, a scenario in the sharing section).
#[cfg(target_arch = "wasm32")]
fn dropped(ctx: &egui::Context) -> Vec<(String, String)> {
    for f in ctx.input(|i| i.raw.dropped_files.clone()) {
        super::browser::read_dropped(f);
    }
    Vec::new()
}
