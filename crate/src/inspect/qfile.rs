//! The Q-table file: one run's learned table as JSON, written by `qsd train --save-q` and by
//! the page, read by `qsd play --q` and the page. One serialiser and one parser, here, so the
//! two front doors write the same bytes and refuse the same files.
//!
//! ```text
//! {"format": "qsd-q-table", "version": 1, "config": {…every parameter…}, "run": 0,
//!  "episodes_trained": 100, "moves": 912,
//!  "rows": [{"state": "0000-0000", "q": [0.29, …one value per cell…]}, …]}
//! ```
//!
//! `rows` lists every visited row (one a move has left from), in table order: by state, free
//! cell `i` being bit `i`, then by arm. `state` is [`super::state`]'s text, G1 first: `1`
//! clean, `0` not clean, `-` object. For `aware`, each row also has `arm`: the cell the arm is
//! over, or `"start"` (not moved yet). Unlisted rows are zero, as in a fresh table.

use super::loose::Loose;
use super::state::{parse_state, state_text};
use super::strict;
use super::GreedyTour;
use crate::config::{Checked, Config};
use crate::error::ConfigError;
use crate::learn::rng::RunRng;
use crate::run::learner::rivals::dense_row;
use crate::run::learner::{greedy_table, Model};
use serde::{Deserialize, Serialize};
use std::fmt::Display;

/// The `format` of a Q-table file.
pub const FORMAT: &str = "qsd-q-table";
/// The `version` this build writes and reads.
pub const VERSION: u64 = 1;

/// The field every file problem is reported under (the CLI's `--q`).
const FIELD: &str = "q";

/// A Q-table file, as written.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct QFile {
    /// Always [`FORMAT`].
    pub format: String,
    /// Always [`VERSION`].
    pub version: u64,
    /// The experiment the run belongs to, every parameter.
    pub config: Config,
    /// The run (0-based), seeded by `(seed, run)`.
    pub run: u64,
    /// Episodes learned from when the file was written.
    pub episodes_trained: usize,
    /// Moves taken when the file was written.
    pub moves: u64,
    /// The visited rows, in table order.
    pub rows: Vec<QRow>,
}

/// One visited row of a Q-table file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct QRow {
    /// The state, G1 first.
    pub state: String,
    /// `aware` only: the arm's cell, or `"start"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub arm: Option<Loose>,
    /// `Q(state, ·)`, one value per cell.
    pub q: Vec<f32>,
}

impl QFile {
    /// The file of a dense table with `positions` arm positions per state.
    pub(crate) fn from_table(
        checked: &Checked,
        run: u64,
        episodes_trained: usize,
        moves: u64,
        q: &[f32],
        visited: &[bool],
        positions: usize,
    ) -> QFile {
        let layout = checked.layout();
        let n = layout.cells();
        let rows = visited
            .iter()
            .enumerate()
            .filter(|(_, &v)| v)
            .map(|(row, _)| {
                let (state, pos) = (row / positions, row % positions);
                QRow {
                    state: state_text(layout, state as u32),
                    arm: (positions > 1).then(|| match pos {
                        p if p == n => Loose::Text("start".into()),
                        p => Loose::Whole(p as u64),
                    }),
                    q: q[row * n..][..n].to_vec(),
                }
            })
            .collect();
        QFile {
            format: FORMAT.into(),
            version: VERSION,
            config: checked.config().clone(),
            run,
            episodes_trained,
            moves,
            rows,
        }
    }

    /// The file's bytes: pretty JSON, as the reports are written, and a final newline. The CLI
    /// writes exactly this, and the page saves exactly this.
    pub fn to_text(&self) -> String {
        crate::run::report::to_json(self) + "\n"
    }
}

/// A learned table loaded from a file: its values and its greedy policy.
#[derive(Debug, Clone)]
pub struct LoadedAgent {
    file: QFile,
    checked: Checked,
    model: Model,
    q: Vec<f32>,
    positions: usize,
}

fn refuse(reason: impl Into<String>) -> ConfigError {
    ConfigError::malformed(FIELD, reason)
}

/// What identifies a Q-table file, read before the rest (any JSON object has one).
#[derive(Debug, Clone, Deserialize)]
pub struct Header {
    #[serde(default)]
    format: Option<Loose>,
    #[serde(default)]
    version: Option<Loose>,
}

/// The refusal of a text that is not JSON at all (`reason`: the parser's).
pub fn not_json(reason: impl Display) -> ConfigError {
    refuse(format!(
        "not JSON ({reason}); a Q-table file is what qsd train --save-q writes"
    ))
}

/// The most bytes a Q-table file may have, checked before any parsing. The largest table the
/// lab allows ([`crate::task::layout::MAX_Q_TABLE_BYTES`]: 8 Mi values) is at most 25 bytes a value
/// as pretty JSON (8 spaces, up to 15 characters, `,` and a newline) plus under 2 bytes a value
/// of row overhead: about 230 MB.
pub const MAX_TEXT_BYTES: usize = 256 << 20;

/// The refusal of a file of `bytes` bytes (at least: a bounded read stops one past the limit)
/// over [`MAX_TEXT_BYTES`], before any parsing.
pub fn too_large(bytes: u64) -> ConfigError {
    let limit = MAX_TEXT_BYTES as u64;
    ConfigError::TooLarge {
        field: FIELD,
        bytes,
        limit,
        reason: format!(
            "the file is larger than {}, more than the Q-table file of the largest table the lab allows can be",
            crate::task::layout::human_bytes(limit)
        ),
    }
}

/// [`parse`] of a file's bytes, which must be UTF-8 text: a UTF-16 file (with or without its
/// byte-order mark) or any other bytes are refused as such, before any parsing.
pub fn parse_bytes(bytes: &[u8]) -> Result<LoadedAgent, ConfigError> {
    parse(text_of(bytes)?)
}

/// A file's bytes as the text [`parse`] reads: at most [`MAX_TEXT_BYTES`], UTF-8 (a UTF-16
/// file, with or without its byte-order mark, or any other bytes are refused as such).
pub fn text_of(bytes: &[u8]) -> Result<&str, ConfigError> {
    if bytes.len() > MAX_TEXT_BYTES {
        return Err(too_large(bytes.len() as u64));
    }
    let utf16 = bytes.starts_with(&[0xFF, 0xFE]) || bytes.starts_with(&[0xFE, 0xFF]);
    if utf16 || bytes.iter().take(64).any(|&b| b == 0) {
        return Err(refuse(
            "the file is UTF-16 text (or binary); a Q-table file is UTF-8, as qsd train --save-q writes it",
        ));
    }
    let text = std::str::from_utf8(bytes).map_err(|e| {
        refuse(format!(
            "the file is not UTF-8 text (byte {} is not); a Q-table file is UTF-8, as qsd train --save-q writes it",
            e.valid_up_to()
        ))
    })?;
    Ok(text)
}

/// serde_json's error as a refusal's reason: with the place it stopped at (`config.alpha:
/// invalid type: null, expected f64`), made safe to print.
fn placed(text: &str, e: &serde_json::Error) -> String {
    let place = strict::place_at(text, strict::offset_of(text, e.line(), e.column()));
    // serde_json appends " at line L column C"; the place says it better.
    let msg = e.to_string();
    let msg = msg
        .rsplit_once(" at line ")
        .map_or(msg.as_str(), |(m, _)| m);
    let msg = crate::fmt::parser_message(msg);
    if place.is_empty() {
        msg
    } else {
        format!("{place}: {msg}")
    }
}

/// Reads a Q-table file, refusing (as `q: …`, one line, naming the place in the file) a text
/// over [`MAX_TEXT_BYTES`], one [`strict`] refuses, one that is not one of ours, or one whose
/// rows do not fit its own configuration's layout, saying what differs. The CLI's `play --q`
/// and the page's loader both read files through here.
pub fn parse(text: &str) -> Result<LoadedAgent, ConfigError> {
    precheck(text)?;
    // The header first (any JSON object has one); the rest only once it says the file is ours.
    let header = match serde_json::from_str::<Header>(text) {
        Err(e) if e.is_syntax() || e.is_eof() => return Err(not_json(placed(text, &e))),
        header => header.map_err(|e| placed(text, &e)),
    };
    load(header, || {
        serde_json::from_str::<QFile>(text).map_err(|e| placed(text, &e))
    })
}

/// What [`parse`] checks of the text before any JSON parser reads it: its size, and the
/// [`strict`] rules (no byte-order mark, no key twice, whole fields written whole, no huge
/// integers, a bounded nesting). The page's reading (JavaScript's `JSON.parse`, then
/// [`load`]) starts with it too, so both refuse the same files.
pub fn precheck(text: &str) -> Result<(), ConfigError> {
    if text.len() > MAX_TEXT_BYTES {
        return Err(too_large(text.len() as u64));
    }
    strict::check(text).map_err(|p| refuse(p.to_string()))
}

/// The judging half of [`parse`], for a document already deserialized: `header` and `file` are
/// the same document read as a [`Header`] and as a [`QFile`]; the file is only read once the
/// header says it is one of ours. Prefer [`parse`]: only it sees the text, so only it refuses
/// what [`strict`] refuses (a key given twice, `"version": 1.0`, a byte-order mark).
pub fn load<E: Display>(
    header: Result<Header, E>,
    file: impl FnOnce() -> Result<QFile, E>,
) -> Result<LoadedAgent, ConfigError> {
    let header = header.map_err(|e| {
        refuse(format!(
            "not a Q-SD Lab Q-table file ({e}; expected an object with \"format\": {FORMAT:?})"
        ))
    })?;
    match header.format {
        Some(Loose::Text(f)) if f == FORMAT => {}
        Some(other) => {
            return Err(refuse(format!(
                "not a Q-SD Lab Q-table file (its \"format\" is {other}, not {FORMAT:?})"
            )))
        }
        None => {
            return Err(refuse(format!(
                "not a Q-SD Lab Q-table file (it has no \"format\": {FORMAT:?})"
            )))
        }
    }
    match header.version {
        Some(Loose::Whole(VERSION)) => {}
        v => {
            return Err(refuse(format!(
                "version {} of the Q-table format is not one this qsd reads (it reads {VERSION})",
                v.map_or("missing".into(), |v| v.to_string())
            )))
        }
    }
    let file = file().map_err(|e| refuse(format!("{e}")))?;
    if let Some(name) = &file.config.preset {
        crate::config::presets::Preset::parse(name).map_err(|_| {
            refuse(format!(
                "config.preset: {} is not a preset; allowed: {}, or null",
                crate::fmt::quoted(name),
                crate::config::presets::Preset::ALL
                    .map(|p| p.name())
                    .join(", ")
            ))
        })?;
    }
    let checked = file
        .config
        .clone()
        .check()
        .map_err(|e| refuse(format!("config: {e}")))?;
    super::check_run(&checked, file.run).map_err(|e| refuse(format!("{e}")))?;
    let episodes = checked.config().episodes as usize;
    if file.episodes_trained > episodes {
        return Err(refuse(format!(
            "episodes_trained is {}, more than the config's {episodes} episodes",
            file.episodes_trained
        )));
    }
    let model = Model::new(&checked);
    let layout = checked.layout();
    let n = layout.cells();
    let positions = crate::run::learner::rivals::positions(&model);
    let mut q = vec![0.0f32; layout.states() * positions * n];
    let mut seen = vec![false; layout.states() * positions];
    for (i, row) in file.rows.iter().enumerate() {
        let at = |what: &str| format!("rows[{i}].{what}");
        let bits = parse_state(layout, &row.state, FIELD)
            .map_err(|e| refuse(format!("{}: {}", at("state"), reason(&e))))?;
        let pos = match (&row.arm, positions > 1) {
            (None, false) => 0,
            (Some(_), false) => {
                return Err(refuse(format!(
                    "{}: only an aware table keeps the arm's cell, this one is {}",
                    at("arm"),
                    checked.config().algorithm.name()
                )))
            }
            (None, true) => {
                return Err(refuse(format!(
                    "{}: missing; an aware table gives each row's arm cell (0 to {}) or \"start\"",
                    at("arm"),
                    n - 1
                )))
            }
            (Some(Loose::Text(s)), true) if s == "start" => n,
            (Some(v), true) => match v {
                Loose::Whole(g) if (*g as usize) < n => *g as usize,
                _ => {
                    return Err(refuse(format!(
                        "{}: {v} is not a cell 0 to {} of the {} grid or \"start\"",
                        at("arm"),
                        n - 1,
                        layout.grid_text()
                    )))
                }
            },
        };
        if row.q.len() != n {
            return Err(refuse(format!(
                "{}: {} values; the {} grid has {n} cells",
                at("q"),
                row.q.len(),
                layout.grid_text()
            )));
        }
        if let Some(v) = row.q.iter().find(|v| !v.is_finite()) {
            return Err(refuse(format!("{}: {v} is not a finite f32", at("q"))));
        }
        let index = dense_row(bits, pos, positions);
        if std::mem::replace(&mut seen[index], true) {
            return Err(refuse(format!("{}: this row is listed twice", at("state"))));
        }
        q[index * n..][..n].copy_from_slice(&row.q);
    }
    Ok(LoadedAgent {
        file,
        checked,
        model,
        q,
        positions,
    })
}

/// A state error's reason without its field (the file's own path replaces it).
fn reason(e: &ConfigError) -> String {
    let text = e.to_string();
    text.strip_prefix(&format!("{}: ", e.field()))
        .unwrap_or(&text)
        .to_string()
}

/// The result of `qsd play`: a loaded Q-table's greedy tour.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PlayReport {
    /// The configuration the table was trained under.
    pub config: Config,
    /// The run (0-based).
    pub run: u64,
    /// Episodes the table had learned from.
    pub episodes_trained: usize,
    /// The greedy tour (ε = 0) of the table.
    pub tour: GreedyTour,
    /// The shortest cleaning tour's length ([`crate::task::optimum`]).
    pub optimal_tour_length: f64,
    /// How much further the tour moves than the shortest (0.31: 31% further); `null` when it
    /// did not clean every free cell.
    pub gap: Option<f64>,
}

impl LoadedAgent {
    /// The file as read.
    pub fn file(&self) -> &QFile {
        &self.file
    }

    /// The file's configuration, validated.
    pub fn checked(&self) -> &Checked {
        &self.checked
    }

    /// The dense table, row-major by (state, arm position).
    pub fn q_table(&self) -> &[f32] {
        &self.q
    }

    /// `Q(S, ·)` of `state` with the arm over `arm` (`None`: not moved yet), as
    /// [`super::Inspector::row`].
    pub fn row(&self, state: &str, arm: Option<usize>) -> Result<Vec<f32>, ConfigError> {
        let layout = self.checked.layout();
        let bits = parse_state(layout, state, "state")?;
        super::state::check_arm(layout, arm, "arm")?;
        let n = layout.cells();
        let row = dense_row(bits, arm.unwrap_or(n), self.positions);
        Ok(self.q[row * n..][..n].to_vec())
    }

    /// What `qsd play` prints: [`Self::greedy_tour`] against the shortest tour.
    pub fn play(&self) -> PlayReport {
        let c = self.checked.config();
        let optimal =
            crate::task::optimum::shortest_tour(self.checked.layout(), c.distance, c.start.cell())
                .optimal_tour_length;
        let tour = self.greedy_tour();
        PlayReport {
            config: c.clone(),
            run: self.file.run,
            episodes_trained: self.file.episodes_trained,
            gap: (tour.terminated && optimal > 0.0).then(|| tour.distance / optimal - 1.0),
            tour,
            optimal_tour_length: optimal,
        }
    }

    /// The greedy tour of the loaded table. The file holds no generator state, so ties (every
    /// unlisted row is all ties) are broken by a fresh generator seeded by `(seed, run)`: a
    /// file always plays the same tour, which may differ from training's greedy evaluation
    /// where that met a tie.
    pub fn greedy_tour(&self) -> GreedyTour {
        let mut rng = RunRng::for_run(self.checked.config().seed, self.file.run);
        GreedyTour::new(greedy_table(&self.model, &self.q, self.positions, &mut rng))
    }
}
