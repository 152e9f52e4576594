//! Unit tests of [`crate::task::distance`], kept apart so the module itself reads at once.

use super::*;

fn l3() -> Layout {
    Layout::new(3, 3, &[4]).unwrap()
}

#[test]
fn euclidean_uses_row_major_centres() {
    let l = l3();
    let m = DistanceModel::Euclidean;
    assert_eq!(m.between(&l, 0, 1), 1.0);
    assert_eq!(m.between(&l, 0, 3), 1.0);
    assert!((m.between(&l, 0, 8) - 8f64.sqrt()).abs() < 1e-12);
    assert_eq!(m.between(&l, 2, 3), 5f64.sqrt());
}

#[test]
fn paper_literal_follows_algorithm_2() {
    // G3 -> G4 (0-based 2 -> 3): x 1 -> 4/3, y 0 -> 1.
    let d = DistanceModel::PaperLiteral.between(&l3(), 2, 3);
    assert!((d - (1.0f64 / 9.0 + 1.0).sqrt()).abs() < 1e-12);
}

/// Every layout shape the CLI accepts (rows and columns 1 to 8), objects aside.
fn all_geometries() -> impl Iterator<Item = TableGeometry> {
    (1..=8).flat_map(|r| (1..=8).map(move |c| TableGeometry::for_grid(r, c)))
}

#[test]
fn names_parse_and_serialise_alike() {
    for m in DistanceModel::ALL {
        assert_eq!(DistanceModel::parse(m.name()), Some(m));
        assert!(DistanceModel::NAMES.contains(m.name()));
        assert_eq!(
            serde_json::to_string(&m).unwrap(),
            format!("\"{}\"", m.name())
        );
    }
    assert_eq!(DistanceModel::parse("meters"), None);
}

#[test]
fn metres_are_cell_units_times_the_cell_size() {
    let l = l3(); // 3x3: 0.25 m cells
    let m = DistanceModel::Metres;
    for (a, b) in [(0, 1), (0, 3), (0, 8), (2, 3), (6, 2)] {
        let cells = DistanceModel::Euclidean.between(&l, a, b);
        assert!(
            (m.between(&l, a, b) - 0.25 * cells).abs() < 1e-12,
            "{a}->{b}"
        );
    }
    assert_eq!(m.between(&l, 0, 1), 0.25);
    let l4 = Layout::new(4, 4, &[5, 6, 9, 10]).unwrap(); // 0.20 m cells
    assert!((m.between(&l4, 0, 15) - 0.2 * 18f64.sqrt()).abs() < 1e-12);
    // …and they agree with the real cell centres' positions.
    let geom = TableGeometry::for_grid(3, 3);
    let real = geom.cell_centre(0).distance(geom.cell_centre(8));
    assert!((m.between(&l, 0, 8) - real).abs() < 1e-12);
}

#[test]
fn joint_distance_is_symmetric_zero_on_the_diagonal_positive_elsewhere() {
    for layout in [l3(), Layout::new(4, 4, &[5, 6, 9, 10]).unwrap()] {
        let n = layout.cells();
        for model in [DistanceModel::Joint, DistanceModel::Time] {
            let m = model.matrix(&layout);
            for a in 0..n {
                assert_eq!(m[a * n + a], 0.0, "{model:?} {a}");
                for b in (0..n).filter(|&b| b != a) {
                    assert!(m[a * n + b] > 0.0, "{model:?} {a}->{b}");
                    assert!((m[a * n + b] - m[b * n + a]).abs() < 1e-12);
                }
            }
        }
    }
}

#[test]
fn move_time_is_bounded_by_joint_distance_over_the_speed_limits() {
    // The slowest joint limit is 2π/3 rad/s, the fastest π: one joint's share of the sum is
    // at least a sixth, so joint / (6π) <= time <= joint / (2π/3).
    let l = Layout::new(4, 4, &[]).unwrap();
    let (joint, time) = (
        DistanceModel::Joint.matrix(&l),
        DistanceModel::Time.matrix(&l),
    );
    let pi = std::f64::consts::PI;
    for (j, t) in joint.iter().zip(&time) {
        assert!(*t <= j / (2.0 * pi / 3.0) + 1e-12, "{t} > {j} / (2π/3)");
        assert!(*t >= j / (6.0 * pi) - 1e-12, "{t} < {j} / 6π");
    }
}

#[test]
fn the_matrix_equals_between_for_every_model() {
    let l = Layout::new(2, 3, &[1]).unwrap();
    for model in DistanceModel::ALL {
        let m = model.matrix(&l);
        for a in 0..6 {
            for b in 0..6 {
                assert_eq!(m[a * 6 + b], model.between(&l, a, b), "{model:?}");
            }
        }
    }
}

#[test]
fn every_allowed_grid_is_reachable_so_check_passes() {
    for geom in all_geometries() {
        assert!(
            kinematics::table_poses(&geom).is_ok(),
            "{}x{}",
            geom.rows,
            geom.cols
        );
    }
    for model in DistanceModel::ALL {
        assert_eq!(
            model.check(&Layout::new(8, 8, &(0..50).collect::<Vec<_>>()).unwrap()),
            Ok(())
        );
    }
}

#[test]
fn an_unreachable_cell_falls_back_to_a_finite_pose() {
    // 1 m cells: the far row is out of reach, the fallback stops at the edge of the reach.
    let geom = TableGeometry {
        rows: 3,
        cols: 3,
        cell_size: 1.0,
        near_edge: 0.35,
    };
    assert!(kinematics::solve(geom.cell_centre(8).extend(0.0)).is_err());
    for g in 0..9 {
        let pose = reach_pose(&geom, g);
        assert!(pose.to_array().iter().all(|q| q.is_finite()), "{g}");
    }
}

#[test]
fn the_learner_table_holds_the_kinematic_costs() {
    let l = l3();
    let t = DistanceTable::new(&l, DistanceModel::Joint, Some(0));
    let m = DistanceModel::Joint.matrix(&l);
    assert_eq!(t.row(4)[8], m[4 * 9 + 8] as f32);
    assert_eq!(t.row(t.start_index()), t.row(0));
}

#[test]
fn first_move_is_free_unless_a_start_is_given() {
    let l = l3();
    let free = DistanceTable::new(&l, DistanceModel::Euclidean, None);
    assert!(free.row(free.start_index()).iter().all(|&d| d == 0.0));
    let from0 = DistanceTable::new(&l, DistanceModel::Euclidean, Some(0));
    assert_eq!(from0.row(from0.start_index())[2], 2.0);
}
