//! T024: the straight segments of `crate::analysis::route` against the
//! links' collision geometry (issue 16 part 2): primitives and meshes, with
//! parry's ray casts and point projections, over a deterministic sample of
//! configurations within the joint limits (mimic joints and the mimics the
//! passive tendons make follow their leaders).

use crate::analysis::{kin, route};
use crate::diag::{Diagnostic, codes};
use crate::kinematics::math::{Iso3, Point3, iso_from_xyz_rpy};
use crate::lint::context::LintContext;
use crate::lint::declare_rule;
use crate::model::{Handle, JointKind, Link, Pulley, Robot, Shape};
use crate::source::Reader;
use parry3d_f64::bounding_volume::{Aabb, BoundingVolume};
use parry3d_f64::query::{PointQueryWithLocation, Ray, RayCast};
use parry3d_f64::shape::{
    Ball, Capsule, Cuboid, Cylinder, Shape as Solid3, TriMesh as Mesh3, TriMeshFlags,
};
use std::collections::{BTreeSet, HashMap};
use std::f64::consts::FRAC_PI_2;
use std::path::PathBuf;
use std::sync::Arc;

/// Random configurations checked besides zero and the limits' corners, by
/// default (`--clearance-samples N`).
pub const SAMPLES: usize = crate::lint::context::CLEARANCE_SAMPLES;
/// The most random configurations `--clearance-samples` takes.
pub const MAX_SAMPLES: usize = 10_000;
/// Joints whose limits' corners are all checked (2^8 = 256 configurations).
pub const CORNER_JOINTS: usize = 8;
/// A segment passes through a shape when it goes deeper than this (m):
/// touching the surface is clearance.
pub const DEPTH_TOL: f64 = 1e-6;
/// Segment–shape pairs past which the rule does not run (X005): the work
/// is pairs × configurations (at most 1 + 2^8 + `MAX_SAMPLES`), bounded
/// for any input.
pub const MAX_PAIRS: usize = 1_000_000;
/// Triangles of the collision meshes (each distinct file and scale once)
/// past which the rule does not run (X005): each is held with its bounding
/// tree, and a query on a mesh costs the log of its triangles.
pub const MAX_MESH_TRIANGLES: usize = 1_000_000;
/// Surface crossings of one segment with one mesh followed; past them the
/// rest of the segment is one piece.
const MAX_CROSSINGS: usize = 64;
/// Seed of the random sample (the same configurations on every run).
const SEED: u64 = 0x5eed_c1ea_4a0c_e016;

declare_rule! {
    /// A tendon segment passes through the collision geometry of another link.
    ///
    /// ## What it checks
    /// Between two pulleys a tendon runs straight (the common tangent of the two pulleys, or
    /// through the user's `<capstan:via>` points; docs/mjcf.md, "Spatial tendons"). Each such
    /// segment is checked against the `<collision>` boxes, cylinders, spheres, capsules and
    /// meshes of every link except the segment's own carrier and the links on either side of
    /// its two pulleys' joints (a pulley sits in its joint, which both links' shapes usually
    /// enclose: real fingers route tendons inside their phalanges).
    ///
    /// A mesh (binary or ASCII STL, OBJ, COLLADA `.dae`) is found the way `mesh-not-found`
    /// (U028) finds it, and scaled by its `scale`; it is taken as a closed surface, turned outward if
    /// its triangles wind inward, and the segment goes through it where a piece of it between
    /// two crossings of the surface lies inside. A mesh that does not resolve (U028 reports
    /// it), cannot be read or is not a mesh capstan reads (MuJoCo's `.msh`; `convert --to
    /// mjcf` reports those, M005) is left out of this check, silently.
    ///
    /// The check runs at the zero configuration, at every corner of the limits of the first
    /// 8 movable joints, and at 32 random configurations within the limits
    /// (`--clearance-samples N` sets how many, at most 10,000; a fixed seed: the same on every
    /// run); a continuous joint ranges over ±π. A mimic joint is not sampled: it takes
    /// `multiplier · leader + offset`; so is a joint that passive tendons tie to one other
    /// joint (the `<mimic>` the URDF writer makes of it). Passive constraints among three or
    /// more joints are not followed: those joints are sampled independently, so a finding
    /// may be at a configuration the tendons do not allow. The warning names the tendon, the
    /// two pulleys, the link and the first configuration found where the segment goes more
    /// than 1 µm into the shape. The segments from the first end and to the last end are not
    /// checked: where those ends sit is capstan's choice, not the file's.
    ///
    /// The work is bounded for any input: past 1,000,000 segment–collision pairs, or
    /// 1,000,000 triangles of collision meshes, the check is not run and X005
    /// (`check-not-run`) says so at the first routed tendon.
    ///
    /// ## Why
    /// A tendon cannot run through a solid link: the real tendon rubs or is cut, and the
    /// routing (or the collision geometry) is wrong. A warning, not an error: the analysis
    /// (A, the statics) does not depend on the collision shapes, which are often coarse
    /// envelopes, so the outputs stay as correct as the routing; MuJoCo does not collide
    /// tendons with geoms and simulates the file either way.
    ///
    /// ## Example
    /// ```xml
    /// <robot name="r" xmlns:capstan="urn:capstan:tendon:1">
    ///   <link name="base"/>
    ///   <link name="l1"><inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>
    ///   <joint name="j1" type="revolute">
    ///     <parent link="base"/><child link="l1"/><axis xyz="0 1 0"/>
    ///     <limit lower="-1" upper="1" effort="1" velocity="1"/>
    ///   </joint>
    ///   <link name="l2"><inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial></link>
    ///   <joint name="j2" type="revolute">
    ///     <parent link="l1"/><child link="l2"/><origin xyz="0.1 0 0"/><axis xyz="0 1 0"/>
    ///     <limit lower="-1" upper="1" effort="1" velocity="1"/>
    ///   </joint>
    ///   <link name="bar">
    ///     <collision><origin xyz="0.05 0 0"/><geometry><box size="0.01 0.05 0.04"/></geometry></collision>
    ///   </link>
    ///   <joint name="weld" type="fixed"><parent link="base"/><child link="bar"/></joint>
    ///   <capstan:drive joint="j1" name="m1"/>
    ///   <capstan:drive joint="j2" name="m2"/>
    ///   <capstan:pulley name="p1" joint="j1" radius="0.01"/>
    ///   <capstan:pulley name="p2" joint="j2" radius="0.01" fixed_to="l2"/>
    ///   <capstan:tendon name="t" type="open">
    ///     <capstan:wrap pulley="p1" sense="+"/>
    ///     <capstan:wrap pulley="p2" sense="+"/>
    ///   </capstan:tendon>
    /// </robot>
    /// ```
    /// The bar, welded to the base, crosses the tendon's path from `p1` to `p2` at zero.
    ///
    /// ## Fix
    /// Route the tendon around the link (`<capstan:via>` points, another pulley), or correct the
    /// link's collision geometry if it is larger than the part.
    ///
    /// ## check_urdf
    /// Accepts the file: urdfdom ignores elements in other namespaces.
    pub static RULE = {
        code: codes::TENDON_CLEARANCE,
        name: "tendon-clearance",
        check_urdf: Accepts,
        check: Some(check),
    }
}

/// One collision shape: its link and pose in the link's frame.
struct Solid {
    link: Handle<Link>,
    pose: Iso3,
    shape: Arc<dyn Solid3>,
    /// The same shape when it is a triangle mesh (a surface: inside is
    /// found between crossings, by its pseudo-normals).
    mesh: Option<Arc<Mesh3>>,
}

/// A segment to check: tendon, its link, ends and the links it may touch.
struct Piece<'a> {
    tendon: usize,
    seg: &'a route::Segment,
    pulleys: [Handle<Pulley>; 2],
    allowed: Vec<Handle<Link>>,
}

/// Why the check was not run (X005).
enum NotRun {
    Pairs { pieces: usize, shapes: usize },
    Triangles(usize),
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(a) = cx.analysis else { return };
    let Ok(complete) = a.complete() else { return };
    let routes = route::routes(cx.robot, a);
    let pieces = pieces(cx.robot, a, &routes);
    let ext = a.ext();
    let tendon_of = |i: usize| {
        routes
            .tendons
            .get(i)
            .and_then(|tr| ext.tendons.get(tr.tendon))
    };
    let Some(first) = pieces.first().and_then(|p| tendon_of(p.tendon)) else {
        return;
    };
    let shapes = collision_count(cx.robot);
    if shapes == 0 {
        return;
    }
    let solids = if pieces.len().saturating_mul(shapes) > MAX_PAIRS {
        Err(NotRun::Pairs {
            pieces: pieces.len(),
            shapes,
        })
    } else {
        solids(cx)
    };
    let solids = match solids {
        Ok(s) => s,
        Err(why) => {
            out.push(not_run(&why).at(first.span));
            return;
        }
    };
    let Ok(k) = kin::robot_kin(cx.robot, &[], &[]) else {
        return;
    };
    let follow = followers(cx.robot, &k, &complete.plan(cx.robot).mimics);
    let configs = configurations(cx.robot, &k, cx.clearance_samples, &follow);
    let mut hits = scan(cx.robot, &k, &configs, &pieces, &solids);
    hits.sort_by_key(|h| h.0);
    for ((tendon, ..), [p1, p2], link, at) in hits {
        let Some(t) = tendon_of(tendon) else {
            continue;
        };
        let pulley = |h: Handle<Pulley>| ext.pulleys.get(h).map_or("?", |p| p.name.value.as_str());
        let link = cx
            .robot
            .links
            .get(link)
            .map_or("?", |l| l.name.value.as_str());
        out.push(
            Diagnostic::new(
                codes::TENDON_CLEARANCE,
                format!(
                    "tendon `{}` passes through the collision geometry of link `{link}` between pulleys `{}` and `{}` {at}",
                    t.name.value,
                    pulley(p1),
                    pulley(p2),
                ),
            )
            .at(t.span)
            .help("route the tendon around the link (via points, another pulley) or correct the link's collision geometry"),
        );
    }
}

/// X005: the clearance check was not run, and why.
fn not_run(why: &NotRun) -> Diagnostic {
    let because = match *why {
        NotRun::Pairs { pieces, shapes } => format!(
            "{pieces} tendon segments × {shapes} collision shapes = {} pairs, past its bound of {MAX_PAIRS}",
            pieces.saturating_mul(shapes)
        ),
        NotRun::Triangles(n) => format!(
            "the collision meshes have {n} triangles or more, past its bound of {MAX_MESH_TRIANGLES}"
        ),
    };
    Diagnostic::new(
        codes::CHECK_NOT_RUN,
        format!("tendon-clearance (T024) was not run: {because}"),
    )
    .help("the bound keeps lint's work finite on any file (docs/limits.md); check the clearance on a smaller model, or simplify the collision geometry")
}

/// A finding: (tendon, pulleys, link) key, the pulleys, the link and the
/// configuration where the segment first went through.
type Hit = (
    (usize, usize, usize, usize),
    [Handle<Pulley>; 2],
    Handle<Link>,
    String,
);

/// Every segment against every shape not allowed to it, over the sampled
/// configurations; the first configuration of each finding.
fn scan(
    robot: &Robot,
    k: &kin::RobotKin,
    configs: &[Config],
    pieces: &[Piece<'_>],
    solids: &[Solid],
) -> Vec<Hit> {
    // One finding per tendon, pulley pair and link (a span through a via or
    // its midpoint site is several segments).
    let mut found: BTreeSet<(usize, usize, usize, usize)> = BTreeSet::new();
    let mut hits = Vec::new();
    for q in configs {
        let Ok(poses) = k.model.forward(&q.values) else {
            continue;
        };
        // Each shape in the world and its bounding box, once per configuration.
        let placed: Vec<(Iso3, Aabb)> = solids
            .iter()
            .map(|s| {
                let pose = poses.get(s.link.index()).map_or(s.pose, |p| p * s.pose);
                (pose, s.shape.compute_aabb(&pose))
            })
            .collect();
        for p in pieces {
            let Some((from, to)) = p.seg.in_world(&poses) else {
                continue;
            };
            let bounds = Aabb::new(from.inf(&to).into(), from.sup(&to).into());
            for (s, (pose, aabb)) in solids.iter().zip(&placed) {
                if p.allowed.contains(&s.link) || !aabb.intersects(&bounds) {
                    continue;
                }
                let key = (
                    p.tendon,
                    p.pulleys[0].index(),
                    p.pulleys[1].index(),
                    s.link.index(),
                );
                if found.contains(&key) {
                    continue;
                }
                let through = match &s.mesh {
                    Some(m) => penetrates_mesh(from.into(), to.into(), pose, m),
                    None => penetrates(from.into(), to.into(), pose, &*s.shape),
                };
                if through {
                    found.insert(key);
                    hits.push((key, p.pulleys, s.link, q.text(robot)));
                }
            }
        }
    }
    hits
}

/// Whether the segment from `a` to `b` goes deeper than `DEPTH_TOL` into
/// the shape: the piece of it inside the shape (from the first entry, a
/// ray cast from `a`, to the last exit, one from `b`) is longer than that
/// and its midpoint lies more than that inside.
fn penetrates(a: Point3, b: Point3, pose: &Iso3, shape: &dyn Solid3) -> bool {
    let d = b - a;
    let len = d.norm();
    if len.is_nan() || len <= DEPTH_TOL {
        return false;
    }
    let dir = d / len;
    let (Some(t0), Some(t1)) = (
        shape.cast_ray(pose, &Ray::new(a, dir), len, true),
        shape.cast_ray(pose, &Ray::new(b, -dir), len, true),
    ) else {
        return false;
    };
    let inside = len - t0 - t1;
    if inside.is_nan() || inside <= DEPTH_TOL {
        return false;
    }
    let mid = a + dir * (t0 + inside / 2.0);
    let p = shape.project_point(pose, &mid, false);
    // At a ball's exact centre parry's projection is 0/0 (NaN): that
    // point is as deep as any.
    let depth = (p.point - mid).norm();
    p.is_inside && (depth.is_nan() || depth > DEPTH_TOL)
}

/// Whether the segment from `a` to `b` goes deeper than `DEPTH_TOL` into
/// a closed triangle mesh: the segment is cut where it crosses the surface
/// (at most `MAX_CROSSINGS` times), and a piece between two cuts whose
/// midpoint lies more than that inside is through.
fn penetrates_mesh(a: Point3, b: Point3, pose: &Iso3, mesh: &Mesh3) -> bool {
    let d = b - a;
    let len = d.norm();
    if len.is_nan() || len <= DEPTH_TOL {
        return false;
    }
    let dir = d / len;
    let mut cuts = vec![0.0];
    let mut t = 0.0;
    while cuts.len() <= MAX_CROSSINGS && t < len {
        let Some(hit) = mesh.cast_ray(pose, &Ray::new(a + dir * t, dir), len - t, false) else {
            break;
        };
        cuts.push(t + hit);
        // Past this crossing (and the triangles sharing its edge).
        t += hit + DEPTH_TOL;
    }
    cuts.push(len);
    cuts.windows(2).any(|w| match *w {
        [s, e] if e - s > DEPTH_TOL => {
            // parry tells inside from outside by the pseudo-normals only
            // through this call (not `project_point`).
            let mid = pose.inverse_transform_point(&(a + dir * ((s + e) / 2.0)));
            let (p, _) = mesh.project_local_point_and_get_location(&mid, false);
            p.is_inside && (p.point - mid).norm() > DEPTH_TOL
        }
        _ => false,
    })
}

/// Collision geometries of every link (each one a pair per segment in the
/// bound, whether or not it is a shape the check can use).
fn collision_count(robot: &Robot) -> usize {
    robot
        .links
        .values()
        .map(|l| l.collisions.iter().filter(|c| c.geometry.is_some()).count())
        .sum()
}

/// The collision shapes of every link: primitives, and the meshes that
/// resolve and read (each file and scale made once); past
/// `MAX_MESH_TRIANGLES` triangles, the reason the check is not run.
fn solids(cx: &LintContext<'_>) -> Result<Vec<Solid>, NotRun> {
    let own;
    let reader = match cx.reader {
        Some(r) => r,
        None => {
            own = Reader::default();
            &own
        }
    };
    let mut files: HashMap<PathBuf, Option<Arc<crate::mesh::TriMesh>>> = HashMap::new();
    let mut made: HashMap<(PathBuf, [u64; 3]), Option<Arc<Mesh3>>> = HashMap::new();
    let mut triangles = 0usize;
    let mut out = Vec::new();
    for (link, l) in cx.robot.links.iter() {
        for c in &l.collisions {
            let Some(g) = &c.geometry else { continue };
            let origin = iso_from_xyz_rpy(c.origin.xyz, c.origin.rpy);
            let Shape::Mesh(mesh) = &g.shape else {
                if let Some((pose, shape)) = placed(&c.origin, &g.shape) {
                    let shape = Arc::from(shape);
                    out.push(Solid {
                        link,
                        pose,
                        shape,
                        mesh: None,
                    });
                }
                continue;
            };
            let Some(path) = crate::mesh::resolve(cx.resolver, &mesh.filename.value, cx.base_dir)
            else {
                continue;
            };
            let key = (path.clone(), mesh.scale.map(f64::to_bits));
            let shape = match made.get(&key) {
                Some(s) => s.clone(),
                None => {
                    let tri = files
                        .entry(path.clone())
                        .or_insert_with(|| crate::mesh::read(reader, &path).ok().map(Arc::new))
                        .clone();
                    let s = match tri {
                        Some(m) => {
                            triangles = triangles.saturating_add(m.triangles.len());
                            if triangles > MAX_MESH_TRIANGLES {
                                return Err(NotRun::Triangles(triangles));
                            }
                            solid_mesh(&m, mesh.scale)
                        }
                        None => None,
                    };
                    made.insert(key, s.clone());
                    s
                }
            };
            if let Some(mesh) = shape {
                out.push(Solid {
                    link,
                    pose: origin,
                    shape: mesh.clone(),
                    mesh: Some(mesh),
                });
            }
        }
    }
    Ok(out)
}

/// A mesh under its `scale` as parry's triangle mesh, wound outward (a
/// negative signed volume is turned), with the pseudo-normals that tell
/// inside from outside; `None` for a mesh with a coordinate that is not
/// finite or an index out of range.
fn solid_mesh(m: &crate::mesh::TriMesh, scale: [f64; 3]) -> Option<Arc<Mesh3>> {
    let vertices: Vec<Point3> = m
        .vertices
        .iter()
        .map(|v| Point3::new(v[0] * scale[0], v[1] * scale[1], v[2] * scale[2]))
        .collect();
    if u32::try_from(vertices.len()).is_err()
        || vertices
            .iter()
            .any(|p| !p.coords.iter().all(|c| c.is_finite()))
    {
        return None;
    }
    let mut indices: Vec<[u32; 3]> = Vec::with_capacity(m.triangles.len());
    let mut volume = 0.0;
    for t in &m.triangles {
        let [a, b, c] = t.map(|i| vertices.get(i));
        let (Some(a), Some(b), Some(c)) = (a, b, c) else {
            return None;
        };
        volume += a.coords.dot(&b.coords.cross(&c.coords));
        indices.push(t.map(|i| u32::try_from(i).unwrap_or(u32::MAX)));
    }
    if volume < 0.0 {
        for t in &mut indices {
            t.swap(1, 2);
        }
    }
    let flags = TriMeshFlags::ORIENTED
        | TriMeshFlags::MERGE_DUPLICATE_VERTICES
        | TriMeshFlags::DELETE_DEGENERATE_TRIANGLES;
    let mesh = Mesh3::with_flags(vertices, indices, flags).ok()?;
    (mesh.num_triangles() > 0).then(|| Arc::new(mesh))
}

/// A primitive in its link's frame (`None` for a mesh or bad sizes).
fn placed(origin: &crate::model::Pose, shape: &Shape) -> Option<(Iso3, Box<dyn Solid3>)> {
    let origin = iso_from_xyz_rpy(origin.xyz, origin.rpy);
    // parry's cylinders lie along y, URDF's along z.
    let z_up = Iso3::rotation(nalgebra::Vector3::x() * FRAC_PI_2);
    let finite = |v: &[f64]| v.iter().all(|x| x.is_finite() && *x > 0.0);
    Some(match *shape {
        Shape::Box { size } if finite(&size) => (
            origin,
            Box::new(Cuboid::new(nalgebra::Vector3::from(size) / 2.0)),
        ),
        Shape::Cylinder { radius, length } if finite(&[radius, length]) => {
            (origin * z_up, Box::new(Cylinder::new(length / 2.0, radius)))
        }
        Shape::Sphere { radius } if finite(&[radius]) => (origin, Box::new(Ball::new(radius))),
        Shape::Capsule { radius, length } if finite(&[radius, length]) => {
            (origin, Box::new(Capsule::new_z(length / 2.0, radius)))
        }
        _ => return None,
    })
}

/// The segments between two wraps of every routed tendon, with the links
/// they may pass through: their carrier, and the parent, child and
/// `fixed_to` link of each of the two pulleys (for a `link` pulley, its
/// arm joint's parent and child and the pulley link itself).
fn pieces<'a>(
    robot: &Robot,
    a: &crate::analysis::Analysed,
    routes: &'a route::Routes,
) -> Vec<Piece<'a>> {
    let ext = a.ext();
    let links_of = |h: Handle<Pulley>| -> Vec<Handle<Link>> {
        let Some(p) = ext.pulleys.get(h) else {
            return Vec::new();
        };
        let mut v: Vec<Handle<Link>> = p
            .fixed_to
            .as_deref()
            .and_then(|(_, l)| *l)
            .into_iter()
            .collect();
        let joint = match &p.mount {
            crate::model::Mount::Joint { joint: Some(j), .. } => Some(*j),
            // A `link` pulley: that link itself, and its arm joint's links.
            crate::model::Mount::Link { link, .. } => {
                v.extend(*link);
                a.built()
                    .chain
                    .link_pulleys
                    .iter()
                    .find(|lp| lp.pulley == h)
                    .map(|lp| lp.arm)
            }
            _ => None,
        };
        if let Some(j) = joint.and_then(|j| robot.joints.get(j)) {
            v.extend(j.parent);
            v.extend(j.child);
        }
        v
    };
    let mut out = Vec::new();
    for (tendon, tr) in routes.tendons.iter().enumerate() {
        let Ok(r) = &tr.route else { continue };
        for seg in &r.segments {
            let [Some(p1), Some(p2)] = seg.between else {
                continue;
            };
            let mut allowed = vec![seg.link];
            allowed.extend(links_of(p1));
            allowed.extend(links_of(p2));
            out.push(Piece {
                tendon,
                seg,
                pulleys: [p1, p2],
                allowed,
            });
        }
    }
    out
}

/// A configuration: the joint values in the kinematic tree's layout, and
/// the robot joints set away from zero (for the message).
struct Config {
    values: Vec<f64>,
    set: Vec<(usize, f64)>,
}

impl Config {
    fn text(&self, robot: &Robot) -> String {
        if self.set.is_empty() {
            return "at the zero configuration".to_string();
        }
        let parts: Vec<String> = self
            .set
            .iter()
            .filter_map(|&(j, v)| {
                let name = &robot.joints.get(Handle::new(j))?.name.value;
                Some(format!("{name} = {}", crate::xml::num::num(v)))
            })
            .collect();
        format!("at {}", parts.join(", "))
    }
}

/// A joint that follows another: `q[at] = multiplier · q[leader] + offset`.
struct Follower {
    /// Robot joint and q index of the follower, q index of the leader.
    joint: usize,
    at: usize,
    leader: usize,
    multiplier: f64,
    offset: f64,
}

/// The URDF's mimic joints, and the joints that passive tendons tie to
/// one other joint (the URDF writer's mimics, offset 0) that are not
/// mimics already.
fn followers(
    robot: &Robot,
    k: &kin::RobotKin,
    plan: &[crate::analysis::plan::MimicPlan],
) -> Vec<Follower> {
    let q_of = |j: Handle<crate::model::Joint>| {
        let tree = (*k.tree_joint.get(j.index())?)?;
        k.model.layout().q_index(tree).ok()
    };
    let mut out = Vec::new();
    for (h, j) in robot.joints.iter() {
        let Some(m) = &j.mimic else { continue };
        if let (Some(at), Some(leader)) = (q_of(h), m.joint.and_then(q_of)) {
            out.push(Follower {
                joint: h.index(),
                at,
                leader,
                multiplier: m.multiplier(),
                offset: m.offset(),
            });
        }
    }
    for m in plan {
        let mimic = robot
            .joints
            .get(m.follower)
            .is_some_and(|j| j.mimic.is_some());
        if let (false, Some(at), Some(leader)) = (mimic, q_of(m.follower), q_of(m.leader)) {
            out.push(Follower {
                joint: m.follower.index(),
                at,
                leader,
                multiplier: m.multiplier,
                offset: 0.0,
            });
        }
    }
    out
}

/// The range of each movable 1-dof joint of the tree that follows no
/// other: (robot joint, q index, lo, hi).
fn ranges(robot: &Robot, k: &kin::RobotKin, follow: &[Follower]) -> Vec<(usize, usize, f64, f64)> {
    let mut out = Vec::new();
    for (tree, &rj) in k.joints.iter().enumerate() {
        let Some(j) = robot.joints.get(Handle::new(rj)) else {
            continue;
        };
        if j.mimic.is_some() || follow.iter().any(|f| f.joint == rj) {
            continue;
        }
        let (lo, hi) = match (j.kind, &j.limit) {
            (Some(JointKind::Continuous), _) => (-std::f64::consts::PI, std::f64::consts::PI),
            (Some(JointKind::Revolute | JointKind::Prismatic), Some(l)) => (
                l.lower.as_ref().map_or(0.0, |v| v.value),
                l.upper.as_ref().map_or(0.0, |v| v.value),
            ),
            _ => continue,
        };
        if !(lo.is_finite() && hi.is_finite() && lo < hi) {
            continue;
        }
        if let Ok(i) = k.model.layout().q_index(tree) {
            out.push((rj, i, lo, hi));
        }
    }
    out
}

/// Zero, the corners of the first `CORNER_JOINTS` ranges, and `samples`
/// seeded random configurations; each follower set from its leader.
fn configurations(
    robot: &Robot,
    k: &kin::RobotKin,
    samples: usize,
    follow: &[Follower],
) -> Vec<Config> {
    let ranges = ranges(robot, k, follow);
    let zero = k.model.layout().neutral();
    let make = |vals: &[(usize, usize, f64)]| {
        let mut values = zero.clone();
        let mut set = Vec::new();
        for &(rj, i, v) in vals {
            if let Some(slot) = values.get_mut(i) {
                *slot = v;
                if v != 0.0 {
                    set.push((rj, v));
                }
            }
        }
        // A follower of a follower is set once its leader is: as many
        // passes as followers.
        for _ in 0..follow.len() {
            for f in follow {
                let v = values.get(f.leader).map(|q| f.multiplier * q + f.offset);
                if let (Some(v), Some(slot)) = (v, values.get_mut(f.at)) {
                    *slot = v;
                }
            }
        }
        for f in follow {
            if let Some(&v) = values.get(f.at).filter(|v| **v != 0.0) {
                set.push((f.joint, v));
            }
        }
        set.sort_by_key(|s| s.0);
        Config { values, set }
    };
    let mut out = vec![make(&[])];
    let corner = ranges.get(..ranges.len().min(CORNER_JOINTS)).unwrap_or(&[]);
    for bits in 0..(1u32 << corner.len()) {
        let vals: Vec<(usize, usize, f64)> = corner
            .iter()
            .enumerate()
            .map(|(b, &(rj, i, lo, hi))| (rj, i, if bits >> b & 1 == 1 { hi } else { lo }))
            .collect();
        out.push(make(&vals));
    }
    let mut state = SEED;
    for _ in 0..samples.min(MAX_SAMPLES) {
        let vals: Vec<(usize, usize, f64)> = ranges
            .iter()
            .map(|&(rj, i, lo, hi)| (rj, i, lo + unit(&mut state) * (hi - lo)))
            .collect();
        out.push(make(&vals));
    }
    out
}

/// SplitMix64 mapped to [0, 1).
fn unit(state: &mut u64) -> f64 {
    *state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^= z >> 31;
    (z >> 11) as f64 / (1u64 << 53) as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A `<collision>` of `shape` at `xyz`, as the rule places it.
    fn solid(shape: Shape, xyz: [f64; 3]) -> Solid {
        let origin = crate::model::Pose {
            xyz,
            rpy: [0.0; 3],
            span: None,
        };
        let (pose, shape) = placed(&origin, &shape).expect("a primitive");
        Solid {
            link: Handle::new(0),
            pose,
            shape: Arc::from(shape),
            mesh: None,
        }
    }

    fn through(s: &Solid, a: [f64; 3], b: [f64; 3]) -> bool {
        penetrates(a.into(), b.into(), &s.pose, &*s.shape)
    }

    #[test]
    fn urdf_cylinders_and_capsules_lie_along_z() {
        for shape in [
            Shape::Cylinder {
                radius: 0.01,
                length: 0.1,
            },
            Shape::Capsule {
                radius: 0.01,
                length: 0.1,
            },
        ] {
            let s = solid(shape.clone(), [0.0; 3]);
            // Across the axis at z = 0.04: inside a z-long shape only.
            assert!(
                through(&s, [-1.0, 0.0, 0.04], [1.0, 0.0, 0.04]),
                "{shape:?}"
            );
            // At y = 0.04 (inside were the shape along y): outside.
            assert!(
                !through(&s, [-1.0, 0.04, 0.0], [1.0, 0.04, 0.0]),
                "{shape:?}"
            );
        }
    }

    #[test]
    fn boxes_and_spheres_at_their_origin() {
        let b = solid(
            Shape::Box {
                size: [0.02, 0.04, 0.06],
            },
            [1.0, 0.0, 0.0],
        );
        assert!(through(&b, [1.0, -1.0, 0.02], [1.0, 1.0, 0.02]));
        assert!(!through(&b, [1.0, -1.0, 0.04], [1.0, 1.0, 0.04]));
        // A segment that ends before the box is clear.
        assert!(!through(&b, [0.0, 0.0, 0.0], [0.98, 0.0, 0.0]));
        let s = solid(Shape::Sphere { radius: 0.05 }, [0.0, 0.0, 1.0]);
        assert!(through(&s, [0.0, 0.0, 0.0], [0.0, 0.0, 2.0]));
        assert!(!through(&s, [0.06, 0.0, 0.0], [0.06, 0.0, 2.0]));
    }

    #[test]
    fn touching_a_face_is_clearance() {
        let b = solid(
            Shape::Box {
                size: [0.02, 0.02, 0.02],
            },
            [0.0; 3],
        );
        // Along the top face, and grazing an edge.
        assert!(!through(&b, [-1.0, 0.0, 0.01], [1.0, 0.0, 0.01]));
        assert!(!through(&b, [-1.0, 0.01, 0.01], [1.0, 0.01, 0.01]));
        assert!(through(&b, [-1.0, 0.0, 0.009], [1.0, 0.0, 0.009]));
    }

    #[test]
    fn the_sample_is_seeded_and_within_limits() {
        let mut a = SEED;
        let mut b = SEED;
        let xs: Vec<f64> = (0..100).map(|_| unit(&mut a)).collect();
        assert_eq!(xs, (0..100).map(|_| unit(&mut b)).collect::<Vec<_>>());
        assert!(xs.iter().all(|x| (0.0..1.0).contains(x)));
        assert!(xs.windows(2).any(|w| w[0] != w[1]));
    }

    /// A cube of side 2 at the origin as 12 triangles, wound outward, or
    /// inward with `flip`.
    fn cube(flip: bool) -> crate::mesh::TriMesh {
        let mut vertices = Vec::new();
        for i in 0..8 {
            let c = |b: usize| if i >> b & 1 == 1 { 1.0 } else { -1.0 };
            vertices.push([c(0), c(1), c(2)]);
        }
        // Each face as two triangles, counter-clockwise seen from outside.
        let quads = [
            [0, 2, 3, 1],
            [4, 5, 7, 6],
            [0, 1, 5, 4],
            [2, 6, 7, 3],
            [0, 4, 6, 2],
            [1, 3, 7, 5],
        ];
        let mut triangles = Vec::new();
        for [a, b, c, d] in quads {
            for t in [[a, b, c], [a, c, d]] {
                triangles.push(if flip { [t[0], t[2], t[1]] } else { t });
            }
        }
        crate::mesh::TriMesh {
            vertices,
            triangles,
        }
    }

    fn through_mesh(m: &crate::mesh::TriMesh, scale: [f64; 3], a: [f64; 3], b: [f64; 3]) -> bool {
        let shape = solid_mesh(m, scale).expect("a mesh");
        penetrates_mesh(a.into(), b.into(), &Iso3::identity(), &shape)
    }

    #[test]
    fn meshes_either_way_round_and_scaled() {
        for flip in [false, true] {
            let m = cube(flip);
            // Through, beside, ending before, wholly inside, along a face.
            assert!(
                through_mesh(&m, [1.0; 3], [-3.0, 0.2, 0.1], [3.0, 0.2, 0.1]),
                "{flip}"
            );
            assert!(
                !through_mesh(&m, [1.0; 3], [-3.0, 1.5, 0.0], [3.0, 1.5, 0.0]),
                "{flip}"
            );
            assert!(
                !through_mesh(&m, [1.0; 3], [-3.0, 0.0, 0.0], [-1.5, 0.0, 0.0]),
                "{flip}"
            );
            assert!(
                through_mesh(&m, [1.0; 3], [-0.5, 0.0, 0.0], [0.5, 0.0, 0.0]),
                "{flip}"
            );
            assert!(
                !through_mesh(&m, [1.0; 3], [-3.0, 1.0, 0.0], [3.0, 1.0, 0.0]),
                "{flip}"
            );
            // Scaled by 0.5 along y: y = 0.7 is outside.
            assert!(through_mesh(
                &m,
                [1.0, 1.0, 1.0],
                [-3.0, 0.7, 0.0],
                [3.0, 0.7, 0.0]
            ));
            assert!(!through_mesh(
                &m,
                [1.0, 0.5, 1.0],
                [-3.0, 0.7, 0.0],
                [3.0, 0.7, 0.0]
            ));
        }
        // A mesh with a vertex that is not finite, or an index past the end.
        let mut bad = cube(false);
        bad.vertices[0][0] = f64::NAN;
        assert!(solid_mesh(&bad, [1.0; 3]).is_none());
        let mut bad = cube(false);
        bad.triangles[0][0] = 8;
        assert!(solid_mesh(&bad, [1.0; 3]).is_none());
    }

    /// Two cubes side by side as one mesh (a concave union): a segment
    /// through both walls and the gap between them is through, one in the
    /// gap only is not.
    #[test]
    fn a_concave_mesh_is_cut_at_each_crossing() {
        let mut m = cube(false);
        let right = cube(false);
        let n = m.vertices.len();
        m.vertices
            .extend(right.vertices.iter().map(|v| [v[0] + 3.0, v[1], v[2]]));
        m.triangles
            .extend(right.triangles.iter().map(|t| t.map(|i| i + n)));
        assert!(through_mesh(
            &m,
            [1.0; 3],
            [-3.0, 0.0, 0.0],
            [6.0, 0.0, 0.0]
        ));
        assert!(!through_mesh(
            &m,
            [1.0; 3],
            [1.2, -3.0, 0.0],
            [1.8, 3.0, 0.0]
        ));
        assert!(through_mesh(&m, [1.0; 3], [1.5, 0.0, 0.0], [3.5, 0.0, 0.0]));
    }

    /// A joint that passive tendons tie to one other (the URDF writer's
    /// mimic, here given directly) takes its leader's value in every
    /// configuration, corners and random ones, and is not sampled itself.
    #[test]
    fn a_passive_mimic_follows_its_leader() {
        let limit = r#"<axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/>"#;
        let text = format!(
            r#"<robot name="r"><link name="a"/><link name="b"/><link name="c"/>
              <joint name="j1" type="revolute"><parent link="a"/><child link="b"/>{limit}</joint>
              <joint name="j2" type="revolute"><parent link="b"/><child link="c"/>{limit}</joint>
            </robot>"#
        );
        let mut session = crate::driver::session::Session::default();
        let loaded = session.load_text("r.urdf".into(), None, text, false);
        let robot = loaded.robot.as_ref().expect("a robot");
        let k = kin::robot_kin(robot, &[], &[]).expect("a tree");
        let joint = |n: &str| {
            robot
                .joints
                .iter()
                .find(|(_, j)| j.name.value == n)
                .map(|(h, _)| h)
                .expect("a joint")
        };
        let plan = [crate::analysis::plan::MimicPlan {
            follower: joint("j2"),
            leader: joint("j1"),
            multiplier: -0.5,
        }];
        let follow = followers(robot, &k, &plan);
        let configs = configurations(robot, &k, 20, &follow);
        // Zero, j1's two corners (j2 is not sampled), 20 random ones.
        assert_eq!(configs.len(), 1 + 2 + 20);
        let q = |c: &Config, n: &str| {
            let tree = k.tree_joint[joint(n).index()].expect("in the tree");
            c.values[k.model.layout().q_index(tree).expect("a q index")]
        };
        for c in &configs {
            assert_eq!(q(c, "j2"), -0.5 * q(c, "j1"));
        }
        assert!(configs.iter().any(|c| q(c, "j1") != 0.0));
    }
}
