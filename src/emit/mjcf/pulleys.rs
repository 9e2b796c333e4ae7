//! `--pulley-geoms`: a visual cylinder (group 1, no contact, no mass) for
//! each `joint` pulley of the tendon extension, on its joint's axis.
//!
//! The cylinder has the pulley's radius, its `width` as length (default
//! radius / 2) and sits `offset` along the axis from the joint origin. It
//! goes in the body of the link it turns with: the joint's parent for a
//! pulley fixed to the parent (placed by the joint origin), otherwise the
//! child (whose frame is the joint frame). Idlers turn freely and are drawn
//! on the child. `link` pulleys are bodies with their own geometry and get
//! none; pulleys fixed to a `world` link are skipped.

use super::names::NameSet;
use crate::analysis::Analysed;
use crate::emit::xml::El;
use crate::kinematics::math::{UnitQuat, Vec3, rpy_to_quat, z_to};
use crate::model::{Handle, Link, Mount, Pulley, Robot};

/// Geoms per robot link index.
pub fn geoms(
    robot: &Robot,
    analysis: &Analysed,
    is_world: impl Fn(Handle<Link>) -> bool,
) -> Vec<Vec<El>> {
    let mut out: Vec<Vec<El>> = vec![Vec::new(); robot.links.len()];
    let mut names = NameSet::default();
    for (_, p) in analysis.ext().pulleys.iter() {
        let Some((link, el)) = pulley(robot, p) else {
            continue;
        };
        if is_world(link) {
            continue;
        }
        if let Some(slot) = out.get_mut(link.index()) {
            let name = names.claim(&format!("pulley_{}", p.name.value));
            slot.push(el.attr("name", name));
        }
    }
    out
}

/// The link and geom of one pulley.
fn pulley(robot: &Robot, p: &Pulley) -> Option<(Handle<Link>, El)> {
    let Mount::Joint { joint: Some(h), .. } = &p.mount else {
        return None;
    };
    let j = robot.joints.get(*h)?;
    let radius = p.radius.as_ref()?.value;
    let width = p.width.as_ref().map_or(radius / 2.0, |w| w.value);
    let offset = p.offset.as_ref().map_or(0.0, |o| o.value);
    let axis = Vec3::from(j.axis);
    let axis = if axis.norm() > 0.0 {
        axis.normalize()
    } else {
        Vec3::x()
    };
    let on_parent = matches!(p.fixed_to.as_deref(), Some((_, Some(l))) if Some(*l) == j.parent);
    let (link, pos, rot) = if on_parent {
        let r = rpy_to_quat(j.origin.rpy);
        (
            j.parent?,
            Vec3::from(j.origin.xyz) + r * (axis * offset),
            r * z_to(&axis),
        )
    } else {
        (j.child?, axis * offset, z_to(&axis))
    };
    Some((link, cylinder(radius, width, pos, rot)))
}

/// The visual cylinder (named by the caller).
fn cylinder(radius: f64, width: f64, pos: Vec3, rot: UnitQuat) -> El {
    El::new("geom")
        .attr("type", "cylinder")
        .attr_nums("size", &[radius, width / 2.0])
        .attr_nums("pos", &[pos.x, pos.y, pos.z])
        .attr_nums("quat", &[rot.w, rot.i, rot.j, rot.k])
        .attr("contype", "0")
        .attr("conaffinity", "0")
        .attr("group", "1")
        .attr("density", "0")
        .attr("rgba", "0.8 0.6 0.2 1")
}
