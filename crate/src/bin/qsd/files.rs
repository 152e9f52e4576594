//! Files the user names: read with a limit ([`read_bounded`]: `play --q`, `effect`), and
//! written the way the file system expects (`--save-q`, `figures`):
//!
//! - a regular file, or a path where none exists yet, is replaced atomically: the bytes go to
//!   a temporary file with a name no other run shares (`.NAME.qsd-partial-PID-RANDOM`, in the
//!   same directory, so the rename never crosses file systems), are synced, and the temporary
//!   is renamed over the file; a reader sees the old file or the new one, never half, and
//!   concurrent runs saving to one path never collide (the last rename wins, whole);
//! - a symlink is followed: its target is the file replaced, the link stays;
//! - a device (`/dev/null`), a FIFO, a socket, a terminal or `-` (stdout) is written directly,
//!   never replaced by a regular file.
//!
//! The temporary is created when the command starts, so that a place that cannot be written
//! is refused before any training, and it is removed on failure or when SIGINT, SIGTERM or
//! SIGHUP ends the command ([`crate::signals`]).

use crate::signals;
use std::fs::{File, OpenOptions};
use std::hash::{BuildHasher, RandomState};
use std::io::{self, Write};
use std::path::{Path, PathBuf};

/// How many symlinks are followed before the chain is called a loop (Linux's limit).
const MAX_LINKS: usize = 40;

/// A name part no other process (pid) and no other call in this one (a random 64-bit value,
/// from the standard library's per-process random hasher keys) uses.
pub fn unique() -> String {
    let random = RandomState::new().hash_one(std::time::SystemTime::now());
    format!("{}-{random:016x}", std::process::id())
}

/// Where the bytes go.
enum Sink {
    /// Stdout (`-`, `/dev/stdout`).
    Stdout,
    /// A device, FIFO or socket, opened when the bytes are ready (opening a FIFO waits for a
    /// reader, which must not hold up the training); `append` for one of this process's
    /// descriptors (`/dev/stderr` may be the shell's `2>>log`: added to, never overwritten).
    Direct { path: PathBuf, append: bool },
    /// A regular file replaced through its temporary.
    Replace(Temp),
}

/// A temporary file beside its target, removed unless [`Temp::commit`] renamed it into place.
struct Temp {
    target: PathBuf,
    path: PathBuf,
    file: Option<File>,
    _guard: signals::Guard,
}

impl Temp {
    /// Creates the temporary for `target` (a resolved path), with `target`'s permissions when
    /// it exists. The name is unique ([`unique`]) and created exclusively, so even a clash
    /// with another process's temporary is a retry, never a shared file.
    fn create(target: &Path) -> io::Result<Temp> {
        let name = target
            .file_name()
            .map_or_else(|| "qsd".into(), |n| n.to_string_lossy().into_owned());
        let mut tries = 0;
        let (path, file) = loop {
            let path = target.with_file_name(format!(".{name}.qsd-partial-{}", unique()));
            match OpenOptions::new().write(true).create_new(true).open(&path) {
                Ok(file) => break (path, file),
                Err(e) if e.kind() == io::ErrorKind::AlreadyExists && tries < 8 => tries += 1,
                Err(e) => {
                    let why = format!("cannot create the temporary file {} ({e})", path.display());
                    return Err(io::Error::new(e.kind(), why));
                }
            }
        };
        let guard = signals::remove_on_signal(&path);
        if let Ok(meta) = std::fs::metadata(target) {
            let _ = file.set_permissions(meta.permissions());
        }
        Ok(Temp {
            target: target.to_path_buf(),
            path,
            file: Some(file),
            _guard: guard,
        })
    }

    /// Writes `bytes`, syncs them, and renames the temporary over the target (then syncs the
    /// directory, so the rename survives a crash).
    fn commit(mut self, bytes: &[u8]) -> io::Result<()> {
        let mut file = self.file.take().expect("a temporary is committed once");
        file.write_all(bytes)?;
        file.sync_all()?;
        drop(file);
        std::fs::rename(&self.path, &self.target)?;
        if let Some(dir) = self.target.parent() {
            let dir = if dir.as_os_str().is_empty() {
                Path::new(".")
            } else {
                dir
            };
            if let Ok(d) = File::open(dir) {
                let _ = d.sync_all();
            }
        }
        self.path = PathBuf::new(); // renamed: nothing to remove
        Ok(())
    }
}

impl Drop for Temp {
    fn drop(&mut self) {
        if !self.path.as_os_str().is_empty() {
            let _ = std::fs::remove_file(&self.path);
        }
    }
}

/// Follows `path`'s symlinks to the file they end at (which need not exist yet), as `open`
/// would; a loop is an error.
fn resolve(path: &Path) -> io::Result<PathBuf> {
    let mut at = path.to_path_buf();
    for _ in 0..MAX_LINKS {
        match std::fs::symlink_metadata(&at) {
            Ok(m) if m.file_type().is_symlink() => {
                let to = std::fs::read_link(&at)?;
                at = match at.parent() {
                    Some(dir) if to.is_relative() => dir.join(to),
                    _ => to,
                };
            }
            _ => return Ok(at),
        }
    }
    Err(io::Error::other("too many levels of symbolic links"))
}

/// Whether `path` names this process's stdout.
fn is_stdout(path: &Path) -> bool {
    let names = ["-", "/dev/stdout", "/dev/fd/1", "/proc/self/fd/1"];
    names.iter().any(|n| path == Path::new(n))
}

/// Whether `path` names one of this process's open descriptors (`/dev/fd/N`, `/dev/stderr`):
/// written directly, whatever it is open on (a regular file there is the shell's redirect).
fn is_descriptor(path: &Path) -> bool {
    path.starts_with("/dev/fd")
        || path.starts_with("/proc/self/fd")
        || path == Path::new("/dev/stderr")
}

/// Reads at most `limit` bytes of `path`: `Ok(None)` when it holds more, found from a regular
/// file's size before reading, else (a device, a FIFO) by reading one byte past the limit, so
/// `/dev/zero` costs `limit` bytes, not all memory. A directory is an error.
pub fn read_bounded(path: &Path, limit: usize) -> io::Result<Option<Vec<u8>>> {
    use std::io::Read;
    let file = File::open(path)?;
    let meta = file.metadata()?;
    if meta.is_dir() {
        return Err(io::Error::new(
            io::ErrorKind::IsADirectory,
            "it is a directory",
        ));
    }
    if meta.is_file() && meta.len() > limit as u64 {
        return Ok(None);
    }
    let mut bytes = Vec::new();
    file.take(limit as u64 + 1).read_to_end(&mut bytes)?;
    Ok((bytes.len() <= limit).then_some(bytes))
}

/// A file to write once the command's work is done, prepared (and so checked) before it.
pub struct Pending {
    /// The path as the user gave it, for messages.
    shown: PathBuf,
    sink: Sink,
}

impl Pending {
    /// Prepares writing `path`: refuses a directory, a symlink loop or a place where no file
    /// can be created (the error says why and names the temporary if that is what failed).
    pub fn prepare(path: &Path) -> io::Result<Pending> {
        let shown = path.to_path_buf();
        if path.as_os_str().is_empty() {
            return Err(io::Error::new(
                io::ErrorKind::InvalidInput,
                "give a file name",
            ));
        }
        if is_stdout(path) {
            return Ok(Pending {
                shown,
                sink: Sink::Stdout,
            });
        }
        if is_descriptor(path) {
            let sink = Sink::Direct {
                path: shown.clone(),
                append: true,
            };
            return Ok(Pending { shown, sink });
        }
        let target = resolve(path)?;
        if is_stdout(&target) {
            return Ok(Pending {
                shown,
                sink: Sink::Stdout,
            });
        }
        if is_descriptor(&target) {
            let sink = Sink::Direct {
                path: target,
                append: true,
            };
            return Ok(Pending { shown, sink });
        }
        match std::fs::metadata(&target) {
            Ok(m) if m.is_dir() => Err(io::Error::new(
                io::ErrorKind::IsADirectory,
                "it is a directory",
            )),
            Ok(m) if !m.is_file() => Ok(Pending {
                shown,
                sink: Sink::Direct {
                    path: target,
                    append: false,
                },
            }),
            _ => {
                let sink = Sink::Replace(Temp::create(&target)?);
                Ok(Pending { shown, sink })
            }
        }
    }

    /// The path as given.
    pub fn shown(&self) -> &Path {
        &self.shown
    }

    /// Writes `bytes` to the place prepared: through the temporary, or directly.
    pub fn write(self, bytes: &[u8]) -> io::Result<()> {
        match self.sink {
            Sink::Stdout => {
                let mut out = io::stdout().lock();
                out.write_all(bytes)?;
                out.flush()
            }
            Sink::Direct { path, append } => {
                let mut f = OpenOptions::new().write(true).append(append).open(path)?;
                f.write_all(bytes)?;
                f.flush()
            }
            Sink::Replace(temp) => temp.commit(bytes),
        }
    }
}

/// Writes a set of files into `dir` so that a reader can tell a whole set from a mixed one:
/// every file's bytes go to its temporary first (all of them, synced); then the manifest
/// `manifest` (the set's record) is removed, every temporary renamed into place, and the new
/// manifest written last, atomically. An interruption leaves the old set whole, or files
/// without their manifest, never a manifest beside files of another set.
pub fn write_set(
    dir: &Path,
    files: &[(&str, Vec<u8>)],
    manifest: (&str, Vec<u8>),
) -> io::Result<Vec<PathBuf>> {
    let mut temps = Vec::new();
    for (name, _) in files {
        temps.push(Temp::create(&dir.join(name))?);
    }
    let record = Temp::create(&dir.join(manifest.0))?;
    let mut written = Vec::new();
    let mut staged = Vec::new();
    for (mut temp, (name, bytes)) in temps.into_iter().zip(files) {
        let mut file = temp.file.take().expect("fresh");
        file.write_all(bytes)?;
        file.sync_all()?;
        staged.push((temp, dir.join(name)));
    }
    match std::fs::remove_file(dir.join(manifest.0)) {
        Err(e) if e.kind() != io::ErrorKind::NotFound => return Err(e),
        _ => {}
    }
    for (mut temp, path) in staged {
        std::fs::rename(&temp.path, &path)?;
        temp.path = PathBuf::new();
        written.push(path);
    }
    record.commit(&manifest.1)?;
    written.push(dir.join(manifest.0));
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("qsd-files-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    fn names(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    #[test]
    fn a_regular_file_is_replaced_whole_and_no_temporary_is_left() {
        let dir = scratch("replace");
        let path = dir.join("q.json");
        std::fs::write(&path, "old and longer than the new text").unwrap();
        let p = Pending::prepare(&path).unwrap();
        assert_eq!(names(&dir).len(), 2, "the temporary exists while training");
        p.write(b"new").unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"new");
        assert_eq!(names(&dir), ["q.json"]);
        // Dropped unwritten (a failed training): the temporary goes, the file stays.
        drop(Pending::prepare(&path).unwrap());
        assert_eq!(names(&dir), ["q.json"]);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    #[cfg(unix)]
    fn a_symlink_is_followed_and_kept() {
        let dir = scratch("link");
        std::fs::write(dir.join("target.json"), "old").unwrap();
        std::os::unix::fs::symlink("target.json", dir.join("link.json")).unwrap();
        Pending::prepare(&dir.join("link.json"))
            .unwrap()
            .write(b"new")
            .unwrap();
        assert!(std::fs::symlink_metadata(dir.join("link.json"))
            .unwrap()
            .file_type()
            .is_symlink());
        assert_eq!(std::fs::read(dir.join("target.json")).unwrap(), b"new");
        // A dangling link creates its target.
        std::os::unix::fs::symlink("made.json", dir.join("dangling.json")).unwrap();
        Pending::prepare(&dir.join("dangling.json"))
            .unwrap()
            .write(b"x")
            .unwrap();
        assert_eq!(std::fs::read(dir.join("made.json")).unwrap(), b"x");
        std::os::unix::fs::symlink("loop", dir.join("loop")).unwrap();
        assert!(Pending::prepare(&dir.join("loop")).is_err());
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_set_is_written_with_its_manifest_last() {
        let dir = scratch("set");
        std::fs::write(dir.join("set.json"), "old set").unwrap();
        let files = [("a.svg", b"A".to_vec()), ("b.svg", b"B".to_vec())];
        let written = write_set(&dir, &files, ("set.json", b"new set".to_vec())).unwrap();
        assert_eq!(written.len(), 3);
        assert_eq!(names(&dir), ["a.svg", "b.svg", "set.json"]);
        assert_eq!(std::fs::read(dir.join("set.json")).unwrap(), b"new set");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
