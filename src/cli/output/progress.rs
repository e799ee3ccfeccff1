//! A progress bar on stderr that appears only on a terminal, and only once a sweep has run for a
//! moment (at once for time runs).

use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

/// The progress of a sweep.
pub struct Progress {
    bar: ProgressBar,
    start: Instant,
    shown: AtomicBool,
}

impl Progress {
    /// A bar of `len` steps labelled `message`; `slow` shows it at once.
    pub fn new(len: usize, message: &str, slow: bool) -> Self {
        let bar = ProgressBar::with_draw_target(Some(len as u64), ProgressDrawTarget::hidden());
        if let Ok(style) =
            ProgressStyle::with_template("{msg:>24} [{bar:30}] {pos}/{len} ({elapsed}, ETA {eta})")
        {
            bar.set_style(style.progress_chars("=> "));
        }
        bar.set_message(message.to_owned());
        let p = Self {
            bar,
            start: Instant::now(),
            shown: AtomicBool::new(false),
        };
        if slow {
            p.show();
        }
        p
    }

    fn show(&self) {
        if !self.shown.swap(true, Ordering::Relaxed) {
            // Hidden by indicatif when stderr is not a terminal.
            self.bar.set_draw_target(ProgressDrawTarget::stderr());
        }
    }

    /// One step done.
    pub fn inc(&self) {
        self.bar.inc(1);
        if self.start.elapsed() > Duration::from_millis(400) {
            self.show();
        }
    }

    /// Removes the bar.
    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }
}
