//! The command output the docs show is what capstan prints: every block of
//! `docs/*.md` and `docs/examples/*.md` introduced by a directive
//!
//! ```text
//! <!-- output: capstan ARGS [:: SELECTION] -->
//! ```text
//! …
//! ```
//! ```
//!
//! is the output of `capstan ARGS` run in the checkout (so paths read
//! `examples/…`), cut to SELECTION: items separated by ` ; `, each
//! `stderr` (show stderr instead of stdout), `para PREFIX` (the
//! blank-line-separated paragraphs whose first line starts with PREFIX),
//! `lines PREFIX` (the lines that start with PREFIX after their indent,
//! shown without it) or
//! `xml TAG` (the lines from the first that starts with `<TAG` to the first
//! `</TAG>` after it), shown in the items' order. ARGS are split on spaces.
//! `CAPSTAN_UPDATE_DOCS=1` rewrites the blocks.

use crate::common::peers::repo_dir;
use std::path::{Path, PathBuf};
use std::process::Command;

const OPEN: &str = "<!-- output: capstan ";
const CLOSE: &str = " -->";

/// The markdown files that may hold directives.
fn doc_files() -> Vec<PathBuf> {
    let mut out = Vec::new();
    for dir in ["docs", "docs/examples"] {
        let Ok(rd) = std::fs::read_dir(repo_dir().join(dir)) else {
            continue;
        };
        out.extend(
            rd.map(|e| e.unwrap().path())
                .filter(|p| p.extension().is_some_and(|e| e == "md")),
        );
    }
    out.sort();
    out
}

/// One selection item of a directive.
enum Item<'a> {
    Stderr,
    Para(&'a str),
    Xml(&'a str),
    Lines(&'a str),
}

fn items(sel: &str) -> Vec<Item<'_>> {
    sel.split(" ; ")
        .filter(|s| !s.trim().is_empty())
        .map(|s| {
            let s = s.trim();
            if s == "stderr" {
                Item::Stderr
            } else if let Some(p) = s.strip_prefix("para ") {
                Item::Para(p)
            } else if let Some(t) = s.strip_prefix("xml ") {
                Item::Xml(t)
            } else if let Some(t) = s.strip_prefix("lines ") {
                Item::Lines(t)
            } else {
                panic!("unknown selection item `{s}`")
            }
        })
        .collect()
}

/// What one item selects from `text` (lines ending in a newline).
fn select(directive: &str, item: &Item, text: &str) -> String {
    let lines: Vec<&str> = text.lines().collect();
    let picked: Vec<&str> = match *item {
        Item::Stderr => return String::new(),
        Item::Para(pre) => {
            let paras: Vec<&str> = text
                .split("\n\n")
                .filter(|p| p.starts_with(pre))
                .map(|p| p.trim_end())
                .collect();
            assert!(!paras.is_empty(), "`{directive}`: no paragraph `{pre}`");
            return paras.join("\n\n") + "\n\n";
        }
        Item::Lines(pre) => lines
            .iter()
            .map(|l| l.trim_start())
            .filter(|l| l.starts_with(pre))
            .collect(),
        Item::Xml(tag) => {
            let open = format!("<{tag}");
            let close = format!("</{tag}>");
            let start = lines
                .iter()
                .position(|l| l.trim_start().starts_with(&open))
                .unwrap_or_else(|| panic!("`{directive}`: no <{tag}>"));
            let len = lines[start..]
                .iter()
                .position(|l| l.trim() == close)
                .unwrap_or_else(|| panic!("`{directive}`: no </{tag}>"));
            lines[start..=start + len].to_vec()
        }
    };
    assert!(!picked.is_empty(), "`{directive}`: nothing selected");
    picked.iter().map(|l| format!("{l}\n")).collect()
}

/// `capstan ARGS`, cut to the selection.
fn output(directive: &str) -> String {
    let (args, sel) = directive.split_once(" :: ").unwrap_or((directive, ""));
    let items = items(sel);
    let out = Command::new(env!("CARGO_BIN_EXE_capstan"))
        .args(args.split_whitespace())
        .current_dir(repo_dir())
        .env("NO_COLOR", "1")
        .output()
        .unwrap();
    let stderr = items.iter().any(|i| matches!(i, Item::Stderr));
    let text = String::from_utf8(if stderr { out.stderr } else { out.stdout }).unwrap();
    assert!(!text.is_empty(), "`capstan {args}` printed nothing");
    let kept: String = items.iter().map(|i| select(directive, i, &text)).collect();
    let kept = if kept.is_empty() { text } else { kept };
    kept.trim_end().to_string() + "\n"
}

/// The file with every directive's block replaced by the output, and the
/// number of directives.
fn regenerate(path: &Path) -> (String, usize) {
    let text = std::fs::read_to_string(path).unwrap();
    let lines: Vec<&str> = text.split_inclusive('\n').collect();
    let mut out = String::new();
    let mut count = 0;
    let mut i = 0;
    while i < lines.len() {
        let line = lines[i];
        out.push_str(line);
        i += 1;
        let t = line.trim_end();
        let Some(d) = t.strip_prefix(OPEN).and_then(|d| d.strip_suffix(CLOSE)) else {
            continue;
        };
        count += 1;
        let name = path.display();
        assert!(
            lines.get(i).is_some_and(|l| l.starts_with("```")),
            "{name}: `{t}` is not followed by a code block"
        );
        out.push_str(lines[i]);
        i += 1;
        while i < lines.len() && lines[i].trim_end() != "```" {
            i += 1;
        }
        assert!(i < lines.len(), "{name}: unclosed block after `{t}`");
        out.push_str(&output(d));
        out.push_str(lines[i]);
        i += 1;
    }
    (out, count)
}

#[test]
fn docs_show_what_capstan_prints() {
    let update = std::env::var_os("CAPSTAN_UPDATE_DOCS").is_some_and(|v| v == "1");
    let mut total = 0;
    let mut stale = Vec::new();
    for f in doc_files() {
        let (want, n) = regenerate(&f);
        total += n;
        if n == 0 {
            continue;
        }
        if update {
            std::fs::write(&f, &want).unwrap();
        } else if std::fs::read_to_string(&f).unwrap() != want {
            stale.push(f.display().to_string());
        }
    }
    assert!(
        stale.is_empty(),
        "output shown in these docs differs from capstan's (CAPSTAN_UPDATE_DOCS=1 rewrites them; review the diff): {stale:?}"
    );
    // The four example pages and the worked example of docs/analysis.md.
    assert!(total >= 12, "only {total} directives");
}
