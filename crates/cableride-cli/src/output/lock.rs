//! Lock files: one run at a time writes a given output.
//!
//! A lock is a file created with `O_EXCL` (`create_new`) holding the holder's PID. It is
//! removed when the run ends, whether it succeeds or fails, and by the interrupt handler on
//! SIGINT, SIGTERM and SIGHUP ([`crate::output::atomic::remove_temporaries_on_interrupt`]). A
//! SIGKILL leaves it behind: a lock whose PID no longer runs is stale and the next run takes
//! it over, saying so. (Taking over is a check, then a removal and a new exclusive create: two
//! runs taking over the same stale lock in the same microsecond could both pass the check;
//! the exclusive create then lets only one of them in, unless the other removed the winner's
//! fresh lock in between, which needs both to read the stale PID before either removes it.)

use crate::output::atomic::{RemovedOnExit, process_is_running};
use anyhow::bail;
use std::fs::{self, OpenOptions};
use std::io::{ErrorKind, Write};
use std::path::Path;

/// A held lock; dropping it removes the lock file.
pub struct OutputLock {
    file: RemovedOnExit,
}

impl OutputLock {
    /// Takes the lock at `path` for this process, taking over a stale lock of a dead process
    /// (with a note on stderr).
    ///
    /// # Errors
    /// When another running process holds it (the message names the lock, the directory it
    /// guards and the holder's PID), or the lock file cannot be created.
    pub fn acquire(path: &Path) -> anyhow::Result<Self> {
        // Two rounds: the first may find a stale lock and remove it.
        for _ in 0..2 {
            match OpenOptions::new().write(true).create_new(true).open(path) {
                Ok(mut file) => {
                    let guard = Self {
                        file: RemovedOnExit::register(path.to_owned()),
                    };
                    if let Err(e) = writeln!(file, "{}", std::process::id()) {
                        bail!("cannot write the lock {}: {e}", path.display());
                    }
                    return Ok(guard);
                }
                Err(e) if e.kind() == ErrorKind::AlreadyExists => {}
                Err(e) => bail!("cannot create the lock {}: {e}", path.display()),
            }
            let holder = fs::read_to_string(path).unwrap_or_default();
            let pid = holder.trim().parse::<u32>().ok();
            match pid {
                Some(pid) if pid != std::process::id() && !process_is_running(pid) => {
                    // Re-read just before removing: only the dead process's lock goes.
                    if fs::read_to_string(path).unwrap_or_default() == holder {
                        eprintln!(
                            "note: taking over the stale lock {} of process {pid}, which no \
                             longer runs",
                            path.display()
                        );
                        let _ = fs::remove_file(path);
                    }
                }
                Some(pid) => bail!(
                    "{} is in use: another run (process {pid}) writes this output in {}; \
                     wait for it, or remove {} if no such run is left",
                    path.display(),
                    directory_of(path),
                    path.display()
                ),
                // Empty or unreadable: a lock being written this very moment, or a damaged
                // one; never guess that it is free.
                None => bail!(
                    "{} is in use by another run writing this output in {} (the lock names no \
                     process): wait for it, or remove {} if no such run is left",
                    path.display(),
                    directory_of(path),
                    path.display()
                ),
            }
        }
        bail!(
            "{} is in use: another run took it over at the same moment",
            path.display()
        )
    }

    /// The lock file.
    pub fn path(&self) -> &Path {
        self.file.path()
    }
}

fn directory_of(path: &Path) -> String {
    path.parent()
        .filter(|d| !d.as_os_str().is_empty())
        .map_or_else(|| ".".to_owned(), |d| d.display().to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_second_lock_is_refused_naming_the_directory_and_the_holder() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("sweep.lock");
        let held = OutputLock::acquire(&path).unwrap();
        assert_eq!(
            fs::read_to_string(&path).unwrap().trim(),
            std::process::id().to_string()
        );
        let e = OutputLock::acquire(&path).err().unwrap().to_string();
        assert!(e.contains(&dir.path().display().to_string()), "{e}");
        assert!(
            e.contains(&format!("process {}", std::process::id())),
            "{e}"
        );
        drop(held);
        assert!(!path.exists(), "the lock must go with its guard");
        let again = OutputLock::acquire(&path).unwrap();
        assert_eq!(again.path(), path);
    }

    #[test]
    fn a_stale_lock_of_a_dead_process_is_taken_over() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("sweep.lock");
        // PID 4194304 is above Linux's PID_MAX_LIMIT (2^22), so no process has it.
        fs::write(&path, "4194304\n").unwrap();
        let lock = OutputLock::acquire(&path).unwrap();
        assert_eq!(
            fs::read_to_string(lock.path()).unwrap().trim(),
            std::process::id().to_string()
        );
    }

    #[test]
    fn a_lock_naming_no_process_is_not_guessed_free() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("sweep.lock");
        fs::write(&path, "").unwrap();
        let e = OutputLock::acquire(&path).err().unwrap().to_string();
        assert!(e.contains("names no process"), "{e}");
        assert!(path.exists());
    }
}
