//! A progress bar and a time estimate on stderr, shown only when stderr is a terminal.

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
            let _ = write!(std::io::stderr(), "\r\x1b[2K");
        }
    }
}

/// Runs estimated at more than this many seconds say so before they start.
pub const ANNOUNCE_SECONDS: f64 = 10.0;

/// Prints [`estimate_line`] on stderr when it is a terminal.
pub fn announce(steps: u64, seconds: f64) {
    if let Some(line) = estimate_line(steps, seconds) {
        if std::io::stderr().is_terminal() {
            let _ = writeln!(std::io::stderr(), "{line}");
        }
    }
}

/// `qsd: up to about 40 s (at most 1.2e9 steps)` for a run over [`ANNOUNCE_SECONDS`]; `None`
/// for a shorter one.
pub fn estimate_line(steps: u64, seconds: f64) -> Option<String> {
    if seconds <= ANNOUNCE_SECONDS {
        return None;
    }
    let time = if seconds < 120.0 {
        format!("{seconds:.0} s")
    } else if seconds < 7200.0 {
        format!("{:.0} min", seconds / 60.0)
    } else {
        format!("{:.0} h", seconds / 3600.0)
    };
    Some(format!(
        "qsd: up to about {time} (at most {:.1e} steps)",
        steps as f64
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_long_runs_are_announced_in_readable_units() {
        assert_eq!(estimate_line(1_000_000, 0.025), None);
        assert_eq!(estimate_line(400_000_000, 10.0), None);
        assert_eq!(
            estimate_line(1_200_000_000, 40.2).as_deref(),
            Some("qsd: up to about 40 s (at most 1.2e9 steps)")
        );
        assert_eq!(
            estimate_line(30_000_000_000, 750.0).as_deref(),
            Some("qsd: up to about 12 min (at most 3.0e10 steps)")
        );
        assert_eq!(
            estimate_line(u64::MAX, 4.6e11).as_deref(),
            Some("qsd: up to about 127777778 h (at most 1.8e19 steps)")
        );
    }
}
