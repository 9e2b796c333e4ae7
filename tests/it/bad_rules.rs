//! Every file in `tests/bad/tendon/` (one per T rule) and
//! `tests/bad/transmission/` (one per R rule), named `CODE-name.urdf`, makes
//! `capstan lint` exit 1 with a diagnostic of that code at a line:col, and
//! never panics.

use std::path::PathBuf;
use std::process::Command;

fn bad_files(folder: &str) -> Vec<PathBuf> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/bad")
        .join(folder);
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "urdf"))
        .collect();
    files.sort();
    files
}

/// Every file of `tests/bad/FOLDER` is for one rule of the family `prefix`,
/// in code order, and exits 1 with that code at a line:col.
fn each_bad_file_exits_1_with_its_code_and_position(folder: &str, prefix: char) {
    let files = bad_files(folder);
    let codes: Vec<&str> = capstan::lint::all_rules()
        .iter()
        .map(|r| r.code.as_str())
        .filter(|c| c.starts_with(prefix))
        .collect();
    assert_eq!(files.len(), codes.len(), "one bad file per {prefix} rule");
    for (file, code) in files.iter().zip(&codes) {
        let name = file.file_name().unwrap().to_string_lossy().to_string();
        assert!(name.starts_with(code), "{name} should be for {code}");
        let out = Command::new(env!("CARGO_BIN_EXE_capstan"))
            .args(["lint", "--color", "never"])
            .arg(file)
            .output()
            .unwrap();
        let stdout = String::from_utf8_lossy(&out.stdout);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{name}:\n{stdout}{stderr}");
        assert!(!stderr.contains("panicked"), "{name} panicked: {stderr}");
        let header = format!("[{code}]:");
        let mut lines = stdout.lines();
        let found = lines.by_ref().any(|l| l.contains(&header));
        let pos = lines.next().unwrap_or("");
        assert!(found, "{name}: no {code} diagnostic:\n{stdout}");
        let loc = pos.rsplit(':').take(2).collect::<Vec<_>>();
        assert!(
            pos.contains("-->")
                && loc.len() == 2
                && loc.iter().all(|p| p.trim().parse::<u32>().is_ok()),
            "{name}: {code} has no line:col: {pos}"
        );
    }
}

fn json_output_has_codes(folder: &str, prefix: char) {
    for file in bad_files(folder) {
        let out = Command::new(env!("CARGO_BIN_EXE_capstan"))
            .args(["lint", "--format", "json"])
            .arg(&file)
            .output()
            .unwrap();
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        let diags = v["diagnostics"].as_array().unwrap();
        assert!(
            diags
                .iter()
                .any(|d| d["code"].as_str().is_some_and(|c| c.starts_with(prefix)))
        );
    }
}

#[test]
fn tendon_rules() {
    each_bad_file_exits_1_with_its_code_and_position("tendon", 'T');
    json_output_has_codes("tendon", 'T');
}

#[test]
fn transmission_rules() {
    each_bad_file_exits_1_with_its_code_and_position("transmission", 'R');
    json_output_has_codes("transmission", 'R');
}
