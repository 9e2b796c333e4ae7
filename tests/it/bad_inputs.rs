//! Every malformed file in tests/bad/ gives exit 1 or 2 and diagnostics
//! with line and column, never a panic, and runs within 100 MiB of address
//! space (enforced with `ulimit -v`). Time per file is measured by
//! `bench/bad_inputs.sh`, not asserted here.

use std::path::{Path, PathBuf};
use std::process::Command;

fn bad_files() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests")
        .join("bad");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "urdf"))
        .collect();
    files.sort();
    files
}

#[test]
fn bad_inputs_give_positioned_diagnostics_and_no_panic() {
    let files = bad_files();
    assert!(files.len() >= 40, "only {} bad files", files.len());
    let mut problems = Vec::new();
    for f in &files {
        let out = Command::new("sh")
            .arg("-c")
            .arg("ulimit -v 102400; exec \"$0\" lint --format json \"$1\"")
            .arg(env!("CARGO_BIN_EXE_capstan"))
            .arg(f)
            .output()
            .unwrap();
        let name = f.file_name().unwrap().to_string_lossy().into_owned();
        let code = out.status.code();
        let stderr = String::from_utf8_lossy(&out.stderr);
        if !matches!(code, Some(1) | Some(2)) || stderr.contains("panicked") {
            problems.push(format!("{name}: exit {code:?}, stderr {stderr}"));
            continue;
        }
        let v: serde_json::Value = match serde_json::from_slice(&out.stdout) {
            Ok(v) => v,
            Err(e) => {
                problems.push(format!("{name}: output is not JSON: {e}"));
                continue;
            }
        };
        let diags = v["diagnostics"].as_array().cloned().unwrap_or_default();
        let errors: Vec<_> = diags.iter().filter(|d| d["severity"] == "error").collect();
        if errors.is_empty() {
            problems.push(format!("{name}: no error reported"));
        }
        for d in errors {
            let loc = &d["location"];
            if !(loc["line"].is_u64() && loc["column"].is_u64()) {
                problems.push(format!("{name}: {} has no line/column", d["code"]));
            }
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn a_missing_file_is_an_io_error_and_the_run_goes_on() {
    let bad = bad_files();
    let out = Command::new(env!("CARGO_BIN_EXE_capstan"))
        .args(["lint", "/nonexistent/robot.urdf"])
        .arg(&bad[0])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("/nonexistent/robot.urdf"), "{text}");
    assert!(
        text.contains(&*bad[0].to_string_lossy()),
        "the second file was linted too: {text}"
    );
}

#[test]
fn exit_zero_on_a_clean_file_and_json_is_documented_shape() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("clean");
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join("ok.urdf");
    std::fs::write(
        &f,
        "<robot name=\"r\">\n  <link name=\"a\"/>\n  <link name=\"b\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>\n  <joint name=\"j\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/><axis xyz=\"0 0 1\"/></joint>\n</robot>\n",
    )
    .unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_capstan"))
        .args(["lint", "--format", "json"])
        .arg(&f)
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stdout)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["version"], 1);
    assert_eq!(v["summary"]["errors"], 0);
    assert_eq!(v["diagnostics"].as_array().unwrap().len(), 0);
}
