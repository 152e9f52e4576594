//! Numbers and quoted text as a user reads them in a message: short, whatever their magnitude
//! or length, and never able to drive a terminal.

/// `v` written briefly: Rust's shortest round-trip form (`0.1`, `-3`, `1000`) for ordinary
/// magnitudes, scientific notation (`1e308`, `-2.5e-12`) when that would be long (at or above
/// 1e16 or below 1e-5), and `NaN`, `inf`, `-inf` as Rust writes them. Never more than ~25
/// characters, so `got 1e308` does not become a 309-digit number.
pub fn show_number(v: f64) -> String {
    if !v.is_finite() || v == 0.0 {
        return v.to_string();
    }
    let m = v.abs();
    if (1e-5..1e16).contains(&m) {
        v.to_string()
    } else {
        format!("{v:e}")
    }
}

/// The most characters of a user's text that a message quotes.
pub const EXCERPT_CHARS: usize = 80;

/// Whether `c` could change what a terminal shows rather than be shown: a control character
/// (ESC, BEL, a carriage return, …) or an invisible format character that reorders or hides
/// text (bidirectional overrides, zero-width marks, a byte-order mark).
fn unsafe_to_show(c: char) -> bool {
    c.is_control()
        || matches!(c, '\u{200B}'..='\u{200F}' | '\u{202A}'..='\u{202E}' | '\u{2066}'..='\u{2069}' | '\u{FEFF}')
}

/// `text` with every character `unsafe_to_show` written as a Rust escape (`\u{1b}`), so a
/// message that quotes a file's key or a flag's value cannot set a terminal's title, clear the
/// screen or reorder the line. A backslash stays a backslash.
pub fn printable(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        if unsafe_to_show(c) {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    out
}

/// `text` as a message may quote it: [`printable`], and at most [`EXCERPT_CHARS`] of its
/// characters; a longer text is cut and says how long it was (`abc… (10000000 characters)`).
pub fn excerpt(text: &str) -> String {
    let mut chars = text.chars();
    let head: String = chars.by_ref().take(EXCERPT_CHARS).collect();
    if chars.next().is_none() {
        return printable(&head);
    }
    format!(
        "{}… ({} characters)",
        printable(&head),
        text.chars().count()
    )
}

/// `text` quoted as Rust's `{:?}` would (`"evil"`), but cut as [`excerpt`] cuts.
pub fn quoted(text: &str) -> String {
    let mut chars = text.chars();
    let head: String = chars.by_ref().take(EXCERPT_CHARS).collect();
    let shown = printable(&format!("{head:?}"));
    if chars.next().is_none() {
        return shown;
    }
    format!("{shown}… ({} characters)", text.chars().count())
}

/// A parser's message (serde's: ``unknown field `…`, expected one of `a`, `b` ``) made safe to
/// print: each backtick-quoted part cut to an [`excerpt`], and the whole [`printable`].
pub fn parser_message(msg: &str) -> String {
    msg.split('`')
        .enumerate()
        .map(|(i, part)| {
            if i % 2 == 1 {
                excerpt(part)
            } else {
                printable(part)
            }
        })
        .collect::<Vec<_>>()
        .join("`")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn control_and_reordering_characters_are_escaped() {
        let title = "\u{1b}]0;PWNED\u{7}\u{1b}[2J";
        assert_eq!(printable(title), "\\u{1b}]0;PWNED\\u{7}\\u{1b}[2J");
        assert_eq!(printable("a\rb\u{202E}c"), "a\\rb\\u{202e}c");
        assert_eq!(printable("G5 é ×"), "G5 é ×");
        assert!(!parser_message(&format!("unknown field `{title}`")).contains('\u{1b}'));
    }

    #[test]
    fn long_text_is_cut_to_eighty_characters() {
        let long = "é".repeat(10_000_000);
        let cut = excerpt(&long);
        assert!(cut.starts_with(&"é".repeat(EXCERPT_CHARS)));
        assert!(cut.ends_with("… (10000000 characters)"), "{cut}");
        assert!(cut.chars().count() < 110);
        assert_eq!(excerpt("short"), "short");
        assert_eq!(quoted("evil"), "\"evil\"");
        let msg = parser_message(&format!(
            "unknown variant `{}`, expected `q`",
            "x".repeat(500)
        ));
        assert!(msg.len() < 150 && msg.ends_with("expected `q`"), "{msg}");
    }

    #[test]
    fn ordinary_numbers_read_as_typed() {
        for (v, text) in [
            (0.0, "0"),
            (-0.0, "-0"),
            (0.1, "0.1"),
            (1.5, "1.5"),
            (-3.0, "-3"),
            (1000.0, "1000"),
            (123456789.0, "123456789"),
            (0.00042, "0.00042"),
        ] {
            assert_eq!(show_number(v), text);
        }
    }

    #[test]
    fn huge_and_tiny_numbers_are_scientific() {
        assert_eq!(show_number(1e308), "1e308");
        assert_eq!(show_number(-1e308), "-1e308");
        assert_eq!(show_number(f64::MAX), "1.7976931348623157e308");
        assert_eq!(show_number(1e16), "1e16");
        assert_eq!(show_number(2.5e-12), "2.5e-12");
        assert_eq!(show_number(f64::MIN_POSITIVE), "2.2250738585072014e-308");
        assert_eq!(show_number(5e-324), "5e-324");
    }

    #[test]
    fn special_values_and_lengths() {
        assert_eq!(show_number(f64::NAN), "NaN");
        assert_eq!(show_number(f64::INFINITY), "inf");
        assert_eq!(show_number(f64::NEG_INFINITY), "-inf");
        for e in -324..=308 {
            for m in [1.0, -7.123456789012345] {
                let v = m * 10f64.powi(e);
                let s = show_number(v);
                assert!(s.len() <= 25, "{v:?} -> {s}");
                if v.is_finite() {
                    assert_eq!(s.parse::<f64>().unwrap(), v, "{s} round-trips");
                }
            }
        }
    }
}
