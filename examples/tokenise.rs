//! The floor for `capstan lint`'s throughput (issue 14 item 2): quick-xml
//! reading every event of a file and doing nothing else, the way
//! `bench/compare.py` times it against `capstan lint` on the same bytes.
//!
//! `cargo run --release --example tokenise -- FILE` prints the event count.

use quick_xml::Reader;
use quick_xml::events::Event;
use std::process::ExitCode;

fn main() -> ExitCode {
    let Some(path) = std::env::args_os().nth(1) else {
        eprintln!("usage: tokenise FILE");
        return ExitCode::from(2);
    };
    let bytes = match std::fs::read(&path) {
        Ok(b) => b,
        Err(e) => {
            eprintln!("tokenise: {}: {e}", path.to_string_lossy());
            return ExitCode::FAILURE;
        }
    };
    let mut reader = Reader::from_reader(bytes.as_slice());
    let mut events = 0u64;
    let mut attributes = 0u64;
    let mut buf = Vec::new();
    loop {
        match reader.read_event_into(&mut buf) {
            Ok(Event::Eof) => break,
            Ok(Event::Start(e) | Event::Empty(e)) => {
                events += 1;
                attributes += e.attributes().filter(Result::is_ok).count() as u64;
            }
            Ok(_) => events += 1,
            Err(e) => {
                eprintln!("tokenise: {e}");
                return ExitCode::FAILURE;
            }
        }
        buf.clear();
    }
    println!("{events} events, {attributes} attributes");
    ExitCode::SUCCESS
}
