//! Writes a large valid URDF to stdout, for benchmarks.
//!
//! ```sh
//! cargo run --release --example gen_robot -- chain 20000 > chain.urdf
//! cargo run --release --example gen_robot -- wide 20000 [BRANCHING=10] > wide.urdf
//! cargo run --release --example gen_robot -- chain 20000 --mesh > chain_mesh.urdf
//! cargo run --release --example gen_robot -- tendon-chain 1000 > tendons.urdf  (n joints, n+1 open tendons)
//! ```
//!
//! `--mesh` makes each visual a `<mesh filename="meshes/link.stl"/>`
//! relative to the URDF (create that file to keep the lint clean).
//! See `bench/testgen/`.

#[path = "../bench/testgen/mod.rs"]
mod testgen;

use std::io::Write;
use std::process::ExitCode;
use testgen::robot::{Options, urdf};

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mesh = args.iter().any(|a| a == "--mesh");
    let pos: Vec<&str> = args
        .iter()
        .filter(|a| !a.starts_with("--"))
        .map(String::as_str)
        .collect();
    let num = |i: usize, default: Option<usize>| -> Option<usize> {
        pos.get(i).map_or(default, |s| s.parse().ok())
    };
    if let (Some("tendon-chain"), Some(n)) = (pos.first().copied(), num(1, None)) {
        let m = testgen::mechanism::chain(n);
        let text = testgen::robot::mechanism_urdf(&m, &format!("tendon_chain_{n}"));
        let mut out = std::io::stdout().lock();
        return match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
            Ok(()) => ExitCode::SUCCESS,
            Err(_) => ExitCode::FAILURE,
        };
    }
    let opts = match (pos.first().copied(), num(1, None)) {
        (Some("chain"), Some(n)) if pos.len() == 2 => Options::chain(n),
        (Some("wide"), Some(n)) if pos.len() <= 3 => match num(2, Some(10)) {
            Some(b) if b >= 1 => Options::wide(n, b),
            _ => return usage(),
        },
        _ => return usage(),
    };
    let text = urdf(&Options { mesh, ..opts });
    let mut out = std::io::stdout().lock();
    if out
        .write_all(text.as_bytes())
        .and_then(|()| out.flush())
        .is_err()
    {
        return ExitCode::FAILURE;
    }
    ExitCode::SUCCESS
}

fn usage() -> ExitCode {
    eprintln!("usage: gen_robot (chain N | wide N [BRANCHING] | tendon-chain N) [--mesh]");
    ExitCode::from(2)
}
