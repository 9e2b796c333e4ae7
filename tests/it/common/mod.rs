//! Helpers shared by the integration tests.
#![allow(dead_code)]

pub mod equilibrium;
pub mod mech11;
pub mod mjcf;
pub mod paper;
pub mod peers;

use std::process::{Command, Output};

/// Runs the capstan binary under test with `args` to completion.
pub fn capstan(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_capstan"))
        .args(args)
        .output()
        .unwrap()
}

/// The path of `examples/NAME` as a string argument.
pub fn example(name: &str) -> String {
    peers::repo_dir()
        .join("examples")
        .join(name)
        .display()
        .to_string()
}

/// Waits for `child` at most `limit`, polling every 20 ms; kills and reaps
/// it and gives `None` when it has not finished by then (a test of a hang
/// fails with a message instead of hanging the suite).
pub fn wait_at_most(
    child: &mut std::process::Child,
    limit: std::time::Duration,
) -> Option<std::process::ExitStatus> {
    let start = std::time::Instant::now();
    loop {
        if let Some(st) = child.try_wait().unwrap() {
            return Some(st);
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            return None;
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
}
