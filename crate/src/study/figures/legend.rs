//! Where a legend goes: in the first corner of the plot area (upper right, upper left, lower
//! right, lower left) whose box touches no drawn data (a line, a band, a marker, an error bar,
//! a marked pick), else outside the plot area, to its right. Geometry in pixels, y down.

/// An axis-aligned box in pixels: `x0 ≤ x ≤ x1`, `y0 ≤ y ≤ y1`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Rect {
    /// Left.
    pub x0: i32,
    /// Top.
    pub y0: i32,
    /// Right.
    pub x1: i32,
    /// Bottom.
    pub y1: i32,
}

impl Rect {
    /// The box of `(x, y)` and `(x + w, y + h)`.
    pub fn at(x: i32, y: i32, w: i32, h: i32) -> Rect {
        Rect {
            x0: x,
            y0: y,
            x1: x + w,
            y1: y + h,
        }
    }

    /// `true` when `p` lies in the box (edges included).
    #[cfg(test)]
    pub fn contains(&self, p: (i32, i32)) -> bool {
        (self.x0..=self.x1).contains(&p.0) && (self.y0..=self.y1).contains(&p.1)
    }

    /// `true` when the segment `a`–`b` meets the box (Liang–Barsky clipping).
    pub fn meets_segment(&self, a: (i32, i32), b: (i32, i32)) -> bool {
        let (x0, y0) = (a.0 as f64, a.1 as f64);
        let (dx, dy) = ((b.0 - a.0) as f64, (b.1 - a.1) as f64);
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        let sides = [
            (-dx, x0 - self.x0 as f64),
            (dx, self.x1 as f64 - x0),
            (-dy, y0 - self.y0 as f64),
            (dy, self.y1 as f64 - y0),
        ];
        for (p, q) in sides {
            if p == 0.0 {
                if q < 0.0 {
                    return false;
                }
            } else {
                let t = q / p;
                if p < 0.0 {
                    t0 = t0.max(t);
                } else {
                    t1 = t1.min(t);
                }
                if t0 > t1 {
                    return false;
                }
            }
        }
        true
    }

    /// `true` when the two boxes share a point.
    pub fn meets(&self, o: &Rect) -> bool {
        self.x0 <= o.x1 && o.x0 <= self.x1 && self.y0 <= o.y1 && o.y0 <= self.y1
    }
}

/// What a legend must not cover, in pixels.
#[derive(Debug, Default)]
pub struct Obstacles {
    /// Line pieces: curves, band edges and slices, error bars, pick lines.
    pub segments: Vec<((i32, i32), (i32, i32))>,
    /// Markers' boxes.
    pub boxes: Vec<Rect>,
}

impl Obstacles {
    /// Adds a polyline through `points`.
    pub fn polyline(&mut self, points: &[(i32, i32)]) {
        match points {
            [one] => self.segments.push((*one, *one)),
            _ => self
                .segments
                .extend(points.windows(2).map(|w| (w[0], w[1]))),
        }
    }

    /// `true` when `r` touches any obstacle.
    pub fn hit(&self, r: &Rect) -> bool {
        self.segments.iter().any(|&(a, b)| r.meets_segment(a, b))
            || self.boxes.iter().any(|b| r.meets(b))
    }
}

/// The gap between a legend inside the plot and the plot's edge, and between the plot and a
/// legend outside it.
pub const INSET: i32 = 10;

/// The first free corner of `plot` for a legend of `size`, or `None` when every corner is
/// taken (or the legend does not fit).
pub fn corner(plot: Rect, size: (i32, i32), data: &Obstacles) -> Option<Rect> {
    let (w, h) = size;
    let (left, right) = (plot.x0 + INSET, plot.x1 - INSET - w);
    let (top, bottom) = (plot.y0 + INSET, plot.y1 - INSET - h);
    if right < left || bottom < top {
        return None;
    }
    [(right, top), (left, top), (right, bottom), (left, bottom)]
        .into_iter()
        .map(|(x, y)| Rect::at(x, y, w, h))
        .find(|r| !data.hit(r))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_segment_through_a_box_meets_it_and_one_beside_does_not() {
        let r = Rect::at(10, 10, 10, 10);
        assert!(r.meets_segment((0, 15), (30, 15)), "straight through");
        assert!(r.meets_segment((12, 12), (13, 13)), "inside");
        assert!(!r.meets_segment((0, 0), (30, 5)), "above");
        assert!(!r.meets_segment((0, 30), (30, 21)), "below");
        assert!(r.meets_segment((0, 0), (30, 30)), "the diagonal");
        assert!(!r.meets_segment((25, 0), (25, 30)), "a vertical beside");
    }

    #[test]
    fn the_first_free_corner_wins() {
        let plot = Rect::at(0, 0, 200, 100);
        let mut data = Obstacles::default();
        assert_eq!(
            corner(plot, (50, 20), &data),
            Some(Rect::at(140, 10, 50, 20))
        );
        // A rising line takes the upper right and lower left: the upper left is next.
        data.polyline(&[(0, 100), (200, 0)]);
        assert_eq!(
            corner(plot, (50, 20), &data),
            Some(Rect::at(10, 10, 50, 20))
        );
        data.polyline(&[(0, 0), (200, 100)]);
        assert_eq!(corner(plot, (50, 20), &data), None);
        assert_eq!(corner(plot, (300, 20), &Obstacles::default()), None);
    }
}
