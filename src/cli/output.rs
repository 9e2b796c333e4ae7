//! Writing to stdout: a closed pipe (`capstan lint | head`) ends the run
//! quietly instead of panicking.

use std::io::Write;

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
