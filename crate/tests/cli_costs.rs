#![cfg(not(target_arch = "wasm32"))]
// The binary exists only with the `cli` feature (the default).
#![cfg(feature = "cli")]
//! The `qsd` binary on the beyond-the-paper costs: the exact optimum (Held–Karp), the greedy
//! policy's gap to it, and the UR10 distance models in train, sweep and figures.

mod common;
use common::*;

#[test]
fn optimum_reports_the_hand_checkable_shortest_tours() {
    // The paper's layouts: a ring of unit moves around the objects, first move free.
    for (grid, length, steps) in [("3x3", 7.0, 8), ("4x4", 11.0, 12)] {
        let v = json(&["optimum", "--grid", grid, "--format", "json"]);
        keys_present(
            &v,
            "optimum",
            &[
                "grid",
                "objects",
                "distance",
                "start",
                "optimal_tour_length",
                "tour",
                "optimal_steps",
            ],
        );
        assert_eq!(v["optimal_tour_length"], length, "{grid}");
        assert_eq!(v["optimal_steps"], steps, "{grid}");
        assert_eq!(v["tour"].as_array().unwrap().len(), steps, "{grid}");
    }
    // An arm that starts over the centre of an empty 3x3 pays one unit to reach the ring.
    let v = json(&[
        "optimum",
        "--grid",
        "3x3",
        "--objects",
        "none",
        "--start",
        "4",
        "--format",
        "json",
    ]);
    assert_eq!(v["optimal_tour_length"], 8.0);
}

#[test]
fn greedy_reports_its_gap_to_the_shortest_tour() {
    let v = json(&["train", "--runs", "5", "--format", "json"]);
    let g = &v["greedy"];
    assert_eq!(g["optimal_tour_length"], 7.0);
    let distance = g["sequence_distance"].as_f64().unwrap();
    match g["gap"].as_f64() {
        Some(gap) => assert!((gap - (distance / 7.0 - 1.0)).abs() < 1e-12 && gap >= 0.0),
        None => assert_eq!(g["terminated"], false),
    }
}

#[test]
fn optimum_in_metres_is_the_ring_times_the_cell_size() {
    let v = json(&[
        "optimum",
        "--grid",
        "3x3",
        "--distance",
        "metres",
        "--format",
        "json",
    ]);
    assert_eq!(v["distance"], "metres");
    assert_eq!(v["optimal_tour_length"], 1.75, "7 unit moves of 0.25 m");
    for distance in ["joint", "time"] {
        let v = json(&[
            "optimum",
            "--grid",
            "4x4",
            "--distance",
            distance,
            "--format",
            "json",
        ]);
        assert_eq!(v["distance"], distance);
        assert!(v["optimal_tour_length"].as_f64().is_some_and(|l| l > 0.0));
        assert_eq!(v["tour"].as_array().unwrap().len(), 12);
    }
}

#[test]
fn train_with_joint_costs_reports_joint_in_its_config() {
    let v = json(&[
        "train",
        "--distance",
        "joint",
        "--runs",
        "5",
        "--format",
        "json",
    ]);
    assert_eq!(v["config"]["distance"], "joint");
    check_result(&v, 100, "joint");
    // The reference line is in the same units: the joint-space shortest tour, not 7 cells.
    let optimum = json(&["optimum", "--distance", "joint", "--format", "json"]);
    assert_eq!(
        v["greedy"]["optimal_tour_length"],
        optimum["optimal_tour_length"]
    );
}

#[test]
fn every_distance_model_works_in_sweep_and_figures() {
    for distance in ["metres", "time"] {
        let v = json(&[
            "sweep",
            "--distance",
            distance,
            "--runs",
            "3",
            "--episodes",
            "10",
            "--scales",
            "0,0.1",
            "--format",
            "json",
        ]);
        assert_eq!(v["config"]["distance"], distance);
        assert_eq!(v["results"].as_array().unwrap().len(), 2);
    }
    let scratch = Scratch::new("figures-joint");
    let out = scratch.path().to_str().expect("UTF-8 temp path");
    let printed = ok(&[
        "figures",
        "--distance",
        "joint",
        "--runs",
        "3",
        "--episodes",
        "10",
        "--scales",
        "0,0.1",
        "--threads",
        "2",
        "--out",
        out,
    ]);
    // Four SVGs and the set's manifest, figures.json.
    assert_eq!(printed.lines().count(), 5, "{printed}");
}
