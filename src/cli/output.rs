//! Writing to stdout: a closed pipe (`capstan lint | head`) ends the run
//! quietly instead of panicking.

use crate::source::{FileKey, Reader};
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

/// Streams the JSON document `write` writes to stdout, with a final newline,
/// without building the text in memory first (analysis reports of large
/// mechanisms are hundreds of megabytes); a closed pipe is
/// [`Failure::BrokenPipe`].
pub fn print_json(
    write: impl FnOnce(&mut dyn Write) -> serde_json::Result<()>,
) -> Result<(), Failure> {
    let out = std::io::stdout().lock();
    let mut w = std::io::BufWriter::with_capacity(1 << 16, out);
    write(&mut w).map_err(|e| {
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

/// Writes `bytes` to a temporary file in `path`'s folder, then renames it.
pub fn atomic_write(path: &Path, bytes: &[u8]) -> Result<(), String> {
    atomic_write_with(path, |w| w.write_all(bytes))
}

/// Streams `write` into a temporary file in `path`'s folder (same file
/// system, so the rename is atomic), syncs it and renames it over `path`.
/// Any failure — in `write`, the sync or the rename — removes the
/// temporary file and leaves `path` as it was; a process killed half-way
/// leaves `path` as it was too (and at worst a `.NAME.PID.tmp` beside it).
pub fn atomic_write_with(
    path: &Path,
    write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<(), String> {
    let dir = path
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let name = path
        .file_name()
        .ok_or_else(|| format!("`{}` is not a file path", path.display()))?;
    if path.is_dir() {
        return Err(format!("cannot write `{}`: it is a folder", path.display()));
    }
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let tmp = dir.join(format!(
        ".{}.{}.tmp",
        name.to_string_lossy(),
        std::process::id()
    ));
    let run = || -> std::io::Result<()> {
        let f = std::fs::File::create(&tmp)?;
        let mut w = std::io::BufWriter::with_capacity(1 << 16, f);
        write(&mut w)?;
        let f = w.into_inner().map_err(|e| e.into_error())?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    };
    run().map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        format!("cannot write `{}`: {e}", path.display())
    })
}

/// Refuses to write `out` when the run read that file (an input, an
/// include, a YAML file, a mesh, a configuration: any name or link of the
/// same file), except `allowed` (the input of `--in-place`).
pub fn refuse_inputs(
    out: &Path,
    reader: &Reader,
    allowed: Option<&Path>,
    code: &'static str,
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
    Err(Box::new(crate::diag::Diagnostic::error(code, msg)))
}

/// Where a command writes: `None` for stdout (`-o -` or no `-o`), or an
/// error diagnostic with `code` when the output path is the input file
/// (checked before reading; [`refuse_inputs`] checks every file read).
pub fn output_target<'a>(
    output: Option<&'a Path>,
    input: &Path,
    code: &'static str,
) -> Result<Option<&'a Path>, Box<crate::diag::Diagnostic>> {
    let out = output.filter(|p| *p != Path::new("-"));
    match out {
        Some(o) if FileKey::of(o).is_some() && FileKey::of(o) == FileKey::of(input) => {
            Err(Box::new(crate::diag::Diagnostic::error(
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
                refuse_inputs(o, reader, None, crate::lint::codes::REPORT_OUTPUT_IS_INPUT)
            {
                return Ok(Err(print_refusal(&d)));
            }
            match atomic_write(o, text.as_bytes()) {
                Ok(()) => Ok(Ok(())),
                Err(e) => {
                    eprintln!("capstan: error: {e}");
                    Ok(Err(super::EXIT_ERROR))
                }
            }
        }
        None => print(text).map(Ok),
    }
}

/// [`output_target`] for the report commands: the refusal printed, exit 2.
pub fn report_target<'a>(output: Option<&'a Path>, input: &Path) -> Result<Option<&'a Path>, i32> {
    output_target(output, input, crate::lint::codes::REPORT_OUTPUT_IS_INPUT)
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
