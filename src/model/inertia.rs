//! Whether an inertia tensor is physically possible: the check the linter
//! (U024) and the MJCF writer (its `--fix-inertia` repair) share.

#![allow(
    clippy::indexing_slicing,
    reason = "fixed-size 3×3 matrices and 3-vectors indexed by constants in 0..3"
)]

/// The smallest mass or inertia a simulator integrates: MuJoCo's `mjMINVAL`
/// (its compiler refuses "mass and inertia of moving bodies must be larger
/// than mjMINVAL"). Lint (U025) and the MJCF writer judge a mass by it alike.
pub const MIN_MASS: f64 = 1e-15;

use super::Inertia;
use nalgebra::{Matrix3, SymmetricEigen};

impl Inertia {
    /// Why the tensor is physically impossible (not positive definite, or
    /// principal moments that violate A + B ≥ C), within a relative
    /// tolerance of 1e-9 of the largest moment; `None` when it is possible.
    /// An all-zero tensor is treated as absent, as MuJoCo does.
    pub fn problem(&self) -> Option<String> {
        let m = self.matrix();
        if m.iter().flatten().all(|&v| v == 0.0) {
            return None;
        }
        let mat = Matrix3::from_fn(|r, c| m[r][c]);
        let eig = SymmetricEigen::new(mat).eigenvalues;
        let mut p = [eig[0], eig[1], eig[2]];
        p.sort_by(f64::total_cmp);
        let scale = p[2].abs().max(f64::MIN_POSITIVE);
        let tol = 1e-9 * scale;
        if p[0] > tol && p[0] + p[1] >= p[2] - tol {
            // Possible: no message, so no moments formatted (three
            // `{:e}` strings per link were 4% of converting 20,000 links).
            return None;
        }
        let [a, b, c] = p.map(fmt);
        if p[0] <= tol {
            return Some(format!(
                "not positive definite: principal moments {a}, {b}, {c}"
            ));
        }
        if p[0] + p[1] < p[2] - tol {
            return Some(format!(
                "principal moments {a}, {b}, {c} violate the triangle inequality ({a} + {b} < {c})"
            ));
        }
        None
    }
}

fn fmt(v: f64) -> String {
    format!("{v:.6e}")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn inertia(v: [f64; 6]) -> Inertia {
        Inertia {
            span: Default::default(),
            ixx: v[0],
            ixy: v[1],
            ixz: v[2],
            iyy: v[3],
            iyz: v[4],
            izz: v[5],
        }
    }

    #[test]
    fn classifies() {
        assert!(inertia([1.0, 0.0, 0.0, 1.0, 0.0, 1.0]).problem().is_none());
        assert!(inertia([0.0; 6]).problem().is_none());
        // a thin rod: A + B = C exactly is allowed
        assert!(inertia([0.5, 0.0, 0.0, 0.5, 0.0, 1.0]).problem().is_none());
        let why = inertia([0.1, 0.0, 0.0, 0.1, 0.0, 0.5]).problem().unwrap();
        assert!(why.contains("triangle"), "{why}");
        let why = inertia([-1.0, 0.0, 0.0, 1.0, 0.0, 1.0]).problem().unwrap();
        assert!(why.contains("definite"), "{why}");
        // off-diagonal terms that make it indefinite
        assert!(inertia([1.0, 2.0, 0.0, 1.0, 0.0, 1.0]).problem().is_some());
    }
}
