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
