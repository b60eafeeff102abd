//! Progress bars on standard error for the long steps of `rtdas demo` (indicatif): hidden
//! with `--no-progress`, and by indicatif itself when standard error is not a terminal.

use std::time::Duration;

use indicatif::{ProgressBar, ProgressStyle};

/// Makes the bars of one run.
#[derive(Debug, Clone, Copy)]
pub struct Progress {
    shown: bool,
}

impl Progress {
    /// Bars that are drawn (`shown`, on a terminal) or hidden.
    pub fn new(shown: bool) -> Self {
        Progress { shown }
    }

    fn start(&self, bar: ProgressBar, template: &str, message: &'static str) -> ProgressBar {
        if !self.shown {
            return ProgressBar::hidden();
        }
        if let Ok(style) = ProgressStyle::with_template(template) {
            bar.set_style(style);
        }
        bar.set_message(message);
        bar.enable_steady_tick(Duration::from_millis(120));
        bar
    }

    /// A spinner for a step of unknown length.
    pub fn spinner(&self, message: &'static str) -> ProgressBar {
        self.start(
            ProgressBar::new_spinner(),
            "{spinner} {msg} ({elapsed})",
            message,
        )
    }

    /// A bar for a step of `count` equal parts.
    pub fn bar(&self, count: usize, message: &'static str) -> ProgressBar {
        self.start(
            ProgressBar::new(count as u64),
            "{spinner} {msg} [{bar:30}] {pos}/{len} ({elapsed})",
            message,
        )
    }
}
