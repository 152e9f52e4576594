//! The files a result is published as, written once for every front door: the CLI prints them
//! (`qsd train|sweep|compare --format csv`, `qsd sweep --format tables-csv`) and the page's
//! exports call the same functions through the wasm bindings, so one result gives the same
//! bytes in a terminal and in a browser. The JSON is [`crate::run::report::to_json`], the complete
//! record; these are the views a spreadsheet or a plotting script reads.
//!
//! - [`csv`]: the per-episode curves (Fig. 5–7) and their standard errors.
//! - [`tables`]: one row per scale factor, Tables III–VI and Fig. 8's normalised values, beside
//!   the paper's published rows.
//! - [`names`]: the file names the page saves them under, naming what they hold.
//!
//! Writers take any [`std::io::Write`] (the CLI streams to stdout; the page writes to a
//! `Vec<u8>`); numbers are Rust's shortest round-trip form, so a cell reads back as the bits the
//! JSON holds. A missing value (NaN: an episode no run has reached, a standard error of fewer
//! than two runs, a scale factor the paper did not try) is an empty cell, which spreadsheets and
//! pandas read as missing.

pub mod csv;
pub mod names;
pub mod tables;
#[cfg(test)]
mod tests;

pub use names::Export;

/// A number as a CSV cell: Rust's shortest round-trip form, empty for NaN.
fn cell(v: f64) -> String {
    if v.is_nan() {
        String::new()
    } else {
        v.to_string()
    }
}

/// Runs `write` into a fresh buffer: the text of a writer, for the page.
fn to_text(write: impl FnOnce(&mut Vec<u8>) -> std::io::Result<()>) -> String {
    let mut out = Vec::new();
    write(&mut out).expect("writing to memory does not fail");
    String::from_utf8(out).expect("the writers write ASCII")
}
