//! The advisory lock a run holds on its `--out` directory, so that two runs into one directory
//! cannot leave a mixed set of files (one's history beside the other's PSD): the second is
//! refused at once, naming the directory and the holder's process id.
//!
//! The lock is `DIR/.ridelab.lock`, locked with `flock(2)` (`File::try_lock`), holding the
//! holder's pid for the message. The kernel drops the lock when its holder ends, even by
//! `kill -9`, so a file left behind blocks nobody. A run that ends removes the file before it
//! unlocks; one that opened the old file meanwhile finds the path no longer names what it locked
//! and tries again, so two runs can never both hold the directory.

use anyhow::{bail, Context, Result};
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

/// The lock file's name inside the output directory.
pub const LOCK_FILE: &str = ".ridelab.lock";

/// A held lock on an output directory, released when dropped.
#[derive(Debug)]
pub struct OutLock {
    file: std::fs::File,
    path: PathBuf,
    /// The directory, if this run created it (removed again on release if the run left it empty).
    created: Option<PathBuf>,
}

impl OutLock {
    /// Creates `dir` if absent and locks it, or says who holds it.
    pub fn take(dir: &Path) -> Result<Self> {
        let created = (!dir.exists()).then(|| dir.to_path_buf());
        std::fs::create_dir_all(dir)
            .with_context(|| format!("cannot create output directory {}", dir.display()))?;
        let path = dir.join(LOCK_FILE);
        loop {
            let mut file = open(&path)?;
            match file.try_lock() {
                Ok(()) => {}
                Err(std::fs::TryLockError::WouldBlock) => {
                    let mut pid = String::new();
                    let _ = open(&path).and_then(|mut f| Ok(f.read_to_string(&mut pid)?));
                    let holder = match pid.trim() {
                        "" => "another ridelab run".to_string(),
                        p => format!("another ridelab run (pid {p})"),
                    };
                    bail!(
                        "output directory {} is in use by {holder}; wait for it to end or choose another --out",
                        dir.display()
                    );
                }
                Err(std::fs::TryLockError::Error(e)) => {
                    bail!("cannot lock output directory {}: {e}", dir.display())
                }
            }
            if names(&path, &file) {
                file.set_len(0)
                    .and_then(|_| writeln!(file, "{}", std::process::id()))
                    .with_context(|| format!("cannot write {}", path.display()))?;
                return Ok(Self { file, path, created });
            }
        }
    }
}

impl Drop for OutLock {
    fn drop(&mut self) {
        // Removed while still locked (see the module's docs), then unlocked by closing.
        let _ = std::fs::remove_file(&self.path);
        let _ = self.file.unlock();
        if let Some(dir) = &self.created {
            let _ = std::fs::remove_dir(dir);
        }
    }
}

/// The lock file opened for reading and writing, created if absent, never through a link.
fn open(path: &Path) -> Result<std::fs::File> {
    let mut o = std::fs::OpenOptions::new();
    o.read(true).write(true).create(true).truncate(false);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        o.custom_flags(libc::O_NOFOLLOW);
    }
    o.open(path).with_context(|| format!("cannot lock output directory: cannot open {}", path.display()))
}

/// Whether `path` still names the file `file` has open.
fn names(path: &Path, file: &std::fs::File) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        match (std::fs::symlink_metadata(path), file.metadata()) {
            (Ok(a), Ok(b)) => a.dev() == b.dev() && a.ino() == b.ino(),
            _ => false,
        }
    }
    #[cfg(not(unix))]
    {
        let _ = (path, file);
        true
    }
}
