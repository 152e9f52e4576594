//! The table and the UR10 for drawing: a grid's table geometry and the arm's pose over every
//! cell centre ([`crate::task::kinematics`]).

use super::{js_error, to_js};
use crate::task::kinematics::{self, TableGeometry};
use serde::Serialize;
use wasm_bindgen::prelude::*;

#[derive(Serialize)]
struct PoseOut {
    cell: usize,
    x: f64,
    y: f64,
    base_yaw: f64,
    shoulder: f64,
    elbow: f64,
    wrist1: f64,
    points: PointsOut,
    /// The side view in the arm's plane, `(r, z)`: base, shoulder, elbow, wrist, tool.
    side: [[f64; 2]; 5],
}

#[derive(Serialize)]
struct PointsOut {
    base: [f64; 3],
    shoulder: [f64; 3],
    elbow: [f64; 3],
    wrist: [f64; 3],
    tool: [f64; 3],
}

/// `{rows, cols, cell_size, near_edge}` of the default table for a grid, metres.
#[wasm_bindgen]
pub fn table_geometry(rows: usize, cols: usize) -> Result<JsValue, JsValue> {
    let g = TableGeometry::for_grid(rows, cols);
    #[derive(Serialize)]
    struct Out {
        rows: usize,
        cols: usize,
        cell_size: f64,
        near_edge: f64,
    }
    to_js(&Out {
        rows: g.rows,
        cols: g.cols,
        cell_size: g.cell_size,
        near_edge: g.near_edge,
    })
}

/// The UR10's pose over every cell centre (tool down, elbow up), for drawing.
#[wasm_bindgen]
pub fn arm_poses(rows: usize, cols: usize) -> Result<JsValue, JsValue> {
    let geom = TableGeometry::for_grid(rows, cols);
    let poses = kinematics::table_poses(&geom).map_err(js_error)?;
    let out: Vec<PoseOut> = poses
        .iter()
        .enumerate()
        .map(|(cell, p)| {
            let c = geom.cell_centre(cell);
            let pts = kinematics::forward(p);
            PoseOut {
                cell,
                x: c.x,
                y: c.y,
                base_yaw: p.base_yaw,
                shoulder: p.shoulder,
                elbow: p.elbow,
                wrist1: p.wrist1,
                points: PointsOut {
                    base: pts.base.to_array(),
                    shoulder: pts.shoulder.to_array(),
                    elbow: pts.elbow.to_array(),
                    wrist: pts.wrist.to_array(),
                    tool: pts.tool.to_array(),
                },
                side: kinematics::side_view(p).map(|v| v.to_array()),
            }
        })
        .collect();
    to_js(&out)
}
