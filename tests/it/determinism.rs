//! The same input gives byte-identical output across runs (each run is a
//! new process, so a new HashMap seed), thread counts and file order.

use std::path::Path;
use std::process::Command;

fn run(args: &[&str]) -> (Option<i32>, Vec<u8>) {
    let out = Command::new(env!("CARGO_BIN_EXE_capstan"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(args)
        .env_remove("NO_COLOR")
        .output()
        .unwrap();
    (out.status.code(), out.stdout)
}

fn repo_files(dir: &str) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(Path::new(env!("CARGO_MANIFEST_DIR")).join(dir))
        .unwrap()
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "urdf"))
        .map(|p| format!("{dir}/{}", p.file_name().unwrap().to_string_lossy()))
        .collect();
    v.sort();
    v
}

#[test]
fn lint_output_is_identical_across_runs_threads_and_order() {
    let files = repo_files("tests/bad");
    let mut reversed = files.clone();
    reversed.reverse();
    for fmt in ["human", "json", "sarif", "github", "junit"] {
        let base: Vec<&str> = vec!["lint", "--format", fmt, "--color", "never"];
        let with = |extra: &[&str], fs: &[String]| {
            let mut a = base.clone();
            a.extend_from_slice(extra);
            a.extend(fs.iter().map(String::as_str));
            run(&a)
        };
        let first = with(&[], &files);
        assert_eq!(first.0, Some(1));
        assert_eq!(first, with(&[], &files), "{fmt}: second run differs");
        assert_eq!(
            first,
            with(&["-j", "1"], &files),
            "{fmt}: one thread differs"
        );
        assert_eq!(
            first,
            with(&["-j", "7"], &files),
            "{fmt}: seven threads differ"
        );
        assert_eq!(
            first,
            with(&[], &reversed),
            "{fmt}: reversed file order differs"
        );
    }
}

#[test]
fn analyze_and_convert_are_deterministic() {
    for f in repo_files("examples") {
        for fmt in ["json", "yaml", "text"] {
            let a = run(&["analyze", &f, "--format", fmt]);
            assert_eq!(
                a,
                run(&["analyze", &f, "--format", fmt]),
                "analyze {f} {fmt}"
            );
        }
        let c = run(&["convert", &f, "--to", "mjcf"]);
        assert_eq!(c.0, Some(0), "convert {f}");
        assert_eq!(c, run(&["convert", &f, "--to", "mjcf"]), "convert {f}");
        for fmt in ["dot", "svg"] {
            let g = run(&["graph", &f, "--format", fmt]);
            assert_eq!(g.0, Some(0), "graph {f} {fmt}");
            assert_eq!(g, run(&["graph", &f, "--format", fmt]), "graph {f} {fmt}");
        }
        let h = run(&["analyze", &f, "--format", "html"]);
        assert_eq!(h, run(&["analyze", &f, "--format", "html"]), "html {f}");
        for to in ["urdf", "yaml", "json"] {
            let c = run(&["convert", &f, "--to", to]);
            assert_eq!(c.0, Some(0), "convert {f} --to {to}");
            assert_eq!(
                c,
                run(&["convert", &f, "--to", to]),
                "convert {f} --to {to}"
            );
        }
    }
}

#[test]
fn xacro_expansion_is_deterministic() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/xacro");
    let mut files: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.to_string_lossy().ends_with(".xacro"))
        .map(|p| p.display().to_string())
        .collect();
    files.sort();
    assert!(!files.is_empty());
    for f in files.iter().take(40) {
        let a = run(&["expand", f]);
        assert_eq!(a, run(&["expand", f]), "expand {f}");
    }
}
