//! `capstan convert --to urdf`: the input document, edited in place, with
//! the tendon extension compiled into standard URDF (docs/urdf-output.md).
//!
//! Edits: `link` pulleys and their joints removed (the equivalent
//! open-loop chain); a `<mimic>` for each passive constraint between two
//! joints; transmissions (ros2_control or ROS 1) for the inputs; each
//! `capstan:spring` as Gazebo's `<gazebo reference="JOINT">` spring tags;
//! with `--strip-extension` the `capstan:` elements removed. Everything
//! else is copied byte for byte.

mod blocks;
pub mod params;
pub mod tree;

pub use blocks::fmt_num;

use crate::analysis::{Analysed, Plan};
use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::model::{Robot, TENDON_NS};
use crate::xml::{Document, NodeId, write};
use tree::Spec;

/// Which transmission format to write.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Ros {
    /// ROS 1 `<transmission>` blocks.
    One,
    /// `<ros2_control>` transmissions.
    #[default]
    Two,
}

/// Options of the URDF writer.
#[derive(Debug, Clone, Default)]
pub struct Options {
    pub ros: Ros,
    pub strip_extension: bool,
}

/// The written document and what the writer noticed.
#[derive(Debug, Clone)]
pub struct UrdfOut {
    pub text: String,
    pub diags: Vec<Diagnostic>,
}

/// Writes `doc` (read as `robot`) with the extension compiled.
/// Refuses when the extension has errors (its analysis is incomplete).
pub fn emit(
    doc: &Document,
    robot: &Robot,
    analysis: Option<&Analysed>,
    opts: &Options,
) -> Result<UrdfOut, Vec<Diagnostic>> {
    let mut doc = doc.clone();
    let mut diags = Vec::new();
    let Some(root) = doc.root else {
        return Err(vec![refused("the file has no root element")]);
    };
    if let Some(r) = analysis {
        let complete = r.complete().map_err(|mut errors| {
            errors.push(refused("the tendon extension has errors"));
            errors
        })?;
        drop_link_pulleys(&mut doc, root, robot, r)?;
        if !opts.strip_extension {
            remount_link_pulleys(&mut doc, robot, r);
        }
        let p = complete.plan(robot);
        diags.extend(p.diags.iter().cloned());
        add_mimics(&mut doc, robot, p, &mut diags);
        add_transmissions(&mut doc, root, robot, p, opts.ros);
        add_gazebo_springs(&mut doc, root, robot, r);
    }
    if opts.strip_extension {
        strip(&mut doc, root);
    }
    Ok(UrdfOut {
        text: write::to_string(&doc),
        diags,
    })
}

fn refused(why: &str) -> Diagnostic {
    Diagnostic::new(codes::URDF_REFUSED, format!("cannot write URDF: {why}"))
}

/// Removes each `link` pulley's link and own joint; refuses when something
/// hangs from a pulley link (it is not part of the open-loop chain).
fn drop_link_pulleys(
    doc: &mut Document,
    root: NodeId,
    robot: &Robot,
    r: &Analysed,
) -> Result<(), Vec<Diagnostic>> {
    let chain = &r.built().chain;
    for (h, j) in robot.joints.iter() {
        let from_dropped = j
            .parent
            .is_some_and(|p| chain.dropped_links.get(p.index()).copied().unwrap_or(false));
        let dropped = chain
            .dropped_joints
            .get(h.index())
            .copied()
            .unwrap_or(false);
        if from_dropped && !dropped {
            return Err(vec![
                refused(&format!(
                    "joint `{}` hangs from pulley link `{}`",
                    j.name.value,
                    j.parent.map_or("?", |l| robot.link_name(l))
                ))
                .at(j.span),
            ]);
        }
    }
    for (h, l) in robot.links.iter() {
        if chain.dropped_links.get(h.index()).copied().unwrap_or(false) {
            tree::remove(doc, root, l.node);
        }
    }
    for (h, j) in robot.joints.iter() {
        if chain
            .dropped_joints
            .get(h.index())
            .copied()
            .unwrap_or(false)
        {
            tree::remove(doc, root, j.node);
        }
    }
    Ok(())
}

/// Adds the planned `<mimic>`s; a joint that already has one keeps it
/// (with a warning when it disagrees).
fn add_mimics(doc: &mut Document, robot: &Robot, p: &Plan, diags: &mut Vec<Diagnostic>) {
    for m in &p.mimics {
        let Some(j) = robot.joints.get(m.follower) else {
            continue;
        };
        let leader = robot.joint_name(m.leader);
        if let Some(old) = &j.mimic {
            let same = old.joint == Some(m.leader)
                && (old.multiplier() - m.multiplier).abs() <= 1e-9 * m.multiplier.abs().max(1.0)
                && old.offset() == 0.0;
            if !same {
                diags.push(
                    Diagnostic::new(
                        codes::URDF_MIMIC_KEPT,
                        format!(
                            "joint `{}` keeps its <mimic>; the passive tendons say multiplier {} of `{leader}`",
                            j.name.value,
                            fmt_num(m.multiplier)
                        ),
                    )
                    .at(old.span),
                );
            }
            continue;
        }
        let unit = tree::unit(doc, j.node);
        let spec = Spec::new("mimic")
            .attr("joint", leader)
            .attr("multiplier", fmt_num(m.multiplier))
            .attr("offset", "0");
        tree::append_spec(doc, j.node, &spec, &unit);
    }
}

/// Adds the transmissions: ROS 1 blocks, or into the first `<ros2_control>`
/// block (created when there is none).
fn add_transmissions(doc: &mut Document, root: NodeId, robot: &Robot, p: &Plan, ros: Ros) {
    if p.blocks.is_empty() {
        return;
    }
    let unit = tree::unit(doc, root);
    match ros {
        Ros::One => {
            for b in &p.blocks {
                let spec = blocks::ros1(robot, p, b, "hardware_interface/PositionJointInterface");
                replace_spec(doc, root, &spec, &unit);
            }
        }
        Ros::Two => ros2_control(doc, root, robot, p, &unit),
    }
}

fn ros2_control(doc: &mut Document, root: NodeId, robot: &Robot, p: &Plan, unit: &str) {
    let existing = robot.ros2_control.first();
    let declared: Vec<&str> = existing
        .map(|rc| {
            rc.joints
                .iter()
                .filter_map(|j| j.name.as_ref().map(|n| n.value.as_str()))
                .collect()
        })
        .unwrap_or_default();
    let mut joints: Vec<Spec> = Vec::new();
    for b in &p.blocks {
        for &h in &b.joints {
            let name = robot.joint_name(h);
            if !declared.contains(&name) {
                joints.push(
                    Spec::new("joint")
                        .attr("name", name)
                        .child(Spec::new("command_interface").attr("name", "position"))
                        .child(Spec::new("state_interface").attr("name", "position")),
                );
            }
        }
    }
    let trans: Vec<Spec> = p.blocks.iter().map(|b| blocks::ros2(robot, p, b)).collect();
    if let Some(rc) = existing {
        for s in joints.iter().chain(&trans) {
            replace_spec(doc, rc.node, s, unit);
        }
        return;
    }
    let robot_name = robot.name.as_ref().map_or("robot", |n| n.value.as_str());
    let mut block = Spec::new("ros2_control")
        .attr("name", format!("{robot_name}_tendons"))
        .attr("type", "system")
        .child(
            Spec::new("hardware").child(Spec::new("plugin").text("mock_components/GenericSystem")),
        );
    block.children.extend(joints);
    block.children.extend(trans);
    tree::append_spec(doc, root, &block, unit);
}

/// The children of a `<gazebo reference=…>` block capstan writes for a
/// spring: sdformat's URDF parser reads them into the joint's
/// `<axis><dynamics>` (`spring_stiffness`, `spring_reference`).
const GAZEBO_SPRING: [&str; 2] = ["springStiffness", "springReference"];

/// Writes each spring of the extension as Gazebo's joint tags,
/// `<gazebo reference="J"><springStiffness>K</springStiffness>
/// <springReference>Q0</springReference></gazebo>`, replacing a block of
/// only those tags for the same joint (one an earlier run wrote), so a
/// second run changes nothing. A spring whose joint or stiffness was not
/// read (reported) is left out.
fn add_gazebo_springs(doc: &mut Document, root: NodeId, robot: &Robot, r: &Analysed) {
    let unit = tree::unit(doc, root);
    for s in &r.ext().springs {
        let (Some(j), Some(k)) = (s.joint, s.stiffness.as_ref().map(|n| n.value)) else {
            continue;
        };
        let name = robot.joint_name(j);
        let ours: Vec<NodeId> = doc
            .child_elements(root)
            .filter(|(id, e)| {
                e.name() == "gazebo"
                    && e.attr_value("reference") == Some(name)
                    && doc
                        .child_elements(*id)
                        .all(|(_, c)| GAZEBO_SPRING.contains(&c.name()))
            })
            .map(|(id, _)| id)
            .collect();
        for id in ours {
            tree::remove(doc, root, id);
        }
        let rest = s.rest.as_ref().map_or(0.0, |n| n.value);
        let spec = Spec::new("gazebo")
            .attr("reference", name)
            .child(Spec::new(GAZEBO_SPRING[0]).text(fmt_num(k)))
            .child(Spec::new(GAZEBO_SPRING[1]).text(fmt_num(rest)));
        tree::append_spec(doc, root, &spec, &unit);
    }
}

/// Appends `spec` to `parent`, first removing any child of the same tag and
/// `name` (a transmission capstan wrote on an earlier run), so converting a
/// converted file again — `--in-place` twice — changes nothing.
fn replace_spec(doc: &mut Document, parent: NodeId, spec: &tree::Spec, unit: &str) {
    let name = spec
        .attrs
        .iter()
        .find(|(k, _)| k == "name")
        .map(|(_, v)| v.as_str());
    let stale: Vec<NodeId> = doc
        .child_elements(parent)
        .filter(|(_, e)| e.name() == spec.name && name.is_some() && e.attr_value("name") == name)
        .map(|(id, _)| id)
        .collect();
    for id in stale {
        tree::remove(doc, parent, id);
    }
    tree::append_spec(doc, parent, spec, unit);
}

/// Removes every top-level element in the extension's namespace.
fn strip(doc: &mut Document, root: NodeId) {
    let ext: Vec<NodeId> = doc
        .child_elements(root)
        .filter(|(_, e)| e.ns() == Some(TENDON_NS))
        .map(|(id, _)| id)
        .collect();
    for id in ext {
        tree::remove(doc, root, id);
    }
}

/// Rewrites each kept `<capstan:pulley link=…>` to `joint="ARM"` (its link
/// is gone from the output), flipping the senses of its wraps when the
/// pulley's own axis pointed opposite to the arm joint's.
fn remount_link_pulleys(doc: &mut Document, robot: &Robot, r: &Analysed) {
    for lp in &r.built().chain.link_pulleys {
        let Some(p) = r.ext().pulleys.get(lp.pulley) else {
            continue;
        };
        let arm = robot.joint_name(lp.arm).to_string();
        doc.set_attr(p.node, "link", "joint", &arm);
        if lp.flip {
            flip_wraps(doc, r, &p.name.value);
        }
    }
}

/// Flips `sense` of every wrap on pulley `name`.
fn flip_wraps(doc: &mut Document, r: &Analysed, name: &str) {
    let wraps: Vec<NodeId> = r
        .ext()
        .tendons
        .iter()
        .flat_map(|(_, t)| {
            doc.child_elements(t.node)
                .map(|(id, _)| id)
                .collect::<Vec<_>>()
        })
        .filter(|&id| {
            doc.element(id)
                .is_some_and(|e| e.local_name() == "wrap" && e.attr_value("pulley") == Some(name))
        })
        .collect();
    for id in wraps {
        let flipped = doc
            .element(id)
            .and_then(|e| e.attr_value("sense"))
            .map(|v| if v.trim() == "-" { "+" } else { "-" });
        if let Some(v) = flipped {
            doc.set_attr(id, "sense", "sense", v);
        }
    }
}
