//! Every malformed file in tests/bad/ (and tests/bad/tendon/) converted to
//! MJCF gives a diagnostic, and never an MJCF that MuJoCo rejects: either
//! convert refuses (exit 1/2) or what it wrote compiles.

use crate::common;

use common::peers::{python, require_peer, scratch_dir};
use std::path::{Path, PathBuf};
use std::process::Command;

fn bad_files() -> Vec<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/bad");
    let mut v = Vec::new();
    for dir in [root.clone(), root.join("tendon")] {
        for e in std::fs::read_dir(dir).unwrap().filter_map(Result::ok) {
            let p = e.path();
            if p.extension().is_some_and(|x| x == "urdf") {
                v.push(p);
            }
        }
    }
    v.sort();
    v
}

#[test]
fn bad_files_give_diagnostics_and_never_mjcf_mujoco_rejects() {
    let out_dir = scratch_dir("convert_bad");
    let mut written = Vec::new();
    let mut problems = Vec::new();
    for f in bad_files() {
        let name = f.file_name().unwrap().to_string_lossy().into_owned();
        let out = Command::new(env!("CARGO_BIN_EXE_capstan"))
            .args(["convert", "--to", "mjcf", "--color", "never"])
            .arg(&f)
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        if stderr.contains("panicked") {
            problems.push(format!("{name}: panic: {stderr}"));
            continue;
        }
        let has_diag = stderr.contains("error[") || stderr.contains("warning[");
        if !has_diag {
            problems.push(format!(
                "{name}: no diagnostic (exit {:?})",
                out.status.code()
            ));
        }
        match out.status.code() {
            Some(0) => {
                let p = out_dir.join(name.replace(".urdf", ".xml"));
                std::fs::write(&p, &out.stdout).unwrap();
                written.push(p);
            }
            Some(1) | Some(2) => {
                if !out.stdout.is_empty() {
                    problems.push(format!("{name}: refused but wrote output"));
                }
            }
            c => problems.push(format!("{name}: exit {c:?}")),
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
    let Some(py) = require_peer("python with mujoco", python()) else {
        return;
    };
    let script = "import sys, mujoco\nbad = []\nfor p in sys.argv[1:]:\n    try:\n        mujoco.MjModel.from_xml_path(p)\n    except Exception as e:\n        bad.append(p + ': ' + str(e))\nprint('\\n'.join(bad))\nsys.exit(1 if bad else 0)\n";
    let out = Command::new(py)
        .arg("-c")
        .arg(script)
        .args(&written)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "MuJoCo rejects MJCF written for bad input:\n{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}
