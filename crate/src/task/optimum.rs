//! The exact optimum the agent is measured against: the shortest cleaning tour.
//!
//! Every free cell must be cleaned once, so an optimal episode takes exactly `free` steps and its
//! distance is the shortest Hamiltonian path over the free cells (Held–Karp dynamic programming
//! over subsets), under the same distance model and start rule as training: with no start cell
//! the first move is free, so the path may begin anywhere.

use crate::task::distance::DistanceModel;
use crate::task::layout::Layout;
use serde::{Deserialize, Serialize};

/// The shortest way to clean a layout.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Optimum {
    /// Length of the shortest tour over every free cell, in the distance model's units.
    pub optimal_tour_length: f64,
    /// One shortest tour: the cells in cleaning order (0-based).
    pub tour: Vec<usize>,
    /// Steps of an optimal episode: one per free cell.
    pub optimal_steps: usize,
}

/// Solves the shortest cleaning tour exactly. [`Layout`]'s memory limit keeps a layout at 18
/// free cells or fewer, so the `2^free × free` table stays under ~40 MB and a fraction of a second.
pub fn shortest_tour(layout: &Layout, model: DistanceModel, start: Option<usize>) -> Optimum {
    let cells = layout.free();
    let n = cells.len();
    // Every cost precomputed once (a kinematic model solves inverse kinematics per cell, not
    // per pair, let alone per inner iteration): `free × free` among the free cells, and the
    // first move's cost into each of them.
    let all = model.matrix(layout);
    let total = layout.cells();
    let dist: Vec<f64> = cells
        .iter()
        .flat_map(|&a| cells.iter().map(move |&b| a * total + b))
        .map(|i| all[i])
        .collect();
    let d = |a: usize, b: usize| dist[a * n + b];
    // A start outside the layout (checked configurations never have one) is costed directly.
    let first = |j: usize| {
        start.map_or(0.0, |s| match all.get(s * total + cells[j]) {
            Some(&d) if s < total => d,
            _ => model.between(layout, s, cells[j]),
        })
    };
    let full = (1usize << n) - 1;
    // best[mask * n + j]: shortest path visiting exactly `mask`, ending at free cell j.
    let mut best = vec![f64::INFINITY; (full + 1) * n];
    let mut from = vec![usize::MAX; (full + 1) * n];
    for j in 0..n {
        best[(1 << j) * n + j] = first(j);
    }
    for mask in 1..=full {
        for j in (0..n).filter(|&j| mask & (1 << j) != 0) {
            let here = best[mask * n + j];
            if !here.is_finite() {
                continue;
            }
            for k in (0..n).filter(|&k| mask & (1 << k) == 0) {
                let next = (mask | (1 << k)) * n + k;
                let cost = here + d(j, k);
                if cost < best[next] {
                    best[next] = cost;
                    from[next] = j;
                }
            }
        }
    }
    let end = (0..n)
        .min_by(|&a, &b| best[full * n + a].total_cmp(&best[full * n + b]))
        .expect("a layout has at least one free cell");
    let mut tour = Vec::with_capacity(n);
    let (mut mask, mut j) = (full, end);
    loop {
        tour.push(cells[j]);
        let prev = from[mask * n + j];
        if prev == usize::MAX {
            break;
        }
        mask &= !(1 << j);
        j = prev;
    }
    tour.reverse();
    Optimum {
        optimal_tour_length: best[full * n + end],
        tour,
        optimal_steps: n,
    }
}

/// The length of `sequence` under `model`, the first move free unless `start` is given.
/// A cell outside `layout` does not panic: it is costed by [`DistanceModel::between`].
pub fn path_length(
    layout: &Layout,
    model: DistanceModel,
    start: Option<usize>,
    sequence: &[usize],
) -> f64 {
    let all = model.matrix(layout); // once, not per move
    let cells = layout.cells();
    let mut prev = start;
    let mut total = 0.0;
    for &g in sequence {
        total += prev.map_or(0.0, |p| match all.get(p * cells + g) {
            Some(&d) if p < cells && g < cells => d,
            _ => model.between(layout, p, g),
        });
        prev = Some(g);
    }
    total
}

#[cfg(test)]
mod tests {
    use super::*;

    fn solve(rows: usize, cols: usize, objects: &[usize], start: Option<usize>) -> Optimum {
        let layout = Layout::new(rows, cols, objects).unwrap();
        shortest_tour(&layout, DistanceModel::Euclidean, start)
    }

    #[test]
    fn paper_3x3_ring_is_7_cells_long() {
        let o = solve(3, 3, &[4], None);
        assert_eq!(o.optimal_tour_length, 7.0);
        assert_eq!(o.optimal_steps, 8);
        let mut sorted = o.tour.clone();
        sorted.sort_unstable();
        assert_eq!(sorted, vec![0, 1, 2, 3, 5, 6, 7, 8]);
    }

    #[test]
    fn paper_4x4_ring_is_11_cells_long() {
        assert_eq!(solve(4, 4, &[5, 6, 9, 10], None).optimal_tour_length, 11.0);
    }

    #[test]
    fn a_start_cell_pays_the_first_move() {
        // From the centre of an empty 3x3, the nearest cell is 1 away, then a snake of 7 more.
        let o = solve(3, 3, &[], Some(4));
        assert_eq!(o.optimal_tour_length, 8.0);
        assert_eq!(o.tour.len(), 9);
    }

    #[test]
    fn the_tour_has_the_reported_length() {
        let layout = Layout::new(3, 4, &[5]).unwrap();
        let o = shortest_tour(&layout, DistanceModel::Euclidean, Some(0));
        let len = path_length(&layout, DistanceModel::Euclidean, Some(0), &o.tour);
        assert!((len - o.optimal_tour_length).abs() < 1e-12);
    }

    /// Every permutation of the free cells, for the brute-force check.
    fn permutations(items: &[usize]) -> Vec<Vec<usize>> {
        if items.len() <= 1 {
            return vec![items.to_vec()];
        }
        let mut out = Vec::new();
        for i in 0..items.len() {
            let mut rest = items.to_vec();
            let head = rest.remove(i);
            for mut p in permutations(&rest) {
                p.insert(0, head);
                out.push(p);
            }
        }
        out
    }

    #[test]
    fn held_karp_equals_brute_force_on_small_layouts() {
        for (rows, cols, objects, start) in [
            (2, 2, vec![], None),
            (2, 3, vec![], None),
            (2, 3, vec![1], Some(4)),
            (3, 3, vec![2, 4], None),
        ] {
            let layout = Layout::new(rows, cols, &objects).unwrap();
            for model in DistanceModel::ALL {
                let exact = shortest_tour(&layout, model, start);
                let brute = permutations(layout.free())
                    .iter()
                    .map(|p| path_length(&layout, model, start, p))
                    .fold(f64::INFINITY, f64::min);
                assert!(
                    (exact.optimal_tour_length - brute).abs() < 1e-9,
                    "{rows}x{cols} {model:?}"
                );
            }
        }
    }

    #[test]
    fn metres_scale_the_ring_by_the_cell_size() {
        let layout = Layout::new(3, 3, &[4]).unwrap();
        let o = shortest_tour(&layout, DistanceModel::Metres, None);
        assert_eq!(o.optimal_tour_length, 1.75); // 7 unit moves of 0.25 m
    }

    #[test]
    fn kinematic_tours_have_their_reported_length() {
        let layout = Layout::new(4, 4, &[5, 6, 9, 10]).unwrap();
        for model in [DistanceModel::Joint, DistanceModel::Time] {
            let o = shortest_tour(&layout, model, Some(0));
            let len = path_length(&layout, model, Some(0), &o.tour);
            assert!((len - o.optimal_tour_length).abs() < 1e-12, "{model:?}");
            assert!(o.optimal_tour_length > 0.0 && o.tour.len() == 12);
        }
    }

    #[test]
    fn the_largest_allowed_layout_solves() {
        // 18 free cells: the most the layout limit allows.
        let layout = Layout::new(4, 5, &[0, 19]).unwrap();
        let o = shortest_tour(&layout, DistanceModel::Euclidean, None);
        assert_eq!(o.optimal_steps, 18);
        assert_eq!(o.optimal_tour_length, 17.0);
    }
}
