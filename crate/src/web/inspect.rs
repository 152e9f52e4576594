//! The inspector's bindings ([`crate::inspect`]): one run stepped move by move, and a Q-table
//! file saved and loaded. Records, rows and tours reach JavaScript as plain objects; the file
//! is the core's text, byte for byte what `qsd train --save-q` writes.

use super::{config_error, config_from, to_js};
use crate::error::ConfigError;
use crate::inspect::{self, LoadedAgent};
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// A whole number from 0 from JavaScript (a run, a number of episodes), else a typed error
/// naming `field`: "must be a whole {what} from 0".
fn whole(value: f64, field: &'static str, what: &str) -> Result<u64, JsValue> {
    if value.fract() == 0.0 && (0.0..=f64::from(u32::MAX)).contains(&value) {
        Ok(value as u64)
    } else {
        Err(config_error(ConfigError::range(
            field,
            format!("a whole {what} from 0"),
            value,
        )))
    }
}

/// A run index from JavaScript, else a typed `run` error.
fn run_index(run: f64) -> Result<u64, JsValue> {
    whole(run, "run", "run number")
}

/// An arm cell from JavaScript (`null` or `undefined`: not moved yet).
fn arm_cell(arm: Option<u32>) -> Option<usize> {
    arm.map(|g| g as usize)
}

/// A finished episode as JavaScript sees it.
#[derive(Serialize)]
struct EpisodeOut {
    terminated: bool,
    steps: u32,
    reward: f64,
    distance: f64,
}

/// One run of an experiment trained one move at a time (see [`inspect::Inspector`]).
#[wasm_bindgen]
pub struct Inspector {
    inner: inspect::Inspector,
}

#[wasm_bindgen]
impl Inspector {
    /// Run `run` (0-based) of `config`, before its first move; a bad config or run throws
    /// `{field, allowed, got, message}`.
    #[wasm_bindgen(constructor)]
    pub fn new(config: JsValue, run: f64) -> Result<Inspector, JsValue> {
        let inner = inspect::Inspector::new(config_from(config)?, run_index(run)?);
        Ok(Inspector {
            inner: inner.map_err(config_error)?,
        })
    }

    /// The next move's record, or `null` once the run is trained.
    pub fn step_move(&mut self) -> Result<JsValue, JsValue> {
        to_js(&self.inner.step_move())
    }

    /// Takes back the latest move and returns its record, or `null` when none is left.
    pub fn back(&mut self) -> Result<JsValue, JsValue> {
        to_js(&self.inner.back())
    }

    /// Moves to the end of the episode: `{terminated, steps, reward, distance}`, or `null`.
    pub fn step_episode(&mut self) -> Result<JsValue, JsValue> {
        let ep = self.inner.step_episode().map(|e| EpisodeOut {
            terminated: e.terminated,
            steps: e.steps,
            reward: e.reward,
            distance: e.distance,
        });
        to_js(&ep)
    }

    /// Trains the rest of the run.
    pub fn finish(&mut self) {
        self.inner.finish();
    }

    /// The latest `limit` records (at most [`inspect::HISTORY`]), oldest first.
    pub fn records(&self, limit: usize) -> Result<JsValue, JsValue> {
        let all: Vec<_> = self.inner.records().collect();
        to_js(&all[all.len().saturating_sub(limit)..])
    }

    /// `{run, episode, step, episodes, moves, undoable, finished, state, arm}`.
    pub fn position(&self) -> Result<JsValue, JsValue> {
        to_js(&self.inner.position())
    }

    /// `Q(S, ·)` of `state` (one character per cell, G1 first: `1`, `0`, `-`) with the arm
    /// over `arm` (`null`: not moved yet; only `aware` tells them apart), as an array.
    pub fn row(&self, state: &str, arm: Option<u32>) -> Result<JsValue, JsValue> {
        to_js(&self.inner.row(state, arm_cell(arm)).map_err(config_error)?)
    }

    /// The greedy tour of the table now: `{sequence, ties, distance, steps, terminated}`.
    pub fn greedy_tour(&self) -> Result<JsValue, JsValue> {
        to_js(&self.inner.greedy_tour())
    }

    /// The Q-table file of the run as it is now: what `qsd train --save-q` writes, byte for
    /// byte, for a finished run.
    pub fn save_q(&self) -> String {
        self.inner.q_file().to_text()
    }
}

/// A Q-table loaded from a file (see [`inspect::qfile`]).
#[wasm_bindgen]
pub struct LoadedQ {
    inner: LoadedAgent,
}

/// Reads a Q-table file's text; one that is not ours or does not fit its layout throws
/// `{field: "q", message}` saying what differs and where. The core's rules, as the CLI's
/// `play --q` applies them ([`inspect::qfile::parse`]), so the page refuses exactly the files
/// the CLI refuses: the text is checked first ([`inspect::qfile::precheck`]: a key given twice,
/// `"version": 1.0`, a byte-order mark, nesting deeper than a file of ours), then JavaScript's
/// own `JSON.parse` reads it (correctly rounded, as serde_json's `float_roundtrip` natively),
/// so the wasm build carries no JSON parser, and the core judges the document
/// ([`inspect::qfile::load`]), a refusal naming the field it is about. A file is best handed
/// over as bytes ([`load_q_bytes`]): text decoded by the browser has lost a UTF-8 byte-order
/// mark, and a UTF-16 file decoded as such looks like a good one.
#[wasm_bindgen]
pub fn load_q(text: &str) -> Result<LoadedQ, JsValue> {
    Ok(LoadedQ {
        inner: read_q(text).map_err(config_error)?,
    })
}

/// [`load_q`] of a file's bytes (`new Uint8Array(await file.arrayBuffer())`), checked before
/// any decoding: at most [`inspect::qfile::MAX_TEXT_BYTES`] (check `file.size` first, so a huge
/// file is never read), and UTF-8 (a UTF-16 file is refused as such).
#[wasm_bindgen]
pub fn load_q_bytes(bytes: &[u8]) -> Result<LoadedQ, JsValue> {
    let text = inspect::qfile::text_of(bytes).map_err(config_error)?;
    load_q(text)
}

/// The page's reading of a Q-table file: the core's checks of the text, `JSON.parse`, then
/// the document as a header and as a file, each error with the path of the field it is about
/// (`config.alpha: invalid type: null, expected f64`).
fn read_q(text: &str) -> Result<LoadedAgent, ConfigError> {
    inspect::qfile::precheck(text)?;
    let doc = js_sys::JSON::parse(text)
        .map_err(|e| inspect::qfile::not_json(String::from(js_sys::Error::from(e).message())))?;
    fn read<T: serde::de::DeserializeOwned>(doc: &JsValue) -> Result<T, String> {
        serde_path_to_error::deserialize(serde_wasm_bindgen::Deserializer::from(doc.clone()))
            .map_err(|e| {
                let path = e.path().to_string();
                let reason = crate::fmt::excerpt(&e.inner().to_string());
                if path == "." {
                    reason
                } else {
                    format!("{}: {reason}", crate::fmt::excerpt(&path))
                }
            })
    }
    inspect::qfile::load(read(&doc), || read(&doc))
}

/// The most bytes a Q-table file may have ([`inspect::qfile::MAX_TEXT_BYTES`]), for the page
/// to check `file.size` against before reading a file.
#[wasm_bindgen]
pub fn q_file_max_bytes() -> f64 {
    inspect::qfile::MAX_TEXT_BYTES as f64
}

#[wasm_bindgen]
impl LoadedQ {
    /// The configuration the table was trained under.
    pub fn config(&self) -> Result<JsValue, JsValue> {
        to_js(self.inner.checked().config())
    }

    /// `Q(S, ·)`, as [`Inspector::row`].
    pub fn row(&self, state: &str, arm: Option<u32>) -> Result<JsValue, JsValue> {
        to_js(&self.inner.row(state, arm_cell(arm)).map_err(config_error)?)
    }

    /// The start state of its layout, every free cell unclean (`0`, `-` on objects), written
    /// as the records write states ([`crate::inspect::state_text`] of state 0).
    pub fn start_state(&self) -> String {
        crate::inspect::state_text(self.inner.checked().layout(), 0)
    }

    /// What `qsd play --format json` prints: `{config, run, episodes_trained, tour,
    /// optimal_tour_length, gap}`.
    pub fn play(&self) -> Result<JsValue, JsValue> {
        to_js(&self.inner.play())
    }

    /// The file's text as this build writes it (equal to the text read, for one of ours).
    pub fn save_q(&self) -> String {
        self.inner.file().to_text()
    }
}

/// "Be the arm" ([`inspect::play`]): `cells` (0-based) played in order on `config`'s table,
/// scored as the learner's episodes are; a bad config or cell throws `{field, …, message}`.
#[wasm_bindgen]
pub fn play_moves(config: JsValue, cells: Vec<u32>) -> Result<JsValue, JsValue> {
    let experiment = crate::Experiment::new(config_from(config)?);
    let cells: Vec<usize> = cells.into_iter().map(|g| g as usize).collect();
    to_js(&inspect::play(&experiment, &cells).map_err(config_error)?)
}

/// Learning spreads ([`inspect::spread`]): run `run` (0-based) of `config` trained again to
/// the end of episode `episode` (0 to `episodes`), as `{run, episode, episodes, moves, start,
/// arm, row, greedy, states, seen, levels}`: `Q(start state, ·)`, the greedy tour, and how
/// often each state was visited, by number of clean cells. A bad config, run or episode
/// throws `{field, …, message}`.
#[wasm_bindgen]
pub fn learning_spread(config: JsValue, run: f64, episode: f64) -> Result<JsValue, JsValue> {
    let checked = config_from(config)?;
    let episode = whole(episode, "episode", "number of episodes")? as usize;
    let spread = inspect::spread(checked, run_index(run)?, episode);
    to_js(&spread.map_err(config_error)?)
}
