//! The analysis as one self-contained HTML page for a design review:
//! verdicts, the mechanism graph and kinematic tree as inline SVG
//! ([`super::svg`]), the equivalent chain's DH table, the matrices and the
//! diagnostics. No scripts, no external resources: inline CSS only.
//!
//! Written from the same JSON value as `--format json`, and every number is
//! printed with `serde_json`'s own formatting, so the page shows exactly
//! the numbers of the JSON document. All text goes through [`svg::esc`].
#![allow(
    clippy::indexing_slicing,
    reason = "serde_json::Value indexing: reading a missing key or index gives Null, and writes go to objects built in this module"
)]

use super::analysis::{Document, GraphSection};
use super::svg::{self, Tree, esc};
use super::text::transpose;
use serde_json::Value;
use std::fmt::Write as _;

const CSS: &str = "\
:root{color-scheme:light}
body{font-family:DejaVu Sans,Verdana,Arial,Helvetica,sans-serif;margin:0;background:#f3f4f6;color:#111827;font-size:14px;line-height:1.45}
main{max-width:1240px;margin:0 auto;padding:20px 24px 40px}
header h1{margin:0 0 2px;font-size:26px}
header p{margin:0;color:#4b5563}
h2{font-size:18px;margin:0 0 10px}
h3{font-size:14px;margin:16px 0 6px;color:#374151}
section{background:#fff;border:1px solid #e5e7eb;border-radius:8px;padding:16px 20px;margin:16px 0}
.verdicts{display:flex;flex-wrap:wrap;gap:12px;margin:16px 0}
.verdict{background:#fff;border:1px solid #e5e7eb;border-left:6px solid #9ca3af;border-radius:8px;padding:10px 16px;flex:1 1 140px}
.verdict .k{font-size:12px;color:#6b7280;text-transform:uppercase;letter-spacing:.04em}
.verdict .v{font-size:22px;font-weight:bold}
.verdict.good{border-left-color:#16a34a}.verdict.bad{border-left-color:#dc2626}.verdict.warn{border-left-color:#d97706}
.pictures{display:flex;flex-wrap:wrap;gap:16px;align-items:flex-start}
.pictures figure{margin:0;overflow-x:auto;max-width:100%}
svg.picture{display:block;max-width:100%;height:auto;border:1px solid #e5e7eb;border-radius:6px}
table{border-collapse:collapse;margin:4px 0 8px;font-variant-numeric:tabular-nums}
th,td{border:1px solid #d1d5db;padding:3px 9px;text-align:right;white-space:nowrap}
th{background:#f9fafb;font-weight:600}
td.l,th.l{text-align:left}
td.z{color:#9ca3af}
.note{color:#4b5563;font-size:13px}
.sev-error{color:#b91c1c;font-weight:bold}.sev-warning{color:#b45309;font-weight:bold}
.wrap{overflow-x:auto}
footer{color:#6b7280;font-size:12px;margin-top:24px}
code{font-family:DejaVu Sans Mono,Menlo,Consolas,monospace;font-size:13px}
";

/// A JSON value as the JSON document writes it (strings without quotes).
fn cell(x: &Value) -> String {
    match x {
        Value::String(s) => s.clone(),
        Value::Null => "–".into(),
        other => other.to_string(),
    }
}

fn strs(v: &Value) -> Vec<String> {
    v.as_array()
        .into_iter()
        .flatten()
        .map(|x| x.as_str().unwrap_or("").to_string())
        .collect()
}

fn is_zero(x: &Value) -> bool {
    x.as_f64() == Some(0.0)
}

/// A matrix with row and column headings.
fn matrix(out: &mut String, title: &str, note: &str, m: &Value, rows: &[String], cols: &[String]) {
    let data: Vec<&Vec<Value>> = m
        .as_array()
        .into_iter()
        .flatten()
        .filter_map(Value::as_array)
        .collect();
    let _ = writeln!(out, "<h3>{}</h3>", esc(title));
    if !note.is_empty() {
        let _ = writeln!(out, "<p class=\"note\">{}</p>", esc(note));
    }
    if data.is_empty() {
        out.push_str("<p class=\"note\">(none)</p>\n");
        return;
    }
    let ncols = data.iter().map(|r| r.len()).max().unwrap_or(0);
    out.push_str("<div class=\"wrap\"><table class=\"matrix\">\n<tr><th></th>");
    for j in 0..ncols {
        let _ = write!(
            out,
            "<th>{}</th>",
            esc(cols.get(j).map_or("", String::as_str))
        );
    }
    out.push_str("</tr>\n");
    for (i, r) in data.iter().enumerate() {
        let _ = write!(
            out,
            "<tr><th class=\"l\">{}</th>",
            esc(rows.get(i).map_or("", String::as_str))
        );
        for j in 0..ncols {
            match r.get(j) {
                Some(x) if is_zero(x) => {
                    let _ = write!(out, "<td class=\"z\">{}</td>", esc(&cell(x)));
                }
                Some(x) => {
                    let _ = write!(out, "<td>{}</td>", esc(&cell(x)));
                }
                None => out.push_str("<td></td>"),
            }
        }
        out.push_str("</tr>\n");
    }
    out.push_str("</table></div>\n");
}

fn numbered(prefix: &str, n: usize) -> Vec<String> {
    (1..=n).map(|k| format!("{prefix}{k}")).collect()
}

fn vector(v: &Value) -> String {
    let parts: Vec<String> = v.as_array().into_iter().flatten().map(cell).collect();
    format!("({})", parts.join(", "))
}

fn verdict(out: &mut String, class: &str, key: &str, value: &str) {
    let _ = writeln!(
        out,
        "<div class=\"verdict {class}\"><div class=\"k\">{}</div><div class=\"v\">{}</div></div>",
        esc(key),
        esc(value)
    );
}

fn verdicts(v: &Value, out: &mut String) {
    let diags: Vec<&Value> = v["diagnostics"].as_array().into_iter().flatten().collect();
    let errors = diags.iter().filter(|d| d["severity"] == "error").count();
    let warnings = diags.iter().filter(|d| d["severity"] == "warning").count();
    out.push_str("<div class=\"verdicts\" id=\"verdicts\">\n");
    match v["controllable"].as_bool() {
        Some(true) => verdict(out, "good", "controllable", "yes"),
        Some(false) => verdict(out, "bad", "controllable", "no"),
        None => verdict(out, "warn", "controllable", "not analysed"),
    }
    verdict(out, "", "degrees of freedom", &cell(&v["dof"]));
    let tendons: Vec<&Value> = v["tendons"].as_array().into_iter().flatten().collect();
    let mut kinds: Vec<String> = Vec::new();
    for kind in ["open", "endless", "drive"] {
        let k = tendons.iter().filter(|t| t["kind"] == kind).count();
        if k > 0 {
            kinds.push(format!("{k} {kind}"));
        }
    }
    let inputs = if kinds.is_empty() {
        "0".to_string()
    } else {
        kinds.join(", ")
    };
    verdict(out, "", "tendons and drives", &inputs);
    verdict(out, "", "rank of A_rot", &cell(&v["rank"]));
    let complete = v["complete"].as_bool() == Some(true);
    verdict(
        out,
        if complete { "good" } else { "warn" },
        "analysis",
        if complete { "complete" } else { "incomplete" },
    );
    let class = if errors > 0 {
        "bad"
    } else if warnings > 0 {
        "warn"
    } else {
        "good"
    };
    verdict(
        out,
        class,
        "errors / warnings",
        &format!("{errors} / {warnings}"),
    );
    out.push_str("</div>\n");
    // The sentence the text report prints, for the reader who wants why.
    let tensions: Vec<&Value> = v["tensions"].as_array().into_iter().flatten().collect();
    if v["controllable"].as_bool() == Some(true) && tensions.iter().all(|t| is_zero(t)) {
        out.push_str("<p class=\"note\">Controllable: no input is an open tendon (endless tendons and drives push and pull), so no pretension is needed.</p>\n");
    } else if v["controllable"].as_bool() == Some(true) {
        let _ = writeln!(
            out,
            "<p class=\"note\">Controllable: the tensions {} load no joint, so every joint torque can be produced with positive tensions.</p>",
            esc(&vector(&v["tensions"]))
        );
    } else if v["controllable"].as_bool() == Some(false) {
        let joints = strs(&v["joints"]);
        let x: Vec<Value> = v["uncontrollable_direction"]
            .as_array()
            .cloned()
            .unwrap_or_default();
        let dir: Vec<String> = joints
            .iter()
            .zip(&x)
            .map(|(j, x)| format!("{j} = {}", cell(x)))
            .collect();
        let _ = writeln!(
            out,
            "<p class=\"note\">Not controllable: no inputs resist the motion {}.</p>",
            esc(&dir.join(", "))
        );
    }
}

fn pictures(doc: &Document<'_>, tree: &Tree, out: &mut String) {
    let robot = doc.value["robot"].as_str().unwrap_or("robot");
    out.push_str("<section id=\"pictures\">\n<h2>Mechanism graph and kinematic tree</h2>\n<div class=\"pictures\">\n<figure>\n");
    match doc.graph {
        Some(g) => out.push_str(&svg::mechanism_panel_of(robot, g).to_svg_element()),
        None => out.push_str("<p class=\"note\">No mechanism graph: the tendon extension could not be built (see the diagnostics).</p>\n"),
    }
    out.push_str("</figure>\n<figure>\n");
    out.push_str(&svg::tree_panel(robot, tree).to_svg_element());
    out.push_str("</figure>\n</div>\n");
    let mut circuits = doc
        .graph
        .into_iter()
        .flat_map(GraphSection::circuits)
        .peekable();
    if circuits.peek().is_some() {
        out.push_str("<h3>f-circuits</h3>\n<table id=\"f-circuits\"><tr><th class=\"l\">pulley pair</th><th class=\"l\">tree path</th><th class=\"l\">transfer vertex</th></tr>\n");
        for c in circuits {
            let _ = writeln!(
                out,
                "<tr><td class=\"l\">{}</td><td class=\"l\">{}</td><td class=\"l\">{}</td></tr>",
                esc(&strs(&c["pulleys"]).join("–")),
                esc(&strs(&c["vertices"]).join(" → ")),
                esc(c["transfer_vertex"].as_str().unwrap_or("none"))
            );
        }
        out.push_str("</table>\n");
    }
    out.push_str("</section>\n");
}

fn chain(c: &Value, out: &mut String) {
    out.push_str("<section id=\"dh\">\n<h2>Equivalent open-loop chain</h2>\n");
    if let Some(e) = c["error"].as_str() {
        let _ = writeln!(out, "<p class=\"note\">{}</p>", esc(e));
    }
    let chains: Vec<&Value> = c["chains"].as_array().into_iter().flatten().collect();
    if chains.is_empty() && c["error"].is_null() {
        out.push_str("<p class=\"note\">(no moving chain)</p>\n");
    }
    for ch in chains {
        let _ = writeln!(
            out,
            "<h3>to <code>{}</code></h3>\n<p class=\"note\">{}</p>",
            esc(ch["tip"].as_str().unwrap_or("")),
            esc(ch["convention"].as_str().unwrap_or(""))
        );
        out.push_str("<table class=\"dh\"><tr><th class=\"l\">joint</th><th class=\"l\">type</th><th>a<sub>i−1</sub> (m)</th><th>α<sub>i−1</sub> (rad)</th><th>d<sub>i</sub> (m)</th><th>θ<sub>i</sub> (rad)</th></tr>\n");
        for r in ch["rows"].as_array().into_iter().flatten() {
            let _ = write!(
                out,
                "<tr><td class=\"l\">{}</td><td class=\"l\">{}</td>",
                esc(&cell(&r["joint"])),
                esc(&cell(&r["type"]))
            );
            for k in ["a", "alpha", "d", "theta"] {
                let z = if is_zero(&r[k]) { " class=\"z\"" } else { "" };
                let _ = write!(out, "<td{z}>{}</td>", esc(&cell(&r[k])));
            }
            out.push_str("</tr>\n");
        }
        out.push_str("</table>\n");
    }
    out.push_str("</section>\n");
}

fn factor(out: &mut String, title: &str, f: &Value, rows: &[String], cols: &[String]) {
    if let Some(reason) = f["reason"].as_str() {
        let _ = writeln!(
            out,
            "<h3>{}</h3>\n<p class=\"note\">Does not factor: {}</p>",
            esc(title),
            esc(reason)
        );
        return;
    }
    if f.is_null() {
        return;
    }
    matrix(out, &format!("{title}: B"), "", &f["B"], rows, cols);
    let _ = writeln!(
        out,
        "<p class=\"note\">R = diag{}</p>",
        esc(&vector(&f["R"]))
    );
}

fn matrices(v: &Value, out: &mut String) {
    out.push_str("<section id=\"matrices\">\n<h2>Coupling</h2>\n");
    if v["dof"].is_null() {
        out.push_str(
            "<p class=\"note\">The analysis could not run; see the diagnostics.</p>\n</section>\n",
        );
        return;
    }
    let joints = strs(&v["joints"]);
    let tendons: Vec<&Value> = v["tendons"].as_array().into_iter().flatten().collect();
    let inputs: Vec<String> = tendons
        .iter()
        .map(|t| t["name"].as_str().unwrap_or("").to_string())
        .collect();
    let described: Vec<String> = tendons
        .iter()
        .map(|t| {
            format!(
                "{} ({})",
                t["name"].as_str().unwrap_or(""),
                t["kind"].as_str().unwrap_or("")
            )
        })
        .collect();
    let _ = writeln!(
        out,
        "<p>Joints (θ): <code>{}</code>. Inputs: <code>{}</code>.</p>",
        esc(&joints.join(", ")),
        esc(&described.join(", "))
    );
    let dc = &v["dof_count"];
    let _ = writeln!(
        out,
        "<p class=\"note\">dof = {} ({} turning pairs − pair rank {}; paper F = n − 1 − p = {}); rank(A_rot) = {}.</p>",
        esc(&cell(&v["dof"])),
        esc(&cell(&dc["turning_pairs"])),
        esc(&cell(&dc["pair_rank"])),
        esc(&cell(&dc["paper_F"])),
        esc(&cell(&v["rank"]))
    );
    let a_rows = strs(&v["A_rows"]);
    matrix(
        out,
        "A: s = A θ",
        "tendon displacements per joint angle (m/rad)",
        &v["A"],
        &a_rows,
        &joints,
    );
    factor(out, "A = B R", &v["factorization"], &a_rows, &joints);
    matrix(
        out,
        "A_rot: φ = A_rot θ",
        "input rotations per joint angle",
        &v["A_rot"],
        &inputs,
        &joints,
    );
    factor(
        out,
        "A_rot = B_rot R_rot",
        &v["factorization_rot"],
        &inputs,
        &joints,
    );
    matrix(
        out,
        "M: τ = Mᵀ f",
        "tendon rows of A (m) and unit drive rows",
        &v["M"],
        &inputs,
        &joints,
    );
    let nc = v["constraints"].as_array().map_or(0, Vec::len);
    matrix(
        out,
        "C: passive constraints C θ = 0",
        "",
        &v["constraints"],
        &numbered("c", nc),
        &joints,
    );
    if !v["allowed_motions"].is_null() {
        let nm = v["allowed_motions"].as_array().map_or(0, Vec::len);
        matrix(
            out,
            "Allowed motions (columns)",
            "a basis of the null space of C",
            &transpose(&v["allowed_motions"]),
            &joints,
            &numbered("m", nm),
        );
    }
    if let Some(inv) = v["inverse"].as_object() {
        let title = if inv.get("kind").and_then(Value::as_str) == Some("inverse") {
            "Inverse of A_rot: θ = A_rot⁻¹ φ"
        } else {
            "Pseudo-inverse of A_rot"
        };
        let m = inv.get("matrix").cloned().unwrap_or(Value::Null);
        matrix(out, title, "", &m, &joints, &inputs);
    }
    let ns = v["tension_null_space"].as_array().map_or(0, Vec::len);
    matrix(
        out,
        "Null space of Mᵀ",
        "columns: tensions that load no joint",
        &transpose(&v["tension_null_space"]),
        &inputs,
        &numbered("n", ns),
    );
    if let Some(r) = v["open_tendon_rule"].as_object() {
        let ok = r.get("satisfied").and_then(Value::as_bool) == Some(true);
        let _ = writeln!(
            out,
            "<p>n + 1 rule: {} open tendons for {} joints: <strong>{}</strong>.</p>",
            esc(&cell(r.get("open_tendons").unwrap_or(&Value::Null))),
            esc(&cell(r.get("joints").unwrap_or(&Value::Null))),
            if ok { "satisfied" } else { "not satisfied" }
        );
    }
    if let Some(ts) = v["tension_solution"].as_object() {
        let text = match ts.get("tensions") {
            Some(f) => vector(f),
            None => ts
                .get("error")
                .and_then(Value::as_str)
                .unwrap_or("failed")
                .to_string(),
        };
        let _ = writeln!(
            out,
            "<p>Tensions for the torques {} (minimum {}): <code>{}</code></p>",
            esc(&vector(ts.get("torque").unwrap_or(&Value::Null))),
            esc(&cell(ts.get("min_tension").unwrap_or(&Value::Null))),
            esc(&text)
        );
    }
    out.push_str("</section>\n");
}

fn diagnostics(d: &Value, out: &mut String) {
    out.push_str("<section id=\"diagnostics\">\n<h2>Diagnostics</h2>\n");
    let list: Vec<&Value> = d.as_array().into_iter().flatten().collect();
    if list.is_empty() {
        out.push_str("<p class=\"note\">None.</p>\n</section>\n");
        return;
    }
    out.push_str("<table><tr><th class=\"l\">severity</th><th class=\"l\">code</th><th>line:col</th><th class=\"l\">message</th></tr>\n");
    for x in list {
        let sev = x["severity"].as_str().unwrap_or("");
        let class = match sev {
            "error" => "sev-error",
            "warning" => "sev-warning",
            _ => "",
        };
        let _ = writeln!(
            out,
            "<tr><td class=\"l {class}\">{}</td><td class=\"l\"><code>{}</code></td><td>{}:{}</td><td class=\"l\">{}</td></tr>",
            esc(sev),
            esc(x["code"].as_str().unwrap_or("")),
            esc(&cell(&x["line"])),
            esc(&cell(&x["column"])),
            esc(x["message"].as_str().unwrap_or(""))
        );
    }
    out.push_str("</table>\n</section>\n");
}

/// The HTML page for an analysis document and the robot's kinematic tree.
pub fn to_html(doc: &Document<'_>, tree: &Tree) -> String {
    let v = &doc.value;
    let robot = v["robot"].as_str().unwrap_or("(unnamed robot)");
    let mut out = String::with_capacity(64 * 1024);
    let _ = write!(
        out,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<meta name=\"generator\" content=\"capstan {}\">\n<title>{} — capstan tendon analysis</title>\n<style>\n{CSS}</style>\n</head>\n<body>\n<main>\n<header>\n<h1>{}</h1>\n<p>Tendon analysis of <code>{}</code> (Tsai &amp; Lee graph method)</p>\n</header>\n",
        env!("CARGO_PKG_VERSION"),
        esc(robot),
        esc(robot),
        esc(v["file"].as_str().unwrap_or(""))
    );
    verdicts(v, &mut out);
    pictures(doc, tree, &mut out);
    chain(&v["equivalent_chain"], &mut out);
    matrices(v, &mut out);
    diagnostics(&v["diagnostics"], &mut out);
    let _ = write!(
        out,
        "<footer>Written by capstan {} from the same data as <code>capstan analyze --format json</code> (analysis version {}).</footer>\n</main>\n</body>\n</html>\n",
        env!("CARGO_PKG_VERSION"),
        esc(&cell(&v["version"]))
    );
    out
}
