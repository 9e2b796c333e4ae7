//! rpy conventions and Line helpers.

use std::f64::consts::FRAC_PI_2;

use super::assert_mat_close;
use crate::kinematics::math::{Line, Mat3, Point3, UnitQuat, Vec3, quat_to_rpy, rpy_to_quat, z_to};

fn mat(q: &UnitQuat) -> Mat3 {
    *q.to_rotation_matrix().matrix()
}

#[test]
fn single_axis_rotations_match_hand_matrices() {
    let rx = Mat3::new(1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0);
    let ry = Mat3::new(0.0, 0.0, 1.0, 0.0, 1.0, 0.0, -1.0, 0.0, 0.0);
    let rz = Mat3::new(0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0);
    assert_mat_close(&mat(&rpy_to_quat([FRAC_PI_2, 0.0, 0.0])), &rx, 1e-12);
    assert_mat_close(&mat(&rpy_to_quat([0.0, FRAC_PI_2, 0.0])), &ry, 1e-12);
    assert_mat_close(&mat(&rpy_to_quat([0.0, 0.0, FRAC_PI_2])), &rz, 1e-12);
}

#[test]
fn roll_then_pitch_is_fixed_axis_order() {
    // R = Ry(90°)·Rx(90°), computed by hand.
    let expected = Mat3::new(0.0, 1.0, 0.0, 0.0, 0.0, -1.0, -1.0, 0.0, 0.0);
    assert_mat_close(
        &mat(&rpy_to_quat([FRAC_PI_2, FRAC_PI_2, 0.0])),
        &expected,
        1e-12,
    );
}

#[test]
fn general_rpy_matches_closed_form() {
    let (r, p, y) = (0.3_f64, -0.7_f64, 2.1_f64);
    let (sr, cr, sp, cp, sy, cy) = (r.sin(), r.cos(), p.sin(), p.cos(), y.sin(), y.cos());
    #[rustfmt::skip]
    let expected = Mat3::new(
        cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
        sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
        -sp,     cp * sr,                cp * cr,
    );
    assert_mat_close(&mat(&rpy_to_quat([r, p, y])), &expected, 1e-12);
}

#[test]
fn rpy_round_trips() {
    for rpy in [
        [0.3, -0.7, 2.1],
        [-3.0, 1.2, -0.1],
        [0.0, 0.0, 0.0],
        [1.0, -1.5, 3.0],
    ] {
        let back = quat_to_rpy(&rpy_to_quat(rpy));
        for (a, b) in rpy.iter().zip(back) {
            assert!((a - b).abs() < 1e-9, "{rpy:?} -> {back:?}");
        }
    }
}

#[test]
fn rpy_at_gimbal_lock_reproduces_rotation() {
    let q = rpy_to_quat([0.4, FRAC_PI_2, -0.9]);
    let back = rpy_to_quat(quat_to_rpy(&q));
    assert_mat_close(&mat(&q), &mat(&back), 1e-9);
}

#[test]
fn z_to_matches_mujoco_frame() {
    for n in [
        Vec3::z(),
        -Vec3::z(),
        Vec3::x(),
        Vec3::new(1.0, 2.0, -3.0).normalize(),
    ] {
        let r = z_to(&n);
        assert!((r * Vec3::z() - n).norm() < 1e-12);
    }
    // -Z: rotation of π about +X.
    let r = z_to(&-Vec3::z());
    assert!((r * Vec3::y() + Vec3::y()).norm() < 1e-12);
}

#[test]
fn line_rejects_zero_and_projects() {
    assert!(Line::new(Point3::origin(), Vec3::zeros()).is_none());
    assert!(Line::new(Point3::new(f64::NAN, 0.0, 0.0), Vec3::x()).is_none());
    let l = Line::new(Point3::new(0.0, 1.0, 0.0), Vec3::new(2.0, 0.0, 0.0)).expect("line");
    assert!((l.dir.norm() - 1.0).abs() < 1e-15);
    assert!((l.distance_to_point(&Point3::new(5.0, 4.0, 0.0)) - 3.0).abs() < 1e-12);
}
