//! The analysis for people: matrices with row and column names, written from
//! the same typed document as the machine formats (numbers as the JSON
//! writes them, `-` for none).

use super::analysis::{
    Certificate, ChainDoc, CouplingDoc, DiagnosticDoc, Document, EdgeItem, FactorDoc, GraphSection,
    InverseKind, Matrix, Num,
};

/// Text report of an analysis document.
pub fn to_text(doc: &Document<'_>) -> String {
    let mut out = String::new();
    out.push_str(&format!(
        "robot `{}` ({})\n",
        doc.robot.as_deref().unwrap_or("?"),
        doc.file
    ));
    match &doc.coupling {
        None => out.push_str("\nThe analysis could not run; see the diagnostics.\n"),
        Some(c) => {
            matrices(c, &mut out);
            verdicts(c, &mut out);
            statics(c, &mut out);
            equilibrium(c, &mut out);
        }
    }
    if let Some(g) = doc.graph {
        graph(g, &mut out);
    }
    chain(&doc.equivalent_chain, &mut out);
    diagnostics(&doc.diagnostics, &mut out);
    out
}

/// A number as the JSON document writes it, `-` for null.
fn cell(x: Num) -> String {
    x.json().unwrap_or_else(|| "-".into())
}

fn cells(m: &Matrix) -> Vec<Vec<String>> {
    m.0.iter()
        .map(|r| r.iter().map(|&x| cell(x)).collect())
        .collect()
}

/// The rows of a basis given by columns.
fn transposed(m: &Matrix) -> Vec<Vec<String>> {
    m.transposed()
        .into_iter()
        .map(|r| r.into_iter().map(|x| x.map_or("-".into(), cell)).collect())
        .collect()
}

fn list(v: &[Num]) -> String {
    v.iter().map(|&x| cell(x)).collect::<Vec<_>>().join(", ")
}

/// A matrix with row and column labels, columns right-aligned.
fn table(title: &str, data: &[Vec<String>], rows: &[String], cols: &[String], out: &mut String) {
    out.push_str(&format!("\n{title}\n"));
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

fn matrices(c: &CouplingDoc, out: &mut String) {
    let joints = &c.joints;
    let inputs: Vec<String> = c
        .tendons
        .iter()
        .map(|t| format!("{} ({})", t.name, t.kind.as_str()))
        .collect();
    out.push_str(&format!(
        "\njoints (θ): {}\ninputs: {}\n",
        joints.join(", "),
        inputs.join(", ")
    ));
    let in_names: Vec<String> = c.tendons.iter().map(|t| t.name.clone()).collect();
    table("A: s = A θ (m/rad)", &cells(&c.a), &c.a_rows, joints, out);
    table(
        "A_rot: φ = A_rot θ",
        &cells(&c.a_rot),
        &in_names,
        joints,
        out,
    );
    factor("A = B R", &c.factorization, &c.a_rows, joints, out);
    factor(
        "A_rot = B_rot R_rot",
        &c.factorization_rot,
        &in_names,
        joints,
        out,
    );
    table(
        "C: passive constraints C θ = 0",
        &cells(&c.constraints),
        &numbered("c", c.constraints.len()),
        joints,
        out,
    );
    if let Some(inv) = &c.inverse {
        let title = match inv.kind {
            InverseKind::Inverse => "inverse of A_rot: θ = A_rot⁻¹ φ",
            InverseKind::PseudoInverse => "pseudo-inverse of A_rot",
        };
        table(title, &cells(&inv.matrix), joints, &in_names, out);
    }
    table(
        "null space of Mᵀ (columns: tensions that load no joint)",
        &transposed(&c.tension_null_space),
        &in_names,
        &numbered("n", c.tension_null_space.len()),
        out,
    );
}

fn factor(title: &str, f: &FactorDoc, rows: &[String], cols: &[String], out: &mut String) {
    match f {
        FactorDoc::Not { reason } => {
            out.push_str(&format!("\n{title}: does not factor: {reason}\n"));
        }
        FactorDoc::Factors { b, r } => {
            table(&format!("{title}: B"), &cells(b), rows, cols, out);
            out.push_str(&format!("  R = diag({})\n", list(r)));
        }
    }
}

fn verdicts(c: &CouplingDoc, out: &mut String) {
    let dc = &c.dof_count;
    out.push_str(&format!(
        "\nrank(A_rot) = {}; dof = {} ({} turning pairs − pair rank {}; paper F = n − 1 − p = {})\n",
        c.rank, c.dof, dc.turning_pairs, dc.pair_rank, dc.paper_f
    ));
    let (tensions, direction): (&[Num], &[Num]) = match &c.certificate {
        Certificate::Tensions(t) => (t, &[]),
        Certificate::Direction(x) => (&[], x),
        Certificate::None => (&[], &[]),
    };
    if c.controllable {
        out.push_str(&format!(
            "controllable: yes; tensions loading no joint: ({})\n",
            list(tensions)
        ));
    } else {
        let dir: Vec<String> = c
            .joints
            .iter()
            .zip(direction)
            .map(|(j, &x)| format!("{j} = {}", cell(x)))
            .collect();
        out.push_str(&format!(
            "controllable: no; no inputs resist the motion {}\n",
            dir.join(", ")
        ));
    }
    if let Some(r) = &c.open_tendon_rule {
        out.push_str(&format!(
            "n + 1 rule: {} open tendons for {} joints: {}\n",
            r.open_tendons,
            r.joints,
            if r.satisfied {
                "satisfied"
            } else {
                "not satisfied"
            }
        ));
    }
    if let Some(ts) = &c.tension_solution {
        match &ts.tensions {
            Some(f) => out.push_str(&format!(
                "tensions for the requested torques: ({})\n",
                list(f)
            )),
            None => out.push_str(&format!(
                "tensions for the requested torques: {}\n",
                ts.error.as_deref().unwrap_or("failed")
            )),
        }
    }
}

/// A joint motion by the joints that move.
fn motion(joints: &[String], x: &[Num]) -> String {
    let parts: Vec<String> = joints
        .iter()
        .zip(x)
        .filter(|(_, v)| !v.is_zero())
        .map(|(j, &v)| format!("{j} = {}", cell(v)))
        .collect();
    parts.join(", ")
}

/// Version 1.1: springs, restrained, the motions the springs set, G and H.
fn statics(c: &CouplingDoc, out: &mut String) {
    let Some(s) = &c.statics else { return };
    let springs: Vec<String> = s
        .springs
        .iter()
        .filter(|k| !k.stiffness.is_zero())
        .map(|k| format!("{} {} at {}", k.joint, cell(k.stiffness), cell(k.rest)))
        .collect();
    out.push_str(&format!(
        "springs (stiffness at rest): {}
",
        if springs.is_empty() {
            "none".to_string()
        } else {
            springs.join(", ")
        }
    ));
    match (&s.restrained, &s.unrestrained_direction) {
        (false, dir) => out.push_str(&format!(
            "restrained: no; no input and no spring resists the motion {}
",
            dir.as_deref()
                .map_or(String::new(), |d| motion(&c.joints, d))
        )),
        (true, _) if c.controllable => out.push_str(
            "restrained: yes (controllable)
",
        ),
        (true, _) => {
            let m: Vec<String> = s
                .spring_motions
                .iter()
                .map(|x| motion(&c.joints, x))
                .collect();
            out.push_str(&format!(
                "restrained: yes, underactuated by design: the springs set {} motion{} ({})
",
                m.len(),
                if m.len() == 1 { "" } else { "s" },
                m.join("; ")
            ));
        }
    }
    out.push_str(&format!(
        "underactuation: {}
",
        s.underactuation
    ));
    let inputs: Vec<String> = c.tendons.iter().map(|t| t.name.clone()).collect();
    let absent = |out: &mut String, what: &str| {
        out.push_str(&format!(
            "
{what}: none
"
        ))
    };
    match &s.compliance {
        Some(g) => table(
            "G: θ = θ₀ + G f (rad/N)",
            &cells(g),
            &c.joints,
            &inputs,
            out,
        ),
        None => absent(out, "G (NᵀKN is not positive definite)"),
    }
    match &s.posture_map {
        Some(h) => table("H: dθ = H ds (rad/m)", &cells(h), &c.joints, &inputs, out),
        None => absent(
            out,
            "H (the held lengths cannot all be set, or leave a motion no spring resists)",
        ),
    }
}

/// The rest posture under `--tension`/`--length`.
fn equilibrium(c: &CouplingDoc, out: &mut String) {
    let Some(e) = &c.equilibrium else { return };
    let cmds: Vec<String> = e
        .commands
        .iter()
        .map(|k| {
            let unit = match k.held {
                super::analysis::Held::Tension => "tension",
                super::analysis::Held::Length if k.elastic => "length (elastic)",
                super::analysis::Held::Length => "length",
            };
            format!("{} {unit} {}", k.input, cell(k.value))
        })
        .collect();
    out.push_str(&format!(
        "
equilibrium under {}
",
        cmds.join(", ")
    ));
    if let Some(err) = &e.error {
        out.push_str(&format!(
            "  {err}
"
        ));
        return;
    }
    let theta = e.theta.as_deref().unwrap_or(&[]);
    for (j, &v) in c.joints.iter().zip(theta) {
        out.push_str(&format!("  {j} = {} rad\n", cell(v)));
    }
    let (f, l, t) = (
        e.tensions.as_deref().unwrap_or(&[]),
        e.lengths.as_deref().unwrap_or(&[]),
        e.taut.as_deref().unwrap_or(&[]),
    );
    for (i, inp) in c.tendons.iter().enumerate() {
        let slack = if t.get(i) == Some(&false) {
            ", slack"
        } else {
            ""
        };
        out.push_str(&format!(
            "  {}: tension {}, length {}{slack}\n",
            inp.name,
            f.get(i).map_or("-".into(), |&x| cell(x)),
            l.get(i).map_or("-".into(), |&x| cell(x)),
        ));
    }
}

fn graph(g: GraphSection<'_>, out: &mut String) {
    out.push_str("\ngraph\n  vertices:");
    for v in g.vertices() {
        out.push_str(&format!(" {}", v.name));
    }
    out.push('\n');
    for e in g.edges() {
        match e {
            EdgeItem::Thin(t) => {
                out.push_str(&format!("  {} — {}  thin, axis {}\n", t.from, t.to, t.axis))
            }
            EdgeItem::Pair(p) => out.push_str(&format!(
                "  {} ═ {}  {}, pulleys {}, carrier {}, tendons {}\n",
                p.from,
                p.to,
                p.kind.as_str(),
                p.pulleys.join("/"),
                p.carrier,
                p.tendons.join(", ")
            )),
        }
    }
    for f in g.circuits() {
        out.push_str(&format!(
            "  f-circuit ({}) transfer vertex {}\n",
            f.vertices.join(", "),
            f.transfer_vertex.as_deref().unwrap_or("none")
        ));
    }
}

fn chain(c: &ChainDoc, out: &mut String) {
    let chains = match c {
        ChainDoc::Error { error } => {
            out.push_str(&format!("\nequivalent chain: {error}\n"));
            return;
        }
        ChainDoc::Chains { chains } => chains,
    };
    for ch in chains {
        let names: Vec<String> = ch
            .rows
            .iter()
            .map(|r| r.joint.clone().unwrap_or_default())
            .collect();
        let m: Vec<Vec<String>> = ch
            .rows
            .iter()
            .map(|r| [r.a, r.alpha, r.d, r.theta].map(cell).to_vec())
            .collect();
        let cols = ["a", "alpha", "d", "theta"].map(String::from);
        let title = format!("equivalent chain to `{}`, modified DH at q = 0", ch.tip);
        table(&title, &m, &names, &cols, out);
    }
}

fn diagnostics(list: &[DiagnosticDoc], out: &mut String) {
    if list.is_empty() {
        return;
    }
    out.push_str("\ndiagnostics\n");
    let pos = |p: Option<usize>| p.map_or("-".to_string(), |p| p.to_string());
    for x in list {
        out.push_str(&format!(
            "  {}:{} {}[{}] {}\n",
            pos(x.line),
            pos(x.column),
            x.severity,
            x.code,
            x.message
        ));
    }
}
