//! One source for the page's pixel size and its pixels per point.
//!
//! eframe sizes the canvas's backing store from the browser's device-pixel box (its resize
//! observer) but takes the pixels per point from `window.devicePixelRatio`, and headless
//! Chromium does not keep the two consistent: with Playwright's `deviceScaleFactor: 2` the store
//! stays at CSS size while the ratio reads 2 (the app laid out at half the width, drawn twice
//! as large as where the pointer lands), with `--force-device-scale-factor=2` the store doubles
//! while the ratio reads 1 (laid out at twice the width, tiny text). eframe maps the pointer
//! as one point per `zoom` CSS pixels whatever the ratio, so the app takes the ratio from the
//! store it is actually drawn into: `native pixels per point = store width / CSS width`, and a
//! screen of `CSS size / zoom` points. Layout, picture and pointer then agree in every case.

use std::cell::Cell;

use egui::{Pos2, RawInput, Rect, Vec2, ViewportId};

/// Makes one point `zoom` CSS pixels, whatever `devicePixelRatio` says: the pixels per point
/// follow the backing store (`backing_width` device pixels across `css` CSS pixels), the
/// screen the CSS size. Leaves `raw` as it is when either size is not known yet (0).
pub fn consistent_input(raw: &mut RawInput, backing_width: u32, css: Vec2, zoom: f32) {
    if backing_width == 0 || !(css.x > 0.0 && css.y > 0.0 && zoom > 0.0) {
        return;
    }
    // The width's ratio: the height's can differ by the store's rounding (under a pixel).
    let ratio = backing_width as f32 / css.x;
    raw.viewports
        .entry(ViewportId::ROOT)
        .or_default()
        .native_pixels_per_point = Some(ratio);
    raw.screen_rect = Some(Rect::from_min_size(Pos2::ZERO, css / zoom));
}

/// What the app last drew with, for the browser test.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Display {
    /// egui's pixels per point (zoom × native).
    pub pixels_per_point: f32,
    /// The native pixels per point (device pixels per CSS pixel, as the app took it).
    pub native_pixels_per_point: f32,
    /// The UI scale (egui's zoom factor).
    pub zoom: f32,
    /// The screen's width, points.
    pub width_points: f32,
}

thread_local! {
    static LAST: Cell<Display> = const { Cell::new(Display {
        pixels_per_point: 0.0,
        native_pixels_per_point: 0.0,
        zoom: 0.0,
        width_points: 0.0,
    }) };
}

/// Notes what this frame draws with.
pub fn note(ctx: &egui::Context) {
    LAST.with(|d| {
        d.set(Display {
            pixels_per_point: ctx.pixels_per_point(),
            native_pixels_per_point: ctx.native_pixels_per_point().unwrap_or(1.0),
            zoom: ctx.zoom_factor(),
            width_points: ctx.content_rect().width(),
        });
    });
}

/// The last frame's [`Display`] as JSON: `pixels_per_point`, `native_pixels_per_point`, `zoom`,
/// `width_points`.
pub fn exported() -> String {
    let d = LAST.with(Cell::get);
    serde_json::json!({
        "pixels_per_point": d.pixels_per_point,
        "native_pixels_per_point": d.native_pixels_per_point,
        "zoom": d.zoom,
        "width_points": d.width_points,
    })
    .to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The frame egui lays out for a 1280 × 720 CSS-pixel canvas whose store is `store` pixels
    /// wide while the browser reports `dpr`, at UI scale `zoom`: (pixels per point, width in
    /// points).
    fn frame(store: u32, dpr: f32, zoom: f32) -> (f32, f32) {
        let ctx = egui::Context::default();
        ctx.set_zoom_factor(zoom);
        let mut width = 0.0;
        // Two frames: egui takes a changed zoom's first frame's screen from the last one's.
        for _ in 0..2 {
            // What eframe hands the hook: the store over zoom × dpr, dpr as the native ratio.
            let mut raw = RawInput {
                screen_rect: Some(Rect::from_min_size(
                    Pos2::ZERO,
                    Vec2::new(store as f32, store as f32 * 0.5625) / (zoom * dpr),
                )),
                ..RawInput::default()
            };
            raw.viewports
                .entry(ViewportId::ROOT)
                .or_default()
                .native_pixels_per_point = Some(dpr);
            consistent_input(&mut raw, store, Vec2::new(1280.0, 720.0), ctx.zoom_factor());
            let mut out = ctx.run_ui(raw, |ui| width = ui.ctx().content_rect().width());
            out.textures_delta.clear();
        }
        (ctx.pixels_per_point(), width)
    }

    #[test]
    fn the_layout_is_css_pixels_and_the_ratio_the_stores() {
        // A consistent browser, and both of headless Chromium's inconsistent ones.
        for (store, dpr, ratio) in [
            (1280, 1.0, 1.0),
            (2560, 2.0, 2.0),
            (1280, 2.0, 1.0),
            (2560, 1.0, 2.0),
        ] {
            for zoom in [1.0, 1.5] {
                let (ppp, width) = frame(store, dpr, zoom);
                assert!(
                    (ppp - zoom * ratio).abs() < 1e-5,
                    "{store} px, DPR {dpr}: ppp {ppp}"
                );
                assert!(
                    (width * zoom - 1280.0).abs() < 0.05,
                    "{store} px, DPR {dpr}: {width} pt"
                );
            }
        }
    }

    #[test]
    fn unknown_sizes_leave_the_input_alone() {
        let mut raw = RawInput::default();
        let before = raw.clone();
        consistent_input(&mut raw, 0, Vec2::new(1280.0, 720.0), 1.0);
        consistent_input(&mut raw, 1280, Vec2::ZERO, 1.0);
        assert_eq!(raw.screen_rect, before.screen_rect);
        assert_eq!(
            raw.viewport().native_pixels_per_point,
            before.viewport().native_pixels_per_point
        );
    }
}
