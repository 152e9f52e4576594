//! Q-table files: written, read back bit for bit, and refused when they are not ours.

use super::qfile::{parse, FORMAT};
use super::*;
use crate::config::presets::Preset;
use crate::learn::rules::Algorithm;
use serde_json::{json, Value};

fn trained(algorithm: Algorithm) -> Inspector {
    let mut c = Preset::Paper3x3.config();
    (c.algorithm, c.scale, c.runs, c.episodes) = (algorithm, 0.1, 3, 60);
    let mut insp = Inspector::new(c.check().unwrap(), 2).unwrap();
    insp.finish();
    insp
}

#[test]
fn a_saved_table_loads_bit_for_bit_and_writes_the_same_bytes() {
    for algorithm in [Algorithm::Qsd, Algorithm::Sarsa, Algorithm::Aware] {
        let insp = trained(algorithm);
        let text = insp.q_file().to_text();
        let loaded = parse(&text).unwrap();
        let bits = |q: &[f32]| q.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
        assert_eq!(
            bits(loaded.q_table()),
            bits(insp.q_table()),
            "{algorithm:?}"
        );
        assert_eq!(loaded.file().to_text(), text);
        assert_eq!(loaded.file(), &insp.q_file());
        let (f, c) = (loaded.file(), loaded.checked().config());
        assert_eq!((f.run, f.episodes_trained, c.algorithm), (2, 60, algorithm));
        assert_eq!(
            loaded.row("1000-0000", Some(0)),
            insp.row("1000-0000", Some(0))
        );
        // Ties broken by (seed, run): the same tour every time.
        assert_eq!(loaded.greedy_tour(), loaded.greedy_tour());
        assert!(loaded.greedy_tour().terminated, "{algorithm:?}");
    }
}

#[test]
fn rows_are_the_visited_states_g1_first() {
    let file = trained(Algorithm::Qsd).q_file();
    assert_eq!(file.format, FORMAT);
    assert_eq!(file.rows[0].state, "0000-0000");
    assert!(file.rows.iter().all(|r| r.arm.is_none() && r.q.len() == 9));
    // The terminal state is never left, so never listed.
    assert!(file.rows.iter().all(|r| r.state != "1111-1111"));
    let aware = trained(Algorithm::Aware).q_file();
    let start = Some(Loose::Text("start".into()));
    assert!(aware
        .rows
        .iter()
        .any(|r| r.state == "0000-0000" && r.arm == start));
}

/// The saved file of a trained Q-SD run as JSON, edited by `edit`, parsed: the error's text.
fn refused(edit: impl FnOnce(&mut Value)) -> String {
    let mut v: Value = serde_json::from_str(&trained(Algorithm::Qsd).q_file().to_text()).unwrap();
    edit(&mut v);
    let e = parse(&v.to_string()).unwrap_err();
    assert_eq!(e.field(), "q");
    let text = e.to_string();
    assert!(!text.contains('\n'), "{text}");
    text
}

#[test]
fn files_that_are_not_ours_or_do_not_fit_are_refused_saying_what_differs() {
    let not_json = parse("{\"format\": ").unwrap_err().to_string();
    assert!(not_json.starts_with("q: not JSON"), "{not_json}");
    let report = parse("{\"config\": {}, \"curves\": []}")
        .unwrap_err()
        .to_string();
    assert!(report.contains("not a Q-SD Lab Q-table file"), "{report}");
    type Edit = Box<dyn FnOnce(&mut Value)>;
    let cases: Vec<(Edit, &str)> = vec![
        (
            Box::new(|v| v["format"] = json!("qsd-report")),
            "(its \"format\" is \"qsd-report\", not \"qsd-q-table\")",
        ),
        (
            Box::new(|v| v["version"] = json!(2)),
            "version 2 of the Q-table format is not one this qsd reads",
        ),
        (
            Box::new(|v| v["config"]["alpha"] = json!(1.5)),
            "q: config: alpha: must be in (0, 1], got 1.5",
        ),
        (
            Box::new(|v| v["run"] = json!(3)),
            "q: run: must be a run 0 to 2 of the 3 runs, got 3",
        ),
        (
            Box::new(|v| v["episodes_trained"] = json!(61)),
            "more than the config's 60 episodes",
        ),
        (Box::new(|v| v["extra"] = json!(1)), "unknown field `extra`"),
        (
            Box::new(|v| v["rows"][1]["state"] = json!("0000")),
            "rows[1].state: \"0000\" has 4 characters",
        ),
        (
            Box::new(|v| v["rows"][1]["state"] = json!("000000000")),
            "rows[1].state: \"000000000\": G5 holds an object",
        ),
        (
            Box::new(|v| v["rows"][2]["arm"] = json!(3)),
            "rows[2].arm: only an aware table keeps the arm's cell, this one is qsd",
        ),
        (
            Box::new(|v| v["rows"][0]["q"] = json!([1, 2])),
            "rows[0].q: 2 values; the 3x3 grid has 9 cells",
        ),
        (
            // Past f32's range: serde_json's exact reading (float_roundtrip) refuses it where it is.
            Box::new(|v| v["rows"][0]["q"][0] = json!(1e39)),
            "rows[0].q[0]: number out of range",
        ),
        (
            Box::new(|v| v["rows"][1] = v["rows"][0].clone()),
            "rows[1].state: this row is listed twice",
        ),
        (
            Box::new(|v| (v["config"]["grid"], v["config"]["objects"]) = (json!("2x2"), json!([]))),
            "q: rows[0].state: \"0000-0000\" has 9 characters; the 2x2 grid",
        ),
    ];
    for (edit, want) in cases {
        let got = refused(edit);
        assert!(got.contains(want), "{got:?} lacks {want:?}");
    }
}

#[test]
fn an_aware_file_needs_each_rows_arm() {
    let text = trained(Algorithm::Aware).q_file().to_text();
    let mut v: Value = serde_json::from_str(&text).unwrap();
    v["rows"][0].as_object_mut().unwrap().remove("arm");
    let e = parse(&v.to_string()).unwrap_err().to_string();
    assert!(e.contains("rows[0].arm: missing"), "{e}");
    v["rows"][0]["arm"] = json!(9);
    let e = parse(&v.to_string()).unwrap_err().to_string();
    assert!(e.contains("rows[0].arm: 9 is not a cell 0 to 8"), "{e}");
}

/// The saved file of a trained Q-SD run as text, edited by `edit` as text, parsed: the error.
fn refused_text(edit: impl FnOnce(String) -> String) -> String {
    let text = edit(trained(Algorithm::Qsd).q_file().to_text());
    let e = parse(&text).unwrap_err();
    assert_eq!(e.field(), "q");
    let msg = e.to_string();
    assert!(!msg.contains('\n') && msg.len() < 400, "{msg}");
    msg
}

#[test]
fn issue20_11_files_the_page_accepted_and_the_cli_refused_are_refused_by_the_one_parser() {
    let version = refused_text(|t| t.replacen("\"version\": 1", "\"version\": 1.0", 1));
    assert_eq!(
        version,
        "q: version: must be a whole number written without a fraction or exponent, got 1.0"
    );
    let runs = refused_text(|t| t.replacen("\"runs\": 3", "\"runs\": 3.0", 1));
    assert!(
        runs.starts_with("q: config.runs: must be a whole number"),
        "{runs}"
    );
    let bom = refused_text(|t| format!("\u{FEFF}{t}"));
    assert!(bom.starts_with("q: starts with a byte-order mark"), "{bom}");
    let text = trained(Algorithm::Qsd).q_file().to_text();
    let utf16: Vec<u8> = [0xFF, 0xFE]
        .into_iter()
        .chain(text.encode_utf16().flat_map(u16::to_le_bytes))
        .collect();
    let e = super::qfile::parse_bytes(&utf16).unwrap_err().to_string();
    assert!(e.contains("UTF-16"), "{e}");
    let bare: Vec<u8> = text.encode_utf16().flat_map(u16::to_le_bytes).collect();
    assert!(super::qfile::parse_bytes(&bare).is_err());
    let latin1 = super::qfile::parse_bytes(b"{\"format\": \"\xe9\"}").unwrap_err();
    assert!(
        latin1.to_string().contains("not UTF-8 text (byte 12"),
        "{latin1}"
    );
    assert!(super::qfile::parse_bytes(text.as_bytes()).is_ok());
}

#[test]
fn issue20_13_loose_checks_are_strict_and_every_message_names_its_place() {
    let preset = refused(|v| v["config"]["preset"] = json!("evil"));
    assert!(
        preset.starts_with("q: config.preset: \"evil\" is not a preset; allowed: paper-3x3"),
        "{preset}"
    );
    let twice = refused_text(|t| {
        t.replacen(
            "\"format\": \"qsd-q-table\"",
            "\"format\":\"evil\",\"format\":\"qsd-q-table\"",
            1,
        )
    });
    assert_eq!(
        twice,
        "q: format: given twice in one object; give each key once"
    );
    let null = refused(|v| v["config"]["alpha"] = Value::Null);
    assert_eq!(null, "q: config.alpha: invalid type: null, expected f64");
    let q = refused(|v| v["rows"][2]["q"][3] = json!("x"));
    assert!(
        q.starts_with("q: rows[2].q[3]: invalid type: string"),
        "{q}"
    );
    let deep = refused_text(|t| {
        let nest = format!("{}{}", "[".repeat(100_000), "]".repeat(100_000));
        t.replacen("\"paper-3x3\"", &nest, 1)
    });
    assert!(deep.contains("nested deeper than 16 levels"), "{deep}");
    let huge =
        refused_text(|t| t.replacen("\"version\": 1", "\"version\": 18446744073709551617", 1));
    assert_eq!(
        huge,
        "q: version: 18446744073709551617 is too large a whole number (at most 18446744073709551615)"
    );
    let long = refused(|v| v["format"] = json!("x".repeat(10_000_000)));
    assert!(long.contains("… (10000000 characters)"), "{long:.200}");
}
