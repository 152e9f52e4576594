//! A Q-table file's text judged before serde reads it, for what a JSON parser lets through or
//! reports without a place: a byte-order mark, a key given twice (serde_json and JavaScript's
//! `JSON.parse` both keep the last one), a whole-number field written `1.0` or `1e3`
//! (JavaScript cannot tell those from `1`), a whole number too large for any field, and nesting
//! far deeper than any file of ours. It also names the place (`config.runs`, `rows[3].q`) of a
//! position serde reports by line and column, so that every refusal says where.
//!
//! It reads the text once and iteratively (a 100 000-deep document is a message, not a stack
//! overflow), and stops quietly at the first thing that is not JSON: serde's parser, which
//! reads the text next, reports that with its own words.

use crate::fmt::excerpt;
use std::collections::HashSet;

/// Deepest nesting accepted: a file of ours nests four deep (`rows[i].q[j]`).
pub const MAX_DEPTH: usize = 16;

/// The fields that hold whole numbers (`u32`, `u64` or `usize` in [`super::qfile::QFile`] and
/// [`crate::Config`]; `config.start` is a cell, `"stay"` or `null`). `*` is any list index.
const WHOLE: [&[&str]; 11] = [
    &["version"],
    &["run"],
    &["episodes_trained"],
    &["moves"],
    &["config", "max_steps"],
    &["config", "episodes"],
    &["config", "runs"],
    &["config", "seed"],
    &["config", "objects", "*"],
    &["config", "start"],
    &["rows", "*", "arm"],
];

/// A problem of the text, at a place in the document.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Problem {
    /// Where: `config.runs`, `rows[3].q`; empty for the document as a whole.
    pub place: String,
    /// What is wrong, and what is allowed.
    pub reason: String,
}

impl std::fmt::Display for Problem {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.place.is_empty() {
            f.write_str(&self.reason)
        } else {
            write!(f, "{}: {}", self.place, self.reason)
        }
    }
}

/// One step into the document: an object's key or a list's index.
#[derive(Debug, Clone, PartialEq, Eq)]
enum Step {
    Key(String),
    Index(usize),
}

/// An open container: an object's keys so far, or a list's length so far.
enum Open {
    Object(HashSet<String>),
    List(usize),
}

/// What the next token may be.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Want {
    Value,
    ValueOrEnd,
    KeyOrEnd,
    Key,
    Colon,
    CommaOrEnd,
    Done,
}

/// The reader's position in the document: the open containers and the way into each.
struct Walk<'a> {
    text: &'a [u8],
    at: usize,
    open: Vec<Open>,
    /// One entry per open container: the key or index of the value being read in it (`None`
    /// before an object's first key).
    path: Vec<Option<Step>>,
    want: Want,
}

/// The place of `path` as a user reads it: `rows[3].q`.
fn place(path: &[Option<Step>]) -> String {
    let mut out = String::new();
    for step in path.iter().flatten() {
        match step {
            Step::Key(k) if out.is_empty() => out.push_str(&excerpt(k)),
            Step::Key(k) => {
                out.push('.');
                out.push_str(&excerpt(k));
            }
            Step::Index(i) => out.push_str(&format!("[{i}]")),
        }
    }
    out
}

/// Whether `path` is one of the [`WHOLE`] fields.
fn whole(path: &[Option<Step>]) -> bool {
    WHOLE.iter().any(|pattern| {
        pattern.len() == path.len()
            && pattern.iter().zip(path).all(|(p, step)| match step {
                Some(Step::Key(k)) => p == k,
                Some(Step::Index(_)) => *p == "*",
                None => false,
            })
    })
}

impl<'a> Walk<'a> {
    fn new(text: &'a str) -> Self {
        Walk {
            text: text.as_bytes(),
            at: 0,
            open: Vec::new(),
            path: Vec::new(),
            want: Want::Value,
        }
    }

    fn problem(&self, reason: String) -> Problem {
        Problem {
            place: place(&self.path),
            reason,
        }
    }

    fn skip_space(&mut self) {
        while let Some(b' ' | b'\t' | b'\n' | b'\r') = self.text.get(self.at) {
            self.at += 1;
        }
    }

    /// The end of the string token starting at `self.at` (just past its closing quote), or
    /// `None` when it does not end.
    fn string_end(&self) -> Option<usize> {
        let mut i = self.at + 1;
        while let Some(&b) = self.text.get(i) {
            match b {
                b'"' => return Some(i + 1),
                b'\\' => i += 2,
                _ => i += 1,
            }
        }
        None
    }

    /// The end of a number or literal token starting at `self.at`.
    fn word_end(&self) -> usize {
        let mut i = self.at;
        while let Some(b) = self.text.get(i) {
            if b.is_ascii_alphanumeric() || matches!(b, b'-' | b'+' | b'.') {
                i += 1;
            } else {
                break;
            }
        }
        i
    }

    /// A value ends: what may follow it.
    fn after_value(&mut self) {
        self.want = if self.open.is_empty() {
            Want::Done
        } else {
            Want::CommaOrEnd
        };
    }

    fn close(&mut self) {
        self.open.pop();
        self.path.pop();
        self.after_value();
    }

    fn push(&mut self, open: Open, step: Option<Step>) -> Result<(), Problem> {
        if self.open.len() >= MAX_DEPTH {
            return Err(self.problem(format!(
                "nested deeper than {MAX_DEPTH} levels; a Q-table file nests 4 deep (rows[i].q[j])"
            )));
        }
        self.open.push(open);
        self.path.push(step);
        Ok(())
    }

    /// A number at the current place: refused where a whole number belongs and it is written
    /// with a fraction or an exponent, or is larger than any whole number a field holds.
    fn number(&self, token: &str) -> Result<(), Problem> {
        if !whole(&self.path) {
            return Ok(());
        }
        if token.contains(['.', 'e', 'E']) {
            return Err(self.problem(format!(
                "must be a whole number written without a fraction or exponent, got {}",
                excerpt(token)
            )));
        }
        let digits = token.trim_start_matches('-');
        if !token.starts_with('-') && digits.parse::<u64>().is_err() {
            return Err(self.problem(format!(
                "{} is too large a whole number (at most {})",
                excerpt(token),
                u64::MAX
            )));
        }
        Ok(())
    }

    /// Reads one token; `Ok(false)` when the text is over or is not JSON from here on.
    fn token(&mut self) -> Result<bool, Problem> {
        self.skip_space();
        let Some(&b) = self.text.get(self.at) else {
            return Ok(false);
        };
        match (self.want, b) {
            (Want::Done, _) => return Ok(false),
            (Want::ValueOrEnd, b']') | (Want::KeyOrEnd, b'}') => {
                self.at += 1;
                self.close();
            }
            (Want::Value | Want::ValueOrEnd, b'{') => {
                self.push(Open::Object(HashSet::new()), None)?;
                self.at += 1;
                self.want = Want::KeyOrEnd;
            }
            (Want::Value | Want::ValueOrEnd, b'[') => {
                self.push(Open::List(1), Some(Step::Index(0)))?;
                self.at += 1;
                self.want = Want::ValueOrEnd;
            }
            (Want::Value | Want::ValueOrEnd, b'"') => {
                let Some(end) = self.string_end() else {
                    return Ok(false);
                };
                self.at = end;
                self.after_value();
            }
            (Want::Value | Want::ValueOrEnd, b'-' | b'0'..=b'9' | b't' | b'f' | b'n') => {
                let end = self.word_end();
                let token = std::str::from_utf8(&self.text[self.at..end]).unwrap_or("");
                if b == b'-' || b.is_ascii_digit() {
                    self.number(token)?;
                }
                self.at = end;
                self.after_value();
            }
            (Want::KeyOrEnd | Want::Key, b'"') => {
                let Some(end) = self.string_end() else {
                    return Ok(false);
                };
                let raw = std::str::from_utf8(&self.text[self.at..end]).unwrap_or("\"\"");
                let Some(key) = unescape(raw) else {
                    return Ok(false);
                };
                self.at = end;
                if let Some(step) = self.path.last_mut() {
                    *step = Some(Step::Key(key.clone()));
                }
                if let Some(Open::Object(keys)) = self.open.last_mut() {
                    if !keys.insert(key) {
                        return Err(self
                            .problem("given twice in one object; give each key once".to_string()));
                    }
                }
                self.want = Want::Colon;
            }
            (Want::Colon, b':') => {
                self.at += 1;
                self.want = Want::Value;
            }
            (Want::CommaOrEnd, b',' | b'}' | b']') => {
                self.at += 1;
                match (self.open.last_mut(), b) {
                    (Some(Open::Object(_)), b',') => self.want = Want::Key,
                    (Some(Open::List(n)), b',') => {
                        if let Some(step) = self.path.last_mut() {
                            *step = Some(Step::Index(*n));
                        }
                        *n += 1;
                        self.want = Want::Value;
                    }
                    (Some(Open::Object(_)), b'}') | (Some(Open::List(_)), b']') => self.close(),
                    _ => return Ok(false),
                }
            }
            _ => return Ok(false),
        }
        Ok(true)
    }
}

/// Judges `text` (see the module doc): the first problem, with its place.
pub fn check(text: &str) -> Result<(), Problem> {
    if text.starts_with('\u{FEFF}') {
        return Err(Problem {
            place: String::new(),
            reason: "starts with a byte-order mark (U+FEFF); save it as UTF-8 without one, as qsd train --save-q writes it".to_string(),
        });
    }
    let mut walk = Walk::new(text);
    while walk.token()? {}
    Ok(())
}

/// The place of the value being read at byte `offset` of `text` (where a parser stopped):
/// `config.alpha`, `rows[2]`; empty at the top level.
pub fn place_at(text: &str, offset: usize) -> String {
    let mut walk = Walk::new(text);
    loop {
        walk.skip_space();
        if walk.at >= offset {
            break;
        }
        match walk.token() {
            Ok(true) => {}
            _ => break,
        }
    }
    place(&walk.path)
}

/// The byte offset of serde_json's `line` and `column` (both from 1; the column counts bytes)
/// in `text`.
pub fn offset_of(text: &str, line: usize, column: usize) -> usize {
    let start: usize = text
        .split_inclusive('\n')
        .take(line.saturating_sub(1))
        .map(str::len)
        .sum();
    (start + column).min(text.len())
}

/// A JSON string literal (quotes included) as the text it stands for, or `None` when it is not
/// one (a bad escape, a lone surrogate, a raw control character). Written here rather than
/// asking serde_json, whose reader would bring its number parser into the wasm build.
fn unescape(raw: &str) -> Option<String> {
    let inner = raw.strip_prefix('"')?.strip_suffix('"')?;
    let mut out = String::with_capacity(inner.len());
    let mut chars = inner.chars();
    let hex4 = |chars: &mut std::str::Chars| -> Option<u32> {
        let digits: String = chars.by_ref().take(4).collect();
        if digits.len() == 4 && digits.bytes().all(|b| b.is_ascii_hexdigit()) {
            u32::from_str_radix(&digits, 16).ok()
        } else {
            None
        }
    };
    while let Some(c) = chars.next() {
        match c {
            '"' => return None,
            '\\' => {
                let e = chars.next()?;
                out.push(match e {
                    '"' => '"',
                    '\\' => '\\',
                    '/' => '/',
                    'b' => '\u{8}',
                    'f' => '\u{c}',
                    'n' => '\n',
                    'r' => '\r',
                    't' => '\t',
                    'u' => {
                        let hi = hex4(&mut chars)?;
                        let code = if (0xD800..0xDC00).contains(&hi) {
                            // A surrogate pair: the low half must follow as \uDC00..\uDFFF.
                            if chars.next()? != '\\' || chars.next()? != 'u' {
                                return None;
                            }
                            let lo = hex4(&mut chars)?;
                            if !(0xDC00..0xE000).contains(&lo) {
                                return None;
                            }
                            0x10000 + ((hi - 0xD800) << 10) + (lo - 0xDC00)
                        } else {
                            hi
                        };
                        char::from_u32(code)?
                    }
                    _ => return None,
                });
            }
            c if (c as u32) < 0x20 => return None,
            c => out.push(c),
        }
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    #[test]
    fn keys_are_unescaped_as_json_reads_them() {
        for raw in [
            r#""format""#,
            r#""form\u0061t""#,
            r#""a\"b\\c\/d\n""#,
            r#""\ud83d\ude00 é""#,
            r#""""#,
        ] {
            let want: String = serde_json::from_str(raw).unwrap();
            assert_eq!(
                super::unescape(raw).as_deref(),
                Some(want.as_str()),
                "{raw}"
            );
        }
        for bad in [
            r#""\x""#,
            r#""\ud83d""#,
            r#""\ud83d\u0041""#,
            r#""\u12""#,
            r#""\u+041""#,
            "\"a\u{1}b\"",
            r#""a"b""#,
        ] {
            assert!(
                serde_json::from_str::<String>(bad).is_err(),
                "{bad} is no JSON string"
            );
            assert_eq!(super::unescape(bad), None, "{bad}");
        }
    }

    use super::*;

    fn problem(text: &str) -> String {
        check(text).unwrap_err().to_string()
    }

    #[test]
    fn a_file_of_ours_passes() {
        let text = r#"{"format": "qsd-q-table", "version": 1, "config": {"runs": 10, "alpha": 0.1,
            "objects": [4], "start": null}, "rows": [{"state": "0-1", "arm": 3, "q": [0.5, -1e-3]}]}"#;
        assert_eq!(check(text), Ok(()));
    }

    #[test]
    fn whole_numbers_are_written_whole() {
        assert_eq!(
            problem(r#"{"version": 1.0}"#),
            "version: must be a whole number written without a fraction or exponent, got 1.0"
        );
        assert!(problem(r#"{"config": {"runs": 1e3}}"#).starts_with("config.runs: must be a whole"));
        assert!(problem(r#"{"rows": [{}, {"arm": 2.0}]}"#).starts_with("rows[1].arm: "));
        assert!(problem(r#"{"config": {"objects": [1, 4.5]}}"#).starts_with("config.objects[1]: "));
        assert_eq!(
            problem(r#"{"version": 18446744073709551617}"#),
            "version: 18446744073709551617 is too large a whole number (at most 18446744073709551615)"
        );
        // Elsewhere numbers are serde's to judge.
        assert_eq!(
            check(r#"{"config": {"alpha": 1.0, "scale": 1e400}}"#),
            Ok(())
        );
    }

    #[test]
    fn keys_given_twice_are_refused_even_when_escaped() {
        assert_eq!(
            problem(r#"{"format": "evil", "form\u0061t": "qsd-q-table"}"#),
            "format: given twice in one object; give each key once"
        );
        assert_eq!(check(r#"{"a": {"k": 1}, "b": {"k": 1}}"#), Ok(()));
    }

    #[test]
    fn deep_nesting_and_a_byte_order_mark_are_named() {
        let deep = format!(r#"{{"config": {{"preset": {}"#, "[".repeat(100_000));
        let msg = problem(&deep);
        assert!(msg.starts_with("config.preset[0][0]"), "{}", &msg[..80]);
        assert!(msg.contains("nested deeper than 16 levels"));
        assert!(problem("\u{FEFF}{}").starts_with("starts with a byte-order mark"));
    }

    #[test]
    fn places_of_parser_positions() {
        let text = "{\"config\": {\"alpha\": null,\n \"runs\": 3}, \"rows\": [{\"q\": []}, 5]}";
        let after = |token: &str| text.find(token).unwrap() + token.len();
        assert_eq!(place_at(text, after("null")), "config.alpha");
        assert_eq!(place_at(text, after("3")), "config.runs");
        assert_eq!(place_at(text, after("3}")), "config");
        assert_eq!(place_at(text, after("[]")), "rows[0].q");
        assert_eq!(place_at(text, after("5")), "rows[1]");
        assert_eq!(offset_of(text, 2, 3), text.find("\"runs").unwrap() + 2);
    }

    #[test]
    fn text_that_is_not_json_is_left_to_the_parser() {
        for text in [
            "",
            "{",
            "{\"a\" 1}",
            "[1,,2]",
            "\"open",
            "{\"a\": tru",
            "}{",
        ] {
            assert_eq!(check(text), Ok(()), "{text}");
            let _ = place_at(text, text.len());
        }
    }
}
