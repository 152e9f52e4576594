//! The curves as CSV: one row per episode, `episode` (1-based), the six curves of
//! [`CURVE_NAMES`] (Fig. 5–7's averages over runs), then each one's standard error
//! (`success_rate_stderr`, …; the 95% band is ±1.96 of it). A sweep's rows start with `scale`,
//! a comparison's with `algorithm`; a run still training is [`partial`], under one comment line
//! saying how far it is.

use super::{cell, to_text};
use crate::run::experiment::Progress;
use crate::run::metrics::{Curves, CURVE_NAMES};
use crate::run::report::{SweepReport, TrainReport};
use crate::study::compare::CompareReport;
use std::io::{self, Write};

/// `episode`, every curve's name ([`CURVE_NAMES`]), then each name with `_stderr`.
pub fn header() -> String {
    let errors = CURVE_NAMES.map(|name| format!("{name}_stderr"));
    format!("episode,{},{}", CURVE_NAMES.join(","), errors.join(","))
}

/// One row per episode of `c`: `prefix`, the episode, the curves, then their errors `se`.
fn rows(out: &mut impl Write, prefix: &str, c: &Curves, se: &Curves) -> io::Result<()> {
    let (values, errors) = (c.named(), se.named());
    let mut line = String::new();
    for e in 0..c.success_rate.len() {
        line.clear();
        line.push_str(prefix);
        line.push_str(&(e + 1).to_string());
        for (_, v) in values.iter().chain(errors.iter()) {
            line.push(',');
            line.push_str(&cell(v.get(e).copied().unwrap_or(f64::NAN)));
        }
        line.push('\n');
        out.write_all(line.as_bytes())?;
    }
    Ok(())
}

/// `qsd train --format csv`, and the page's Export CSV of a finished result.
pub fn write_train(out: &mut impl Write, r: &TrainReport) -> io::Result<()> {
    writeln!(out, "{}", header())?;
    rows(out, "", &r.curves, &r.curves_stderr)
}

/// [`write_train`] as text.
pub fn train(r: &TrainReport) -> String {
    to_text(|out| write_train(out, r))
}

/// The comment line of a [`partial`] CSV: `# partial: runs done 3 of 20, episode 7 of 100`.
pub fn partial_note(p: &Progress) -> String {
    format!(
        "# partial: runs done {} of {}, episode {} of {}",
        p.runs_done, p.runs, p.episode, p.episodes
    )
}

/// The curves of a run still training (the page's Export CSV before the end): the note of
/// [`partial_note`], then [`write_train`]'s header and rows, each episode averaging only the
/// runs that have reached it (empty cells where none has).
pub fn write_partial(
    out: &mut impl Write,
    p: &Progress,
    curves: &Curves,
    stderr: &Curves,
) -> io::Result<()> {
    writeln!(out, "{}\n{}", partial_note(p), header())?;
    rows(out, "", curves, stderr)
}

/// [`write_partial`] as text.
pub fn partial(p: &Progress, curves: &Curves, stderr: &Curves) -> String {
    to_text(|out| write_partial(out, p, curves, stderr))
}

/// `qsd sweep --format csv`: one row per scale factor and episode, `scale` first.
pub fn write_sweep(out: &mut impl Write, r: &SweepReport) -> io::Result<()> {
    writeln!(out, "scale,{}", header())?;
    for res in &r.results {
        let prefix = format!("{},", res.scale);
        rows(out, &prefix, &res.curves, &res.curves_stderr)?;
    }
    Ok(())
}

/// [`write_sweep`] as text.
pub fn sweep(r: &SweepReport) -> String {
    to_text(|out| write_sweep(out, r))
}

/// `qsd compare --format csv`: one row per algorithm and episode, `algorithm` first.
pub fn write_compare(out: &mut impl Write, r: &CompareReport) -> io::Result<()> {
    writeln!(out, "algorithm,{}", header())?;
    for res in &r.results {
        let prefix = format!("{},", res.algorithm.name());
        rows(out, &prefix, &res.curves, &res.curves_stderr)?;
    }
    Ok(())
}

/// [`write_compare`] as text.
pub fn compare(r: &CompareReport) -> String {
    to_text(|out| write_compare(out, r))
}
