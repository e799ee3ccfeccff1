//! The app's one serialisable state: the scenario being shown plus how it is shown.
//!
//! Everything here is what a link or a saved session reproduces; the physics objects built from
//! it live in [`super::live::Live`], outside the state.

use serde::{Deserialize, Serialize};

use crate::physics::Scenario;

pub use super::draw::Viewpoint;

/// Playback of the animation and how the scene draws it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Playback {
    /// Whether the simulation advances.
    pub playing: bool,
    /// Simulated seconds per wall-clock second (slow motion below 1).
    pub rate: f64,
    /// Factor on the drawn rigid motion: the road, the body and axles, the braces and the
    /// beam's rigid motion on the braces; `None`: automatic, so that the truck keeps within a
    /// few degrees of pitch and in frame ([`super::motion_scale`]).
    pub exaggeration: Option<f64>,
    /// Factor on the drawn elastic deflection of the beam about its rigid motion on the
    /// braces; `None`: automatic, so that the largest bending shows at a few per cent of the
    /// beam's length ([`super::bending::BeamSamples::auto_bending`]).
    pub bending_exaggeration: Option<f64>,
    /// Where the scene is seen from: the roadside, or riding with the truck (every motion
    /// relative to the truck bed).
    pub viewpoint: Viewpoint,
}

impl Default for Playback {
    fn default() -> Self {
        Self {
            playing: true,
            rate: 1.0,
            exaggeration: None,
            bending_exaggeration: None,
            viewpoint: Viewpoint::default(),
        }
    }
}

/// Which plot the lower half of the window shows: the key of one of the registered views
/// ([`super::views::plot_views`]), as it appears in a link (`tab=psd`).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(transparent)]
pub struct PlotTab(String);

impl Default for PlotTab {
    fn default() -> Self {
        Self(super::views::DEFAULT_VIEW.to_owned())
    }
}

impl PlotTab {
    /// The tab of the view with key `key`, if a view has that key.
    pub fn of_key(key: &str) -> Option<Self> {
        super::views::plot_view_keys()
            .contains(&key)
            .then(|| Self(key.to_owned()))
    }

    /// The tab's name in a link.
    pub fn key(&self) -> &str {
        &self.0
    }
}

/// The whole app state.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct State {
    /// The scenario in use (always a valid one: edits that fail validation are not applied).
    pub scenario: Scenario,
    /// Animation playback.
    pub playback: Playback,
    /// Whether the two braces get their own stiffness sliders.
    pub separate_braces: bool,
    /// The plot shown.
    pub tab: PlotTab,
    /// The quantity the shown chart plots, when it is not the charts' first (displacement).
    pub quantity: Option<crate::physics::Quantity>,
    /// How the window is shown in front of a class (theme, scale, full scene).
    pub presentation: Presentation,
}

/// The colour theme of the panels (the scene draws its own sky and road either way).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Theme {
    /// egui's dark panels.
    #[default]
    Dark,
    /// Light panels: dark text on white reads better on a projector.
    Light,
}

impl Theme {
    /// Both themes, in the order a control offers them.
    pub const ALL: [Self; 2] = [Self::Dark, Self::Light];

    /// The theme's name in a link (`theme=light`).
    pub fn key(self) -> &'static str {
        match self {
            Self::Dark => "dark",
            Self::Light => "light",
        }
    }

    /// The theme named `key` in a link, if any.
    pub fn of_key(key: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|t| t.key() == key)
    }
}

/// Smallest and largest UI scale offered (a factor on egui's zoom).
pub const SCALE_RANGE: (f64, f64) = (0.75, 2.0);
/// The playback rates a link or a typed value may set (the slider offers 0.1–2).
pub const RATE_LIMITS: (f64, f64) = (0.01, 10.0);
/// The motion exaggerations a link or a typed value may set (the slider offers 1–500).
pub const MOTION_LIMITS: (f64, f64) = (0.1, 1e4);

/// How the window is shown in front of a class.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Presentation {
    /// The panels' colour theme.
    pub theme: Theme,
    /// Factor on the size of everything (egui's zoom factor), within [`SCALE_RANGE`].
    pub scale: f64,
    /// Whether only the scene and plots show: no side panels, no top bar.
    pub full_scene: bool,
}

impl Default for Presentation {
    fn default() -> Self {
        Self {
            theme: Theme::Dark,
            scale: 1.0,
            full_scene: false,
        }
    }
}
