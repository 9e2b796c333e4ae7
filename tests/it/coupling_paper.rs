//! The paper's examples (Tsai & Lee 1988) as Mechanism values, entry by entry.

use crate::common;

use common::paper::{EQ32_B, assert_matrix, close};

use capstan::coupling::{InputKind, analyze};
use capstan::graph::{Mechanism, Problem, Routing, TendonKind, Vertex};

/// A serial chain base-link1-...-link{n}; returns (mechanism, joints).
fn serial(n: usize) -> (Mechanism, Vec<usize>) {
    let mut m = Mechanism::default();
    let mut prev = m.add_link("link0");
    let mut joints = Vec::new();
    for k in 1..=n {
        let l = m.add_link(&format!("link{k}"));
        joints.push(m.add_joint(&format!("j{k}"), prev, l));
        prev = l;
    }
    (m, joints)
}

/// The Stanford/JPL finger of spec §4 with the given radii R2..R8 (index = pulley number).
fn finger(r: [f64; 9]) -> Mechanism {
    let (mut m, j) = serial(3);
    let p4 = m.add_pulley("p4", j[0], r[4], None);
    let p5 = m.add_pulley("p5", j[0], r[5], None);
    let p6 = m.add_pulley("p6", j[0], r[6], None);
    let p7 = m.add_pulley("p7", j[0], r[7], None);
    let p2 = m.add_pulley("p2", j[1], r[2], Some(2));
    let p8 = m.add_pulley("p8", j[1], r[8], None);
    let p3 = m.add_pulley("p3", j[2], r[3], Some(3));
    m.add_tendon("t1", TendonKind::Open, &[(p4, 1), (p2, 1)]);
    m.add_tendon("t2", TendonKind::Open, &[(p5, 1), (p2, -1)]);
    m.add_tendon("t3", TendonKind::Open, &[(p6, -1), (p8, 1), (p3, 1)]);
    m.add_tendon("t4", TendonKind::Open, &[(p7, -1), (p8, -1), (p3, -1)]);
    m
}

#[test]
fn finger_spec_radii_matches_eq_25_to_28_and_is_controllable() {
    let m = finger([0.0, 0.0, 0.008, 0.006, 0.010, 0.010, 0.010, 0.010, 0.008]);
    let an = analyze(&m);
    assert!(an.problems.is_empty(), "{:?}", an.problems);
    let c = an.coupling.unwrap();
    let (r4, r2, r3) = (0.010, 0.008, 0.006);
    assert_matrix(
        &c.a,
        &[
            &[r4, r2, 0.0],
            &[r4, -r2, 0.0],
            &[-r4, r2, r3],
            &[-r4, -r2, -r3],
        ],
    );
    let f = c.factor.as_ref().unwrap();
    assert_matrix(
        &f.b,
        &[
            &[1.0, 1.0, 0.0],
            &[1.0, -1.0, 0.0],
            &[-1.0, 1.0, 1.0],
            &[-1.0, -1.0, -1.0],
        ],
    );
    assert_eq!(f.r, vec![r4, r2, r3]);
    assert!(c.controllability.controllable);
    assert_eq!(c.controllability.tensions, Some(vec![1.0, 1.0, 1.0, 1.0]));
    assert_eq!(c.dof.dof, 3);
    assert_eq!(c.dof.paper_dof, 3);
    let g = an.graph.unwrap();
    assert_eq!(g.vertices.len(), 9);
    assert_eq!(g.thin_edges.len(), 8);
    assert_eq!(g.pair_edges.len(), 5);
    let shared = g.pair_edges.iter().find(|e| e.tendons.len() == 2).unwrap();
    assert_eq!(shared.tendons, vec![2, 3]);
    assert_eq!(shared.routing, Routing::Parallel);
    assert!(c.open_rule.unwrap().satisfied);
    assert_eq!(c.constraints.nrows(), 0);
    assert_eq!(c.rank_a_rot, 3);
}

#[test]
fn finger_distinct_radii_matches_eq_19_and_25() {
    let r = [
        0.0, 0.0, 0.0083, 0.0061, 0.0104, 0.0113, 0.0127, 0.0131, 0.0089,
    ];
    let c = analyze(&finger(r)).coupling.unwrap();
    assert_matrix(
        &c.a,
        &[
            &[r[4], r[2], 0.0],
            &[r[5], -r[2], 0.0],
            &[-r[6], r[8], r[3]],
            &[-r[7], -r[8], -r[3]],
        ],
    );
    // Eq. 19: rotation form, each row divided by σ_first R_first.
    assert_matrix(
        &c.a_rot,
        &[
            &[1.0, r[2] / r[4], 0.0],
            &[1.0, -r[2] / r[5], 0.0],
            &[1.0, -r[8] / r[6], -r[3] / r[6]],
            &[1.0, r[8] / r[7], r[3] / r[7]],
        ],
    );
    assert!(c.factor.is_err());
    assert!(c.factor_rot.is_err());
}

#[test]
fn fig4_single_tendon_eq_7_and_circuits() {
    let (mut m, j) = serial(3);
    let (rj, rj1, rj2) = (0.0123, 0.0087, 0.0061);
    let pj = m.add_pulley("j", j[0], rj, None);
    let pj1 = m.add_pulley("j+1", j[1], rj1, None);
    let pj2 = m.add_pulley("j+2", j[2], rj2, Some(3));
    m.elements.push(capstan::graph::Element::Tendon(
        capstan::graph::TendonSpec {
            name: "t".into(),
            kind: TendonKind::Endless,
            wraps: vec![
                capstan::graph::Wrap {
                    pulley: pj,
                    sense: 1,
                },
                capstan::graph::Wrap {
                    pulley: pj1,
                    sense: 1,
                },
                capstan::graph::Wrap {
                    pulley: pj2,
                    sense: 1,
                },
            ],
            actuator: None,
        },
    ));
    let an = analyze(&m);
    // One tendon cannot control three joints: the only problem is that verdict.
    assert!(
        matches!(an.problems.as_slice(), [Problem::NotControllable { .. }]),
        "{:?}",
        an.problems
    );
    let c = an.coupling.unwrap();
    assert_matrix(&c.a_rot, &[&[1.0, rj1 / rj, rj2 / rj]]);
    assert_eq!(c.controllability.rank, 1);
    let g = an.graph.unwrap();
    // f-circuits (j, j+1, 1) and (j+1, 3, 2).
    let v = |p: usize| g.pulley_vertex[p];
    assert_eq!(g.pair_edges[0].vertices, [v(pj), v(pj1)]);
    assert_eq!(g.circuits[0].transfer, Some(1));
    assert_eq!(g.pair_edges[1].vertices, [v(pj1), 3]);
    assert_eq!(g.circuits[1].transfer, Some(2));
    assert_eq!(g.vertices[v(pj)], Vertex::Idler(pj));
    assert_eq!(c.dof.dof, 3);
}

fn example1(r: [f64; 7]) -> Mechanism {
    let (mut m, j) = serial(3);
    m.add_drive("link1", j[0]);
    let p4 = m.add_pulley("p4", j[0], r[4], None);
    let p5 = m.add_pulley("p5", j[0], r[5], None);
    let p2 = m.add_pulley("p2", j[1], r[2], Some(2));
    let p6 = m.add_pulley("p6", j[1], r[6], None);
    let p3 = m.add_pulley("p3", j[2], r[3], Some(3));
    m.add_tendon("t4", TendonKind::Endless, &[(p4, 1), (p2, 1)]);
    m.add_tendon("t5", TendonKind::Endless, &[(p5, 1), (p6, 1), (p3, 1)]);
    m
}

#[test]
fn example1_eq_12_and_circuits() {
    let r = [0.0, 0.0, 0.0091, 0.0067, 0.0113, 0.0129, 0.0078];
    let an = analyze(&example1(r));
    assert!(an.problems.is_empty(), "{:?}", an.problems);
    let c = an.coupling.unwrap();
    assert_matrix(
        &c.a_rot,
        &[
            &[1.0, 0.0, 0.0],
            &[1.0, r[2] / r[4], 0.0],
            &[1.0, r[6] / r[5], r[3] / r[5]],
        ],
    );
    assert_eq!(c.inputs[0].kind, InputKind::Drive);
    let g = an.graph.unwrap();
    // f-circuits (2,4,1), (5,6,1), (3,6,2): pairs and carriers.
    let carriers: Vec<usize> = g.circuits.iter().map(|f| f.transfer.unwrap()).collect();
    assert_eq!(carriers, vec![1, 1, 2]);
    assert_eq!(
        g.pair_edges.iter().map(|e| e.pulleys).collect::<Vec<_>>(),
        vec![[0, 2], [1, 3], [3, 4]]
    );
    assert_eq!((c.dof.dof, c.dof.paper_dof), (3, 3));
    assert!(c.controllability.controllable);
}

#[test]
fn example1_special_proportions_eq_13_14() {
    let (r2, r3) = (0.0091, 0.0067);
    let r = [0.0, 0.0, r2, r3, r2, r3, r3];
    let c = analyze(&example1(r)).coupling.unwrap();
    assert_matrix(
        &c.a_rot,
        &[&[1.0, 0.0, 0.0], &[1.0, 1.0, 0.0], &[1.0, 1.0, 1.0]],
    );
    let inv = c.inverse.unwrap();
    assert!(matches!(inv, capstan::coupling::linalg::Inverse::Exact(_)));
    assert_matrix(
        inv.matrix(),
        &[&[1.0, 0.0, 0.0], &[-1.0, 1.0, 0.0], &[0.0, -1.0, 1.0]],
    );
    let fr = c.factor_rot.unwrap();
    assert_eq!(fr.r, vec![1.0, 1.0, 1.0]);
}

/// Example 3: 6 joints, link 1 driven, five endless tendons over pulleys 2..21.
fn example3(r: &[f64; 22]) -> Mechanism {
    let (mut m, j) = serial(6);
    m.add_drive("link1", j[0]);
    let mut p = [usize::MAX; 22];
    for k in 2..=6 {
        p[k] = m.add_pulley(&format!("p{k}"), j[k - 1], r[k], Some(k));
    }
    // Idlers: axis 1: 7..11, axis 2: 12..15, axis 3: 16..18, axis 4: 19..20, axis 5: 21.
    let axis = |k: usize| match k {
        7..=11 => 0,
        12..=15 => 1,
        16..=18 => 2,
        19..=20 => 3,
        _ => 4,
    };
    for k in 7..=21 {
        p[k] = m.add_pulley(&format!("p{k}"), j[axis(k)], r[k], None);
    }
    let routes: [&[(usize, i8)]; 5] = [
        &[(7, 1), (2, 1)],
        &[(8, 1), (12, 1), (3, 1)],
        &[(9, 1), (13, 1), (16, 1), (4, 1)],
        &[(10, 1), (14, 1), (17, 1), (19, -1), (5, -1)],
        &[(11, 1), (15, 1), (18, -1), (20, -1), (21, -1), (6, 1)],
    ];
    for (t, route) in routes.iter().enumerate() {
        let wraps: Vec<(usize, i8)> = route.iter().map(|&(k, s)| (p[k], s)).collect();
        m.add_tendon(&format!("t{}", t + 7), TendonKind::Endless, &wraps);
    }
    m
}

#[test]
fn example3_eq_31_and_counts() {
    let mut r = [0.0; 22];
    for (k, x) in r.iter_mut().enumerate().skip(2) {
        *x = 0.005 + 0.00037 * k as f64 + 0.00011 * ((k * 7) % 5) as f64;
    }
    let an = analyze(&example3(&r));
    assert!(an.problems.is_empty(), "{:?}", an.problems);
    let c = an.coupling.unwrap();
    let q = |a: usize, b: usize| r[a] / r[b];
    assert_matrix(
        &c.a_rot,
        &[
            &[1.0, 0.0, 0.0, 0.0, 0.0, 0.0],
            &[1.0, q(2, 7), 0.0, 0.0, 0.0, 0.0],
            &[1.0, q(12, 8), q(3, 8), 0.0, 0.0, 0.0],
            &[1.0, q(13, 9), q(16, 9), q(4, 9), 0.0, 0.0],
            &[1.0, q(14, 10), q(17, 10), -q(19, 10), -q(5, 10), 0.0],
            &[1.0, q(15, 11), -q(18, 11), -q(20, 11), -q(21, 11), q(6, 11)],
        ],
    );
    let g = an.graph.unwrap();
    assert_eq!(g.vertices.len(), 22);
    assert_eq!(g.thin_edges.len(), 21);
    assert_eq!(g.pair_edges.len(), 15);
    assert_eq!(
        (c.dof.dof, c.dof.paper_dof, c.dof.turning_pairs),
        (6, 6, 21)
    );
    assert!(c.factor_rot.is_err());
}

#[test]
fn example3_equal_radii_eq_32() {
    let mut r = [0.0; 22];
    let (r7, r2, r3, r4, r5, r6) = (0.0131, 0.0113, 0.0097, 0.0083, 0.0071, 0.0059);
    r[7..=11].fill(r7);
    for k in [2, 12, 13, 14, 15] {
        r[k] = r2;
    }
    for k in [3, 16, 17, 18] {
        r[k] = r3;
    }
    for k in [4, 19, 20] {
        r[k] = r4;
    }
    r[5] = r5;
    r[21] = r5;
    r[6] = r6;
    let c = analyze(&example3(&r)).coupling.unwrap();
    let f = c.factor_rot.unwrap();
    assert_matrix(&f.b, EQ32_B);
    let expect = [1.0, r2 / r7, r3 / r7, r4 / r7, r5 / r7, r6 / r7];
    for (a, b) in f.r.iter().zip(expect) {
        assert!(close(*a, b), "{a} vs {b}");
    }
    // The displacement form also factors: the first column holds r7 on tendon rows.
    let fd = c.factor.unwrap();
    assert_eq!(fd.r, vec![r7, r2, r3, r4, r5, r6]);
    assert!(matches!(
        c.inverse,
        Some(capstan::coupling::linalg::Inverse::Exact(_))
    ));
}
