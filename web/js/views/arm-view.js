// A 2D kinematic UR10: a top view (base, yaw line to the tool, the table with
// its cells) and a side view (base column d1, upper arm, forearm, wrist, the
// tool pointing down to the table), from the core's inverse kinematics
// (`arm_poses`). Between two cells the arm is interpolated segment by segment
// — each link's angle in the arm's vertical plane and each point's bearing —
// so links keep their length mid-move instead of shrinking as a straight
// blend of the end points would.

import { COLORS, TEXT, ease, fitCanvas, font } from './canvas-util.js';

const CHAIN = ['base', 'shoulder', 'elbow', 'wrist', 'tool'];
const DEG = 180 / Math.PI;

/** Angle b reached from a by the short way round. */
function lerpAngle(a, b, k) {
  let d = b - a;
  while (d > Math.PI) d -= 2 * Math.PI;
  while (d < -Math.PI) d += 2 * Math.PI;
  return a + d * k;
}

/**
 * Precompute a pose's description: the side view as link angles and lengths
 * in the arm's vertical plane, and the top view as each point's bearing and
 * distance from the base.
 * @param {object} pose one entry of arm_poses
 */
function describePose(pose) {
  const pts = CHAIN.map((name) => pose.points[name]);
  // The core gives the side view in the arm's plane, (r, z); without it,
  // fall back to each point's horizontal distance from the base.
  const side = pose.side ?? pts.map(([x, y, z]) => [Math.hypot(x, y), z]);
  const segments = [];
  for (let i = 1; i < side.length; i++) {
    const dr = side[i][0] - side[i - 1][0];
    const dz = side[i][1] - side[i - 1][1];
    segments.push({ length: Math.hypot(dr, dz), angle: Math.atan2(dz, dr) });
  }
  const top = pts.map(([x, y]) => {
    const r = Math.hypot(x, y);
    return { r, theta: r > 1e-6 ? Math.atan2(y, x) : pose.base_yaw };
  });
  return { pose, side, segments, top };
}

/**
 * The arm between pose a (k = 0) and pose b (k = 1).
 * @returns {{ side: number[][], top: number[][], joints: Record<string, number> }}
 *   side: [r, z] per chain point; top: [x, y] per chain point; joints in radians
 */
export function interpolatePose(a, b, k) {
  const side = [[a.side[0][0] + (b.side[0][0] - a.side[0][0]) * k, a.side[0][1] + (b.side[0][1] - a.side[0][1]) * k]];
  for (let i = 0; i < a.segments.length; i++) {
    const length = a.segments[i].length + (b.segments[i].length - a.segments[i].length) * k;
    const angle = lerpAngle(a.segments[i].angle, b.segments[i].angle, k);
    const [r, z] = side[i];
    side.push([r + length * Math.cos(angle), z + length * Math.sin(angle)]);
  }
  const top = a.top.map((pa, i) => {
    const pb = b.top[i];
    const r = pa.r + (pb.r - pa.r) * k;
    const theta = lerpAngle(pa.theta, pb.theta, k);
    return [r * Math.cos(theta), r * Math.sin(theta)];
  });
  const joints = {};
  for (const j of ['base_yaw', 'shoulder', 'elbow', 'wrist1']) joints[j] = lerpAngle(a.pose[j], b.pose[j], k);
  return { side, top, joints };
}

export class ArmView {
  /** @param {HTMLCanvasElement} canvas */
  constructor(canvas) {
    this.canvas = canvas;
    this.poses = null;
    this.table = null;
    this.objects = new Set();
    this.frame = null;
    new ResizeObserver(() => this.draw()).observe(canvas.parentElement);
  }

  /**
   * @param {object} table table_geometry(rows, cols)
   * @param {object[]} poses arm_poses(rows, cols)
   * @param {number[]} objects
   */
  setGeometry(table, poses, objects) {
    this.table = table;
    this.poses = poses ? poses.map(describePose) : null;
    this.objects = new Set(objects);
    this.draw();
  }

  /** @param {import('./animator.js').Frame} frame */
  setFrame(frame) {
    this.frame = frame;
    this.draw();
  }

  /** The arm for the current frame (resting over the first cell when idle). */
  current() {
    const byCell = (c) => this.poses.find((p) => p.pose.cell === c);
    const f = this.frame;
    const to = f && f.to !== null && f.to !== undefined ? byCell(f.to) : null;
    const from = f && f.from !== null && f.from !== undefined ? byCell(f.from) : null;
    if (!to) return { arm: interpolatePose(this.poses[0], this.poses[0], 0), cell: null };
    return { arm: interpolatePose(from ?? to, to, from ? ease(f.t) : 1), cell: f.to };
  }

  draw() {
    const { ctx, width, height } = fitCanvas(this.canvas, 0.56);
    ctx.clearRect(0, 0, width, height);
    if (!this.poses || !this.table) {
      ctx.fillStyle = COLORS.muted;
      ctx.font = font(13);
      ctx.textAlign = 'center';
      ctx.fillText('Loading the arm geometry…', width / 2, height / 2);
      return;
    }
    const { arm, cell } = this.current();
    const half = width / 2;
    this.drawTop(ctx, { x: 0, y: 0, w: half - 6, h: height }, arm, cell);
    this.drawSide(ctx, { x: half + 6, y: 0, w: half - 6, h: height }, arm, cell);

    // Expose the drawn state for tests and curious users.
    const c = this.canvas;
    c.dataset.cell = cell === null ? '' : String(cell);
    c.dataset.baseYaw = (arm.joints.base_yaw * DEG).toFixed(1);
    c.dataset.tool = arm.top[4].map((v) => v.toFixed(3)).join(',');
    c.dataset.kind = this.frame?.kind ?? 'idle';
  }

  caption(ctx, text, x, y) {
    ctx.fillStyle = COLORS.muted;
    ctx.font = font(12, 600);
    ctx.textAlign = 'left';
    ctx.textBaseline = 'top';
    ctx.fillText(text, x, y);
  }

  drawTop(ctx, box, arm, cell) {
    const cs = this.table.cell_size;
    const xs = this.poses.map((p) => p.pose.x);
    const ys = this.poses.map((p) => p.pose.y);
    const extent = {
      xMin: -0.12,
      xMax: Math.max(...xs) + cs / 2,
      yMin: Math.min(...ys) - cs / 2,
      yMax: Math.max(...ys) + cs / 2,
    };
    const top = 24;
    const scale = Math.min((box.w - 16) / (extent.yMax - extent.yMin), (box.h - top - 8) / (extent.xMax - extent.xMin));
    // Screen-down is +x (the base at the top), screen-right is +y (see layout.js).
    const cx = box.x + box.w / 2 - ((extent.yMax + extent.yMin) / 2) * scale;
    const cy = top - extent.xMin * scale;
    const sx = (x, y) => [cx + y * scale, cy + x * scale];

    this.caption(ctx, 'Top view', box.x + 4, 4);
    const reached = this.frame ? this.frame.sequence.slice(0, this.frame.reached) : [];
    ctx.fillStyle = COLORS.table;
    const [t0x, t0y] = sx(Math.min(...xs) - cs / 2, extent.yMin);
    ctx.fillRect(t0x - 3, t0y - 3, (extent.yMax - extent.yMin) * scale + 6, (extent.xMax - Math.min(...xs) + cs / 2) * scale + 6);
    for (const { pose } of this.poses) {
      const [px, py] = sx(pose.x - cs / 2, pose.y - cs / 2);
      const size = cs * scale;
      ctx.fillStyle = this.objects.has(pose.cell) ? COLORS.object : reached.includes(pose.cell) ? COLORS.clean : COLORS.unclean;
      ctx.fillRect(px + 1.5, py + 1.5, size - 3, size - 3);
      if (pose.cell === cell) {
        ctx.strokeStyle = COLORS.path;
        ctx.lineWidth = 2.5;
        ctx.strokeRect(px + 2.5, py + 2.5, size - 5, size - 5);
      }
    }
    // Yaw line from the base to the tool.
    const [bx, by] = sx(0, 0);
    const [tx, ty] = sx(arm.top[4][0], arm.top[4][1]);
    ctx.setLineDash([4, 4]);
    ctx.strokeStyle = COLORS.muted;
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.moveTo(bx, by);
    ctx.lineTo(tx, ty);
    ctx.stroke();
    ctx.setLineDash([]);
    ctx.fillStyle = COLORS.arm;
    ctx.beginPath();
    ctx.arc(bx, by, Math.max(8, 0.09 * scale), 0, 2 * Math.PI);
    ctx.fill();
    // Links seen from above.
    this.links(ctx, arm.top.map(([x, y]) => sx(x, y)), Math.max(5, 0.05 * scale));
  }

  drawSide(ctx, box, arm, cell) {
    const cs = this.table.cell_size;
    const all = this.poses.flatMap((p) => p.side);
    // The cells' distances in the arm's plane: where the tool meets the table.
    const toolR = this.poses.map((p) => p.side[p.side.length - 1][0]);
    const rMax = Math.max(...all.map((q) => q[0]), ...toolR.map((r) => r + cs / 2)) + 0.04;
    const zMax = Math.max(...all.map((q) => q[1])) + 0.05;
    const zMin = Math.min(0, ...all.map((q) => q[1])) - 0.1; // room for the table legs
    const rMin = -0.15;
    const top = 24;
    const readout = 34; // px under the drawing for the joint angles
    const scale = Math.min((box.w - 16) / (rMax - rMin), (box.h - top - readout) / (zMax - zMin));
    const ox = box.x + (box.w - (rMax - rMin) * scale) / 2 - rMin * scale;
    const oy = top + zMax * scale;
    const sx = (r, z) => [ox + r * scale, oy - z * scale];

    // The long caption only where it fits (a phone's half-width box has room for two words).
    // The long caption only where it fits (presenter mode draws it larger).
    ctx.font = font(12, 600);
    const long = 'Side view (in the arm’s plane)';
    this.caption(ctx, ctx.measureText(long).width <= box.w - 8 ? long : 'Side view', box.x + 4, 4);
    // Table: a slab at z = 0 over the cells' span, with legs.
    const near = Math.min(...toolR) - cs / 2;
    const far = Math.max(...toolR) + cs / 2;
    const [t0x, t0y] = sx(near, 0);
    const [t1x] = sx(far, 0);
    ctx.fillStyle = COLORS.table;
    ctx.fillRect(t0x, t0y, t1x - t0x, 6);
    ctx.fillStyle = '#b8a888';
    ctx.fillRect(t0x + 4, t0y + 6, 4, 0.08 * scale);
    ctx.fillRect(t1x - 8, t0y + 6, 4, 0.08 * scale);
    if (cell !== null) {
      const r = arm.side[arm.side.length - 1][0];
      const [a] = sx(r - cs / 2, 0);
      const [b] = sx(r + cs / 2, 0);
      ctx.fillStyle = this.objects.has(cell) ? COLORS.object : COLORS.path;
      ctx.fillRect(a, t0y - 2, b - a, 3);
    }
    // Pedestal under the base column.
    const [px, py] = sx(0, arm.side[0][1]);
    ctx.fillStyle = COLORS.arm;
    ctx.fillRect(px - 14, py, 28, 6);
    this.links(ctx, arm.side.map(([r, z]) => sx(r, z)), Math.max(6, 0.06 * scale));

    // Joint angles, for students matching the picture to the numbers.
    const j = arm.joints;
    ctx.fillStyle = COLORS.muted;
    ctx.font = font(11);
    ctx.textAlign = 'center';
    ctx.textBaseline = 'bottom';
    const deg = (v) => `${(v * DEG).toFixed(0)}°`;
    const parts = [`base ${deg(j.base_yaw)}`, `shoulder ${deg(j.shoulder)}`, `elbow ${deg(j.elbow)}`, `wrist 1 ${deg(j.wrist1)}`];
    // Two angles a line where they fit the view, else one (a narrow stage, presenter type).
    const pairs = [`${parts[0]} · ${parts[1]}`, `${parts[2]} · ${parts[3]}`];
    const lines = pairs.every((t) => ctx.measureText(t).width <= box.w - 4) ? pairs : parts;
    const step = 15 * TEXT.scale;
    lines.forEach((t, i) => ctx.fillText(t, box.x + box.w / 2, box.h - 3 - step * (lines.length - 1 - i)));
  }

  /** Draw the chain: thick rounded links, joints, and the sponge at the tool. */
  links(ctx, points, thickness) {
    ctx.lineCap = 'round';
    ctx.lineJoin = 'round';
    ctx.strokeStyle = COLORS.arm;
    for (let i = 1; i < points.length; i++) {
      ctx.lineWidth = i === points.length - 1 ? thickness * 0.5 : thickness;
      ctx.beginPath();
      ctx.moveTo(...points[i - 1]);
      ctx.lineTo(...points[i]);
      ctx.stroke();
    }
    ctx.fillStyle = COLORS.joint;
    for (const [x, y] of points.slice(1, -1)) {
      ctx.beginPath();
      ctx.arc(x, y, thickness * 0.45, 0, 2 * Math.PI);
      ctx.fill();
    }
    const [tx, ty] = points[points.length - 1];
    ctx.fillStyle = COLORS.sponge;
    ctx.fillRect(tx - 6, ty - 3, 12, 5);
  }
}
