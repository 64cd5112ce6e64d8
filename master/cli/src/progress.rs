//! The progress bar of `cosim run`/`simulate`: an observer that draws nothing for runs under
//! a second and never when stderr is not a terminal.

use cosim::observer::{Column, Observer, Row};
use std::io::IsTerminal;
use std::time::Instant;

pub struct ProgressBar {
    started: Instant,
    bar: Option<indicatif::ProgressBar>,
}

impl ProgressBar {
    pub fn new() -> ProgressBar {
        ProgressBar {
            started: Instant::now(),
            bar: None,
        }
    }
}

impl Observer for ProgressBar {
    fn start(&mut self, _columns: &[Column]) -> cosim::Result<()> {
        self.started = Instant::now();
        Ok(())
    }

    fn observe(&mut self, _row: &Row<'_>) -> cosim::Result<()> {
        Ok(())
    }

    fn progress(&mut self, done: usize, total: usize) {
        if self.bar.is_none() {
            if self.started.elapsed().as_secs_f64() < 1.0 || !std::io::stderr().is_terminal() {
                return;
            }
            let b = indicatif::ProgressBar::new(total as u64);
            b.set_style(
                indicatif::ProgressStyle::with_template(
                    "{bar:40} {percent:>3}% {elapsed} (eta {eta})",
                )
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
            );
            self.bar = Some(b);
        }
        if let Some(b) = &self.bar {
            b.set_position(done as u64);
        }
    }

    fn finish(&mut self) -> cosim::Result<()> {
        if let Some(b) = self.bar.take() {
            b.finish_and_clear();
        }
        Ok(())
    }
}
