//! The writers against the JSON they summarise: the same numbers, the documented columns.

use super::{csv, names, tables, Export};
use crate::config::presets::Preset;
use crate::run::report::{to_json, SweepReport, TrainReport};
use crate::{Config, Experiment};
use serde_json::Value;

fn config(runs: u32, episodes: u32) -> Config {
    let mut c = Preset::Paper3x3.config();
    c.runs = runs;
    c.episodes = episodes;
    c.scale = 0.1;
    c
}

fn train(c: Config) -> TrainReport {
    Experiment::new(c.check().unwrap()).train()
}

fn sweep(c: Config, scales: &[f64]) -> SweepReport {
    let mut s = crate::study::sweep::Sweep::new(&c.check().unwrap(), scales).unwrap();
    while !s.advance(u64::MAX) {}
    s.report().unwrap()
}

/// A cell as the number it stands for; empty is `None`, as JSON's `null` is.
fn number(cell: &str) -> Option<f64> {
    (!cell.is_empty()).then(|| {
        cell.parse()
            .unwrap_or_else(|_| panic!("{cell:?} is not a number"))
    })
}

const CURVES_HEADER: &str = "episode,success_rate,clean_success_rate,mean_reward,mean_steps,\
mean_episode_distance,mean_step_distance,success_rate_stderr,clean_success_rate_stderr,\
mean_reward_stderr,mean_steps_stderr,mean_episode_distance_stderr,mean_step_distance_stderr";

#[test]
fn train_csv_has_the_header_and_the_jsons_numbers_in_every_row() {
    let r = train(config(5, 30));
    let json: Value = serde_json::from_str(&to_json(&r)).unwrap();
    let text = csv::train(&r);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], CURVES_HEADER);
    assert_eq!(lines.len(), 1 + 30);
    assert!(text.ends_with('\n'));
    let names: Vec<&str> = CURVES_HEADER.split(',').collect();
    for (e, line) in lines[1..].iter().enumerate() {
        let cells: Vec<&str> = line.split(',').collect();
        assert_eq!(cells.len(), 13, "{line}");
        assert_eq!(cells[0], (e + 1).to_string());
        for (name, cell) in names[1..].iter().zip(&cells[1..]) {
            let (group, key) = match name.strip_suffix("_stderr") {
                Some(key) => ("curves_stderr", key),
                None => ("curves", *name),
            };
            let want = json[group][key][e].as_f64();
            assert_eq!(number(cell), want, "{name}, episode {}", e + 1);
        }
    }
}

#[test]
fn one_run_has_empty_standard_errors() {
    let text = csv::train(&train(config(1, 4)));
    let row: Vec<&str> = text.lines().nth(4).unwrap().split(',').collect();
    assert!(row[1..7].iter().all(|c| !c.is_empty()), "{row:?}");
    assert!(row[7..].iter().all(|c| c.is_empty()), "{row:?}");
}

#[test]
fn partial_csv_says_how_far_and_leaves_unreached_episodes_empty() {
    let mut t = crate::Trainer::new(Experiment::new(config(3, 10).check().unwrap()));
    t.advance(1);
    let p = t.progress();
    let text = csv::partial(&p, &t.curves(), &t.curves_stderr());
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(
        lines[0],
        format!("# partial: runs done 0 of 3, episode {} of 10", p.episode)
    );
    assert!(p.episode < 10, "one round trains one episode: {p:?}");
    assert_eq!(lines[1], CURVES_HEADER);
    assert_eq!(lines.len(), 2 + 10);
    assert!(lines[2].split(',').skip(1).take(6).all(|c| !c.is_empty()));
    assert_eq!(
        lines[11],
        format!("10{}", ",".repeat(12)),
        "episode 10: no run yet"
    );
}

/// The data rows of a curves CSV, each without its first `skip` cells.
fn data_rows(text: &str, skip: usize) -> Vec<String> {
    let rows = text.lines().filter(|l| !l.starts_with('#')).skip(1);
    rows.map(|l| l.splitn(skip + 1, ',').last().unwrap().to_string())
        .collect()
}

#[test]
fn sweep_and_compare_rows_are_the_train_rows_of_each_result() {
    let s = sweep(config(3, 5), &[0.0, 0.1]);
    let text = csv::sweep(&s);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], format!("scale,{CURVES_HEADER}"));
    assert_eq!(lines.len(), 1 + 2 * 5);
    assert!(lines[1].starts_with("0,1,") && lines[6].starts_with("0.1,1,"));
    let alone = data_rows(&csv::train(&train(config(3, 5))), 0);
    assert_eq!(
        data_rows(&text, 1)[5..],
        alone[..],
        "s = 0.1 as trained alone"
    );

    let base = config(3, 5).check().unwrap();
    let algorithms = [
        crate::learn::rules::Algorithm::Q,
        crate::learn::rules::Algorithm::Qsd,
    ];
    let r = crate::study::compare::compare(&base, &algorithms, Experiment::train).unwrap();
    let text = csv::compare(&r);
    assert_eq!(
        text.lines().next().unwrap(),
        format!("algorithm,{CURVES_HEADER}")
    );
    assert!(text.lines().nth(6).unwrap().starts_with("qsd,1,"));
    assert_eq!(
        data_rows(&text, 1)[5..],
        alone[..],
        "qsd is the preset's rule"
    );
}

const TABLES_HEADER: &str = "s,max_success,success_episode,total_distance,min_distance,\
distance_episode,normalised_total_distance,normalised_min_distance,normalised_distance_episode,\
paper_max_success,paper_success_episode,paper_total_distance,paper_min_distance,\
paper_distance_episode";

#[test]
fn tables_csv_is_the_sweep_jsons_rows_beside_the_papers() {
    // 0.05: a scale factor the paper did not try (its cells are empty); 0.1: Table III/V's row.
    let s = sweep(config(4, 20), &[0.0, 0.05, 0.1]);
    let json: Value = serde_json::from_str(&to_json(&s)).unwrap();
    let text = tables::text(&s);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], TABLES_HEADER);
    assert_eq!(lines.len(), 1 + 3);
    let columns: Vec<&str> = TABLES_HEADER.split(',').collect();
    for (i, line) in lines[1..].iter().enumerate() {
        let cells: Vec<&str> = line.split(',').collect();
        assert_eq!(cells.len(), columns.len(), "{line}");
        let r = &json["results"][i];
        let expect = |column: &str| -> Value {
            let (side, key) = match column.strip_prefix("paper_") {
                Some(key) => ("paper", key),
                None => ("table", column),
            };
            let json_key = match key {
                "max_success" => "max_success_rate",
                "success_episode" => "success_episode_count",
                "distance_episode" => "distance_episode_count",
                "normalised_total_distance" => return r["normalised"]["total_distance"].clone(),
                "normalised_min_distance" => return r["normalised"]["min_distance"].clone(),
                "normalised_distance_episode" => return r["normalised"]["episode_count"].clone(),
                "s" => return r["scale"].clone(),
                other => other,
            };
            if r[side].is_null() {
                Value::Null
            } else {
                r[side][json_key].clone()
            }
        };
        for (column, cell) in columns.iter().zip(&cells) {
            let want = expect(column).as_f64();
            assert_eq!(number(cell), want, "{column} of row {}", i + 1);
        }
    }
    assert!(
        lines[2].ends_with(",,,,,"),
        "s = 0.05: no published row: {}",
        lines[2]
    );
    assert!(
        lines[3].ends_with(",0.84,79,15.08,13.3,22"),
        "Tables III and V at s = 0.1: {}",
        lines[3]
    );
}

#[test]
fn tables_csv_of_a_layout_the_paper_did_not_study_has_no_paper_values() {
    let mut c = config(2, 5);
    c.grid = "2x3".into();
    c.objects = vec![];
    let text = tables::text(&sweep(c, &[0.1]));
    let row = text.lines().nth(1).unwrap();
    assert!(row.starts_with("0.1,") && row.ends_with(",,,,,"), "{row}");
}

#[test]
fn names_say_grid_rule_s_and_seed() {
    let mut c = config(1, 1);
    c.seed = 1;
    assert_eq!(
        names::train(&c, Export::Csv),
        "qsd-train-3x3-qsd-s0.10-seed1.csv"
    );
    assert_eq!(
        names::train(&c, Export::Json),
        "qsd-train-3x3-qsd-s0.10-seed1.json"
    );
    assert_eq!(
        names::train(&c, Export::PartialCsv),
        "qsd-train-3x3-qsd-s0.10-seed1-partial.csv"
    );
    c.grid = "04X4".into();
    c.algorithm = crate::learn::rules::Algorithm::ExpectedSarsa;
    c.scale = 0.125;
    c.seed = 42;
    assert_eq!(
        names::train(&c, Export::Json),
        "qsd-train-4x4-expected-sarsa-s0.125-seed42.json",
        "every digit s needs, so 0.125 and 0.13 do not share a name"
    );
    let paper = &[0.0, 0.04, 0.08, 0.10, 0.15, 0.20, 0.24];
    let c = config(1, 1);
    assert_eq!(
        names::sweep(&c, paper, Export::TablesCsv),
        "qsd-sweep-3x3-qsd-s0.00-0.24-seed1-tables.csv"
    );
    assert_eq!(
        names::sweep(&c, &[0.2, 0.1], Export::Json),
        "qsd-sweep-3x3-qsd-s0.10-0.20-seed1.json"
    );
    assert_eq!(
        names::sweep(&c, &[0.3], Export::Csv),
        "qsd-sweep-3x3-qsd-s0.30-seed1.csv"
    );
}

#[test]
fn an_export_a_result_does_not_have_is_refused_naming_the_choices() {
    assert_eq!(Export::parse("csv", &names::TRAIN), Ok(Export::Csv));
    let e = Export::parse("tables-csv", &names::TRAIN).unwrap_err();
    assert_eq!(e.field(), "format");
    assert_eq!(
        e.to_string(),
        "format: must be one of json, csv, partial-csv, got \"tables-csv\""
    );
    assert_eq!(
        Export::parse("tables-csv", &names::SWEEP),
        Ok(Export::TablesCsv)
    );
}
