#![allow(
    clippy::indexing_slicing,
    reason = "vectors sized to the robot's link or joint arena, indexed by handles of the same robot (the reader issues every handle)"
)]
use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::lint::{LintContext, declare_rule};
use crate::model::{Handle, Link};

declare_rule! {
    /// Joints form a closed loop of links.
    ///
    /// ## What it checks
    /// Following parent → child joints must never lead back to a link
    /// already on the path.
    ///
    /// ## Why
    /// A cycle is not a tree: forward kinematics never terminates and every
    /// consumer either rejects the robot or drops part of it.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="base"/>
    ///   <link name="a"/>
    ///   <link name="b"/>
    ///   <joint name="j0" type="fixed"><parent link="base"/><child link="a"/></joint>
    ///   <joint name="j1" type="fixed"><parent link="a"/><child link="b"/></joint>
    ///   <joint name="j2" type="fixed"><parent link="b"/><child link="a"/></joint>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Remove the joint that closes the loop.
    ///
    /// ## check_urdf
    /// Does not terminate on this example: it prints "Successfully Parsed
    /// XML" and then the tree `a → b → a → …` forever (1.2 GB of output in
    /// 20 s here). A cycle detached from the root gives "No root link found".
    pub static RULE = {
        code: codes::KINEMATIC_CYCLE,
        name: "kinematic-cycle",
        check_urdf: NotApplicable,
        check: Some(check),
    }
}

/// Iterative three-colour DFS over parent → child joints.
fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let n = cx.robot.links.len();
    let mut colour = vec![0u8; n]; // 0 new, 1 on stack, 2 done
    for start in 0..n {
        if colour.get(start) != Some(&0) {
            continue;
        }
        let mut stack: Vec<(usize, usize)> = vec![(start, 0)];
        colour[start] = 1;
        while let Some(&mut (link, ref mut next)) = stack.last_mut() {
            let kids = cx.children.get(link).unwrap_or(&[]);
            let Some(&j) = kids.get(*next) else {
                colour[link] = 2;
                stack.pop();
                continue;
            };
            *next += 1;
            let Some(child) = cx.robot.joints.get(j).and_then(|jj| jj.child) else {
                continue;
            };
            match colour.get(child.index()) {
                Some(0) => {
                    colour[child.index()] = 1;
                    stack.push((child.index(), 0));
                }
                Some(1) => out.push(report(cx, &stack, child, j)),
                _ => {}
            }
        }
    }
}

fn report(
    cx: &LintContext<'_>,
    stack: &[(usize, usize)],
    back_to: Handle<Link>,
    closing: Handle<crate::model::Joint>,
) -> Diagnostic {
    let pos = stack
        .iter()
        .position(|&(l, _)| l == back_to.index())
        .unwrap_or(0);
    let mut names: Vec<&str> = stack
        .get(pos..)
        .unwrap_or(&[])
        .iter()
        .map(|&(l, _)| cx.robot.link_name(Handle::new(l)))
        .collect();
    names.push(cx.robot.link_name(back_to));
    let joint = cx.robot.joints.get(closing);
    Diagnostic::new(
        codes::KINEMATIC_CYCLE,
        format!("joints form a cycle: {}", names.join(" → ")),
    )
    .at_opt(joint.map(|j| j.span))
    .with_label("this joint closes the loop")
    .help("a URDF robot is a tree; remove the joint that closes the loop")
}
