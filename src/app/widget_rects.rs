//! Where a few widgets were last drawn, for the browser test: egui paints onto one canvas, so a
//! test that drags a slider or clicks a button with the mouse must be told where it is (the web
//! backend has no accessibility tree to query). Natively nothing reads these.

use std::cell::RefCell;
use std::collections::BTreeMap;

thread_local! {
    static RECTS: RefCell<BTreeMap<&'static str, [f32; 4]>> = const { RefCell::new(BTreeMap::new()) };
}

/// Notes where the widget `name` was drawn this frame, in CSS pixels of the page: egui's points
/// times the UI scale (its zoom factor), whatever the device's pixel ratio (`display`).
pub fn note(ui: &egui::Ui, name: &'static str, response: &egui::Response) {
    note_rect(ui, name, response.rect);
}

/// Notes the rectangle `r` of the screen, points, as where `name` was drawn this frame.
pub fn note_rect(ui: &egui::Ui, name: &'static str, r: egui::Rect) {
    let zoom = ui.ctx().zoom_factor();
    RECTS.with(|m| {
        m.borrow_mut().insert(
            name,
            [
                r.min.x * zoom,
                r.min.y * zoom,
                r.max.x * zoom,
                r.max.y * zoom,
            ],
        );
    });
}

/// Every noted widget as JSON: `{"name": [left, top, right, bottom], …}` in CSS pixels.
pub fn exported() -> String {
    RECTS.with(|m| serde_json::to_string(&*m.borrow()).unwrap_or_default())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_noted_rect_is_exported_in_css_pixels() {
        let ctx = egui::Context::default();
        ctx.set_zoom_factor(2.0);
        let mut drawn = egui::Rect::NOTHING;
        let mut output = ctx.run_ui(egui::RawInput::default(), |ui| {
            let response = ui.button("a button");
            drawn = response.rect;
            note(ui, "button", &response);
        });
        // The font atlas is not uploaded anywhere here.
        output.textures_delta.clear();
        let json: BTreeMap<String, [f32; 4]> =
            serde_json::from_str(&exported()).expect("exported JSON reads back");
        let [l, t, r, b] = json["button"];
        assert!(drawn.width() > 0.0 && drawn.height() > 0.0, "{drawn:?}");
        // At zoom 2 a CSS pixel is half a point: every edge doubles.
        assert_eq!(
            [l, t, r, b],
            [
                drawn.min.x * 2.0,
                drawn.min.y * 2.0,
                drawn.max.x * 2.0,
                drawn.max.y * 2.0
            ]
        );
    }
}
