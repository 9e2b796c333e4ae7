//! The analysis for people: matrices with row and column names, written from
//! the same JSON value as the machine formats.
#![allow(
    clippy::indexing_slicing,
    reason = "serde_json::Value indexing: reading a missing key or index gives Null, and writes go to objects built in this module"
)]

use super::analysis::{Document, GraphSection};
use serde_json::Value;

/// Text report of an analysis document.
pub fn to_text(doc: &Document<'_>) -> String {
    let v = &doc.value;
    let mut out = String::new();
    let robot = v["robot"].as_str().unwrap_or("?");
    out.push_str(&format!(
        "robot `{robot}` ({})\n",
        v["file"].as_str().unwrap_or("")
    ));
    if v["dof"].is_null() {
        out.push_str("\nThe analysis could not run; see the diagnostics.\n");
    } else {
        matrices(v, &mut out);
        verdicts(v, &mut out);
    }
    if let Some(g) = doc.graph {
        graph(g, &mut out);
    }
    chain(&v["equivalent_chain"], &mut out);
    diagnostics(&v["diagnostics"], &mut out);
    out
}

fn strs(v: &Value) -> Vec<String> {
    v.as_array()
        .map(|a| {
            a.iter()
                .map(|x| x.as_str().unwrap_or("").to_string())
                .collect()
        })
        .unwrap_or_default()
}

fn cell(x: &Value) -> String {
    match x {
        Value::Number(n) => n.to_string(),
        Value::Null => "-".into(),
        other => other.to_string(),
    }
}

/// A matrix with row and column labels, columns right-aligned.
fn table(title: &str, m: &Value, rows: &[String], cols: &[String], out: &mut String) {
    out.push_str(&format!("\n{title}\n"));
    let data: Vec<Vec<String>> = m
        .as_array()
        .map(|r| {
            r.iter()
                .map(|row| {
                    row.as_array()
                        .map(|c| c.iter().map(cell).collect())
                        .unwrap_or_default()
                })
                .collect()
        })
        .unwrap_or_default();
    if data.is_empty() {
        out.push_str("  (none)\n");
        return;
    }
    let rw = rows.iter().map(String::len).max().unwrap_or(0);
    let ncols = data.iter().map(Vec::len).max().unwrap_or(0);
    let width: Vec<usize> = (0..ncols)
        .map(|j| {
            let head = cols.get(j).map_or(0, String::len);
            data.iter()
                .filter_map(|r| r.get(j))
                .map(String::len)
                .max()
                .unwrap_or(0)
                .max(head)
        })
        .collect();
    out.push_str(&format!("  {:rw$}", ""));
    for (j, w) in width.iter().enumerate() {
        out.push_str(&format!("  {:>w$}", cols.get(j).map_or("", String::as_str)));
    }
    out.push('\n');
    for (i, r) in data.iter().enumerate() {
        out.push_str(&format!("  {:rw$}", rows.get(i).map_or("", String::as_str)));
        for (j, w) in width.iter().enumerate() {
            out.push_str(&format!("  {:>w$}", r.get(j).map_or("", String::as_str)));
        }
        out.push('\n');
    }
}

fn numbered(prefix: &str, n: usize) -> Vec<String> {
    (1..=n).map(|k| format!("{prefix}{k}")).collect()
}

fn matrices(v: &Value, out: &mut String) {
    let joints = strs(&v["joints"]);
    let inputs: Vec<String> = v["tendons"]
        .as_array()
        .map(|a| {
            a.iter()
                .map(|t| {
                    format!(
                        "{} ({})",
                        t["name"].as_str().unwrap_or(""),
                        t["kind"].as_str().unwrap_or("")
                    )
                })
                .collect()
        })
        .unwrap_or_default();
    out.push_str(&format!(
        "\njoints (θ): {}\ninputs: {}\n",
        joints.join(", "),
        inputs.join(", ")
    ));
    let a_rows = strs(&v["A_rows"]);
    let in_names = strs(&Value::Array(
        v["tendons"]
            .as_array()
            .cloned()
            .unwrap_or_default()
            .into_iter()
            .map(|t| t["name"].clone())
            .collect(),
    ));
    table("A: s = A θ (m/rad)", &v["A"], &a_rows, &joints, out);
    table("A_rot: φ = A_rot θ", &v["A_rot"], &in_names, &joints, out);
    factor("A = B R", &v["factorization"], &a_rows, &joints, out);
    factor(
        "A_rot = B_rot R_rot",
        &v["factorization_rot"],
        &in_names,
        &joints,
        out,
    );
    let nc = v["constraints"].as_array().map_or(0, Vec::len);
    table(
        "C: passive constraints C θ = 0",
        &v["constraints"],
        &numbered("c", nc),
        &joints,
        out,
    );
    if let Some(inv) = v["inverse"].as_object() {
        let kind = inv.get("kind").and_then(Value::as_str).unwrap_or("");
        let title = if kind == "inverse" {
            "inverse of A_rot: θ = A_rot⁻¹ φ"
        } else {
            "pseudo-inverse of A_rot"
        };
        table(title, &inv["matrix"], &joints, &in_names, out);
    }
    let ns = v["tension_null_space"].as_array().map_or(0, Vec::len);
    table(
        "null space of Mᵀ (columns: tensions that load no joint)",
        &transpose(&v["tension_null_space"]),
        &in_names,
        &numbered("n", ns),
        out,
    );
}

/// Columns (an array of arrays, as the analysis JSON writes bases) as a
/// matrix of rows; a short column is padded with nulls.
pub(super) fn transpose(cols: &Value) -> Value {
    let c: Vec<Vec<Value>> = cols
        .as_array()
        .into_iter()
        .flatten()
        .map(|x| x.as_array().cloned().unwrap_or_default())
        .collect();
    let n = c.iter().map(Vec::len).max().unwrap_or(0);
    Value::Array(
        (0..n)
            .map(|i| {
                Value::Array(
                    c.iter()
                        .map(|col| col.get(i).cloned().unwrap_or(Value::Null))
                        .collect(),
                )
            })
            .collect(),
    )
}

fn factor(title: &str, f: &Value, rows: &[String], cols: &[String], out: &mut String) {
    if let Some(reason) = f["reason"].as_str() {
        out.push_str(&format!("\n{title}: does not factor: {reason}\n"));
        return;
    }
    table(&format!("{title}: B"), &f["B"], rows, cols, out);
    let r: Vec<String> = f["R"]
        .as_array()
        .map(|a| a.iter().map(cell).collect())
        .unwrap_or_default();
    out.push_str(&format!("  R = diag({})\n", r.join(", ")));
}

fn verdicts(v: &Value, out: &mut String) {
    let joints = strs(&v["joints"]);
    let dc = &v["dof_count"];
    out.push_str(&format!(
        "\nrank(A_rot) = {}; dof = {} ({} turning pairs − pair rank {}; paper F = n − 1 − p = {})\n",
        cell(&v["rank"]),
        cell(&v["dof"]),
        cell(&dc["turning_pairs"]),
        cell(&dc["pair_rank"]),
        cell(&dc["paper_F"])
    ));
    if v["controllable"].as_bool() == Some(true) {
        let t: Vec<String> = v["tensions"]
            .as_array()
            .map(|a| a.iter().map(cell).collect())
            .unwrap_or_default();
        out.push_str(&format!(
            "controllable: yes; tensions loading no joint: ({})\n",
            t.join(", ")
        ));
    } else {
        let x = v["uncontrollable_direction"]
            .as_array()
            .cloned()
            .unwrap_or_default();
        let dir: Vec<String> = joints
            .iter()
            .zip(&x)
            .map(|(j, x)| format!("{j} = {}", cell(x)))
            .collect();
        out.push_str(&format!(
            "controllable: no; no inputs resist the motion {}\n",
            dir.join(", ")
        ));
    }
    if let Some(r) = v["open_tendon_rule"].as_object() {
        out.push_str(&format!(
            "n + 1 rule: {} open tendons for {} joints: {}\n",
            cell(&r["open_tendons"]),
            cell(&r["joints"]),
            if r["satisfied"].as_bool() == Some(true) {
                "satisfied"
            } else {
                "not satisfied"
            }
        ));
    }
    if let Some(ts) = v["tension_solution"].as_object() {
        match ts.get("tensions").and_then(Value::as_array) {
            Some(f) => {
                let f: Vec<String> = f.iter().map(cell).collect();
                out.push_str(&format!(
                    "tensions for the requested torques: ({})\n",
                    f.join(", ")
                ));
            }
            None => out.push_str(&format!(
                "tensions for the requested torques: {}\n",
                ts.get("error").and_then(Value::as_str).unwrap_or("failed")
            )),
        }
    }
}

fn graph(g: GraphSection<'_>, out: &mut String) {
    out.push_str("\ngraph\n  vertices:");
    for v in g.vertices() {
        out.push_str(&format!(" {}", v["name"].as_str().unwrap_or("")));
    }
    out.push('\n');
    for e in g.edges() {
        let (from, to) = (
            e["from"].as_str().unwrap_or(""),
            e["to"].as_str().unwrap_or(""),
        );
        match e["kind"].as_str() {
            Some("thin") => out.push_str(&format!(
                "  {from} — {to}  thin, axis {}\n",
                e["axis"].as_str().unwrap_or("")
            )),
            Some(k) => out.push_str(&format!(
                "  {from} ═ {to}  {k}, pulleys {}, carrier {}, tendons {}\n",
                strs(&e["pulleys"]).join("/"),
                e["carrier"].as_str().unwrap_or(""),
                strs(&e["tendons"]).join(", ")
            )),
            None => {}
        }
    }
    for f in g.circuits() {
        out.push_str(&format!(
            "  f-circuit ({}) transfer vertex {}\n",
            strs(&f["vertices"]).join(", "),
            f["transfer_vertex"].as_str().unwrap_or("none")
        ));
    }
}

fn chain(c: &Value, out: &mut String) {
    if let Some(e) = c["error"].as_str() {
        out.push_str(&format!("\nequivalent chain: {e}\n"));
        return;
    }
    for ch in c["chains"].as_array().into_iter().flatten() {
        let rows: Vec<&Value> = ch["rows"].as_array().into_iter().flatten().collect();
        let names: Vec<String> = rows
            .iter()
            .map(|r| r["joint"].as_str().unwrap_or("").to_string())
            .collect();
        let m = Value::Array(
            rows.iter()
                .map(|r| {
                    Value::Array(vec![
                        r["a"].clone(),
                        r["alpha"].clone(),
                        r["d"].clone(),
                        r["theta"].clone(),
                    ])
                })
                .collect(),
        );
        let cols = ["a", "alpha", "d", "theta"].map(String::from);
        let title = format!(
            "equivalent chain to `{}`, modified DH at q = 0",
            ch["tip"].as_str().unwrap_or("")
        );
        table(&title, &m, &names, &cols, out);
    }
}

fn diagnostics(d: &Value, out: &mut String) {
    let list = d.as_array().cloned().unwrap_or_default();
    if list.is_empty() {
        return;
    }
    out.push_str("\ndiagnostics\n");
    for x in list {
        out.push_str(&format!(
            "  {}:{} {}[{}] {}\n",
            cell(&x["line"]),
            cell(&x["column"]),
            x["severity"].as_str().unwrap_or(""),
            x["code"].as_str().unwrap_or(""),
            x["message"].as_str().unwrap_or("")
        ));
    }
}
