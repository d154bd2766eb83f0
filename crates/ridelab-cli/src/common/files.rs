//! Files a command writes: output paths checked before anything is computed, every file written
//! beside its target and renamed into place (no half-written file looks complete, no planted
//! link is followed), CSV tables with the units in their column names.

use anyhow::{Context, Result};
use std::io::Read;
use std::path::{Path, PathBuf};

/// `--out DIR` checked before anything is computed: the directory, or the nearest part of its
/// path that exists (the rest is created later), must be a directory this process can write in.
/// Probed with an unnamed temporary file, so nothing is left behind.
pub fn writable_dir(s: &str) -> std::result::Result<PathBuf, String> {
    let dir = PathBuf::from(s);
    let mut probe = dir.as_path();
    while !probe.exists() {
        probe = match probe.parent() {
            Some(p) if !p.as_os_str().is_empty() => p,
            _ => Path::new("."),
        };
    }
    if !probe.is_dir() {
        return Err(format!("{} is not a directory", probe.display()));
    }
    tempfile::tempfile_in(probe).map_err(|e| format!("cannot write in {}: {e}", probe.display()))?;
    Ok(dir)
}

/// An output file's path (`--parquet FILE`) checked before anything is computed: not a
/// directory, and either a target written in place ([`Target::InPlace`], e.g. `/dev/null`) or in
/// a directory that [`writable_dir`] accepts (created when written).
pub fn writable_file(s: &str) -> std::result::Result<PathBuf, String> {
    let path = PathBuf::from(s);
    if path.is_dir() || s.ends_with('/') {
        return Err(format!("{s} is a directory, not a file"));
    }
    if Target::of(&path)? == Target::InPlace {
        return Ok(path);
    }
    let parent = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    writable_dir(&parent.to_string_lossy())?;
    Ok(path)
}

/// How an output path is written.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Target {
    /// Absent, a regular file, or a link planted beside the outputs (to anything but a device):
    /// written to a temporary file and renamed over the path, so the link is replaced, never
    /// followed, and a failed run leaves nothing that looks complete.
    Renamed,
    /// A character device or a FIFO (`/dev/null`, `/dev/full`, a named pipe), or a system link to
    /// one (`/dev/stdout`, `/dev/fd/N`): written in place, since renaming a file over it would
    /// replace the device. A write error (ENOSPC from `/dev/full`) names the path.
    InPlace,
}

impl Target {
    /// The way `path` is written, or why it cannot be: a block device, a socket, or a link outside
    /// `/dev` and `/proc` that points at a device (planted links are not followed).
    pub fn of(path: &Path) -> std::result::Result<Self, String> {
        let Ok(link) = std::fs::symlink_metadata(path) else { return Ok(Target::Renamed) };
        let Ok(meta) = std::fs::metadata(path) else { return Ok(Target::Renamed) };
        if meta.is_file() || meta.is_dir() {
            return Ok(Target::Renamed);
        }
        let kind = special_kind(&meta);
        if link.file_type().is_symlink() && !is_system_link(path) {
            return Err(format!(
                "{} is a link to a {kind}: refused (a link beside the outputs is not followed; name the {kind} itself)",
                path.display()
            ));
        }
        match kind {
            "character device" | "FIFO" => Ok(Target::InPlace),
            _ => Err(format!("{} is a {kind}, not a file: refused", path.display())),
        }
    }
}

/// What a path that is neither a file nor a directory is.
fn special_kind(meta: &std::fs::Metadata) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        let t = meta.file_type();
        if t.is_char_device() {
            return "character device";
        }
        if t.is_fifo() {
            return "FIFO";
        }
        if t.is_block_device() {
            return "block device";
        }
        if t.is_socket() {
            return "socket";
        }
    }
    let _ = meta;
    "special file"
}

/// A link the system keeps (`/dev/stdout`, `/dev/fd/1`, `/proc/self/fd/1`), not one a user could
/// plant beside the outputs.
fn is_system_link(path: &Path) -> bool {
    let dir = path.parent().and_then(|p| p.canonicalize().ok()).unwrap_or_default();
    dir.starts_with("/dev") || dir.starts_with("/proc")
}

/// A file being written ([`pending_file`]), committed into place by [`commit`].
pub enum Pending {
    /// A new temporary file beside the target, renamed over it.
    Renamed(tempfile::NamedTempFile),
    /// The target itself, opened for writing ([`Target::InPlace`]).
    InPlace(std::fs::File),
}

impl std::io::Write for Pending {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        match self {
            Pending::Renamed(f) => f.write(buf),
            Pending::InPlace(f) => f.write(buf),
        }
    }

    fn flush(&mut self) -> std::io::Result<()> {
        match self {
            Pending::Renamed(f) => f.flush(),
            Pending::InPlace(f) => f.flush(),
        }
    }
}

/// A file being written to `path`, as its [`Target`] says. Renamed: a new temporary file beside
/// `path` (created exclusively under a random name, so a link planted in the directory is never
/// followed), renamed over `path` by [`commit`] (a rename replaces a link there, it does not write
/// through it); dropped uncommitted, it is deleted, so no half-written file is left that looks
/// complete; its directory is created if absent. In place: the device or FIFO opened for writing.
pub fn pending_file(path: &Path) -> Result<Pending> {
    if Target::of(path).map_err(anyhow::Error::msg)? == Target::InPlace {
        let f = std::fs::OpenOptions::new()
            .write(true)
            .open(path)
            .with_context(|| format!("cannot write {}", path.display()))?;
        return Ok(Pending::InPlace(f));
    }
    let dir = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let prefix = format!(".{name}.");
    let mut b = tempfile::Builder::new();
    b.prefix(&prefix).suffix(".partial");
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        // As a plain create would (less the umask), not tempfile's private 0600.
        b.permissions(std::fs::Permissions::from_mode(0o666 & !umask()));
    }
    let tmp = b.tempfile_in(dir).with_context(|| format!("cannot write {}", path.display()))?;
    Ok(Pending::Renamed(tmp))
}

/// The process's umask, read without changing it (umask(2) can only set it, process-wide, which
/// would race with other threads creating files); 022 where the kernel does not report it.
#[cfg(unix)]
fn umask() -> u32 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| s.lines().find_map(|l| l.strip_prefix("Umask:").map(|v| v.trim().to_string())))
        .and_then(|v| u32::from_str_radix(&v, 8).ok())
        .unwrap_or(0o022)
}

/// Puts a [`pending_file`] in place: renamed over `path`, or flushed where it was written.
pub fn commit(pending: Pending, path: &Path) -> Result<()> {
    use std::io::Write;
    match pending {
        Pending::Renamed(tmp) => {
            tmp.persist(path).map_err(|e| anyhow::anyhow!("cannot write {}: {}", path.display(), e.error))?;
        }
        Pending::InPlace(mut f) => f.flush().with_context(|| format!("cannot write {}", path.display()))?,
    }
    Ok(())
}

/// Reads back a file this run wrote into its output directory, refusing a link put there since
/// (it would pull another file into the report).
pub fn read_own_output(path: &Path) -> Result<String> {
    let mut o = std::fs::OpenOptions::new();
    o.read(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        o.custom_flags(libc::O_NOFOLLOW);
    }
    let mut text = String::new();
    o.open(path)
        .and_then(|mut f| f.read_to_string(&mut text))
        .with_context(|| format!("cannot read {} (written by this run)", path.display()))?;
    Ok(text)
}

/// Writes a file through a [`pending_file`].
pub fn write_file(path: &Path, bytes: &[u8]) -> Result<()> {
    use std::io::Write;
    let mut tmp = pending_file(path)?;
    tmp.write_all(bytes).with_context(|| format!("cannot write {}", path.display()))?;
    commit(tmp, path)
}

/// A CSV file from a header and rows of numbers.
pub fn write_csv(path: &Path, header: &[&str], rows: impl IntoIterator<Item = Vec<f64>>) -> Result<()> {
    let mut text = header.join(",");
    text.push('\n');
    for row in rows {
        let cells: Vec<String> = row.iter().map(|v| format!("{v}")).collect();
        text.push_str(&cells.join(","));
        text.push('\n');
    }
    write_file(path, text.as_bytes())
}

/// A row-wise CSV from named columns of equal length.
pub fn write_columns(path: &Path, columns: &[(&str, &[f64])]) -> Result<()> {
    let n = columns.iter().map(|(_, c)| c.len()).max().unwrap_or(0);
    let header: Vec<&str> = columns.iter().map(|(h, _)| *h).collect();
    write_csv(
        path,
        &header,
        (0..n).map(|i| columns.iter().map(|(_, c)| c.get(i).copied().unwrap_or(f64::NAN)).collect()),
    )
}
