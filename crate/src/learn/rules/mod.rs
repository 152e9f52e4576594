//! Update rules: Q-learning (Eq. 1), Q-SD (Eq. 3) and its rivals (SARSA, Expected SARSA, a
//! shaped-reward Q-SD and a position-aware Q-SD), one [`Rule`] per file. A rule owns its
//! bootstrap, its target and its penalty; the loops of [`crate::run::learner`] own the table and the
//! episode. Q and Q-SD ([`Fast`]) run on the optimised sparse loop, the rivals on the plain dense
//! loop of [`crate::run::learner::rivals`] (which runs any rule, and is the fast loop's reference).
//!
//! Adding a rule: a new file with its `impl Rule` (its update and its words for the page) and one
//! entry in the `rules!` list below; the CLI, the schema, the page's menus and its update text
//! follow from them.

use serde::{Deserialize, Serialize};

/// Declares the rules from one list: each entry is a variant of [`Algorithm`] with its docs, its
/// name (CLI, URL, JSON), its file and its [`Rule`] type. It writes the enum, `NAMES`, `ALL`,
/// `name()` and the `with_rule!` dispatch, so adding a rule is a new file and one entry. (`$d`
/// is a literal `$`, for the macro this one writes.)
macro_rules! rules {
    ($d:tt $( $(#[$meta:meta])* $variant:ident = $name:literal in $file:ident :: $Rule:ident ),+ $(,)?) => {
        $( mod $file; pub use $file::$Rule; )+

        /// Which update the agent applies after each step (each variant is one [`Rule`]).
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
        pub enum Algorithm {
            $( $(#[$meta])* #[serde(rename = $name)] $variant, )+
        }

        impl Algorithm {
            /// The names accepted on the command line and in the URL.
            pub const NAMES: &'static str = rules!(@join $($name),+);

            /// Every algorithm, in the order the names list them.
            pub const ALL: [Algorithm; [$(stringify!($variant)),+].len()] = [$(Algorithm::$variant),+];

            /// The algorithm's name (CLI, URL and JSON).
            pub fn name(self) -> &'static str {
                match self {
                    $( Algorithm::$variant => $name, )+
                }
            }
        }

        /// Evaluates `$body` with the type `$R` standing for the [`Rule`] of the algorithm
        /// `$alg`: one `match`, then code specialised to the rule (the loops call it once per
        /// episode).
        macro_rules! with_rule {
            ($d alg:expr, $d R:ident => $d body:expr) => {
                match $d alg {
                    $( $crate::learn::rules::Algorithm::$variant => {
                        type $d R = $crate::learn::rules::$Rule;
                        $d body
                    } )+
                }
            };
        }
        pub(crate) use with_rule;
    };
    (@join $first:literal $(, $rest:literal)*) => { concat!($first $(, ", ", $rest)*) };
}

rules! { $
    /// Q-learning, Eq. 1 ([`QLearning`]). Ignores the scale factor.
    Q = "q" in q::QLearning,
    /// Q-SD, Eq. 3 exactly as printed ([`Qsd`]): the penalty stands *outside* the α bracket.
    /// With `s = 0` it is bit-identical to [`Algorithm::Q`].
    #[default]
    Qsd = "qsd" in qsd::Qsd,
    /// SARSA with the Q-SD penalty ([`Sarsa`]).
    Sarsa = "sarsa" in sarsa::Sarsa,
    /// Expected SARSA with the Q-SD penalty ([`ExpectedSarsa`]).
    ExpectedSarsa = "expected-sarsa" in expected_sarsa::ExpectedSarsa,
    /// Shaped-reward Q-SD: the penalty inside the target, as a reward ([`Shaped`]).
    Shaped = "shaped" in shaped::Shaped,
    /// Position-aware Q-SD: Eq. 3 on states that also hold the arm's cell ([`Aware`]).
    Aware = "aware" in aware::Aware,
}

impl Algorithm {
    /// `true` for the rules the optimised loop runs (the [`Fast`] ones: Q and Q-SD); the rivals
    /// use a dense table.
    pub fn fast(self) -> bool {
        matches!(self, Algorithm::Q | Algorithm::Qsd)
    }

    /// Parses an algorithm name.
    pub fn parse(name: &str) -> Option<Self> {
        Algorithm::ALL.into_iter().find(|a| a.name() == name)
    }
}

/// One update rule: how `Q(s, a)` changes after a step from `s` by `a` to `s'` with reward `r`,
/// in the shape of Eq. 3, `Q ← Q + α[target − Q] − penalty` ([`learn`]). Each rule decides
/// what the target bootstraps from, the target itself and the penalty outside the bracket; the
/// loops call nothing else, so a rule's whole definition is its `impl`.
///
/// `scaled_distance` is the move's `s × dmetric` (the scale factor `scale` times the distance
/// the arm moved): one name from the config to the loop.
pub trait Rule {
    /// The [`Algorithm`] this rule is.
    const ALGORITHM: Algorithm;
    /// Its menu label, e.g. `Q-SD (Eq. 3)`.
    const LABEL: &'static str;
    /// Its name in a legend or a sentence, e.g. `Q-SD`.
    const SHORT: &'static str;
    /// The bootstrap term as the inspector writes it ([`Rule::bootstrap`]); by default Eq. 1's.
    const BOOTSTRAP_WORDS: &'static str = "max Q(S′,·)";
    /// Where the move's `s × dmetric` stands in the update; by default Eq. 3's place.
    const PENALTY_PLACE: PenaltyPlace = PenaltyPlace::Outside;
    /// On-policy: the next action is chosen (ε-greedily) *before* the update, and the bootstrap
    /// reads it ([`Rule::bootstrap`]'s `next_action`); the agent then takes that action.
    const ON_POLICY: bool = false;
    /// The rule's states also hold the arm's cell (or "not moved yet"), so that a move's distance
    /// depends only on the state and the action.
    const POSITIONED: bool = false;

    /// The value of `s'` the target bootstraps from: `next` is the row `Q(s', ·)`,
    /// `next_action` the action already chosen in `s'` (on-policy rules only, `None` otherwise)
    /// and `epsilon` the episode's ε. Never called for the terminal state `S_T`, whose value
    /// is 0 (the loops bootstrap nothing from it). By default Eq. 1's `max_a' Q(s', a')`.
    #[inline(always)]
    fn bootstrap(next: &[f32], _next_action: Option<usize>, _epsilon: f32) -> f32 {
        crate::learn::policy::max_value(next)
    }

    /// The target inside the α bracket from the step's reward `r`, the discount `γ`, the
    /// bootstrapped value and the move's `scaled_distance`. By default Eq. 1's `r + γ · bootstrap`: the
    /// distance stays out of the target.
    #[inline(always)]
    fn target(reward: f32, gamma: f32, bootstrap: f32, _scaled_distance: f32) -> f32 {
        reward + gamma * bootstrap
    }

    /// What the update subtracts outside the α bracket for a move of `scaled_distance`. By
    /// default Eq. 3's `s × dmetric`, all of it.
    #[inline(always)]
    fn penalty(scaled_distance: f32) -> f32 {
        scaled_distance
    }

    /// The new `Q(s, a)` from its old value `q`: [`learn`] with this rule's target and penalty.
    #[inline(always)]
    fn update(
        q: f32,
        alpha: f32,
        reward: f32,
        gamma: f32,
        bootstrap: f32,
        scaled_distance: f32,
    ) -> f32 {
        learn(
            q,
            Self::target(reward, gamma, bootstrap, scaled_distance),
            alpha,
            Self::penalty(scaled_distance),
        )
    }
}

/// Where a rule's `s × dmetric` stands in its update, as the page writes the update out.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum PenaltyPlace {
    /// Nowhere: the rule ignores `s` (Eq. 1).
    None,
    /// Subtracted after the α bracket (Eq. 3).
    Outside,
    /// Inside the target, as a reward (shaped).
    Inside,
}

/// A rule in words, for the page: what it is called, what its target bootstraps from, where
/// its penalty stands, and whether its states hold the arm's cell. Each rule owns its words
/// ([`Rule`]'s constants); the page reads them through the schema and keeps no copy.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Words {
    /// The rule's name (CLI, URL, JSON).
    pub name: &'static str,
    /// [`Rule::LABEL`].
    pub label: &'static str,
    /// [`Rule::SHORT`].
    pub short: &'static str,
    /// [`Rule::BOOTSTRAP_WORDS`].
    pub bootstrap: &'static str,
    /// [`Rule::PENALTY_PLACE`].
    pub penalty: PenaltyPlace,
    /// [`Rule::POSITIONED`].
    pub positioned: bool,
}

/// The rules the optimised loop of [`crate::run::learner`] runs: their bootstrap is
/// `max_a Q(s', ·)` (Eq. 1), which that loop reads from its cached row summaries instead of the
/// row, and they are off-policy on plain states. Bit-identical to the dense loop's results with
/// the same rule (tested there).
pub trait Fast: Rule {}

/// Eq. 3 with a precomputed `penalty` ([`Rule::penalty`]): `q + α(target − q) − penalty`.
///
/// `x − (+0.0) == x` bit for bit for every `x` (`−0.0 − 0.0` is `−0.0`), so a zero penalty, which
/// is what [`QLearning`] and Q-SD with `s = 0` both use, reproduces Eq. 1 exactly.
#[inline(always)]
pub fn learn(q: f32, target: f32, alpha: f32, penalty: f32) -> f32 {
    q + alpha * (target - q) - penalty
}

impl Algorithm {
    /// The rule's [`Words`], from its [`Rule`] constants.
    pub fn words(self) -> Words {
        with_rule!(self, R => Words {
            name: self.name(),
            label: R::LABEL,
            short: R::SHORT,
            bootstrap: R::BOOTSTRAP_WORDS,
            penalty: R::PENALTY_PLACE,
            positioned: R::POSITIONED,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_algorithm_is_its_rule() {
        for alg in Algorithm::ALL {
            assert_eq!(with_rule!(alg, R => R::ALGORITHM), alg);
            assert_eq!(Algorithm::parse(alg.name()), Some(alg));
            let json = serde_json::to_string(&alg).unwrap();
            assert_eq!(
                json,
                format!("\"{}\"", alg.name()),
                "JSON writes the rule's name"
            );
        }
        assert_eq!(
            Algorithm::NAMES,
            "q, qsd, sarsa, expected-sarsa, shaped, aware"
        );
        assert_eq!(Algorithm::default(), Algorithm::Qsd);
    }

    /// Each rule's words say what its code does: where `s × dmetric` enters the update, and
    /// whether its states hold the arm's cell.
    #[test]
    fn each_rules_words_say_what_its_update_does() {
        for alg in Algorithm::ALL {
            let w = alg.words();
            let (outside, inside) = with_rule!(alg, R => {
                let d = 0.25f32;
                (R::penalty(d) == d, R::target(1.0, 0.9, 0.5, d) != R::target(1.0, 0.9, 0.5, 0.0))
            });
            let place = match (outside, inside) {
                (false, false) => PenaltyPlace::None,
                (true, false) => PenaltyPlace::Outside,
                (false, true) => PenaltyPlace::Inside,
                (true, true) => panic!("{}: the penalty counted twice", w.name),
            };
            assert_eq!(w.penalty, place, "{}", w.name);
            assert_eq!(w.positioned, alg == Algorithm::Aware, "{}", w.name);
            assert_eq!(w.name, alg.name());
            assert!(
                w.label.starts_with(w.short),
                "{}: {} / {}",
                w.name,
                w.label,
                w.short
            );
        }
    }

    #[test]
    fn qsd_step_by_hand() {
        // Q = 0.5, r = 1, max Q' = 0.2, γ = 0.9, α = 0.3, s × d = 0.1 × √2.
        let got = Qsd::update(0.5, 0.3, 1.0, 0.9, 0.2, 0.1 * 2f32.sqrt());
        let want = 0.5 + 0.3 * (1.18 - 0.5) - 0.141_421_36;
        assert!((got - want).abs() < 1e-6, "{got} vs {want}");
    }

    #[test]
    fn zero_cost_is_q_learning_bit_for_bit() {
        for &(q, r, b) in &[
            (0.0f32, 1.0f32, 0.0f32),
            (-0.0, -0.01, -0.0),
            (0.3, -1.0, 0.7),
            (-2.5, 0.7, -1.3),
        ] {
            let a = QLearning::update(q, 0.3, r, 0.9, b, 0.0);
            let b = Qsd::update(q, 0.3, r, 0.9, b, 0.0);
            assert_eq!(a.to_bits(), b.to_bits());
        }
    }

    #[test]
    fn q_learning_ignores_the_cost() {
        let a = QLearning::update(0.3, 0.3, 1.0, 0.9, 0.5, 0.0);
        let b = QLearning::update(0.3, 0.3, 1.0, 0.9, 0.5, 7.0);
        assert_eq!(a.to_bits(), b.to_bits());
    }
}
