//! Hostile input (issue 17): limits that hold for every file read, inputs
//! that are not files, output that cannot inject into a terminal or a CI
//! log, and MJCF that MuJoCo accepts. Large inputs are generated here,
//! never committed.

use crate::common;

use std::os::unix::fs::FileTypeExt;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

/// The binary under test; `CAPSTAN_TEST_BIN` points these tests at another
/// build (the baseline, to see them fail before a fix).
fn bin() -> String {
    std::env::var("CAPSTAN_TEST_BIN").unwrap_or_else(|_| env!("CARGO_BIN_EXE_capstan").into())
}

fn scratch(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("hostile")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Runs capstan in `dir`; fails the test if it takes more than 30 s (a
/// read blocked on a FIFO, a device read until memory runs out).
fn capstan_in(dir: &Path, args: &[&str]) -> Output {
    use std::io::Read;
    let mut child = Command::new(bin())
        .args(args)
        .current_dir(dir)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // Drain both pipes while waiting: an output larger than a pipe's buffer
    // would otherwise stop the child at its first write past it.
    let drain = |mut r: Box<dyn Read + Send>| {
        std::thread::spawn(move || {
            let mut v = Vec::new();
            let _ = r.read_to_end(&mut v);
            v
        })
    };
    let out = drain(Box::new(child.stdout.take().unwrap()));
    let err = drain(Box::new(child.stderr.take().unwrap()));
    let Some(status) = crate::common::wait_at_most(&mut child, Duration::from_secs(30)) else {
        panic!("capstan {args:?} did not finish in 30 s");
    };
    Output {
        status,
        stdout: out.join().unwrap(),
        stderr: err.join().unwrap(),
    }
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

const XACRO_NS: &str = "xmlns:xacro=\"http://www.ros.org/wiki/xacro\"";

fn one_link(extra: &str) -> String {
    format!("<robot name=\"r\" {XACRO_NS}>{extra}<link name=\"a\"/></robot>\n")
}

fn mkfifo(p: &Path) {
    assert!(Command::new("mkfifo").arg(p).status().unwrap().success());
}

// ---- 17.6: --max-file-size holds for every file; only files are read ------

#[test]
fn max_file_size_holds_for_includes_yaml_meshes_and_configs() {
    let dir = scratch("max_file_size");
    let big = format!("<robot {XACRO_NS}>{}</robot>\n", "<!-- pad -->".repeat(400));
    std::fs::write(dir.join("big.xacro"), &big).unwrap();
    std::fs::write(
        dir.join("big.yaml"),
        format!("k: 1\n{}", "# pad\n".repeat(1000)),
    )
    .unwrap();
    std::fs::write(
        dir.join("inc.urdf.xacro"),
        one_link("<xacro:include filename=\"big.xacro\"/>"),
    )
    .unwrap();
    std::fs::write(
        dir.join("yaml.urdf.xacro"),
        one_link("<material name=\"m${xacro.load_yaml('big.yaml')['k']}\"/>"),
    )
    .unwrap();
    let limit = "--max-file-size=2000";
    for (file, named) in [
        ("inc.urdf.xacro", "big.xacro"),
        ("yaml.urdf.xacro", "big.yaml"),
    ] {
        for cmd in [vec!["lint", file, limit], vec!["expand", file, limit]] {
            let o = capstan_in(&dir, &cmd);
            let err = format!("{}{}", stdout(&o), stderr(&o));
            assert!(
                err.contains("X003") && err.contains("max-file-size") && err.contains(named),
                "{cmd:?}: {err}"
            );
            assert_ne!(o.status.code(), Some(0), "{cmd:?}");
        }
    }
    // a mesh the MJCF writer converts
    let stl = format!(
        "solid x\n{}endsolid\n",
        "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
            .repeat(40)
    );
    std::fs::write(dir.join("part.stl"), stl).unwrap();
    std::fs::write(
        dir.join("mesh.urdf"),
        "<robot name=\"m\"><link name=\"a\"><visual><geometry><mesh filename=\"part.stl\"/></geometry></visual></link></robot>",
    )
    .unwrap();
    let o = capstan_in(
        &dir,
        &[
            "convert",
            "mesh.urdf",
            "--to",
            "mjcf",
            "-o",
            "out.xml",
            limit,
        ],
    );
    assert_eq!(o.status.code(), Some(1), "{o:?}");
    assert!(
        stderr(&o).contains("max-file-size") && stderr(&o).contains("part.stl"),
        "{o:?}"
    );
    // the configuration
    let cfg = dir.join("cfg");
    std::fs::create_dir(&cfg).unwrap();
    std::fs::write(
        cfg.join("capstan.toml"),
        format!("ignore = [\"U016\"]\n{}", "# pad\n".repeat(500)),
    )
    .unwrap();
    std::fs::write(
        cfg.join("r.urdf"),
        "<robot name=\"r\"><link name=\"a\"/></robot>",
    )
    .unwrap();
    let o = capstan_in(&cfg, &["lint", "r.urdf", limit]);
    assert_eq!(o.status.code(), Some(2), "{o:?}");
    assert!(
        stderr(&o).contains("max-file-size") && stderr(&o).contains("capstan.toml"),
        "{o:?}"
    );
}

#[test]
fn fifos_devices_and_folders_are_refused_as_inputs_without_blocking() {
    let dir = scratch("not_files");
    mkfifo(&dir.join("pipe.xacro"));
    mkfifo(&dir.join("pipe.yaml"));
    mkfifo(&dir.join("pipe.urdf"));
    std::fs::create_dir(dir.join("folder.xacro")).unwrap();
    let cases = [
        ("pipe.xacro", "a FIFO"),
        ("/dev/zero", "a character device"),
        ("folder.xacro", "a folder"),
    ];
    for (target, what) in cases {
        std::fs::write(
            dir.join("inc.urdf.xacro"),
            one_link(&format!("<xacro:include filename=\"{target}\"/>")),
        )
        .unwrap();
        for cmd in [["lint", "inc.urdf.xacro"], ["expand", "inc.urdf.xacro"]] {
            let o = capstan_in(&dir, &cmd);
            let all = format!("{}{}", stdout(&o), stderr(&o));
            assert!(all.contains(what), "{cmd:?} {target}: {all}");
            assert_ne!(o.status.code(), Some(0));
        }
    }
    std::fs::write(
        dir.join("yaml.urdf.xacro"),
        one_link("<material name=\"m${xacro.load_yaml('pipe.yaml')['k']}\"/>"),
    )
    .unwrap();
    let o = capstan_in(&dir, &["lint", "yaml.urdf.xacro"]);
    assert!(stdout(&o).contains("a FIFO"), "{o:?}");
    let o = capstan_in(&dir, &["lint", "pipe.urdf", "/dev/zero"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stdout(&o).contains("pipe.urdf: it is a FIFO (named pipe), not a file"),
        "{o:?}"
    );
    assert!(
        stdout(&o).contains("/dev/zero: it is a character device, not a file"),
        "{o:?}"
    );
    for cmd in ["analyze", "graph"] {
        let o = capstan_in(&dir, &[cmd, "pipe.urdf"]);
        assert_eq!(o.status.code(), Some(2), "{o:?}");
    }
    let o = capstan_in(&dir, &["convert", "pipe.urdf", "--to", "mjcf"]);
    assert_eq!(o.status.code(), Some(2), "{o:?}");
}

#[test]
fn meshes_that_are_not_files_are_reported_as_what_they_are() {
    let dir = scratch("mesh_kinds");
    mkfifo(&dir.join("pipe.stl"));
    std::fs::create_dir(dir.join("folder.stl")).unwrap();
    for (mesh, what) in [
        ("pipe.stl", "a FIFO"),
        ("/dev/zero", "a character device"),
        ("folder.stl", "a folder"),
    ] {
        std::fs::write(
            dir.join("r.urdf"),
            format!("<robot name=\"m\"><link name=\"a\"><visual><geometry><mesh filename=\"{mesh}\"/></geometry></visual></link></robot>"),
        )
        .unwrap();
        let o = capstan_in(&dir, &["lint", "r.urdf"]);
        assert!(
            stdout(&o).contains(&format!("is {what}")),
            "lint {mesh}: {o:?}"
        );
        assert!(!stdout(&o).contains("does not exist"), "lint {mesh}: {o:?}");
        let o = capstan_in(
            &dir,
            &["convert", "r.urdf", "--to", "mjcf", "-o", "out.xml"],
        );
        assert_eq!(o.status.code(), Some(1), "{o:?}");
        assert!(
            stderr(&o).contains(&format!("is {what}")),
            "convert {mesh}: {o:?}"
        );
    }
    assert!(
        std::fs::symlink_metadata(dir.join("pipe.stl"))
            .unwrap()
            .file_type()
            .is_fifo()
    );
}

// ---- 17.13: the folder walk reports what it skips --------------------------

#[test]
fn the_folder_walk_reports_what_it_cannot_lint() {
    use std::os::unix::ffi::OsStrExt;
    use std::os::unix::fs::PermissionsExt;
    // under /tmp: another user must reach it (see below)
    let dir = std::env::temp_dir().join(format!("capstan-walk-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("locked")).unwrap();
    std::fs::set_permissions(&dir, std::fs::Permissions::from_mode(0o755)).unwrap();
    std::fs::write(dir.join("ok.urdf"), one_link("")).unwrap();
    std::fs::write(dir.join("locked/hidden.urdf"), one_link("")).unwrap();
    std::fs::set_permissions(dir.join("locked"), std::fs::Permissions::from_mode(0o000)).unwrap();
    let bad = std::ffi::OsStr::from_bytes(b"latin\xe9.urdf");
    std::fs::write(dir.join(bad), one_link("")).unwrap();
    // a file more than PATH_MAX (4096) bytes deep, made one folder at a time
    let deep = Command::new("bash")
        .arg("-c")
        .arg("mkdir deep && cd deep && for i in $(seq 20); do d=$(printf '%0250d' $i); mkdir $d && cd $d || exit 1; done; echo '<robot name=\"r\"><link name=\"a\"/></robot>' > far.urdf")
        .current_dir(&dir)
        .status()
        .unwrap();
    assert!(deep.success());
    let o = lint_as_nobody(&dir, &["--format", "json"]);
    let v: serde_json::Value =
        serde_json::from_slice(&o.stdout).unwrap_or_else(|e| panic!("{e}: {o:?}"));
    let summary = &v["summary"];
    assert_eq!(summary["files"], 1, "{v}");
    assert_eq!(summary["skipped"], 3, "{v}");
    assert_eq!(summary["warnings"], 3, "{v}");
    let whys: Vec<String> = v["diagnostics"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|d| d["code"] == "E002")
        .map(|d| format!("{} {}", d["location"]["file"], d["message"]))
        .collect();
    assert_eq!(whys.len(), 3, "{whys:?}");
    assert!(
        whys.iter()
            .any(|w| w.contains("locked") && w.contains("cannot read the folder")),
        "{whys:?}"
    );
    assert!(
        whys.iter()
            .any(|w| w.contains("latin") && w.contains("not UTF-8")),
        "{whys:?}"
    );
    assert!(
        whys.iter()
            .any(|w| w.contains("deep/") && w.contains("too long")),
        "{whys:?}"
    );
    assert_eq!(o.status.code(), Some(0), "warnings only");
    let o = lint_as_nobody(&dir, &[]);
    assert!(
        stdout(&o).contains("in 1 file (3 paths skipped)."),
        "{}",
        stdout(&o)
    );
    std::fs::set_permissions(dir.join("locked"), std::fs::Permissions::from_mode(0o755)).unwrap();
    let _ = std::fs::remove_dir_all(&dir);
}

/// `capstan lint ARGS .` in `dir`; as nobody when run as root (root reads
/// any folder).
fn lint_as_nobody(dir: &Path, args: &[&str]) -> Output {
    let mut c = if unsafe { libc::geteuid() } == 0 {
        let mut c = Command::new("setpriv");
        c.args(["--reuid=65534", "--regid=65534", "--clear-groups", &bin()]);
        c
    } else {
        Command::new(bin())
    };
    c.arg("lint")
        .args(args)
        .arg(".")
        .current_dir(dir)
        .output()
        .unwrap()
}

// ---- 17.9: nothing from the input reaches a terminal or a CI log raw ------

/// A file whose name and link names carry newlines (a `::error` workflow
/// command), ESC sequences, BEL and bidirectional overrides.
fn injection_repo(dir: &Path) -> PathBuf {
    let repo = dir.join("repo");
    std::fs::create_dir_all(&repo).unwrap();
    let name = "evil\n::error file=x::owned\u{1b}[2J\u{7}.urdf";
    std::fs::write(
        repo.join(name),
        "<robot name=\"r\">\n  <link name=\"a&#10;::stop-commands::tok\"/>\n  <link name=\"a&#10;::stop-commands::tok\"/>\n  <link name=\"b\u{1b}]0;title\u{7}\u{202e}x\"/>\n  <link name=\"b\u{1b}]0;title\u{7}\u{202e}x\"/>\n</robot>\n",
    )
    .unwrap();
    repo
}

fn assert_no_raw_controls(what: &str, bytes: &[u8]) {
    let text = String::from_utf8_lossy(bytes);
    for c in text.chars() {
        let bad = (c.is_control() && c != '\n') || ('\u{202a}'..='\u{202e}').contains(&c);
        assert!(!bad, "{what}: raw {c:?} in {text}");
    }
}

#[test]
fn control_characters_never_reach_the_terminal_or_the_log() {
    let dir = scratch("injection");
    let repo = injection_repo(&dir);
    for format in ["human", "json", "sarif", "github", "junit"] {
        let o = capstan_in(&repo, &["lint", "--format", format, "."]);
        assert_eq!(o.status.code(), Some(1), "{format}: {o:?}");
        assert_no_raw_controls(format, &o.stdout);
        assert_no_raw_controls(format, &o.stderr);
        let out = stdout(&o);
        // no line of ours can be read as a workflow command but ours
        for line in out.lines() {
            let ours = format == "github"
                && (line.starts_with("::error file=") || line.starts_with("::warning file="));
            assert!(
                ours || !line.starts_with("::"),
                "{format}: injected line {line:?}"
            );
        }
        if format == "github" {
            assert!(out.lines().count() >= 2, "{out}");
            assert!(out.contains("%0A::stop-commands::tok"), "{out}");
        }
    }
    // stderr of the other commands too
    let o = capstan_in(
        &repo,
        &[
            "convert",
            "evil\n::error file=x::owned\u{1b}[2J\u{7}.urdf",
            "--to",
            "mjcf",
        ],
    );
    assert_no_raw_controls("convert stderr", &o.stderr);
    let o = capstan_in(&repo, &["analyze", "missing\u{1b}[31m.urdf"]);
    assert_no_raw_controls("analyze stderr", &o.stderr);
    assert!(stdout(&o).is_empty());
}

#[test]
fn junit_stays_well_formed_xml_for_any_input() {
    let Some(xmllint) = common::peers::require_peer("xmllint", common::peers::tool("xmllint"))
    else {
        return;
    };
    let dir = scratch("junit");
    let repo = injection_repo(&dir);
    std::fs::write(
        repo.join("nonchar.urdf"),
        "<robot name=\"\u{fffe}\u{ffff}\"><link/></robot>",
    )
    .unwrap();
    let o = capstan_in(&repo, &["lint", "--format", "junit", "."]);
    let file = dir.join("report.xml");
    std::fs::write(&file, &o.stdout).unwrap();
    let check = Command::new(xmllint)
        .arg("--noout")
        .arg(&file)
        .output()
        .unwrap();
    assert!(check.status.success(), "{}\n{}", stderr(&check), stdout(&o));
}

// ---- 17.11: a file that is not XML is named, not quoted -------------------

#[test]
fn a_non_xml_include_is_described_not_quoted() {
    let dir = scratch("environ");
    std::fs::write(
        dir.join("env.urdf.xacro"),
        one_link("<xacro:include filename=\"/proc/self/environ\"/>"),
    )
    .unwrap();
    std::fs::write(
        dir.join("secrets.txt"),
        "CAPSTAN_SECRET=hunter2-the-password and more\n",
    )
    .unwrap();
    std::fs::write(
        dir.join("text.urdf.xacro"),
        one_link("<xacro:include filename=\"secrets.txt\"/>"),
    )
    .unwrap();
    let run = |args: &[&str]| {
        let o = Command::new(bin())
            .args(args)
            .current_dir(&dir)
            .env("CAPSTAN_SECRET", "hunter2-the-password")
            .output()
            .unwrap();
        let all = format!("{}{}", stdout(&o), stderr(&o));
        assert!(
            !all.contains("hunter2"),
            "{args:?} quotes the secret: {all}"
        );
        assert_ne!(o.status.code(), Some(0), "{args:?}");
        all
    };
    for cmd in ["lint", "expand"] {
        let all = run(&[cmd, "env.urdf.xacro"]);
        assert!(all.contains("binary, not XML"), "{all}");
        let all = run(&[cmd, "text.urdf.xacro"]);
        assert!(
            all.contains("not XML") && all.contains("`CAPSTAN_SECRET=h…`"),
            "{all}"
        );
    }
    let all = run(&["lint", "/proc/self/environ"]);
    assert!(all.contains("binary, not XML"), "{all}");
    let all = run(&["lint", "secrets.txt"]);
    assert!(all.contains("not XML"), "{all}");
    // text, then a byte that is not UTF-8: binary, its text not shown
    let mut bytes = b"CAPSTAN_SECRET=hunter2-the-password\n".to_vec();
    bytes.push(0xB5);
    std::fs::write(dir.join("latin1.urdf"), &bytes).unwrap();
    let all = run(&["lint", "latin1.urdf"]);
    assert!(all.contains("binary, not XML"), "{all}");
    // the one diagnostic points at the file's start (file, line, column),
    // the top-level file of `expand` too
    std::fs::write(dir.join("top.urdf.xacro"), &bytes[..20]).unwrap();
    for file in ["secrets.txt", "latin1.urdf", "top.urdf.xacro"] {
        let all = run(&["lint", file, "--format", "json"]);
        let v: serde_json::Value =
            serde_json::from_str(&all).unwrap_or_else(|e| panic!("{e}: {all}"));
        let loc = &v["diagnostics"][0]["location"];
        assert_eq!(loc["file"], file, "{file}: {all}");
        let at = (loc["line"].as_u64(), loc["column"].as_u64());
        assert_eq!(at, (Some(1), Some(1)), "{all}");
    }
    let all = run(&["expand", "top.urdf.xacro"]);
    assert!(all.contains("--> top.urdf.xacro:1:1"), "{all}");
}

// ---- 17.12: every output is capped; quoted input is cut --------------------

#[test]
fn every_output_format_is_capped() {
    let dir = scratch("caps");
    let input = dir.join("finger.urdf");
    std::fs::copy(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/tsai-lee-finger.urdf"),
        &input,
    )
    .unwrap();
    let mut runs: Vec<Vec<&str>> = Vec::new();
    for to in ["mjcf", "urdf", "yaml", "json"] {
        runs.push(vec!["convert", "finger.urdf", "--to", to, "-o", "out"]);
        runs.push(vec!["convert", "finger.urdf", "--to", to]);
    }
    for f in ["text", "json", "yaml", "html"] {
        runs.push(vec!["analyze", "finger.urdf", "--format", f, "-o", "out"]);
        runs.push(vec!["analyze", "finger.urdf", "--format", f]);
    }
    for f in ["dot", "svg"] {
        runs.push(vec!["graph", "finger.urdf", "--format", f, "-o", "out"]);
    }
    runs.push(vec!["expand", "finger.urdf", "-o", "out"]);
    std::fs::write(
        dir.join("bad.urdf"),
        "<robot name=\"r\"><link name=\"a\"/><link name=\"a\"/><link name=\"b\"/></robot>",
    )
    .unwrap();
    for f in ["human", "json", "sarif", "github", "junit"] {
        runs.push(vec!["lint", "--format", f, "bad.urdf", "--exit-zero"]);
    }
    for mut args in runs {
        args.push("--max-output-size=150");
        std::fs::write(dir.join("out"), "OLD").unwrap();
        let o = capstan_in(&dir, &args);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {o:?}");
        let err = stderr(&o);
        assert!(
            err.contains("X003") && err.contains("max-output-size"),
            "{args:?}: {err}"
        );
        assert_eq!(
            std::fs::read_to_string(dir.join("out")).unwrap(),
            "OLD",
            "{args:?}"
        );
        assert!(o.stdout.len() <= 150 + 65536, "{args:?}");
    }
}

#[test]
fn the_default_cap_stops_a_tiny_input_making_a_huge_output() {
    let dir = scratch("amplify");
    // 8 calls of a macro writing a 16 MB name: 128 MB from 300 bytes
    std::fs::write(
        dir.join("amp.urdf.xacro"),
        format!(
            "<robot name=\"r\" {XACRO_NS}><xacro:macro name=\"m\" params=\"i\"><link name=\"${{'x' * 16000000}}${{i}}\"/></xacro:macro>{}</robot>\n",
            (0..8).map(|i| format!("<xacro:m i=\"{i}\"/>")).collect::<String>()
        ),
    )
    .unwrap();
    for out in [None, Some("out.urdf")] {
        let mut args = vec!["expand", "amp.urdf.xacro"];
        if let Some(o) = out {
            args.extend(["-o", o]);
        }
        let o = capstan_in(&dir, &args);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {}", stderr(&o));
        assert!(
            stderr(&o).contains("limit `max-output-size` exceeded"),
            "{}",
            stderr(&o)
        );
        assert!(o.stdout.is_empty(), "nothing is printed past the limit");
    }
    assert!(!dir.join("out.urdf").exists());
}

#[test]
fn quoted_input_is_cut_in_messages() {
    let dir = scratch("long_line");
    // one 20 MB ASCII STL line
    let mut stl = String::from("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 ");
    stl.push_str(&"9".repeat(20_000_000));
    stl.push_str("x\nendloop\nendfacet\nendsolid\n");
    std::fs::write(dir.join("part.stl"), stl).unwrap();
    std::fs::write(
        dir.join("r.urdf"),
        "<robot name=\"m\"><link name=\"a\"><visual><geometry><mesh filename=\"part.stl\"/></geometry></visual></link></robot>",
    )
    .unwrap();
    let o = capstan_in(
        &dir,
        &["convert", "r.urdf", "--to", "mjcf", "-o", "out.xml"],
    );
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("ASCII STL"), "{}", stderr(&o));
    assert!(o.stderr.len() < 5000, "{} bytes of stderr", o.stderr.len());
    // a 1 MB attribute value quoted by a lint message and its snippet
    let name = "n".repeat(1_000_000);
    std::fs::write(
        dir.join("dup.urdf"),
        format!("<robot name=\"r\"><link name=\"{name}\"/><link name=\"{name}\"/></robot>"),
    )
    .unwrap();
    for f in ["human", "json", "sarif", "github", "junit"] {
        let o = capstan_in(&dir, &["lint", "--format", f, "dup.urdf"]);
        assert_eq!(o.status.code(), Some(1));
        assert!(o.stdout.len() < 40_000, "{f}: {} bytes", o.stdout.len());
    }
}

// ---- 17.15: a closed pipe keeps the verdict --------------------------------

#[test]
fn a_closed_pipe_keeps_the_verdict() {
    let dir = scratch("pipe_verdict");
    for i in 0..400 {
        std::fs::write(
            dir.join(format!("bad{i:03}.urdf")),
            "<robot name=\"r\"><link name=\"a\"/><link name=\"a\"/></robot>",
        )
        .unwrap();
    }
    for format in ["sarif", "human", "json"] {
        let o = Command::new("bash")
            .arg("-c")
            .arg(
                "\"$0\" lint --format \"$1\" . | head -c 10 > /dev/null; echo \"${PIPESTATUS[0]}\"",
            )
            .arg(bin())
            .arg(format)
            .current_dir(&dir)
            .output()
            .unwrap();
        assert_eq!(stdout(&o).trim(), "1", "{format}: {o:?}");
        assert!(
            !stderr(&o).contains("Broken pipe") && !stderr(&o).contains("panicked"),
            "{o:?}"
        );
    }
}

// ---- 17.15: lint and convert judge a tiny mass alike ------------------------

/// A moving link of mass 1e-320 (a subnormal: not zero, but no simulator
/// integrates it) is U025 for lint and for convert alike, at the mass's
/// position; convert counts it among the errors it names.
#[test]
fn a_subnormal_mass_is_judged_alike_by_lint_and_convert() {
    let dir = scratch("tiny_mass");
    let urdf = "<robot name=\"r\">\n  <link name=\"a\"/>\n  <link name=\"b\"><inertial><mass value=\"1e-320\"/><inertia ixx=\"1e-3\" iyy=\"1e-3\" izz=\"1e-3\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n  <joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n</robot>\n";
    std::fs::write(dir.join("m.urdf"), urdf).unwrap();
    // at the `<mass>` element
    let col = urdf.lines().nth(2).unwrap().find("<mass").unwrap() + 1;
    let at = format!("m.urdf:3:{col}");
    let lint = capstan_in(&dir, &["lint", "m.urdf"]);
    assert_eq!(lint.status.code(), Some(1), "{lint:?}");
    assert!(
        stdout(&lint).contains("U025") && stdout(&lint).contains(&at),
        "{}",
        stdout(&lint)
    );
    let conv = capstan_in(&dir, &["convert", "m.urdf", "--to", "mjcf", "-o", "m.xml"]);
    assert_eq!(conv.status.code(), Some(1), "{conv:?}");
    let err = stderr(&conv);
    assert!(err.contains("U025") && err.contains(&at), "{err}");
    assert!(err.contains("1 error above"), "{err}");
    assert!(!dir.join("m.xml").exists());
    // and a normal small mass is fine for both
    std::fs::write(dir.join("ok.urdf"), urdf.replace("1e-320", "1e-3")).unwrap();
    let lint = capstan_in(&dir, &["lint", "ok.urdf"]);
    assert_eq!(lint.status.code(), Some(0), "{lint:?}");
    let conv = capstan_in(
        &dir,
        &["convert", "ok.urdf", "--to", "mjcf", "-o", "ok.xml"],
    );
    assert_eq!(conv.status.code(), Some(0), "{conv:?}");
}

// ---- 17.7: no super-linear time inside the limits --------------------------

/// The inputs the adversarial test found quadratic, each linted at n/10 and
/// n: ten times the input may take at most 30 times as long (quadratic
/// would be 100), and the large one well under the analysis deadline.
#[test]
fn one_line_floods_are_linted_in_linear_time() {
    let dir = scratch("floods");
    type Gen = fn(usize) -> String;
    let cases: [(&str, usize, Gen); 4] = [
        ("suppression comments on one line", 200_000, |n| {
            let mut s = String::from("<robot name=\"r\">");
            for _ in 0..n {
                s.push_str("<!-- capstan: ignore U024 -->");
            }
            s.push_str("<link name=\"a\"/></robot>\n");
            s
        }),
        ("duplicate links on one line", 50_000, |n| {
            let mut s = String::from("<robot name=\"r\">");
            for _ in 0..n {
                s.push_str("<link name=\"a\"/>");
            }
            s.push_str("</robot>\n");
            s
        }),
        ("attributes on one element", 100_000, |n| {
            let mut s = String::from("<robot name=\"r\"><link name=\"a\"");
            for i in 0..n {
                s.push_str(&format!(" x{i}=\"1\""));
            }
            s.push_str("/></robot>\n");
            s
        }),
        ("xmlns declarations", 100_000, |n| {
            let mut s = String::from("<robot name=\"r\"");
            for i in 0..n {
                s.push_str(&format!(" xmlns:p{i}=\"urn:p{i}\""));
            }
            s.push_str("><link name=\"a\"/></robot>\n");
            s
        }),
    ];
    for (what, n, make) in cases {
        let time = |k: usize| {
            let file = format!("f{k}.urdf");
            std::fs::write(dir.join(&file), make(k)).unwrap();
            let start = Instant::now();
            let o = capstan_in(&dir, &["lint", "--format", "json", &file]);
            let t = start.elapsed();
            assert!(matches!(o.status.code(), Some(0 | 1)), "{what}: {o:?}");
            assert!(!stdout(&o).contains("X003"), "{what}: a limit");
            t
        };
        let small = (0..3).map(|_| time(n / 10)).min().unwrap();
        let large = (0..2).map(|_| time(n)).min().unwrap();
        let ratio = large.as_secs_f64() / small.as_secs_f64().max(0.02);
        println!(
            "{what}: {} in {small:?}, {n} in {large:?}, ratio {ratio:.1}",
            n / 10
        );
        assert!(ratio < 30.0, "{what}: {ratio:.1} ({small:?} → {large:?})");
        assert!(large < Duration::from_secs(20), "{what}: {large:?}");
    }
}

// ---- 17.5: a COLLADA file whose nodes double ------------------------------

/// 2.6 KB of COLLADA whose nodes each instance the one before twice, 24
/// deep (16 million triangles), is refused (M005, the guard named) quickly
/// and in little memory, and nothing is written.
#[test]
fn a_collada_node_doubling_bomb_is_refused() {
    let dir = scratch("collada_bomb");
    let nodes: String = (1..=24)
        .map(|i| {
            format!(
                "<node id=\"n{i}\"><instance_node url=\"#n{p}\"/><instance_node url=\"#n{p}\"/></node>",
                p = i - 1
            )
        })
        .collect();
    let dae = format!(
        "<?xml version=\"1.0\"?>\n<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\"><library_geometries><geometry id=\"g\"><mesh><source id=\"p\"><float_array id=\"pa\" count=\"9\">0 0 0 1 0 0 0 1 0</float_array><technique_common><accessor source=\"#pa\" count=\"3\" stride=\"3\"/></technique_common></source><vertices id=\"v\"><input semantic=\"POSITION\" source=\"#p\"/></vertices><triangles count=\"1\"><input semantic=\"VERTEX\" source=\"#v\" offset=\"0\"/><p>0 1 2</p></triangles></mesh></geometry></library_geometries><library_nodes><node id=\"n0\"><instance_geometry url=\"#g\"/></node>{nodes}</library_nodes><library_visual_scenes><visual_scene id=\"s\"><node><instance_node url=\"#n24\"/></node></visual_scene></library_visual_scenes><scene><instance_visual_scene url=\"#s\"/></scene></COLLADA>\n"
    );
    assert!(dae.len() < 3000);
    std::fs::write(dir.join("bomb.dae"), dae).unwrap();
    std::fs::write(
        dir.join("r.urdf"),
        "<robot name=\"m\"><link name=\"a\"><visual><geometry><mesh filename=\"bomb.dae\"/></geometry></visual></link></robot>\n",
    )
    .unwrap();
    let start = Instant::now();
    let o = capstan_in(
        &dir,
        &["convert", "r.urdf", "--to", "mjcf", "-o", "out/r.xml"],
    );
    assert_eq!(o.status.code(), Some(1), "{o:?}");
    let err = stderr(&o);
    assert!(
        err.contains("M005") && err.contains("more than 2000000"),
        "{err}"
    );
    assert!(
        start.elapsed() < Duration::from_secs(20),
        "{:?}",
        start.elapsed()
    );
    assert!(!dir.join("out/r.xml").exists());
}

// ---- 17.15: a pulley named like a link ------------------------------------

/// The extension lets a pulley share a link's name (names are unique per
/// kind). The idler `link1` and the link `link1` stay two vertices in DOT
/// (the idler's id says so, its label shows its name) and in SVG, and each
/// edge reaches the vertex it was built on.
#[test]
fn a_pulley_named_like_a_link_stays_its_own_vertex() {
    let dir = scratch("pulley_named_like_link");
    let example = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/tsai-lee-example1.urdf"),
    )
    .unwrap();
    assert!(example.contains("<capstan:pulley name=\"p4\" joint=\"j1\" radius=\"0.0091\"/>"));
    std::fs::write(
        dir.join("clash.urdf"),
        example.replace("\"p4\"", "\"link1\""),
    )
    .unwrap();
    std::fs::write(dir.join("plain.urdf"), &example).unwrap();
    let dot = |f: &str| {
        let o = capstan_in(&dir, &["graph", "--format", "dot", f]);
        assert_eq!(o.status.code(), Some(0), "{o:?}");
        stdout(&o).split("\n}\n").next().unwrap().to_string()
    };
    let (plain, clash) = (dot("plain.urdf"), dot("clash.urdf"));
    let nodes = |g: &str| -> Vec<String> {
        g.lines()
            .filter(|l| !l.contains(" -- ") && l.trim_end().ends_with(';') && !l.contains("node ["))
            .map(|l| l.trim().to_string())
            .collect()
    };
    let edges = |g: &str| g.lines().filter(|l| l.contains(" -- ")).count();
    assert_eq!(nodes(&plain).len(), nodes(&clash).len(), "{clash}");
    assert_eq!(edges(&plain), edges(&clash));
    assert!(
        clash.contains("\"link1 (idler)\" [label=\"link1\", shape=box]"),
        "{clash}"
    );
    // The idler's edges go to the idler, exactly where p4's went.
    assert_eq!(
        plain
            .replace(
                "\"p4\" [shape=box]",
                "\"link1 (idler)\" [label=\"link1\", shape=box]"
            )
            .replace("\"p4\" --", "\"link1 (idler)\" --")
            .replace("-- \"p4\"", "-- \"link1 (idler)\"")
            .replace("p4-", "link1-")
            .replace("-p4\"", "-link1\""),
        clash
    );
    let svg = |f: &str| {
        let o = capstan_in(&dir, &["graph", "--format", "svg", f]);
        assert_eq!(o.status.code(), Some(0), "{o:?}");
        let t = stdout(&o);
        (
            t.matches("class=\"idler").count(),
            t.matches("class=\"link").count(),
        )
    };
    assert_eq!(svg("plain.urdf"), svg("clash.urdf"));
}
