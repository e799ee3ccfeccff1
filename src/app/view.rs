//! What a plot tab is: the [`View`] trait every chart implements (registered in
//! [`super::views::plot_views`]).

use super::live::Live;
use super::quantity::Quantity;
use super::sweep::{StudySweep, Work};

/// What a view is given to draw itself besides the live physics.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViewFrame {
    /// Height available, points.
    pub height: f32,
    /// Wall-clock seconds the app has animated (for views that move on their own).
    pub animation_time: f64,
}

/// One plot tab.
pub trait View {
    /// Its name in a link (`tab=<key>`); unique among the views.
    fn key(&self) -> &'static str;

    /// Its tab label.
    fn name(&self) -> &'static str;

    /// Draws the view.
    fn ui(&mut self, ui: &mut egui::Ui, live: &Live, frame: &ViewFrame);

    /// Work to do between frames while the view is shown (a sweep taking the rows its worker
    /// sent, or computing a few within `work.budget`).
    fn advance(&mut self, _live: &Live, _work: Work<'_>) {}

    /// The view's sweep, if it has one (for the frame-time readout).
    fn sweep(&self) -> Option<&StudySweep> {
        None
    }

    /// Whether the view wants another frame (it moves, or has work left).
    fn animating(&self) -> bool {
        false
    }

    /// A scenario the user asked the view to apply (a design clicked), once.
    fn take_request(&mut self) -> Option<crate::physics::Scenario> {
        None
    }

    /// Drops what the view keeps for comparison (pinned curves), as a lesson starts clean.
    fn unpin(&mut self) {}

    /// The quantity the view plots, if it has a picker for one.
    fn quantity(&self) -> Option<Quantity> {
        None
    }

    /// Picks `quantity` (from a link), if the view can show it.
    fn set_quantity(&mut self, _quantity: Quantity) {}
}
