//! Every resource limit (docs/limits.md) is tested by a file that exceeds
//! it: the run exits 1 with an X003 diagnostic that names the limit and has
//! a position, and it stays small in memory. Each run goes through
//! `/usr/bin/time -v` (a peer: Debian's `time`) and its peak RSS is checked
//! against a bound far below what the unlimited input would need; the times
//! are printed and kept in BENCHMARKS.md (`bash bench/limits.sh`), not
//! asserted.

use crate::common;
use crate::testgen;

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
    let chain = testgen::robot::urdf(&testgen::robot::Options::chain(2000));
    let tendon_chain =
        testgen::robot::mechanism_urdf(&testgen::mechanism::chain(200), "tendon_chain_200");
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
        case(
            "max-expr-size",
            write(
                dir,
                "nested_lists.urdf.xacro",
                // 23 bytes of expression, 10^9 items in str().
                &xacro_doc("  <link name=\"l${[[[0]*1000]*1000]*1000}\"/>"),
            ),
            &[],
            true,
        ),
        case("max-expr-size", yaml_bomb(dir), &[], true),
        case(
            "max-glob-entries",
            glob_tree(dir),
            &["--max-glob-entries", "500"],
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

/// A billion laughs: nine aliases of nine aliases … of a 9-item list (a
/// 400-byte file whose `str()` has 9^10 items), loaded and written into a
/// link name.
fn yaml_bomb(dir: &Path) -> PathBuf {
    let mut y = String::from("a: &a [lol, lol, lol, lol, lol, lol, lol, lol, lol]\n");
    let mut prev = 'a';
    for n in 'b'..='j' {
        let refs = vec![format!("*{prev}"); 9].join(", ");
        y.push_str(&format!("{n}: &{n} [{refs}]\n"));
        prev = n;
    }
    write(dir, "lol.yaml", &y);
    write(
        dir,
        "yaml_bomb.urdf.xacro",
        &xacro_doc("  <link name=\"l${xacro.load_yaml('lol.yaml')}\"/>"),
    )
}

/// 30 folders of 30 folders with a file each, and an include of
/// `tree/*/*/*.xacro` (about 1000 entries to visit).
fn glob_tree(dir: &Path) -> PathBuf {
    for i in 0..30 {
        for j in 0..30 {
            let d = dir.join(format!("tree/d{i}/e{j}"));
            std::fs::create_dir_all(&d).unwrap();
            std::fs::write(
                d.join("m.xacro"),
                "<robot xmlns:xacro=\"http://www.ros.org/wiki/xacro\"/>",
            )
            .unwrap();
        }
    }
    write(
        dir,
        "glob.urdf.xacro",
        &xacro_doc("  <xacro:include filename=\"tree/*/*/*.xacro\"/>"),
    )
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

/// `capstan expand` reports the xacro limits like lint does: X003 on
/// stderr, exit 1 (a finding), nothing on stdout.
#[test]
fn expand_exits_1_on_a_limit() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("limits_expand");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let bin = env!("CARGO_BIN_EXE_capstan");
    for c in cases(&dir) {
        if !c.file.to_string_lossy().ends_with(".xacro") {
            continue;
        }
        let out = Command::new(bin)
            .arg("expand")
            .args(&c.flags)
            .arg(&c.file)
            .arg("--color=never")
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{}: {err}", c.limit);
        assert!(
            err.contains("error[X003]") && err.contains(&format!("limit `{}` exceeded", c.limit)),
            "{}: {err}",
            c.limit
        );
        assert!(out.stdout.is_empty(), "{}", c.limit);
    }
}

/// A chain of 100,000 lazy properties (`p1 = ${p0+1}` …) stops at the
/// evaluation-depth guard at once, in a few MB, where it took minutes and
/// hundreds of MB (the reference stops at about 150 with a RecursionError);
/// 100,000 independent lazy properties expand in time linear in their
/// number (the expander used to shift the parent's child list at every
/// removed property).
#[test]
fn lazy_property_chains_stop_at_the_depth_guard() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("limits_lazy");
    std::fs::create_dir_all(&dir).unwrap();
    let mut chain = String::from("  <xacro:property name=\"p0\" value=\"0\"/>\n");
    let mut flat = String::new();
    for i in 1..100_000 {
        chain.push_str(&format!(
            "  <xacro:property name=\"p{i}\" value=\"${{p{}+1}}\"/>\n",
            i - 1
        ));
        flat.push_str(&format!(
            "  <xacro:property name=\"p{i}\" value=\"${{{i}*2}}\"/>\n"
        ));
    }
    chain.push_str("  <link name=\"l${p99999}\"/>");
    flat.push_str("  <link name=\"l${p99999}\"/>");
    let bin = env!("CARGO_BIN_EXE_capstan");
    let run = |name: &str, body: &str| {
        let f = write(&dir, name, &xacro_doc(body));
        Command::new(bin)
            .args(["expand", "--color=never"])
            .arg(f)
            .output()
            .unwrap()
    };
    let out = run("chain.urdf.xacro", &chain);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(
        err.contains("limit `expr-eval-depth` exceeded: lazy properties nested"),
        "{err}"
    );
    let out = run("flat.urdf.xacro", &flat);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(String::from_utf8_lossy(&out.stdout).contains("<link name=\"l199998\"/>"));
}

/// docs/limits.md is the list of every limit: each `Limit` is a row (with
/// its flag in the first table, or in the guards' table when it has none),
/// and every `--max-…` flag of the command line is a `Limit` whose default
/// in the help is the one the page gives.
#[test]
fn docs_limits_lists_every_limit_with_its_default() {
    use capstan::diag::Limit;
    let doc = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/limits.md"))
        .unwrap();
    let rows: Vec<&str> = doc.lines().filter(|l| l.starts_with("| `")).collect();
    let row = |l: Limit| {
        let key = if l.has_flag() {
            format!("| `--{} ", l.name())
        } else {
            format!("| `{}` |", l.name())
        };
        rows.iter().find(|r| r.starts_with(&key)).copied()
    };
    for l in Limit::ALL {
        assert!(
            row(l).is_some(),
            "docs/limits.md has no row for {}",
            l.name()
        );
    }
    let help = Command::new(env!("CARGO_BIN_EXE_capstan"))
        .args(["lint", "--help"])
        .output()
        .unwrap();
    let help = String::from_utf8(help.stdout).unwrap();
    let mut flags = 0;
    for line in help.lines().map(str::trim) {
        let Some(rest) = line.strip_prefix("--max-") else {
            continue;
        };
        flags += 1;
        let name = format!("max-{}", rest.split_whitespace().next().unwrap());
        let l = Limit::ALL
            .into_iter()
            .find(|l| l.name() == name)
            .unwrap_or_else(|| panic!("--{name} is no Limit"));
        assert!(l.has_flag(), "{name}");
        let default = line
            .rsplit_once("[default: ")
            .map(|(_, d)| d.trim_end_matches(']'))
            .unwrap_or_else(|| panic!("--{name} shows no default"));
        let r = row(l).unwrap();
        let documented = r.split('|').nth(2).unwrap().trim();
        // the page's default starts with the number (`60 (0: none)`) or
        // says the same in words (the output cap)
        let first = default.split_whitespace().next().unwrap();
        assert!(
            documented.starts_with(first),
            "--{name}: help says {default:?}, docs/limits.md {documented:?}"
        );
    }
    assert_eq!(
        flags,
        Limit::ALL.iter().filter(|l| l.has_flag()).count(),
        "every flagged limit has a flag"
    );
}
