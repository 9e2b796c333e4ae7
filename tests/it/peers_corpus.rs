//! The peer tools on the real inputs the product tests use: the shared
//! ros2_control_demos corpus through the reference xacro + check_urdf, and
//! the example-robot-data URDFs with their package:// mappings. These pin
//! the facts recorded in tools/peers/README.md.

use crate::common;

use common::peers::*;
use std::collections::BTreeMap;
use std::fs;
use std::path::PathBuf;
use std::process::Command;

fn corpus_xacros(corpus: &std::path::Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    for pkg in fs::read_dir(corpus).expect("read corpus") {
        let urdf = pkg.expect("dir entry").path().join("urdf");
        let Ok(entries) = fs::read_dir(&urdf) else {
            continue;
        };
        for e in entries {
            let p = e.expect("dir entry").path();
            if p.to_string_lossy().ends_with(".urdf.xacro") {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

/// Real defects capstan reports in the expanded corpus, with the reason:
/// none (example_11's virtual wheels, massless links with no collision
/// geometry on moving joints, are U025 warnings since issue 12 item 4).
const CORPUS_DEFECTS: &[(&str, &[&str], &str)] = &[];

#[test]
fn corpus_xacros_expand_with_reference_xacro_and_pass_check_urdf() {
    let Some(py) = require_peer("python with mujoco", python()) else {
        return;
    };
    let Some(check) = require_peer("check_urdf", tool("check_urdf")) else {
        return;
    };
    let Some(shared) = require_peer("shared dir", shared_dir()) else {
        return;
    };
    let corpus = shared.join("corpus").join("ros2_control_demos");
    let files = corpus_xacros(&corpus);
    assert_eq!(files.len(), 16, "top-level corpus xacros: {files:?}");
    let out_dir = scratch_dir("corpus_xacro");
    let mut failures = Vec::new();
    for (i, file) in files.iter().enumerate() {
        let out_path = out_dir.join(format!("{i:02}.urdf"));
        let out = Command::new(&py)
            .arg(peer_script("xacro.py"))
            .arg(file)
            .arg("-o")
            .arg(&out_path)
            .env("CAPSTAN_PACKAGE_PATH", &corpus)
            .output()
            .expect("run xacro.py");
        if !out.status.success() {
            failures.push(format!("xacro {}: {}", file.display(), describe(&out)));
            continue;
        }
        let out = run(&check, [&out_path]);
        if !out.status.success() {
            failures.push(format!("check_urdf {}: {}", file.display(), describe(&out)));
        }
        // capstan lints the expansion: no error but the real defects listed.
        let mut resolver = capstan::source::PackageResolver::new();
        resolver.set_ros_package_path(&corpus.to_string_lossy());
        let mut session = capstan::driver::session::Session::new(resolver, Default::default());
        let loaded = session.load_file(&out_path);
        let errors: Vec<String> = session
            .lint(&loaded)
            .iter()
            .filter(|d| d.is_error())
            .map(|d| format!("{} {}", d.code, d.message))
            .collect();
        let shown = file.display().to_string();
        let expected: &[&str] = CORPUS_DEFECTS
            .iter()
            .find(|(f, _, _)| shown.ends_with(f))
            .map_or(&[], |(_, codes, _)| codes);
        let codes: Vec<&str> = errors.iter().filter_map(|e| e.split(' ').next()).collect();
        let mut uniq = codes.clone();
        uniq.dedup();
        if uniq != expected {
            failures.push(format!(
                "capstan lint {shown}: {errors:?}, expected {expected:?}"
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}

#[test]
fn erd_urdfs_are_listed_and_their_package_uris_resolve() {
    let Some(py) = require_peer("python with mujoco", python()) else {
        return;
    };
    let out = run(&py, [peer_script("erd_urdfs.py")]);
    assert!(out.status.success(), "{}", describe(&out));
    let files: Vec<PathBuf> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(PathBuf::from)
        .collect();
    assert_eq!(files.len(), 69, "example-robot-data 6.0.0 ships 69 URDFs");
    assert!(files.windows(2).all(|w| w[0] < w[1]), "sorted");
    assert!(files.iter().all(|f| f.is_absolute() && f.is_file()));

    let out = run(&py, [peer_script("erd_urdfs.py"), "--packages".into()]);
    assert!(out.status.success(), "{}", describe(&out));
    let packages: BTreeMap<String, PathBuf> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(|l| {
            let (name, dir) = l.split_once('=').expect("NAME=DIR");
            (name.to_string(), PathBuf::from(dir))
        })
        .collect();
    assert!(packages.contains_key("example-robot-data"), "{packages:?}");

    let (mut resolved, mut empty_name, mut missing) = (0, 0, Vec::new());
    for f in &files {
        let text = fs::read_to_string(f).expect("read urdf");
        for uri in text.split("package://").skip(1) {
            let uri = &uri[..uri.find(['"', '\'']).unwrap_or(uri.len())];
            let (name, rest) = uri.split_once('/').unwrap_or((uri, ""));
            if name.is_empty() {
                empty_name += 1;
                continue;
            }
            match packages.get(name) {
                Some(dir) if dir.join(rest).is_file() => resolved += 1,
                _ => missing.push(format!("{}: package://{uri}", f.display())),
            }
        }
    }
    assert!(missing.is_empty(), "unresolved:\n{}", missing.join("\n"));
    assert_eq!(resolved, 2149);
    // talos_full_v2*.urdf use package:///example-robot-data/... (empty name).
    assert_eq!(empty_name, 186);
}
