//! The XML tree writes every corpus file back byte for byte.

use crate::common;

use capstan::source::SourceMap;
use capstan::xml::{ParseOptions, parse, write};
use common::peers::{peer_script, python, require_peer, shared_dir};
use std::path::{Path, PathBuf};

fn round_trip(path: &Path) -> Result<(), String> {
    let bytes = std::fs::read(path).map_err(|e| e.to_string())?;
    let (text, bom) = capstan::source::decode(&bytes).map_err(|e| e.message)?;
    let text = capstan::source::Text::from(text);
    let mut sm = SourceMap::new();
    let id = sm.add(path.display().to_string(), None, text.clone());
    let (doc, diags) = parse(&text, id, &ParseOptions::default());
    let mut doc = doc.ok_or_else(|| format!("{diags:?}"))?;
    doc.bom = bom;
    let out = write::to_string(&doc);
    let mut expected = String::new();
    if bom {
        expected.push('\u{feff}');
    }
    expected.push_str(&text);
    if out != expected {
        return Err("output differs".into());
    }
    Ok(())
}

fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for e in entries.filter_map(Result::ok) {
        let p = e.path();
        if p.is_dir() {
            walk(&p, out);
        } else if p
            .extension()
            .is_some_and(|x| x == "xacro" || x == "urdf" || x == "xml")
        {
            out.push(p);
        }
    }
}

#[test]
fn ros2_control_demos_round_trip() {
    let Some(shared) = require_peer("shared dir", shared_dir()) else {
        return;
    };
    let mut files = Vec::new();
    walk(&shared.join("corpus"), &mut files);
    assert!(files.len() >= 32, "{}", files.len());
    let failures: Vec<String> = files
        .iter()
        .filter_map(|f| round_trip(f).err().map(|e| format!("{}: {e}", f.display())))
        .collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn example_robot_data_round_trips() {
    let Some(py) = require_peer("python with example-robot-data", python()) else {
        return;
    };
    let out = std::process::Command::new(py)
        .arg(peer_script("erd_urdfs.py"))
        .output()
        .unwrap();
    let list = String::from_utf8_lossy(&out.stdout).into_owned();
    let files: Vec<&str> = list.lines().collect();
    assert_eq!(files.len(), 69);
    let failures: Vec<String> = files
        .iter()
        .filter_map(|f| round_trip(Path::new(f)).err().map(|e| format!("{f}: {e}")))
        .collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
