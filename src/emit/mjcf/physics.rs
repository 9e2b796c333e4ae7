//! Mass and inertia as MJCF `<inertial>` gets them, the checks MuJoCo's
//! compiler makes, and the `--fix-inertia` repair rule (docs/mjcf.md).
#![allow(
    clippy::indexing_slicing,
    reason = "fixed-size 3×3 matrices and 3-vectors indexed by constants in 0..3"
)]

use super::tree::BodyTree;
use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::kinematics::math::{Mat3, rpy_to_quat};
use crate::model::{Handle, Link, Robot};
use nalgebra::SymmetricEigen;

/// MuJoCo's `mjMINVAL`: masses and inertias of moving bodies must exceed it.
pub const MJ_MINVAL: f64 = crate::model::MIN_MASS;
/// Mass given to a massless moving body by `--fix-inertia` (kg).
pub const FIX_MASS: f64 = 1e-3;
/// Principal moment given to a moving body without inertia (kg·m²).
pub const FIX_INERTIA: f64 = 1e-6;
/// Smallest principal moment kept, relative to the largest.
pub const FIX_FLOOR_REL: f64 = 1e-6;
/// Margin by which a repaired tensor satisfies A + B ≥ C, relative to C.
pub const FIX_MARGIN_REL: f64 = 1e-9;

/// What one link's `<inertial>` says, in the body (link) frame.
#[derive(Debug, Clone, PartialEq)]
pub struct BodyInertial {
    /// Centre of mass in the link frame.
    pub pos: [f64; 3],
    pub mass: f64,
    /// Inertia about the centre of mass, axes of the link frame.
    pub inertia: Mat3,
}

impl BodyInertial {
    /// Whether the tensor is positive definite with every principal
    /// moment above `mjMINVAL`.
    fn has_inertia(&self) -> bool {
        principal(&self.inertia).0.iter().all(|&p| p > MJ_MINVAL)
    }
}

/// Eigenvalues (ascending) and matching eigenvectors (columns).
fn principal(m: &Mat3) -> ([f64; 3], Mat3) {
    let e = SymmetricEigen::new(*m);
    let mut idx = [0usize, 1, 2];
    idx.sort_by(|&a, &b| e.eigenvalues[a].total_cmp(&e.eigenvalues[b]));
    let vals = idx.map(|i| e.eigenvalues[i]);
    let vecs = Mat3::from_columns(&idx.map(|i| e.eigenvectors.column(i).into_owned()));
    (vals, vecs)
}

/// The link's inertial in its own frame (`None`: no `<inertial>`).
pub fn body_inertial(link: &Link) -> Option<BodyInertial> {
    let i = link.inertial.as_ref()?;
    let r = rpy_to_quat(i.origin.rpy).to_rotation_matrix();
    let local = i
        .inertia
        .as_ref()
        .map_or(Mat3::zeros(), |t| Mat3::from_fn(|a, b| t.matrix()[a][b]));
    Some(BodyInertial {
        pos: i.origin.xyz,
        mass: i.mass.as_ref().map_or(0.0, |m| m.value),
        inertia: r.matrix() * local * r.matrix().transpose(),
    })
}

/// Principal moments repaired by the documented rule: floor at
/// `FIX_FLOOR_REL` of the largest (or `FIX_INERTIA` when none is
/// positive), then raise the two smaller ones equally until A + B ≥ C.
pub fn repair_moments(p: [f64; 3]) -> [f64; 3] {
    let [mut a, mut b, c] = p;
    if c <= MJ_MINVAL {
        return [FIX_INERTIA; 3];
    }
    let floor = (FIX_FLOOR_REL * c).max(MJ_MINVAL * 1e3);
    a = a.max(floor);
    b = b.max(floor);
    if a + b < c {
        let lift = (c - a - b) / 2.0 + FIX_MARGIN_REL * c;
        a += lift;
        b += lift;
    }
    [a, b, c]
}

/// The tensor with repaired principal moments, same principal axes.
pub fn repair_tensor(m: &Mat3) -> Mat3 {
    let (vals, vecs) = principal(m);
    let fixed = repair_moments(vals);
    vecs * Mat3::from_diagonal(&fixed.into()) * vecs.transpose()
}

/// The inertials to write, per link (arena index), after the checks and,
/// with `fix`, the repairs. Errors name what MuJoCo would refuse.
pub struct Physics {
    pub bodies: Vec<Option<BodyInertial>>,
    pub diags: Vec<Diagnostic>,
    pub errors: bool,
}

/// Checks (and with `fix` repairs) every link's inertial and every moving
/// weld group's total mass and inertia.
pub fn physics(robot: &Robot, tree: &BodyTree, floating_base: bool, fix: bool) -> Physics {
    let mut out = Physics {
        bodies: robot.links.values().map(body_inertial).collect(),
        diags: Vec::new(),
        errors: false,
    };
    for (h, link) in robot.links.iter() {
        check_tensor(&mut out, h, link, fix);
        if fix {
            clamp_negative_mass(&mut out, h, link);
        }
    }
    for group in tree.weld_groups(robot, floating_base) {
        check_group(&mut out, robot, &group, fix);
    }
    out
}

fn check_tensor(out: &mut Physics, h: Handle<Link>, link: &Link, fix: bool) {
    let Some(t) = link.inertial.as_ref().and_then(|i| i.inertia.as_ref()) else {
        return;
    };
    let Some(why) = t.problem() else {
        return;
    };
    let Some(Some(b)) = out.bodies.get_mut(h.index()) else {
        return;
    };
    if fix {
        b.inertia = repair_tensor(&b.inertia);
        let p = principal(&b.inertia).0;
        out.diags.push(
            Diagnostic::new(
                codes::MJCF_INERTIA_FIXED,
                format!(
                    "link `{}`: inertia {why}; repaired to principal moments {:e}, {:e}, {:e}",
                    link.name.value, p[0], p[1], p[2]
                ),
            )
            .at(t.span),
        );
    } else {
        // U024 already reports it; the writer only refuses.
        out.errors = true;
    }
}

/// `--fix-inertia`: a negative mass becomes 0 (then the massless rule
/// applies if the body moves).
fn clamp_negative_mass(out: &mut Physics, h: Handle<Link>, link: &Link) {
    let Some(Some(b)) = out.bodies.get_mut(h.index()) else {
        return;
    };
    if b.mass < 0.0 {
        out.diags.push(
            Diagnostic::new(
                codes::MJCF_MASS_FIXED,
                format!(
                    "link `{}`: negative mass {} set to 0",
                    link.name.value, b.mass
                ),
            )
            .at_opt(link.inertial.as_ref().and_then(|i| i.mass_span)),
        );
        b.mass = 0.0;
    }
}

fn check_group(out: &mut Physics, robot: &Robot, group: &[Handle<Link>], fix: bool) {
    let Some(&head) = group.first() else { return };
    let mut mass = 0.0;
    let mut inertia = false;
    for &l in group {
        if let Some(Some(b)) = out.bodies.get(l.index()) {
            mass += b.mass.max(0.0);
            inertia |= b.has_inertia();
        }
    }
    let has_negative = group
        .iter()
        .any(|l| matches!(out.bodies.get(l.index()), Some(Some(b)) if b.mass < 0.0));
    if mass > MJ_MINVAL && inertia && !has_negative {
        return;
    }
    let name = robot.link_name(head).to_string();
    let span = robot.links.get(head).map(|l| l.name.span);
    if !fix {
        out.errors = true;
        if mass > MJ_MINVAL && !has_negative {
            // U025 covers the massless case; this one lint does not see.
            out.diags.push(
                Diagnostic::new(
                    codes::MJCF_NO_INERTIA,
                    format!(
                        "link `{name}` moves but has no rotational inertia (nor do the links fixed to it); MuJoCo refuses it"
                    ),
                )
                .at_opt(span)
                .help("give it an inertia, or pass --fix-inertia"),
            );
        }
        return;
    }
    for &l in group {
        if let Some(Some(b)) = out.bodies.get_mut(l.index()) {
            b.mass = b.mass.max(0.0);
        }
    }
    let slot = out.bodies.get_mut(head.index());
    let Some(slot) = slot else { return };
    let body = slot.get_or_insert(BodyInertial {
        pos: [0.0; 3],
        mass: 0.0,
        inertia: Mat3::zeros(),
    });
    if mass <= MJ_MINVAL {
        body.mass = FIX_MASS;
    }
    if !inertia {
        body.inertia = repair_tensor(&body.inertia);
        if !body.has_inertia() {
            body.inertia = Mat3::from_diagonal_element(FIX_INERTIA);
        }
    }
    out.diags.push(
        Diagnostic::new(
            codes::MJCF_MASS_FIXED,
            format!(
                "link `{name}` moves but has no {} (nor do the links fixed to it); given mass {} kg and principal moments ≥ {:e} kg·m²",
                if mass <= MJ_MINVAL { "mass" } else { "rotational inertia" },
                body.mass,
                principal(&body.inertia).0[0]
            ),
        )
        .at_opt(span),
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn repair_rules() {
        assert_eq!(repair_moments([0.0, 0.0, 0.0]), [FIX_INERTIA; 3]);
        let [a, b, c] = repair_moments([0.1, 0.1, 0.5]);
        assert!(a + b >= c && c == 0.5);
        let [a, _, c] = repair_moments([-1.0, 2.0, 2.0]);
        assert!(a > 0.0 && a <= 2.0 && c == 2.0);
        // a valid one is kept
        assert_eq!(repair_moments([1.0, 2.0, 2.5]), [1.0, 2.0, 2.5]);
    }

    #[test]
    fn repaired_tensor_is_valid() {
        let m = Mat3::new(1.0, 2.0, 0.0, 2.0, 1.0, 0.0, 0.0, 0.0, 1.0);
        let (p, _) = principal(&repair_tensor(&m));
        assert!(p[0] > 0.0 && p[0] + p[1] >= p[2] * (1.0 - 1e-12));
    }
}
