//! Controllability, tension distribution and bad-input problems.

use crate::testgen;

use capstan::coupling::{InputKind, TensionFailure, analyze, controllability};
use capstan::graph::{CarrierFault, Mechanism, Problem, TendonKind};
use nalgebra::DMatrix;
use testgen::mechanism as bench;

/// Rows (r1,0), (−r2,r4), (r3,−r5): controllable iff r2·r5 > r3·r4.
fn three_rows(r: [f64; 6]) -> capstan::coupling::Controllability {
    let m = DMatrix::from_row_slice(3, 2, &[r[1], 0.0, -r[2], r[4], r[3], -r[5]]);
    controllability(&m, &DMatrix::identity(2, 2), &[true, true, true])
}

#[test]
fn controllable_only_for_some_radii() {
    let yes = three_rows([0.0, 0.011, 0.013, 0.007, 0.009, 0.017]); // 0.013·0.017 > 0.007·0.009
    assert!(yes.controllable);
    let f = yes.tensions.unwrap();
    assert!(f.iter().all(|&v| v >= 1.0 - 1e-12));
    let no = three_rows([0.0, 0.011, 0.007, 0.013, 0.017, 0.009]); // 0.007·0.009 < 0.013·0.017
    assert!(!no.controllable);
    let x = no.direction.unwrap();
    let m = DMatrix::from_row_slice(3, 2, &[0.011, 0.0, -0.007, 0.017, 0.013, -0.009]);
    let mx = &m * nalgebra::DVector::from_vec(x);
    assert!(mx.iter().all(|&v| v >= -1e-12), "{mx}");
    assert!(mx.amax() > 1e-6);
}

/// A serial chain of n joints.
fn serial(n: usize) -> (Mechanism, Vec<usize>) {
    let mut m = Mechanism::default();
    let mut prev = m.add_link("l0");
    let mut j = Vec::new();
    for k in 1..=n {
        let l = m.add_link(&format!("l{k}"));
        j.push(m.add_joint(&format!("j{k}"), prev, l));
        prev = l;
    }
    (m, j)
}

#[test]
fn two_open_tendons_on_two_joints_fail_the_n_plus_one_rule() {
    let (mut m, j) = serial(2);
    let a = m.add_pulley("a", j[0], 0.01, None);
    let b = m.add_pulley("b", j[1], 0.008, Some(2));
    let c = m.add_pulley("c", j[0], 0.01, Some(1));
    m.add_tendon("t1", TendonKind::Open, &[(a, 1), (b, 1)]);
    m.add_tendon("t2", TendonKind::Open, &[(c, -1)]);
    let an = analyze(&m);
    let c = an.coupling.unwrap();
    assert!(!c.open_rule.unwrap().satisfied);
    assert!(!c.controllability.controllable);
    assert!(
        an.problems
            .iter()
            .any(|p| matches!(p, Problem::NotControllable { .. }))
    );
}

#[test]
fn endless_tendons_and_drives_act_both_ways() {
    let (mut m, j) = serial(2);
    m.add_drive("d1", j[0]);
    let a = m.add_pulley("a", j[0], 0.0123, None);
    let b = m.add_pulley("b", j[1], 0.0087, Some(2));
    m.add_tendon("t", TendonKind::Endless, &[(a, 1), (b, -1)]);
    let c = analyze(&m).coupling.unwrap();
    assert_eq!(
        c.inputs.iter().map(|i| i.kind).collect::<Vec<_>>(),
        vec![InputKind::Drive, InputKind::Endless]
    );
    assert!(c.controllability.controllable);
    assert!(c.open_rule.is_none());
    assert_eq!(c.a_rot[(1, 1)], -0.0087 / 0.0123);
}

fn finger() -> capstan::coupling::Coupling {
    let (mut m, j) = serial(3);
    let p: Vec<usize> = (0..4)
        .map(|_| m.add_pulley("i", j[0], 0.010, None))
        .collect();
    let p2 = m.add_pulley("p2", j[1], 0.008, Some(2));
    let p8 = m.add_pulley("p8", j[1], 0.008, None);
    let p3 = m.add_pulley("p3", j[2], 0.006, Some(3));
    m.add_tendon("t1", TendonKind::Open, &[(p[0], 1), (p2, 1)]);
    m.add_tendon("t2", TendonKind::Open, &[(p[1], 1), (p2, -1)]);
    m.add_tendon("t3", TendonKind::Open, &[(p[2], -1), (p8, 1), (p3, 1)]);
    m.add_tendon("t4", TendonKind::Open, &[(p[3], -1), (p8, -1), (p3, -1)]);
    analyze(&m).coupling.unwrap()
}

#[test]
fn tension_distribution_feasible() {
    let c = finger();
    let tau = [0.02, -0.01, 0.003];
    let f = c.distribute_tensions(&tau, 2.0).unwrap();
    assert!(f.iter().all(|&v| v >= 2.0 - 1e-9), "{f:?}");
    let t = c.a.transpose() * nalgebra::DVector::from_vec(f.clone());
    for k in 0..3 {
        assert!((t[k] - tau[k]).abs() < 1e-9);
    }
    // Minimal: one tendon sits at the minimum.
    assert!(f.iter().any(|&v| (v - 2.0).abs() < 1e-9));
}

#[test]
fn tension_distribution_infeasible_with_certificate() {
    // One open tendon on one joint: cannot produce a torque of the other sign.
    let (mut m, j) = serial(1);
    let a = m.add_pulley("a", j[0], 0.01, Some(1));
    m.add_tendon("t", TendonKind::Open, &[(a, 1)]);
    let c = analyze(&m).coupling.unwrap();
    assert!(c.distribute_tensions(&[0.05], 0.0).is_ok());
    match c.distribute_tensions(&[-0.05], 0.0) {
        Err(TensionFailure::Infeasible { direction }) => {
            // (M x) ≥ 0 and τ·x < 0.
            assert!(0.01 * direction[0] >= 0.0 && -0.05 * direction[0] < 0.0);
        }
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        c.distribute_tensions(&[1.0, 2.0], 0.0),
        Err(TensionFailure::WrongLength { .. })
    ));
}

#[test]
fn passive_tendon_gives_a_constraint_and_tensions_respect_it() {
    // Joint 3 coupled to joint 2 by a passive tendon anchored on link 1.
    let (mut m, j) = serial(3);
    let f1 = m.add_pulley("f1", j[1], 0.009, Some(1));
    let i2 = m.add_pulley("i2", j[1], 0.009, None);
    let _ = i2;
    let e3 = m.add_pulley("e3", j[2], 0.007, Some(3));
    m.add_tendon("passive", TendonKind::Open, &[(f1, 1), (e3, 1)]);
    let a = m.add_pulley("a", j[0], 0.01, Some(1));
    let b = m.add_pulley("b", j[0], 0.012, None);
    let c2 = m.add_pulley("c2", j[1], 0.008, Some(2));
    m.add_tendon("t1", TendonKind::Endless, &[(a, 1)]);
    m.add_tendon("t2", TendonKind::Endless, &[(b, 1), (c2, 1)]);
    let an = analyze(&m);
    let c = an.coupling.unwrap();
    // σR(0 − θ2) = σR θ3 (pair fixed-to-parent on j2, fixed-to-child on j3): 0.009 θ2 + 0.007 θ3 = 0.
    assert_eq!(c.constraints.nrows(), 1);
    let row: Vec<f64> = c.constraints.row(0).iter().copied().collect();
    assert!(
        (row[0]).abs() < 1e-15
            && (row[1] - 1.0).abs() < 1e-12
            && (row[2] - 0.007 / 0.009).abs() < 1e-12
    );
    assert!(c.controllability.controllable, "{:?}", an.problems);
    assert_eq!(c.controllability.motions, 2);
}

#[test]
fn bad_input_is_reported_not_panicked() {
    let (mut m, j) = serial(3);
    let a = m.add_pulley("a", j[0], -1.0, None);
    let b = m.add_pulley("b", j[2], 0.01, Some(3));
    let c = m.add_pulley("c", 99, 0.01, None);
    let d = m.add_pulley("d", j[1], 0.01, Some(0));
    m.add_tendon("skip", TendonKind::Open, &[(a, 1), (b, 1)]);
    m.add_tendon("bad", TendonKind::Open, &[(c, 1)]);
    m.add_tendon("rev", TendonKind::Open, &[(b, 1), (a, 1)]);
    m.add_tendon("none", TendonKind::Open, &[]);
    m.add_tendon("sense", TendonKind::Open, &[(d, 3)]);
    m.add_tendon("missing", TendonKind::Open, &[(500, 1)]);
    m.add_drive("dr", 42);
    let an = analyze(&m);
    assert!(an.coupling.is_none());
    let codes: Vec<&str> = an.problems.iter().map(|p| p.code()).collect();
    for code in [
        "bad-radius",
        "bad-index",
        "fixed-to-not-on-joint",
        "empty-route",
        "bad-sense",
        "no-carrier",
    ] {
        assert!(codes.contains(&code), "{code} missing from {codes:?}");
    }
    assert!(an.problems.contains(&Problem::NoCarrier {
        tendon: 0,
        wrap: 1,
        fault: CarrierFault::NotAdjacent
    }));
    assert!(an.problems.contains(&Problem::NoCarrier {
        tendon: 2,
        wrap: 1,
        fault: CarrierFault::NotAdjacent
    }));
}

#[test]
fn carrier_faults_and_opposite_routing() {
    let (mut m, j) = serial(2);
    let a = m.add_pulley("a", j[0], 0.01, None);
    let a2 = m.add_pulley("a2", j[0], 0.01, None);
    let b = m.add_pulley("b", j[1], 0.01, Some(2));
    m.add_tendon("same", TendonKind::Open, &[(a, 1), (a2, 1)]);
    m.add_tendon("distal", TendonKind::Open, &[(b, 1), (a, 1)]);
    let an = analyze(&m);
    assert!(an.problems.contains(&Problem::NoCarrier {
        tendon: 0,
        wrap: 1,
        fault: CarrierFault::SameAxis
    }));
    assert!(an.problems.contains(&Problem::NoCarrier {
        tendon: 1,
        wrap: 1,
        fault: CarrierFault::DistalFirst
    }));

    let (mut m, j) = serial(2);
    let a = m.add_pulley("a", j[0], 0.01, None);
    let b = m.add_pulley("b", j[1], 0.01, Some(2));
    m.add_tendon("t1", TendonKind::Open, &[(a, 1), (b, 1)]);
    m.add_tendon("t2", TendonKind::Open, &[(a, 1), (b, -1)]);
    let idle = m.add_pulley("idle", j[1], 0.01, None);
    m.add_tendon("ends", TendonKind::Open, &[(a, -1), (idle, 1)]);
    let an = analyze(&m);
    assert!(an.problems.contains(&Problem::OppositeRouting {
        pulleys: [a, b],
        tendons: [0, 1]
    }));
    // Locks joint 2 (and the idler): a constraint appears.
    assert!(an.problems.contains(&Problem::EndsOnIdler {
        tendon: 2,
        pulley: idle
    }));
    assert!(
        !an.problems
            .iter()
            .any(|p| matches!(p, Problem::Unanchored { .. })),
        "reported once"
    );
    let c = an.coupling.unwrap();
    assert!(c.constraints.nrows() >= 1);
}

#[test]
fn tree_problems() {
    let mut m = Mechanism::default();
    let l0 = m.add_link("a");
    let l1 = m.add_link("b");
    let l2 = m.add_link("c");
    m.add_joint("j1", l0, l1);
    m.add_joint("j2", l2, l1);
    m.add_joint("j3", l1, l1);
    let an = analyze(&m);
    let codes: Vec<&str> = an.problems.iter().map(|p| p.code()).collect();
    assert!(
        codes.contains(&"link-two-parents")
            && codes.contains(&"joint-self-loop")
            && codes.contains(&"several-roots")
    );
    assert!(an.graph.is_none());
}

#[test]
fn bench_chain_is_controllable_with_unit_tensions() {
    let c = analyze(&bench::chain(12)).coupling.unwrap();
    assert!(c.controllability.controllable);
    assert!(
        c.controllability
            .tensions
            .unwrap()
            .iter()
            .all(|&v| (v - 1.0).abs() < 1e-9)
    );
    assert_eq!(c.rank_a_rot, 12);
}
