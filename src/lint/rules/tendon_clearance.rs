//! T024: the straight segments of `crate::analysis::route` against the
//! links' collision geometry (issue 16 part 2), with parry's
//! ray casts and point projections, over a deterministic sample of
//! configurations within the joint limits.

use crate::analysis::{kin, route};
use crate::diag::{Diagnostic, codes};
use crate::kinematics::math::{Iso3, Point3, iso_from_xyz_rpy};
use crate::lint::context::LintContext;
use crate::lint::declare_rule;
use crate::model::{Handle, JointKind, Link, Pulley, Robot, Shape};
use parry3d_f64::bounding_volume::{Aabb, BoundingVolume};
use parry3d_f64::query::Ray;
use parry3d_f64::shape::{Ball, Capsule, Cuboid, Cylinder, Shape as Solid3};
use std::collections::BTreeSet;
use std::f64::consts::FRAC_PI_2;

/// Random configurations checked besides zero and the limits' corners.
pub const SAMPLES: usize = 32;
/// Joints whose limits' corners are all checked (2^8 = 256 configurations).
pub const CORNER_JOINTS: usize = 8;
/// A segment passes through a shape when it goes deeper than this (m):
/// touching the surface is clearance.
pub const DEPTH_TOL: f64 = 1e-6;
/// Segment–shape pairs past which the rule does not run: the work is
/// pairs × configurations (at most 1 + 2^8 + 32), bounded for any input.
pub const MAX_PAIRS: usize = 1_000_000;
/// Seed of the random sample (the same configurations on every run).
const SEED: u64 = 0x5eed_c1ea_4a0c_e016;

declare_rule! {
    /// A tendon segment passes through the collision geometry of another link.
    ///
    /// ## What it checks
    /// Between two pulleys a tendon runs straight (the common tangent of the two pulleys, or
    /// through the user's `<capstan:via>` points; docs/mjcf.md, "Spatial tendons"). Each such
    /// segment is checked against the `<collision>` boxes, cylinders, spheres and capsules of
    /// every link except the segment's own carrier and the links on either side of its two
    /// pulleys' joints (a pulley sits in its joint, which both links' shapes usually enclose:
    /// real fingers route tendons inside their phalanges). The check runs at the zero
    /// configuration, at every corner of the limits of the first 8 movable joints, and at 32
    /// random configurations within the limits (a fixed seed: the same on every run); a
    /// continuous joint ranges over ±π. The warning names the tendon, the two pulleys, the link
    /// and the first configuration found where the segment goes more than 1 µm into the shape.
    /// The segments from the first end and to the last end are not checked: where those ends
    /// sit is capstan's choice, not the file's. Meshes are not checked yet, nor robots with more
    /// than 1,000,000 segment–shape pairs (the work is bounded for any input).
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
    shape: Box<dyn Solid3>,
}

/// A segment to check: tendon, its link, ends and the links it may touch.
struct Piece<'a> {
    tendon: usize,
    seg: &'a route::Segment,
    pulleys: [Handle<Pulley>; 2],
    allowed: Vec<Handle<Link>>,
}

fn check(cx: &LintContext<'_>, out: &mut Vec<Diagnostic>) {
    let Some(a) = cx.analysis else { return };
    if a.complete().is_err() {
        return;
    }
    let solids = solids(cx.robot);
    if solids.is_empty() {
        return;
    }
    let routes = route::routes(cx.robot, a);
    let pieces = pieces(cx.robot, a, &routes);
    if pieces.is_empty() {
        return;
    }
    if pieces.len().saturating_mul(solids.len()) > MAX_PAIRS {
        return;
    }
    let Ok(k) = kin::robot_kin(cx.robot, &[], &[]) else {
        return;
    };
    let mut hits = scan(cx.robot, &k, &pieces, &solids);
    hits.sort_by_key(|h| h.0);
    let ext = a.ext();
    for ((tendon, ..), [p1, p2], link, at) in hits {
        let Some(t) = routes
            .tendons
            .get(tendon)
            .and_then(|tr| ext.tendons.get(tr.tendon))
        else {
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
fn scan(robot: &Robot, k: &kin::RobotKin, pieces: &[Piece<'_>], solids: &[Solid]) -> Vec<Hit> {
    // One finding per tendon, pulley pair and link (a span through a via or
    // its midpoint site is several segments).
    let mut found: BTreeSet<(usize, usize, usize, usize)> = BTreeSet::new();
    let mut hits = Vec::new();
    for q in configurations(robot, k) {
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
                if penetrates(from.into(), to.into(), pose, &*s.shape) {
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

/// The collision primitives of every link (meshes left out).
fn solids(robot: &Robot) -> Vec<Solid> {
    let mut out = Vec::new();
    for (link, l) in robot.links.iter() {
        for c in &l.collisions {
            if let Some(s) = c
                .geometry
                .as_ref()
                .and_then(|g| placed(&c.origin, &g.shape))
            {
                let (pose, shape) = s;
                out.push(Solid { link, pose, shape });
            }
        }
    }
    out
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
            .as_ref()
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

/// The range of each movable 1-dof joint of the tree: (robot joint, q index, lo, hi).
fn ranges(robot: &Robot, k: &kin::RobotKin) -> Vec<(usize, usize, f64, f64)> {
    let mut out = Vec::new();
    for (tree, &rj) in k.joints.iter().enumerate() {
        let Some(j) = robot.joints.get(Handle::new(rj)) else {
            continue;
        };
        if j.mimic.is_some() {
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

/// Zero, the corners of the first `CORNER_JOINTS` ranges, and `SAMPLES`
/// seeded random configurations.
fn configurations(robot: &Robot, k: &kin::RobotKin) -> Vec<Config> {
    let ranges = ranges(robot, k);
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
    for _ in 0..SAMPLES {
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
            shape,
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
}
