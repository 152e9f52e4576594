//! `qsd reproduce`: docs/reproduction.md's tables are its markdown, the replica presets stay
//! within their bars on other seeds, and bad requests are refused before any training.

mod common;
use common::{json, ok, qsd, Scratch};
use serde_json::Value;

const BEGIN: &str = "<!-- qsd reproduce --format markdown: begin -->\n";
const END: &str = "<!-- qsd reproduce --format markdown: end -->";

#[test]
fn the_documented_reproduction_is_the_commands_markdown() {
    let readme = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../docs/reproduction.md"
    ))
    .expect("docs/reproduction.md");
    let start = readme
        .find(BEGIN)
        .expect("docs/reproduction.md: the begin marker")
        + BEGIN.len();
    let end = readme[start..]
        .find(END)
        .expect("docs/reproduction.md: the end marker")
        + start;
    let section = readme[start..end].trim();
    let printed = ok(&["reproduce", "--format", "markdown"]);
    assert_eq!(
        section,
        printed.trim(),
        "docs/reproduction.md's tables differ from `qsd reproduce --format markdown`; paste its output between the markers"
    );
}

fn rms(grid: &Value, key: &str) -> f64 {
    grid["rms"][key].as_f64().unwrap()
}

#[test]
fn each_replica_preset_stays_within_its_bars_on_other_seeds() {
    // The bars of the calibration (scripts/calibrate.py replica), on seeds it was not fitted
    // on: success RMS in points, total and minimum distance RMS in cells.
    for seed in ["2", "3"] {
        let v = json(&["reproduce", "--seed", seed, "--format", "json"]);
        let grids = v["grids"].as_array().unwrap();
        assert_eq!(grids.len(), 2);
        for (g, (success, total, min)) in grids.iter().zip([(2.5, 1.5, 1.5), (5.0, 3.5, 2.5)]) {
            let what = format!("{} seed {seed}", g["config"]["preset"]);
            assert!(rms(g, "success_points") <= success, "{what}: {}", g["rms"]);
            assert!(rms(g, "total_distance") <= total, "{what}: {}", g["rms"]);
            assert!(rms(g, "min_distance") <= min, "{what}: {}", g["rms"]);
            assert_eq!(g["total_dips_then_rises"], true, "{what}");
        }
    }
}

#[test]
fn one_preset_gives_one_grid_with_the_papers_rows() {
    let v = json(&[
        "reproduce",
        "--preset",
        "paper-4x4",
        "--runs",
        "20",
        "--format",
        "json",
    ]);
    let grids = v["grids"].as_array().unwrap();
    assert_eq!(grids.len(), 1);
    let g = &grids[0];
    assert_eq!(g["tables"], "Tables IV and VI");
    assert_eq!(g["config"]["preset"], "paper-4x4");
    assert_eq!(g["config"]["runs"], 20);
    let scales: Vec<f64> = g["rows"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["scale"].as_f64().unwrap())
        .collect();
    assert_eq!(scales, [0.0, 0.04, 0.06, 0.08, 0.10, 0.12]);
    assert_eq!(g["rows"][3]["paper"]["max_success_rate"], 0.56);
    assert_eq!(g["paper_chosen_scale"], 0.08);
    assert_eq!(g["headline_reduction"], 0.067);
    let quantities: Vec<&str> = g["reductions"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["quantity"].as_str().unwrap())
        .collect();
    assert_eq!(
        quantities,
        ["total distance", "minimum distance", "distance per step"]
    );
    assert!(quantities.contains(&g["nearest_quantity"].as_str().unwrap()));
    // Table VI's own numbers: 39.00 → 35.04 is 10.15% less total distance.
    let from_tables = g["reductions"][0]["paper_tables"].as_f64().unwrap();
    assert!((from_tables - (1.0 - 35.04 / 39.0)).abs() < 1e-12);
    assert!(g["reductions"][2]["paper_tables"].is_null());
}

#[test]
fn the_text_table_names_the_success_definition_and_the_rms() {
    let text = ok(&["reproduce", "--preset", "replica-3x3", "--runs", "20"]);
    assert!(text.contains("against Tables III and V"), "{text}");
    assert!(
        text.contains("without touching an object (`--success clean`)"),
        "{text}"
    );
    assert!(text.contains("RMS"), "{text}");
    assert!(text.contains("The paper reports 8.61%"), "{text}");
}

#[test]
fn a_layout_the_paper_did_not_study_or_a_bad_format_is_refused() {
    for (args, start) in [
        (
            &["reproduce", "--grid", "2x3"][..],
            "qsd: grid: reproduce needs a layout",
        ),
        (
            &["reproduce", "--distance", "metres"][..],
            "qsd: distance: reproduce compares with the paper's tables, whose distances are in cells",
        ),
        (
            &["reproduce", "--format", "csv"][..],
            "qsd: format: invalid value",
        ),
        (&["reproduce", "--runs", "0"][..], "qsd: runs: must be in"),
        (
            &["train", "--format", "markdown"][..],
            "qsd: format: invalid value",
        ),
    ] {
        let out = qsd(args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.starts_with(start), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(out.stdout.is_empty(), "{args:?}");
    }
}

#[test]
fn reproduce_names_the_figure_and_the_command_that_draws_it() {
    let text = ok(&[
        "reproduce",
        "--preset",
        "replica-3x3",
        "--runs",
        "6",
        "--episodes",
        "20",
    ]);
    let line = text
        .lines()
        .find(|l| l.starts_with("Figure: `qsd figures "))
        .unwrap_or_else(|| panic!("no figure line: {text}"));
    assert!(line.contains("`figures/reproduction.svg`"), "{line}");
    // The command it names draws that figure, for the same configuration.
    let command = line.split('`').nth(1).unwrap();
    let scratch = Scratch::new("reproduce-figure");
    let out = scratch.path().to_str().unwrap();
    let command = command.replace("--out figures", &format!("--out {out}"));
    let args: Vec<&str> = command.split(' ').skip(2).collect();
    assert_eq!(args[..2], ["--preset", "replica-3x3"], "{command}");
    let printed = ok(&[&["figures"][..], &args].concat());
    assert!(printed.contains("reproduction.svg"), "{printed}");
    let svg = std::fs::read_to_string(scratch.path().join("reproduction.svg")).unwrap();
    assert!(svg.contains("Reproduction of Tables III and V"), "title");
    assert!(
        svg.contains("6 runs × 20 episodes · seed 1"),
        "configuration"
    );
}
