use super::*;

fn config(given: &[(&str, &str)]) -> Config {
    let r = resolve(given.iter().copied());
    assert!(r.problems.is_empty(), "{given:?}: {:?}", r.problems);
    r.config
}

#[test]
fn no_fields_is_paper_3x3() {
    assert_eq!(config(&[]), Preset::Paper3x3.config());
}

#[test]
fn a_paper_grid_picks_its_preset_however_it_is_written() {
    for grid in ["4x4", "4X4", "04x4", "4x04", " 4x4 "] {
        let c = config(&[("grid", grid)]);
        assert_eq!(c, Preset::Paper4x4.config(), "{grid}");
    }
}

#[test]
fn a_named_preset_keeps_its_values_on_another_grid() {
    let c = config(&[("preset", "paper-3x3"), ("grid", "4x4")]);
    assert_eq!(c.preset.as_deref(), Some("paper-3x3"));
    assert_eq!(
        c.objects,
        vec![5, 6, 9, 10],
        "a paper grid brings the paper's objects"
    );
    assert_eq!(c.epsilon, Preset::Paper3x3.config().epsilon);
    let c = config(&[("preset", "paper-4x4"), ("grid", "3x3")]);
    assert_eq!((c.objects.clone(), c.max_steps), (vec![4], 13));
    let c = config(&[("preset", "paper-3x3"), ("grid", "2x4")]);
    assert_eq!(
        (c.preset.as_deref(), c.objects.len()),
        (Some("paper-3x3"), 0)
    );
}

#[test]
fn a_custom_grid_without_a_preset_has_none() {
    let c = config(&[("grid", "2x4"), ("objects", "1")]);
    assert_eq!(c.preset, None);
    assert_eq!((c.grid.as_str(), c.objects.clone()), ("2x4", vec![1]));
    assert_eq!(c.epsilon, Preset::Paper3x3.config().epsilon);
}

#[test]
fn every_field_reads_its_text() {
    let c = config(&[
        ("algorithm", "sarsa"),
        ("distance", "joint"),
        ("start", "0"),
        ("alpha", "0.5"),
        ("max-steps", "20"),
        ("seed", "9"),
        ("reward-repeat", "-0.5"),
        ("objects", "none"),
    ]);
    assert_eq!(c.algorithm, Algorithm::Sarsa);
    assert_eq!(c.distance, DistanceModel::Joint);
    assert_eq!(
        (c.start, c.alpha, c.max_steps, c.seed),
        (crate::task::start::Start::Cell(0), 0.5, 20, 9)
    );
    assert_eq!((c.reward_repeat, c.objects.len()), (-0.5, 0));
}

#[test]
fn problems_keep_the_preset_value_and_name_the_field() {
    let r = resolve([
        ("alpha", "0x1"),
        ("runs", "abc"),
        ("colour", "red"),
        ("grid", "9x9"),
    ]);
    let fields: Vec<&str> = r.problems.iter().map(|e| e.field()).collect();
    assert_eq!(fields, ["key", "grid", "alpha", "runs"]);
    assert_eq!(r.config, Preset::Paper3x3.config());
}

#[test]
fn a_repeated_key_is_reported_and_the_last_value_used() {
    let r = resolve([("alpha", "0.2"), ("alpha", "0.4")]);
    assert_eq!(r.config.alpha, 0.4);
    assert_eq!(r.problems.len(), 1);
    assert!(r.problems[0]
        .to_string()
        .starts_with("alpha: given more than once"));
}
