//! What the plot tabs share in how they draw their plots: their size (the width of the panel
//! less a margin on the right, so the last tick label, centred on the plot's right edge, is not
//! cut by the panel); the grids and labels of their linear value axes and their log10 axes; and
//! what a short plot leaves out (a legend that does not fit, a y-axis label longer than the
//! plot is high) so that its texts stay apart.

use egui_plot::{GridInput, GridMark, Plot, uniform_grid_spacer};

use super::bending::nice_at_least;

/// Room kept right of a plot, points.
pub const RIGHT_MARGIN: f32 = 16.0;

/// Width of a plot in `ui`, points.
pub fn width(ui: &egui::Ui) -> f32 {
    (ui.available_width() - RIGHT_MARGIN).max(100.0)
}

/// Height of a plot filling what is left of `ui`'s height, points (at least `min`).
pub fn remaining_height(ui: &egui::Ui, min: f32) -> f32 {
    (ui.available_height() - 4.0).max(min)
}

/// Points a row of egui_plot's legend takes, and its frame around the rows.
const LEGEND_ROW: f32 = 18.0;
const LEGEND_FRAME: f32 = 12.0;
/// Points of a plot's height outside its frame: the time axis's tick labels and its label.
const X_AXIS_HEIGHT: f32 = 40.0;
/// Points a character of an axis label takes, about ("RMS displacement [mm]" is 138).
const LABEL_CHARACTER: f32 = 6.6;
/// Points of a plot's height a y-axis label may not take: it may reach into the time axis's
/// room, not past the plot.
const LABEL_MARGIN: f32 = 20.0;

/// `plot` with `legend` if its `entries` rows fit in the frame of a plot `height` points high.
/// In a short plot (a small window's) the legend ran past the frame over the tick labels;
/// without it the curves keep the colours of the scene's points and axles, and hovering one
/// names it.
pub fn legend_if_it_fits<'a>(
    plot: Plot<'a>,
    legend: egui_plot::Legend,
    height: f32,
    entries: usize,
) -> Plot<'a> {
    if entries as f32 * LEGEND_ROW + LEGEND_FRAME <= height - X_AXIS_HEIGHT {
        plot.legend(legend)
    } else {
        plot
    }
}

/// The y-axis label `full` if it fits along a plot `height` points high, else
/// `short` (its unit): turned along the axis, a longer label ran past the frame into the texts
/// above and below the plot.
pub fn y_label(full: String, short: &str, height: f32) -> String {
    if full.chars().count() as f32 * LABEL_CHARACTER <= height - LABEL_MARGIN {
        full
    } else {
        short.to_owned()
    }
}

/// Points between two labels at which egui_plot draws them fully (it hides labels closer than
/// 20 points and fades them up to 30).
const LABEL_SPACING: f64 = 30.0;
/// Points of egui_plot's finest grid step (`Plot::grid_spacing`'s minimum, whose size in plot
/// units is [`GridInput::base_step_size`]).
const FINEST_SPACING: f64 = 8.0;

/// The next 1-2-5 step after `step` (itself 1, 2 or 5 times a power of ten).
fn next_one_two_five(step: f64) -> f64 {
    nice_at_least(step * 1.5)
}

/// The grid's three steps for a finest step of at least `base` plot units (8 points): the
/// finest 1-2-5 step, the first of its 1-2-5 multiples at least [`LABEL_SPACING`] points apart
/// (the labelled one), and the next 1-2-5 multiple of that. Each divides the next, so coarser
/// lines and labels fall on finer ones.
pub fn one_two_five_steps(base: f64) -> [f64; 3] {
    let finest = nice_at_least(base);
    let multiple_of = |step: f64, of: f64| ((step / of).round() * of - step).abs() < 1e-9 * step;
    let mut labelled = finest;
    while labelled < base * LABEL_SPACING / FINEST_SPACING || !multiple_of(labelled, finest) {
        labelled = next_one_two_five(labelled);
    }
    let mut coarsest = next_one_two_five(labelled);
    while !multiple_of(coarsest, labelled) {
        coarsest = next_one_two_five(coarsest);
    }
    [finest, labelled, coarsest]
}

/// A grid of 1-2-5 steps (1, 2, 5, 10, 20, …) whose labels are 30–80 points apart:
/// egui_plot's default grid steps by tens only, so a plot 130 points high showing ±45 mm had
/// its 10 mm labels too close to draw and its next ones, every 100 mm, outside but for the 0.
fn one_two_five_grid() -> impl Fn(GridInput) -> Vec<GridMark> {
    uniform_grid_spacer(|input| one_two_five_steps(input.base_step_size))
}

/// `plot` with the 1-2-5 grid on its y axis and labels that print its steps exactly.
pub fn one_two_five_y(plot: Plot<'_>) -> Plot<'_> {
    plot.y_grid_spacer(one_two_five_grid())
        .y_axis_formatter(|mark, _| axis_number(mark.value, mark.step_size))
}

/// `plot` with the 1-2-5 grid on its x axis too, and labels that print its steps exactly: the
/// time histories' axis, whose default decade grid showed only "0" between 6 and 9 s.
pub fn one_two_five_x(plot: Plot<'_>) -> Plot<'_> {
    plot.x_grid_spacer(one_two_five_grid())
        .x_axis_formatter(|mark, _| axis_number(mark.value, mark.step_size))
}

/// `plot` with a grid of whole decades on its x axis, a log10 scale: its 1-2-5 grid in whole
/// decades (1, 2, 5 … decades between labels, 30 points apart or more). egui_plot's default
/// steps from one decade to ten, so a phone's brace chart of five decades, 55 points each,
/// labelled only 1e10.
pub fn decades_x(plot: Plot<'_>) -> Plot<'_> {
    plot.x_grid_spacer(uniform_grid_spacer(|input| {
        one_two_five_steps(input.base_step_size).map(|step| step.max(1.0))
    }))
}

/// The label of a grid mark at `value` on a grid of `step` (1, 2 or 5 times a power of ten):
/// the decimals the step needs. egui_plot's default rounds the decimals of
/// log10(step), which gives 0.5 none: a ±1 mm plot read "-1, -0, 0, 0, 1". A mark a rounding
/// error off zero prints as zero, not "-0.0".
pub fn axis_number(value: f64, step: f64) -> String {
    let decimals = (-step.log10() - 1e-9).ceil().max(0.0) as usize;
    let value = if value.abs() < 1e-6 * step {
        0.0
    } else {
        value
    };
    format!("{value:.decimals$}")
}

/// A hover label for a plot's curves: the curve's name and the nearest point's coordinates as
/// `x` and `y` say (egui_plot shows none without one).
pub fn hover_label<'a>(
    x: impl Fn(f64) -> String + 'a,
    y: impl Fn(f64) -> String + 'a,
) -> impl Fn(&egui_plot::HoverPosition<'_>) -> Option<String> + 'a {
    move |pos| match pos {
        egui_plot::HoverPosition::NearDataPoint {
            plot_name,
            position,
            ..
        } if !plot_name.is_empty() => {
            Some(format!("{plot_name}\n{}\n{}", x(position.x), y(position.y)))
        }
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hover_labels_name_the_curve_near_the_pointer_only() {
        let label = hover_label(|t| format!("t = {t:.1} s"), |y| format!("{y:.2} mm"));
        let near = egui_plot::HoverPosition::NearDataPoint {
            plot_name: "#1",
            position: egui_plot::PlotPoint::new(1.25, -3.5),
            index: 7,
        };
        assert_eq!(label(&near).as_deref(), Some("#1\nt = 1.2 s\n-3.50 mm"));
        let elsewhere = egui_plot::HoverPosition::Elsewhere {
            position: egui_plot::PlotPoint::new(0.0, 0.0),
        };
        assert_eq!(label(&elsewhere), None);
    }

    #[test]
    fn axis_labels_print_every_step_exactly() {
        let labels = |step: f64| -> Vec<String> {
            (-2..=2)
                .map(|k| axis_number(f64::from(k) * step, step))
                .collect()
        };
        assert_eq!(labels(0.5), ["-1.0", "-0.5", "0.0", "0.5", "1.0"]);
        assert_eq!(labels(0.05), ["-0.10", "-0.05", "0.00", "0.05", "0.10"]);
        assert_eq!(labels(0.2), ["-0.4", "-0.2", "0.0", "0.2", "0.4"]);
        assert_eq!(labels(0.1), ["-0.2", "-0.1", "0.0", "0.1", "0.2"]);
        assert_eq!(labels(5.0), ["-10", "-5", "0", "5", "10"]);
        assert_eq!(
            labels(1e-3),
            ["-0.002", "-0.001", "0.000", "0.001", "0.002"]
        );
        // Marks a rounding error off zero, either side.
        assert_eq!(axis_number(-3.0 * 0.1 + 0.3, 0.1), "0.0");
        assert_eq!(axis_number(-1e-18, 2.0), "0");
        // Every 1-2-5 step of the grid labels each multiple of itself distinctly.
        for k in -6..=6 {
            for m in [1.0, 2.0, 5.0] {
                let step = m * 10f64.powi(k);
                let texts = labels(step);
                for (i, t) in texts.iter().enumerate() {
                    let read: f64 = t.parse().expect("a number");
                    let want = (i as f64 - 2.0) * step;
                    assert!((read - want).abs() <= 1e-9 * step.max(1.0), "{step}: {t}");
                }
            }
        }
    }

    #[test]
    fn grid_steps_nest_and_label_every_thirty_points_or_more() {
        for k in 0..400 {
            // Finest steps from 1e-4 to 1e4 plot units (8 points each).
            let base = 1e-4 * 10f64.powf(8.0 * f64::from(k) / 400.0);
            let [finest, labelled, coarsest] = one_two_five_steps(base);
            let points = |step: f64| step / base * FINEST_SPACING;
            assert!(finest >= base && points(finest) < 2.5 * FINEST_SPACING + 1e-9);
            assert!(
                points(labelled) >= LABEL_SPACING,
                "{base}: labels {labelled}"
            );
            // At most 80 points: the worst case is a finest step of 2 (base just over 1), whose
            // first labelled multiple 10 lies 80 points on (5 is not a multiple of 2).
            assert!(points(labelled) <= 80.0 + 1e-9, "{base}: {labelled}");
            for (a, b) in [(finest, labelled), (labelled, coarsest)] {
                let ratio = b / a;
                assert!(
                    (ratio - ratio.round()).abs() < 1e-9 && ratio >= 1.0,
                    "{a} ∤ {b}"
                );
            }
            assert!(coarsest > labelled || labelled == finest && coarsest > finest);
        }
    }
}
