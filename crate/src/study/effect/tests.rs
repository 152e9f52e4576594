use super::*;
use crate::config::presets::Preset;
use crate::run::metrics::Curves;
use crate::Experiment;

/// A real (tiny) train result of `episodes` episodes, to hold hand-made curves.
fn report(episodes: u32, edit: impl FnOnce(&mut crate::Config)) -> TrainReport {
    let mut c = Preset::Paper3x3.config();
    c.runs = 2;
    c.episodes = episodes;
    edit(&mut c);
    Experiment::new(c.check().unwrap()).train()
}

fn curve<'a>(c: &'a mut Curves, name: &str) -> &'a mut Vec<f64> {
    match name {
        "mean_reward" => &mut c.mean_reward,
        "success_rate" => &mut c.success_rate,
        "mean_step_distance" => &mut c.mean_step_distance,
        _ => unreachable!("{name}"),
    }
}

/// Sets one curve's means and standard errors.
fn set(r: &mut TrainReport, name: &str, means: &[f64], errors: &[f64]) {
    *curve(&mut r.curves, name) = means.to_vec();
    *curve(&mut r.curves_stderr, name) = errors.to_vec();
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-12
}

fn close2(a: [f64; 2], b: [f64; 2]) -> bool {
    close(a[0], b[0]) && close(a[1], b[1])
}

#[test]
fn the_window_is_the_last_half_of_the_episodes_both_have() {
    let w = |a, b| {
        let w = Window::last_half(a, b);
        (w.first, w.last, w.count())
    };
    assert_eq!(w(100, 100), (51, 100, 50));
    assert_eq!(w(101, 101), (51, 101, 51));
    assert_eq!(w(3, 3), (2, 3, 2));
    assert_eq!(w(1, 1), (1, 1, 1));
    assert_eq!(w(100, 50), (26, 50, 25));
}

/// A at s = 0 and B at s = 0.2, four episodes of 100 runs, with hand-made curves whose window
/// (episodes 3–4) means and bounds are round numbers.
fn hand_built() -> (TrainReport, TrainReport) {
    let mut a = report(4, |c| c.scale = 0.0);
    let mut b = report(4, |c| c.scale = 0.2);
    for r in [&mut a, &mut b] {
        r.config.runs = 100;
    }
    let nan = f64::NAN;
    // Episodes 1–2 lie outside the window: their values must not count (NaN would show).
    set(
        &mut a,
        "mean_step_distance",
        &[9.0, 9.0, 1.0, 1.2],
        &[nan, nan, 0.02, 0.04],
    );
    set(
        &mut b,
        "mean_step_distance",
        &[0.0, 0.0, 0.9, 0.95],
        &[nan, nan, 0.01, 0.03],
    );
    set(
        &mut a,
        "success_rate",
        &[0.0, 0.0, 0.8, 0.9],
        &[nan, nan, 0.04, 0.03],
    );
    set(
        &mut b,
        "success_rate",
        &[1.0, 1.0, 0.78, 0.86],
        &[nan, nan, 0.05, 0.03],
    );
    set(
        &mut a,
        "mean_reward",
        &[0.0, 0.0, 5.0, 6.0],
        &[nan, nan, 0.2, 0.2],
    );
    set(
        &mut b,
        "mean_reward",
        &[0.0, 0.0, 4.0, 5.0],
        &[nan, nan, 0.1, 0.1],
    );
    (a, b)
}

#[test]
fn hand_built_curves_give_the_known_means_bounds_and_intervals() {
    let (a, b) = hand_built();
    let e = Effect::between(&a, &b).unwrap();
    assert_eq!((e.window.first, e.window.last), (3, 4));

    // Distance per step: means 1.1 and 0.925; bounds 0.03 and 0.02 (the means of the errors).
    let d = &e.step_distance;
    assert_eq!(d.curve, "mean_step_distance");
    assert!(close(d.a, 1.1) && close(d.b, 0.925) && close(d.difference, -0.175));
    assert!(close(d.se_a.unwrap(), 0.03) && close(d.se_b.unwrap(), 0.02));
    let half = 1.96 * (0.03f64.powi(2) + 0.02f64.powi(2)).sqrt();
    assert!(close2(d.ci95.unwrap(), [-0.175 - half, -0.175 + half]));
    // Relative, by the delta method: se = √(0.02² + (0.925/1.1)²·0.03²)/1.1.
    let rel = -0.175 / 1.1 * 100.0;
    let ratio: f64 = 0.925 / 1.1;
    let se = (0.02f64.powi(2) + ratio.powi(2) * 0.03f64.powi(2)).sqrt() / 1.1 * 100.0;
    assert!(close(d.relative_percent.unwrap(), rel));
    assert!(close2(
        d.relative_ci95.unwrap(),
        [rel - 1.96 * se, rel + 1.96 * se]
    ));

    // Success: means 0.85 and 0.82; the binomial errors' mean times √(100/99).
    let s = &e.success;
    assert_eq!(s.curve, "success_rate");
    let k = (100.0f64 / 99.0).sqrt();
    assert!(close(s.se_a.unwrap(), 0.035 * k) && close(s.se_b.unwrap(), 0.04 * k));
    let half = 1.96 * (0.035f64.powi(2) + 0.04f64.powi(2)).sqrt() * k;
    assert!(close2(s.ci95.unwrap(), [-0.03 - half, -0.03 + half]));
    assert_eq!(s.relative_percent, None);

    // Reward: 5.5 against 4.5, bounds 0.2 and 0.1, no rescaling.
    let r = &e.reward;
    assert!(close(r.difference, -1.0) && close(r.se_a.unwrap(), 0.2));
    let half = 1.96 * 0.05f64.sqrt();
    assert!(close2(r.ci95.unwrap(), [-1.0 - half, -1.0 + half]));

    // −15.909…% (CI −21.64… to −10.17…); −3.0 points (CI −3.0 ± 10.5… = −13.5 to 7.5).
    assert_eq!(
        e.sentence,
        "s = 0.20 vs s = 0.00, episodes 3–4: distance per step −15.9% (95% CI −21.6 to −10.2%), success −3.0 points (95% CI −13.5 to 7.5)"
    );
    assert_eq!(
        (e.label_a.as_str(), e.label_b.as_str()),
        ("s = 0.00", "s = 0.20")
    );
    assert_eq!(e.differs, ["scale"]);
    assert_eq!(e.notes, Vec::<String>::new());
}

#[test]
fn a_result_of_one_run_has_means_but_no_interval() {
    let (mut a, b) = hand_built();
    a.curves_stderr.mean_step_distance[3] = f64::NAN;
    a.curves_stderr.success_rate[2] = f64::NAN;
    let e = Effect::between(&a, &b).unwrap();
    assert_eq!(e.step_distance.se_a, None);
    assert_eq!(
        (e.step_distance.ci95, e.step_distance.relative_ci95),
        (None, None)
    );
    assert!(e.step_distance.relative_percent.is_some());
    assert!(e
        .sentence
        .contains("−15.9% (no 95% CI: a result of one run has no standard error)"));
    assert!(e.reward.ci95.is_some(), "reward's errors are all there");
}

#[test]
fn labels_name_the_settings_that_differ() {
    let pair = |ea: fn(&mut crate::Config), eb: fn(&mut crate::Config)| {
        let e = Effect::between(&report(4, ea), &report(4, eb)).unwrap();
        (e.label_a, e.label_b, e.differs, e.notes)
    };
    let (a, b, differs, _) = pair(
        |c| c.algorithm = crate::learn::rules::Algorithm::Q,
        |c| c.scale = 0.125,
    );
    assert_eq!((a.as_str(), b.as_str()), ("s = 0.00, q", "s = 0.125, qsd"));
    assert_eq!(differs, ["scale", "algorithm"]);
    // The paper's 4×4 against its 3×3: the grid says it, the objects need no words.
    let (a, b, _, _) = pair(
        |_| {},
        |c| {
            c.grid = "4x4".into();
            c.objects = vec![5, 6, 9, 10];
            c.max_steps = 13;
        },
    );
    assert_eq!(
        (a.as_str(), b.as_str()),
        ("3x3, max-steps 10", "4x4, max-steps 13")
    );
    let (a, b, _, _) = pair(|_| {}, |c| c.objects = vec![0, 8]);
    assert_eq!((a.as_str(), b.as_str()), ("objects G5", "objects G1, G9"));
    let (a, b, _, _) = pair(
        |c| c.start = crate::task::start::Start::Cell(0),
        |c| {
            c.alpha = 0.5;
            c.distance = crate::task::distance::DistanceModel::Joint;
        },
    );
    assert_eq!(
        (a.as_str(), b.as_str()),
        (
            "distance euclidean, start G1, α = 0.3",
            "distance joint, start none, α = 0.5"
        )
    );
    let (a, b, differs, notes) = pair(|_| {}, |_| {});
    assert_eq!((a.as_str(), b.as_str()), ("A", "B"));
    assert!(differs.is_empty());
    assert_eq!(notes.len(), 1);
    assert!(
        notes[0].contains("same runs, so every difference is 0"),
        "{notes:?}"
    );
    let (a, _, _, notes) = pair(|_| {}, |c| c.seed = 2);
    assert_eq!(a, "seed 1");
    assert!(notes[0].contains("only in the seed"), "{notes:?}");
}

#[test]
fn the_same_settings_differ_by_exactly_nothing() {
    let a = report(6, |_| {});
    let e = Effect::between(&a, &a.clone()).unwrap();
    for d in [&e.reward, &e.success, &e.step_distance] {
        assert_eq!(d.difference, 0.0, "{}", d.curve);
    }
    assert!(
        e.sentence.starts_with(
            "B vs A (the same settings), episodes 4–6: distance per step 0.0% (95% CI −"
        ),
        "{}",
        e.sentence
    );
}

#[test]
fn different_episode_counts_use_the_range_both_have_and_say_so() {
    let a = report(10, |_| {});
    let b = report(6, |c| c.scale = 0.2);
    let e = Effect::between(&a, &b).unwrap();
    assert_eq!((e.window.first, e.window.last), (4, 6));
    assert_eq!((e.window.episodes_a, e.window.episodes_b), (10, 6));
    assert!(
        e.sentence.contains(", episodes 4–6 of the 6 both ran: "),
        "{}",
        e.sentence
    );
    assert_eq!(e.label_a, "s = 0.00, episodes 10");
    assert!(
        e.notes[0].starts_with("A ran 10 episodes and B 6"),
        "{:?}",
        e.notes
    );
    // The window mean is over those episodes exactly.
    let want = a.curves.mean_reward[3..6].iter().sum::<f64>() / 3.0;
    assert!(close(e.reward.a, want));
}

#[test]
fn different_success_definitions_are_compared_on_the_table_cleaned() {
    let a = report(4, |_| {});
    let b = report(4, |c| c.success = crate::task::success::Success::Clean);
    let e = Effect::between(&a, &b).unwrap();
    assert_eq!(e.success.curve, "success_rate");
    assert!(e
        .notes
        .iter()
        .any(|n| n.starts_with("A counts success as terminated, B as clean")));
    let both = report(4, |c| c.success = crate::task::success::Success::Clean);
    let e = Effect::between(&both, &b).unwrap();
    assert_eq!(e.success.curve, "clean_success_rate");
}

#[test]
fn bad_results_and_windows_are_named() {
    let a = report(4, |_| {});
    let mut b = a.clone();
    b.curves.mean_reward.pop();
    let e = Effect::between(&a, &b).unwrap_err();
    assert_eq!(
        e.to_string(),
        "b: curves.mean_reward has 3 values for config.episodes 4"
    );
    let mut c = a.clone();
    c.curves.success_rate[3] = f64::NAN;
    let e = Effect::between(&c, &a).unwrap_err();
    assert_eq!(
        e.to_string(),
        "a: curves.success_rate has no value at episode 4"
    );
    let mut w = Window::last_half(4, 4);
    w.last = 5;
    assert!(Effect::over(&a, &a, w)
        .unwrap_err()
        .to_string()
        .starts_with("window: episodes 3 to 5"));
    let e = parse_result("{\"config\": 1}", Side::B).unwrap_err();
    assert!(e.to_string().starts_with("b: not a train result"), "{e}");
}

#[test]
fn a_result_read_back_from_its_json_gives_the_same_effect() {
    // serde_json's default float parsing may miss the written value by an ulp, so the numbers
    // agree to rounding and the sentence exactly.
    let a = report(8, |_| {});
    let b = report(8, |c| c.scale = 0.3);
    let text = |r: &TrainReport| crate::run::report::to_json(r);
    let parsed = |r: &TrainReport, s| parse_result(&text(r), s).unwrap();
    let read = Effect::between(&parsed(&a, Side::A), &parsed(&b, Side::B)).unwrap();
    let direct = Effect::between(&a, &b).unwrap();
    assert_eq!(read.sentence, direct.sentence);
    let near = |x: f64, y: f64| (x - y).abs() <= 1e-12 * x.abs().max(1.0);
    for (r, d) in [
        (&read.reward, &direct.reward),
        (&read.success, &direct.success),
        (&read.step_distance, &direct.step_distance),
    ] {
        assert!(near(r.a, d.a) && near(r.b, d.b) && near(r.difference, d.difference));
        let (rc, dc) = (r.ci95.unwrap(), d.ci95.unwrap());
        assert!(near(rc[0], dc[0]) && near(rc[1], dc[1]), "{}", r.curve);
    }
}

#[test]
fn every_differing_setting_is_named_by_a_schema_flag() {
    let a = Preset::Paper3x3.config();
    let b = Preset::Replica4x4.config();
    for d in labels::differences(&a, &b) {
        assert!(
            crate::config::schema::by_flag(d.flag).is_some_and(|f| f.config),
            "{}",
            d.flag
        );
    }
}
