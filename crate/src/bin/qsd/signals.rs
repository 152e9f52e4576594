//! Temporary files removed when SIGINT, SIGTERM or SIGHUP ends the command (Ctrl-C, `kill`, a
//! closed terminal), so an interrupted `--save-q` or `figures` leaves no `.qsd-partial` behind.
//!
//! A signal handler may only do async-signal-safe work: it cannot take a lock or free memory.
//! So the paths live in a fixed set of atomic slots, as C strings that are never freed (a
//! handler may be reading one at any moment; a command keeps a handful), and the handler only
//! calls `unlink`, restores the default action and raises the signal again, so the command
//! still ends as that signal would have ended it.

use std::ffi::{c_char, CString};
use std::path::Path;
use std::sync::atomic::{AtomicPtr, Ordering};
use std::sync::Once;

/// How many temporary files may be registered at once (`figures` writes a set of at most six).
const SLOTS: usize = 16;

static PATHS: [AtomicPtr<c_char>; SLOTS] = [const { AtomicPtr::new(std::ptr::null_mut()) }; SLOTS];

static INSTALL: Once = Once::new();

/// A registered temporary file; dropping it stops the handler removing that path.
pub struct Guard {
    slot: Option<usize>,
}

impl Drop for Guard {
    fn drop(&mut self) {
        if let Some(slot) = self.slot {
            // The C string is leaked on purpose (see the module doc).
            PATHS[slot].store(std::ptr::null_mut(), Ordering::SeqCst);
        }
    }
}

/// Asks for `path` to be removed if one of the signals ends the command before the guard is
/// dropped. Best effort: with every slot taken (or a path with a NUL byte) nothing is
/// registered, and the file is then only removed by the normal paths.
pub fn remove_on_signal(path: &Path) -> Guard {
    install();
    let Ok(c) = CString::new(path.as_os_str().as_encoded_bytes()) else {
        return Guard { slot: None };
    };
    let raw = c.into_raw();
    for (i, slot) in PATHS.iter().enumerate() {
        let free = std::ptr::null_mut();
        if slot
            .compare_exchange(free, raw, Ordering::SeqCst, Ordering::SeqCst)
            .is_ok()
        {
            return Guard { slot: Some(i) };
        }
    }
    Guard { slot: None }
}

#[cfg(unix)]
extern "C" fn on_signal(signal: libc::c_int) {
    for slot in &PATHS {
        let path = slot.load(Ordering::SeqCst);
        if !path.is_null() {
            // SAFETY: a registered path is a NUL-terminated string that is never freed.
            unsafe { libc::unlink(path) };
        }
    }
    // SAFETY: both are async-signal-safe; the signal is blocked until the handler returns, so
    // it is then delivered with its default action and ends the process as it would have.
    unsafe {
        libc::signal(signal, libc::SIG_DFL);
        libc::raise(signal);
    }
}

/// Installs the handler for SIGINT, SIGTERM and SIGHUP once, leaving a signal the command was
/// started ignoring (`nohup`) ignored.
fn install() {
    #[cfg(unix)]
    INSTALL.call_once(|| {
        for signal in [libc::SIGINT, libc::SIGTERM, libc::SIGHUP] {
            // SAFETY: sigaction with a zeroed mask and a plain handler; the handler above only
            // makes async-signal-safe calls.
            unsafe {
                let mut old: libc::sigaction = std::mem::zeroed();
                if libc::sigaction(signal, std::ptr::null(), &mut old) == 0
                    && old.sa_sigaction == libc::SIG_IGN
                {
                    continue;
                }
                let mut action: libc::sigaction = std::mem::zeroed();
                action.sa_sigaction = on_signal as extern "C" fn(libc::c_int) as usize;
                libc::sigemptyset(&mut action.sa_mask);
                libc::sigaction(signal, &action, std::ptr::null_mut());
            }
        }
    });
    #[cfg(not(unix))]
    INSTALL.call_once(|| {});
}
