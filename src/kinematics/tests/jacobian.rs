//! Point Jacobian against finite differences.

use std::f64::consts::FRAC_PI_2;

use super::{assert_vec_close, joint, serial};
use crate::kinematics::JointKind::{Continuous, Fixed, Floating, Planar, Prismatic, Revolute};
use crate::kinematics::math::{Point3, UnitQuat, Vec3};

#[test]
fn jacobian_matches_finite_differences() {
    let m = serial(vec![
        joint(Planar, [0.1, 0.0, 0.0], [0.2, 0.0, 0.0], [0.0, 0.0, 1.0]),
        joint(
            Revolute,
            [0.0, 0.0, 0.3],
            [-FRAC_PI_2, 0.0, 0.0],
            [0.0, 0.0, 1.0],
        ),
        joint(
            Prismatic,
            [0.0, -0.5, 0.0],
            [0.0, 0.3, 0.0],
            [1.0, 1.0, 0.0],
        ),
        joint(
            Continuous,
            [0.2, 0.0, 0.1],
            [0.0, 0.0, 0.7],
            [0.0, 1.0, 1.0],
        ),
        joint(Fixed, [0.0, 0.0, 0.25], [0.0; 3], [1.0, 0.0, 0.0]),
    ]);
    let q = [0.3, -0.2, 0.4, 0.7, 0.15, -1.1];
    let point = Point3::new(0.05, -0.02, 0.1);
    let jac = m.point_jacobian(&q, 5, &point).expect("jacobian");
    let eps = 1e-6;
    for k in 0..q.len() {
        let (mut lo, mut hi) = (q, q);
        lo[k] -= eps;
        hi[k] += eps;
        let (a, b) = (
            m.forward(&lo).expect("fk")[5],
            m.forward(&hi).expect("fk")[5],
        );
        let dp = (b * point - a * point) / (2.0 * eps);
        let dr = (b.rotation * a.rotation.inverse()).scaled_axis() / (2.0 * eps);
        assert_vec_close(&jac.fixed_view::<3, 1>(0, k).into_owned(), &dp, 1e-6);
        assert_vec_close(&jac.fixed_view::<3, 1>(3, k).into_owned(), &dr, 1e-6);
    }
}

#[test]
fn floating_columns_are_world_linear_and_body_angular() {
    let m = serial(vec![joint(Floating, [0.0; 3], [0.0; 3], [0.0; 3])]);
    let rot = UnitQuat::from_axis_angle(&Vec3::z_axis(), FRAC_PI_2);
    let q = [1.0, 2.0, 3.0, rot.w, rot.i, rot.j, rot.k];
    let jac = m
        .point_jacobian(&q, 1, &Point3::new(1.0, 0.0, 0.0))
        .expect("jacobian");
    assert_eq!(jac.ncols(), 6);
    // Linear dofs move the point one-for-one in world axes.
    assert_vec_close(
        &jac.fixed_view::<3, 1>(0, 0).into_owned(),
        &Vec3::x(),
        1e-12,
    );
    // Body x is world y; the point sits at body x, so spinning about body z
    // (world z) moves it along world -x.
    assert_vec_close(
        &jac.fixed_view::<3, 1>(3, 3).into_owned(),
        &Vec3::y(),
        1e-12,
    );
    assert_vec_close(
        &jac.fixed_view::<3, 1>(0, 5).into_owned(),
        &-Vec3::x(),
        1e-12,
    );
}
