//! DH extraction: explicit degenerate cases and random round trips.

use std::f64::consts::{FRAC_PI_2, PI};

use proptest::prelude::*;

use super::{assert_iso_close, joint, serial, serial_tree};
use crate::kinematics::{CoaxialTol, DhChain, JointKind, KinJoint, KinModel, KinTree};

use JointKind::{Continuous, Fixed, Planar, Prismatic, Revolute};

const X: [f64; 3] = [1.0, 0.0, 0.0];
const Y: [f64; 3] = [0.0, 1.0, 0.0];
const Z: [f64; 3] = [0.0, 0.0, 1.0];
const NO_RPY: [f64; 3] = [0.0; 3];
const TOL: CoaxialTol = CoaxialTol {
    angle: 1e-7,
    distance: 1e-7,
};

/// Extract at `q_ref`, then check axes and tip pose at `q`.
fn check_round_trip(m: &KinModel, chain: &DhChain, q: &[f64]) {
    assert!(
        m.dh_matches(chain, q, &TOL).expect("dh_matches"),
        "axes differ: {chain:#?}"
    );
    let fk = m.forward(q).expect("fk")[chain.tip];
    assert_iso_close(&chain.tip_pose(q).expect("tip pose"), &fk, 1e-8);
}

fn approx(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-12
}

#[test]
fn parallel_axes_take_the_normal_through_the_previous_foot() {
    let (l1, l2, h) = (0.7, 0.4, 0.2);
    let m = serial(vec![
        joint(Revolute, [0.0; 3], NO_RPY, Z),
        joint(Revolute, [l1, 0.0, h], NO_RPY, Z),
        joint(Revolute, [l2, 0.0, h], NO_RPY, Z),
        joint(Fixed, [0.1, 0.0, 0.0], NO_RPY, Z),
    ]);
    let chain = m.dh_chain_to(4, &m.layout().neutral()).expect("dh");
    let a: Vec<f64> = chain.rows.iter().map(|r| r.a).collect();
    assert!(
        approx(a[0], 0.0) && approx(a[1], l1) && approx(a[2], l2),
        "{a:?}"
    );
    assert!(
        chain
            .rows
            .iter()
            .all(|r| approx(r.alpha, 0.0) && approx(r.d, 0.0) && approx(r.theta, 0.0))
    );
    // The heights end up in the tool transform.
    assert!(approx(chain.tool.translation.vector.z, 2.0 * h));
    check_round_trip(&m, &chain, &[0.3, -0.2, 1.0]);
}

#[test]
fn intersecting_axes_have_zero_a() {
    let m = serial(vec![
        joint(Revolute, [0.0, 0.0, 0.5], NO_RPY, Z),
        joint(Revolute, [0.0; 3], NO_RPY, Y),
        joint(Revolute, [0.0; 3], NO_RPY, X),
        joint(Fixed, [0.0, 0.0, 0.1], NO_RPY, Z),
    ]);
    let chain = m.dh_chain_to(4, &m.layout().neutral()).expect("dh");
    assert!(
        chain
            .rows
            .iter()
            .all(|r| approx(r.a, 0.0) && approx(r.d, 0.0)),
        "{chain:#?}"
    );
    assert!(approx(chain.rows[1].alpha, FRAC_PI_2) && approx(chain.rows[2].alpha, FRAC_PI_2));
    check_round_trip(&m, &chain, &[0.3, -0.9, 2.0]);
}

#[test]
fn skew_axes_give_the_common_normal() {
    // z axis at the origin, then x axis 0.3 up and 0.2 along y: a = 0.2... no,
    // the common normal of z and a line along x through (0, 0.2, 0.3) is
    // along y with length 0.2, and d along x is 0.
    let m = serial(vec![
        joint(Revolute, [0.0; 3], NO_RPY, Z),
        joint(Revolute, [0.0, 0.2, 0.3], NO_RPY, X),
    ]);
    let chain = m.dh_chain_to(2, &m.layout().neutral()).expect("dh");
    let r = chain.rows[1];
    assert!(
        approx(r.a, 0.2) && approx(r.alpha.abs(), FRAC_PI_2) && approx(r.d, 0.0),
        "{r:?}"
    );
    check_round_trip(&m, &chain, &[1.0, -0.5]);
}

#[test]
fn prismatic_cartesian_robot() {
    let m = serial(vec![
        joint(Prismatic, [0.1, 0.0, 0.0], NO_RPY, X),
        joint(Prismatic, [0.0, 0.2, 0.0], NO_RPY, Y),
        joint(Prismatic, [0.0, 0.0, 0.3], NO_RPY, Z),
        joint(Fixed, [0.0, 0.0, 0.05], NO_RPY, Z),
    ]);
    let chain = m.dh_chain_to(4, &m.layout().neutral()).expect("dh");
    assert!(chain.rows.iter().all(|r| r.prismatic));
    check_round_trip(&m, &chain, &[0.5, -0.25, 0.125]);
}

#[test]
fn coincident_axes_keep_x_and_use_d() {
    // Cylindrical robot: rotate about z, slide along the same z line, then a
    // wrist about x.
    let m = serial(vec![
        joint(Revolute, [0.0; 3], NO_RPY, Z),
        joint(Prismatic, [0.0, 0.0, 0.4], NO_RPY, Z),
        joint(Revolute, [0.2, 0.0, 0.0], NO_RPY, X),
    ]);
    let chain = m.dh_chain_to(3, &m.layout().neutral()).expect("dh");
    let r = chain.rows[1];
    // The wrist axis meets the slide axis: x_2 = z × x = +y, a quarter turn
    // from x_1 = +x.
    assert!(
        approx(r.a, 0.0) && approx(r.alpha, 0.0) && approx(r.theta, FRAC_PI_2),
        "{r:?}"
    );
    assert!(approx(r.d, 0.4));
    check_round_trip(&m, &chain, &[0.7, 0.3, -1.2]);
    check_round_trip(
        &m,
        &m.dh_chain_to(3, &[0.4, -0.2, 0.9]).expect("dh"),
        &[-2.0, 0.1, 0.4],
    );
}

#[test]
fn branches_one_per_leaf_and_frozen_joints() {
    let tree = KinTree {
        links: 5,
        joints: vec![
            KinJoint::new("planar", 0, 1, Planar).with_axis(Z),
            KinJoint::new("a", 1, 2, Revolute)
                .with_origin([0.3, 0.0, 0.0], NO_RPY)
                .with_axis(Y),
            KinJoint::new("b", 1, 3, Continuous)
                .with_origin([0.0, 0.3, 0.0], NO_RPY)
                .with_axis(X),
            KinJoint::new("cam", 0, 4, Fixed).with_origin([0.0, 0.0, 1.0], NO_RPY),
        ],
    };
    let m = KinModel::new(tree).expect("valid");
    let q_ref = [0.1, 0.2, 0.3, 0.0, 0.0];
    let branches = m.dh_branches(&q_ref).expect("dh");
    let tips: Vec<usize> = branches.iter().map(|c| c.tip).collect();
    assert_eq!(tips, vec![2, 3, 4]);
    assert_eq!(branches[0].frozen, vec![0]);
    assert!(branches[2].rows.is_empty());
    // Frozen planar joint held at q_ref, the others move.
    for c in &branches {
        check_round_trip(&m, c, &[0.1, 0.2, 0.3, 1.0, -2.0]);
    }
}

#[test]
fn joint_values_shift_theta_and_d() {
    let m = serial(vec![
        joint(Revolute, [0.0; 3], NO_RPY, Z),
        joint(Prismatic, [1.0, 0.0, 0.0], NO_RPY, Z),
    ]);
    let at_zero = m.dh_chain_to(2, &[0.0, 0.0]).expect("dh");
    let at_other = m.dh_chain_to(2, &[0.5, 0.25]).expect("dh");
    for (a, b) in at_zero.rows.iter().zip(&at_other.rows) {
        assert!(
            approx(a.a, b.a)
                && approx(a.alpha, b.alpha)
                && approx(a.d, b.d)
                && approx(a.theta, b.theta)
        );
    }
    assert_iso_close(&at_zero.base, &at_other.base, 1e-12);
}

// ---- random chains ----

fn length() -> impl Strategy<Value = f64> {
    prop_oneof![Just(0.0), -1.0..1.0f64]
}

fn angle() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(0.0),
        Just(FRAC_PI_2),
        Just(-FRAC_PI_2),
        Just(PI),
        -PI..PI
    ]
}

fn axis() -> impl Strategy<Value = [f64; 3]> {
    let unit = prop_oneof![
        Just(X),
        Just(Y),
        Just(Z),
        Just([0.0, 0.0, -1.0]),
        Just([-1.0, 0.0, 0.0])
    ];
    let any = [-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64]
        .prop_filter("non-zero", |a| a.iter().map(|x| x * x).sum::<f64>() > 0.01);
    prop_oneof![unit, any]
}

fn kind() -> impl Strategy<Value = JointKind> {
    prop_oneof![4 => Just(Revolute), 2 => Just(Prismatic), 1 => Just(Continuous), 1 => Just(Fixed)]
}

fn random_joint() -> impl Strategy<Value = KinJoint> {
    (
        kind(),
        [length(), length(), length()],
        [angle(), angle(), angle()],
        axis(),
    )
        .prop_map(|(k, xyz, rpy, ax)| joint(k, xyz, rpy, ax))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn dh_round_trip_on_random_chains(
        joints in prop::collection::vec(random_joint(), 1..8),
        q_ref in prop::collection::vec(-PI..PI, 8),
        q in prop::collection::vec(-PI..PI, 8),
    ) {
        let m = KinModel::new(serial_tree(joints)).expect("valid");
        let nq = m.layout().nq();
        let chain = m.dh_chain_to(m.tree().links - 1, &q_ref[..nq]).expect("dh");
        prop_assert!(chain.rows.iter().all(|r| r.a >= 0.0));
        prop_assert!(m.dh_matches(&chain, &q[..nq], &TOL).expect("dh_matches"));
        let fk = m.forward(&q[..nq]).expect("fk")[chain.tip];
        let dh = chain.tip_pose(&q[..nq]).expect("tip");
        prop_assert!((fk.translation.vector - dh.translation.vector).norm() < 1e-8);
        prop_assert!(fk.rotation.angle_to(&dh.rotation) < 1e-8);
    }
}
