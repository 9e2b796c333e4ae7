//! Writing to stdout: a closed pipe (`capstan lint | head`) ends the run
//! quietly instead of panicking.

use crate::source::{FileKey, FileKind, Reader};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

pub enum Failure {
    BrokenPipe,
    Usage(String),
    /// The output would pass `--max-output-size` (the limit's message).
    Limit(String),
}

impl From<std::io::Error> for Failure {
    fn from(e: std::io::Error) -> Failure {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            Failure::BrokenPipe
        } else if let Some(m) = limit_message(&e, "the output") {
            Failure::Limit(m)
        } else {
            Failure::Usage(format!("cannot write output: {e}"))
        }
    }
}

/// The most bytes one output may have (`--max-output-size`), for this run.
static MAX_OUTPUT: AtomicU64 = AtomicU64::new(u64::MAX);

/// The default output limit when `--max-output-size` is not given: 16 times
/// the bytes the run read, and at least this (64 MiB).
pub const MIN_AUTO_OUTPUT: u64 = 64 << 20;

/// Sets the output limit: `explicit`, or [`MIN_AUTO_OUTPUT`] and 16 times
/// what `reader` read, whichever is larger (a 1 MB input cannot make a
/// 500 MB report; a 54 MB mechanism's 440 MB analysis still fits).
pub fn limit_output(explicit: Option<u64>, reader: &Reader) {
    let auto = reader.bytes_read().saturating_mul(16).max(MIN_AUTO_OUTPUT);
    MAX_OUTPUT.store(explicit.unwrap_or(auto), Ordering::Relaxed);
}

fn max_output() -> u64 {
    MAX_OUTPUT.load(Ordering::Relaxed)
}

/// The error a [`Capped`] writer gives past the limit.
#[derive(Debug)]
struct OutputLimit(u64);

impl std::fmt::Display for OutputLimit {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "larger than {} bytes", self.0)
    }
}

impl std::error::Error for OutputLimit {}

/// `limit `max-output-size` exceeded: WHAT is larger than N bytes`, when
/// `e` is the output limit's error.
fn limit_message(e: &std::io::Error, what: &str) -> Option<String> {
    let l = e.get_ref()?.downcast_ref::<OutputLimit>()?;
    Some(format!("limit `max-output-size` exceeded: {what} is {l}"))
}

/// A writer that refuses to pass the output limit.
struct Capped<W> {
    inner: W,
    left: u64,
    limit: u64,
}

impl<W: Write> Capped<W> {
    fn new(inner: W) -> Capped<W> {
        let limit = max_output();
        Capped {
            inner,
            left: limit,
            limit,
        }
    }
}

impl<W: Write> Write for Capped<W> {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        if buf.len() as u64 > self.left {
            return Err(std::io::Error::other(OutputLimit(self.limit)));
        }
        let n = self.inner.write(buf)?;
        self.left -= n as u64;
        Ok(n)
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.inner.flush()
    }
}

/// Reports a failed write (`atomic_write`'s message) and gives the exit
/// status: 1 with X003 for the output limit (a finding, like every limit),
/// else 2.
pub fn write_failed(msg: &str) -> i32 {
    if msg.starts_with("limit `") {
        print_limit(msg)
    } else {
        error_line(msg);
        super::EXIT_ERROR
    }
}

/// Prints the output limit's X003 (with the flag in its help); exit 1.
pub fn print_limit(msg: &str) -> i32 {
    let d = crate::diag::Limit::diagnostic(msg.to_string());
    let _ = print_refusal(&d);
    super::EXIT_FINDINGS
}

/// Prints `capstan: error: MSG` on stderr, the message's control
/// characters escaped (it may name files, or quote the input).
pub fn error_line(msg: &str) {
    eprintln!("capstan: error: {}", crate::diag::text::message(msg));
}

/// Writes all of `text` to stdout (nothing when it is over the output limit).
pub fn print(text: &str) -> Result<(), Failure> {
    if text.len() as u64 > max_output() {
        let e = std::io::Error::other(OutputLimit(max_output()));
        return Err(Failure::from(e));
    }
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes())?;
    out.flush()?;
    Ok(())
}

/// Streams the JSON document `write` writes to stdout, with a final newline,
/// without building the text in memory first (analysis reports of large
/// mechanisms are hundreds of megabytes); a closed pipe is
/// [`Failure::BrokenPipe`].
pub fn print_json(
    write: impl FnOnce(&mut dyn Write) -> serde_json::Result<()>,
) -> Result<(), Failure> {
    match unbuffered_stdout() {
        Some(f) => stream_json(f, write),
        None => stream_json(std::io::stdout().lock(), write),
    }
}

/// Standard output as a file of its own (a duplicate of its descriptor),
/// after flushing what `print!` left in its buffer: the lock's line
/// buffering looks for the last newline in every 64 KiB chunk written
/// (memrchr over the 222 MB of JSON at n = 1000, which has none). `None`
/// when it cannot be duplicated (closed, or not Unix): then the lock.
fn unbuffered_stdout() -> Option<std::fs::File> {
    #[cfg(unix)]
    {
        use std::os::fd::AsFd;
        let out = std::io::stdout();
        out.lock().flush().ok()?;
        let fd = out.as_fd().try_clone_to_owned().ok()?;
        Some(std::fs::File::from(fd))
    }
    #[cfg(not(unix))]
    {
        None
    }
}

fn stream_json<O: Write>(
    out: O,
    write: impl FnOnce(&mut dyn Write) -> serde_json::Result<()>,
) -> Result<(), Failure> {
    // The buffer outside the cap: serde's many small writes land in the
    // buffer's inline copy, and the cap counts 64 KiB chunks.
    let mut w = std::io::BufWriter::with_capacity(1 << 16, Capped::new(out));
    write(&mut w).map_err(|e| match std::io::Error::from(e) {
        io if io.kind() == std::io::ErrorKind::BrokenPipe => Failure::BrokenPipe,
        io => Failure::from(io),
    })?;
    w.write_all(b"\n")?;
    w.flush()?;
    Ok(())
}

/// Writes `bytes` to `path` (see [`atomic_write_with`]).
pub fn atomic_write(path: &Path, bytes: &[u8]) -> Result<(), String> {
    atomic_write_with(path, |w| w.write_all(bytes))
}

/// Streams `write` into `path`:
/// - a regular file (or none yet) gets a temporary file beside it, created
///   exclusively under a random name (never through a link planted at
///   that name), synced and renamed over it, with the mode and owner of
///   the file it replaces; any failure — in `write`, the sync or the
///   rename — removes the temporary file and leaves `path` as it was, and
///   a process killed half-way leaves `path` whole too (and at worst a
///   `.NAME.RANDOM.tmp` beside it);
/// - a symbolic link is followed: the file it names is replaced, the link
///   stays (a link to nothing is refused);
/// - a device, FIFO or other non-regular file (`/dev/null`, `/dev/stdout`)
///   is written directly, never replaced, and its write errors are
///   reported (`/dev/full`: no space left on device);
/// - a folder is refused.
pub fn atomic_write_with(
    path: &Path,
    write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<(), String> {
    let shown = path.display();
    let fail = |e: std::io::Error| {
        limit_message(&e, &format!("`{shown}`"))
            .unwrap_or_else(|| format!("cannot write `{shown}`: {e}"))
    };
    match target(path)? {
        Target::Direct => {
            let f = open_direct(path).map_err(fail)?;
            let mut w = std::io::BufWriter::with_capacity(1 << 16, Capped::new(f));
            write(&mut w).and_then(|()| w.flush()).map_err(fail)
        }
        Target::Replace { file, like } => replace(&file, like.as_ref(), write).map_err(fail),
    }
}

/// How an output path is written.
enum Target {
    /// Opened and written as it is (a device, FIFO, …).
    Direct,
    /// A temporary file renamed over `file` (which may not exist yet);
    /// `like`: the metadata of the file replaced.
    Replace {
        file: PathBuf,
        like: Option<std::fs::Metadata>,
    },
}

fn target(path: &Path) -> Result<Target, String> {
    let shown = path.display();
    if path.file_name().is_none() {
        return Err(format!("`{shown}` is not a file path"));
    }
    let link = match std::fs::symlink_metadata(path) {
        Ok(m) => m,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            return Ok(Target::Replace {
                file: path.to_path_buf(),
                like: None,
            });
        }
        Err(e) => return Err(format!("cannot write `{shown}`: {e}")),
    };
    let meta = if link.file_type().is_symlink() {
        match std::fs::metadata(path) {
            Ok(m) => m,
            Err(_) => {
                let to = std::fs::read_link(path).unwrap_or_default();
                return Err(format!(
                    "cannot write `{shown}`: it is a symbolic link to `{}`, which does not exist",
                    to.display()
                ));
            }
        }
    } else {
        link
    };
    match FileKind::of(meta.file_type()) {
        FileKind::Folder => Err(format!("cannot write `{shown}`: it is a folder")),
        FileKind::File => {
            let file =
                std::fs::canonicalize(path).map_err(|e| format!("cannot write `{shown}`: {e}"))?;
            Ok(Target::Replace {
                file,
                like: Some(meta),
            })
        }
        _ => Ok(Target::Direct),
    }
}

/// Opens an existing non-regular file for writing (no create, no rename).
fn open_direct(path: &Path) -> std::io::Result<std::fs::File> {
    let mut o = std::fs::OpenOptions::new();
    o.write(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        o.custom_flags(libc::O_NOCTTY);
    }
    o.open(path)
}

fn replace(
    file: &Path,
    like: Option<&std::fs::Metadata>,
    write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> std::io::Result<()> {
    let dir = file
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir)?;
    let (tmp, f) = create_temporary(dir, file)?;
    let run = || -> std::io::Result<()> {
        let mut w = std::io::BufWriter::with_capacity(1 << 16, Capped::new(f));
        write(&mut w)?;
        let f = w.into_inner().map_err(|e| e.into_error())?.inner;
        if let Some(m) = like {
            keep_mode_and_owner(&f, m)?;
        }
        f.sync_all()?;
        std::fs::rename(&tmp, file)
    };
    run().inspect_err(|_| {
        let _ = std::fs::remove_file(&tmp);
    })
}

/// Creates `.NAME.RANDOM.tmp` in `dir` exclusively (`O_CREAT|O_EXCL`,
/// and `O_NOFOLLOW`): a file or link already at that name is never opened,
/// another name is tried.
fn create_temporary(dir: &Path, file: &Path) -> std::io::Result<(PathBuf, std::fs::File)> {
    let name = file
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let mut last = None;
    for _ in 0..64 {
        let tmp = dir.join(format!(".{name}.{:016x}.tmp", random()));
        match open_exclusive(&tmp) {
            Ok(f) => return Ok((tmp, f)),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => last = Some(e),
            Err(e) => return Err(e),
        }
    }
    Err(last.unwrap_or_else(|| std::io::Error::other("no temporary file name is free")))
}

/// Creates `path`, failing if anything (a file, a link) is already there.
fn open_exclusive(path: &Path) -> std::io::Result<std::fs::File> {
    let mut o = std::fs::OpenOptions::new();
    o.write(true).create_new(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        o.custom_flags(libc::O_NOFOLLOW | libc::O_CLOEXEC)
            .mode(0o666);
    }
    o.open(path)
}

/// A number no one can guess in advance: the standard library's per-process
/// random hash keys, mixed with a counter and the clock.
fn random() -> u64 {
    use std::hash::{BuildHasher, Hasher};
    use std::sync::atomic::{AtomicU64, Ordering};
    static COUNT: AtomicU64 = AtomicU64::new(0);
    let mut h = std::collections::hash_map::RandomState::new().build_hasher();
    h.write_u64(COUNT.fetch_add(1, Ordering::Relaxed));
    h.write_u32(std::process::id());
    if let Ok(t) = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH) {
        h.write_u128(t.as_nanos());
    }
    h.finish()
}

/// Gives the new file the permissions (and, where allowed, the owner and
/// group) of the file it replaces.
fn keep_mode_and_owner(f: &std::fs::File, like: &std::fs::Metadata) -> std::io::Result<()> {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        // Only root may give a file away; for anyone else the new file is
        // theirs, as with any editor that saves by renaming.
        let _ = std::os::unix::fs::fchown(f, Some(like.uid()), Some(like.gid()));
    }
    f.set_permissions(like.permissions())
}

/// Refuses to write `out` when the run read that file (an input, an
/// include, a YAML file, a mesh, a configuration: any name or link of the
/// same file), except `allowed` (the input of `--in-place`).
pub fn refuse_inputs(
    out: &Path,
    reader: &Reader,
    allowed: Option<&Path>,
    code: crate::diag::Code,
) -> Result<(), Box<crate::diag::Diagnostic>> {
    let Some(read_as) = reader.was_read(out) else {
        return Ok(());
    };
    if allowed.is_some_and(|a| FileKey::of(a).is_some() && FileKey::of(a) == FileKey::of(out)) {
        return Ok(());
    }
    let msg = if read_as == out {
        format!("refusing to overwrite the input `{}`", out.display())
    } else {
        format!(
            "refusing to overwrite `{}`: it is `{}`, which this run read",
            out.display(),
            read_as.display()
        )
    };
    Err(Box::new(crate::diag::Diagnostic::new(code, msg)))
}

/// Where a command writes: `None` for stdout (`-o -` or no `-o`), or an
/// error diagnostic with `code` when the output path is the input file
/// (checked before reading; [`refuse_inputs`] checks every file read).
pub fn output_target<'a>(
    output: Option<&'a Path>,
    input: &Path,
    code: crate::diag::Code,
) -> Result<Option<&'a Path>, Box<crate::diag::Diagnostic>> {
    let out = output.filter(|p| *p != Path::new("-"));
    match out {
        Some(o) if FileKey::of(o).is_some() && FileKey::of(o) == FileKey::of(input) => {
            Err(Box::new(crate::diag::Diagnostic::new(
                code,
                format!("refusing to overwrite the input `{}`", o.display()),
            )))
        }
        _ => Ok(out),
    }
}

/// Prints a refusal to write (a diagnostic without a position) and gives
/// the exit status 2.
pub fn print_refusal(d: &crate::diag::Diagnostic) -> i32 {
    let style = crate::diag::render::HumanStyle { color: false };
    let sources = crate::source::SourceMap::default();
    eprintln!("{}", crate::diag::render::human(d, &sources, style));
    super::EXIT_ERROR
}

/// Writes a report's text to `out` (atomically) or to stdout; `Err(status)`
/// after printing why not (`out` is a file the run read, or the write failed).
pub fn write_report(
    out: Option<&Path>,
    reader: &Reader,
    text: &str,
) -> Result<Result<(), i32>, Failure> {
    match out {
        Some(o) => {
            if let Err(d) =
                refuse_inputs(o, reader, None, crate::diag::codes::REPORT_OUTPUT_IS_INPUT)
            {
                return Ok(Err(print_refusal(&d)));
            }
            match atomic_write(o, text.as_bytes()) {
                Ok(()) => Ok(Ok(())),
                Err(e) => Ok(Err(write_failed(&e))),
            }
        }
        None => print(text).map(Ok),
    }
}

/// [`output_target`] for the report commands: the refusal printed, exit 2.
pub fn report_target<'a>(output: Option<&'a Path>, input: &Path) -> Result<Option<&'a Path>, i32> {
    output_target(output, input, crate::diag::codes::REPORT_OUTPUT_IS_INPUT)
        .map_err(|d| print_refusal(&d))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Result;

    fn scratch(name: &str) -> Result<std::path::PathBuf> {
        let d = std::env::temp_dir().join(format!("capstan-output-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d)?;
        Ok(d)
    }

    fn leftovers(dir: &Path) -> Result<Vec<String>> {
        let mut out = Vec::new();
        for e in std::fs::read_dir(dir)? {
            let n = e?.file_name().to_string_lossy().into_owned();
            if n.ends_with(".tmp") {
                out.push(n);
            }
        }
        Ok(out)
    }

    #[test]
    fn a_writer_failing_half_way_leaves_the_old_file() -> Result<()> {
        let dir = scratch("fail")?;
        let out = dir.join("robot.xml");
        std::fs::write(&out, "OLD")?;
        let r = atomic_write_with(&out, |w| {
            w.write_all(&[b'x'; 200_000])?;
            Err(std::io::Error::other("disk full"))
        });
        assert!(r.is_err_and(|e| e.contains("disk full")));
        assert_eq!(std::fs::read_to_string(&out)?, "OLD");
        assert_eq!(leftovers(&dir)?, Vec::<String>::new());
        Ok(())
    }

    #[test]
    fn a_successful_write_replaces_the_file_whole() -> Result<()> {
        let dir = scratch("ok")?;
        let out = dir.join("robot.xml");
        std::fs::write(&out, "OLD")?;
        assert_eq!(atomic_write_with(&out, |w| w.write_all(b"NEW")), Ok(()));
        assert_eq!(std::fs::read_to_string(&out)?, "NEW");
        assert_eq!(leftovers(&dir)?, Vec::<String>::new());
        Ok(())
    }

    #[cfg(unix)]
    #[test]
    fn a_planted_link_is_never_opened() -> Result<()> {
        let dir = scratch("planted")?;
        let victim = dir.join("victim");
        std::fs::write(&victim, "V")?;
        let tmp = dir.join(".out.tmp");
        std::os::unix::fs::symlink(&victim, &tmp)?;
        let e = open_exclusive(&tmp).err().map(|e| e.kind());
        assert_eq!(e, Some(std::io::ErrorKind::AlreadyExists));
        assert_eq!(std::fs::read_to_string(&victim)?, "V");
        // temporary names differ from run to run and call to call
        assert_ne!(random(), random());
        Ok(())
    }

    #[test]
    fn a_folder_is_never_replaced() -> Result<()> {
        let dir = scratch("dir")?;
        let out = dir.join("robot.xml");
        std::fs::create_dir(&out)?;
        std::fs::write(out.join("keep"), "K")?;
        assert!(atomic_write(&out, b"NEW").is_err());
        assert_eq!(std::fs::read_to_string(out.join("keep"))?, "K");
        assert_eq!(leftovers(&dir)?, Vec::<String>::new());
        Ok(())
    }
}
