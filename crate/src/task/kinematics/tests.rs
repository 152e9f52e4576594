//! Unit tests of [`crate::task::kinematics`], kept apart so the module itself reads at once.

use super::*;

fn grids() -> [TableGeometry; 3] {
    [(3, 3), (4, 4), (6, 6)].map(|(r, c)| TableGeometry::for_grid(r, c))
}

#[test]
fn forward_of_solve_lands_on_every_cell_centre() {
    for geom in grids() {
        for c in geom.cell_centres() {
            let target = c.extend(0.0);
            let tool = forward(&solve(target).unwrap()).tool;
            assert!(tool.distance(target) < 1e-9, "{target} -> {tool}");
        }
    }
}

#[test]
fn tool_points_straight_down() {
    for pose in grids().iter().flat_map(|g| table_poses(g).unwrap()) {
        let p = forward(&pose);
        assert!(p.wrist.truncate().distance(p.tool.truncate()) < 1e-9);
        assert!((p.wrist.z - p.tool.z - (UR10.d5 + UR10.d6)).abs() < 1e-9);
    }
}

#[test]
fn elbow_is_above_the_shoulder_wrist_line() {
    for pose in grids().iter().flat_map(|g| table_poses(g).unwrap()) {
        let [_, shoulder, elbow, wrist, _] = side_view(&pose);
        // Left of the shoulder→wrist direction, which points outwards, is up.
        assert!(
            (wrist - shoulder).perp_dot(elbow - shoulder) > 0.0,
            "{pose:?}"
        );
    }
}

#[test]
fn bad_targets_give_errors_not_panics() {
    let far = solve(DVec3::new(2.0, 0.0, 0.0));
    assert!(
        matches!(far, Err(KinematicsError::Unreachable { distance, reach })
        if distance > reach && reach == UR10.reach())
    );
    assert_eq!(
        solve(DVec3::new(f64::NAN, 0.0, 0.0)),
        Err(KinematicsError::NonFinite)
    );
    assert_eq!(
        solve(DVec3::new(0.5, f64::INFINITY, 0.0)),
        Err(KinematicsError::NonFinite)
    );
    assert!(matches!(
        solve(DVec3::ZERO),
        Err(KinematicsError::TooClose { .. })
    ));
    assert!(far.unwrap_err().to_string().contains("out of reach"));
}

#[test]
fn default_3x3_and_4x4_tables_are_fully_reachable() {
    for (r, c) in [(3, 3), (4, 4)] {
        let poses = table_poses(&TableGeometry::for_grid(r, c)).unwrap();
        assert_eq!(poses.len(), r * c);
        assert!(poses.iter().flat_map(ArmPose::to_array).all(f64::is_finite));
    }
}

#[test]
fn large_grid_far_corner_stays_within_90_percent_of_reach() {
    let geom = TableGeometry::for_grid(6, 6);
    let corner = geom.cell_centre(35).length();
    assert!(geom.cell_size < 0.20 && (corner - 0.9 * UR10.reach()).abs() < 1e-9);
}

#[test]
fn joint_distance_is_a_metric_on_sample_poses() {
    let poses = table_poses(&TableGeometry::for_grid(3, 3)).unwrap();
    let (a, b, c) = (&poses[0], &poses[4], &poses[8]);
    assert_eq!(joint_distance(a, a), 0.0);
    assert!(joint_distance(a, c) > 0.0);
    assert!((joint_distance(a, b) - joint_distance(b, a)).abs() < 1e-12);
    assert!(joint_distance(a, c) <= joint_distance(a, b) + joint_distance(b, c) + 1e-12);
    let near_pi = ArmPose {
        base_yaw: 3.0,
        ..*a
    };
    let near_minus_pi = ArmPose {
        base_yaw: -3.0,
        ..*a
    };
    assert!((joint_distance(&near_pi, &near_minus_pi) - (TAU - 6.0)).abs() < 1e-12);
}

#[test]
fn sixty_degree_base_rotation_takes_half_a_second() {
    let a = solve(DVec3::new(0.6, 0.0, 0.0)).unwrap();
    let b = ArmPose {
        base_yaw: a.base_yaw + PI / 3.0,
        ..a
    };
    assert!((move_time(&a, &b) - 0.5).abs() < 1e-12);
    assert!((joint_distance(&a, &b) - PI / 3.0).abs() < 1e-12);
}
