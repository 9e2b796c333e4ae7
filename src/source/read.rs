//! Reading input files. Every file a run reads — the robot, xacro
//! includes, `load_yaml` files, meshes, `capstan.toml` — goes through one
//! [`Reader`], so that
//! - the size limit (`--max-file-size`) holds for every one of them, counted
//!   while reading (a `/proc` file or a growing file reports a size that
//!   is not what it gives);
//! - only regular files are read: a folder, FIFO, device or socket is
//!   refused with a message saying what it is, and nothing blocks on one
//!   (the path is checked first, then opened non-blocking and the opened
//!   handle checked again, so a file swapped in between is caught too);
//! - every file read is recorded (device and inode), so a writer can refuse
//!   to overwrite any of a run's inputs, not only the file named on the
//!   command line.

use std::collections::BTreeMap;
use std::fmt;
use std::io::{self, Read};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};

/// What a path that is not a regular file is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FileKind {
    File,
    Folder,
    Fifo,
    CharDevice,
    BlockDevice,
    Socket,
    Other,
}

impl FileKind {
    pub fn of(t: std::fs::FileType) -> FileKind {
        #[cfg(unix)]
        {
            use std::os::unix::fs::FileTypeExt;
            if t.is_fifo() {
                return FileKind::Fifo;
            }
            if t.is_char_device() {
                return FileKind::CharDevice;
            }
            if t.is_block_device() {
                return FileKind::BlockDevice;
            }
            if t.is_socket() {
                return FileKind::Socket;
            }
        }
        if t.is_file() {
            FileKind::File
        } else if t.is_dir() {
            FileKind::Folder
        } else {
            FileKind::Other
        }
    }

    /// "a folder", "a FIFO (named pipe)", …
    pub fn describe(self) -> &'static str {
        match self {
            FileKind::File => "a file",
            FileKind::Folder => "a folder",
            FileKind::Fifo => "a FIFO (named pipe)",
            FileKind::CharDevice => "a character device",
            FileKind::BlockDevice => "a block device",
            FileKind::Socket => "a socket",
            FileKind::Other => "not a regular file",
        }
    }
}

/// What a path names, following symbolic links: `None` when nothing is
/// there (or it cannot be looked at).
pub fn kind_of(path: &Path) -> Option<FileKind> {
    std::fs::metadata(path)
        .ok()
        .map(|m| FileKind::of(m.file_type()))
}

/// Why a file was not read.
#[derive(Debug)]
pub enum ReadError {
    /// Nothing at the path (or it cannot be opened).
    Io(io::Error),
    /// The path is a folder, FIFO, device or socket.
    NotAFile(FileKind),
    /// Larger than the limit: `size` as the file system reports it, or
    /// `None` when it reported less and reading found more.
    TooLarge { size: Option<u64>, limit: u64 },
}

impl ReadError {
    /// Whether nothing exists at the path.
    pub fn is_not_found(&self) -> bool {
        matches!(self, ReadError::Io(e) if e.kind() == io::ErrorKind::NotFound)
    }

    /// The limit message (`limit `max-file-size` exceeded: …`), for a file too large.
    pub fn limit_message(&self, path: &Path) -> Option<String> {
        self.too_large(path)
            .map(|what| format!("limit `max-file-size` exceeded: {what}"))
    }

    /// What was too large (`FILE is N bytes (limit M)`), for a file over
    /// `max-file-size`.
    pub fn too_large(&self, path: &Path) -> Option<String> {
        match self {
            ReadError::TooLarge { size, limit } => Some(format!(
                "{} is {} (limit {limit})",
                path.display(),
                describe_size(*size, *limit)
            )),
            _ => None,
        }
    }

    /// The error as an [`io::Error`] carrying this value (for the xacro
    /// `Files` trait); [`ReadError::from_io`] gets it back.
    pub fn into_io(self) -> io::Error {
        match self {
            ReadError::Io(e) => e,
            other => io::Error::other(other),
        }
    }

    /// The `ReadError` inside an [`io::Error`] made by [`ReadError::into_io`].
    pub fn from_io(e: &io::Error) -> Option<&ReadError> {
        e.get_ref().and_then(|r| r.downcast_ref::<ReadError>())
    }
}

impl fmt::Display for ReadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ReadError::Io(e) => write!(f, "{e}"),
            ReadError::NotAFile(k) => write!(f, "it is {}, not a file", k.describe()),
            ReadError::TooLarge { size, limit } => write!(
                f,
                "it is {}, over the size limit of {limit} (--max-file-size)",
                describe_size(*size, *limit)
            ),
        }
    }
}

impl std::error::Error for ReadError {}

fn describe_size(size: Option<u64>, limit: u64) -> String {
    match size {
        Some(n) => format!("{n} bytes"),
        None => format!("more than {limit} bytes"),
    }
}

/// A file's identity: device and inode (on other systems, its canonical path).
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct FileKey(Identity);

#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Identity {
    #[cfg(unix)]
    Inode(u64, u64),
    #[cfg_attr(unix, allow(dead_code))]
    Path(PathBuf),
}

impl FileKey {
    /// The identity of the file `path` names (following links).
    pub fn of(path: &Path) -> Option<FileKey> {
        let m = std::fs::metadata(path).ok()?;
        FileKey::from_metadata(&m, path)
    }

    #[cfg_attr(unix, allow(unused_variables))]
    fn from_metadata(m: &std::fs::Metadata, path: &Path) -> Option<FileKey> {
        #[cfg(unix)]
        {
            use std::os::unix::fs::MetadataExt;
            Some(FileKey(Identity::Inode(m.dev(), m.ino())))
        }
        #[cfg(not(unix))]
        {
            std::fs::canonicalize(path)
                .ok()
                .map(|p| FileKey(Identity::Path(p)))
        }
    }
}

/// Reads input files under one size limit and remembers which it read.
/// Clones share the record (one per run, across threads).
#[derive(Clone, Debug)]
pub struct Reader {
    max_size: u64,
    read: Arc<Mutex<BTreeMap<FileKey, PathBuf>>>,
    /// Bytes read over all files (what an output may be measured against).
    bytes: Arc<AtomicU64>,
}

/// The default of `--max-file-size` (256 MiB), which the driver's limits
/// start from.
pub const DEFAULT_MAX_FILE_SIZE: u64 = 256 * 1024 * 1024;

impl Default for Reader {
    fn default() -> Self {
        Reader::new(DEFAULT_MAX_FILE_SIZE)
    }
}

impl Reader {
    pub fn new(max_size: u64) -> Reader {
        Reader {
            max_size,
            read: Arc::default(),
            bytes: Arc::default(),
        }
    }

    /// The size limit in bytes.
    pub fn max_size(&self) -> u64 {
        self.max_size
    }

    /// How many bytes were read so far, over all files.
    pub fn bytes_read(&self) -> u64 {
        self.bytes.load(Ordering::Relaxed)
    }

    /// The bytes of the regular file at `path`, at most the size limit.
    pub fn read(&self, path: &Path) -> Result<Vec<u8>, ReadError> {
        // Refuse what the path names before opening it: opening some
        // devices has effects of its own.
        match std::fs::metadata(path) {
            Ok(m) => check_kind(FileKind::of(m.file_type()))?,
            Err(e) => return Err(ReadError::Io(e)),
        }
        let file = open_nonblocking(path).map_err(ReadError::Io)?;
        // The handle's own type and size: what was opened is what is read.
        let meta = file.metadata().map_err(ReadError::Io)?;
        check_kind(FileKind::of(meta.file_type()))?;
        if meta.len() > self.max_size {
            return Err(ReadError::TooLarge {
                size: Some(meta.len()),
                limit: self.max_size,
            });
        }
        let mut bytes = Vec::new();
        let cap = usize::try_from(meta.len()).unwrap_or(0).saturating_add(1);
        bytes.reserve(cap.min(1 << 26));
        file.take(self.max_size.saturating_add(1))
            .read_to_end(&mut bytes)
            .map_err(ReadError::Io)?;
        if bytes.len() as u64 > self.max_size {
            return Err(ReadError::TooLarge {
                size: None,
                limit: self.max_size,
            });
        }
        if let Some(key) = FileKey::from_metadata(&meta, path) {
            self.record(key, path);
        }
        self.bytes.fetch_add(bytes.len() as u64, Ordering::Relaxed);
        Ok(bytes)
    }

    /// [`Reader::read`] as UTF-8 text (invalid UTF-8 is an
    /// [`io::ErrorKind::InvalidData`] error).
    pub fn read_to_string(&self, path: &Path) -> Result<String, ReadError> {
        let bytes = self.read(path)?;
        String::from_utf8(bytes).map_err(|e| {
            ReadError::Io(io::Error::new(
                io::ErrorKind::InvalidData,
                format!(
                    "not UTF-8 text (invalid byte at {})",
                    e.utf8_error().valid_up_to()
                ),
            ))
        })
    }

    /// Records a file the run uses without reading it (a mesh the output
    /// refers to), so that it is refused as an output too.
    pub fn note(&self, path: &Path) {
        if let Some(key) = FileKey::of(path) {
            self.record(key, path);
        }
    }

    fn record(&self, key: FileKey, path: &Path) {
        if let Ok(mut m) = self.read.lock() {
            m.entry(key).or_insert_with(|| path.to_path_buf());
        }
    }

    /// The path under which the run read the file that `path` names, if it
    /// read it (same device and inode: links and other names count).
    pub fn was_read(&self, path: &Path) -> Option<PathBuf> {
        let key = FileKey::of(path)?;
        self.read.lock().ok()?.get(&key).cloned()
    }
}

fn check_kind(k: FileKind) -> Result<(), ReadError> {
    if k == FileKind::File {
        Ok(())
    } else {
        Err(ReadError::NotAFile(k))
    }
}

/// Opens for reading without blocking (a FIFO swapped in after the check
/// opens at once instead of waiting for a writer) and without making a
/// terminal the controlling one.
fn open_nonblocking(path: &Path) -> io::Result<std::fs::File> {
    let mut o = std::fs::OpenOptions::new();
    o.read(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        o.custom_flags(libc::O_NONBLOCK | libc::O_NOCTTY);
    }
    o.open(path)
}

/// The blocks [`warm_heap`] takes: each under glibc's size for a block
/// mapped on its own (128 KiB), so they come from the thread's heap.
const WARM_BLOCK: usize = 96 << 10;

/// Grows the calling thread's heap by about `bytes` in large steps before
/// its many small allocations. glibc gives a new thread an arena of its
/// own and extends it by the page, an `mprotect` call each time; blocks
/// taken and given back leave it extended. They are never written, so they
/// cost no memory (a page of each, for the allocator's header).
pub fn warm_heap(bytes: usize) {
    let blocks: Vec<Vec<u8>> = (0..bytes.div_ceil(WARM_BLOCK))
        .map(|_| std::hint::black_box(Vec::with_capacity(WARM_BLOCK)))
        .collect();
    drop(std::hint::black_box(blocks));
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("capstan-read-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn reads_regular_files_and_records_them() {
        let d = scratch("ok");
        let f = d.join("a.urdf");
        std::fs::write(&f, "<robot/>").unwrap();
        let r = Reader::new(100);
        assert_eq!(r.read(&f).unwrap(), b"<robot/>");
        assert_eq!(r.was_read(&f), Some(f.clone()));
        assert_eq!(r.was_read(&d.join("./a.urdf")), Some(f.clone()));
        assert_eq!(r.was_read(&d), None);
        // clones share the record
        let g = d.join("b.urdf");
        std::fs::write(&g, "x").unwrap();
        r.clone().read(&g).unwrap();
        assert!(r.was_read(&g).is_some());
    }

    #[test]
    fn the_limit_holds_for_every_file() {
        let d = scratch("big");
        let f = d.join("a.urdf");
        std::fs::write(&f, vec![b'x'; 101]).unwrap();
        let e = Reader::new(100).read(&f).unwrap_err();
        assert!(
            matches!(
                e,
                ReadError::TooLarge {
                    size: Some(101),
                    limit: 100
                }
            ),
            "{e:?}"
        );
        assert!(
            e.limit_message(&f)
                .unwrap()
                .starts_with("limit `max-file-size` exceeded")
        );
        assert!(Reader::new(101).read(&f).is_ok());
    }

    #[cfg(unix)]
    #[test]
    fn non_files_are_refused_without_blocking() {
        let d = scratch("kinds");
        let r = Reader::new(1 << 20);
        assert!(matches!(
            r.read(&d),
            Err(ReadError::NotAFile(FileKind::Folder))
        ));
        let e = r.read(Path::new("/dev/zero")).unwrap_err();
        assert!(
            matches!(e, ReadError::NotAFile(FileKind::CharDevice)),
            "{e:?}"
        );
        assert_eq!(e.to_string(), "it is a character device, not a file");
        let fifo = d.join("pipe");
        let ok = std::process::Command::new("mkfifo").arg(&fifo).status();
        if ok.is_ok_and(|s| s.success()) {
            assert!(matches!(
                r.read(&fifo),
                Err(ReadError::NotAFile(FileKind::Fifo))
            ));
        }
        assert!(r.read(&d.join("missing")).unwrap_err().is_not_found());
    }

    #[test]
    fn the_error_survives_the_trip_through_io_error() {
        let e = ReadError::TooLarge {
            size: None,
            limit: 4,
        }
        .into_io();
        assert!(matches!(
            ReadError::from_io(&e),
            Some(ReadError::TooLarge { .. })
        ));
    }
}
