//! States and arm positions as people write them: a state is one character per cell, G1 first
//! (row-major, the paper's numbering): `1` clean, `0` not clean yet, `-` an object cell (never
//! cleaned). `"0000-0000"` is the 3×3 start, `"1111-1111"` its terminal state `S_T`. The arm is
//! a 0-based cell, or "not moved yet" (`None`; `"start"` in a Q-table file).

use crate::error::ConfigError;
use crate::task::layout::Layout;

/// The text of the state `bits` (free cell `i` owns bit `i`, [`Layout::free`]).
pub fn state_text(layout: &Layout, bits: u32) -> String {
    let mut free = 0;
    (0..layout.cells())
        .map(|g| {
            if layout.is_object(g) {
                '-'
            } else {
                let clean = bits >> free & 1 == 1;
                free += 1;
                if clean {
                    '1'
                } else {
                    '0'
                }
            }
        })
        .collect()
}

/// The bits of a state's text, refused (naming `field`) when it does not fit `layout`: one
/// character per cell, `-` exactly on the object cells, `0` or `1` on the others.
pub fn parse_state(layout: &Layout, text: &str, field: &'static str) -> Result<u32, ConfigError> {
    let chars: Vec<char> = text.chars().collect();
    let grid = layout.grid_text();
    if chars.len() != layout.cells() {
        return Err(ConfigError::malformed(
            field,
            format!(
                "{} has {} characters; the {grid} grid needs one per cell ({}), G1 first: 1 clean, 0 not clean, - object",
                crate::fmt::quoted(text),
                chars.len(),
                layout.cells()
            ),
        ));
    }
    let mut bits = 0u32;
    let mut free = 0;
    for (g, &c) in chars.iter().enumerate() {
        let object = layout.is_object(g);
        match (c, object) {
            ('-', true) => continue,
            ('0' | '1', false) => {
                bits |= u32::from(c == '1') << free;
                free += 1;
            }
            (_, true) => {
                return Err(ConfigError::malformed(
                    field,
                    format!(
                        "{}: G{} holds an object in this layout, so write '-' there, got {c:?}",
                        crate::fmt::quoted(text),
                        g + 1
                    ),
                ))
            }
            (_, false) => {
                return Err(ConfigError::malformed(
                    field,
                    format!(
                        "{}: G{} is a free cell, so write 1 (clean) or 0 (not clean), got {c:?}",
                        crate::fmt::quoted(text),
                        g + 1
                    ),
                ))
            }
        }
    }
    Ok(bits)
}

/// An arm cell given by a user: `None` (not moved yet) or a cell of `layout`.
pub fn check_arm(
    layout: &Layout,
    arm: Option<usize>,
    field: &'static str,
) -> Result<(), ConfigError> {
    match arm {
        Some(g) if g >= layout.cells() => Err(ConfigError::range(
            field,
            format!(
                "a cell 0 to {} of the {} grid, or not moved yet",
                layout.cells() - 1,
                layout.grid_text()
            ),
            g,
        )),
        _ => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn g1_comes_first_and_objects_are_dashes() {
        let l = Layout::new(3, 3, &[4]).unwrap();
        assert_eq!(state_text(&l, 0), "0000-0000");
        assert_eq!(state_text(&l, 0b1000_0001), "1000-0001");
        assert_eq!(state_text(&l, l.all_clean()), "1111-1111");
        for bits in 0..=l.all_clean() {
            assert_eq!(parse_state(&l, &state_text(&l, bits), "state"), Ok(bits));
        }
    }

    #[test]
    fn a_state_that_does_not_fit_the_layout_says_what_differs() {
        let l = Layout::new(3, 3, &[4]).unwrap();
        let e = |t: &str| parse_state(&l, t, "state").unwrap_err().to_string();
        assert!(e("0000").contains("has 4 characters; the 3x3 grid needs one per cell (9)"));
        assert!(
            e("000000000").contains("G5 holds an object"),
            "{}",
            e("000000000")
        );
        assert!(e("-000-0000").contains("G1 is a free cell"));
        assert!(e("0002-0000").contains("got '2'"));
        assert!(check_arm(&l, Some(9), "arm").is_err());
        assert!(check_arm(&l, Some(8), "arm").is_ok() && check_arm(&l, None, "arm").is_ok());
    }
}
