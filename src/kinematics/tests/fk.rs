//! Forward kinematics against closed forms; joint kinds; q layout.

use std::f64::consts::{FRAC_PI_2, PI};

use super::{assert_iso_close, assert_point_close, assert_vec_close, joint, serial};
use crate::kinematics::math::{Iso3, Point3, UnitQuat, Vec3};
use crate::kinematics::{JointKind, KinError, KinTree, forward, zero_pose};

use JointKind::{Continuous, Fixed, Floating, Planar, Prismatic, Revolute};

const Z: [f64; 3] = [0.0, 0.0, 1.0];
const NO_RPY: [f64; 3] = [0.0; 3];

fn rot_z(a: f64) -> UnitQuat {
    UnitQuat::from_axis_angle(&Vec3::z_axis(), a)
}

#[test]
fn planar_two_link_arm() {
    let (l1, l2) = (0.7, 0.4);
    let arm = serial(vec![
        joint(Revolute, [0.0; 3], NO_RPY, Z),
        joint(Continuous, [l1, 0.0, 0.0], NO_RPY, Z),
        joint(Fixed, [l2, 0.0, 0.0], NO_RPY, [0.0; 3]),
    ]);
    assert_eq!(arm.layout().nq(), 2);
    for (q1, q2) in [(0.0, 0.0), (0.3, -1.1), (2.5, 0.9), (-PI, PI / 3.0)] {
        let poses = arm.forward(&[q1, q2]).expect("fk");
        let tip = Point3::new(
            l1 * q1.cos() + l2 * (q1 + q2).cos(),
            l1 * q1.sin() + l2 * (q1 + q2).sin(),
            0.0,
        );
        assert_point_close(&poses[3].translation.vector.into(), &tip, 1e-12);
        assert_iso_close(
            &poses[3],
            &Iso3::from_parts(tip.coords.into(), rot_z(q1 + q2)),
            1e-12,
        );
    }
}

/// Yaw about z at the base, shoulder and elbow pitch about +y. The shoulder
/// axis is given through the origin rpy (Rx(-90°) maps z to +y) to exercise
/// rpy; the elbow undoes that rotation.
#[test]
fn spatial_three_joint_arm() {
    let (h, l1, l2) = (0.3, 0.5, 0.25);
    let arm = serial(vec![
        joint(Revolute, [0.0; 3], NO_RPY, Z),
        joint(Revolute, [0.0, 0.0, h], [-FRAC_PI_2, 0.0, 0.0], Z),
        joint(
            Revolute,
            [0.0, -l1, 0.0],
            [FRAC_PI_2, 0.0, 0.0],
            [0.0, 1.0, 0.0],
        ),
        joint(Fixed, [0.0, 0.0, l2], NO_RPY, [1.0, 0.0, 0.0]),
    ]);
    for q in [
        [0.0_f64, 0.0, 0.0],
        [0.4, 0.3, -0.8],
        [-2.0, 1.4, 0.7],
        [3.0, -0.5, 2.0],
    ] {
        let [q1, q2, q3] = q;
        let r = l1 * q2.sin() + l2 * (q2 + q3).sin();
        let tip = Point3::new(
            q1.cos() * r,
            q1.sin() * r,
            h + l1 * q2.cos() + l2 * (q2 + q3).cos(),
        );
        let poses = arm.forward(&q).expect("fk");
        assert_point_close(&poses[4].translation.vector.into(), &tip, 1e-12);
        let axes = arm.joint_axes(&q).expect("axes");
        let shoulder = axes[1].expect("revolute has an axis");
        assert_vec_close(&shoulder.dir, &(rot_z(q1) * Vec3::y()), 1e-12);
        assert_point_close(&shoulder.point, &Point3::new(0.0, 0.0, h), 1e-12);
        assert!(axes[3].is_none(), "fixed joints have no axis");
    }
}

#[test]
fn prismatic_moves_along_normalised_axis() {
    let m = serial(vec![joint(
        Prismatic,
        [1.0, 0.0, 0.0],
        [0.0, 0.0, FRAC_PI_2],
        [1.0, 1.0, 0.0],
    )]);
    let poses = m.forward(&[2.0_f64.sqrt()]).expect("fk");
    // Axis (1,1,0)/√2 in a frame yawed 90°: world direction (-1, 1, 0)/√2.
    assert_vec_close(
        &poses[1].translation.vector,
        &Vec3::new(0.0, 1.0, 0.0),
        1e-12,
    );
    let frames = m.joint_frames(&[5.0]).expect("frames");
    assert_vec_close(
        &frames[0].translation.vector,
        &Vec3::new(1.0, 0.0, 0.0),
        1e-12,
    );
}

#[test]
fn planar_joint_q_order_is_tx_ty_rz() {
    let m = serial(vec![joint(Planar, [0.0; 3], NO_RPY, Z)]);
    assert_eq!(m.layout().nq(), 3);
    let p = m.forward(&[0.5, -0.2, 0.3]).expect("fk")[1];
    assert_iso_close(
        &p,
        &Iso3::from_parts(Vec3::new(0.5, -0.2, 0.0).into(), rot_z(0.3)),
        1e-12,
    );
    let axis = m.joint_axes(&[0.5, -0.2, 0.3]).expect("axes")[0].expect("axis");
    assert_point_close(&axis.point, &Point3::new(0.5, -0.2, 0.0), 1e-12);
}

#[test]
fn planar_basis_follows_mujoco_for_other_normals() {
    // Normal +X: minimal rotation z→x is Ry(90°), so tx ↦ -Z, ty ↦ +Y.
    let m = serial(vec![joint(Planar, [0.0; 3], NO_RPY, [2.0, 0.0, 0.0])]);
    let p = m.forward(&[1.0, 2.0, 0.0]).expect("fk")[1];
    assert_vec_close(&p.translation.vector, &Vec3::new(0.0, 2.0, -1.0), 1e-12);
    // Normal -Z: rotation π about X, so ty ↦ -Y, and rz turns about -Z.
    let m = serial(vec![joint(Planar, [0.0; 3], NO_RPY, [0.0, 0.0, -1.0])]);
    let p = m.forward(&[1.0, 2.0, 0.5]).expect("fk")[1];
    assert_iso_close(
        &p,
        &Iso3::from_parts(Vec3::new(1.0, -2.0, 0.0).into(), rot_z(-0.5)),
        1e-12,
    );
}

#[test]
fn floating_joint_takes_xyz_and_wxyz() {
    let m = serial(vec![
        joint(Floating, [0.0, 0.0, 1.0], NO_RPY, [0.0; 3]),
        joint(Revolute, [1.0, 0.0, 0.0], NO_RPY, Z),
    ]);
    assert_eq!((m.layout().nq(), m.layout().nv()), (8, 7));
    assert_eq!(
        m.layout().neutral(),
        vec![0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0]
    );
    assert_eq!(m.layout().q_range(1), Ok(7..8));
    let a = 0.8_f64;
    let q = [
        1.0,
        2.0,
        3.0,
        (a / 2.0).cos() * 3.0,
        0.0,
        0.0,
        (a / 2.0).sin() * 3.0,
        0.0,
    ];
    let poses = m.forward(&q).expect("fk");
    assert_iso_close(
        &poses[1],
        &Iso3::from_parts(Vec3::new(1.0, 2.0, 4.0).into(), rot_z(a)),
        1e-12,
    );
    let bad = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    assert_eq!(m.forward(&bad), Err(KinError::ZeroQuaternion { joint: 0 }));
}

#[test]
fn zero_pose_and_free_functions() {
    let tree = KinTree {
        links: 3,
        joints: vec![
            joint(Fixed, [0.0, 0.0, 1.0], NO_RPY, Z).with_links(0, 1),
            joint(Revolute, [1.0, 0.0, 0.0], NO_RPY, Z).with_links(1, 2),
        ],
    };
    let poses = zero_pose(&tree).expect("zero pose");
    assert_vec_close(
        &poses[2].translation.vector,
        &Vec3::new(1.0, 0.0, 1.0),
        1e-12,
    );
    assert_eq!(
        forward(&tree, &[0.1, 0.2]),
        Err(KinError::WrongQLength {
            expected: 1,
            got: 2
        })
    );
    assert_eq!(
        forward(&tree, &[f64::NAN]),
        Err(KinError::NonFiniteQ { index: 0 })
    );
    assert_eq!(forward(&KinTree::default(), &[]), Ok(vec![]));
}

#[test]
fn q_layout_follows_declaration_order() {
    let m = serial(vec![
        joint(Planar, [0.0; 3], NO_RPY, Z),
        joint(Fixed, [0.0; 3], NO_RPY, Z),
        joint(Prismatic, [0.0; 3], NO_RPY, Z),
    ]);
    let l = m.layout();
    assert_eq!(
        (l.q_index(0), l.q_index(1), l.q_index(2)),
        (Ok(0), Ok(3), Ok(3))
    );
    assert_eq!(l.q_range(1), Ok(3..3));
    assert_eq!(
        l.q_index(7),
        Err(KinError::NoSuchJoint {
            joint: 7,
            joints: 3
        })
    );
}
