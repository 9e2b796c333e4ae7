//! The analysis as one self-contained HTML page for a design review:
//! verdicts, the mechanism graph and kinematic tree as inline SVG
//! ([`super::svg`]), the equivalent chain's DH table, the matrices and the
//! diagnostics. No scripts, no external resources: inline CSS only.
//!
//! Written from the same typed document as `--format json`, and every number
//! is printed as the JSON writes it, so the page shows exactly the numbers
//! of the JSON document. All text goes through [`svg::esc`].

use super::analysis::{
    Certificate, ChainDoc, CouplingDoc, DiagnosticDoc, Document, FactorDoc, GraphSection, Held,
    InverseKind, Kind, Matrix, Num,
};
use super::svg::{self, Tree, esc};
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

/// A number as the JSON document writes it, `–` for null.
fn cell(x: Num) -> String {
    x.json().unwrap_or_else(|| "–".into())
}

/// Cells of a matrix: `None` is a null (a short column of a basis).
type Rows = Vec<Vec<Option<Num>>>;

fn grid(m: &Matrix) -> Rows {
    m.0.iter()
        .map(|r| r.iter().map(|&x| Some(x)).collect())
        .collect()
}

/// A matrix with row and column headings.
fn matrix(
    out: &mut String,
    title: &str,
    note: &str,
    data: &Rows,
    rows: &[String],
    cols: &[String],
) {
    let _ = writeln!(out, "<h3>{}</h3>", esc(title));
    if !note.is_empty() {
        let _ = writeln!(out, "<p class=\"note\">{}</p>", esc(note));
    }
    if data.is_empty() {
        out.push_str("<p class=\"note\">(none)</p>\n");
        return;
    }
    let ncols = data.iter().map(Vec::len).max().unwrap_or(0);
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
                Some(Some(x)) if x.is_zero() => {
                    let _ = write!(out, "<td class=\"z\">{}</td>", esc(&cell(*x)));
                }
                Some(x) => {
                    let _ = write!(out, "<td>{}</td>", esc(&x.map_or("–".into(), cell)));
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

fn vector(v: &[Num]) -> String {
    let parts: Vec<String> = v.iter().map(|&x| cell(x)).collect();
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

/// `k open, k endless, k drive` (kinds present), or `0`.
fn input_kinds(c: Option<&CouplingDoc>) -> String {
    let tendons = c.map_or(&[][..], |c| c.tendons.as_slice());
    let kinds: Vec<String> = [Kind::Open, Kind::Endless, Kind::Drive]
        .iter()
        .filter_map(|&kind| {
            let k = tendons.iter().filter(|t| t.kind == kind).count();
            (k > 0).then(|| format!("{k} {}", kind.as_str()))
        })
        .collect();
    if kinds.is_empty() {
        "0".to_string()
    } else {
        kinds.join(", ")
    }
}

fn verdicts(doc: &Document<'_>, out: &mut String) {
    let c = doc.coupling.as_ref();
    let count = |sev: &str| doc.diagnostics.iter().filter(|d| d.severity == sev).count();
    let (errors, warnings) = (count("error"), count("warning"));
    out.push_str("<div class=\"verdicts\" id=\"verdicts\">\n");
    match c.map(|c| c.controllable) {
        Some(true) => verdict(out, "good", "controllable", "yes"),
        Some(false) => verdict(out, "bad", "controllable", "no"),
        None => verdict(out, "warn", "controllable", "not analysed"),
    }
    let or_dash = |v: Option<String>| v.unwrap_or_else(|| "–".into());
    verdict(
        out,
        "",
        "degrees of freedom",
        &or_dash(c.map(|c| c.dof.to_string())),
    );
    verdict(out, "", "tendons and drives", &input_kinds(c));
    verdict(
        out,
        "",
        "rank of A_rot",
        &or_dash(c.map(|c| c.rank.to_string())),
    );
    let (class, text) = if doc.complete {
        ("good", "complete")
    } else {
        ("warn", "incomplete")
    };
    verdict(out, class, "analysis", text);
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
    if let Some(c) = c {
        verdict_note(c, out);
    }
}

/// The sentence the text report prints, for the reader who wants why.
fn verdict_note(c: &CouplingDoc, out: &mut String) {
    let (tensions, direction): (&[Num], &[Num]) = match &c.certificate {
        Certificate::Tensions(t) => (t, &[]),
        Certificate::Direction(x) => (&[], x),
        Certificate::None => (&[], &[]),
    };
    if c.controllable && tensions.iter().all(|t| t.is_zero()) {
        out.push_str("<p class=\"note\">Controllable: no input is an open tendon (endless tendons and drives push and pull), so no pretension is needed.</p>\n");
    } else if c.controllable {
        let _ = writeln!(
            out,
            "<p class=\"note\">Controllable: the tensions {} load no joint, so every joint torque can be produced with positive tensions.</p>",
            esc(&vector(tensions))
        );
    } else {
        let dir: Vec<String> = c
            .joints
            .iter()
            .zip(direction)
            .map(|(j, &x)| format!("{j} = {}", cell(x)))
            .collect();
        let _ = writeln!(
            out,
            "<p class=\"note\">Not controllable: no inputs resist the motion {}.</p>",
            esc(&dir.join(", "))
        );
    }
}

fn pictures(doc: &Document<'_>, tree: &Tree, out: &mut String) {
    let robot = doc.robot.as_deref().unwrap_or("robot");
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
                esc(&c.pulleys.map(|p| p.join("–")).unwrap_or_default()),
                esc(&c.vertices.join(" → ")),
                esc(c.transfer_vertex.as_deref().unwrap_or("none"))
            );
        }
        out.push_str("</table>\n");
    }
    out.push_str("</section>\n");
}

fn chain(c: &ChainDoc, out: &mut String) {
    out.push_str("<section id=\"dh\">\n<h2>Equivalent open-loop chain</h2>\n");
    let chains = match c {
        ChainDoc::Error { error } => {
            let _ = writeln!(out, "<p class=\"note\">{}</p>", esc(error));
            &[][..]
        }
        ChainDoc::Chains { chains } => {
            if chains.is_empty() {
                out.push_str("<p class=\"note\">(no moving chain)</p>\n");
            }
            chains.as_slice()
        }
    };
    for ch in chains {
        let _ = writeln!(
            out,
            "<h3>to <code>{}</code></h3>\n<p class=\"note\">{}</p>",
            esc(&ch.tip),
            esc(ch.convention)
        );
        out.push_str("<table class=\"dh\"><tr><th class=\"l\">joint</th><th class=\"l\">type</th><th>a<sub>i−1</sub> (m)</th><th>α<sub>i−1</sub> (rad)</th><th>d<sub>i</sub> (m)</th><th>θ<sub>i</sub> (rad)</th></tr>\n");
        for r in &ch.rows {
            let _ = write!(
                out,
                "<tr><td class=\"l\">{}</td><td class=\"l\">{}</td>",
                esc(r.joint.as_deref().unwrap_or("–")),
                esc(r.kind)
            );
            for x in [r.a, r.alpha, r.d, r.theta] {
                let z = if x.is_zero() { " class=\"z\"" } else { "" };
                let _ = write!(out, "<td{z}>{}</td>", esc(&cell(x)));
            }
            out.push_str("</tr>\n");
        }
        out.push_str("</table>\n");
    }
    out.push_str("</section>\n");
}

fn factor(out: &mut String, title: &str, f: &FactorDoc, rows: &[String], cols: &[String]) {
    match f {
        FactorDoc::Not { reason } => {
            let _ = writeln!(
                out,
                "<h3>{}</h3>\n<p class=\"note\">Does not factor: {}</p>",
                esc(title),
                esc(reason)
            );
        }
        FactorDoc::Factors { b, r } => {
            matrix(out, &format!("{title}: B"), "", &grid(b), rows, cols);
            let _ = writeln!(out, "<p class=\"note\">R = diag{}</p>", esc(&vector(r)));
        }
    }
}

fn matrices(doc: &Document<'_>, out: &mut String) {
    out.push_str("<section id=\"matrices\">\n<h2>Coupling</h2>\n");
    let Some(c) = &doc.coupling else {
        out.push_str(
            "<p class=\"note\">The analysis could not run; see the diagnostics.</p>\n</section>\n",
        );
        return;
    };
    let joints = &c.joints;
    let inputs: Vec<String> = c.tendons.iter().map(|t| t.name.clone()).collect();
    let described: Vec<String> = c
        .tendons
        .iter()
        .map(|t| format!("{} ({})", t.name, t.kind.as_str()))
        .collect();
    let _ = writeln!(
        out,
        "<p>Joints (θ): <code>{}</code>. Inputs: <code>{}</code>.</p>",
        esc(&joints.join(", ")),
        esc(&described.join(", "))
    );
    let dc = &c.dof_count;
    let _ = writeln!(
        out,
        "<p class=\"note\">dof = {} ({} turning pairs − pair rank {}; paper F = n − 1 − p = {}); rank(A_rot) = {}.</p>",
        c.dof, dc.turning_pairs, dc.pair_rank, dc.paper_f, c.rank
    );
    coupling_matrices(c, &inputs, out);
    bases(c, &inputs, out);
    rule_and_tensions(c, out);
    out.push_str("</section>\n");
    statics(c, out);
}

/// A joint motion by the joints that move (`j1 = 1, j2 = -0.8`).
fn motion(joints: &[String], x: &[Num]) -> String {
    let parts: Vec<String> = joints
        .iter()
        .zip(x)
        .filter(|(_, v)| !v.is_zero())
        .map(|(j, &v)| format!("{j} = {}", cell(v)))
        .collect();
    parts.join(", ")
}

/// Version 1.1 (spec §6): springs, the restrained verdict, the motions the
/// springs set, G and H, and the equilibrium under `--tension`/`--length`.
fn statics(c: &CouplingDoc, out: &mut String) {
    let Some(s) = &c.statics else { return };
    out.push_str("<section id=\"statics\">\n<h2>Springs and equilibrium (extension 1.1)</h2>\n");
    let springs: Vec<String> = s
        .springs
        .iter()
        .filter(|k| !k.stiffness.is_zero())
        .map(|k| format!("{} {} at {}", k.joint, cell(k.stiffness), cell(k.rest)))
        .collect();
    let list = if springs.is_empty() {
        "none".to_string()
    } else {
        springs.join(", ")
    };
    let _ = writeln!(
        out,
        "<p>Springs (stiffness at rest): <code>{}</code></p>",
        esc(&list)
    );
    let verdict = if !s.restrained {
        let dir = s
            .unrestrained_direction
            .as_deref()
            .map_or(String::new(), |d| motion(&c.joints, d));
        format!(
            "<strong>Not restrained</strong>: no input and no spring resists the motion {}.",
            esc(&dir)
        )
    } else if c.controllable {
        "<strong>Restrained</strong> (controllable).".to_string()
    } else {
        let m: Vec<String> = s
            .spring_motions
            .iter()
            .map(|x| motion(&c.joints, x))
            .collect();
        format!(
            "<strong>Restrained, underactuated by design</strong>: the springs set {} motion{} ({}).",
            m.len(),
            if m.len() == 1 { "" } else { "s" },
            esc(&m.join("; "))
        )
    };
    let _ = writeln!(
        out,
        "<p>{verdict} Underactuation n − rank(M N) = {}.</p>",
        s.underactuation
    );
    let inputs: Vec<String> = c.tendons.iter().map(|t| t.name.clone()).collect();
    match &s.compliance {
        Some(g) => matrix(
            out,
            "G: θ = θ₀ + G f",
            "rad per N of each input",
            &grid(g),
            &c.joints,
            &inputs,
        ),
        None => out.push_str("<p class=\"note\">G: none (NᵀKN is not positive definite).</p>\n"),
    }
    match &s.posture_map {
        Some(h) => matrix(out, "H: dθ = H ds", "rad per m of each input", &grid(h), &c.joints, &inputs),
        None => out.push_str("<p class=\"note\">H: none (the held lengths cannot all be set, or leave a motion no spring resists).</p>\n"),
    }
    equilibrium(c, &inputs, out);
    out.push_str("</section>\n");
}

/// The rest posture under the requested commands.
fn equilibrium(c: &CouplingDoc, inputs: &[String], out: &mut String) {
    let Some(e) = &c.equilibrium else { return };
    let cmds: Vec<String> = e
        .commands
        .iter()
        .map(|k| {
            let how = match (k.held, k.elastic) {
                (Held::Tension, _) => "tension",
                (Held::Length, true) => "length (elastic)",
                (Held::Length, false) => "length",
            };
            format!("{} {how} {}", k.input, cell(k.value))
        })
        .collect();
    let _ = writeln!(out, "<h3>Equilibrium under {}</h3>", esc(&cmds.join(", ")));
    if let Some(err) = &e.error {
        let _ = writeln!(out, "<p class=\"note\">{}</p>", esc(err));
        return;
    }
    let theta = e.theta.as_deref().unwrap_or(&[]);
    let rows: Vec<Vec<String>> = theta.iter().map(|&v| vec![cell(v)]).collect();
    table(out, &rows, &c.joints, &["θ (rad)".to_string()]);
    let (f, l, t) = (
        e.tensions.as_deref().unwrap_or(&[]),
        e.lengths.as_deref().unwrap_or(&[]),
        e.taut.as_deref().unwrap_or(&[]),
    );
    let rows: Vec<Vec<String>> = (0..inputs.len())
        .map(|i| {
            vec![
                f.get(i).map_or("–".into(), |&x| cell(x)),
                l.get(i).map_or("–".into(), |&x| cell(x)),
                if t.get(i) == Some(&false) {
                    "slack".into()
                } else {
                    "taut".into()
                },
            ]
        })
        .collect();
    let cols = [
        "tension".to_string(),
        "length (m)".to_string(),
        "state".to_string(),
    ];
    table(out, &rows, inputs, &cols);
}

/// A table of text cells with row and column headers.
fn table(out: &mut String, rows: &[Vec<String>], row_names: &[String], cols: &[String]) {
    out.push_str("<div class=\"wrap\"><table>\n<tr><th></th>");
    for c in cols {
        let _ = write!(out, "<th>{}</th>", esc(c));
    }
    out.push_str("</tr>\n");
    for (name, row) in row_names.iter().zip(rows) {
        let _ = write!(out, "<tr><th class=\"l\">{}</th>", esc(name));
        for v in row {
            let _ = write!(out, "<td>{}</td>", esc(v));
        }
        out.push_str("</tr>\n");
    }
    out.push_str("</table></div>\n");
}

/// A, A_rot, their factorisations, M and C.
fn coupling_matrices(c: &CouplingDoc, inputs: &[String], out: &mut String) {
    let joints = &c.joints;
    let a_rows = &c.a_rows;
    let note = "tendon displacements per joint angle (m/rad)";
    matrix(out, "A: s = A θ", note, &grid(&c.a), a_rows, joints);
    factor(out, "A = B R", &c.factorization, a_rows, joints);
    let note = "input rotations per joint angle";
    matrix(
        out,
        "A_rot: φ = A_rot θ",
        note,
        &grid(&c.a_rot),
        inputs,
        joints,
    );
    factor(
        out,
        "A_rot = B_rot R_rot",
        &c.factorization_rot,
        inputs,
        joints,
    );
    let note = "tendon rows of A (m) and unit drive rows";
    matrix(out, "M: τ = Mᵀ f", note, &grid(&c.m), inputs, joints);
    let cn = numbered("c", c.constraints.len());
    let title = "C: passive constraints C θ = 0";
    matrix(out, title, "", &grid(&c.constraints), &cn, joints);
}

/// The allowed motions, the inverse and the tension null space.
fn bases(c: &CouplingDoc, inputs: &[String], out: &mut String) {
    let joints = &c.joints;
    if let Some(m) = &c.allowed_motions {
        let title = "Allowed motions (columns)";
        let mn = numbered("m", m.len());
        let note = "a basis of the null space of C";
        matrix(out, title, note, &m.transposed(), joints, &mn);
    }
    if let Some(inv) = &c.inverse {
        let title = match inv.kind {
            InverseKind::Inverse => "Inverse of A_rot: θ = A_rot⁻¹ φ",
            InverseKind::PseudoInverse => "Pseudo-inverse of A_rot",
        };
        matrix(out, title, "", &grid(&inv.matrix), joints, inputs);
    }
    let ns = &c.tension_null_space;
    let note = "columns: tensions that load no joint";
    let nn = numbered("n", ns.len());
    matrix(out, "Null space of Mᵀ", note, &ns.transposed(), inputs, &nn);
}

fn rule_and_tensions(c: &CouplingDoc, out: &mut String) {
    if let Some(r) = &c.open_tendon_rule {
        let _ = writeln!(
            out,
            "<p>n + 1 rule: {} open tendons for {} joints: <strong>{}</strong>.</p>",
            r.open_tendons,
            r.joints,
            if r.satisfied {
                "satisfied"
            } else {
                "not satisfied"
            }
        );
    }
    if let Some(ts) = &c.tension_solution {
        let text = match &ts.tensions {
            Some(f) => vector(f),
            None => ts.error.clone().unwrap_or_else(|| "failed".into()),
        };
        let min = serde_json::Number::from_f64(ts.min_tension)
            .map_or("–".to_string(), |n| n.to_string());
        let _ = writeln!(
            out,
            "<p>Tensions for the torques {} (minimum {}): <code>{}</code></p>",
            esc(&vector(&ts.torque)),
            esc(&min),
            esc(&text)
        );
    }
}

fn diagnostics(list: &[DiagnosticDoc], out: &mut String) {
    out.push_str("<section id=\"diagnostics\">\n<h2>Diagnostics</h2>\n");
    if list.is_empty() {
        out.push_str("<p class=\"note\">None.</p>\n</section>\n");
        return;
    }
    out.push_str("<table><tr><th class=\"l\">severity</th><th class=\"l\">code</th><th>line:col</th><th class=\"l\">message</th></tr>\n");
    let pos = |p: Option<usize>| p.map_or("–".to_string(), |p| p.to_string());
    for x in list {
        let class = match x.severity {
            "error" => "sev-error",
            "warning" => "sev-warning",
            _ => "",
        };
        let _ = writeln!(
            out,
            "<tr><td class=\"l {class}\">{}</td><td class=\"l\"><code>{}</code></td><td>{}:{}</td><td class=\"l\">{}</td></tr>",
            esc(x.severity),
            esc(x.code.as_str()),
            esc(&pos(x.line)),
            esc(&pos(x.column)),
            esc(&x.message)
        );
    }
    out.push_str("</table>\n</section>\n");
}

/// The HTML page for an analysis document and the robot's kinematic tree.
pub fn to_html(doc: &Document<'_>, tree: &Tree) -> String {
    let robot = doc.robot.as_deref().unwrap_or("(unnamed robot)");
    let mut out = String::with_capacity(64 * 1024);
    let _ = write!(
        out,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<meta name=\"generator\" content=\"capstan {}\">\n<title>{} — capstan tendon analysis</title>\n<style>\n{CSS}</style>\n</head>\n<body>\n<main>\n<header>\n<h1>{}</h1>\n<p>Tendon analysis of <code>{}</code> (Tsai &amp; Lee graph method)</p>\n</header>\n",
        env!("CARGO_PKG_VERSION"),
        esc(robot),
        esc(robot),
        esc(&doc.file)
    );
    verdicts(doc, &mut out);
    pictures(doc, tree, &mut out);
    chain(&doc.equivalent_chain, &mut out);
    matrices(doc, &mut out);
    diagnostics(&doc.diagnostics, &mut out);
    let _ = write!(
        out,
        "<footer>Written by capstan {} from the same data as <code>capstan analyze --format json</code> (analysis version {}).</footer>\n</main>\n</body>\n</html>\n",
        env!("CARGO_PKG_VERSION"),
        doc.version
    );
    out
}
