//! Coaxiality of lines.

use crate::kinematics::math::{Line, Point3, Vec3};
use crate::kinematics::{CoaxialTol, Sense, coaxial};

fn line(p: [f64; 3], d: [f64; 3]) -> Line {
    Line {
        point: Point3::from(p),
        dir: Vec3::from(d),
    }
}

const TOL: CoaxialTol = CoaxialTol {
    angle: 1e-6,
    distance: 1e-6,
};

#[test]
fn same_line_other_point() {
    let a = line([1.0, 2.0, 3.0], [0.0, 0.0, 1.0]);
    let b = line([1.0, 2.0, -7.0], [0.0, 0.0, 5.0]);
    assert_eq!(coaxial(&a, &b, &TOL), Some(Sense::Same));
}

#[test]
fn antiparallel_is_opposite() {
    let a = line([0.0, 0.0, 0.0], [1.0, 1.0, 0.0]);
    let b = line([2.0, 2.0, 0.0], [-1.0, -1.0, 0.0]);
    assert_eq!(coaxial(&a, &b, &TOL), Some(Sense::Opposite));
}

#[test]
fn parallel_offset_is_not_coaxial_unless_within_distance() {
    let a = line([0.0, 0.0, 0.0], [0.0, 0.0, 1.0]);
    let b = line([1e-3, 0.0, 0.0], [0.0, 0.0, 1.0]);
    assert_eq!(coaxial(&a, &b, &TOL), None);
    let loose = CoaxialTol {
        angle: 1e-6,
        distance: 2e-3,
    };
    assert_eq!(coaxial(&a, &b, &loose), Some(Sense::Same));
}

#[test]
fn skew_and_intersecting_are_not_coaxial() {
    let a = line([0.0, 0.0, 0.0], [1.0, 0.0, 0.0]);
    let skew = line([0.0, 0.0, 1.0], [0.0, 1.0, 0.0]);
    let crossing = line([0.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
    assert_eq!(coaxial(&a, &skew, &TOL), None);
    assert_eq!(coaxial(&a, &crossing, &TOL), None);
}

#[test]
fn small_angle_within_and_beyond_tolerance() {
    let a = line([0.0, 0.0, 0.0], [0.0, 0.0, 1.0]);
    let tilted = |t: f64| line([0.0, 0.0, 0.0], [t.sin(), 0.0, t.cos()]);
    assert_eq!(coaxial(&a, &tilted(1e-8), &TOL), Some(Sense::Same));
    assert_eq!(coaxial(&a, &tilted(1e-3), &TOL), None);
    assert_eq!(
        coaxial(&a, &tilted(std::f64::consts::PI - 1e-8), &TOL),
        Some(Sense::Opposite)
    );
}

#[test]
fn degenerate_lines_are_never_coaxial() {
    let a = line([0.0, 0.0, 0.0], [0.0, 0.0, 1.0]);
    assert_eq!(coaxial(&a, &line([0.0; 3], [0.0; 3]), &TOL), None);
    assert_eq!(
        coaxial(&a, &line([f64::NAN, 0.0, 0.0], [0.0, 0.0, 1.0]), &TOL),
        None
    );
    assert_eq!(
        coaxial(&a, &line([0.0; 3], [f64::NAN, 0.0, 1.0]), &TOL),
        None
    );
}
