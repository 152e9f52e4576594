#![cfg(not(target_arch = "wasm32"))]
//! The crate's rooms import one way only: every `crate::<room>` path in a room's code (a `use`, a
//! `use crate::{a, b}` group, a full path in an expression, a `super::super` escape, a re-export
//! of `lib.rs` such as `crate::Config`) names a room below it in [`ROOMS`]. Paths inside comments
//! and strings do not count (a doc link may point anywhere), nor do unit tests (`tests.rs`,
//! `*_tests.rs` and `#[cfg(test)]` modules), which check a room from outside.

use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};

/// The crate's top-level modules, lowest first: a room may import only the rooms before it. The
/// leaves share a rank and import nothing of the crate.
const ROOMS: [(&str, u8); 10] = [
    ("error", 0),
    ("fmt", 0),
    ("math", 0),
    ("task", 1),
    ("learn", 2),
    ("config", 3),
    ("run", 4),
    ("inspect", 5),
    ("study", 6),
    ("web", 7),
];

fn src() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src")
}

fn rank(room: &str) -> Option<u8> {
    ROOMS.iter().find(|(r, _)| *r == room).map(|&(_, k)| k)
}

/// `text` with every comment, string and character literal blanked out (newlines kept, so line
/// numbers stay right).
fn code_only(text: &str) -> String {
    let c: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let blank = |out: &mut String, ch: char| out.push(if ch == '\n' { '\n' } else { ' ' });
    let mut i = 0;
    while i < c.len() {
        let next = c.get(i + 1).copied();
        if c[i] == '/' && next == Some('/') {
            while i < c.len() && c[i] != '\n' {
                blank(&mut out, c[i]);
                i += 1;
            }
        } else if c[i] == '/' && next == Some('*') {
            let mut depth = 0;
            while i < c.len() {
                if c[i] == '/' && c.get(i + 1) == Some(&'*') {
                    depth += 1;
                    out.push_str("  ");
                    i += 2;
                } else if c[i] == '*' && c.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    out.push_str("  ");
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    blank(&mut out, c[i]);
                    i += 1;
                }
            }
        } else if c[i] == 'r'
            && matches!(next, Some('"') | Some('#'))
            && (i == 0 || !(c[i - 1].is_alphanumeric() || c[i - 1] == '_'))
        {
            // A raw string r"…" or r#"…"#.
            let mut j = i + 1;
            while c.get(j) == Some(&'#') {
                j += 1;
            }
            if c.get(j) != Some(&'"') {
                out.push(c[i]);
                i += 1;
                continue;
            }
            let hashes = j - i - 1;
            let close: String = std::iter::once('"')
                .chain("#".repeat(hashes).chars())
                .collect();
            let rest: String = c[j + 1..].iter().collect();
            let end = j
                + 1
                + rest.find(&close).map_or(rest.chars().count(), |b| {
                    rest[..b].chars().count() + close.len()
                });
            for &ch in &c[i..end.min(c.len())] {
                blank(&mut out, ch);
            }
            i = end;
        } else if c[i] == '"' {
            blank(&mut out, c[i]);
            i += 1;
            while i < c.len() && c[i] != '"' {
                if c[i] == '\\' {
                    blank(&mut out, c[i]);
                    i += 1;
                }
                if i < c.len() {
                    blank(&mut out, c[i]);
                    i += 1;
                }
            }
            if i < c.len() {
                blank(&mut out, c[i]);
                i += 1;
            }
        } else if c[i] == '\'' {
            // A character literal ('x', '\n', '\u{7f}'); otherwise a lifetime.
            let end = if next == Some('\\') {
                (i + 2..c.len()).find(|&j| c[j] == '\'').map(|j| j + 1)
            } else if c.get(i + 2) == Some(&'\'') {
                Some(i + 3)
            } else {
                None
            };
            match end {
                Some(end) => {
                    for &ch in &c[i..end] {
                        blank(&mut out, ch);
                    }
                    i = end;
                }
                None => {
                    out.push(c[i]);
                    i += 1;
                }
            }
        } else {
            out.push(c[i]);
            i += 1;
        }
    }
    out
}

/// `code` without its `#[cfg(test)]` items (a `mod tests { … }` or a `mod tests;`), blanked.
fn without_tests(code: &str) -> String {
    let mut lines: Vec<String> = code.lines().map(str::to_owned).collect();
    let mut i = 0;
    while i < lines.len() {
        if lines[i].trim() != "#[cfg(test)]" {
            i += 1;
            continue;
        }
        let mut j = i;
        let mut depth = 0i32;
        let mut opened = false;
        while j < lines.len() {
            let line = lines[j].clone();
            depth += line.matches('{').count() as i32 - line.matches('}').count() as i32;
            opened |= line.contains('{');
            let item_ends = (opened && depth == 0) || (!opened && line.trim_end().ends_with(';'));
            lines[j].clear();
            j += 1;
            if item_ends {
                break;
            }
        }
        i = j;
    }
    lines.join("\n")
}

/// Every `.rs` file under `dir`.
fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The module path of a file, from the crate root: `run/learner/mod.rs` is `[run, learner]`.
fn module_path(file: &Path) -> Vec<String> {
    let rel = file.strip_prefix(src()).unwrap();
    let mut parts: Vec<String> = rel
        .iter()
        .map(|p| p.to_string_lossy().trim_end_matches(".rs").to_owned())
        .collect();
    if parts.last().is_some_and(|p| p == "mod") {
        parts.pop();
    }
    parts
}

/// The names `lib.rs` re-exports (`pub use run::report::{SweepReport, TrainReport}`), each with
/// the room it comes from.
fn reexports() -> BTreeMap<String, String> {
    let lib = code_only(&fs::read_to_string(src().join("lib.rs")).unwrap());
    let mut names = BTreeMap::new();
    for stmt in lib.split(';') {
        let Some(path) = stmt.trim().strip_prefix("pub use ") else {
            continue;
        };
        let room = path.split("::").next().unwrap().trim().to_owned();
        let tail = path.rsplit("::").next().unwrap();
        for name in tail.trim_matches(|c| c == '{' || c == '}').split(',') {
            names.insert(name.trim().to_owned(), room.clone());
        }
    }
    names
}

/// The first segment of each path a `crate::` at `rest` names: `config` for `config::Config`,
/// `run` and `task` for `{run::x, task::y}`.
fn first_segments(rest: &str) -> Vec<String> {
    let rest = rest.trim_start();
    if let Some(group) = rest.strip_prefix('{') {
        let mut depth = 0;
        let mut item = String::new();
        let mut firsts = Vec::new();
        for ch in group.chars() {
            match ch {
                '{' => depth += 1,
                '}' if depth == 0 => break,
                '}' => depth -= 1,
                ',' if depth == 0 => {
                    firsts.extend(first_segments(&item));
                    item.clear();
                    continue;
                }
                _ => {}
            }
            item.push(ch);
        }
        firsts.extend(first_segments(&item));
        return firsts;
    }
    let ident: String = rest
        .chars()
        .take_while(|c| c.is_alphanumeric() || *c == '_')
        .collect();
    if ident.is_empty() {
        vec![]
    } else {
        vec![ident]
    }
}

/// The rooms `code` (of the file at module path `at`) reaches, each with its line.
fn reached(
    code: &str,
    at: &[String],
    reexports: &BTreeMap<String, String>,
) -> Vec<(usize, String)> {
    let mut found = Vec::new();
    for (n, line) in code.lines().enumerate() {
        for (pos, _) in line.match_indices("crate::") {
            for name in first_segments(&line[pos + "crate::".len()..]) {
                let room = reexports.get(&name).cloned().unwrap_or(name);
                found.push((n + 1, room));
            }
        }
        // `super::super::x` from deep enough reaches the crate root, then `x`.
        for (pos, _) in line.match_indices("super::") {
            if pos >= 2 && &line[pos - 2..pos] == "::" {
                continue;
            }
            let mut rest = &line[pos..];
            let mut ups = 0;
            while let Some(r) = rest.strip_prefix("super::") {
                ups += 1;
                rest = r;
            }
            if ups >= at.len() {
                for name in first_segments(rest) {
                    let room = reexports.get(&name).cloned().unwrap_or(name);
                    found.push((n + 1, room));
                }
            }
        }
    }
    found
}

/// Every import of a room not below the importing one, as `file:line: a imports b`.
fn violations() -> Vec<String> {
    let reexports = reexports();
    let mut files = Vec::new();
    rust_files(&src(), &mut files);
    let mut bad = Vec::new();
    for file in files {
        let at = module_path(&file);
        let room = at[0].clone();
        if room == "lib" || room == "bin" {
            continue;
        }
        let name = file.file_name().unwrap().to_string_lossy();
        if name == "tests.rs" || name.ends_with("_tests.rs") {
            continue;
        }
        let own = rank(&room).unwrap_or_else(|| panic!("{room}: not in ROOMS"));
        let code = without_tests(&code_only(&fs::read_to_string(&file).unwrap()));
        for (line, used) in reached(&code, &at, &reexports) {
            if used == room {
                continue;
            }
            let shown = file.strip_prefix(src()).unwrap().display();
            match rank(&used) {
                Some(k) if k < own => {}
                Some(_) => bad.push(format!("src/{shown}:{line}: {room} imports {used}")),
                None => bad.push(format!("src/{shown}:{line}: {used} is not a room")),
            }
        }
    }
    bad
}

#[test]
fn lib_declares_exactly_the_rooms() {
    let lib = code_only(&fs::read_to_string(src().join("lib.rs")).unwrap());
    let mut declared: Vec<&str> = lib
        .lines()
        .filter_map(|l| {
            let l = l.trim().strip_prefix("pub ").unwrap_or(l.trim());
            l.strip_prefix("mod ")?.strip_suffix(';')
        })
        .collect();
    declared.sort_unstable();
    let mut rooms: Vec<&str> = ROOMS.iter().map(|&(r, _)| r).collect();
    rooms.sort_unstable();
    assert_eq!(
        declared, rooms,
        "a new top-level module needs its place in ROOMS"
    );
}

#[test]
fn every_room_imports_only_rooms_below_it() {
    let bad = violations();
    assert!(
        bad.is_empty(),
        "imports against the rooms' order:\n{}",
        bad.join("\n")
    );
}

#[test]
fn the_scan_sees_groups_escapes_and_reexports() {
    let re = reexports();
    assert_eq!(re.get("Experiment").map(String::as_str), Some("run"));
    assert_eq!(re.get("Config").map(String::as_str), Some("config"));
    let at = ["run".to_owned(), "learner".to_owned(), "fast".to_owned()];
    let code = code_only(
        "use crate::{config::Config, study::{sweep, paper}};\n\
         // crate::web in a comment\n\
         let s = \"crate::web\";\n\
         let d = super::super::super::inspect::x;\n\
         let e = crate::Experiment::new;\n\
         #[cfg(test)]\nmod tests {\n    use crate::web;\n}\n",
    );
    let rooms: Vec<String> = reached(&without_tests(&code), &at, &re)
        .into_iter()
        .map(|(_, r)| r)
        .collect();
    assert_eq!(rooms, ["config", "study", "inspect", "run"]);
}
