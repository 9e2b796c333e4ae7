use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::lint::{LintContext, declare_rule};
use crate::model::{Handle, Joint, JointKind, Link};

declare_rule! {
    /// A link has negative mass, or a moving rigid body has no mass at all.
    ///
    /// ## What it checks
    /// `<mass value>` must not be negative. A link that moves (some joint
    /// between it and the root is not fixed) must, together with the links
    /// welded to it by fixed joints, have a mass above 1e-15 (MuJoCo's
    /// `mjMINVAL`: a subnormal such as `1e-320` is no mass to a simulator).
    ///
    /// An error, except for a *virtual link*: a massless moving link with
    /// no collision geometry and nothing with mass or collision geometry
    /// below it (a steering or drive frame that mimic joints follow, as
    /// ros2_control_demos' carlikebot's virtual wheels; a tool or finger-tip
    /// frame on a moving joint, as PR2's `*_finger_tip_frame`). That is a
    /// deliberate modelling choice ROS tools read as intended, so it is a
    /// warning; it still needs `--fix-inertia` (which gives the body a
    /// small mass and inertia) for `convert --to mjcf`.
    ///
    /// ## Why
    /// A massless moving body has no dynamics: MuJoCo refuses the model
    /// ("mass and inertia of moving bodies must be larger than mjMINVAL"),
    /// other simulators divide by zero. Negative mass is never physical.
    /// urdfdom, robot_state_publisher, MoveIt and ros2_control read such a
    /// link as written (a frame); sdformat's URDF converter (Gazebo) warns
    /// that a link without a valid mass may leave links or joints out of
    /// the SDF model. MuJoCo is the consumer that refuses it: for a virtual link
    /// that is the only consequence, hence the warning.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r">
    ///   <link name="base"/>
    ///   <link name="arm">
    ///     <inertial>
    ///       <mass value="0"/>
    ///       <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    ///     </inertial>
    ///     <collision>
    ///       <geometry><box size="0.1 0.1 0.5"/></geometry>
    ///     </collision>
    ///   </link>
    ///   <joint name="j" type="continuous">
    ///     <parent link="base"/>
    ///     <child link="arm"/>
    ///   </joint>
    /// </robot>
    /// ```
    ///
    /// ## Fix
    /// Give the link its real mass and inertia; `capstan convert --to mjcf
    /// --fix-inertia` gives massless moving bodies a small one for simulation.
    ///
    /// ## check_urdf
    /// Accepts the file.
    pub static RULE = {
        code: codes::NONPOSITIVE_MASS,
        name: "nonpositive-mass",
        check_urdf: Accepts,
        check: Some(check),
    }
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    for (h, l) in cx.robot.links.iter() {
        if let Some(m) = l.inertial.as_ref().and_then(|i| i.mass.as_ref()) {
            if m.value < 0.0 {
                out.push(
                    Diagnostic::new(
                        codes::NONPOSITIVE_MASS,
                        format!("link `{}` has negative mass {}", l.name.value, m.value),
                    )
                    .at(m.span),
                );
                continue;
            }
        }
        let mass = rigid_mass(cx, h);
        if mass <= crate::model::MIN_MASS && moves_itself(cx, h) {
            out.push(massless(cx, h, l, mass));
        }
    }
}

/// U025 for a moving rigid body whose `mass` (its links' together) is at
/// most [`crate::model::MIN_MASS`].
fn massless(cx: &LintContext<'_>, h: Handle<Link>, l: &Link, mass: f64) -> Diagnostic {
    let span = l
        .inertial
        .as_ref()
        .map_or(l.span, |i| i.mass_span.unwrap_or(i.span));
    let msg = if mass > 0.0 {
        format!(
            "link `{}` moves but its mass {mass:e} (with the links fixed to it) is not above {:e}, which simulators take as none",
            l.name.value,
            crate::model::MIN_MASS
        )
    } else {
        format!(
            "link `{}` moves but has no mass (nor do the links fixed to it)",
            l.name.value
        )
    };
    if is_virtual(cx, h) {
        Diagnostic::secondary(codes::NONPOSITIVE_MASS, format!("{msg}: a virtual link"))
            .at(span)
            .note("no mass and no collision geometry at or below it: ROS tools read it as a frame")
            .help("MuJoCo refuses a massless moving body: `capstan convert --to mjcf --fix-inertia` gives it a small mass and inertia")
    } else {
        Diagnostic::new(codes::NONPOSITIVE_MASS, msg)
            .at(span)
            .help("give it a mass and inertia; simulators cannot integrate a massless moving body")
    }
}

/// A virtual link: neither it nor any link below it (through any joint)
/// has mass or collision geometry.
fn is_virtual(cx: &LintContext<'_>, start: Handle<Link>) -> bool {
    below(cx, start, |_| true)
        .into_iter()
        .filter_map(|h| cx.robot.links.get(h))
        .all(|l| {
            let mass = l.inertial.as_ref().and_then(|i| i.mass.as_ref());
            mass.is_none_or(|m| m.value <= 0.0) && l.collisions.is_empty()
        })
}

/// Whether the link's own parent joint moves (the start of a rigid body).
pub(super) fn moves_itself(cx: &LintContext<'_>, h: Handle<Link>) -> bool {
    cx.parents
        .get(h.index())
        .and_then(|p| p.first())
        .and_then(|&j| cx.robot.joints.get(j))
        .is_some_and(|j| j.kind.is_some_and(|k| k != JointKind::Fixed))
}

/// Mass of the link plus every link welded below it by fixed joints.
pub(super) fn rigid_mass(cx: &LintContext<'_>, start: Handle<Link>) -> f64 {
    rigid_group(cx, start)
        .into_iter()
        .filter_map(|h| cx.robot.links.get(h))
        .filter_map(|l| l.inertial.as_ref().and_then(|i| i.mass.as_ref()))
        .map(|m| m.value.max(0.0))
        .sum()
}

/// The link and every link welded below it by fixed joints (one MuJoCo
/// body once fixed joints are merged).
pub(super) fn rigid_group(cx: &LintContext<'_>, start: Handle<Link>) -> Vec<Handle<Link>> {
    below(cx, start, |j| j.kind == Some(JointKind::Fixed))
}

/// The link and every link reached from it down the joints `follow`
/// accepts (iterative, each link once). The links seen are a set of the
/// group's own size: rules ask this of every link, and a list over all
/// links per call made the 20,000-link chain's lint quadratic in memset.
fn below(
    cx: &LintContext<'_>,
    start: Handle<Link>,
    follow: impl Fn(&Joint) -> bool,
) -> Vec<Handle<Link>> {
    let kids = |h: Handle<Link>| cx.children.get(h.index()).unwrap_or(&[]);
    // Most links have no joint to follow: no stack and no set for them.
    if start.index() < cx.robot.links.len()
        && !kids(start)
            .iter()
            .any(|&j| cx.robot.joints.get(j).is_some_and(&follow))
    {
        return vec![start];
    }
    let mut out = Vec::new();
    let mut stack = vec![start];
    let mut seen: foldhash::HashSet<usize> = foldhash::HashSet::default();
    while let Some(h) = stack.pop() {
        if h.index() >= cx.robot.links.len() || !seen.insert(h.index()) {
            continue;
        }
        out.push(h);
        for &j in kids(h) {
            if let Some(joint) = cx.robot.joints.get(j).filter(|j| follow(j)) {
                stack.extend(joint.child);
            }
        }
    }
    out
}
