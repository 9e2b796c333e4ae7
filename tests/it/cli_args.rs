//! Every command that reads xacro honours `--arg NAME:=VALUE` and the
//! nearest capstan.toml's `[xacro] args` the same way (issue 12 item 1):
//! for every subcommand and output format, the arg `prefix` of
//! tests/fixtures/args/robot/arm.urdf.xacro renames every link and joint,
//! so the output must name `p_j3` with `--arg prefix:=p_`, `cfg_j3` in the
//! folder whose capstan.toml sets it, the command line winning over the
//! configuration, and plain `j3` with `--no-config`.

use crate::common;
use common::peers::{describe, repo_dir};
use std::process::Command;

/// Every subcommand and output format that reads a robot.
const RUNS: &[&[&str]] = &[
    &["lint", "--format", "human"],
    &["lint", "--format", "json"],
    &["lint", "--format", "sarif"],
    &["lint", "--format", "github"],
    &["lint", "--format", "junit"],
    &["expand"],
    &["analyze", "--format", "text"],
    &["analyze", "--format", "json"],
    &["analyze", "--format", "yaml"],
    &["analyze", "--format", "html"],
    &["graph", "--format", "dot"],
    &["graph", "--format", "svg"],
    &["convert", "--to", "mjcf"],
    &["convert", "--to", "urdf"],
    &["convert", "--to", "yaml"],
    &["convert", "--to", "json"],
];

fn fixture(folder: &str) -> String {
    repo_dir()
        .join("tests/fixtures/args")
        .join(folder)
        .join("arm.urdf.xacro")
        .display()
        .to_string()
}

/// stdout of `capstan RUN FILE EXTRA…` (lint's findings exit 0 with --exit-zero).
fn output(run: &[&str], file: &str, extra: &[&str]) -> String {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_capstan"));
    cmd.args(run).arg(file).args(extra);
    if run[0] == "lint" {
        cmd.arg("--exit-zero");
    }
    let out = cmd
        .env_remove("ROS_PACKAGE_PATH")
        .env_remove("AMENT_PREFIX_PATH")
        .output()
        .expect("run capstan");
    assert!(
        out.status.success(),
        "capstan {run:?} {file} {extra:?}: {}",
        describe(&out)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// Whether the output names joint j3 with the prefix (the names are
/// quoted or delimited differently in each format, so look for the name).
fn names(text: &str, prefix: &str) -> bool {
    text.contains(&format!("{prefix}j3"))
}

#[test]
fn every_command_and_format_honours_arg_and_config() {
    let plain = fixture("robot");
    let configured = fixture("configured");
    let mut bad = Vec::new();
    for run in RUNS {
        let default = output(run, &plain, &[]);
        let with_arg = output(run, &plain, &["--arg", "prefix:=p_"]);
        let from_config = output(run, &configured, &[]);
        let arg_wins = output(run, &configured, &["--arg", "prefix:=p_"]);
        let no_config = output(run, &configured, &["--no-config"]);
        let checks = [
            (
                "names j3 without an arg",
                names(&default, "") && !names(&default, "p_"),
            ),
            (
                "--arg prefix:=p_ names p_j3",
                names(&with_arg, "p_") && with_arg != default,
            ),
            (
                "capstan.toml's prefix names cfg_j3",
                names(&from_config, "cfg_"),
            ),
            (
                "--arg wins over capstan.toml",
                names(&arg_wins, "p_") && !names(&arg_wins, "cfg_"),
            ),
            (
                "--no-config ignores capstan.toml",
                !names(&no_config, "cfg_") && names(&no_config, ""),
            ),
        ];
        for (what, ok) in checks {
            if !ok {
                bad.push(format!("capstan {}: {what}", run.join(" ")));
            }
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

/// `capstan expand`'s positional `NAME:=VALUE` (as the reference xacro
/// takes them) and `--arg` are the same args; a positional one given after
/// wins, as later args do.
#[test]
fn expand_takes_positional_mappings_and_arg_alike() {
    let plain = fixture("robot");
    let positional = output(&["expand"], &plain, &["prefix:=p_"]);
    let flag = output(&["expand"], &plain, &["--arg", "prefix:=p_"]);
    assert_eq!(positional, flag);
    let both = output(&["expand"], &plain, &["--arg", "prefix:=a_", "prefix:=b_"]);
    assert!(names(&both, "b_") && !names(&both, "a_"), "{both}");
}
