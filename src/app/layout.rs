//! The layout policy: how wide the side panels are beside the scene, and the windows they
//! become in a narrow (phone or zoomed) window. (Where the narrow layout starts is
//! [`super::presentation::NARROW_WIDTH`].)

/// The most of the window's width the two side panels take together, their frames included:
/// the scene's panel keeps 40 % inside its margins (at 1280 points the controls get 318 and
/// their sliders 88).
const SIDE_PANELS_SHARE: f32 = 0.58;
/// Points a side panel takes beyond its content's width (its margins and separator).
const PANEL_FRAME: f32 = 7.0;
/// The narrowest the controls panel gets, points: its rows with 50-point sliders.
const CONTROLS_MIN_WIDTH: f32 = 270.0;
/// The narrowest the readouts panel gets, points.
const READOUTS_MIN_WIDTH: f32 = 280.0;

/// The least height the scene keeps, points: its header, a world band the truck fits in and a
/// row of legends.
pub const SCENE_MIN_HEIGHT: f32 = 240.0;
/// The least height of the plots below the scene (their tabs included), points: two
/// time-history plots that each label several values.
pub const PLOTS_MIN_HEIGHT: f32 = 400.0;

/// The widths of the controls and readouts panels beside the scene in a window `width` points
/// wide, points: the side panels leave the scene at least 40 % of the window (at 125–150 % zoom
/// on a 1280-pixel screen, 1024–853 points, their 300 + 400 points left it a strip). The
/// controls keep the 270 points their rows need with the shortest sliders; the readouts take
/// the rest of the share (their tables wrap their names to fit).
pub fn side_panel_widths(width: f32) -> (f32, f32) {
    let share = SIDE_PANELS_SHARE * width;
    let controls = (3.0 / 7.0 * share).max(CONTROLS_MIN_WIDTH);
    let readouts = (share - controls - 2.0 * PANEL_FRAME).max(READOUTS_MIN_WIDTH);
    (controls, readouts)
}

/// The controls' slider length in a panel or window `panel` points wide, points: shorter in a
/// panel squeezed by a small or zoomed window, so their labels fit (the panel's widest row is
/// 230 points besides its slider).
pub fn slider_width_in(panel: f32) -> f32 {
    (panel - 230.0).clamp(50.0, 100.0)
}

/// The width of the panels' windows in a narrow window `screen` points wide, points.
pub fn narrow_window_width(screen: f32) -> f32 {
    (screen - 16.0).clamp(200.0, 360.0)
}

/// Whether in a narrow window `screen` points wide the two panels' windows fit side by side.
pub fn narrow_windows_side_by_side(screen: f32) -> bool {
    screen >= 2.0 * narrow_window_width(screen) + 24.0
}
