//! The figures' colours, kept once: the Okabe–Ito palette (Okabe & Ito, "Color Universal
//! Design", 2008), whose eight colours stay apart for the common colour-vision deficiencies and
//! in greyscale print. The CLI's SVGs (`figures`, cli only) draw with it; the page gets the same
//! list through the wasm schema (`schema().palette`), as `#rrggbb` text.
//!
//! [`SERIES`] is the order a chart hands colours to its lines (one per scale factor in Figs. 5–7):
//! yellow comes last, being the faintest on white. Fig. 8 keeps the paper's own reading of its
//! three curves (black total distance, blue minimum distance, red episode count, Section V) with
//! the palette's nearest colours: [`BLACK`], [`BLUE`], [`VERMILLION`].

use serde::Serialize;

/// One colour: its name and its red, green and blue components. Serialised as its `#rrggbb`
/// text (as the page draws with it).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Colour {
    /// The palette's name for it, e.g. `"sky blue"`.
    pub name: &'static str,
    /// Red, 0–255.
    pub r: u8,
    /// Green, 0–255.
    pub g: u8,
    /// Blue, 0–255.
    pub b: u8,
}

impl Colour {
    /// `#rrggbb`, as CSS and SVG write it.
    pub fn hex(self) -> String {
        format!("#{:02x}{:02x}{:02x}", self.r, self.g, self.b)
    }
}

impl Serialize for Colour {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&self.hex())
    }
}

const fn colour(name: &'static str, r: u8, g: u8, b: u8) -> Colour {
    Colour { name, r, g, b }
}

/// Black.
pub const BLACK: Colour = colour("black", 0, 0, 0);
/// Orange.
pub const ORANGE: Colour = colour("orange", 230, 159, 0);
/// Sky blue.
pub const SKY_BLUE: Colour = colour("sky blue", 86, 180, 233);
/// Bluish green.
pub const BLUISH_GREEN: Colour = colour("bluish green", 0, 158, 115);
/// Yellow (faint on white: last in [`SERIES`]).
pub const YELLOW: Colour = colour("yellow", 240, 228, 66);
/// Blue.
pub const BLUE: Colour = colour("blue", 0, 114, 178);
/// Vermillion.
pub const VERMILLION: Colour = colour("vermillion", 213, 94, 0);
/// Reddish purple.
pub const REDDISH_PURPLE: Colour = colour("reddish purple", 204, 121, 167);

/// The Okabe–Ito palette in its published order.
pub const OKABE_ITO: [Colour; 8] = [
    BLACK,
    ORANGE,
    SKY_BLUE,
    BLUISH_GREEN,
    YELLOW,
    BLUE,
    VERMILLION,
    REDDISH_PURPLE,
];

/// The order a chart gives colours to its series: the paper's sweeps (7 scale factors on 3×3,
/// 6 on 4×4) never reach yellow.
pub const SERIES: [Colour; 8] = [
    BLACK,
    ORANGE,
    SKY_BLUE,
    BLUISH_GREEN,
    BLUE,
    VERMILLION,
    REDDISH_PURPLE,
    YELLOW,
];

/// The colour of series `i` (wrapping after eight).
pub fn series(i: usize) -> Colour {
    SERIES[i % SERIES.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn series_is_the_palette_with_yellow_last() {
        let mut a: Vec<&str> = SERIES.iter().map(|c| c.name).collect();
        let mut b: Vec<&str> = OKABE_ITO.iter().map(|c| c.name).collect();
        assert_eq!(a.last(), Some(&"yellow"));
        a.sort_unstable();
        b.sort_unstable();
        assert_eq!(a, b);
        assert_eq!(series(8), BLACK);
    }

    #[test]
    fn hex_is_css_text() {
        assert_eq!(VERMILLION.hex(), "#d55e00");
        assert_eq!(SKY_BLUE.hex(), "#56b4e9");
    }
}
