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
