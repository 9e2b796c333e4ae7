#![allow(
    clippy::indexing_slicing,
    reason = "fixed-size 3×3 matrices and 3-vectors indexed by constants in 0..3"
)]
use crate::diag::Diagnostic;
use crate::lint::{LintContext, codes, declare_rule};
use crate::model::Inertia;
use nalgebra::{Matrix3, SymmetricEigen};

declare_rule! {
    /// An inertia tensor is not physically possible.
    ///
    /// ## What it checks
    /// The inertia matrix must be positive definite, and its principal
    /// moments must satisfy the triangle inequality A + B ≥ C (for every
    /// order), within a relative tolerance of 1e-9 of the largest moment.
    /// An all-zero tensor is treated as absent, as MuJoCo does.
    ///
    /// ## Why
    /// No rigid body has such an inertia. MuJoCo refuses the model
    /// ("inertia must satisfy A + B >= C; use 'balanceinertia' to fix"),
    /// and other simulators go unstable.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="a">
    ///     <inertial>
    ///       <mass value="1"/>
    ///       <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.5"/>
    ///     </inertial>
    ///   </link>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Recompute the inertia from the CAD model; `capstan convert --to mjcf
    /// --fix-inertia` repairs it for simulation.
    ///
    /// ## check_urdf
    /// Accepts the file (urdfdom does not check physics).
    pub static RULE = {
        code: codes::INVALID_INERTIA,
        name: "invalid-inertia",
        severity: Error,
        check_urdf: Accepts,
        check: Some(check),
    }
}

/// Why an inertia is impossible, or `None` when it is fine.
pub fn inertia_problem(i: &Inertia) -> Option<String> {
    let m = i.matrix();
    if m.iter().flatten().all(|&v| v == 0.0) {
        return None;
    }
    let mat = Matrix3::from_fn(|r, c| m[r][c]);
    let eig = SymmetricEigen::new(mat).eigenvalues;
    let mut p = [eig[0], eig[1], eig[2]];
    p.sort_by(f64::total_cmp);
    let scale = p[2].abs().max(f64::MIN_POSITIVE);
    let tol = 1e-9 * scale;
    if p[0] <= tol {
        return Some(format!(
            "not positive definite: principal moments {}, {}, {}",
            fmt(p[0]),
            fmt(p[1]),
            fmt(p[2])
        ));
    }
    if p[0] + p[1] < p[2] - tol {
        return Some(format!(
            "principal moments {}, {}, {} violate the triangle inequality ({} + {} < {})",
            fmt(p[0]),
            fmt(p[1]),
            fmt(p[2]),
            fmt(p[0]),
            fmt(p[1]),
            fmt(p[2])
        ));
    }
    None
}

fn fmt(v: f64) -> String {
    format!("{v:.6e}")
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    for l in cx.robot.links.values() {
        let Some(i) = l.inertial.as_ref().and_then(|i| i.inertia.as_ref()) else {
            continue;
        };
        if let Some(why) = inertia_problem(i) {
            out.push(
                Diagnostic::error(
                    codes::INVALID_INERTIA,
                    format!("link `{}`: inertia {why}", l.name.value),
                )
                .at(i.span)
                .help("recompute it from the geometry; MuJoCo refuses such a body"),
            );
        }
    }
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
        assert!(inertia_problem(&inertia([1.0, 0.0, 0.0, 1.0, 0.0, 1.0])).is_none());
        assert!(inertia_problem(&inertia([0.0; 6])).is_none());
        // a thin rod: A + B = C exactly is allowed
        assert!(inertia_problem(&inertia([0.5, 0.0, 0.0, 0.5, 0.0, 1.0])).is_none());
        assert!(
            inertia_problem(&inertia([0.1, 0.0, 0.0, 0.1, 0.0, 0.5]))
                .unwrap()
                .contains("triangle")
        );
        assert!(
            inertia_problem(&inertia([-1.0, 0.0, 0.0, 1.0, 0.0, 1.0]))
                .unwrap()
                .contains("definite")
        );
        // off-diagonal terms that make it indefinite
        assert!(inertia_problem(&inertia([1.0, 2.0, 0.0, 1.0, 0.0, 1.0])).is_some());
    }
}
