//! SARIF 2.1.0, the format GitHub code scanning uploads. Every rule that
//! fired is described in `tool.driver.rules` with its documentation.
#![allow(
    clippy::indexing_slicing,
    reason = "serde_json::Value indexing: reading a missing key or index gives Null, and writes go to objects built in this module"
)]

use super::FileReport;
use crate::diag::Severity;
use serde_json::{Value, json};
use std::collections::BTreeMap;

fn level(s: Severity) -> &'static str {
    match s {
        Severity::Error => "error",
        Severity::Warning => "warning",
        Severity::Info => "note",
    }
}

/// A relative, forward-slash URI for a path as the user gave it.
fn uri(path: &str) -> String {
    let p = path.strip_prefix("./").unwrap_or(path);
    p.replace('\\', "/")
        .split('/')
        .map(|seg| seg.replace('%', "%25").replace(' ', "%20"))
        .collect::<Vec<_>>()
        .join("/")
}

pub fn sarif(files: &[FileReport], rules: &super::Rules<'_>) -> String {
    let mut rule_index: BTreeMap<&str, usize> = BTreeMap::new();
    for d in files.iter().flat_map(|f| &f.located) {
        let n = rule_index.len();
        rule_index.entry(d.code).or_insert(n);
    }
    let mut rules: Vec<(usize, Value)> = rule_index
        .iter()
        .map(|(&code, &i)| (i, rule_json(code, rules)))
        .collect();
    rules.sort_by_key(|(i, _)| *i);
    let results: Vec<Value> = files
        .iter()
        .flat_map(|f| &f.located)
        .map(|d| {
            let mut region = json!({});
            if let (Some(l), Some(c)) = (d.line, d.column) {
                region = json!({ "startLine": l, "startColumn": c });
                if let (Some(el), Some(ec)) = (d.end_line, d.end_column) {
                    region["endLine"] = json!(el);
                    region["endColumn"] = json!(ec.max(if el == l { c } else { 1 }));
                }
            }
            let file = crate::diag::text::escape(&d.file);
            let mut phys = json!({ "artifactLocation": { "uri": uri(&file) } });
            if d.line.is_some() {
                phys["region"] = region;
            }
            json!({
                "ruleId": d.code,
                "ruleIndex": rule_index.get(d.code).copied().unwrap_or(0),
                "level": level(d.severity),
                "message": { "text": crate::diag::text::message(&d.message) },
                "locations": [ { "physicalLocation": phys } ],
            })
        })
        .collect();
    let v = json!({
        "$schema": "https://json.schemastore.org/sarif-2.1.0.json",
        "version": "2.1.0",
        "runs": [ {
            "tool": { "driver": {
                "name": "capstan",
                "version": env!("CARGO_PKG_VERSION"),
                "rules": rules.into_iter().map(|(_, r)| r).collect::<Vec<_>>(),
            } },
            "columnKind": "unicodeCodePoints",
            "results": results,
        } ],
    });
    let mut text = serde_json::to_string_pretty(&v).unwrap_or_default();
    text.push('\n');
    text
}

fn rule_json(code: &str, rules: &super::Rules<'_>) -> Value {
    match rules(code) {
        Some(r) => json!({
            "id": code,
            "name": r.name,
            "shortDescription": { "text": r.summary },
            "fullDescription": { "text": r.summary },
            "help": { "text": r.doc, "markdown": r.doc },
            "defaultConfiguration": { "level": level(r.severity) },
        }),
        None => json!({ "id": code, "shortDescription": { "text": code } }),
    }
}
