//! Settings that train but cannot show what the experiment is for: a step limit too short to
//! clean the table, a scale factor the update rule ignores, one run (no band) or one episode (no
//! curve). [`Config::check`](crate::Config::check) refuses what cannot be trained at all; these
//! are trained as asked, and the core says why the result will look wrong. Each warning is one
//! line naming the numbers and what to change, under the field (CLI flag and URL key) to change.
//!
//! The reports carry them as `warnings: [{field, message}]` (always present, possibly empty),
//! right after `config`; the CLI prints one `warning: FIELD: MESSAGE` line per warning on
//! stderr; the page shows them beside the control.

use crate::config::{Checked, Config};
use crate::learn::rules::Algorithm;
use crate::task::layout::Layout;
use serde::{Deserialize, Deserializer, Serialize};

/// A setting that trains but makes success impossible or the result meaningless.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct Warning {
    /// The field to change, in the CLI's and the URL's vocabulary (`max-steps`, `scale`, …).
    pub field: &'static str,
    /// One line a student understands, naming the numbers and what to change.
    pub message: String,
}

impl Warning {
    fn new(field: &'static str, message: String) -> Self {
        debug_assert!(crate::config::schema::by_flag(field).is_some(), "{field}");
        Warning { field, message }
    }
}

impl std::fmt::Display for Warning {
    /// `FIELD: MESSAGE`, as the CLI prints it after `warning: `.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {}", self.field, self.message)
    }
}

/// A saved report's warnings read back: `field` must be a field of the schema (so it is the
/// schema's own `&'static str`).
impl<'de> Deserialize<'de> for Warning {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        #[derive(Deserialize)]
        #[serde(deny_unknown_fields)]
        struct Raw {
            field: String,
            message: String,
        }
        let raw = Raw::deserialize(d)?;
        let field = crate::config::schema::by_flag(&raw.field).ok_or_else(|| {
            serde::de::Error::custom(format!("warnings: {:?} is not a field", raw.field))
        })?;
        Ok(Warning {
            field: field.flag,
            message: raw.message,
        })
    }
}

impl Checked {
    /// What makes this configuration's training unable to succeed or to mean anything, for
    /// `qsd train` and the page (empty for the paper's presets). See the [module](self).
    pub fn warnings(&self) -> Vec<Warning> {
        let mut out = shared(self.config(), self.layout());
        out.extend(scale_ignored(self.config()));
        out
    }
}

/// The warnings of a sweep of `base` over `scales` (`qsd sweep`, the page's sweep): the
/// configuration's own, except that the base's `scale` is not trained, and a sweep of
/// algorithm `q` trains the same runs at every `s`.
pub fn for_sweep(base: &Checked, scales: &[f64]) -> Vec<Warning> {
    let mut out = shared(base.config(), base.layout());
    let c = base.config();
    if c.algorithm == Algorithm::Q && scales.iter().any(|&s| s > 0.0) {
        out.push(Warning::new(
            "algorithm",
            "algorithm q (Eq. 1) has no distance term, so every scale factor of this sweep trains the same runs as s = 0 (choose qsd, Eq. 3, to sweep s)".into(),
        ));
    }
    out
}

/// The warnings of a comparison of update rules on `base` (`qsd compare`): the
/// configuration's own, except the one about `q` ignoring `s` (a comparison trains `q`
/// beside the others on purpose, as the baseline).
pub fn for_compare(base: &Checked) -> Vec<Warning> {
    shared(base.config(), base.layout())
}

/// Warnings that hold whatever the update rule and the scale factor.
fn shared(c: &Config, layout: &Layout) -> Vec<Warning> {
    let mut out = Vec::new();
    let free = layout.free().len();
    // A step cleans at most one cell, so S_T (every free cell clean) needs `free` steps.
    if (c.max_steps as usize) < free {
        out.push(Warning::new(
            "max-steps",
            format!(
                "max-steps {} is below the {free} free cells: no episode can clean the table (raise it to at least {free})",
                c.max_steps
            ),
        ));
    }
    if c.episodes == 1 {
        out.push(Warning::new(
            "episodes",
            "episodes 1: a run of one episode has no learning curve, and Tables III–VI's episode counts cannot say when learning settles (train more episodes)".into(),
        ));
    }
    if c.runs == 1 {
        out.push(Warning::new(
            "runs",
            "runs 1: one run has no spread, so the curves have no 95% band and a comparison no confidence interval (train at least 2 runs; the paper averages 1000)".into(),
        ));
    }
    out
}

/// Eq. 1 has no `s`: with algorithm `q` a scale factor above 0 changes nothing.
fn scale_ignored(c: &Config) -> Option<Warning> {
    (c.algorithm == Algorithm::Q && c.scale > 0.0).then(|| {
        Warning::new(
            "scale",
            format!(
                "scale {} has no effect: algorithm q (Eq. 1) has no distance term, so this trains exactly as s = 0 (choose qsd, Eq. 3, to use s)",
                crate::fmt::show_number(c.scale)
            ),
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::presets::Preset;

    fn config(edit: impl FnOnce(&mut Config)) -> Checked {
        let mut c = Preset::Paper3x3.config();
        edit(&mut c);
        c.check().unwrap()
    }

    fn fields(w: &[Warning]) -> Vec<&'static str> {
        w.iter().map(|w| w.field).collect()
    }

    #[test]
    fn the_presets_have_no_warnings() {
        for p in Preset::ALL {
            let c = p.config().check().unwrap();
            assert_eq!(c.warnings(), vec![], "{}", p.name());
            assert_eq!(for_sweep(&c, p.paper_scales()), vec![], "{}", p.name());
            assert_eq!(for_compare(&c), vec![], "{}", p.name());
        }
    }

    #[test]
    fn a_step_limit_below_the_free_cells_names_both_numbers() {
        // Rows 3→4, then columns 3→4 on the page: G5 the only object, the 3×3 step limit.
        let c = config(|c| {
            c.grid = "4x4".into();
            c.objects = vec![4];
        });
        assert_eq!(
            c.warnings(),
            vec![Warning {
                field: "max-steps",
                message: "max-steps 10 is below the 15 free cells: no episode can clean the table (raise it to at least 15)".into(),
            }]
        );
        assert_eq!(
            c.warnings()[0].to_string(),
            format!("max-steps: {}", c.warnings()[0].message)
        );
        // Exactly the free cells is enough for a perfect episode: no warning.
        let enough = config(|c| {
            c.grid = "4x4".into();
            c.objects = vec![4];
            c.max_steps = 15;
        });
        assert_eq!(enough.warnings(), vec![]);
    }

    #[test]
    fn no_episode_cleaning_the_table_is_what_training_shows() {
        let mut c = Preset::Paper3x3.config();
        c.max_steps = 7; // 8 free cells
        c.runs = 20;
        c.episodes = 30;
        let checked = c.check().unwrap();
        assert_eq!(fields(&checked.warnings()), ["max-steps"]);
        let report = crate::Experiment::new(checked).train();
        assert!(report.curves.success_rate.iter().all(|&p| p == 0.0));
        assert_eq!(report.greedy.success_rate, 0.0);
    }

    #[test]
    fn one_run_one_episode_and_an_ignored_scale_are_named() {
        let c = config(|c| {
            c.runs = 1;
            c.episodes = 1;
        });
        assert_eq!(fields(&c.warnings()), ["episodes", "runs"]);
        let q = config(|c| {
            c.algorithm = Algorithm::Q;
            c.scale = 0.2;
        });
        assert_eq!(fields(&q.warnings()), ["scale"]);
        assert!(q.warnings()[0]
            .message
            .starts_with("scale 0.2 has no effect"));
        assert_eq!(config(|c| c.algorithm = Algorithm::Q).warnings(), vec![]);
        assert_eq!(fields(&for_sweep(&q, &[0.0, 0.1])), ["algorithm"]);
        assert_eq!(for_sweep(&q, &[0.0]), vec![]);
        assert_eq!(for_compare(&q), vec![]);
    }

    #[test]
    fn impossible_looking_starts_and_success_rules_are_not_warned() {
        // The arm may start over an object cell, and `clean` success on a table without
        // objects is `terminated` success: both can succeed, so neither is a warning.
        let c = config(|c| {
            c.start = crate::task::start::Start::Cell(4);
            c.success = crate::task::success::Success::Clean;
        });
        assert_eq!(c.warnings(), vec![]);
        let bare = config(|c| {
            c.objects = vec![];
            c.max_steps = 9;
            c.success = crate::task::success::Success::Clean;
        });
        assert_eq!(bare.warnings(), vec![]);
    }

    #[test]
    fn every_message_is_one_line_under_a_schema_field() {
        let c = config(|c| {
            c.grid = "4x4".into();
            c.runs = 1;
            c.episodes = 1;
            c.algorithm = Algorithm::Q;
            c.scale = 0.1;
        });
        let all: Vec<Warning> = c
            .warnings()
            .into_iter()
            .chain(for_sweep(&c, &[0.1]))
            .collect();
        assert_eq!(all.len(), 8, "4 of the train's, 4 of the sweep's");
        for w in &all {
            assert!(crate::config::schema::by_flag(w.field).is_some(), "{w}");
            assert!(!w.message.contains('\n'), "{w}");
        }
    }

    #[test]
    fn warnings_read_back_from_json_and_refuse_unknown_fields() {
        let w = config(|c| c.runs = 1).warnings();
        let json = serde_json::to_string(&w).unwrap();
        assert!(
            json.starts_with(r#"[{"field":"runs","message":"runs 1: "#),
            "{json}"
        );
        assert_eq!(serde_json::from_str::<Vec<Warning>>(&json).unwrap(), w);
        let bad = r#"[{"field":"speed","message":"x"}]"#;
        let e = serde_json::from_str::<Vec<Warning>>(bad).unwrap_err();
        assert!(e.to_string().contains("\"speed\" is not a field"), "{e}");
    }
}
