//! The colours and labels of the observation points, shared by the app and the SVG figures so
//! that a point looks the same everywhere. Plain RGB: no UI or plotting types here.

/// Colours of observation points #1, #2, #3 and further (repeating after the last), RGB.
pub const POINT_COLOURS: [(u8, u8, u8); 6] = [
    (220, 50, 47),
    (38, 139, 210),
    (133, 153, 0),
    (150, 80, 170),
    (230, 140, 0),
    (90, 90, 90),
];

/// The colour of observation point `i` (0-based), RGB.
pub fn point_colour(i: usize) -> (u8, u8, u8) {
    POINT_COLOURS[i % POINT_COLOURS.len()]
}
