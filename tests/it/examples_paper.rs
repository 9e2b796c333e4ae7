//! The example FILES of the paper's mechanisms (examples/tsai-lee-*.urdf),
//! read through the whole front end, reproduce the paper's equations entry by
//! entry and the f-circuits of Fig. 4(b) and 5(b). Variants with distinct radii
//! are made by rewriting `radius` attributes in the file text.

use crate::common;

use common::paper::{EQ32_B, assert_matrix, close};

use capstan::analysis::Analysed as Report;
use capstan::coupling::linalg::Inverse;
use capstan::coupling::{Coupling, InputKind};
use capstan::driver::session::Session;
use capstan::graph::{MechanismGraph, Routing, Vertex};
use std::path::PathBuf;

fn example_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("examples")
        .join(name)
}

fn read_example(name: &str) -> String {
    std::fs::read_to_string(example_path(name)).unwrap()
}

/// Loads text, asserts it lints clean, returns the tendon report.
fn analyse(name: &str, text: &str) -> Report {
    let mut s = Session::default();
    let loaded = s.load_text(name.into(), None, text.to_string(), false);
    let report = s.analysis(&loaded).expect("has the extension");
    let diags = s.lint_with(&loaded, Some(&report));
    assert!(diags.is_empty(), "{name}: {diags:#?}");
    report
}

/// Sets the `radius` of each named pulley in the text.
fn with_radii(text: &str, radii: &[(&str, f64)]) -> String {
    let mut out = text.to_string();
    for (p, r) in radii {
        let key = format!("<capstan:pulley name=\"{p}\"");
        let start = out.find(&key).unwrap_or_else(|| panic!("no pulley {p}"));
        let rel = out[start..].find("radius=\"").unwrap() + start + "radius=\"".len();
        let end = out[rel..].find('"').unwrap() + rel;
        out.replace_range(rel..end, &r.to_string());
    }
    out
}

fn coupling(r: &Report) -> &Coupling {
    r.coupling().expect("analysed")
}

fn graph(r: &Report) -> &MechanismGraph {
    r.graph().expect("graph")
}

fn joint_names(r: &Report) -> Vec<String> {
    let m = &r.built().mech;
    coupling(r)
        .joints
        .iter()
        .map(|&j| m.joints[j].name.clone())
        .collect()
}

/// Name of a graph vertex (link or idler pulley).
fn vname(r: &Report, v: usize) -> String {
    match graph(r).vertices[v] {
        Vertex::Link(l) => r.built().mech.links[l].clone(),
        Vertex::Idler(p) => r.built().mech.pulleys[p].name.to_string(),
    }
}

/// Each f-circuit as (vertex of pulley 1, vertex of pulley 2, transfer vertex) by name.
fn circuits(r: &Report) -> Vec<(String, String, String)> {
    let g = graph(r);
    g.circuits
        .iter()
        .map(|f| {
            let e = &g.pair_edges[f.pair];
            (
                vname(r, e.vertices[0]),
                vname(r, e.vertices[1]),
                vname(r, f.transfer.expect("transfer vertex")),
            )
        })
        .collect()
}

fn owned(v: &[(&str, &str, &str)]) -> Vec<(String, String, String)> {
    v.iter()
        .map(|(a, b, c)| (a.to_string(), b.to_string(), c.to_string()))
        .collect()
}

#[test]
fn fig4_eq_7_and_fig_4b_circuits() {
    let text = read_example("tsai-lee-fig4.urdf");
    let (rj, rj1, rj2) = (0.0123, 0.0087, 0.0061);
    let r = analyse("fig4", &text);
    let c = coupling(&r);
    assert_eq!(joint_names(&r), ["j1", "j2", "j3"]);
    // Rows: drives m1, m2, then the tendon: Eq. 7 θ_j,0 = θ1 + (Rj+1/Rj) θ2 + (Rj+2/Rj) θ3.
    assert_matrix(
        &c.a_rot,
        &[
            &[1.0, 0.0, 0.0],
            &[0.0, 1.0, 0.0],
            &[1.0, rj1 / rj, rj2 / rj],
        ],
    );
    assert_matrix(&c.a, &[&[rj, rj1, rj2]]);
    // Fig. 4(b): f-circuits (j, j+1, 1) and (j+1, 3, 2).
    assert_eq!(
        circuits(&r),
        owned(&[("pj", "pj1", "link1"), ("pj1", "link3", "link2")])
    );
    assert!(
        graph(&r)
            .pair_edges
            .iter()
            .all(|e| e.routing == Routing::Parallel)
    );
    assert!(c.controllability.controllable);
}

#[test]
fn example1_eq_12_13_14_and_fig_5b_circuits() {
    let text = read_example("tsai-lee-example1.urdf");
    let r = analyse("example1", &text);
    let c = coupling(&r);
    assert_eq!(
        c.inputs.iter().map(|i| i.kind).collect::<Vec<_>>(),
        [InputKind::Drive, InputKind::Endless, InputKind::Endless]
    );
    // Eq. 13 (R4 = R2, R5 = R6 = R3).
    assert_matrix(
        &c.a_rot,
        &[&[1.0, 0.0, 0.0], &[1.0, 1.0, 0.0], &[1.0, 1.0, 1.0]],
    );
    // Eq. 14.
    let Some(Inverse::Exact(inv)) = &c.inverse else {
        panic!("A_rot must be invertible: {:?}", c.inverse)
    };
    assert_matrix(
        inv,
        &[&[1.0, 0.0, 0.0], &[-1.0, 1.0, 0.0], &[0.0, -1.0, 1.0]],
    );
    // Fig. 5(b): f-circuits (2, 4, 1), (5, 6, 1), (3, 6, 2).
    assert_eq!(
        circuits(&r),
        owned(&[
            ("p4", "link2", "link1"),
            ("p5", "p6", "link1"),
            ("p6", "link3", "link2")
        ])
    );
    assert_eq!(
        (c.dof.dof, c.dof.paper_dof, graph(&r).vertices.len()),
        (3, 3, 7)
    );
    // Eq. 12 with distinct radii.
    let (r2, r3, r4, r5, r6) = (0.0091, 0.0067, 0.0113, 0.0129, 0.0078);
    let t = with_radii(
        &text,
        &[("p2", r2), ("p3", r3), ("p4", r4), ("p5", r5), ("p6", r6)],
    );
    let r = analyse("example1-distinct", &t);
    assert_matrix(
        &coupling(&r).a_rot,
        &[
            &[1.0, 0.0, 0.0],
            &[1.0, r2 / r4, 0.0],
            &[1.0, r6 / r5, r3 / r5],
        ],
    );
}

const FINGER_A: fn(f64, f64, f64) -> [[f64; 3]; 4] = |r4, r2, r3| {
    [
        [r4, r2, 0.0],
        [r4, -r2, 0.0],
        [-r4, r2, r3],
        [-r4, -r2, -r3],
    ]
};

fn rows(m: &[[f64; 3]]) -> Vec<&[f64]> {
    m.iter().map(|r| r.as_slice()).collect()
}

#[test]
fn finger_eq_25_27_28_and_tensions() {
    let r = analyse("finger", &read_example("tsai-lee-finger.urdf"));
    let c = coupling(&r);
    let a = FINGER_A(0.010, 0.008, 0.006);
    assert_matrix(&c.a, &rows(&a));
    let f = c.factor.as_ref().expect("A = B R");
    let b = FINGER_A(1.0, 1.0, 1.0);
    assert_matrix(&f.b, &rows(&b));
    assert_eq!(f.r, vec![0.010, 0.008, 0.006]);
    assert!(c.controllability.controllable);
    assert_eq!(c.controllability.tensions, Some(vec![1.0; 4]));
    let g = graph(&r);
    assert_eq!(
        (g.vertices.len(), g.thin_edges.len(), g.pair_edges.len()),
        (9, 8, 5)
    );
    assert_eq!((c.dof.dof, c.dof.paper_dof), (3, 3));
    assert!(c.open_rule.expect("all open").satisfied);
}

#[test]
fn finger_distinct_radii_eq_19_and_25() {
    let (r2, r3, r4, r5, r6, r7, r8) = (0.0083, 0.0061, 0.0104, 0.0113, 0.0127, 0.0131, 0.0089);
    let t = with_radii(
        &read_example("tsai-lee-finger.urdf"),
        &[
            ("p2", r2),
            ("p3", r3),
            ("p4", r4),
            ("p5", r5),
            ("p6", r6),
            ("p7", r7),
            ("p8", r8),
        ],
    );
    let r = analyse("finger-distinct", &t);
    let c = coupling(&r);
    assert_matrix(
        &c.a,
        &[
            &[r4, r2, 0.0],
            &[r5, -r2, 0.0],
            &[-r6, r8, r3],
            &[-r7, -r8, -r3],
        ],
    );
    assert_matrix(
        &c.a_rot,
        &[
            &[1.0, r2 / r4, 0.0],
            &[1.0, -r2 / r5, 0.0],
            &[1.0, -r8 / r6, -r3 / r6],
            &[1.0, r8 / r7, r3 / r7],
        ],
    );
    assert!(c.factor.is_err());
}

#[test]
fn finger_with_a_link_pulley_on_a_reversed_axis_is_the_same_mechanism() {
    // p8 modelled as a CAD body on j2's axis pointing the other way: the
    // senses written about its own axis are flipped back by the reader.
    let text = read_example("tsai-lee-finger.urdf")
        .replace(
            "<capstan:pulley name=\"p8\" joint=\"j2\" radius=\"0.008\"/>",
            "<capstan:pulley name=\"p8\" link=\"p8_body\" radius=\"0.008\"/>",
        )
        .replace(
            "<capstan:wrap pulley=\"p8\" sense=\"+\"/>",
            "<capstan:wrap pulley=\"p8\" sense=\"X\"/>",
        )
        .replace("<capstan:wrap pulley=\"p8\" sense=\"-\"/>", "<capstan:wrap pulley=\"p8\" sense=\"+\"/>")
        .replace("<capstan:wrap pulley=\"p8\" sense=\"X\"/>", "<capstan:wrap pulley=\"p8\" sense=\"-\"/>")
        .replace(
            "</robot>",
            r#"  <link name="p8_body">
    <inertial><mass value="0.01"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial>
  </link>
  <joint name="p8_joint" type="continuous">
    <parent link="link1"/><child link="p8_body"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 -1 0"/>
  </joint>
</robot>"#,
        );
    let r = analyse("finger-link-pulley", &text);
    let c = coupling(&r);
    assert_matrix(&c.a, &rows(&FINGER_A(0.010, 0.008, 0.006)));
    assert_eq!(joint_names(&r), ["j1", "j2", "j3"]);
    assert_eq!(
        graph(&r).vertices.len(),
        9,
        "the pulley link is an idler, not a chain link"
    );
    let lp = &r.built().chain.link_pulleys;
    assert_eq!(lp.len(), 1);
    assert!(lp[0].flip);
}

#[test]
fn example3_eq_31_32_and_counts() {
    let text = read_example("tsai-lee-example3.urdf");
    let r = analyse("example3", &text);
    let c = coupling(&r);
    let (r7, r2, r3, r4, r5, r6) = (0.0131, 0.0113, 0.0097, 0.0083, 0.0071, 0.0059);
    let f = c.factor_rot.as_ref().expect("Eq. 32 factors");
    assert_matrix(&f.b, EQ32_B);
    for (a, b) in
        f.r.iter()
            .zip([1.0, r2 / r7, r3 / r7, r4 / r7, r5 / r7, r6 / r7])
    {
        assert!(close(*a, b), "R: {a} vs {b}");
    }
    let g = graph(&r);
    assert_eq!(
        (g.vertices.len(), g.thin_edges.len(), g.pair_edges.len()),
        (22, 21, 15)
    );
    assert_eq!((c.dof.dof, c.dof.paper_dof), (6, 6));
    assert_eq!(r.ext().pulleys.len(), 20);
    // Eq. 31 with distinct radii.
    let radius = |k: usize| 0.005 + 0.00037 * k as f64 + 0.00011 * ((k * 7) % 5) as f64;
    let names: Vec<String> = (2..=21).map(|k| format!("p{k}")).collect();
    let subs: Vec<(&str, f64)> = names
        .iter()
        .zip(2..)
        .map(|(n, k)| (n.as_str(), radius(k)))
        .collect();
    let r = analyse("example3-distinct", &with_radii(&text, &subs));
    let q = |a: usize, b: usize| radius(a) / radius(b);
    assert_matrix(
        &coupling(&r).a_rot,
        &[
            &[1.0, 0.0, 0.0, 0.0, 0.0, 0.0],
            &[1.0, q(2, 7), 0.0, 0.0, 0.0, 0.0],
            &[1.0, q(12, 8), q(3, 8), 0.0, 0.0, 0.0],
            &[1.0, q(13, 9), q(16, 9), q(4, 9), 0.0, 0.0],
            &[1.0, q(14, 10), q(17, 10), -q(19, 10), -q(5, 10), 0.0],
            &[1.0, q(15, 11), -q(18, 11), -q(20, 11), -q(21, 11), q(6, 11)],
        ],
    );
}

#[test]
fn examples_lint_clean_and_analyze_exits_0() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("examples");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "urdf"))
        // Only the robots with the tendon extension (examples/ also holds
        // plain URDFs such as two_link_arm.urdf).
        .filter(|p| std::fs::read_to_string(p).is_ok_and(|t| t.contains("urn:capstan:tendon:1")))
        .collect();
    files.sort();
    assert!(files.len() >= 4);
    let bin = env!("CARGO_BIN_EXE_capstan");
    let out = std::process::Command::new(bin)
        .arg("lint")
        .args(&files)
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stdout)
    );
    for f in &files {
        for format in ["text", "json", "yaml"] {
            let out = std::process::Command::new(bin)
                .args(["analyze", "--format", format])
                .arg(f)
                .output()
                .unwrap();
            assert_eq!(out.status.code(), Some(0), "{} {format}", f.display());
        }
        let out = std::process::Command::new(bin)
            .arg("graph")
            .arg(f)
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(0));
        let dot = String::from_utf8_lossy(&out.stdout);
        assert!(
            dot.starts_with("graph ") && dot.contains("label=\"j1\""),
            "{dot}"
        );
    }
}
