//! The table: `rows × cols` cells, row-major, 0-based (the paper's G1 is `g = 0`), some holding objects.

use crate::error::ConfigError;

/// Largest side of a grid the lab accepts (the page offers 2 to 6; the CLI allows a little more).
pub const MAX_SIDE: usize = 8;

/// What a grid may be, as messages say it (the schema's `grid` field states it so too).
pub const GRID_ALLOWED: &str = "ROWSxCOLS, each 1 to 8 (e.g. 3x3)";

/// The most memory one run's dense Q-table may take: 32 MiB, i.e. `2^free × cells × 4 bytes`.
/// The page trains several runs side by side in one wasm instance, so a table must stay small
/// enough that the tab neither freezes nor runs out of memory. 4×4 needs 256 KiB.
pub const MAX_Q_TABLE_BYTES: u64 = 32 << 20;

/// The most free cells a grid of `cells` cells may have within [`MAX_Q_TABLE_BYTES`].
pub fn max_free(cells: usize) -> usize {
    (0..=cells)
        .take_while(|&f| q_table_bytes(f, cells) <= MAX_Q_TABLE_BYTES)
        .last()
        .unwrap_or(0)
}

/// A validated table layout: its shape and which cells hold objects.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Layout {
    rows: usize,
    cols: usize,
    objects: Vec<usize>,
    free: Vec<usize>,
}

impl Layout {
    /// Builds a layout, refusing bad shapes, bad object lists and tables over [`MAX_Q_TABLE_BYTES`].
    pub fn new(rows: usize, cols: usize, objects: &[usize]) -> Result<Self, ConfigError> {
        if !(1..=MAX_SIDE).contains(&rows) || !(1..=MAX_SIDE).contains(&cols) {
            return Err(ConfigError::range(
                "grid",
                GRID_ALLOWED,
                format!("{rows}x{cols}"),
            ));
        }
        let cells = rows * cols;
        let mut sorted = objects.to_vec();
        sorted.sort_unstable();
        sorted.dedup();
        if let Some(&bad) = sorted.iter().find(|&&g| g >= cells) {
            return Err(ConfigError::invalid(
                "objects",
                format!(
                    "cell {bad} is outside a {rows}x{cols} grid (cells are 0 to {})",
                    cells - 1
                ),
            ));
        }
        let free: Vec<usize> = (0..cells)
            .filter(|g| sorted.binary_search(g).is_err())
            .collect();
        if free.is_empty() {
            return Err(ConfigError::invalid(
                "objects",
                "every cell holds an object; at least one cell must be free to clean",
            ));
        }
        let bytes = q_table_bytes(free.len(), cells);
        if bytes > MAX_Q_TABLE_BYTES {
            return Err(ConfigError::TooLarge {
                field: "grid",
                bytes,
                limit: MAX_Q_TABLE_BYTES,
                reason: format!(
                    "a {rows}x{cols} grid with {} free cells needs a {} Q-table (2^{} states x {cells} actions x 4 bytes); the limit is {}, so a {rows}x{cols} grid may have at most {} free cells (give it at least {} objects)",
                    free.len(),
                    human_bytes(bytes),
                    free.len(),
                    human_bytes(MAX_Q_TABLE_BYTES),
                    max_free(cells),
                    cells - max_free(cells)
                ),
            });
        }
        Ok(Layout {
            rows,
            cols,
            objects: sorted,
            free,
        })
    }

    /// Parses `RxC` (e.g. `3x3`) into `(rows, cols)`.
    pub fn parse_grid(text: &str) -> Result<(usize, usize), ConfigError> {
        let bad = || {
            ConfigError::malformed(
                "grid",
                format!(
                    "expected ROWSxCOLS with each 1 to {MAX_SIDE} (e.g. 3x3), got {}",
                    crate::fmt::quoted(text)
                ),
            )
        };
        let (r, c) = text.trim().split_once(['x', 'X']).ok_or_else(bad)?;
        let rows = r.trim().parse::<usize>().map_err(|_| bad())?;
        let cols = c.trim().parse::<usize>().map_err(|_| bad())?;
        if !(1..=MAX_SIDE).contains(&rows) || !(1..=MAX_SIDE).contains(&cols) {
            return Err(ConfigError::range(
                "grid",
                GRID_ALLOWED,
                format!("{rows}x{cols}"),
            ));
        }
        Ok((rows, cols))
    }

    /// The paper's object cells for a square grid: G5 on 3×3, G6, G7, G10, G11 on 4×4 (0-based).
    /// Other shapes have no paper layout and start without objects.
    pub fn paper_objects(rows: usize, cols: usize) -> Vec<usize> {
        match (rows, cols) {
            (3, 3) => vec![4],
            (4, 4) => vec![5, 6, 9, 10],
            _ => Vec::new(),
        }
    }

    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Number of columns.
    pub fn cols(&self) -> usize {
        self.cols
    }

    /// Number of cells, which is also the number of actions ("clean cell g").
    pub fn cells(&self) -> usize {
        self.rows * self.cols
    }

    /// The object cells, sorted.
    pub fn objects(&self) -> &[usize] {
        &self.objects
    }

    /// The free cells (the ones to clean), sorted. Free cell `i` owns bit `i` of the state.
    pub fn free(&self) -> &[usize] {
        &self.free
    }

    /// Number of states: every clean/unclean combination of the free cells (256 for 3×3).
    pub fn states(&self) -> usize {
        1 << self.free.len()
    }

    /// `true` when cell `g` holds an object.
    pub fn is_object(&self, g: usize) -> bool {
        self.objects.binary_search(&g).is_ok()
    }

    /// The state with every free cell clean (the terminal state `S_T`).
    pub fn all_clean(&self) -> u32 {
        ((1u64 << self.free.len()) - 1) as u32
    }

    /// The `RxC` text of this grid.
    pub fn grid_text(&self) -> String {
        format!("{}x{}", self.rows, self.cols)
    }
}

/// Bytes of a dense `f32` Q-table with `2^free` states and `cells` actions.
pub fn q_table_bytes(free: usize, cells: usize) -> u64 {
    (1u64 << free.min(62)).saturating_mul(cells as u64 * 4)
}

/// `bytes` as MiB or GiB, for messages.
pub(crate) fn human_bytes(bytes: u64) -> String {
    const MIB: f64 = (1u64 << 20) as f64;
    let b = bytes as f64;
    if b >= 1024.0 * MIB {
        format!("{:.1} GiB", b / (1024.0 * MIB))
    } else {
        format!("{:.0} MiB", b / MIB)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_3x3_has_256_states_and_g5_object() {
        let l = Layout::new(3, 3, &Layout::paper_objects(3, 3)).unwrap();
        assert_eq!(l.states(), 256);
        assert!(l.is_object(4));
        assert_eq!(l.free(), &[0, 1, 2, 3, 5, 6, 7, 8]);
        assert_eq!(l.all_clean(), 0xff);
    }

    #[test]
    fn paper_4x4_has_4096_states() {
        let l = Layout::new(4, 4, &Layout::paper_objects(4, 4)).unwrap();
        assert_eq!(l.states(), 4096);
        assert_eq!(l.objects(), &[5, 6, 9, 10]);
    }

    #[test]
    fn grid_text_parses_and_rejects() {
        assert_eq!(Layout::parse_grid("4x3").unwrap(), (4, 3));
        for bad in ["", "3", "3x", "0x3", "9x9", "ax3", "3x3x3"] {
            let e = Layout::parse_grid(bad).unwrap_err();
            assert_eq!(e.field(), "grid", "{bad}");
        }
    }

    #[test]
    fn all_objects_is_refused() {
        let e = Layout::new(2, 2, &[0, 1, 2, 3]).unwrap_err();
        assert!(e.to_string().starts_with("objects: every cell"), "{e}");
    }

    #[test]
    fn object_outside_grid_is_refused() {
        let e = Layout::new(3, 3, &[9]).unwrap_err();
        assert!(e.to_string().contains("cell 9 is outside"), "{e}");
    }

    #[test]
    fn oversized_table_is_refused_with_its_size() {
        let e = Layout::new(5, 5, &[]).unwrap_err();
        let msg = e.to_string();
        assert!(
            msg.starts_with("grid: a 5x5 grid with 25 free cells needs"),
            "{msg}"
        );
        assert!(msg.contains("GiB"), "{msg}");
    }
}
