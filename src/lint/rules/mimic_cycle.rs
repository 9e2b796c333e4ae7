#![allow(
    clippy::indexing_slicing,
    reason = "vectors sized to the robot's link or joint arena, indexed by handles of the same robot (the reader issues every handle)"
)]
use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::lint::{LintContext, declare_rule};
use crate::model::{Handle, Joint};

declare_rule! {
    /// Mimic joints follow each other in a circle.
    ///
    /// ## What it checks
    /// Following `<mimic joint>` from follower to leader must end at a joint
    /// that mimics nothing.
    ///
    /// ## Why
    /// No joint in the circle is free, so nothing drives them; solvers that
    /// resolve mimics by substitution loop forever.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="a"/>
    ///   <link name="b"/>
    ///   <link name="c"/>
    ///   <joint name="j1" type="continuous">
    ///     <parent link="a"/><child link="b"/><mimic joint="j2"/>
    ///   </joint>
    ///   <joint name="j2" type="continuous">
    ///     <parent link="b"/><child link="c"/><mimic joint="j1"/>
    ///   </joint>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Remove `<mimic>` from the joint that should lead.
    ///
    /// ## check_urdf
    /// Accepts the file.
    pub static RULE = {
        code: codes::MIMIC_CYCLE,
        name: "mimic-cycle",
        check_urdf: Accepts,
        check: Some(check),
    }
}

fn leader(cx: &LintContext<'_>, h: Handle<Joint>) -> Option<Handle<Joint>> {
    cx.robot
        .joints
        .get(h)
        .and_then(|j| j.mimic.as_ref())
        .and_then(|m| m.joint)
        .filter(|&l| l != h)
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let n = cx.robot.joints.len();
    // 0 unknown, 1 on current walk, 2 ends at a free joint, 3 reported cycle
    let mut state = vec![0u8; n];
    for start in cx.robot.joints.handles() {
        let mut walk = Vec::new();
        let mut cur = Some(start);
        while let Some(h) = cur {
            match state.get(h.index()) {
                Some(0) => {
                    state[h.index()] = 1;
                    walk.push(h);
                    cur = leader(cx, h);
                }
                Some(1) => {
                    let pos = walk.iter().position(|&w| w == h).unwrap_or(0);
                    let cycle = walk.get(pos..).unwrap_or(&[]).to_vec();
                    report(cx, &cycle, out);
                    for c in cycle {
                        state[c.index()] = 3;
                    }
                    break;
                }
                _ => break,
            }
        }
        for w in walk {
            if state[w.index()] == 1 {
                state[w.index()] = 2;
            }
        }
    }
}

fn report(cx: &LintContext<'_>, cycle: &[Handle<Joint>], out: &mut Vec<Diagnostic>) {
    let mut names: Vec<&str> = cycle.iter().map(|&h| cx.robot.joint_name(h)).collect();
    if let Some(first) = names.first().copied() {
        names.push(first);
    }
    let first = cycle.first().and_then(|&h| cx.robot.joints.get(h));
    let span = first.and_then(|j| j.mimic.as_ref()).map(|m| m.span);
    let mut d = Diagnostic::new(
        codes::MIMIC_CYCLE,
        format!("mimic joints form a cycle: {}", names.join(" → ")),
    )
    .at_opt(span)
    .help("one joint of the group must lead: remove its <mimic>");
    if let Some(j) = first {
        d = d.about(j.node);
    }
    out.push(d);
}
