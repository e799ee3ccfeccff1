//! Sharing: the link (URL fragment) of the current scenario, and scenario save/load as the TOML
//! the CLI reads (`beamride rms --scenario FILE.toml`). In the browser, save downloads a file and
//! load opens the file picker; natively both use a path.

use egui::Ui;

use crate::physics::Scenario;

use super::fragment;
use super::state::State;

/// What the user asked for.
#[derive(Clone, Debug, PartialEq)]
pub enum SharingRequest {
    /// Use this scenario (read from TOML).
    Load(Box<Scenario>),
    /// Open this link (a fragment).
    OpenLink(String),
    /// Something failed; show this.
    Failed(String),
}

/// The sharing section.
#[derive(Debug)]
pub struct Sharing {
    /// The TOML editor's text.
    pub toml_text: String,
    /// A pasted link or fragment to open.
    pub link_text: String,
    /// Native: the file to save to or load from.
    #[cfg_attr(target_arch = "wasm32", allow(dead_code))]
    path: String,
    /// A short note of what happened last (saved, loaded).
    note: String,
    /// The state the link and TOML below were made for (they are not rebuilt every frame).
    cache: Option<(State, String, String)>,
}

impl Default for Sharing {
    fn default() -> Self {
        Self {
            toml_text: String::new(),
            link_text: String::new(),
            path: "scenario.toml".to_owned(),
            note: String::new(),
            cache: None,
        }
    }
}

/// Reads scenario TOML text, with a message listing every problem if it is not valid (and
/// saying that it was not loaded).
pub fn scenario_from_toml(text: &str) -> Result<Scenario, String> {
    Scenario::from_toml_all(text).map_err(|problems| match problems.as_slice() {
        [one] => format!("the scenario was not loaded: {one}"),
        many => {
            let list: Vec<String> = many
                .iter()
                .enumerate()
                .map(|(i, e)| format!("({}) {e}", i + 1))
                .collect();
            format!(
                "the scenario was not loaded: {} problems: {}",
                many.len(),
                list.join("; ")
            )
        }
    })
}

impl Sharing {
    /// The request of scenario TOML `text`: load it (the note then says `done`), or the
    /// message of its problems (the note then says it was not loaded).
    fn read(&mut self, text: &str, done: &str) -> SharingRequest {
        match scenario_from_toml(text) {
            Ok(s) => {
                self.note = done.to_owned();
                SharingRequest::Load(Box::new(s))
            }
            Err(e) => {
                self.note = "not loaded: see the message above".to_owned();
                SharingRequest::Failed(e)
            }
        }
    }

    /// Shows the section.
    pub fn ui(&mut self, ui: &mut Ui, state: &State) -> Option<SharingRequest> {
        let mut request = None;
        if self.cache.as_ref().is_none_or(|(s, _, _)| s != state) {
            let frag = fragment::to_fragment(state);
            self.cache = Some((state.clone(), link_for(&frag), state.scenario.to_toml()));
        }
        let (link, toml) = match &self.cache {
            Some((_, link, toml)) => (link.clone(), toml.clone()),
            None => (String::new(), String::new()),
        };
        let label = ui.label("Link to this view:");
        ui.add(
            egui::TextEdit::singleline(&mut link.as_str())
                .desired_width(f32::INFINITY)
                .font(egui::TextStyle::Monospace),
        )
        .labelled_by(label.id);
        if ui
            .button("Copy link")
            .on_hover_text("The whole scenario is in the part after #")
            .clicked()
        {
            ui.ctx().copy_text(link.clone());
            self.note = "link copied".to_owned();
        }
        ui.horizontal(|ui| {
            let field = ui
                .add(
                    egui::TextEdit::singleline(&mut self.link_text)
                        .hint_text("paste a link or #fragment")
                        .desired_width(170.0),
                )
                .on_hover_text("paste a link or #fragment, then Enter or Open link")
                .labelled_by(label.id);
            let entered = field.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
            if ui.button("Open link").clicked() || entered {
                let text = self.link_text.trim();
                let frag = text.split_once('#').map_or(text, |(_, f)| f).to_owned();
                request = Some(SharingRequest::OpenLink(frag));
            }
        });
        ui.separator();
        if let Some(r) = self.file_ui(ui, &toml) {
            request = Some(r);
        }
        egui::CollapsingHeader::new("Scenario TOML").show(ui, |ui| {
            let label = ui.label("edit, then Apply TOML:");
            if self.toml_text.is_empty() {
                self.toml_text = toml.clone();
            }
            ui.add(
                egui::TextEdit::multiline(&mut self.toml_text)
                    .font(egui::TextStyle::Monospace)
                    .desired_rows(10)
                    .desired_width(f32::INFINITY),
            )
            .labelled_by(label.id);
            ui.horizontal(|ui| {
                if ui.button("Apply TOML").clicked() {
                    request = Some(self.read(&self.toml_text.clone(), "scenario applied"));
                }
                if ui.button("Show current").clicked() {
                    self.toml_text = toml.clone();
                }
            });
        });
        if !self.note.is_empty() {
            ui.small(&self.note);
        }
        request
    }

    #[cfg(target_arch = "wasm32")]
    fn file_ui(&mut self, ui: &mut Ui, toml: &str) -> Option<SharingRequest> {
        let mut request = None;
        ui.horizontal(|ui| {
            let save = ui
                .button("Save TOML…")
                .on_hover_text("Download the scenario as TOML (the CLI reads it with --scenario)");
            super::widget_rects::note(ui, "save toml", &save);
            if save.clicked() {
                match super::browser::download("beamride-scenario.toml", toml) {
                    Ok(()) => self.note = "scenario downloaded".to_owned(),
                    Err(e) => request = Some(SharingRequest::Failed(e)),
                }
            }
            let load = ui
                .button("Load TOML…")
                .on_hover_text("Open a scenario TOML file");
            super::widget_rects::note(ui, "load toml", &load);
            if load.clicked()
                && let Err(e) = super::browser::pick_file(".toml,text/plain")
            {
                request = Some(SharingRequest::Failed(e));
            }
        });
        // Any file but a road profile (CSV) is read as a scenario.
        if let Some((_, text)) =
            super::browser::take_picked(|name| !super::road_file::is_profile(name))
        {
            request = Some(self.read(&text, "scenario loaded"));
        }
        request
    }

    #[cfg(not(target_arch = "wasm32"))]
    fn file_ui(&mut self, ui: &mut Ui, toml: &str) -> Option<SharingRequest> {
        let mut request = None;
        ui.horizontal(|ui| {
            let label = ui.label("file");
            ui.add(egui::TextEdit::singleline(&mut self.path).desired_width(180.0))
                .labelled_by(label.id);
        });
        ui.horizontal(|ui| {
            if ui
                .button("Save TOML")
                .on_hover_text("Write the scenario to the file (the CLI reads it with --scenario)")
                .clicked()
            {
                match std::fs::write(&self.path, toml) {
                    Ok(()) => self.note = format!("saved {}", self.path),
                    Err(e) => {
                        request = Some(SharingRequest::Failed(format!(
                            "cannot write {}: {e}",
                            self.path
                        )));
                    }
                }
            }
            if ui.button("Load TOML").clicked() {
                request = Some(match std::fs::read_to_string(&self.path) {
                    Ok(text) => self.read(&text, &format!("loaded {}", self.path)),
                    Err(e) => SharingRequest::Failed(format!("cannot read {}: {e}", self.path)),
                });
            }
        });
        request
    }
}

#[cfg(target_arch = "wasm32")]
fn link_for(fragment: &str) -> String {
    format!("{}#{fragment}", super::browser::page_address())
}

#[cfg(not(target_arch = "wasm32"))]
fn link_for(fragment: &str) -> String {
    format!("#{fragment}")
}
