//! The value under the pointer or a finger: on a chart of several curves, the curve nearest the
//! pointer at the pointer's x, marked with a dot and labelled with its name and value to three
//! significant figures in its unit. egui_plot's own label shows only with the pointer on a
//! curve, with the plot's raw decimals, and a touch that holds still shows nothing; this one
//! follows the pointer's x anywhere over the plot and a finger held on it.
//!
//! The legend is put in the corner the curves leave emptiest, so that it covers none of them.

use egui::{Align2, Color32};
use egui_plot::{Corner, PlotPoint, PlotUi, Points, Text};

/// One curve as drawn: its name, colour and points in plot coordinates, ascending in x.
#[derive(Clone, Copy, Debug)]
pub struct Curve<'a> {
    /// Its name in the readout.
    pub name: &'a str,
    /// Its colour (the readout's dot takes it).
    pub colour: Color32,
    /// Its points, `[x, y]` in plot coordinates, ascending in x.
    pub points: &'a [[f64; 2]],
}

/// `curve`'s y at `x`, linear between its points; none outside its span.
pub fn value_at(points: &[[f64; 2]], x: f64) -> Option<f64> {
    let i = points.partition_point(|p| p[0] < x);
    match (i.checked_sub(1).and_then(|j| points.get(j)), points.get(i)) {
        (_, Some(b)) if b[0] == x => Some(b[1]),
        (Some(a), Some(b)) if b[0] > a[0] => {
            let t = (x - a[0]) / (b[0] - a[0]);
            Some(a[1] + t * (b[1] - a[1]))
        }
        _ => None,
    }
}

/// The curve whose value at the pointer's x is nearest the pointer, with that point: `(index,
/// [x, y])`.
pub fn nearest(curves: &[Curve<'_>], pointer: PlotPoint) -> Option<(usize, [f64; 2])> {
    curves
        .iter()
        .enumerate()
        .filter_map(|(i, c)| Some((i, value_at(c.points, pointer.x)?)))
        .min_by(|a, b| (a.1 - pointer.y).abs().total_cmp(&(b.1 - pointer.y).abs()))
        .map(|(i, y)| (i, [pointer.x, y]))
}

/// Marks the nearest curve's value under the pointer (or a finger held on the plot) in `plot`:
/// a dot in its colour and `name: value` at the top of the plot, `text(x, y)` giving the value
/// and where.
pub fn show(
    plot: &mut PlotUi<'_>,
    curves: &[Curve<'_>],
    text: impl Fn(f64, f64) -> String,
    ink: Color32,
) {
    let Some(pointer) = plot.pointer_coordinate() else {
        return;
    };
    let Some((i, [x, y])) = nearest(curves, pointer) else {
        return;
    };
    let curve = &curves[i];
    plot.points(
        Points::new("", vec![[x, y]])
            .radius(5.0)
            .color(curve.colour),
    );
    // At the top centre of the plot, not beside the point: beside it, a label ran off a
    // phone's narrow plot.
    let bounds = plot.plot_bounds();
    let top = PlotPoint::new(0.5 * (bounds.min()[0] + bounds.max()[0]), bounds.max()[1]);
    let label = egui::RichText::new(format!("{}: {}", curve.name, text(x, y)))
        .size(14.0)
        .strong()
        .color(ink);
    plot.text(Text::new("", top, label).anchor(Align2::CENTER_TOP));
}

/// The corner of the plot that `curves` leave emptiest (fewest points in its quarter-box;
/// the top right on a tie), for the legend; `y_floor` is a y the plot always includes (0 for
/// an RMS chart).
pub fn emptiest_corner(curves: &[&[[f64; 2]]], y_floor: Option<f64>) -> Corner {
    let all = curves.iter().flat_map(|c| c.iter());
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for p in all.clone() {
        x0 = x0.min(p[0]);
        x1 = x1.max(p[0]);
        y0 = y0.min(p[1]);
        y1 = y1.max(p[1]);
    }
    if let Some(f) = y_floor {
        y0 = y0.min(f);
        y1 = y1.max(f);
    }
    if !(x1 > x0 && y1 > y0) {
        return Corner::RightTop;
    }
    // A corner's box: 45 % of the width and 40 % of the height.
    let in_box = |p: &[f64; 2], right: bool, top: bool| {
        let (u, v) = ((p[0] - x0) / (x1 - x0), (p[1] - y0) / (y1 - y0));
        (if right { u >= 0.55 } else { u <= 0.45 }) && (if top { v >= 0.6 } else { v <= 0.4 })
    };
    [
        (Corner::RightTop, true, true),
        (Corner::LeftTop, false, true),
        (Corner::RightBottom, true, false),
        (Corner::LeftBottom, false, false),
    ]
    .into_iter()
    .min_by_key(|&(_, right, top)| all.clone().filter(|p| in_box(p, right, top)).count())
    .map_or(Corner::RightTop, |(c, _, _)| c)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_between_points_are_linear_and_none_outside() {
        let pts = [[0.0, 0.0], [1.0, 10.0], [3.0, 30.0]];
        assert_eq!(value_at(&pts, 0.5), Some(5.0));
        assert_eq!(value_at(&pts, 1.0), Some(10.0));
        assert_eq!(value_at(&pts, 2.0), Some(20.0));
        assert_eq!(value_at(&pts, 3.0), Some(30.0));
        assert_eq!(value_at(&pts, -0.1), None);
        assert_eq!(value_at(&pts, 3.1), None);
    }

    #[test]
    fn the_nearest_curve_at_the_pointers_x_is_picked() {
        let low = [[0.0, 1.0], [10.0, 1.0]];
        let high = [[0.0, 5.0], [10.0, 9.0]];
        let curves = [
            Curve {
                name: "low",
                colour: Color32::RED,
                points: &low,
            },
            Curve {
                name: "high",
                colour: Color32::BLUE,
                points: &high,
            },
        ];
        // Far from both curves' points, the nearest at x = 5 is picked all the same.
        assert_eq!(
            nearest(&curves, PlotPoint::new(5.0, 2.0)),
            Some((0, [5.0, 1.0]))
        );
        assert_eq!(
            nearest(&curves, PlotPoint::new(5.0, 6.5)),
            Some((1, [5.0, 7.0]))
        );
        assert_eq!(nearest(&curves, PlotPoint::new(11.0, 6.0)), None);
    }

    #[test]
    fn the_legend_goes_where_no_curve_is() {
        // Rising curves fill the top right and the bottom left.
        let rising: Vec<[f64; 2]> = (0..=10).map(|i| [f64::from(i), f64::from(i)]).collect();
        let corner = emptiest_corner(&[&rising], Some(0.0));
        assert!(
            matches!(corner, Corner::LeftTop | Corner::RightBottom),
            "{corner:?}"
        );
        // A curve high on the left leaves the bottom... and the top right empty.
        let falling: Vec<[f64; 2]> = (0..=10)
            .map(|i| [f64::from(i), f64::from(10 - i)])
            .collect();
        let corner = emptiest_corner(&[&falling], Some(0.0));
        assert!(
            matches!(corner, Corner::RightTop | Corner::LeftBottom),
            "{corner:?}"
        );
    }
}
