//! Golden tests for the xacro expression evaluator.
//!
//! `tests/data/xacro_eval_cases.jsonl` was generated once with the reference
//! Python xacro 2.1.1 (`tests/data/gen_xacro_eval_cases.py`). The pure-Rust
//! test replays every case; `oracle_agrees_with_committed_cases` re-runs the
//! generator in `--check` mode when the oracle is available.

use std::collections::HashMap;
use std::path::PathBuf;

use capstan::xacro::eval::{
    Dict, EvalResult, Scope, SubstArgs, Value, eval_expr, eval_literal, eval_text, load_yaml_str,
    py_repr, py_str,
};

/// Cases where capstan deliberately differs (documented in docs/xacro.md).
const KNOWN_DEVIATIONS: &[&str] = &[
    // YAML timestamps are kept as strings (no datetime type).
    "a: 2001-12-14",
];

struct TestScope {
    props: HashMap<&'static str, Value>,
}

impl TestScope {
    fn new() -> Self {
        let mut d = Dict::new();
        let _ = d.insert(Value::str("k"), Value::Int(1));
        let _ = d.insert(Value::str("j"), Value::str("x"));
        let props = HashMap::from([
            ("a", Value::Int(1)),
            ("b", Value::Float(2.5)),
            ("s", Value::str("hello")),
            (
                "l",
                Value::list(vec![Value::Int(1), Value::Int(2), Value::Int(3)]),
            ),
            ("d", Value::dict(d)),
            ("t", Value::tuple(vec![Value::Int(1), Value::str("a")])),
            ("flag", Value::Bool(true)),
            ("fmt", Value::str("{:.3f}")),
            ("name", Value::str("arm")),
        ]);
        TestScope { props }
    }
}

impl Scope for TestScope {
    fn lookup(&self, name: &str) -> EvalResult<Option<Value>> {
        Ok(self.props.get(name).cloned())
    }
    fn message(&self, _: capstan::xacro::eval::MessageLevel, _: &str, _: bool) {}
}

struct TestArgs;

impl SubstArgs for TestArgs {
    fn arg(&self, name: &str) -> Option<String> {
        match name {
            "x" => Some("5".into()),
            "y" => Some("hello".into()),
            "flag" => Some("true".into()),
            _ => None,
        }
    }
    fn env(&self, name: &str) -> Option<String> {
        if name == "CAPSTAN_SURELY_UNSET_VAR" {
            None
        } else {
            std::env::var(name).ok()
        }
    }
}

fn data_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data")
}

/// Map a Python exception name to the error kinds that count as a match.
fn matches_error(python: &str, got: &str) -> bool {
    let alias = match python {
        "ArgException" => "SubstitutionException",
        other => other,
    };
    alias == got
}

fn type_name(v: &Value) -> String {
    v.type_name().to_string()
}

fn run_case(
    kind: &str,
    input: &str,
    scope: &TestScope,
) -> Result<(String, Option<String>), String> {
    let r = match kind {
        "expr" => eval_expr(input, scope, &TestArgs).map(|v| (py_str(&v), None)),
        "text" => eval_text(input, scope, &TestArgs).map(|v| (py_str(&v), Some(type_name(&v)))),
        "literal" => Ok((py_repr(&eval_literal(input)), None)),
        "yaml" => load_yaml_str(input).map(|v| (py_str(&v), None)),
        other => return Err(format!("unknown kind {other}")),
    };
    r.map_err(|e| e.kind.python_name().to_string())
}

#[test]
fn golden_cases_match_reference() {
    let text =
        std::fs::read_to_string(data_path().join("xacro_eval_cases.jsonl")).unwrap_or_default();
    let scope = TestScope::new();
    let mut failures = Vec::new();
    let mut count = 0;
    for line in text.lines().filter(|l| !l.trim().is_empty()) {
        let row: serde_json::Value = serde_json::from_str(line).unwrap_or_default();
        let kind = row["kind"].as_str().unwrap_or("");
        let input = row["input"].as_str().unwrap_or("");
        if KNOWN_DEVIATIONS.contains(&input) {
            continue;
        }
        count += 1;
        let got = run_case(kind, input, &scope);
        let ok = match (&got, row.get("error").and_then(|e| e.as_str())) {
            (Err(g), Some(want)) => matches_error(want, g),
            (Ok(_), Some(_)) | (Err(_), None) => false,
            (Ok((s, ty)), None) => {
                let want = row["expect"].as_str().unwrap_or("");
                let want_ty = row.get("type").and_then(|t| t.as_str());
                s == want && (want_ty.is_none() || ty.as_deref() == want_ty)
            }
        };
        if !ok {
            failures.push(format!("{kind} {input:?}: got {got:?}, want {line}"));
        }
    }
    eprintln!("{count} golden cases checked");
    assert!(count >= 400, "only {count} cases loaded");
    assert!(
        failures.is_empty(),
        "{} of {count} cases differ:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

fn python() -> Option<PathBuf> {
    let p = std::env::var_os("CAPSTAN_PYTHON")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(".venv/bin/python"));
    let ok = std::process::Command::new(&p)
        .args(["-c", "import xacro"])
        .output()
        .is_ok_and(|o| o.status.success());
    ok.then_some(p)
}

#[test]
fn oracle_agrees_with_committed_cases() {
    let Some(py) = python() else {
        let msg = "reference xacro not available (set CAPSTAN_PYTHON)";
        assert!(
            std::env::var("CAPSTAN_REQUIRE_PEERS").as_deref() != Ok("1"),
            "{msg}"
        );
        eprintln!("skipping oracle re-check: {msg}");
        return;
    };
    let out = std::process::Command::new(py)
        .arg(data_path().join("gen_xacro_eval_cases.py"))
        .arg("--check")
        .output();
    let out = match out {
        Ok(o) => o,
        Err(e) => panic!("running the oracle failed: {e}"),
    };
    assert!(
        out.status.success(),
        "oracle disagrees with committed cases:\n{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}
