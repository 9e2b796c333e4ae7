#![allow(
    clippy::indexing_slicing,
    reason = "the comparison matrix is indexed inside loops over its own shape"
)]
use super::transmission_support::{Derived, derived, ros1_matrix, ros2_matrix, show};
use crate::diag::codes;
use crate::diag::{Diagnostic, anchor_since};
use crate::lint::{LintContext, declare_rule};
use crate::source::Span;
use nalgebra::DMatrix;

declare_rule! {
    /// A declared transmission disagrees with the coupling the tendons give.
    ///
    /// ## What it checks
    /// When the robot has the tendon extension, the joint→actuator matrix of
    /// each ROS 1 or ros2_control transmission (formats §3.7: Simple,
    /// Differential, FourBar, or the `matrix` param of
    /// `capstan/CoupledTransmission`) must equal the one the extension
    /// derives for those actuators and joints: reductions times A_rot, with
    /// passive constraints folded into mimic joints (docs/urdf-output.md).
    /// An actuator that also moves joints outside the transmission, and a
    /// nonzero joint `offset`, disagree too. Both matrices are shown.
    ///
    /// ## Why
    /// The controller would convert joint commands with the wrong ratios:
    /// the mechanism moves differently from what was commanded.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r" xmlns:capstan="urn:capstan:tendon:1">
    ///   <link name="a"/>
    ///   <link name="b"/>
    ///   <joint name="j1" type="continuous"><parent link="a"/><child link="b"/></joint>
    ///   <capstan:drive joint="j1" name="m1"/>
    ///   <ros2_control name="rc" type="system">
    ///     <hardware><plugin>mock_components/GenericSystem</plugin></hardware>
    ///     <joint name="j1"><command_interface name="position"/></joint>
    ///     <transmission name="t">
    ///       <plugin>transmission_interface/SimpleTransmission</plugin>
    ///       <actuator name="m1" role="actuator1"/>
    ///       <joint name="j1" role="joint1"><mechanical_reduction>2</mechanical_reduction></joint>
    ///     </transmission>
    ///   </ros2_control>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Regenerate the transmissions with `capstan convert FILE --to urdf`,
    /// or correct the reductions (here 1: the drive turns the joint directly).
    ///
    /// ## check_urdf
    /// Accepts the file (urdfdom ignores transmissions and the extension).
    pub static RULE = {
        code: codes::TRANSMISSION_DISAGREES,
        name: "transmission-disagrees",
        check_urdf: Accepts,
        check: Some(check),
    }
}

/// The derived joint→actuator entry, or `None` when the actuator is unknown.
fn entry(cx: &LintContext<'_>, d: &Derived, act: &str, joint: &str) -> Option<f64> {
    let a = d.plan.actuators.iter().position(|x| x.name == act)?;
    let h = cx.robot.joint(joint);
    let v = d.plan.blocks.iter().find_map(|b| {
        let r = b.actuators.iter().position(|&x| x == a)?;
        let c = b.joints.iter().position(|&j| Some(j) == h)?;
        b.matrix.get((r, c)).copied()
    });
    Some(v.unwrap_or(0.0))
}

/// Free joints a row of actuator `act` moves that are not in `joints`.
fn outside(cx: &LintContext<'_>, d: &Derived, act: &str, joints: &[String]) -> Vec<String> {
    let Some(a) = d.plan.actuators.iter().position(|x| x.name == act) else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for b in &d.plan.blocks {
        let Some(r) = b.actuators.iter().position(|&x| x == a) else {
            continue;
        };
        for (c, &h) in b.joints.iter().enumerate() {
            let name = cx.robot.joint_name(h).to_string();
            let v = b.matrix.get((r, c)).copied().unwrap_or(0.0);
            if v.abs() > 1e-12 && !joints.contains(&name) {
                out.push(name);
            }
        }
    }
    out
}

fn nonzero(n: &crate::model::Num) -> bool {
    n.as_ref().is_some_and(|v| v.value != 0.0)
}

#[allow(clippy::too_many_arguments)]
fn compare(
    cx: &LintContext<'_>,
    d: &Derived,
    (name, span): (&str, Span),
    declared: &DMatrix<f64>,
    acts: &[String],
    joints: &[String],
    offset: bool,
    out: &mut Vec<Diagnostic>,
) {
    let mut want = DMatrix::zeros(acts.len(), joints.len());
    for (r, a) in acts.iter().enumerate() {
        for (c, j) in joints.iter().enumerate() {
            let Some(v) = entry(cx, d, a, j) else { return };
            want[(r, c)] = v;
        }
    }
    let extra: Vec<String> = acts
        .iter()
        .flat_map(|a| outside(cx, d, a, joints))
        .collect();
    let scale = want
        .iter()
        .chain(declared.iter())
        .fold(1.0f64, |s, x| s.max(x.abs()));
    let same = declared.shape() == want.shape()
        && declared
            .iter()
            .zip(want.iter())
            .all(|(x, y)| (x - y).abs() <= 1e-6 * scale);
    if same && extra.is_empty() && !offset {
        return;
    }
    let mut diag = Diagnostic::new(
        codes::TRANSMISSION_DISAGREES,
        format!(
            "transmission `{name}` maps joints ({}) to actuators ({}) as {}, but the tendons give {}",
            joints.join(", "),
            acts.join(", "),
            show(declared),
            show(&want)
        ),
    )
    .at(span)
    .note("x_actuator = M · x_joint (formats §3.7); `capstan convert --to urdf` writes the derived one");
    if !extra.is_empty() {
        diag = diag.note(format!("these actuators also move {}", extra.join(", ")));
    }
    if offset {
        diag = diag.note("a joint <offset> is not 0: the tendons measure every position from the zero configuration");
    }
    out.push(diag);
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    if cx.robot.transmissions.is_empty()
        && cx
            .robot
            .ros2_control
            .iter()
            .all(|r| r.transmissions.is_empty())
    {
        return;
    }
    let Some(d) = derived(cx) else { return };
    let name = |n: &Option<crate::model::Spanned<String>>| {
        n.as_ref().map_or(String::new(), |n| n.value.clone())
    };
    for t in &cx.robot.transmissions {
        if let Some((m, acts, joints)) = ros1_matrix(cx.doc, t) {
            let owner = (name(&t.name), t.span);
            let off = t.joints.iter().any(|j| nonzero(&j.offset));
            let from = out.len();
            compare(cx, &d, (&owner.0, owner.1), &m, &acts, &joints, off, out);
            anchor_since(out, from, t.node.into());
        }
    }
    for t in cx
        .robot
        .ros2_control
        .iter()
        .flat_map(|rc| &rc.transmissions)
    {
        let Some(m) = ros2_matrix(cx.doc, t) else {
            continue;
        };
        let acts: Vec<String> = t.actuators.iter().map(|a| name(&a.name)).collect();
        let joints: Vec<String> = t.joints.iter().map(|j| name(&j.name)).collect();
        let off = t.joints.iter().any(|j| nonzero(&j.offset));
        let from = out.len();
        compare(
            cx,
            &d,
            (&name(&t.name), t.span),
            &m,
            &acts,
            &joints,
            off,
            out,
        );
        anchor_since(out, from, t.node.into());
    }
}
