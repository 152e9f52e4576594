//! The effect in words: one sentence (distance per step, then success) and the notes that
//! qualify it. Percentages and points have one decimal and the real minus sign, `−`.

use super::{Difference, Effect};
use crate::run::report::TrainReport;

/// `v` with one decimal and the real minus sign; `−0.0` is written `0.0`.
fn plain(v: f64) -> String {
    let text = format!("{v:.1}");
    match text.strip_prefix('-') {
        Some("0.0") => "0.0".into(),
        Some(rest) => format!("−{rest}"),
        None => text,
    }
}

/// [`plain`] with a `+` before a positive value, for a change.
fn signed(v: f64) -> String {
    let text = plain(v);
    if text.starts_with('−') || text == "0.0" {
        text
    } else {
        format!("+{text}")
    }
}

/// ` (95% CI low to high{unit})`, or the reason there is none.
fn interval(ci: Option<[f64; 2]>, scale: f64, unit: &str) -> String {
    match ci {
        Some([low, high]) => format!(
            " (95% CI {} to {}{unit})",
            plain(low * scale),
            plain(high * scale)
        ),
        None => " (no 95% CI: a result of one run has no standard error)".into(),
    }
}

/// "distance per step −3.1% (95% CI −4.0 to −2.2%)": relative to A when A's mean is not 0,
/// else in the distance model's unit with three decimals.
fn distance(d: &Difference) -> String {
    match d.relative_percent {
        Some(r) => format!(
            "distance per step {}%{}",
            signed(r),
            interval(d.relative_ci95, 1.0, "%")
        ),
        None => {
            let three = |v: f64| format!("{v:.3}").replace('-', "−");
            let ci = match d.ci95 {
                Some([low, high]) => format!(" (95% CI {} to {})", three(low), three(high)),
                None => interval(None, 1.0, ""),
            };
            let sign = if d.difference > 0.0 { "+" } else { "" };
            format!("distance per step {sign}{}{ci}", three(d.difference))
        }
    }
}

/// The sentence: "s = 0.20 vs s = 0.00, episodes 51–100: distance per step −3.1% (95% CI −4.0
/// to −2.2%), success −2.4 points (95% CI −4.1 to −0.7)".
pub(super) fn sentence(e: &Effect) -> String {
    let same = if e.differs.is_empty() {
        " (the same settings)"
    } else {
        ""
    };
    let w = e.window;
    let common = if w.episodes_a != w.episodes_b {
        format!(" of the {} both ran", w.last)
    } else {
        String::new()
    };
    let s = &e.success;
    format!(
        "{} vs {}{same}, episodes {}–{}{common}: {}, success {} points{}",
        e.label_b,
        e.label_a,
        w.first,
        w.last,
        distance(&e.step_distance),
        signed(100.0 * s.difference),
        interval(s.ci95, 100.0, "")
    )
}

/// What the sentence cannot say: a shorter common window, different success definitions or
/// distance units, and what a difference between the same settings means.
pub(super) fn notes(a: &TrainReport, b: &TrainReport, e: &Effect) -> Vec<String> {
    let mut out = Vec::new();
    let w = e.window;
    if w.episodes_a != w.episodes_b {
        out.push(format!(
            "A ran {} episodes and B {}: the window lies in the first {}, which both ran.",
            w.episodes_a, w.episodes_b, w.last
        ));
    }
    let (ca, cb) = (&a.config, &b.config);
    if ca.success != cb.success {
        out.push(format!(
            "A counts success as {}, B as {}: both are compared on success_rate ({}).",
            ca.success.name(),
            cb.success.name(),
            crate::task::success::Success::Terminated.words()
        ));
    }
    if ca.distance.unit() != cb.distance.unit() {
        out.push(format!(
            "A measures distance in {}, B in {}: the distance per step changes with the unit as well as with the learning.",
            ca.distance.unit(),
            cb.distance.unit()
        ));
    }
    match e.differs.as_slice() {
        [] => out.push(
            "A and B have the same settings, seed included: they are the same runs, so every difference is 0.".into(),
        ),
        ["seed"] => out.push(
            "A and B differ only in the seed: the difference is noise, and the interval shows how large noise can be.".into(),
        ),
        _ => {}
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_have_one_decimal_and_the_real_minus_sign() {
        assert_eq!(plain(-3.12), "−3.1");
        assert_eq!(plain(2.25), "2.2"); // round half to even, as format! does on this value
        assert_eq!(plain(-0.04), "0.0");
        assert_eq!(signed(0.04), "0.0");
        assert_eq!(signed(1.96), "+2.0");
        assert_eq!(signed(-0.06), "−0.1");
        assert_eq!(
            interval(Some([-0.041, -0.007]), 100.0, ""),
            " (95% CI −4.1 to −0.7)"
        );
        assert_eq!(
            interval(Some([-4.04, 2.2]), 1.0, "%"),
            " (95% CI −4.0 to 2.2%)"
        );
    }
}
