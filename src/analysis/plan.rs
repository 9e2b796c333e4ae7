//! What the extension compiles to: mimic joints from the passive
//! constraints, and transmission blocks from the inputs.
//!
//! With `C θ = 0` in reduced row echelon form, each pivot joint is a
//! follower: `θ_p = −Σ_k C_pk θ_k` over the free (non-pivot) joints. A row
//! with one other joint is a `<mimic>`; the free joints are the
//! transmission joints, and `x_a = D · A_rot · N · θ_free` (D: actuator
//! reductions, N: free → all joints) is split into independent blocks.
#![allow(
    clippy::indexing_slicing,
    reason = "matrix entries are read inside loops over the matrices' own shapes (the coupling from a finished analysis)"
)]

use super::recognize::{Form, recognize};
use super::{Analysed as Report, Complete};
use crate::coupling::{Coupling, InputKind};
use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::model::{ExtElement, Handle, Joint, Robot};
use nalgebra::DMatrix;

/// Entries below this (relative to the row's largest) are zero.
const EPS: f64 = 1e-12;

/// `<mimic joint=leader multiplier/>` on `follower`.
#[derive(Debug, Clone, PartialEq)]
pub struct MimicPlan {
    pub follower: Handle<Joint>,
    pub leader: Handle<Joint>,
    pub multiplier: f64,
}

/// An actuator: a tendon's `<capstan:actuator>` or a drive.
#[derive(Debug, Clone, PartialEq)]
pub struct ActuatorPlan {
    pub name: String,
    /// Motor turns per turn of the input (1 for drives).
    pub reduction: f64,
    pub kind: InputKind,
    /// `max_tension` (open) or `max_torque` (endless), when given.
    pub limit: Option<f64>,
}

/// One transmission: actuators, joints and `x_a = matrix · x_j`.
#[derive(Debug, Clone, PartialEq)]
pub struct Block {
    pub name: String,
    pub actuators: Vec<usize>,
    pub joints: Vec<Handle<Joint>>,
    pub matrix: DMatrix<f64>,
    pub form: Form,
}

/// Everything to write.
#[derive(Debug, Clone, Default)]
pub struct Plan {
    pub mimics: Vec<MimicPlan>,
    pub actuators: Vec<ActuatorPlan>,
    pub blocks: Vec<Block>,
    pub diags: Vec<Diagnostic>,
}

/// The robot joint of θ column `k`.
/// Version 1.1: the motions the springs set (underactuation) couple joints
/// by no fixed ratio, so no `<mimic>` can be written for them: say so,
/// naming the joints of each motion (C006).
fn spring_set_motions(robot: &Robot, report: &Report, c: &Coupling, p: &mut Plan) {
    let Some(st) = report.statics() else { return };
    // With M of full rank the inputs set every motion (the spring set is
    // then only what open tendons cannot push): no coupling to say.
    if st.restraint.underactuation == 0 {
        return;
    }
    for x in &st.restraint.spring_set {
        let names: Vec<String> = x
            .iter()
            .enumerate()
            .filter(|(_, v)| v.abs() > EPS)
            .filter_map(|(k, _)| column_joint(report, c, k))
            .map(|h| format!("`{}`", robot.joint_name(h)))
            .collect();
        if names.len() < 2 {
            continue;
        }
        let msg = format!(
            "joints {} move together as the springs set them, not the inputs (underactuated): that is no fixed ratio, so no <mimic> is written; the controller parameters (`--to yaml`) carry G and H",
            names.join(", ")
        );
        p.diags
            .push(Diagnostic::new(codes::URDF_UNDERACTUATED_NOT_MIMIC, msg));
    }
}

fn column_joint(report: &Report, c: &Coupling, k: usize) -> Option<Handle<Joint>> {
    let idx = *c.joints.get(k)?;
    report.built.chain.joints.get(idx).copied()
}

/// Builds the plan of a complete analysis.
pub(super) fn plan(robot: &Robot, complete: Complete<'_>) -> Plan {
    let (report, c) = (complete.analysed(), complete.coupling());
    let mut p = Plan::default();
    let n = c.joints.len();
    let led = driven_lead(robot, report, c);
    let (cm, (pivots, rows)) = match led {
        Some((m, piv)) => {
            let rows = (0..piv.len()).collect();
            (std::borrow::Cow::Owned(m), (piv, rows))
        }
        None => (
            std::borrow::Cow::Borrowed(&c.constraints),
            pivots(&c.constraints),
        ),
    };
    let cm = cm.as_ref();
    mimics(robot, report, c, cm, (&pivots, &rows), &mut p);
    spring_set_motions(robot, report, c, &mut p);
    let free: Vec<usize> = (0..n).filter(|k| !pivots.contains(k)).collect();
    p.actuators = actuators(report, c);
    if p.actuators.len() != c.a_rot.nrows() {
        return p;
    }
    // D A_rot N with D = diag(reductions) and N the free map: D scales rows
    // (the same values as the product with the diagonal matrix), and without
    // constraints N is the identity, never built (n × n for a long chain).
    let mut eff = c.a_rot.clone();
    for (i, a) in p.actuators.iter().enumerate() {
        eff.row_mut(i).scale_mut(a.reduction);
    }
    if !pivots.is_empty() {
        eff = &eff * free_map(cm, &pivots, &free, n);
    }
    p.blocks = blocks(report, c, &free, &eff);
    p
}

/// Whether θ column `k`'s joint is driven: a `capstan:drive` acts on it
/// alone, or a transmission of the file names it.
fn driven(robot: &Robot, report: &Report, c: &Coupling, k: usize) -> bool {
    let by_drive =
        c.inputs.iter().enumerate().any(|(r, i)| {
            i.kind == InputKind::Drive && c.a_rot.get((r, k)).is_some_and(|&v| v != 0.0)
        });
    let Some(h) = column_joint(report, c, k) else {
        return by_drive;
    };
    let name = robot.joint_name(h);
    let named =
        |n: &Option<crate::model::Spanned<String>>| n.as_ref().is_some_and(|n| n.value == name);
    let ros1 = robot
        .transmissions
        .iter()
        .any(|t| t.joints.iter().any(|j| named(&j.name)));
    let ros2 = robot
        .ros2_control
        .iter()
        .flat_map(|rc| &rc.transmissions)
        .any(|t| t.joints.iter().any(|j| named(&j.name)));
    by_drive || ros1 || ros2
}

/// The constraints with driven joints as leaders: C's reduced row echelon
/// form taken with the driven columns last, so a passive coupling between
/// a driven joint and another makes the other the `<mimic>` follower and
/// the driven joint keeps its actuator; with the pivot (follower) column of
/// each row. `None` when no driven joint is a pivot of C (C is used as it
/// is).
fn driven_lead(robot: &Robot, report: &Report, c: &Coupling) -> Option<(DMatrix<f64>, Vec<usize>)> {
    let cm = &c.constraints;
    let is_driven: Vec<bool> = (0..cm.ncols())
        .map(|k| driven(robot, report, c, k))
        .collect();
    let (pivots, _) = pivots(cm);
    if !pivots
        .iter()
        .any(|&k| is_driven.get(k).copied().unwrap_or(false))
    {
        return None;
    }
    let mut order: Vec<usize> = (0..cm.ncols()).filter(|&k| !is_driven[k]).collect();
    order.extend((0..cm.ncols()).filter(|&k| is_driven[k]));
    let permuted = DMatrix::from_fn(cm.nrows(), cm.ncols(), |r, k| cm[(r, order[k])]);
    let r = crate::coupling::linalg::rref(&permuted);
    let mut out = DMatrix::zeros(r.rows.len(), cm.ncols());
    for (i, row) in r.rows.iter().enumerate() {
        for (k, &v) in row.iter().enumerate() {
            out[(i, order[k])] = v;
        }
    }
    let pivots = r.pivots.iter().map(|&k| order[k]).collect();
    Some((out, pivots))
}

/// Pivot column of each constraint row (its first nonzero entry).
fn pivots(cm: &DMatrix<f64>) -> (Vec<usize>, Vec<usize>) {
    let mut piv = Vec::new();
    let mut rows = Vec::new();
    for r in 0..cm.nrows() {
        let row = cm.row(r);
        let scale = row.iter().fold(0.0f64, |s, x| s.max(x.abs()));
        if let Some(k) = (0..cm.ncols()).find(|&k| row[k].abs() > EPS * scale) {
            piv.push(k);
            rows.push(r);
        }
    }
    (piv, rows)
}

/// N: columns of the free joints, pivot rows `−C_row` (RREF pivots are 1).
fn free_map(cm: &DMatrix<f64>, pivots: &[usize], free: &[usize], n: usize) -> DMatrix<f64> {
    let mut m = DMatrix::zeros(n, free.len());
    for (j, &f) in free.iter().enumerate() {
        m[(f, j)] = 1.0;
    }
    for (r, &pv) in pivots.iter().enumerate() {
        if r >= cm.nrows() {
            break;
        }
        let lead = cm[(r, pv)];
        for (j, &f) in free.iter().enumerate() {
            m[(pv, j)] = -cm[(r, f)] / lead;
        }
    }
    m
}

/// One mimic per constraint row that ties its pivot to exactly one joint.
fn mimics(
    robot: &Robot,
    report: &Report,
    c: &Coupling,
    cm: &DMatrix<f64>,
    (pivots, rows): (&[usize], &[usize]),
    p: &mut Plan,
) {
    for (&pv, &r) in pivots.iter().zip(rows) {
        let row = cm.row(r);
        let scale = row.iter().fold(0.0f64, |s, x| s.max(x.abs()));
        let others: Vec<usize> = (0..cm.ncols())
            .filter(|&k| k != pv && row[k].abs() > EPS * scale)
            .collect();
        let name = |k: usize| column_joint(report, c, k).map_or("?", |h| robot.joint_name(h));
        let (Some(follower), [other]) = (column_joint(report, c, pv), others.as_slice()) else {
            let msg = if others.is_empty() {
                format!(
                    "passive tendons lock joint `{}`; URDF has no way to say so",
                    name(pv)
                )
            } else {
                let names: Vec<&str> = others.iter().map(|&k| name(k)).collect();
                format!(
                    "passive tendons tie joint `{}` to {} joints ({}); <mimic> follows one joint, so this constraint is not in the output",
                    name(pv),
                    others.len(),
                    names.join(", ")
                )
            };
            p.diags
                .push(Diagnostic::new(codes::URDF_CONSTRAINT_NOT_MIMIC, msg));
            continue;
        };
        let Some(leader) = column_joint(report, c, *other) else {
            continue;
        };
        p.mimics.push(MimicPlan {
            follower,
            leader,
            multiplier: -row[*other] / row[pv],
        });
    }
}

/// The actuator of each input row.
fn actuators(report: &Report, c: &Coupling) -> Vec<ActuatorPlan> {
    let ext = &report.ext;
    c.inputs
        .iter()
        .map(|i| {
            let el = report.built.elements.get(i.element).copied();
            let (name, reduction, limit) = match el {
                Some(ExtElement::Tendon(h)) => {
                    let t = ext.tendons.get(h);
                    let a = t.and_then(|t| t.actuator.as_ref());
                    let name = a
                        .and_then(|a| a.name.as_ref())
                        .map(|n| n.value.clone())
                        .or_else(|| t.map(|t| format!("{}_actuator", t.name.value)))
                        .unwrap_or_default();
                    let red = a
                        .and_then(|a| a.reduction.as_ref())
                        .map_or(1.0, |r| r.value);
                    let lim = a
                        .and_then(|a| a.max_tension.as_ref().or(a.max_torque.as_ref()))
                        .map(|v| v.value);
                    (name, red, lim)
                }
                Some(ExtElement::Drive(h)) => {
                    let name = ext
                        .drives
                        .get(h)
                        .map(|d| d.display_name().to_string())
                        .unwrap_or_default();
                    (name, 1.0, None)
                }
                None => (String::new(), 1.0, None),
            };
            ActuatorPlan {
                name,
                reduction,
                kind: i.kind,
                limit,
            }
        })
        .collect()
}

/// Splits `eff` (inputs × free joints) into connected blocks.
fn blocks(report: &Report, c: &Coupling, free: &[usize], eff: &DMatrix<f64>) -> Vec<Block> {
    let (m, n) = eff.shape();
    let scale = eff.iter().fold(0.0f64, |s, x| s.max(x.abs()));
    let nz = |i: usize, j: usize| eff[(i, j)].abs() > EPS * scale.max(f64::MIN_POSITIVE);
    // Union-find over rows 0..m and columns m..m+n.
    let mut parent: Vec<usize> = (0..m + n).collect();
    fn find(p: &mut [usize], mut x: usize) -> usize {
        while p[x] != x {
            p[x] = p[p[x]];
            x = p[x];
        }
        x
    }
    for i in 0..m {
        for j in 0..n {
            if nz(i, j) {
                let (a, b) = (find(&mut parent, i), find(&mut parent, m + j));
                parent[a] = b;
            }
        }
    }
    let mut out: Vec<Block> = Vec::new();
    let mut seen: Vec<usize> = Vec::new();
    for i in 0..m {
        let root = find(&mut parent, i);
        if seen.contains(&root) {
            continue;
        }
        seen.push(root);
        let rows: Vec<usize> = (0..m).filter(|&r| find(&mut parent, r) == root).collect();
        let cols: Vec<usize> = (0..n)
            .filter(|&k| find(&mut parent, m + k) == root)
            .collect();
        if cols.is_empty() {
            continue;
        }
        let sub = DMatrix::from_fn(rows.len(), cols.len(), |r, k| eff[(rows[r], cols[k])]);
        let joints = cols
            .iter()
            .filter_map(|&k| free.get(k).and_then(|&col| column_joint(report, c, col)))
            .collect();
        out.push(Block {
            name: String::new(),
            actuators: rows,
            joints,
            form: recognize(&sub),
            matrix: sub,
        });
    }
    out
}
