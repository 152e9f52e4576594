//! A progress bar on stderr, shown only when stderr is a terminal.

use std::io::{IsTerminal, Write};

/// A one-line progress bar; silent when stderr is not a terminal.
pub struct Bar {
    label: &'static str,
    enabled: bool,
    shown: bool,
}

impl Bar {
    /// A bar labelled `label`.
    pub fn new(label: &'static str) -> Self {
        Bar {
            label,
            enabled: std::io::stderr().is_terminal(),
            shown: false,
        }
    }

    /// Shows `done` of `total`.
    pub fn show(&mut self, done: u64, total: u64) {
        if !self.enabled {
            return;
        }
        let width = 40;
        let filled = (done * width / total.max(1)) as usize;
        let mut err = std::io::stderr();
        let _ = write!(
            err,
            "\r{} [{}{}] {done}/{total} runs",
            self.label,
            "#".repeat(filled),
            " ".repeat(width as usize - filled)
        );
        let _ = err.flush();
        self.shown = true;
    }

    /// Clears the bar's line.
    pub fn finish(self) {
        if self.shown {
            eprint!("\r\x1b[2K");
        }
    }
}
