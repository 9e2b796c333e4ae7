//! Tests of the kinematics module.

mod coaxial;
mod deep;
mod dh;
mod fk;
mod jacobian;
mod math;
mod topology;

use super::math::{Iso3, Mat3, Point3, Vec3};
use super::{JointKind, KinJoint, KinModel, KinTree};

/// A serial chain: joint i connects link i to link i+1.
fn serial(joints: Vec<KinJoint>) -> KinModel {
    KinModel::new(serial_tree(joints)).expect("valid serial chain")
}

fn serial_tree(joints: Vec<KinJoint>) -> KinTree {
    let joints: Vec<KinJoint> = joints
        .into_iter()
        .enumerate()
        .map(|(i, mut j)| {
            j.parent = i;
            j.child = i + 1;
            j
        })
        .collect();
    KinTree {
        links: joints.len() + 1,
        joints,
    }
}

/// A joint of the given kind; parent/child are set by `serial`.
fn joint(kind: JointKind, xyz: [f64; 3], rpy: [f64; 3], axis: [f64; 3]) -> KinJoint {
    KinJoint::new("j", 0, 0, kind)
        .with_origin(xyz, rpy)
        .with_axis(axis)
}

fn assert_mat_close(a: &Mat3, b: &Mat3, tol: f64) {
    assert!((a - b).abs().max() < tol, "matrices differ:\n{a}\n{b}");
}

fn assert_vec_close(a: &Vec3, b: &Vec3, tol: f64) {
    assert!((a - b).norm() < tol, "vectors differ: {a:?} vs {b:?}");
}

fn assert_point_close(a: &Point3, b: &Point3, tol: f64) {
    assert_vec_close(&a.coords, &b.coords, tol);
}

fn assert_iso_close(a: &Iso3, b: &Iso3, tol: f64) {
    assert_vec_close(&a.translation.vector, &b.translation.vector, tol);
    assert_mat_close(
        a.rotation.to_rotation_matrix().matrix(),
        b.rotation.to_rotation_matrix().matrix(),
        tol,
    );
}
