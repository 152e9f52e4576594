//! The wasm core under Node, driven through the same bindings the page's worker uses
//! (`qsd::web`). `scripts/test.sh` first runs the *native* `qsd` and writes its JSON to
//! `target/native-reference/`; these tests check that wasm produces the same bytes.
#![cfg(target_arch = "wasm32")]

use js_sys::Reflect;
use qsd::web::{
    arm_poses, compare_effect, config_warnings, learning_spread, load_q, load_q_bytes, plan_sweep,
    play_moves, resolve_config, train_blocks, validate_config, Inspector, Lab, Merge,
};
use wasm_bindgen::prelude::*;
use wasm_bindgen_test::*;

#[wasm_bindgen(module = "fs")]
extern "C" {
    #[wasm_bindgen(js_name = readFileSync, catch)]
    fn read_file_sync(path: &str, encoding: &str) -> Result<String, JsValue>;
}

/// The native reference written by scripts/test.sh in this test run.
fn native_reference(name: &str) -> String {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../target/native-reference/");
    read_file_sync(&format!("{dir}{name}"), "utf8").unwrap_or_else(|_| {
        panic!("missing {dir}{name}: run scripts/test.sh, which writes it first")
    })
}

/// The core's resolution rule on `[[key, text], …]`, as the page's link uses it.
fn resolve(pairs: &[(&str, &str)]) -> JsValue {
    resolve_config(serde_wasm_bindgen::to_value(pairs).unwrap()).unwrap()
}

/// The configuration of the reference runs, resolved as `qsd train --preset P --scale 0.1
/// --runs 50 --seed 7` resolves it.
fn config(preset: &str) -> JsValue {
    config_with(preset, &[])
}

/// [`config`] with more link keys, e.g. `("start", "stay")`.
fn config_with(preset: &str, more: &[(&str, &str)]) -> JsValue {
    let mut pairs = vec![
        ("preset", preset),
        ("scale", "0.1"),
        ("runs", "50"),
        ("seed", "7"),
    ];
    pairs.extend_from_slice(more);
    let r = resolve(&pairs);
    let problems = js_sys::Array::from(&Reflect::get(&r, &"problems".into()).unwrap());
    assert_eq!(problems.length(), 0);
    Reflect::get(&r, &"config".into()).unwrap()
}

fn prop(value: &JsValue, key: &str) -> JsValue {
    Reflect::get(value, &key.into()).unwrap()
}

fn train(config: JsValue, budget: f64) -> String {
    let mut lab = Lab::new(config).unwrap();
    while !lab.advance(budget) {}
    lab.result_json().unwrap()
}

#[wasm_bindgen_test]
fn wasm_training_matches_native_bit_for_bit_3x3() {
    let native = native_reference("train-3x3.json");
    assert_eq!(train(config("paper-3x3"), 5_000.0), native.trim_end());
}

#[wasm_bindgen_test]
fn wasm_training_matches_native_bit_for_bit_4x4() {
    let native = native_reference("train-4x4.json");
    assert_eq!(train(config("paper-4x4"), 50_000.0), native.trim_end());
}

#[wasm_bindgen_test]
fn both_success_curves_and_the_start_modes_match_native_under_any_slicing() {
    // replica-3x3: success = clean, the arm over G1, Algorithm 2 as printed; then the arm
    // staying where the last episode ended. Slices of one step and of everything at once.
    for (file, c) in [
        ("train-replica-3x3.json", config("replica-3x3")),
        (
            "train-3x3-stay.json",
            config_with("paper-3x3", &[("start", "stay"), ("success", "clean")]),
        ),
    ] {
        let native = native_reference(file);
        assert_eq!(train(c.clone(), 1.0), native.trim_end(), "{file}");
        assert_eq!(train(c, 1e9), native.trim_end(), "{file}");
    }
}

#[wasm_bindgen_test]
fn training_in_one_call_equals_the_lab_and_native() {
    let native = native_reference("train-3x3.json");
    assert_eq!(
        qsd::web::train(config("paper-3x3")).unwrap(),
        native.trim_end()
    );
}

/// `config` trained in `workers` blocks (one Lab each, its sums handed over as bytes), merged.
fn train_split(config: JsValue, workers: u32, budget: f64) -> String {
    let runs = prop(&config, "runs").as_f64().unwrap() as u32;
    let parts = js_sys::Array::new();
    for pair in train_blocks(runs, workers).chunks(2) {
        let mut lab = Lab::block(config.clone(), pair[0], pair[1]).unwrap();
        while !lab.advance(budget) {}
        parts.push(&lab.part());
    }
    // The blocks merge in any order.
    let merge = Merge::new(config).unwrap();
    merge.result_json(parts.reverse()).unwrap()
}

#[wasm_bindgen_test]
fn a_train_split_over_workers_merges_into_the_native_result() {
    for (file, c) in [
        ("train-3x3.json", config("paper-3x3")),
        ("train-4x4.json", config("paper-4x4")),
    ] {
        let native = native_reference(file);
        for workers in [1, 2, 3, 7] {
            let json = train_split(c.clone(), workers, 20_000.0);
            assert_eq!(json, native.trim_end(), "{file}, {workers} workers");
        }
    }
}

#[wasm_bindgen_test]
fn a_split_merged_mid_training_reports_progress_and_refuses_a_result() {
    let c = config("paper-3x3");
    let merge = Merge::new(c.clone()).unwrap();
    let parts = js_sys::Array::new();
    for pair in train_blocks(50, 2).chunks(2) {
        let mut lab = Lab::block(c.clone(), pair[0], pair[1]).unwrap();
        lab.advance(1.0);
        parts.push(&lab.part());
    }
    let so_far = merge.so_far(parts.clone()).unwrap();
    let progress = prop(&so_far, "progress");
    assert_eq!(prop(&progress, "episode").as_f64(), Some(1.0));
    assert_eq!(prop(&progress, "runs").as_f64(), Some(50.0));
    assert!(prop(&so_far, "curves").is_object());
    assert!(merge.result_json(parts.clone()).is_err(), "not finished");
    parts.pop();
    assert!(merge.result_json(parts).is_err(), "a block missing");
    assert!(Lab::block(c, 10, 60).is_err(), "runs outside the training");
}

#[wasm_bindgen_test]
fn slice_size_does_not_change_the_result() {
    assert_eq!(
        train(config("paper-3x3"), 1.0),
        train(config("paper-3x3"), 1e9)
    );
}

#[wasm_bindgen_test]
fn bad_configurations_come_back_as_typed_errors() {
    let c = config("paper-3x3");
    Reflect::set(&c, &"alpha".into(), &1.5.into()).unwrap();
    let want = "alpha: must be in (0, 1], got 1.5";
    let e = validate_config(c.clone()).unwrap();
    assert_eq!(prop(&e, "message").as_string().unwrap(), want);
    assert_eq!(prop(&e, "field").as_string().unwrap(), "alpha");
    assert_eq!(prop(&e, "allowed").as_string().unwrap(), "(0, 1]");
    assert_eq!(prop(&e, "got").as_string().unwrap(), "1.5");
    let err = Lab::new(c).err().expect("alpha 1.5 must be refused");
    assert_eq!(prop(&err, "message").as_string().unwrap(), want);
    assert_eq!(prop(&err, "field").as_string().unwrap(), "alpha");

    let c = config("paper-3x3");
    Reflect::set(&c, &"runs".into(), &"many".into()).unwrap();
    let e = validate_config(c).unwrap();
    assert_eq!(prop(&e, "field").as_string().unwrap(), "config");
}

/// Every kind of refusal reaches JavaScript as its parts, `{kind, field, allowed, got, reason,
/// message}`: from the link rule's problems, from `validate_config`, and thrown by `Lab` (an
/// `Error` carrying them), so the page never reads a message to find a control or its words.
#[wasm_bindgen_test]
fn every_error_kind_reaches_javascript_as_its_parts() {
    let first_problem =
        |pairs: &[(&str, &str)]| js_sys::Array::from(&prop(&resolve(pairs), "problems")).get(0);
    let text = |v: &JsValue, key: &str| prop(v, key).as_string();
    let cases = [
        (
            first_problem(&[("epsilon", "7")]),
            "out-of-range",
            "epsilon",
            Some("7"),
        ),
        (
            first_problem(&[("objects", "4,x")]),
            "malformed",
            "objects",
            None,
        ),
        (
            first_problem(&[("distance", "manhattan")]),
            "unknown-name",
            "distance",
            Some("\"manhattan\""),
        ),
        (
            first_problem(&[("speed-of-light", "1")]),
            "unknown-key",
            "key",
            Some("\"speed-of-light\""),
        ),
        (
            first_problem(&[("runs", "5"), ("runs", "6")]),
            "repeated",
            "runs",
            Some("\"6\""),
        ),
        (
            validate_config(config_with(
                "paper-3x3",
                &[("grid", "5x5"), ("objects", "none")],
            ))
            .unwrap(),
            "too-large",
            "grid",
            None,
        ),
        (
            validate_config(config_with(
                "paper-3x3",
                &[("objects", "0,1,2,3,4,5,6,7,8")],
            ))
            .unwrap(),
            "invalid",
            "objects",
            None,
        ),
    ];
    for (e, kind, field, got) in cases {
        assert_eq!(text(&e, "kind").as_deref(), Some(kind));
        assert_eq!(text(&e, "field").as_deref(), Some(field), "{kind}");
        assert_eq!(text(&e, "got").as_deref(), got, "{kind}");
        let reason = text(&e, "reason").unwrap();
        assert_eq!(
            text(&e, "message").unwrap(),
            format!("{field}: {reason}"),
            "{kind}"
        );
        let sized = prop(&e, "bytes").as_f64().zip(prop(&e, "limit").as_f64());
        assert_eq!(
            sized.is_some_and(|(b, l)| b > l),
            kind == "too-large",
            "{kind}"
        );
        if kind != "unknown-key" {
            assert!(
                text(&e, "allowed").is_some(),
                "{kind}: the field's allowed values"
            );
        }
    }
    // Thrown: a JS Error with the same parts.
    let thrown = Lab::new(config_with(
        "paper-3x3",
        &[("grid", "5x5"), ("objects", "none")],
    ))
    .err()
    .expect("a 5x5 all-free table is over the Q-table limit");
    assert!(thrown.is_instance_of::<js_sys::Error>());
    assert_eq!(text(&thrown, "kind").as_deref(), Some("too-large"));
    assert_eq!(text(&thrown, "field").as_deref(), Some("grid"));
    assert!(prop(&thrown, "bytes").as_f64().unwrap() > prop(&thrown, "limit").as_f64().unwrap());
}

#[wasm_bindgen_test]
fn a_sweep_plan_is_checked_before_any_work() {
    let scales = plan_sweep(config("paper-4x4"), "").unwrap();
    assert_eq!(scales, vec![0.0, 0.04, 0.06, 0.08, 0.10, 0.12]);
    assert_eq!(
        plan_sweep(config("paper-3x3"), "0, 0.1").unwrap(),
        vec![0.0, 0.1]
    );
    for bad in ["0,5000", "0,x", &vec!["0.1"; 100].join(",")] {
        let e = plan_sweep(config("paper-3x3"), bad).unwrap_err();
        assert_eq!(prop(&e, "field").as_string().unwrap(), "scales", "{bad}");
    }
}

#[wasm_bindgen_test]
fn links_resolve_like_the_command_line() {
    let r = resolve(&[("preset", "paper-3x3"), ("grid", "4X4"), ("alpha", "0x1")]);
    let c = prop(&r, "config");
    assert_eq!(prop(&c, "grid").as_string().unwrap(), "4x4");
    let objects: Vec<f64> = js_sys::Array::from(&prop(&c, "objects"))
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(objects, vec![5.0, 6.0, 9.0, 10.0]);
    let problems = js_sys::Array::from(&prop(&r, "problems"));
    assert_eq!(problems.length(), 1);
    assert_eq!(
        prop(&problems.get(0), "field").as_string().unwrap(),
        "alpha"
    );
}

#[wasm_bindgen_test]
fn the_schema_lists_every_field_and_preset() {
    let s = qsd::web::schema().unwrap();
    let length = |key: &str| js_sys::Array::from(&prop(&s, key)).length() as usize;
    assert_eq!(length("fields"), qsd::config::schema::FIELDS.len());
    assert_eq!(length("presets"), qsd::config::presets::Preset::ALL.len());
    assert_eq!(
        length("presets"),
        4,
        "paper-3x3, paper-4x4, replica-3x3, replica-4x4"
    );
    let success = js_sys::Array::from(&prop(&s, "success_definitions"));
    assert_eq!(success.length(), 2);
    let clean = success.get(1);
    assert_eq!(
        prop(&clean, "curve").as_string().unwrap(),
        "clean_success_rate"
    );
}

#[wasm_bindgen_test]
fn a_valid_configuration_validates() {
    assert!(validate_config(config("paper-4x4")).unwrap().is_null());
}

#[wasm_bindgen_test]
fn arm_poses_cover_every_cell() {
    let poses: js_sys::Array = arm_poses(4, 4).unwrap().into();
    assert_eq!(poses.length(), 16);
    let points = Reflect::get(&poses.get(5), &"points".into()).unwrap();
    let tool = js_sys::Array::from(&Reflect::get(&points, &"tool".into()).unwrap());
    let z = tool.get(2).as_f64().unwrap();
    assert!(
        z.abs() < 1e-9,
        "the tool reaches the table surface, z = {z}"
    );
}

#[wasm_bindgen_test]
fn optimum_of_the_paper_layouts() {
    for (preset, length) in [("paper-3x3", 7.0), ("paper-4x4", 11.0)] {
        let o = qsd::web::optimum(config(preset)).unwrap();
        let got = Reflect::get(&o, &"optimal_tour_length".into()).unwrap();
        assert_eq!(got.as_f64(), Some(length), "{preset}");
    }
}

#[wasm_bindgen_test]
fn be_the_arm_scores_the_ring_as_the_shortest_tour_and_refuses_a_cell_off_the_table() {
    let played = play_moves(config("paper-3x3"), vec![0, 1, 2, 5, 8, 7, 6, 3]).unwrap();
    assert_eq!(prop(&played, "distance").as_f64(), Some(7.0));
    assert_eq!(prop(&played, "shortest").as_bool(), Some(true));
    assert_eq!(prop(&played, "reward").as_f64(), Some(8.0));
    let e = play_moves(config("paper-3x3"), vec![0, 9]).unwrap_err();
    assert_eq!(prop(&e, "field").as_string().as_deref(), Some("moves"));
    let message = prop(&e, "message").as_string().unwrap();
    assert!(message.contains("G10 is not a cell"), "{message}");
}

#[wasm_bindgen_test]
fn a_sweep_assembled_from_separate_trainings_equals_the_native_sweep() {
    let reports: Vec<JsValue> = [0.0, 0.1, 0.2]
        .iter()
        .map(|&s| {
            let c = config("paper-3x3");
            Reflect::set(&c, &"scale".into(), &s.into()).unwrap();
            js_sys::JSON::parse(&train(c, 1e9)).unwrap()
        })
        .collect();
    let assembled = qsd::web::assemble_sweep(config("paper-3x3"), reports).unwrap();
    assert_eq!(assembled, native_reference("sweep-3x3.json").trim_end());
    let empty = js_sys::Object::new().into();
    assert!(qsd::web::assemble_sweep(config("paper-3x3"), vec![empty]).is_err());
}

#[wasm_bindgen_test]
fn rival_algorithms_match_native_bit_for_bit() {
    for algorithm in ["aware", "expected-sarsa"] {
        let c = config("paper-3x3");
        Reflect::set(&c, &"algorithm".into(), &algorithm.into()).unwrap();
        let native = native_reference(&format!("train-3x3-{algorithm}.json"));
        assert_eq!(train(c, 5_000.0), native.trim_end(), "{algorithm}");
    }
}

/// The distance models beyond cell units: the table in metres and the UR10's joint-space and
/// move-time costs (inverse kinematics, i.e. `asin`, `atan2`, `hypot`, …, through `libm`).
const DISTANCES: [&str; 3] = ["metres", "joint", "time"];

fn with_distance(preset: &str, distance: &str) -> JsValue {
    let c = config(preset);
    Reflect::set(&c, &"distance".into(), &distance.into()).unwrap();
    c
}

/// `JSON.stringify(object[key])`: a JavaScript number prints as the shortest decimal that reads
/// back as the same f64, so equal strings mean equal bits.
fn field(object: &JsValue, key: &str) -> String {
    let value = Reflect::get(object, &key.into()).unwrap();
    assert!(!value.is_undefined(), "no field {key}");
    js_sys::JSON::stringify(&value).unwrap().into()
}

#[wasm_bindgen_test]
fn every_distance_model_trains_bit_for_bit_with_native() {
    for distance in DISTANCES {
        let wasm = train(with_distance("paper-3x3", distance), 5_000.0);
        let native = native_reference(&format!("train-3x3-{distance}.json"));
        // The fields that once differed in the last digits, named for a readable failure…
        let greedy =
            |json: &str| Reflect::get(&js_sys::JSON::parse(json).unwrap(), &"greedy".into());
        let (w, n) = (greedy(&wasm).unwrap(), greedy(&native).unwrap());
        for key in ["optimal_tour_length", "gap"] {
            assert_eq!(field(&w, key), field(&n, key), "{distance}: greedy.{key}");
        }
        assert_ne!(
            field(&w, "gap"),
            "null",
            "{distance}: run 0's greedy tour should finish"
        );
        // …and then every byte.
        assert_eq!(wasm, native.trim_end(), "{distance}");
    }
}

#[wasm_bindgen_test]
fn every_distance_model_has_the_native_optimum() {
    for (preset, grid) in [("paper-3x3", "3x3"), ("paper-4x4", "4x4")] {
        for distance in DISTANCES {
            let wasm = qsd::web::optimum(with_distance(preset, distance)).unwrap();
            let file = format!("optimum-{grid}-{distance}.json");
            let native = js_sys::JSON::parse(&native_reference(&file)).unwrap();
            for key in ["optimal_tour_length", "tour", "optimal_steps"] {
                assert_eq!(field(&wasm, key), field(&native, key), "{file}: {key}");
            }
        }
    }
}

#[wasm_bindgen_test]
fn live_standard_errors_have_the_curves_keys_and_end_as_the_reports() {
    let mut lab = Lab::new(config("paper-3x3")).unwrap();
    lab.advance(1.0);
    let early = lab.curves_stderr().unwrap();
    let reward = js_sys::Float64Array::from(prop(&early, "mean_reward"));
    assert!(
        reward.get_index(0) >= 0.0,
        "episode 1 reached by the whole block"
    );
    assert!(reward.get_index(1).is_nan(), "episode 2 not reached yet");
    while !lab.advance(1e9) {}
    let live = lab.curves_stderr().unwrap();
    let report = js_sys::JSON::parse(&lab.result_json().unwrap()).unwrap();
    let saved = prop(&report, "curves_stderr");
    for key in [
        "success_rate",
        "mean_reward",
        "mean_steps",
        "mean_episode_distance",
        "mean_step_distance",
    ] {
        let live: Vec<f64> = js_sys::Float64Array::from(prop(&live, key)).to_vec();
        let saved: Vec<f64> = js_sys::Array::from(&prop(&saved, key))
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect();
        assert_eq!(live, saved, "{key}");
    }
}

#[wasm_bindgen_test]
fn the_papers_tables_cross_to_javascript() {
    let t = qsd::web::paper_tables("paper-4x4").unwrap();
    assert_eq!(prop(&t, "tables").as_string().unwrap(), "Tables IV and VI");
    assert_eq!(prop(&t, "chosen_scale").as_f64(), Some(0.08));
    let rows = js_sys::Array::from(&prop(&t, "rows"));
    assert_eq!(rows.length(), 6);
    assert_eq!(prop(&rows.get(5), "total_distance").as_f64(), Some(48.03));
    assert_eq!(prop(&rows.get(0), "max_success_rate").as_f64(), Some(0.58));
    let e = qsd::web::paper_tables("paper-5x5").unwrap_err();
    assert_eq!(prop(&e, "field").as_string().unwrap(), "preset");
}

#[wasm_bindgen_test]
fn a_one_run_sweep_assembles_with_null_standard_errors() {
    let reports: Vec<JsValue> = [0.0, 0.1]
        .iter()
        .map(|&s| {
            let c = config("paper-3x3");
            Reflect::set(&c, &"scale".into(), &s.into()).unwrap();
            Reflect::set(&c, &"runs".into(), &1.into()).unwrap();
            js_sys::JSON::parse(&train(c, 1e9)).unwrap()
        })
        .collect();
    let c = config("paper-3x3");
    Reflect::set(&c, &"runs".into(), &1.into()).unwrap();
    let assembled = qsd::web::assemble_sweep(c, reports).unwrap();
    assert!(
        assembled.contains("\"mean_reward\": [\n          null,"),
        "{assembled}"
    );
}

/// Every rule, for the inspector's references (`q-3x3-<algorithm>-run7.json`).
const ALGORITHMS: [&str; 6] = ["q", "qsd", "sarsa", "expected-sarsa", "shaped", "aware"];

fn with_algorithm(algorithm: &str) -> JsValue {
    let c = config("paper-3x3");
    Reflect::set(&c, &"algorithm".into(), &algorithm.into()).unwrap();
    c
}

#[wasm_bindgen_test]
fn the_inspected_run_saves_the_native_q_table_byte_for_byte_for_every_rule() {
    // Natively, the inspector's table equals batch training's after every episode (tested in
    // the core); here, the wasm inspector writes the native `train --save-q` file exactly.
    for algorithm in ALGORITHMS {
        let mut insp = Inspector::new(with_algorithm(algorithm), 7.0).unwrap();
        insp.finish();
        let native = native_reference(&format!("q-3x3-{algorithm}-run7.json"));
        assert_eq!(insp.save_q(), native, "{algorithm}");
    }
}

#[wasm_bindgen_test]
fn the_inspected_run_zero_ends_on_the_batch_greedy_sequence() {
    let mut insp = Inspector::new(config("paper-3x3"), 0.0).unwrap();
    insp.finish();
    let tour = insp.greedy_tour().unwrap();
    let native = js_sys::JSON::parse(&native_reference("train-3x3.json")).unwrap();
    let greedy = prop(&native, "greedy");
    assert_eq!(field(&tour, "sequence"), field(&greedy, "sequence"));
    assert_eq!(
        field(&tour, "distance"),
        field(&greedy, "sequence_distance")
    );
}

#[wasm_bindgen_test]
fn moves_step_back_and_forth_as_plain_objects() {
    let c = config("paper-3x3");
    Reflect::set(&c, &"episodes".into(), &300.into()).unwrap();
    let mut insp = Inspector::new(c, 2.0).unwrap();
    let records: Vec<String> = (0..1200)
        .map(|_| {
            js_sys::JSON::stringify(&insp.step_move().unwrap())
                .unwrap()
                .into()
        })
        .collect();
    let first = js_sys::JSON::parse(&records[0]).unwrap();
    assert_eq!(field(&first, "state"), "\"0000-0000\"");
    assert_eq!(field(&first, "arm"), "null");
    for key in [
        "q_before",
        "bootstrap",
        "target",
        "learning_step",
        "q_after",
        "ties",
    ] {
        assert!(prop(&first, key).as_f64().is_some(), "{key}");
    }
    for want in records.iter().rev().take(1100) {
        let got: String = js_sys::JSON::stringify(&insp.back().unwrap())
            .unwrap()
            .into();
        assert_eq!(&got, want);
    }
    for want in &records[100..] {
        let got: String = js_sys::JSON::stringify(&insp.step_move().unwrap())
            .unwrap()
            .into();
        assert_eq!(&got, want);
    }
    let position = insp.position().unwrap();
    assert_eq!(prop(&position, "moves").as_f64(), Some(1200.0));
    let row = js_sys::Array::from(&insp.row("0000-0000", None).unwrap());
    assert_eq!(row.length(), 9);
    let e = insp.row("0000", None).unwrap_err();
    assert_eq!(prop(&e, "field").as_string().unwrap(), "state");
    assert_eq!(js_sys::Array::from(&insp.records(5).unwrap()).length(), 5);
    let e = Inspector::new(config("paper-3x3"), 50.0).err().unwrap();
    assert_eq!(prop(&e, "field").as_string().unwrap(), "run");
}

#[wasm_bindgen_test]
fn a_native_q_table_file_loads_and_plays_and_a_bad_one_is_refused() {
    let text = native_reference("q-3x3-aware-run7.json");
    let loaded = load_q(&text).unwrap();
    assert_eq!(loaded.save_q(), text);
    let play = loaded.play().unwrap();
    assert_eq!(prop(&play, "run").as_f64(), Some(7.0));
    assert!(prop(&prop(&play, "tour"), "sequence").is_array());
    let row = js_sys::Array::from(&loaded.row("0000-0000", None).unwrap());
    assert_eq!(row.length(), 9);
    for bad in ["{}", "not json", &native_reference("train-3x3.json")] {
        let e = load_q(bad).err().unwrap();
        assert_eq!(prop(&e, "field").as_string().unwrap(), "q", "{bad}");
    }
}

#[wasm_bindgen_test]
fn the_page_refuses_the_q_table_files_the_cli_refuses() {
    use serde_json::{json, Value};
    let text = native_reference("q-3x3-aware-run7.json");
    let message = |e: JsValue| prop(&e, "message").as_string().unwrap();
    let edited = |edit: fn(&mut Value)| {
        let mut v: Value = serde_json::from_str(&text).unwrap();
        edit(&mut v);
        v.to_string()
    };
    for (bad, want) in [
        (
            edited(|v| v["version"] = json!(1.0)),
            "version: must be a whole number",
        ),
        (
            edited(|v| v["config"]["runs"] = json!(1000.0)),
            "config.runs: must be a whole number",
        ),
        (
            edited(|v| v["config"]["preset"] = json!("evil")),
            "config.preset: \"evil\" is not a preset",
        ),
        (format!("\u{FEFF}{text}"), "byte-order mark"),
        (
            text.replacen('{', "{\"format\": \"evil\",", 1),
            "format: given twice",
        ),
        (
            text.replacen("\"version\": 1", "\"version\": 18446744073709551617", 1),
            "too large a whole number",
        ),
    ] {
        let got = message(load_q(&bad).err().unwrap());
        assert!(got.contains(want), "{got} lacks {want}");
    }
    let utf16: Vec<u8> = [0xFF, 0xFE]
        .into_iter()
        .chain(text.encode_utf16().flat_map(u16::to_le_bytes))
        .collect();
    assert!(message(load_q_bytes(&utf16).err().unwrap()).contains("UTF-16"));
    assert!(load_q_bytes(text.as_bytes()).is_ok());
}

/// The page's "Rows 3→4, then Columns 3→4": a 4×4 table, G5 its only object, 3×3's step limit.
fn four_by_four_g5() -> JsValue {
    let c = config("paper-3x3");
    Reflect::set(&c, &"grid".into(), &"4x4".into()).unwrap();
    let objects = js_sys::Array::of1(&4.into());
    Reflect::set(&c, &"objects".into(), &objects).unwrap();
    Reflect::set(&c, &"runs".into(), &5.into()).unwrap();
    Reflect::set(&c, &"episodes".into(), &5.into()).unwrap();
    c
}

#[wasm_bindgen_test]
fn config_warnings_names_a_step_limit_below_the_free_cells_before_any_training() {
    let warnings = js_sys::Array::from(&config_warnings(four_by_four_g5()).unwrap());
    assert_eq!(warnings.length(), 1);
    let w = warnings.get(0);
    assert_eq!(prop(&w, "field").as_string().unwrap(), "max-steps");
    assert_eq!(
        prop(&w, "message").as_string().unwrap(),
        "max-steps 10 is below the 15 free cells: no episode can clean the table (raise it to at least 15)"
    );
    // The same list as the train result's, and as the resolved link's.
    let report = js_sys::JSON::parse(&train(four_by_four_g5(), 1e9)).unwrap();
    assert_eq!(
        field(&report, "warnings"),
        String::from(js_sys::JSON::stringify(&warnings).unwrap())
    );
    let r = resolve(&[("preset", "paper-3x3"), ("grid", "4x4"), ("objects", "4")]);
    assert_eq!(field(&r, "warnings"), field(&report, "warnings"));
    // The paper's presets: an empty list; a bad config: its typed error.
    let none = js_sys::Array::from(&config_warnings(config("paper-4x4")).unwrap());
    assert_eq!(none.length(), 0);
    let bad = config("paper-3x3");
    Reflect::set(&bad, &"alpha".into(), &1.5.into()).unwrap();
    let e = config_warnings(bad).unwrap_err();
    assert_eq!(prop(&e, "field").as_string().unwrap(), "alpha");
}

#[wasm_bindgen_test]
fn sweep_warnings_are_the_assembled_sweeps() {
    let c = config("paper-3x3");
    Reflect::set(&c, &"algorithm".into(), &"q".into()).unwrap();
    let before = qsd::web::sweep_warnings(c.clone(), "0, 0.1").unwrap();
    let fields: Vec<String> = js_sys::Array::from(&before)
        .iter()
        .map(|w| prop(&w, "field").as_string().unwrap())
        .collect();
    assert_eq!(
        fields,
        ["algorithm"],
        "q trains every s alike; its own scale is not trained"
    );
    let reports: Vec<JsValue> = [0.0, 0.1]
        .iter()
        .map(|&s| {
            let one = c.clone();
            Reflect::set(&one, &"scale".into(), &s.into()).unwrap();
            js_sys::JSON::parse(&train(one, 1e9)).unwrap()
        })
        .collect();
    let assembled = qsd::web::assemble_sweep(c, reports).unwrap();
    let assembled = js_sys::JSON::parse(&assembled).unwrap();
    assert_eq!(
        field(&assembled, "warnings"),
        String::from(js_sys::JSON::stringify(&before).unwrap())
    );
    let none = qsd::web::sweep_warnings(config("paper-3x3"), "").unwrap();
    assert_eq!(js_sys::Array::from(&none).length(), 0);
}

#[wasm_bindgen_test]
fn compare_effect_of_two_page_results_equals_the_native_effect() {
    // A pinned at s = 0, B trained at s = 0.1: what `qsd effect` printed for the native files.
    let a = config("paper-3x3");
    Reflect::set(&a, &"scale".into(), &0.0.into()).unwrap();
    let (a, b) = (train(a, 1e9), train(config("paper-3x3"), 5_000.0));
    assert_eq!(a, native_reference("train-3x3-s0.json").trim_end());
    let parse = |t: &str| js_sys::JSON::parse(t).unwrap();
    let effect = compare_effect(parse(&a), parse(&b)).unwrap();
    let native = js_sys::JSON::parse(&native_reference("effect-3x3.json")).unwrap();
    let text = |v: &JsValue| String::from(js_sys::JSON::stringify(v).unwrap());
    assert_eq!(field(&effect, "sentence"), field(&native, "sentence"));
    assert!(field(&effect, "sentence")
        .starts_with("\"s = 0.10 vs s = 0.00, episodes 51–100: distance per step "));
    assert_eq!(text(&effect), text(&native), "every number, bit for bit");
}

#[wasm_bindgen_test]
fn compare_effect_names_the_bad_argument() {
    let good = train(config("paper-3x3"), 1e9);
    let message = |e: JsValue| prop(&e, "message").as_string().unwrap();
    let parse = |t: &str| js_sys::JSON::parse(t).unwrap();
    let e = compare_effect(JsValue::from_str("not a result"), parse(&good)).unwrap_err();
    assert!(message(e).starts_with("a: not a train result"));
    let e = compare_effect(parse(&good), parse("{\"config\": 1}")).unwrap_err();
    assert!(message(e).starts_with("b: not a train result"));
    let short = good.replacen("\"episodes\": 100", "\"episodes\": 99", 1);
    let e = compare_effect(parse(&good), parse(&short)).unwrap_err();
    assert!(message(e).starts_with("b: curves.success_rate has 100 values for config.episodes 99"));
}

#[wasm_bindgen_test]
fn the_csvs_the_page_exports_are_the_native_clis_byte_for_byte() {
    // A result trained in wasm, and the native one read back: both give the CLI's CSV.
    let native = native_reference("train-3x3.csv");
    let trained = js_sys::JSON::parse(&train(config("paper-3x3"), 1e9)).unwrap();
    assert_eq!(qsd::web::train_csv(trained.clone()).unwrap(), native);
    let read = js_sys::JSON::parse(&native_reference("train-3x3.json")).unwrap();
    assert_eq!(qsd::web::train_csv(read).unwrap(), native);
    let sweep = js_sys::JSON::parse(&native_reference("sweep-3x3.json")).unwrap();
    assert_eq!(
        qsd::web::sweep_tables_csv(sweep.clone()).unwrap(),
        native_reference("sweep-3x3-tables.csv")
    );
    // Named by what they hold; a format the result does not have is a typed `format` error.
    let result_config = prop(&trained, "config");
    assert_eq!(
        qsd::web::train_file_name(result_config.clone(), "csv").unwrap(),
        "qsd-train-3x3-qsd-s0.10-seed7.csv"
    );
    let scales = vec![0.0, 0.1, 0.2];
    assert_eq!(
        qsd::web::sweep_file_name(prop(&sweep, "config"), scales, "tables-csv").unwrap(),
        "qsd-sweep-3x3-qsd-s0.00-0.20-seed7-tables.csv"
    );
    let e = qsd::web::train_file_name(result_config, "tables-csv").unwrap_err();
    assert_eq!(prop(&e, "field").as_string().unwrap(), "format");
    let bad = js_sys::Object::new().into();
    assert!(qsd::web::train_csv(bad).is_err());
}

#[wasm_bindgen_test]
fn the_scrubbers_episode_is_the_native_run_after_that_many_episodes() {
    // Native `train --episodes 40 --save-q --run 7`: run 7's table after 40 episodes (ε does
    // not depend on how many episodes follow). The scrubber retrains run 7 of the 100-episode
    // config to episode 40 in wasm.
    let native = js_sys::JSON::parse(&native_reference("q-3x3-qsd-run7-episode40.json")).unwrap();
    let spread = learning_spread(config("paper-3x3"), 7.0, 40.0).unwrap();
    let rows = js_sys::Array::from(&prop(&native, "rows"));
    let start = rows.get(0);
    assert_eq!(prop(&start, "state").as_string().unwrap(), "0000-0000");
    assert_eq!(prop(&spread, "start").as_string().unwrap(), "0000-0000");
    let want: Vec<f32> = js_sys::Array::from(&prop(&start, "q"))
        .iter()
        .map(|v| v.as_f64().unwrap() as f32)
        .collect();
    let got: Vec<f32> = js_sys::Array::from(&prop(&spread, "row"))
        .iter()
        .map(|v| v.as_f64().unwrap() as f32)
        .collect();
    let bits = |q: &[f32]| q.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&got), bits(&want));
    assert!(got.iter().any(|&v| v != 0.0));
    assert_eq!(field(&spread, "moves"), field(&native, "moves"));
    // Every visit is a move; the levels hold all 256 states.
    let levels = js_sys::Array::from(&prop(&spread, "levels"));
    let (mut visits, mut states) = (0.0, 0.0);
    for level in levels.iter() {
        states += prop(&level, "states").as_f64().unwrap();
        for v in js_sys::Array::from(&prop(&level, "visits")).iter() {
            visits += v.as_f64().unwrap();
        }
    }
    assert_eq!(
        (states, Some(visits)),
        (256.0, prop(&spread, "moves").as_f64())
    );
    let e = learning_spread(config("paper-3x3"), 7.0, 101.0).unwrap_err();
    assert_eq!(prop(&e, "field").as_string().unwrap(), "episode");
    let e = learning_spread(config("paper-3x3"), 7.0, 2.5).unwrap_err();
    assert_eq!(prop(&e, "field").as_string().unwrap(), "episode");
}
