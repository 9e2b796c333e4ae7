//! Recognises the standard ros2_control transmissions in a joint→actuator
//! matrix (`x_a = M x_j`, formats.md §3.7).
//!
//! - Simple (1×1): `M = [n]`.
//! - Differential (2×2): `M = [[ar1·jr1, ar1·jr2], [ar2·jr1, −ar2·jr2]]`,
//!   i.e. no zero entry and `m00·m11 + m01·m10 = 0`.
//! - FourBar (2×2): `M = [[ar1·jr1, 0], [ar2, ar2·jr2]]`, i.e. exactly one
//!   zero entry once actuators and joints are put in the right order.
//!
//! The loaders take actuators and joints in document order, so a form may
//! list them in any order; the recognised order is returned.
#![allow(
    clippy::indexing_slicing,
    reason = "2×2 blocks (checked by shape before recognition) indexed by permutations of 0..2"
)]

use nalgebra::DMatrix;

/// Relative tolerance of the form tests.
const TOL: f64 = 1e-9;

/// A recognised form with its parameters (offsets are 0: the extension
/// measures every position from the zero configuration).
#[derive(Debug, Clone, PartialEq)]
pub enum Form {
    /// `x_a = n·x_j`.
    Simple { reduction: f64 },
    /// Actuator order, joint order (indices into the block), reductions.
    Differential {
        actuators: [usize; 2],
        joints: [usize; 2],
        ar: [f64; 2],
        jr: [f64; 2],
    },
    /// Same fields, FourBar form.
    FourBar {
        actuators: [usize; 2],
        joints: [usize; 2],
        ar: [f64; 2],
        jr: [f64; 2],
    },
    /// Anything else: the whole matrix (`capstan/CoupledTransmission`).
    General,
}

impl Form {
    /// The ros2_control / ROS 1 plugin name.
    pub fn plugin(&self) -> &'static str {
        match self {
            Form::Simple { .. } => "transmission_interface/SimpleTransmission",
            Form::Differential { .. } => "transmission_interface/DifferentialTransmission",
            Form::FourBar { .. } => "transmission_interface/FourBarLinkageTransmission",
            Form::General => GENERAL_PLUGIN,
        }
    }
}

/// The plugin name of the general form (docs/urdf-output.md).
pub const GENERAL_PLUGIN: &str = "capstan/CoupledTransmission";

fn small(x: f64, scale: f64) -> bool {
    x.abs() <= TOL * scale
}

/// The form of `m` (rows actuators, columns joints).
pub fn recognize(m: &DMatrix<f64>) -> Form {
    let scale = m.iter().fold(0.0f64, |s, x| s.max(x.abs()));
    if !scale.is_finite() || scale == 0.0 {
        return Form::General;
    }
    match (m.nrows(), m.ncols()) {
        (1, 1) => Form::Simple {
            reduction: m[(0, 0)],
        },
        (2, 2) => two_by_two(m, scale),
        _ => Form::General,
    }
}

fn two_by_two(m: &DMatrix<f64>, scale: f64) -> Form {
    let e = |i: usize, j: usize| m[(i, j)];
    let zeros = m.iter().filter(|x| small(**x, scale)).count();
    if zeros == 0 && small(e(0, 0) * e(1, 1) + e(0, 1) * e(1, 0), scale * scale) {
        // jr1 = 1: ar1 = m00, jr2 = m01/m00, ar2 = m10.
        return Form::Differential {
            actuators: [0, 1],
            joints: [0, 1],
            ar: [e(0, 0), e(1, 0)],
            jr: [1.0, e(0, 1) / e(0, 0)],
        };
    }
    if zeros != 1 {
        return Form::General;
    }
    // Put the zero at (0, 1): rows `ra`, columns `cj`.
    let (ra, cj) = if small(e(0, 1), scale) {
        ([0, 1], [0, 1])
    } else if small(e(1, 0), scale) {
        ([1, 0], [1, 0])
    } else if small(e(0, 0), scale) {
        ([0, 1], [1, 0])
    } else {
        ([1, 0], [0, 1])
    };
    let p = |i: usize, j: usize| m[(ra[i], cj[j])];
    // jr1 = 1: ar1 = p00, ar2 = p10, jr2 = p11 / p10.
    Form::FourBar {
        actuators: ra,
        joints: cj,
        ar: [p(0, 0), p(1, 0)],
        jr: [1.0, p(1, 1) / p(1, 0)],
    }
}

/// The joint→actuator matrix of a form (in the form's own order), to check
/// a recognition or compare a declared transmission.
pub fn form_matrix(ar: [f64; 2], jr: [f64; 2], differential: bool) -> DMatrix<f64> {
    if differential {
        DMatrix::from_row_slice(
            2,
            2,
            &[ar[0] * jr[0], ar[0] * jr[1], ar[1] * jr[0], -ar[1] * jr[1]],
        )
    } else {
        DMatrix::from_row_slice(2, 2, &[ar[0] * jr[0], 0.0, ar[1], ar[1] * jr[1]])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check(m: DMatrix<f64>) {
        let (a, j, ar, jr, diff) = match recognize(&m) {
            Form::Differential {
                actuators,
                joints,
                ar,
                jr,
            } => (actuators, joints, ar, jr, true),
            Form::FourBar {
                actuators,
                joints,
                ar,
                jr,
            } => (actuators, joints, ar, jr, false),
            f => panic!("not recognised: {f:?}"),
        };
        let f = form_matrix(ar, jr, diff);
        for r in 0..2 {
            for c in 0..2 {
                assert!((f[(r, c)] - m[(a[r], j[c])]).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn differential_and_fourbar_in_any_order() {
        check(form_matrix([50.0, 30.0], [2.0, 0.5], true));
        check(form_matrix([-4.0, 3.0], [1.5, -2.0], true));
        for (r, c) in [(0, 1), (1, 0), (0, 0), (1, 1)] {
            let mut m = DMatrix::from_row_slice(2, 2, &[2.0, 3.0, 5.0, 7.0]);
            m[(r, c)] = 0.0;
            check(m);
        }
    }

    #[test]
    fn others_are_general() {
        let m = DMatrix::from_row_slice(2, 2, &[1.0, 1.0, 1.0, 2.0]);
        assert_eq!(recognize(&m), Form::General);
        assert_eq!(recognize(&DMatrix::zeros(2, 2)), Form::General);
        assert_eq!(recognize(&DMatrix::from_element(3, 3, 1.0)), Form::General);
    }
}
