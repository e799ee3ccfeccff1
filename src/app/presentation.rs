//! In front of a class: a light theme for projectors, a UI scale, a full-scene mode (F, Escape)
//! and the phone layout's width threshold. The settings live in [`Presentation`] in the state,
//! so a saved session or a link keeps them; this file applies them to egui and edits them.

use egui::{Context, Key, Ui};

use super::state::{Presentation, SCALE_RANGE, Theme};

/// Below this window width, points, the side panels start hidden and open from the top bar as
/// windows over the scene (a phone held upright is about 390 points wide; a 1280-pixel screen
/// at 150 % zoom, 853). Beside the scene, the panels at their narrowest (270 and 280 points,
/// where their rows and tables still fit) and the scene's 40 % need about 1000 points, which a
/// 1024-pixel projector or a 1280-pixel screen at 125 % zoom has.
pub const NARROW_WIDTH: f32 = 1000.0;

/// Whether the window is too narrow for the side panels beside the scene.
pub fn is_narrow(ctx: &Context) -> bool {
    ctx.content_rect().width() < NARROW_WIDTH
}

/// egui's theme for ours.
fn egui_theme(theme: Theme) -> egui::Theme {
    match theme {
        Theme::Dark => egui::Theme::Dark,
        Theme::Light => egui::Theme::Light,
    }
}

/// Applies the theme and scale of `p` to egui. `applied` is the scale this last set: a zoom
/// factor that has moved away from it since was changed outside the app (Ctrl +/−), and the
/// scale control follows it instead of undoing it.
pub fn apply(ctx: &Context, p: &mut Presentation, applied: &mut Option<f64>) {
    let theme = egui_theme(p.theme);
    if ctx.theme() != theme {
        ctx.set_theme(theme);
    }
    let (lo, hi) = SCALE_RANGE;
    let zoom = f64::from(ctx.zoom_factor());
    if *applied == Some(p.scale) && (zoom - p.scale).abs() > 1e-3 {
        p.scale = zoom;
    }
    p.scale = p.scale.clamp(lo, hi);
    if (zoom - p.scale).abs() > 1e-6 {
        // egui's zoom is single precision; the scale is a UI factor, not physics.
        ctx.set_zoom_factor(p.scale as f32);
    }
    *applied = Some(p.scale);
}

/// The keys: F toggles the full scene and Escape leaves it, unless a text field has the
/// keyboard (F is then a letter typed).
pub fn keys(ui: &Ui, p: &mut Presentation) {
    // Only a text field: a focused button or slider does not take letters.
    if ui.ctx().text_edit_focused() {
        return;
    }
    let (f, escape) = ui.input(|i| {
        (
            i.modifiers.is_none() && i.key_pressed(Key::F),
            i.key_pressed(Key::Escape),
        )
    });
    if f {
        p.full_scene = !p.full_scene;
    } else if escape {
        p.full_scene = false;
    }
}

/// The "Present" menu button. The menu stays open while its controls are used (a click on the
/// scale's number field closed it, so 1.5 could not be typed); a click outside closes it.
pub fn menu_button(ui: &mut Ui, p: &mut Presentation) {
    use egui::containers::menu::{MenuButton, MenuConfig};
    MenuButton::new("Present")
        .config(MenuConfig::new().close_behavior(egui::PopupCloseBehavior::CloseOnClickOutside))
        .ui(ui, |ui| menu_ui(ui, p));
}

/// Steps of the UI-scale slider: 1, 1.25, 1.5 … (dragging used to land on 1.85 or 1.41).
pub const SCALE_STEP: f64 = 0.25;

/// The presentation menu's contents: theme, scale and the full-scene switch.
pub fn menu_ui(ui: &mut Ui, p: &mut Presentation) {
    ui.horizontal(|ui| {
        ui.label("theme");
        ui.radio_value(&mut p.theme, Theme::Dark, "dark");
        ui.radio_value(&mut p.theme, Theme::Light, "light")
            .on_hover_text("Light panels read better on a projector");
    });
    let (lo, hi) = SCALE_RANGE;
    ui.add(
        egui::Slider::new(&mut p.scale, lo..=hi)
            .text("UI scale [×]")
            .step_by(SCALE_STEP)
            .fixed_decimals(2),
    )
    .on_hover_text("Everything larger, for the back of the room (Ctrl + and − also zoom)");
    if ui
        .button("Full scene (F)")
        .on_hover_text(
            "Only the scene and the plots: no side panels, no top bar. F or Escape leaves it",
        )
        .clicked()
    {
        p.full_scene = true;
        ui.close();
    }
}

/// The one control the full scene shows: a button back to the panels.
pub fn leave_full_scene_ui(ui: &mut Ui, p: &mut Presentation) {
    if ui
        .small_button("× leave full scene")
        .on_hover_text("Show the panels and the top bar again (F or Escape)")
        .clicked()
    {
        p.full_scene = false;
    }
}
