//! The floating-point functions the core uses beyond `+ − × ÷`, from one portable implementation.
//!
//! Why not `f64::sin` and friends: natively they call the system's C library (glibc on Linux),
//! on wasm32 Rust's bundled port of musl, and the two differ in the last bit for some inputs
//! (IEEE 754 does not require correctly rounded transcendentals). Through the UR10's inverse
//! kinematics that reached the JSON: a joint-space optimum of `1.1491161976858077` natively,
//! `1.149116197685808` on the page. Every such call in `crate/src` goes through here, to the
//! [`libm`] crate on every target, so the CLI and the page agree bit for bit. `sqrt` is correctly
//! rounded everywhere (IEEE 754 requires it); it is here only so the call sites read alike.

/// Sine, radians.
#[inline]
pub fn sin(x: f64) -> f64 {
    libm::sin(x)
}

/// Cosine, radians.
#[inline]
pub fn cos(x: f64) -> f64 {
    libm::cos(x)
}

/// `(sin x, cos x)`, each exactly as [`sin`] and [`cos`] give it (as `f64::sin_cos` is defined).
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    (sin(x), cos(x))
}

/// Arcsine, radians in [−π/2, π/2].
#[inline]
pub fn asin(x: f64) -> f64 {
    libm::asin(x)
}

/// Arccosine, radians in [0, π].
#[inline]
pub fn acos(x: f64) -> f64 {
    libm::acos(x)
}

/// The angle of the point `(x, y)` from +x, radians in [−π, π]; note `y` comes first, as in
/// `y.atan2(x)`.
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    libm::atan2(y, x)
}

/// `√(x² + y²)` without intermediate overflow or underflow.
#[inline]
pub fn hypot(x: f64, y: f64) -> f64 {
    libm::hypot(x, y)
}

/// Square root (correctly rounded on every target).
#[inline]
pub fn sqrt(x: f64) -> f64 {
    libm::sqrt(x)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

    #[test]
    fn agrees_with_std_to_within_an_ulp_or_two() {
        // Not bit for bit (that is the point of the module), but the same functions.
        let close = |a: f64, b: f64| (a - b).abs() <= 4.0 * f64::EPSILON * a.abs().max(1.0);
        for i in -40..=40 {
            let x = f64::from(i) * 0.173;
            assert!(close(sin(x), x.sin()) && close(cos(x), x.cos()), "{x}");
            assert!(close(atan2(x, 0.7), x.atan2(0.7)), "{x}");
            assert!(close(hypot(x, 1.3), x.hypot(1.3)), "{x}");
            let u = f64::from(i) / 40.0;
            assert!(close(asin(u), u.asin()) && close(acos(u), u.acos()), "{u}");
        }
    }

    #[test]
    fn exact_values() {
        assert_eq!(sqrt(2.0), 2f64.sqrt()); // correctly rounded on both sides
        assert_eq!(hypot(3.0, 4.0), 5.0);
        assert_eq!(atan2(1.0, 1.0), FRAC_PI_4);
        assert_eq!(asin(1.0), FRAC_PI_2);
        assert_eq!(acos(-1.0), PI);
        assert_eq!(sin_cos(0.3), (sin(0.3), cos(0.3)));
        assert!(acos(1.5).is_nan());
    }
}
