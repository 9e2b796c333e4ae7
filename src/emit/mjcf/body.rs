//! The MJCF document: compiler settings, assets, the body tree with
//! joints, inertials and geoms, mimic equalities and actuators.

use super::assets::Meshes;
use super::names::NameSet;
use super::parts::Parts;
use super::physics::BodyInertial;
use super::{Inputs, Options, Validated, actuator, pulleys, spatial, tendons};
use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::emit::xml::{El, end_start_tag, end_tag_at, end_tag_len};
use crate::kinematics::math::{Vec3, rpy_to_quat, z_to};
use crate::model::{Geometry, Handle, Joint, JointKind, Limit, Link, Pose, Robot, Shape, Visual};
use std::collections::BTreeMap;

/// The whole document and how deep it nests ([`El::open_depth`] of the
/// elements written: the bodies are text inside `<worldbody>`).
pub fn document(
    v: &Validated<'_>,
    meshes: &Meshes,
    inputs: &Inputs<'_>,
    opts: &Options,
    diags: &mut Vec<Diagnostic>,
) -> (El, usize) {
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
    let (world, bodies_deep) = b.worldbody();
    root.push(world);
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
    // <mujoco> is 1 deep, <worldbody> 2, a root body with children 3.
    let depth = match bodies_deep {
        0 => root.open_depth(),
        n => root.open_depth().max(n + 2),
    };
    (root, depth)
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
            .material(&m.name.value)
            .and_then(|h| robot.materials.get(h));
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
    /// written as text as the tree is walked (any depth, no recursion, no
    /// element tree of the whole model), and how many bodies deep the
    /// deepest body with children is (0: none).
    ///
    /// Each body's own elements are built and written children-first (the
    /// order the joint names are claimed in), into one buffer; the nesting
    /// is then written from it in document order.
    fn worldbody(&mut self) -> (El, usize) {
        let robot = self.v.robot;
        let tree = &self.v.tree;
        let child_links = |l: Handle<Link>| {
            tree.children_of(l)
                .iter()
                .filter_map(|jh| robot.joints.get(*jh).and_then(|j| j.child))
        };
        // Pre-order of the links that become bodies, with how many bodies
        // deep each is (a root 1; a `world` link 0, no body).
        let mut order: Vec<(Handle<Link>, usize)> = Vec::new();
        let mut stack: Vec<(Handle<Link>, usize)> = tree
            .roots
            .iter()
            .rev()
            .map(|&r| (r, usize::from(!tree.is_world(robot, r))))
            .collect();
        while let Some((l, level)) = stack.pop() {
            order.push((l, level));
            let first = stack.len();
            stack.extend(child_links(l).map(|c| (c, level + 1)));
            if let Some(kids) = stack.get_mut(first..) {
                kids.reverse();
            }
        }
        let has_kids = |l: Handle<Link>| child_links(l).next().is_some();
        // A body with children is never written empty, so the deepest of
        // them nests at least this deep. Past MuJoCo's bound the document
        // is refused ([`super::emit`]): its bodies are still built (their
        // findings and joint names are the same), but not written.
        let floor = order
            .iter()
            .filter(|&&(l, _)| !tree.is_world(robot, l) && has_kids(l))
            .map(|&(_, level)| level)
            .max()
            .unwrap_or(0);
        let refused = floor + 2 > super::MUJOCO_MAX_OPEN_DEPTH;
        let (text, deepest) = if refused {
            (String::new(), self.depth_only(&order, has_kids))
        } else {
            let (own, spans) = self.own_text(&order);
            nest(&order, &own, &spans, has_kids)
        };
        let mut world = El::new("worldbody");
        for c in std::mem::take(&mut self.world_extras) {
            world.push(c);
        }
        if !text.is_empty() {
            world = world.raw(text);
        }
        (world, deepest)
    }

    /// Each body's start tag and its own elements, children first (the
    /// reverse of `order`), and where they are in the text (start, end of
    /// the start tag, end; whether it has elements of its own).
    fn own_text(&mut self, order: &[(Handle<Link>, usize)]) -> (String, Vec<BodySpan>) {
        let robot = self.v.robot;
        let mut own = String::new();
        let mut spans: Vec<BodySpan> = vec![None; robot.links.len()];
        for (done, &(l, level)) in order.iter().rev().enumerate() {
            if self.v.tree.is_world(robot, l) {
                continue;
            }
            if done == SAMPLE_BODIES {
                own.reserve(extrapolate(own.len(), done, order.len()));
            }
            let el = self.body(l);
            let has_own = el.has_children();
            let start = own.len();
            // <mujoco> is at depth 0, <worldbody> 1, a root body 2.
            el.render_start_at(&mut own, level + 1);
            let tag = own.len();
            el.render_children_at(&mut own, level + 2);
            if let Some(slot) = spans.get_mut(l.index()) {
                *slot = Some(([start, tag, own.len()], has_own));
            }
        }
        (own, spans)
    }

    /// The bodies built in [`Bodies::own_text`]'s order, not written: how
    /// deep the deepest body written with an end tag is ([`nest`]'s).
    fn depth_only(
        &mut self,
        order: &[(Handle<Link>, usize)],
        has_kids: impl Fn(Handle<Link>) -> bool,
    ) -> usize {
        let mut deepest = 0;
        for &(l, level) in order.iter().rev() {
            if self.v.tree.is_world(self.v.robot, l) {
                continue;
            }
            if self.body(l).has_children() || has_kids(l) {
                deepest = deepest.max(level);
            }
        }
        deepest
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
            Shape::Mesh(m) => {
                let a = self.meshes.lookup(&m.filename.value, m.scale)?;
                el.set("type", "mesh");
                el.set("mesh", &a.name);
            }
        }
        set_pose(&mut el, origin);
        Some(el)
    }
}

/// The body tree's text from each body's written parts (`spans` into
/// `own`, by link), nested in the pre-order `order` (link, level), and
/// the level of the deepest body with children.
/// How many bodies are written before the rest are given room at their
/// average size ([`extrapolate`]).
const SAMPLE_BODIES: usize = 64;

/// Room for `total - done` more bodies at the average size of the `done`
/// written in `len` bytes, and an eighth more: a large tree's text is then
/// grown once or twice, not copied at every doubling (each copy touches
/// fresh pages, 2.5 µs a page on the benchmark machine).
fn extrapolate(len: usize, done: usize, total: usize) -> usize {
    let rest = total.saturating_sub(done);
    let per = len / done.max(1);
    per.saturating_mul(rest).saturating_add(len / 8)
}

/// Where a body's text is in [`Bodies::own_text`]'s buffer (start, end of
/// the start tag, end) and whether it has elements of its own; `None` for
/// a link that is no body.
type BodySpan = Option<([usize; 3], bool)>;

fn nest(
    order: &[(Handle<Link>, usize)],
    own: &str,
    spans: &[BodySpan],
    has_kids: impl Fn(Handle<Link>) -> bool,
) -> (String, usize) {
    // Room for exactly what is written at most: the bodies' own text, and
    // each body's `>` or `/>` and end tag.
    let tags: usize = order
        .iter()
        .map(|&(_, level)| 3 + end_tag_len("body", level + 1))
        .sum();
    let mut text = String::with_capacity(own.len() + tags);
    let mut deepest = 0;
    // The levels of the bodies still open.
    let mut open: Vec<usize> = Vec::new();
    for &(l, level) in order {
        while open.last().is_some_and(|&o| o >= level) {
            if let Some(o) = open.pop() {
                end_tag_at(&mut text, "body", o + 1);
            }
        }
        let Some(Some(([start, tag, end], has_own))) = spans.get(l.index()).copied() else {
            continue;
        };
        text.push_str(own.get(start..tag).unwrap_or_default());
        let kids = has_kids(l);
        let empty = !has_own && !kids;
        end_start_tag(&mut text, empty);
        if empty {
            continue;
        }
        deepest = deepest.max(level);
        text.push_str(own.get(tag..end).unwrap_or_default());
        if kids {
            open.push(level);
        } else {
            end_tag_at(&mut text, "body", level + 1);
        }
    }
    while let Some(o) = open.pop() {
        end_tag_at(&mut text, "body", o + 1);
    }
    (text, deepest)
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
            if let (Some(n), Some(c)) = (&m.name, m.color()) {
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
    if let Some(rgba) = m.color() {
        el.set_nums("rgba", &rgba);
        return el;
    }
    let Some(name) = &m.name else { return el };
    let global = robot
        .material(&name.value)
        .and_then(|h| robot.materials.get(h));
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
