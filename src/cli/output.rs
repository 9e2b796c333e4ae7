//! Writing to stdout: a closed pipe (`capstan lint | head`) ends the run
//! quietly instead of panicking.

use std::io::Write;
use std::path::Path;

pub enum Failure {
    BrokenPipe,
    Usage(String),
}

impl From<std::io::Error> for Failure {
    fn from(e: std::io::Error) -> Failure {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            Failure::BrokenPipe
        } else {
            Failure::Usage(format!("cannot write output: {e}"))
        }
    }
}

/// Writes all of `text` to stdout.
pub fn print(text: &str) -> Result<(), Failure> {
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes())?;
    out.flush()?;
    Ok(())
}

/// Streams a JSON value to stdout, compact, with a final newline, without
/// building the text in memory first (analysis reports of large mechanisms
/// are hundreds of megabytes).
pub fn print_json(v: &serde_json::Value) -> Result<(), Failure> {
    let out = std::io::stdout().lock();
    let mut w = std::io::BufWriter::with_capacity(1 << 16, out);
    serde_json::to_writer(&mut w, v).map_err(|e| {
        if e.io_error_kind() == Some(std::io::ErrorKind::BrokenPipe) {
            Failure::BrokenPipe
        } else {
            Failure::Usage(format!("cannot write output: {e}"))
        }
    })?;
    w.write_all(b"\n")?;
    w.flush()?;
    Ok(())
}

/// Whether `a` and `b` name the same existing file.
pub fn same_file(a: &Path, b: &Path) -> bool {
    match (std::fs::canonicalize(a), std::fs::canonicalize(b)) {
        (Ok(x), Ok(y)) => x == y,
        _ => false,
    }
}

/// Writes `bytes` to a temporary file in `path`'s folder, then renames it.
pub fn atomic_write(path: &Path, bytes: &[u8]) -> Result<(), String> {
    let dir = path
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let name = path
        .file_name()
        .ok_or_else(|| format!("`{}` is not a file path", path.display()))?;
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let tmp = dir.join(format!(
        ".{}.{}.tmp",
        name.to_string_lossy(),
        std::process::id()
    ));
    let write = || -> std::io::Result<()> {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    };
    write().map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        format!("cannot write `{}`: {e}", path.display())
    })
}

/// Where a command writes: `None` for stdout (`-o -` or no `-o`), or an
/// error diagnostic with `code` when the output path is the input file.
pub fn output_target<'a>(
    output: Option<&'a Path>,
    input: &Path,
    code: &'static str,
) -> Result<Option<&'a Path>, Box<crate::diag::Diagnostic>> {
    let out = output.filter(|p| *p != Path::new("-"));
    match out {
        Some(o) if same_file(o, input) => Err(Box::new(crate::diag::Diagnostic::error(
            code,
            format!("refusing to overwrite the input `{}`", o.display()),
        ))),
        _ => Ok(out),
    }
}

/// Writes a report's text to `out` (atomically) or to stdout; `Err(status)`
/// after printing why not.
pub fn write_report(out: Option<&Path>, text: &str) -> Result<Result<(), i32>, Failure> {
    match out {
        Some(o) => match atomic_write(o, text.as_bytes()) {
            Ok(()) => Ok(Ok(())),
            Err(e) => {
                eprintln!("capstan: error: {e}");
                Ok(Err(super::EXIT_ERROR))
            }
        },
        None => print(text).map(Ok),
    }
}

/// [`output_target`] for the report commands: the refusal printed, exit 2.
pub fn report_target<'a>(output: Option<&'a Path>, input: &Path) -> Result<Option<&'a Path>, i32> {
    output_target(output, input, crate::lint::codes::REPORT_OUTPUT_IS_INPUT).map_err(|d| {
        let style = crate::diag::render::HumanStyle { color: false };
        let sources = crate::source::SourceMap::default();
        eprintln!("{}", crate::diag::render::human(&d, &sources, style));
        super::EXIT_ERROR
    })
}
