//! The MJCF document: compiler settings, assets, the body tree with
//! joints, inertials and geoms, mimic equalities and actuators.

use super::assets::Meshes;
use super::names::NameSet;
use super::parts::Parts;
use super::physics::BodyInertial;
use super::{Inputs, Options, Validated, actuator, pulleys, spatial, tendons};
use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::emit::xml::El;
use crate::kinematics::math::{Vec3, rpy_to_quat, z_to};
use crate::model::{Geometry, Handle, Joint, JointKind, Limit, Link, Pose, Robot, Shape, Visual};
use std::collections::BTreeMap;

/// The whole document.
pub fn document(
    v: &Validated<'_>,
    meshes: &Meshes,
    inputs: &Inputs<'_>,
    opts: &Options,
    diags: &mut Vec<Diagnostic>,
) -> El {
    let robot = v.robot;
    let name = robot
        .name
        .as_ref()
        .map_or(inputs.fallback_name, |n| n.value.as_str());
    let mut root = El::new("mujoco").attr("model", name);
    root.push(
        El::new("compiler")
            .attr("angle", "radian")
            .attr("autolimits", "true")
            .attr("inertiafromgeom", "false"),
    );
    if !meshes.assets.is_empty() {
        // Mesh inertia is never used (inertiafromgeom="false"), but MuJoCo
        // still computes it; "shell" does not fail on thin, open meshes.
        root.push(El::new("default").child(El::new("mesh").attr("inertia", "shell")));
    }
    let asset = assets_el(robot, meshes);
    if asset.has_children() {
        root.push(asset);
    }
    let mut joints = NameSet::with(robot.joints.values().map(|j| j.name.value.as_str()));
    let spatial = inputs
        .analysis
        .filter(|_| opts.spatial_tendons)
        .and_then(|r| spatial::plan(robot, r, |l| v.tree.is_world(robot, l), diags));
    let (pulley_geoms, world_extras) = match (&spatial, inputs.analysis) {
        (Some(s), _) => (s.extras.clone(), s.world.clone()),
        (None, Some(r)) if opts.pulley_geoms => (
            pulleys::geoms(robot, r, |l| v.tree.is_world(robot, l)),
            Vec::new(),
        ),
        _ => (Vec::new(), Vec::new()),
    };
    let mut b = Bodies {
        v,
        meshes,
        opts,
        colours: visual_colours(robot),
        pulley_geoms,
        world_extras,
        joints: &mut joints,
        analysis: inputs.analysis,
        diags,
    };
    root.push(b.worldbody());
    let mut parts = Parts::default();
    actuator::actuators(robot, &v.omitted, &mut parts, b.diags);
    if let Some(r) = inputs.analysis {
        tendons::add(robot, r, spatial.as_ref(), &mut parts, b.diags);
    }
    push_section(&mut root, "tendon", parts.tendons);
    let mut eq = mimic_equalities(robot, &v.omitted.equalities, b.diags);
    for e in parts.equalities {
        eq.push(e);
    }
    if eq.has_children() {
        root.push(eq);
    }
    push_section(&mut root, "actuator", parts.actuators);
    root
}

/// The document's text.
pub fn render(root: &El) -> String {
    // No `--` inside: XML comments may not contain it (the banner used to
    // quote the command line, which made every document ill-formed).
    let mut text = String::from("<!-- written by capstan convert (MJCF) -->\n");
    root.render_into(&mut text);
    text
}

/// Adds `<name>` with `children` unless there are none.
fn push_section(root: &mut El, name: &'static str, children: Vec<El>) {
    if children.is_empty() {
        return;
    }
    let mut el = El::new(name);
    for c in children {
        el.push(c);
    }
    root.push(el);
}

fn assets_el(robot: &Robot, meshes: &Meshes) -> El {
    let mut asset = El::new("asset");
    for m in robot.materials.values() {
        let first = robot
            .material_names
            .get(&m.name.value)
            .and_then(|h| robot.materials.get(*h));
        if let (Some(rgba), true) = (m.color, first.is_some_and(|f| std::ptr::eq(f, m))) {
            asset.push(
                El::new("material")
                    .attr("name", &m.name.value)
                    .attr_nums("rgba", &rgba),
            );
        }
    }
    for a in &meshes.assets {
        let mut el = El::new("mesh")
            .attr("name", &a.name)
            .attr("file", a.file.to_string_lossy());
        if a.scale != [1.0; 3] {
            el.set_nums("scale", &a.scale);
        }
        asset.push(el);
    }
    asset
}

struct Bodies<'a, 'v> {
    v: &'a Validated<'v>,
    meshes: &'a Meshes,
    opts: &'a Options,
    joints: &'a mut NameSet,
    /// Colours defined inside visuals, by material name ([`visual_colours`]).
    colours: BTreeMap<&'v str, [f64; 4]>,
    /// `--pulley-geoms` cylinders, or the spatial tendons' geoms and
    /// sites, per link index.
    pulley_geoms: Vec<Vec<El>>,
    /// The spatial tendons' geoms and sites on a `world` link.
    world_extras: Vec<El>,
    /// The tendon extension's analysis (its springs go on the joints).
    analysis: Option<&'a crate::analysis::Analysed>,
    diags: &'a mut Vec<Diagnostic>,
}

impl Bodies<'_, '_> {
    /// `<worldbody>`: root links (or the children of a `world` link),
    /// built children-first so any depth works without recursion.
    fn worldbody(&mut self) -> El {
        let robot = self.v.robot;
        let tree = &self.v.tree;
        // Pre-order of the links that become bodies.
        let mut order: Vec<Handle<Link>> = Vec::new();
        let mut stack: Vec<Handle<Link>> = tree.roots.iter().rev().copied().collect();
        while let Some(l) = stack.pop() {
            order.push(l);
            for jh in tree.children_of(l).iter().rev() {
                if let Some(c) = robot.joints.get(*jh).and_then(|j| j.child) {
                    stack.push(c);
                }
            }
        }
        let mut built: Vec<Option<El>> = vec![None; robot.links.len()];
        let mut world = El::new("worldbody");
        let mut world_children: Vec<El> = Vec::new();
        for &l in order.iter().rev() {
            let mut kids: Vec<El> = Vec::new();
            for jh in tree.children_of(l) {
                let child = robot.joints.get(*jh).and_then(|j| j.child);
                if let Some(el) = child
                    .and_then(|c| built.get_mut(c.index()))
                    .and_then(Option::take)
                {
                    kids.push(el);
                }
            }
            if tree.is_world(robot, l) {
                world_children.splice(0..0, kids);
                continue;
            }
            let mut el = self.body(l);
            for k in kids {
                el.push(k);
            }
            if tree.parent_of(l).is_none() {
                world_children.insert(0, el);
            } else if let Some(slot) = built.get_mut(l.index()) {
                *slot = Some(el);
            }
        }
        for c in std::mem::take(&mut self.world_extras) {
            world.push(c);
        }
        for c in world_children {
            world.push(c);
        }
        world
    }

    /// One body without its children.
    fn body(&mut self, l: Handle<Link>) -> El {
        let robot = self.v.robot;
        let tree = &self.v.tree;
        let mut el = El::new("body").attr("name", robot.link_name(l));
        let parent_joint = tree.parent_of(l).and_then(|j| robot.joints.get(j));
        if let Some(j) = parent_joint {
            set_pose(&mut el, &j.origin);
        }
        if let Some(Some(i)) = self.v.inertials.get(l.index()) {
            if let Some(ie) = inertial_el(i) {
                el.push(ie);
            }
        }
        let top = parent_joint
            .and_then(|j| j.parent)
            .is_none_or(|p| tree.is_world(robot, p));
        match parent_joint {
            Some(j) => {
                let spring = tree.parent_of(l).and_then(|h| self.analysis?.spring_on(h));
                self.joints_of(&mut el, j, top, spring);
            }
            None if self.opts.floating_base => {
                let name = self
                    .joints
                    .claim(&format!("{}_free_joint", robot.link_name(l)));
                el.push(El::new("freejoint").attr("name", name));
            }
            None => {}
        }
        if let Some(link) = robot.links.get(l) {
            self.geoms(&mut el, link);
        }
        if let Some(extra) = self.pulley_geoms.get_mut(l.index()) {
            for g in extra.drain(..) {
                el.push(g);
            }
        }
        el
    }

    /// The MJCF joints for a URDF joint (none for fixed).
    /// `spring`: the 1.1 spring (stiffness, rest) of a hinge or slide.
    fn joints_of(&mut self, el: &mut El, j: &Joint, top: bool, spring: Option<(f64, f64)>) {
        let name = j.name.value.as_str();
        // A joint whose <limit> a finding left out is written unlimited.
        let limit = j
            .limit
            .as_ref()
            .filter(|_| !self.v.omitted.limits.contains(&j.node));
        let sprung = |e: El| with_spring(e, spring);
        match j.kind {
            Some(JointKind::Revolute) => {
                el.push(sprung(scalar(j, "hinge", name, j.axis, [limit; 2])));
            }
            Some(JointKind::Continuous) => {
                el.push(sprung(scalar(j, "hinge", name, j.axis, [None, limit])));
            }
            Some(JointKind::Prismatic) => {
                el.push(sprung(scalar(j, "slide", name, j.axis, [limit; 2])));
            }
            Some(JointKind::Fixed) if top && self.opts.floating_base => {
                let n = self.joints.claim(&format!("{name}_free_joint"));
                el.push(El::new("freejoint").attr("name", n));
            }
            Some(JointKind::Fixed) | None => {}
            Some(JointKind::Floating) if top => el.push(El::new("freejoint").attr("name", name)),
            Some(JointKind::Floating) => {
                self.diags.push(
                    Diagnostic::new(
                        codes::MJCF_APPROXIMATED,
                        format!(
                            "joint `{name}`: MuJoCo allows free joints only on top-level bodies; written as slides `{name}_TX/_TY/_TZ` and a ball `{name}_ball`"
                        ),
                    )
                    .at(j.span),
                );
                for (suffix, axis) in [
                    ("_TX", [1.0, 0.0, 0.0]),
                    ("_TY", [0.0, 1.0, 0.0]),
                    ("_TZ", [0.0, 0.0, 1.0]),
                ] {
                    let n = self.joints.claim(&format!("{name}{suffix}"));
                    el.push(scalar(j, "slide", &n, axis, [None, j.limit.as_ref()]));
                }
                let n = self.joints.claim(&format!("{name}_ball"));
                el.push(with_dynamics(
                    El::new("joint").attr("name", n).attr("type", "ball"),
                    j,
                ));
            }
            Some(JointKind::Planar) => {
                let q = z_to(&Vec3::from(j.axis).normalize());
                let u = q * Vec3::x();
                let v = q * Vec3::y();
                let n = Vec3::from(j.axis);
                for (suffix, kind, axis) in [
                    ("_TX", "slide", u),
                    ("_TY", "slide", v),
                    ("_RZ", "hinge", n),
                ] {
                    let nm = self.joints.claim(&format!("{name}{suffix}"));
                    el.push(scalar(
                        j,
                        kind,
                        &nm,
                        [axis.x, axis.y, axis.z],
                        [None, j.limit.as_ref()],
                    ));
                }
            }
        }
    }

    fn geoms(&mut self, el: &mut El, link: &Link) {
        for c in &link.collisions {
            if let Some(g) = c.geometry.as_ref().and_then(|g| self.geom(g, &c.origin)) {
                el.push(g);
            }
        }
        if self.opts.no_visual {
            return;
        }
        let omitted = &self.v.omitted;
        for vis in link
            .visuals
            .iter()
            .filter(|v| !omitted.visuals.contains(&v.node))
        {
            let Some(g) = vis
                .geometry
                .as_ref()
                .and_then(|g| self.geom(g, &vis.origin))
            else {
                continue;
            };
            let g = g
                .attr("contype", "0")
                .attr("conaffinity", "0")
                .attr("group", "1")
                .attr("density", "0");
            if omitted.colours.contains(&vis.node) {
                el.push(g);
            } else {
                el.push(colour(g, self.v.robot, &self.colours, vis));
            }
        }
    }

    /// A geom for a URDF shape (`None`: its mesh was skipped).
    fn geom(&self, g: &Geometry, origin: &Pose) -> Option<El> {
        let mut el = El::new("geom");
        match &g.shape {
            Shape::Box { size } => {
                el.set("type", "box");
                el.set_nums("size", &size.map(|s| s / 2.0));
            }
            Shape::Cylinder { radius, length } => {
                el.set("type", "cylinder");
                el.set_nums("size", &[*radius, length / 2.0]);
            }
            Shape::Capsule { radius, length } => {
                el.set("type", "capsule");
                el.set_nums("size", &[*radius, length / 2.0]);
            }
            Shape::Sphere { radius } => {
                el.set("type", "sphere");
                el.set_num("size", *radius);
            }
            Shape::Mesh { filename, scale } => {
                let a = self.meshes.lookup(&filename.value, *scale)?;
                el.set("type", "mesh");
                el.set("mesh", &a.name);
            }
        }
        set_pose(&mut el, origin);
        Some(el)
    }
}

/// `pos` and `quat` (w x y z) of a URDF origin, left out when identity.
fn set_pose(el: &mut El, o: &Pose) {
    if o.xyz != [0.0; 3] {
        el.set_nums("pos", &o.xyz);
    }
    if o.rpy != [0.0; 3] {
        let q = rpy_to_quat(o.rpy);
        el.set_nums("quat", &[q.w, q.i, q.j, q.k]);
    }
}

/// `<inertial>` in the body frame (`None` when there is nothing to say).
fn inertial_el(i: &BodyInertial) -> Option<El> {
    let m = &i.inertia;
    if i.mass == 0.0 && m.iter().all(|&x| x == 0.0) {
        return None;
    }
    let mut el = El::new("inertial")
        .attr_nums("pos", &i.pos)
        .attr_num("mass", i.mass);
    // Rotating into the body frame leaves rounding noise (~1e-17 of the
    // trace) in the off-diagonal terms; such terms are written as 0.
    let noise = 1e-15 * m.trace().abs();
    let off = [m[(0, 1)], m[(0, 2)], m[(1, 2)]].map(|x| if x.abs() <= noise { 0.0 } else { x });
    if off == [0.0; 3] {
        el.set_nums("diaginertia", &[m[(0, 0)], m[(1, 1)], m[(2, 2)]]);
    } else {
        el.set_nums(
            "fullinertia",
            &[m[(0, 0)], m[(1, 1)], m[(2, 2)], off[0], off[1], off[2]],
        );
    }
    Some(el)
}

/// A hinge or slide with the URDF joint's dynamics, its range from
/// `[range, forces][0]` and its actuator force range from `[1]`.
fn scalar(j: &Joint, kind: &str, name: &str, axis: [f64; 3], limits: [Option<&Limit>; 2]) -> El {
    let [range, forces] = limits;
    let mut el = El::new("joint")
        .attr("name", name)
        .attr("type", kind)
        .attr_nums("axis", &axis);
    if let Some(l) = range {
        let lo = l.lower.as_ref().map_or(0.0, |n| n.value);
        let hi = l.upper.as_ref().map_or(0.0, |n| n.value);
        if lo < hi {
            el.set_nums("range", &[lo, hi]);
        }
    }
    if let Some(e) = forces
        .and_then(|l| l.effort.as_ref())
        .map(|e| e.value.abs())
    {
        if e > 0.0 {
            el.set_nums("actuatorfrcrange", &[-e, e]);
        }
    }
    with_dynamics(el, j)
}

/// A 1.1 spring on a hinge or slide: `stiffness` K and `springref` Q0
/// (left out when 0), MuJoCo's qfrc_spring = −K (q − Q0)
/// (docs/mjcf-equilibrium.md). No `ref`: qpos0 stays 0.
fn with_spring(mut el: El, spring: Option<(f64, f64)>) -> El {
    if let Some((k, rest)) = spring.filter(|(k, _)| *k > 0.0) {
        el.set_num("stiffness", k);
        if rest != 0.0 {
            el.set_num("springref", rest);
        }
    }
    el
}

fn with_dynamics(mut el: El, j: &Joint) -> El {
    if let Some(d) = &j.dynamics {
        if let Some(v) = d.damping.as_ref().map(|n| n.value).filter(|v| *v > 0.0) {
            el.set_num("damping", v);
        }
        if let Some(v) = d.friction.as_ref().map(|n| n.value).filter(|v| *v > 0.0) {
            el.set_num("frictionloss", v);
        }
    }
    el
}

/// The first colour each material name gets inside a visual, in link
/// order: with the top-level materials, MuJoCo's importer's table
/// (`xml_urdf.cc`, `MakeMaterials`: every named `<material>` with a
/// `<color>`, wherever it is, the first one of a name kept), which lets a
/// visual refer by name to a colour defined in another link's visual.
fn visual_colours(robot: &Robot) -> BTreeMap<&str, [f64; 4]> {
    let mut out = BTreeMap::new();
    for l in robot.links.values() {
        for m in l.visuals.iter().filter_map(|v| v.material.as_ref()) {
            if let (Some(n), Some(c)) = (&m.name, m.color) {
                out.entry(n.value.as_str()).or_insert(c);
            }
        }
    }
    out
}

/// A visual's colour: its inline `rgba`, else its top-level material, else
/// a colour of that name defined in another visual (as MuJoCo's importer).
fn colour(mut el: El, robot: &Robot, inline: &BTreeMap<&str, [f64; 4]>, vis: &Visual) -> El {
    let Some(m) = &vis.material else { return el };
    if let Some(rgba) = m.color {
        el.set_nums("rgba", &rgba);
        return el;
    }
    let Some(name) = &m.name else { return el };
    let global = robot
        .material_names
        .get(&name.value)
        .and_then(|h| robot.materials.get(*h));
    if let Some(g) = global.filter(|g| g.color.is_some()) {
        el.set("material", &g.name.value);
    } else if let Some(rgba) = inline.get(name.value.as_str()) {
        el.set_nums("rgba", rgba);
    }
    el
}

/// `<equality>`: one `<joint>` per usable URDF mimic, but those `omitted`
/// (their findings say so).
fn mimic_equalities(
    robot: &Robot,
    omitted: &std::collections::BTreeSet<crate::xml::NodeId>,
    diags: &mut Vec<Diagnostic>,
) -> El {
    let mut eq = El::new("equality");
    for j in robot.joints.values() {
        let Some(m) = &j.mimic else { continue };
        if omitted.contains(&j.node) {
            continue;
        }
        let leader = m.joint.and_then(|h| robot.joints.get(h));
        let scalar_kind = |k: Option<JointKind>| k.is_some_and(JointKind::is_scalar);
        let usable = leader
            .filter(|l| scalar_kind(l.kind) && scalar_kind(j.kind) && l.name.value != j.name.value);
        let Some(leader) = usable else {
            let target = m.joint_name.as_ref().map_or("?", |n| n.value.as_str());
            diags.push(
                Diagnostic::new(
                    codes::MJCF_MIMIC_SKIPPED,
                    format!(
                        "joint `{}` mimics `{target}`: no equality written (both must be revolute, continuous or prismatic joints of the robot)",
                        j.name.value
                    ),
                )
                .at(m.span),
            );
            continue;
        };
        let mult = m.multiplier.as_ref().map_or(1.0, |n| n.value);
        let off = m.offset.as_ref().map_or(0.0, |n| n.value);
        eq.push(
            El::new("joint")
                .attr("name", format!("{}_mimic", j.name.value))
                .attr("joint1", &j.name.value)
                .attr("joint2", &leader.name.value)
                .attr_nums("polycoef", &[off, mult, 0.0, 0.0, 0.0]),
        );
    }
    eq
}
