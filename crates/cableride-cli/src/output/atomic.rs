//! Atomic file writes: write to a temporary file beside the target, flush, then rename.
//!
//! A rename within one directory is atomic on POSIX file systems, so a reader (or an
//! interrupted run) sees either the old file, no file, or the complete new file — never a
//! half-written one.
//!
//! What the target already is decides how it is written:
//! - nothing, or a regular file: temporary sibling + rename (atomic);
//! - a symbolic link: the link is followed, and the file it points to is replaced atomically
//!   (the link stays a link); a dangling link is refused;
//! - a device, FIFO or socket (`/dev/null`, `/dev/stdout`): written through in place, since a
//!   rename would replace the device node with a regular file;
//! - a directory: refused.
//!
//! Every temporary file is registered while it exists, so an interrupt (SIGINT, SIGTERM,
//! SIGHUP: see [`remove_temporaries_on_interrupt`]) removes it before the process ends by that
//! signal (exit status 128 + its number, as without the handler), and
//! temporaries left by a process that was killed outright (SIGKILL) are removed by the next
//! write to the same target.

use anyhow::Context;
use std::fs::{self, File, OpenOptions};
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// Temporary files that exist right now (created and not yet renamed or removed).
static LIVE_TEMPORARIES: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// Installs a handler for SIGINT, SIGTERM and SIGHUP that removes every live temporary file,
/// then ends the process by the same signal's default action (so a parent sees "killed by
/// SIGTERM", status 143 in a shell, exactly as without the handler). Finished output files are
/// complete (they were renamed into place); a sweep's journal keeps its finished points for
/// `--resume`.
///
/// # Errors
/// When the signals cannot be hooked.
pub fn remove_temporaries_on_interrupt() -> anyhow::Result<()> {
    use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
    let mut signals = signal_hook::iterator::Signals::new([SIGINT, SIGTERM, SIGHUP])
        .context("cannot install the interrupt handler")?;
    // The handler itself only records the signal; the cleanup runs on this ordinary thread.
    std::thread::spawn(move || {
        if let Some(signal) = signals.forever().next() {
            remove_live_temporaries();
            let _ = signal_hook::low_level::emulate_default_handler(signal);
            // Only reached if the default action could not be emulated.
            std::process::exit(128 + signal);
        }
    });
    Ok(())
}

fn remove_live_temporaries() {
    // A poisoned lock still holds the list: clean up regardless.
    let live = LIVE_TEMPORARIES
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    for tmp in live.iter() {
        let _ = fs::remove_file(tmp);
    }
}

/// A temporary file's registration: removes the file (if it still exists) and unregisters it
/// when dropped, so every exit path, including `?` and panics, cleans up.
struct Temporary {
    path: PathBuf,
}

impl Temporary {
    fn register(path: PathBuf) -> Self {
        LIVE_TEMPORARIES
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
            .push(path.clone());
        Self { path }
    }
}

impl Drop for Temporary {
    fn drop(&mut self) {
        let _ = fs::remove_file(&self.path);
        let mut live = LIVE_TEMPORARIES
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        if let Some(i) = live.iter().position(|p| *p == self.path) {
            live.swap_remove(i);
        }
    }
}

/// `error` as one line that names `path` (with `what`, e.g. "writing table"), unless its
/// text names the path already: the first line of an error is what a user reads, so a full
/// disk must say there which file it stopped.
pub fn naming_path(error: anyhow::Error, what: &str, path: &Path) -> anyhow::Error {
    let text = format!("{error:#}");
    if text.contains(&path.display().to_string()) {
        error
    } else {
        anyhow::anyhow!("{what} {}: {text}", path.display())
    }
}

/// A file that must not outlive this process's use of it (a lock file): removed when the
/// guard drops, and by the interrupt handler ([`remove_temporaries_on_interrupt`]) when the
/// process is ended by SIGINT, SIGTERM or SIGHUP.
pub struct RemovedOnExit {
    registration: Temporary,
}

impl RemovedOnExit {
    /// Registers `path` (which this process has just created) for removal.
    pub fn register(path: PathBuf) -> Self {
        Self {
            registration: Temporary::register(path),
        }
    }

    /// The registered path.
    pub fn path(&self) -> &Path {
        &self.registration.path
    }
}

/// Wraps a writer so that its I/O errors name the file being written (a full disk then says
/// which file it stopped: "cannot write out/sweep.csv: No space left on device").
struct NamingWriter<W> {
    inner: W,
    shown: String,
}

impl<W: Write> NamingWriter<W> {
    fn name(&self, e: std::io::Error) -> std::io::Error {
        std::io::Error::new(e.kind(), format!("cannot write {}: {e}", self.shown))
    }
}

impl<W: Write> Write for NamingWriter<W> {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.inner.write(buf).map_err(|e| self.name(e))
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.inner.flush().map_err(|e| self.name(e))
    }
}

/// The temporary path used while writing `path`: a hidden sibling that keeps the extension
/// (image encoders choose the format by it) and names this process.
pub fn temporary_path(path: &Path) -> PathBuf {
    temporary_path_of_process(path, std::process::id())
}

fn temporary_path_of_process(path: &Path, pid: u32) -> PathBuf {
    let name = path
        .file_name()
        .map_or_else(|| "output".to_owned(), |n| n.to_string_lossy().into_owned());
    let ext = path
        .extension()
        .map(|e| format!(".{}", e.to_string_lossy()))
        .unwrap_or_default();
    path.with_file_name(format!(".{name}.tmp-{pid}{ext}"))
}

/// Removes the temporaries of `path` left by processes that no longer run (killed before
/// they could clean up). Only names of the form [`temporary_path`] makes, with a dead PID.
fn remove_stale_temporaries(path: &Path) {
    let Some(dir) = path.parent() else { return };
    let dir = if dir.as_os_str().is_empty() {
        Path::new(".")
    } else {
        dir
    };
    let Ok(entries) = fs::read_dir(dir) else {
        return;
    };
    let ours = temporary_path(path);
    for entry in entries.flatten() {
        let candidate = path.with_file_name(entry.file_name());
        if candidate == ours {
            continue;
        }
        let Some(pid) = stale_pid(path, &candidate) else {
            continue;
        };
        if !process_is_running(pid) {
            let _ = fs::remove_file(&candidate);
        }
    }
}

/// The PID in `candidate` if it is a temporary name of `path`.
fn stale_pid(path: &Path, candidate: &Path) -> Option<u32> {
    let name = candidate.file_name()?.to_str()?;
    let stem = temporary_path_of_process(path, 0);
    let stem = stem.file_name()?.to_str()?;
    let (prefix, suffix) = stem.split_once("tmp-0")?;
    let digits = name.strip_prefix(prefix)?.strip_prefix("tmp-")?;
    let digits = digits.strip_suffix(suffix)?;
    if digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    digits.parse().ok()
}

/// Whether a process with this PID runs (on Linux, by `/proc`; a zombie, dead but not yet
/// reaped by its parent, does not count; where `/proc` is missing, every PID counts as
/// running, so nothing of another process is ever removed).
pub fn process_is_running(pid: u32) -> bool {
    if !Path::new("/proc/self").exists() {
        return true;
    }
    let Ok(stat) = fs::read_to_string(format!("/proc/{pid}/stat")) else {
        return false;
    };
    // "PID (COMM) STATE …": COMM may hold spaces and parentheses, so look after the last ')'.
    let state = stat
        .rfind(')')
        .and_then(|i| stat[i + 1..].split_whitespace().next());
    !matches!(state, Some("Z" | "X"))
}

/// How a target path is written.
enum Target {
    /// Replace atomically: temporary sibling of this (link-resolved) path, then rename.
    Replace(PathBuf),
    /// Write into the existing non-regular file (device, FIFO, socket) in place.
    WriteThrough(PathBuf),
}

fn classify(path: &Path) -> anyhow::Result<Target> {
    let Ok(link_meta) = fs::symlink_metadata(path) else {
        return Ok(Target::Replace(path.to_path_buf()));
    };
    let is_link = link_meta.file_type().is_symlink();
    let meta = if is_link {
        fs::metadata(path).with_context(|| {
            format!(
                "{} is a symbolic link to a missing file; give the real path",
                path.display()
            )
        })?
    } else {
        link_meta
    };
    if meta.is_dir() {
        anyhow::bail!("{} is a directory, not a file", path.display());
    }
    if !meta.is_file() {
        // Opening follows links, so /dev/stdout reaches the terminal or pipe behind it.
        return Ok(Target::WriteThrough(path.to_path_buf()));
    }
    if is_link {
        let resolved = fs::canonicalize(path)
            .with_context(|| format!("cannot resolve the symbolic link {}", path.display()))?;
        Ok(Target::Replace(resolved))
    } else {
        Ok(Target::Replace(path.to_path_buf()))
    }
}

/// Writes a file atomically: `write` fills a buffered temporary file, which is flushed, synced
/// and renamed onto `path`. On any error the temporary file is removed and `path` is left as
/// it was. Parent directories are created as needed. Devices and FIFOs are written in place
/// and symbolic links followed (see the module documentation).
///
/// # Errors
/// When the target is a directory or a dangling link, or any I/O step fails (the message names
/// the path), or `write` fails.
pub fn write_atomic(
    path: &Path,
    write: impl FnOnce(&mut dyn Write) -> anyhow::Result<()>,
) -> anyhow::Result<()> {
    let path = match classify(path)? {
        Target::WriteThrough(device) => {
            let file = OpenOptions::new()
                .write(true)
                .open(&device)
                .with_context(|| format!("cannot open {}", device.display()))?;
            let mut writer = NamingWriter {
                inner: BufWriter::new(file),
                shown: device.display().to_string(),
            };
            write(&mut writer)?;
            return Ok(writer.flush()?);
        }
        Target::Replace(path) => path,
    };
    ensure_parent(&path)?;
    remove_stale_temporaries(&path);
    let tmp = Temporary::register(temporary_path(&path));
    let file =
        File::create(&tmp.path).with_context(|| format!("cannot create {}", tmp.path.display()))?;
    let shown = format!("{} (through {})", path.display(), tmp.path.display());
    let mut writer = NamingWriter {
        inner: BufWriter::new(file),
        shown: shown.clone(),
    };
    write(&mut writer)?;
    writer.flush()?;
    let file = writer
        .inner
        .into_inner()
        .map_err(std::io::IntoInnerError::into_error)
        .with_context(|| format!("cannot write {shown}"))?;
    file.sync_all()
        .with_context(|| format!("cannot sync {shown}"))?;
    fs::rename(&tmp.path, &path).with_context(|| format!("cannot write {}", path.display()))?;
    report_written(&path);
    Ok(())
}

/// Files written so far by this process, in order (see [`take_written`]).
static WRITTEN: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// Records a finished output file. Every output file goes through [`write_atomic`] or
/// [`finish_atomic`], which call this once the file is in place; devices and FIFOs written in
/// place are not files and are not listed.
fn report_written(path: &Path) {
    WRITTEN
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner)
        .push(path.to_path_buf());
}

/// The files written so far (and forgets them). `main` prints them when the command ends, one
/// line `wrote PATH` each on stderr (issue 14, item 5): stdout stays the command's result, and
/// on an error the error stays the first line of stderr, the files finished before it follow.
pub fn take_written() -> Vec<PathBuf> {
    std::mem::take(
        &mut *WRITTEN
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner),
    )
}

/// Finishes a file that a library wrote to [`temporary_path`] itself (e.g. an image encoder):
/// renames it onto `path` (copies it into a device or FIFO), or removes it if `produce` failed.
///
/// # Errors
/// As [`write_atomic`], or when `produce` fails.
pub fn finish_atomic(
    path: &Path,
    produce: impl FnOnce(&Path) -> anyhow::Result<()>,
) -> anyhow::Result<()> {
    let target = classify(path)?;
    let final_path = match &target {
        Target::Replace(p) | Target::WriteThrough(p) => p.clone(),
    };
    ensure_parent(&final_path)?;
    remove_stale_temporaries(&final_path);
    // A device's temporary goes to the system's temporary directory: /dev is not writable.
    let tmp_path = match &target {
        Target::Replace(p) => temporary_path(p),
        Target::WriteThrough(p) => {
            std::env::temp_dir().join(temporary_path(p).file_name().unwrap_or_default())
        }
    };
    let tmp = Temporary::register(tmp_path);
    // An encoder's error (a full disk, say) may not name the file: name it here.
    produce(&tmp.path).map_err(|e| naming_path(e, "cannot write", &final_path))?;
    match target {
        Target::Replace(p) => {
            fs::rename(&tmp.path, &p).with_context(|| format!("cannot write {}", p.display()))?;
            report_written(&p);
            Ok(())
        }
        Target::WriteThrough(device) => {
            let bytes = fs::read(&tmp.path)
                .with_context(|| format!("cannot read {}", tmp.path.display()))?;
            OpenOptions::new()
                .write(true)
                .open(&device)
                .and_then(|mut f| f.write_all(&bytes))
                .with_context(|| format!("cannot write {}", device.display()))
        }
    }
}

fn ensure_parent(path: &Path) -> anyhow::Result<()> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        fs::create_dir_all(dir)
            .with_context(|| format!("cannot create directory {}", dir.display()))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn entries(dir: &Path) -> Vec<String> {
        let mut names: Vec<String> = fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        names
    }

    #[test]
    fn failed_write_leaves_no_file() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("out.csv");
        let r = write_atomic(&path, |w| {
            w.write_all(b"half")?;
            anyhow::bail!("interrupted")
        });
        assert!(r.is_err());
        assert!(!path.exists());
        assert!(entries(dir.path()).is_empty(), "temp file left behind");
        // Unregistered too (other tests run in parallel: look for this one's only).
        let tmp = temporary_path(&path);
        assert!(!LIVE_TEMPORARIES.lock().unwrap().contains(&tmp));
    }

    #[test]
    fn failed_write_keeps_previous_file() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("out.csv");
        write_atomic(&path, |w| Ok(w.write_all(b"old")?)).unwrap();
        let _ = write_atomic(&path, |w| {
            w.write_all(b"new but half")?;
            anyhow::bail!("interrupted")
        });
        assert_eq!(fs::read_to_string(&path).unwrap(), "old");
    }

    #[test]
    fn a_device_is_written_through_not_replaced() {
        use std::os::unix::fs::FileTypeExt;
        // /dev/null must stay a character device (a rename would put a regular file there).
        write_atomic(Path::new("/dev/null"), |w| Ok(w.write_all(b"rows")?)).unwrap();
        finish_atomic(Path::new("/dev/null"), |tmp| Ok(fs::write(tmp, b"png")?)).unwrap();
        let meta = fs::symlink_metadata("/dev/null").unwrap();
        assert!(meta.file_type().is_char_device());
    }

    #[test]
    fn a_fifo_receives_the_bytes_in_place() {
        use std::os::unix::fs::FileTypeExt;
        let dir = tempfile::tempdir().unwrap();
        let fifo = dir.path().join("pipe.csv");
        let made = std::process::Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap();
        assert!(made.success());
        let reader = {
            let fifo = fifo.clone();
            std::thread::spawn(move || fs::read(fifo).unwrap())
        };
        write_atomic(&fifo, |w| Ok(w.write_all(b"a,b\n1,2\n")?)).unwrap();
        assert_eq!(reader.join().unwrap(), b"a,b\n1,2\n");
        assert!(fs::symlink_metadata(&fifo).unwrap().file_type().is_fifo());
        assert_eq!(entries(dir.path()), ["pipe.csv"]);
    }

    #[test]
    fn a_symlink_is_followed_and_stays_a_link() {
        let dir = tempfile::tempdir().unwrap();
        let real = dir.path().join("real.csv");
        let link = dir.path().join("link.csv");
        fs::write(&real, b"old").unwrap();
        std::os::unix::fs::symlink(&real, &link).unwrap();
        write_atomic(&link, |w| Ok(w.write_all(b"new")?)).unwrap();
        assert!(
            fs::symlink_metadata(&link)
                .unwrap()
                .file_type()
                .is_symlink()
        );
        assert_eq!(fs::read_to_string(&real).unwrap(), "new");
        assert_eq!(entries(dir.path()), ["link.csv", "real.csv"]);
    }

    #[test]
    fn a_dangling_symlink_and_a_directory_are_refused() {
        let dir = tempfile::tempdir().unwrap();
        let link = dir.path().join("dangling.csv");
        std::os::unix::fs::symlink(dir.path().join("missing/x.csv"), &link).unwrap();
        let e = write_atomic(&link, |w| Ok(w.write_all(b"x")?)).unwrap_err();
        assert!(e.to_string().contains("dangling.csv"), "{e}");
        assert!(e.to_string().contains("symbolic link"), "{e}");
        let e = write_atomic(dir.path(), |w| Ok(w.write_all(b"x")?)).unwrap_err();
        assert!(e.to_string().contains("is a directory"), "{e}");
        assert_eq!(entries(dir.path()), ["dangling.csv"]);
    }

    #[test]
    fn stale_temporaries_of_dead_processes_are_removed() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("table.csv");
        // PID 4194304 is above Linux's PID_MAX_LIMIT (2^22), so no process has it.
        let dead = temporary_path_of_process(&path, 4_194_304);
        // This test process is alive: its temporary of another target must stay.
        let alive_other = temporary_path(&dir.path().join("other.csv"));
        let unrelated = dir.path().join(".table.csv.tmp-notapid.csv");
        for p in [&dead, &alive_other, &unrelated] {
            fs::write(p, b"partial").unwrap();
        }
        write_atomic(&path, |w| Ok(w.write_all(b"done")?)).unwrap();
        assert!(!dead.exists(), "stale temporary kept");
        assert!(alive_other.exists() && unrelated.exists());
        assert_eq!(fs::read_to_string(&path).unwrap(), "done");
    }

    #[test]
    fn a_zombie_process_counts_as_dead() {
        assert!(process_is_running(std::process::id()));
        // A child that has exited but is not yet waited for is a zombie: it cannot write.
        let mut child = std::process::Command::new("true").spawn().unwrap();
        let pid = child.id();
        let start = std::time::Instant::now();
        while process_is_running(pid) && start.elapsed().as_secs() < 10 {
            std::thread::sleep(std::time::Duration::from_millis(5));
        }
        assert!(
            !process_is_running(pid),
            "the exited child still counts as running"
        );
        child.wait().unwrap();
        assert!(!process_is_running(4_194_304));
    }

    #[test]
    fn temporary_names_round_trip_their_pid() {
        let path = Path::new("out/sweep.csv");
        let tmp = temporary_path_of_process(path, 1234);
        assert_eq!(tmp, Path::new("out/.sweep.csv.tmp-1234.csv"));
        assert_eq!(stale_pid(path, &tmp), Some(1234));
        assert_eq!(stale_pid(path, Path::new("out/.sweep.csv.tmp-.csv")), None);
        assert_eq!(stale_pid(path, Path::new("out/sweep.csv")), None);
    }
}
