//! Planar kinematics of a UR10 over the cleaning table: where the cells are,
//! which joint angles reach them, and what a move between them costs.
//!
//! Conventions (shared with the wasm bindings and the page):
//! * Base frame: metres, z up, z = 0 is the base's mounting plane (= table top),
//!   the table lies in front of the base along +x.
//! * `base_yaw` is the heading of the arm plane, counterclockwise from +x seen from
//!   above. The arm plane is offset by `d4` to the arm's left (towards
//!   `(-sin yaw, cos yaw)`), as on the real UR10, so `yaw = atan2(y, x) - asin(d4 / rho)`.
//! * Side view: coordinates `(r, z)` in the arm plane, `r` along the heading.
//!   `shoulder` is the absolute angle of the upper arm from +r towards +z; `elbow`
//!   and `wrist1` are relative to the previous link. These are not the UR controller's
//!   zeros or signs, but `|Δq|` (all the costs use) is the same under either.
//! * Tool down: the last link (wrist-1 centre to tool centre point, `d5 + d6`) is
//!   vertical. On the real robot `d5` runs radially when the tool points down; folding
//!   it into the vertical link keeps the side view a clean three-link chain.

use crate::math;
use glam::{DVec2, DVec3};
use std::f64::consts::{FRAC_PI_2, PI, TAU};
use std::fmt;

/// UR10 Denavit–Hartenberg lengths, metres.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ur10Dims {
    /// Shoulder height above the mounting plane.
    pub d1: f64,
    /// Upper arm (shoulder to elbow).
    pub a2: f64,
    /// Forearm (elbow to wrist 1).
    pub a3: f64,
    /// Lateral offset of the arm plane from the base axis.
    pub d4: f64,
    /// Wrist 1 to wrist 2.
    pub d5: f64,
    /// Wrist 2 to tool flange.
    pub d6: f64,
}

/// The real UR10 (nominal reach ~1.3 m).
pub const UR10: Ur10Dims = Ur10Dims {
    d1: 0.1273,
    a2: 0.612,
    a3: 0.5723,
    d4: 0.163941,
    d5: 0.1157,
    d6: 0.0922,
};

impl Ur10Dims {
    /// Farthest the wrist-1 centre can be from the shoulder (arm straight).
    pub const fn reach(&self) -> f64 {
        self.a2 + self.a3
    }
}

/// The table: a `rows x cols` grid of square cells on z = 0 in front of the base.
///
/// Rows run away from the base along +x (row 0 is nearest); columns run along +y,
/// centred on y = 0, col 0 at the most negative y. Cell `g` is row `g / cols`,
/// col `g % cols`, and its centre is
/// `(near_edge + (row + 0.5) * cell_size, (col + 0.5 - cols / 2) * cell_size)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TableGeometry {
    /// Number of rows (along +x).
    pub rows: usize,
    /// Number of columns (along y).
    pub cols: usize,
    /// Side of one square cell, metres.
    pub cell_size: f64,
    /// Distance from the base axis to the table's near edge, metres.
    pub near_edge: f64,
}

impl TableGeometry {
    /// Default layout: 0.25 m cells, near edge 0.35 m, up to 3x3; 0.20 m and 0.31 m
    /// up to 4 per side. Larger grids keep the 0.31 m near edge and shrink the cell so
    /// the far-corner cell centre is at most 90% of `UR10.reach()` from the base axis.
    pub fn for_grid(rows: usize, cols: usize) -> Self {
        let (cell_size, near_edge) = match rows.max(cols) {
            0..=3 => (0.25, 0.35),
            4 => (0.20, 0.31),
            _ => {
                // Solve (ne + (R - ½)c)² + ((C - 1)c / 2)² = ρ² for the cell size c.
                let (ne, rho) = (0.31, 0.9 * UR10.reach());
                let (p, q) = (rows as f64 - 0.5, (cols as f64 - 1.0) / 2.0);
                let (a, b) = (p * p + q * q, ne * p);
                let c = (-b + math::sqrt(b * b - a * (ne * ne - rho * rho))) / a;
                (c.min(0.20), ne)
            }
        };
        Self {
            rows,
            cols,
            cell_size,
            near_edge,
        }
    }

    /// Centre of cell `g` (x, y) in the base frame; `g` should be `< rows * cols`.
    pub fn cell_centre(&self, g: usize) -> DVec2 {
        let cols = self.cols.max(1); // never divide by zero on a degenerate grid
        let (row, col) = ((g / cols) as f64, (g % cols) as f64);
        DVec2::new(
            self.near_edge + (row + 0.5) * self.cell_size,
            (col + 0.5 - cols as f64 / 2.0) * self.cell_size,
        )
    }

    /// All cell centres, row-major.
    pub fn cell_centres(&self) -> Vec<DVec2> {
        (0..self.rows * self.cols)
            .map(|g| self.cell_centre(g))
            .collect()
    }
}

/// Joint angles, radians, in the planar convention of the module docs.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ArmPose {
    /// Heading of the arm plane, counterclockwise from +x, in (−π, π].
    pub base_yaw: f64,
    /// Upper arm angle above the horizontal.
    pub shoulder: f64,
    /// Forearm relative to the upper arm (negative = elbow up).
    pub elbow: f64,
    /// Last link relative to the forearm.
    pub wrist1: f64,
    /// Fixed at −π/2 (UR tool-down); it does not move the tool point in this model.
    pub wrist2: f64,
    /// Fixed at 0; it only spins the tool about its own axis.
    pub wrist3: f64,
}

impl ArmPose {
    /// Joints in the UR order: base, shoulder, elbow, wrist 1, wrist 2, wrist 3.
    pub fn to_array(&self) -> [f64; 6] {
        [
            self.base_yaw,
            self.shoulder,
            self.elbow,
            self.wrist1,
            self.wrist2,
            self.wrist3,
        ]
    }
}

/// The chain for drawing, 3D base-frame metres. Top view: x/y of each point.
/// Side view: use [`side_view`], since the arm plane is offset by `d4`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArmPoints {
    /// Base axis on the mounting plane (the origin).
    pub base: DVec3,
    /// Shoulder joint, `d1` up and `d4` to the arm's left.
    pub shoulder: DVec3,
    /// Elbow joint.
    pub elbow: DVec3,
    /// Wrist-1 centre.
    pub wrist: DVec3,
    /// Tool centre point.
    pub tool: DVec3,
}

/// Why a target has no pose.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum KinematicsError {
    /// A coordinate was NaN or infinite.
    NonFinite,
    /// The wrist-1 centre would be `distance` from the shoulder, beyond `reach`.
    Unreachable { distance: f64, reach: f64 },
    /// The target is too close: inside the `d4` cylinder around the base axis, or
    /// the wrist-1 centre nearer the shoulder than the arm can fold (`|a2 − a3|`).
    TooClose { distance: f64, min: f64 },
}

impl fmt::Display for KinematicsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NonFinite => write!(f, "target has a NaN or infinite coordinate"),
            Self::Unreachable { distance, reach } => write!(
                f,
                "target out of reach: wrist {distance:.3} m from the shoulder, arm reaches {reach:.3} m"
            ),
            Self::TooClose { distance, min } => {
                write!(f, "target too close to the arm: {distance:.3} m, needs at least {min:.3} m")
            }
        }
    }
}

impl std::error::Error for KinematicsError {}

/// Inverse kinematics for the tool centre point at `target`, tool straight down,
/// elbow up. Never panics; every error is a [`KinematicsError`].
pub fn solve(target: DVec3) -> Result<ArmPose, KinematicsError> {
    let d = UR10;
    if !target.is_finite() {
        return Err(KinematicsError::NonFinite);
    }
    // Top view: the offset arm plane must pass through the target.
    let rho = math::hypot(target.x, target.y);
    if rho < d.d4 {
        return Err(KinematicsError::TooClose {
            distance: rho,
            min: d.d4,
        });
    }
    let r = math::sqrt(rho * rho - d.d4 * d.d4);
    let base_yaw = wrap(math::atan2(target.y, target.x) - math::asin(d.d4 / rho));
    // Side view: two-link IK from the shoulder (0, d1) to the wrist directly above.
    let (dr, dz) = (r, target.z + d.d5 + d.d6 - d.d1);
    let dist = math::hypot(dr, dz);
    if dist > d.reach() {
        return Err(KinematicsError::Unreachable {
            distance: dist,
            reach: d.reach(),
        });
    }
    let min = (d.a2 - d.a3).abs();
    if dist < min {
        return Err(KinematicsError::TooClose {
            distance: dist,
            min,
        });
    }
    let cos_elbow = (dist * dist - d.a2 * d.a2 - d.a3 * d.a3) / (2.0 * d.a2 * d.a3);
    let elbow = -math::acos(cos_elbow.clamp(-1.0, 1.0)); // negative bends the elbow up
    let (sin_e, cos_e) = math::sin_cos(elbow);
    let shoulder = math::atan2(dz, dr) - math::atan2(d.a3 * sin_e, d.a2 + d.a3 * cos_e);
    Ok(ArmPose {
        base_yaw,
        shoulder,
        elbow,
        wrist1: -FRAC_PI_2 - shoulder - elbow, // last link absolute angle −π/2: down
        wrist2: -FRAC_PI_2,
        wrist3: 0.0,
    })
}

/// Side view `(r, z)` of base, shoulder, elbow, wrist-1 centre and tool point.
pub fn side_view(pose: &ArmPose) -> [DVec2; 5] {
    let d = UR10;
    let dir = |angle: f64| DVec2::new(math::cos(angle), math::sin(angle));
    let shoulder = DVec2::new(0.0, d.d1);
    let elbow = shoulder + d.a2 * dir(pose.shoulder);
    let wrist = elbow + d.a3 * dir(pose.shoulder + pose.elbow);
    let tool = wrist + (d.d5 + d.d6) * dir(pose.shoulder + pose.elbow + pose.wrist1);
    [DVec2::ZERO, shoulder, elbow, wrist, tool]
}

/// Forward kinematics: the chain of `pose` in base-frame metres.
pub fn forward(pose: &ArmPose) -> ArmPoints {
    let (s, c) = math::sin_cos(pose.base_yaw);
    let (heading, left) = (DVec3::new(c, s, 0.0), DVec3::new(-s, c, 0.0));
    let lift = |p: DVec2| p.x * heading + UR10.d4 * left + p.y * DVec3::Z;
    let [_, shoulder, elbow, wrist, tool] = side_view(pose);
    ArmPoints {
        base: DVec3::ZERO,
        shoulder: lift(shoulder),
        elbow: lift(elbow),
        wrist: lift(wrist),
        tool: lift(tool),
    }
}

/// Wraps an angle into (−π, π].
fn wrap(angle: f64) -> f64 {
    let a = angle.rem_euclid(TAU);
    if a > PI {
        a - TAU
    } else {
        a
    }
}

/// Per-joint `|Δq|`, wrapped so a move never goes the long way round.
fn deltas(a: &ArmPose, b: &ArmPose) -> [f64; 6] {
    let (a, b) = (a.to_array(), b.to_array());
    std::array::from_fn(|i| wrap(b[i] - a[i]).abs())
}

/// UR10 joint speed limits, rad/s: 120°/s base and shoulder, 180°/s elbow and wrists.
pub const MAX_JOINT_SPEED: [f64; 6] = [2.0 * PI / 3.0, 2.0 * PI / 3.0, PI, PI, PI, PI];

/// UR10 motion cost (later distance models): sum of `|Δq|` over the six joints,
/// radians, each difference wrapped into (−π, π].
pub fn joint_distance(a: &ArmPose, b: &ArmPose) -> f64 {
    deltas(a, b).iter().sum()
}

/// UR10 motion cost (later distance models): seconds for a synchronised joint move
/// at the speed limits, i.e. the slowest joint's `|Δq| / q̇max`.
pub fn move_time(a: &ArmPose, b: &ArmPose) -> f64 {
    let times = deltas(a, b)
        .into_iter()
        .zip(MAX_JOINT_SPEED)
        .map(|(dq, v)| dq / v);
    times.fold(0.0, f64::max)
}

/// One pose per cell centre (z = 0), row-major; the first unreachable cell fails.
pub fn table_poses(geom: &TableGeometry) -> Result<Vec<ArmPose>, KinematicsError> {
    geom.cell_centres()
        .into_iter()
        .map(|c| solve(c.extend(0.0)))
        .collect()
}

#[cfg(test)]
mod tests;
