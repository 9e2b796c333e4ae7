//! The tendon analysis under its limits (issue 17 items 5, 7 and 8), on
//! mechanisms generated here (never committed): the deadline stops every
//! phase within a small overrun, an analysis past its deadline is never
//! reported as complete, dense matrices are sized before they are allocated
//! (a long chain with one tendon needs none of n × n) and refused past
//! `--max-analysis-memory`, and checks on wraps and pulley pairs are linear.

use crate::common;

use capstan::coupling::analyze;
use capstan::graph::{Mechanism, Problem, TendonKind};
use common::peers::{describe, require_peer, scratch_dir, tool};
use std::fmt::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, Instant};

const INERTIAL: &str = "<inertial><mass value=\"0.1\"/><inertia ixx=\"1e-4\" ixy=\"0\" ixz=\"0\" iyy=\"1e-4\" iyz=\"0\" izz=\"1e-4\"/></inertial>";

/// An `n`-joint serial chain `l0 → … → ln` as URDF text, then `extension`.
fn chain_urdf(n: usize, extension: &str) -> String {
    let mut s = String::from(
        "<robot name=\"r\" xmlns:capstan=\"urn:capstan:tendon:1\">\n<link name=\"l0\"/>\n",
    );
    for k in 1..=n {
        let _ = writeln!(
            s,
            "<link name=\"l{k}\">{INERTIAL}</link>\n<joint name=\"j{k}\" type=\"revolute\"><origin xyz=\"0 0 0.1\"/><parent link=\"l{}\"/><child link=\"l{k}\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"1\"/></joint>",
            k - 1
        );
    }
    s.push_str(extension);
    s.push_str("</robot>\n");
    s
}

/// A drive on every joint and one open tendon on the first: A_rot is
/// (n + 1) × n of full column rank, so the analysis takes a dense QR
/// pseudo-inverse, O(n³), from a file of a few hundred kB.
fn drives_and_a_tendon(n: usize) -> String {
    let mut e = String::new();
    for k in 1..=n {
        let _ = writeln!(e, "<capstan:drive joint=\"j{k}\" name=\"m{k}\"/>");
    }
    e.push_str("<capstan:pulley name=\"p\" joint=\"j1\" radius=\"0.01\" fixed_to=\"l1\"/>\n");
    e.push_str("<capstan:tendon name=\"t\" type=\"open\"><capstan:wrap pulley=\"p\" sense=\"+\"/></capstan:tendon>\n");
    chain_urdf(n, &e)
}

/// One open tendon over idlers on every joint, ending fixed to the last link.
fn one_tendon(n: usize) -> String {
    let mut e = String::new();
    for k in 1..=n {
        let fixed = if k == n {
            format!(" fixed_to=\"l{n}\"")
        } else {
            String::new()
        };
        let _ = writeln!(
            e,
            "<capstan:pulley name=\"p{k}\" joint=\"j{k}\" radius=\"0.01\"{fixed}/>"
        );
    }
    e.push_str("<capstan:tendon name=\"t\" type=\"open\">\n");
    for k in 1..=n {
        let _ = writeln!(e, "<capstan:wrap pulley=\"p{k}\" sense=\"+\"/>");
    }
    e.push_str("</capstan:tendon>\n");
    chain_urdf(n, &e)
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn lint(file: &Path, flags: &[&str]) -> (Output, Duration) {
    let t = Instant::now();
    let out = Command::new(env!("CARGO_BIN_EXE_capstan"))
        .args(["lint", "--format", "json"])
        .args(flags)
        .arg(file)
        .output()
        .unwrap();
    (out, t.elapsed())
}

fn codes(out: &Output) -> Vec<String> {
    let v: serde_json::Value = serde_json::from_slice(&out.stdout)
        .unwrap_or_else(|e| panic!("JSON: {e}: {}", describe(out)));
    v["diagnostics"]
        .as_array()
        .unwrap()
        .iter()
        .map(|d| {
            format!(
                "{} {}",
                d["code"].as_str().unwrap_or(""),
                d["message"].as_str().unwrap_or("")
            )
        })
        .collect()
}

fn names_limit(out: &Output, limit: &str) -> bool {
    let needle = format!("X003 limit `{limit}` exceeded");
    codes(out).iter().any(|c| c.starts_with(&needle))
}

/// `--max-analysis-time` stops the dense QR of a 3,000-joint mechanism
/// (about a minute unlimited) within 10% of the limit: the time a 3 s limit
/// adds over a 1 ms one (reading, start-up, the lint rules) is at most
/// 3.3 s + 0.5 s of slack for a loaded machine. Before, the QR could not be
/// stopped: once it had started before the deadline it ran to its end.
/// Both runs exit 1 with the X003 that names the limit.
#[test]
fn the_deadline_stops_every_phase_with_a_small_overrun() {
    let dir = scratch_dir("analysis_deadline");
    let file = write(&dir, "drives_3000.urdf", &drives_and_a_tendon(3000));
    let (quick, t0) = lint(&file, &["--max-analysis-time", "0.001"]);
    let (limited, t1) = lint(&file, &["--max-analysis-time", "3"]);
    for out in [&quick, &limited] {
        assert_eq!(out.status.code(), Some(1), "{}", describe(out));
        assert!(names_limit(out, "max-analysis-time"), "{:?}", codes(out));
    }
    let overrun = t1.saturating_sub(t0);
    println!("1 ms limit: {t0:?}; 3 s limit: {t1:?}; the limit added {overrun:?}");
    assert!(overrun <= Duration::from_millis(3800), "{overrun:?}");
}

/// A 20,000-joint chain with one tendon is analysed without any n × n
/// matrix: before, the identity basis and the null space of M took 3.2 GB
/// each. It is not controllable (one open tendon), which is reported; peak
/// memory stays far below one such matrix.
#[test]
fn a_long_chain_with_one_tendon_needs_no_square_matrix() {
    let time = require_peer("/usr/bin/time (Debian time)", tool("time"));
    let dir = scratch_dir("analysis_memory");
    let file = write(&dir, "one_tendon_20000.urdf", &one_tendon(20_000));
    let out = match &time {
        Some(t) => Command::new(t)
            .arg("-v")
            .arg(env!("CARGO_BIN_EXE_capstan"))
            .args(["lint", "--format", "json"])
            .arg(&file)
            .output()
            .unwrap(),
        None => lint(&file, &[]).0,
    };
    assert_eq!(out.status.code(), Some(1), "{}", describe(&out));
    let found = codes(&out);
    assert!(found.iter().any(|c| c.starts_with("T014")), "{found:?}");
    assert!(!found.iter().any(|c| c.starts_with("X003")), "{found:?}");
    if time.is_some() {
        let stderr = String::from_utf8_lossy(&out.stderr);
        let rss: u64 = stderr
            .lines()
            .find_map(|l| l.trim().strip_prefix("Maximum resident set size (kbytes):"))
            .and_then(|v| v.trim().parse().ok())
            .unwrap();
        println!("peak RSS {rss} kB");
        assert!(rss < 1024 * 1024, "{rss} kB");
    }
}

/// Dense matrices past `--max-analysis-memory` are refused before they are
/// allocated: X003 naming the limit, exit 1; the default leaves the same
/// file alone.
#[test]
fn dense_matrices_past_the_memory_limit_are_refused() {
    let dir = scratch_dir("analysis_memory_limit");
    let file = write(&dir, "drives_300.urdf", &drives_and_a_tendon(300));
    let (out, _) = lint(&file, &["--max-analysis-memory", "1000000"]);
    assert_eq!(out.status.code(), Some(1), "{}", describe(&out));
    assert!(
        names_limit(&out, "max-analysis-memory"),
        "{:?}",
        codes(&out)
    );
    let (ok, _) = lint(&file, &[]);
    assert_eq!(ok.status.code(), Some(0), "{}", describe(&ok));
    assert!(!names_limit(&ok, "max-analysis-memory"));
}

/// A 2-joint chain with one endless tendon of `wraps` wraps alternating
/// between its two pulleys: every second pair is listed distal first (T009).
fn zigzag(wraps: usize) -> Mechanism {
    let mut m = Mechanism::default();
    let l: Vec<usize> = (0..3).map(|k| m.add_link(&format!("l{k}"))).collect();
    let j1 = m.add_joint("j1", l[0], l[1]);
    let j2 = m.add_joint("j2", l[1], l[2]);
    let p1 = m.add_pulley("p1", j1, 0.01, None);
    let p2 = m.add_pulley("p2", j2, 0.01, Some(l[2]));
    let route: Vec<(usize, i8)> = (0..wraps)
        .map(|k| (if k % 2 == 0 { p1 } else { p2 }, 1))
        .collect();
    m.add_tendon("t", TendonKind::Endless, &route);
    m
}

/// One open tendon over every joint of an `n`-joint chain (`n` wraps, n − 1 pairs).
fn long_tendon(n: usize) -> Mechanism {
    let mut m = Mechanism::default();
    let mut link = m.add_link("l0");
    let mut route = Vec::with_capacity(n);
    for k in 1..=n {
        let next = m.add_link(&format!("l{k}"));
        let j = m.add_joint(&format!("j{k}"), link, next);
        route.push((
            m.add_pulley(&format!("p{k}"), j, 0.01, (k == n).then_some(next)),
            1,
        ));
        link = next;
    }
    m.add_tendon("t", TendonKind::Open, &route);
    m
}

/// The best of three timings of `f`.
fn best(f: impl Fn()) -> Duration {
    (0..5)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed()
        })
        .min()
        .unwrap()
}

/// Checks on wraps and pulley pairs are linear: ten times the wraps (20,000
/// to 200,000) take at most 50 times as long (linear is 10 times, quadratic
/// would be 100 times), for a tendon that T009 rejects pair by pair and for
/// one of valid wraps that is analysed to the end. Both sizes are past the
/// caches, so cache effects do not decide the ratio (2,000 wraps took 18 µs
/// and a loaded machine stretched the ratio of 2,000 to 200,000 from 300 to
/// 1,350), and each is the best of five runs.
#[test]
fn wraps_and_pairs_are_checked_in_linear_time() {
    let invalid = |w: usize| {
        let an = analyze(&zigzag(w));
        let bad = an
            .problems
            .iter()
            .filter(|p| matches!(p, Problem::NoCarrier { .. }))
            .count();
        assert_eq!(bad, (w - 1) / 2);
    };
    let valid = |n: usize| {
        let an = analyze(&long_tendon(n));
        let c = an.coupling.expect("analysed");
        assert_eq!((c.joints.len(), c.rank_a_rot), (n, 1));
        assert!(!c.controllability.controllable);
    };
    for (what, run) in [("invalid", &invalid as &dyn Fn(usize)), ("valid", &valid)] {
        let small = best(|| run(20_000));
        let large = best(|| run(200_000));
        let ratio = large.as_secs_f64() / small.as_secs_f64().max(1e-7);
        println!("{what}: 20,000 wraps {small:?}, 200,000 wraps {large:?}, ratio {ratio:.1}");
        assert!(ratio < 50.0, "{what}: {ratio}");
    }
}

/// The same 100,000-wrap tendon through the command line, one wrap per
/// line, finishes with its T009 findings and no X003 under the default
/// limits (the analysis deadline is 60 s).
#[test]
fn a_tendon_of_100000_bad_wraps_is_linted_within_the_default_limits() {
    let dir = scratch_dir("analysis_wraps");
    let mut e = String::from(
        "<capstan:pulley name=\"p1\" joint=\"j1\" radius=\"0.01\"/>\n<capstan:pulley name=\"p2\" joint=\"j2\" radius=\"0.01\" fixed_to=\"l2\"/>\n<capstan:tendon name=\"t\" type=\"endless\">\n",
    );
    for k in 0..100_000 {
        let _ = writeln!(e, "<capstan:wrap pulley=\"p{}\" sense=\"+\"/>", 1 + k % 2);
    }
    e.push_str("</capstan:tendon>\n");
    let file = write(&dir, "zigzag.urdf", &chain_urdf(2, &e));
    let (out, t) = lint(&file, &[]);
    println!("lint: {t:?}");
    assert_eq!(out.status.code(), Some(1), "{}", describe(&out));
    let found = codes(&out);
    assert_eq!(
        found.iter().filter(|c| c.starts_with("T009")).count(),
        49_999
    );
    assert!(
        !found.iter().any(|c| c.starts_with("X003")),
        "{:?}",
        &found[..3]
    );
}
