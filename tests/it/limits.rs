//! Every resource limit (docs/limits.md) is tested by a file that exceeds
//! it: the run exits 1 with an X003 diagnostic that names the limit and has
//! a position, and it stays small in memory. Each run goes through
//! `/usr/bin/time -v` (a peer: Debian's `time`) and its peak RSS is checked
//! against a bound far below what the unlimited input would need; the times
//! are printed and kept in BENCHMARKS.md (`bash bench/limits.sh`), not
//! asserted.

use crate::common;

use common::peers::{require_peer, tool};
use std::path::{Path, PathBuf};
use std::process::Command;

/// Peak RSS any limited run may reach.
const RSS_BOUND_KB: u64 = 150 * 1024;

struct Case {
    limit: &'static str,
    file: PathBuf,
    flags: Vec<String>,
    /// The diagnostic has a line and column (false only for a file refused
    /// before it is read).
    located: bool,
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn xacro_doc(body: &str) -> String {
    format!(
        "<?xml version=\"1.0\"?>\n<robot name=\"r\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">\n{body}\n  <link name=\"base\"/>\n</robot>\n"
    )
}

fn cases(dir: &Path) -> Vec<Case> {
    let repo = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let finger = repo.join("examples/tsai-lee-finger.urdf");
    let case = |limit, file: PathBuf, flags: &[&str], located| Case {
        limit,
        file,
        flags: flags.iter().map(|s| s.to_string()).collect(),
        located,
    };
    let chain = capstan::bench_gen::urdf(&capstan::bench_gen::Options::chain(2000));
    let tendon_chain = capstan::bench_gen::mechanism_urdf(
        &capstan::coupling::bench::chain(200),
        "tendon_chain_200",
    );
    let deep_expr = format!("{}1{}", "(".repeat(300), ")".repeat(300));
    let long_expr = format!("1{}", "+1".repeat(600_000));
    vec![
        case(
            "max-file-size",
            finger.clone(),
            &["--max-file-size", "1000"],
            false,
        ),
        case(
            "max-xml-depth",
            repo.join("tests/bad/deep_nesting.urdf"),
            &[],
            true,
        ),
        case(
            "max-xml-nodes",
            write(dir, "chain.urdf", &chain),
            &["--max-xml-nodes", "5000"],
            true,
        ),
        case(
            "max-include-depth",
            write(
                dir,
                "self_include.urdf.xacro",
                &xacro_doc("  <xacro:include filename=\"self_include.urdf.xacro\"/>"),
            ),
            &[],
            true,
        ),
        case(
            "max-macro-depth",
            write(
                dir,
                "recursive_macro.urdf.xacro",
                &xacro_doc("  <xacro:macro name=\"m\"><xacro:m/></xacro:macro>\n  <xacro:m/>"),
            ),
            &[],
            true,
        ),
        case(
            "max-expand-nodes",
            write(
                dir,
                "doubling.urdf.xacro",
                &xacro_doc(
                    "  <xacro:macro name=\"d\" params=\"n\"><xacro:if value=\"${n > 0}\"><xacro:d n=\"${n-1}\"/><xacro:d n=\"${n-1}\"/></xacro:if><x/></xacro:macro>\n  <xacro:d n=\"40\"/>",
                ),
            ),
            &["--max-expand-nodes", "200000"],
            true,
        ),
        case(
            "max-expr-len",
            write(
                dir,
                "long_expr.urdf.xacro",
                &xacro_doc(&format!("  <link name=\"l${{{long_expr}}}\"/>")),
            ),
            &[],
            true,
        ),
        case(
            "max-expr-depth",
            write(
                dir,
                "deep_expr.urdf.xacro",
                &xacro_doc(&format!("  <link name=\"l${{{deep_expr}}}\"/>")),
            ),
            &[],
            true,
        ),
        case(
            "max-expr-steps",
            write(
                dir,
                "slow_expr.urdf.xacro",
                &xacro_doc(
                    "  <link name=\"l${python.len([x for x in python.range(5000) for y in python.range(5000)])}\"/>",
                ),
            ),
            &["--max-expr-steps", "100000"],
            true,
        ),
        case(
            "max-expr-size",
            write(
                dir,
                "big_expr.urdf.xacro",
                &xacro_doc("  <link name=\"l${'ab' * 1000000000}\"/>"),
            ),
            &[],
            true,
        ),
        case("max-pulleys", finger.clone(), &["--max-pulleys", "3"], true),
        case("max-wraps", finger, &["--max-wraps", "4"], true),
        case(
            "max-analysis-time",
            write(dir, "tendon_chain.urdf", &tendon_chain),
            &["--max-analysis-time", "0.001"],
            true,
        ),
        case(
            "max-analysis-memory",
            dir.join("tendon_chain.urdf"),
            &["--max-analysis-memory", "100000"],
            true,
        ),
    ]
}

/// Peak RSS in kB from `/usr/bin/time -v`'s report.
fn max_rss_kb(stderr: &str) -> Option<u64> {
    stderr
        .lines()
        .find_map(|l| l.trim().strip_prefix("Maximum resident set size (kbytes):"))
        .and_then(|v| v.trim().parse().ok())
}

fn elapsed(stderr: &str) -> Option<&str> {
    stderr.lines().find_map(|l| {
        l.trim()
            .strip_prefix("Elapsed (wall clock) time (h:mm:ss or m:ss):")
            .map(str::trim)
    })
}

#[test]
fn every_limit_is_reported_by_name_and_bounded() {
    let time = require_peer("/usr/bin/time (Debian time)", tool("time"));
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("limits");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let bin = env!("CARGO_BIN_EXE_capstan");
    for c in cases(&dir) {
        let mut args: Vec<String> = vec!["lint".into(), "--format".into(), "json".into()];
        args.extend(c.flags.iter().cloned());
        args.push(c.file.display().to_string());
        let out = match &time {
            Some(t) => Command::new(t).arg("-v").arg(bin).args(&args).output(),
            None => Command::new(bin).args(&args).output(),
        }
        .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{}: {stderr}", c.limit);
        let v: serde_json::Value = serde_json::from_slice(&out.stdout)
            .unwrap_or_else(|e| panic!("{}: JSON: {e}", c.limit));
        let needle = format!("limit `{}` exceeded", c.limit);
        let diags = v["diagnostics"].as_array().unwrap();
        let d = diags
            .iter()
            .find(|d| d["message"].as_str().is_some_and(|m| m.contains(&needle)))
            .unwrap_or_else(|| panic!("{}: no diagnostic naming it in {v}", c.limit));
        assert_eq!(d["code"], "X003", "{}", c.limit);
        assert!(
            d["help"]
                .as_str()
                .is_some_and(|h| h.contains(&format!("--{}", c.limit))),
            "{}: help should name the flag: {d}",
            c.limit
        );
        if c.located {
            assert!(
                d["location"]["line"].as_u64().is_some_and(|l| l >= 1)
                    && d["location"]["column"].as_u64().is_some_and(|c| c >= 1),
                "{}: no position: {d}",
                c.limit
            );
        }
        if time.is_some() {
            let rss = max_rss_kb(&stderr).unwrap_or_else(|| panic!("no RSS in {stderr}"));
            println!(
                "{:<18} {:>8} kB  {}",
                c.limit,
                rss,
                elapsed(&stderr).unwrap_or("?")
            );
            assert!(
                rss < RSS_BOUND_KB,
                "{}: peak RSS {rss} kB over {RSS_BOUND_KB} kB",
                c.limit
            );
        }
    }
}

#[test]
fn a_bad_analysis_time_is_a_usage_error() {
    let out = Command::new(env!("CARGO_BIN_EXE_capstan"))
        .args([
            "lint",
            "--max-analysis-time",
            "nan",
            "examples/tsai-lee-finger.urdf",
        ])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--max-analysis-time"));
}

#[test]
fn default_limits_leave_the_examples_alone() {
    let out = Command::new(env!("CARGO_BIN_EXE_capstan"))
        .args(["lint", "examples"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(!text.contains("X003"), "{text}");
}
