// The two painters the charts draw through: one on a 2D canvas (the page, PNG export) and one
// that writes SVG (a vector figure). The same small interface: line, polyline, band, rect,
// circle, text.

import { COLORS } from './canvas-util.js';

/** Painter on a 2D canvas context. */
export class CanvasPainter {
  constructor(ctx) {
    this.ctx = ctx;
  }
  line(points, { color, width = 1, dash = [] }) {
    const { ctx } = this;
    ctx.save();
    ctx.strokeStyle = color;
    ctx.lineWidth = width;
    ctx.setLineDash(dash);
    ctx.lineJoin = 'round';
    ctx.beginPath();
    points.forEach(([x, y], i) => (i === 0 ? ctx.moveTo(x, y) : ctx.lineTo(x, y)));
    ctx.stroke();
    ctx.restore();
  }
  /** A line through points `from` to `to` (exclusive) of a flat [x0, y0, x1, y1, …] array. */
  polyline(xy, from, to, { color, width = 1, dash = [] }) {
    const { ctx } = this;
    ctx.save();
    ctx.strokeStyle = color;
    ctx.lineWidth = width;
    ctx.setLineDash(dash);
    ctx.lineJoin = 'round';
    ctx.beginPath();
    ctx.moveTo(xy[2 * from], xy[2 * from + 1]);
    for (let i = from + 1; i < to; i++) ctx.lineTo(xy[2 * i], xy[2 * i + 1]);
    ctx.stroke();
    ctx.restore();
  }
  rect(x, y, w, h, { fill, stroke }) {
    const { ctx } = this;
    if (fill) {
      ctx.fillStyle = fill;
      ctx.fillRect(x, y, w, h);
    }
    if (stroke) {
      ctx.strokeStyle = stroke;
      ctx.strokeRect(x, y, w, h);
    }
  }
  /** A filled band: `nu` points of `upper` forwards, then `nl` of `lower` backwards. */
  band(upper, nu, lower, nl, { fill, opacity }) {
    const { ctx } = this;
    ctx.save();
    ctx.globalAlpha = opacity;
    ctx.fillStyle = fill;
    ctx.beginPath();
    ctx.moveTo(upper[0], upper[1]);
    for (let i = 1; i < nu; i++) ctx.lineTo(upper[2 * i], upper[2 * i + 1]);
    for (let i = nl - 1; i >= 0; i--) ctx.lineTo(lower[2 * i], lower[2 * i + 1]);
    ctx.closePath();
    ctx.fill();
    ctx.restore();
  }
  circle(x, y, r, { fill, stroke }) {
    const { ctx } = this;
    ctx.beginPath();
    ctx.arc(x, y, r, 0, 2 * Math.PI);
    if (fill) {
      ctx.fillStyle = fill;
      ctx.fill();
    }
    if (stroke) {
      ctx.strokeStyle = stroke;
      ctx.stroke();
    }
  }
  text(str, x, y, { color = COLORS.ink, size = 12, align = 'left', baseline = 'alphabetic', rotate = 0, weight = 'normal' } = {}) {
    const { ctx } = this;
    ctx.save();
    ctx.fillStyle = color;
    ctx.font = `${weight} ${size}px system-ui, -apple-system, "Segoe UI", sans-serif`;
    ctx.textAlign = align;
    ctx.textBaseline = baseline;
    ctx.translate(x, y);
    if (rotate) ctx.rotate(rotate);
    ctx.fillText(str, 0, 0);
    ctx.restore();
  }
}

const esc = (s) => String(s).replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');
const num = (v) => (Math.round(v * 100) / 100).toString();

/** Painter that accumulates an SVG document. */
export class SvgPainter {
  constructor(width, height) {
    this.width = width;
    this.height = height;
    this.parts = [];
  }
  line(points, { color, width = 1, dash = [] }) {
    const d = points.map(([x, y], i) => `${i ? 'L' : 'M'}${num(x)} ${num(y)}`).join('');
    const dashAttr = dash.length ? ` stroke-dasharray="${dash.join(' ')}"` : '';
    this.parts.push(`<path d="${d}" fill="none" stroke="${color}" stroke-width="${width}" stroke-linejoin="round"${dashAttr}/>`);
  }
  polyline(xy, from, to, style) {
    const points = [];
    for (let i = from; i < to; i++) points.push([xy[2 * i], xy[2 * i + 1]]);
    this.line(points, style);
  }
  band(upper, nu, lower, nl, { fill, opacity }) {
    const pts = [];
    for (let i = 0; i < nu; i++) pts.push(`${num(upper[2 * i])} ${num(upper[2 * i + 1])}`);
    for (let i = nl - 1; i >= 0; i--) pts.push(`${num(lower[2 * i])} ${num(lower[2 * i + 1])}`);
    this.parts.push(`<path d="M${pts.join('L')}Z" fill="${fill}" fill-opacity="${opacity}" stroke="none"/>`);
  }
  rect(x, y, w, h, { fill, stroke }) {
    this.parts.push(`<rect x="${num(x)}" y="${num(y)}" width="${num(w)}" height="${num(h)}" fill="${fill ?? 'none'}"${stroke ? ` stroke="${stroke}"` : ''}/>`);
  }
  circle(x, y, r, { fill, stroke }) {
    this.parts.push(`<circle cx="${num(x)}" cy="${num(y)}" r="${r}" fill="${fill ?? 'none'}"${stroke ? ` stroke="${stroke}"` : ''}/>`);
  }
  text(str, x, y, { color = COLORS.ink, size = 12, align = 'left', baseline = 'alphabetic', rotate = 0, weight = 'normal' } = {}) {
    const anchor = { left: 'start', center: 'middle', right: 'end' }[align];
    const dy = { top: '0.8em', middle: '0.35em', alphabetic: '0', bottom: '0' }[baseline] ?? '0';
    const transform = rotate ? ` transform="rotate(${(rotate * 180) / Math.PI} ${num(x)} ${num(y)})"` : '';
    this.parts.push(`<text x="${num(x)}" y="${num(y)}" dy="${dy}" fill="${color}" font-size="${size}" font-weight="${weight}" text-anchor="${anchor}" font-family="system-ui, sans-serif"${transform}>${esc(str)}</text>`);
  }
  toString() {
    return `<svg xmlns="http://www.w3.org/2000/svg" width="${this.width}" height="${this.height}" viewBox="0 0 ${this.width} ${this.height}">\n<rect width="100%" height="100%" fill="#fff"/>\n${this.parts.join('\n')}\n</svg>\n`;
  }
}
