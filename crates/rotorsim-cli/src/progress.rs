//! Progress bar on stderr: simulated time, speed and contacts so far. Silent with `--quiet` or
//! when stderr is not a terminal.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rotorsim::simulate::Progress;
use std::io::IsTerminal;

/// A progress bar over simulated time, shown only when it can be seen.
pub struct Bar {
    bar: Option<ProgressBar>,
}

impl Bar {
    /// A bar over `end_time_s` of simulated time.
    pub fn new(quiet: bool, end_time_s: f64) -> Self {
        if quiet || !std::io::stderr().is_terminal() {
            return Self { bar: None };
        }
        let bar = ProgressBar::with_draw_target(
            Some((end_time_s * 1000.0).round() as u64),
            ProgressDrawTarget::stderr(),
        );
        if let Ok(style) = ProgressStyle::with_template("{bar:40} {msg}") {
            bar.set_style(style);
        }
        Self { bar: Some(bar) }
    }

    /// Shows the latest progress.
    pub fn update(&mut self, p: Progress) {
        if let Some(bar) = &self.bar {
            bar.set_position((p.t_s * 1000.0) as u64);
            bar.set_message(format!(
                "t = {:.3} s, {:.0} rpm, {} contacts",
                p.t_s, p.speed_rpm, p.contacts
            ));
        }
    }

    /// Removes the bar.
    pub fn finish(&mut self) {
        if let Some(bar) = self.bar.take() {
            bar.finish_and_clear();
        }
    }
}
