// Where each cell of the table goes on screen, shared by the table view and
// the arm's top view so the two pictures always agree. Both look down on the
// table with the robot's base at the top: screen-down is the base frame's +x
// (away from the robot) and screen-right is +y. That is a true (unmirrored)
// view from above, and it puts the paper's G1 G2 G3 in the top row.

/**
 * @typedef {object} CellPlace
 * @property {number} cell  cell index (row-major, 0-based; the paper's G = cell + 1)
 * @property {number} row   screen row, 0 = nearest the base
 * @property {number} col   screen column, 0 = leftmost
 */

/**
 * Screen row/column of every cell.
 * @param {number} rows
 * @param {number} cols
 * @param {Array<{cell: number, x: number, y: number}>|null} poses from the core's arm_poses;
 *   without them cells are placed row-major (row 0 at the top)
 * @returns {CellPlace[]}
 */
export function cellPlaces(rows, cols, poses) {
  const n = rows * cols;
  if (!poses || poses.length !== n) {
    return Array.from({ length: n }, (_, cell) => ({ cell, row: Math.floor(cell / cols), col: cell % cols }));
  }
  // Rank the distinct x and y values instead of dividing by the cell size, so
  // rounding in the kinematics can never put two cells on one square.
  const rank = (values, descending) => {
    const sorted = [...new Set(values.map((v) => v.toFixed(6)))].map(Number).sort((a, b) => (descending ? b - a : a - b));
    return (v) => sorted.indexOf(Number(v.toFixed(6)));
  };
  const rowOf = rank(poses.map((p) => p.x), false);
  const colOf = rank(poses.map((p) => p.y), false);
  return poses
    .map((p) => ({ cell: p.cell, row: rowOf(p.x), col: colOf(p.y) }))
    .sort((a, b) => a.cell - b.cell);
}

/** Parse "3x3" into { rows, cols }. */
export function gridSize(grid) {
  const [rows, cols] = String(grid).split('x').map(Number);
  return { rows, cols };
}

/** The start state's text of `config`: every free cell `0`, every object cell `-`, G1 first. */
export function startState(config) {
  const [rows, cols] = String(config.grid).split('x').map(Number);
  const objects = new Set(config.objects ?? []);
  return Array.from({ length: rows * cols }, (_, g) => (objects.has(g) ? '-' : '0')).join('');
}
