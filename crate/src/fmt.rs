//! Numbers as a user reads them in a message: short, whatever their magnitude.

/// `v` written briefly: Rust's shortest round-trip form (`0.1`, `-3`, `1000`) for ordinary
/// magnitudes, scientific notation (`1e308`, `-2.5e-12`) when that would be long (at or above
/// 1e16 or below 1e-5), and `NaN`, `inf`, `-inf` as Rust writes them. Never more than ~25
/// characters, so `got 1e308` does not become a 309-digit number.
pub fn show_number(v: f64) -> String {
    if !v.is_finite() || v == 0.0 {
        return v.to_string();
    }
    let m = v.abs();
    if (1e-5..1e16).contains(&m) {
        v.to_string()
    } else {
        format!("{v:e}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ordinary_numbers_read_as_typed() {
        for (v, text) in [
            (0.0, "0"),
            (-0.0, "-0"),
            (0.1, "0.1"),
            (1.5, "1.5"),
            (-3.0, "-3"),
            (1000.0, "1000"),
            (123456789.0, "123456789"),
            (0.00042, "0.00042"),
        ] {
            assert_eq!(show_number(v), text);
        }
    }

    #[test]
    fn huge_and_tiny_numbers_are_scientific() {
        assert_eq!(show_number(1e308), "1e308");
        assert_eq!(show_number(-1e308), "-1e308");
        assert_eq!(show_number(f64::MAX), "1.7976931348623157e308");
        assert_eq!(show_number(1e16), "1e16");
        assert_eq!(show_number(2.5e-12), "2.5e-12");
        assert_eq!(show_number(f64::MIN_POSITIVE), "2.2250738585072014e-308");
        assert_eq!(show_number(5e-324), "5e-324");
    }

    #[test]
    fn special_values_and_lengths() {
        assert_eq!(show_number(f64::NAN), "NaN");
        assert_eq!(show_number(f64::INFINITY), "inf");
        assert_eq!(show_number(f64::NEG_INFINITY), "-inf");
        for e in -324..=308 {
            for m in [1.0, -7.123456789012345] {
                let v = m * 10f64.powi(e);
                let s = show_number(v);
                assert!(s.len() <= 25, "{v:?} -> {s}");
                if v.is_finite() {
                    assert_eq!(s.parse::<f64>().unwrap(), v, "{s} round-trips");
                }
            }
        }
    }
}
