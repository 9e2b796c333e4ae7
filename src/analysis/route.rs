//! Where each tendon runs (issue 16 part 1): the path over its pulleys at
//! the zero configuration, in the frames of the links that carry it, for
//! `convert --to mjcf --tendons spatial` (docs/mjcf.md, "Spatial tendons")
//! and for any check of the path against the robot's geometry.
//!
//! A pulley is a circle on its joint axis (radius, `offset` along the axis);
//! a `link` pulley on its arm joint's axis, in the plane of the pulley
//! link's own joint (an idler whose sense is about the arm joint's axis).
//! Between two consecutive pulleys the tendon is the straight common
//! tangent on the side their senses give: drawn out at its first end the
//! tendon moves toward the proximal pulley and turns each pulley σ about
//! its axis, so it touches pulley k at `c + R r̂` with `r̂ = -σ a × d`, `d`
//! its direction of motion there (same senses on parallel axes: the outer
//! tangent, opposite senses: the crossed one). Both axes are fixed in the
//! carrier, so that segment never moves in the carrier's frame. Axes that
//! are not parallel need the user's `<capstan:via>` points (on the
//! carrier, in both pulleys' planes).
//!
//! The first end leaves the first pulley along its tangent from the link
//! before the first joint (an actuated tendon) or is tied to the first
//! pulley's rim (a passive one); the last end is tied to the last pulley's
//! rim. Their wrap angles are chosen so that the range of the joint over
//! which the tendon keeps contact (wrap angle in (0, π − gap)) is centred
//! on the joint limits. The wrap angle on pulley k changes by ∓θ_k, so the
//! path length is L = L0 − Σ σ_k R_k θ_k: its gradient is −(row of A).
//! L0, the length at zero (straight pieces plus arcs), is
//! [`Route::length0`]: what a position actuator on the spatial tendon
//! subtracts so that its control is the length drawn out, as on a fixed
//! tendon.

use super::Analysed;
use super::chain::LinkPulley;
use crate::diag::{Diagnostic, codes};
use crate::kinematics::math::{Iso3, Vec3, any_perpendicular, iso_from_xyz_rpy};
use crate::model::{Handle, Joint, JointKind, Link, Mount, Pulley, Robot, Tendon, Via};
use std::f64::consts::PI;

/// Two axes are parallel when |a × b| is below this (unit vectors).
pub const PARALLEL_TOL: f64 = 1e-9;
/// A via point is in a pulley's plane when it is this close to it (m).
pub const PLANE_TOL: f64 = 1e-9;
/// The end sites sit this factor outside the rim, so MuJoCo always sees
/// them outside the cylinder.
const RIM: f64 = 1.01;

/// Every routed tendon and the pulleys they wrap.
#[derive(Debug, Clone, Default)]
pub struct Routes {
    /// One cylinder per pulley that a routed tendon wraps, in pulley order.
    pub pulleys: Vec<PulleyGeom>,
    /// One entry per tendon of the extension, in document order.
    pub tendons: Vec<TendonRoute>,
}

/// A pulley as a cylinder fixed in a link.
#[derive(Debug, Clone, PartialEq)]
pub struct PulleyGeom {
    pub pulley: Handle<Pulley>,
    /// The link it is fixed to, for an idler its joint's parent, for a
    /// `link` pulley that link itself (it turns about its own axis, which
    /// is the arm joint's, so the cylinder is the same shape there).
    pub link: Handle<Link>,
    /// Centre and unit axis (the URDF axis' way) in the link's frame.
    pub centre: Vec3,
    pub axis: Vec3,
    pub radius: f64,
    /// Thickness along the axis (`width`, default radius / 2).
    pub width: f64,
}

/// The route of one tendon, or why it has none.
#[derive(Debug, Clone)]
pub struct TendonRoute {
    pub tendon: Handle<Tendon>,
    pub route: Result<Route, NotRouted>,
}

/// A point fixed in a link: position in the link's frame and in the world
/// at the zero configuration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Anchor {
    pub link: Handle<Link>,
    pub local: Vec3,
    pub world: Vec3,
}

/// What a site of the path is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SiteRole {
    /// The first end.
    Start,
    /// On a straight segment between two pulleys (its midpoint, or a
    /// quarter from each end when the pulleys' planes differ).
    Segment,
    /// A user's `<capstan:via>`.
    Via,
    /// The last end.
    End,
}

/// One item of the path, from the first end to the last.
#[derive(Debug, Clone, PartialEq)]
pub enum PathItem {
    Site {
        role: SiteRole,
        at: Anchor,
    },
    /// Wrap over a pulley; `side` is a point on the side the tendon wraps
    /// (MuJoCo's `sidesite`), fixed in the link of the site before it.
    Wrap {
        pulley: Handle<Pulley>,
        side: Anchor,
    },
}

/// A straight piece of the path, fixed in one link (both ends in its frame).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    pub link: Handle<Link>,
    /// Proximal and distal end, in the link's frame.
    pub from: Vec3,
    pub to: Vec3,
    /// The pulleys the tendon wraps just before and just after this piece
    /// (`None` before the first wrap and after the last).
    pub between: [Option<Handle<Pulley>>; 2],
}

impl Segment {
    /// The segment in the world, given every link's world pose (indexed by
    /// robot link, e.g. `KinModel::forward` of `kin::robot_kin`).
    pub fn in_world(&self, poses: &[Iso3]) -> Option<(Vec3, Vec3)> {
        let p = poses.get(self.link.index())?;
        Some((p * nalgebra::Point3::from(self.from)).coords)
            .zip(Some((p * nalgebra::Point3::from(self.to)).coords))
    }
}

/// Where the tendon keeps contact with one pulley.
#[derive(Debug, Clone, PartialEq)]
pub struct Contact {
    pub pulley: Handle<Pulley>,
    pub joint: Handle<Joint>,
    /// Wrap angle at the zero configuration (rad).
    pub wrap0: f64,
    /// dφ/dθ of the joint: −1, 0 or +1.
    pub rate: f64,
    /// The joint values over which 0 < φ < `max_wrap` (unbounded ends as
    /// infinities).
    pub range: (f64, f64),
    /// The largest wrap angle MuJoCo wraps on the intended side (π − gap).
    pub max_wrap: f64,
    /// The joint's limits, when it has them.
    pub limits: Option<(f64, f64)>,
}

impl Contact {
    /// True when the contact range does not cover the joint's limits (or the
    /// joint is unlimited and the wrap angle changes with it).
    pub fn narrower_than_limits(&self) -> bool {
        match self.limits {
            Some((lo, hi)) => self.range.0 > lo || self.range.1 < hi,
            None => self.rate != 0.0,
        }
    }
}

/// A routed tendon.
#[derive(Debug, Clone, PartialEq)]
pub struct Route {
    pub tendon: Handle<Tendon>,
    pub path: Vec<PathItem>,
    /// The straight pieces, proximal to distal.
    pub segments: Vec<Segment>,
    /// One per wrap.
    pub contact: Vec<Contact>,
    /// The path length at the zero configuration (m): the straight pieces
    /// and the arcs R φ0 of the wraps. MuJoCo's `tendon_length0`; the
    /// length at θ is L0 − A θ inside the contact ranges.
    pub length0: f64,
}

/// Why a tendon has no route (it stays a fixed tendon).
#[derive(Debug, Clone, PartialEq)]
pub enum NotRouted {
    /// Two consecutive axes are not parallel and no via points are given.
    NotParallel(Handle<Pulley>, Handle<Pulley>),
    /// No common tangent: the two circles overlap (crossed) or one holds the
    /// other (outer).
    NoTangent(Handle<Pulley>, Handle<Pulley>),
    /// A pulley given by `link` that the analysis did not resolve to an
    /// arm joint (T013 reports it).
    LinkPulley(Handle<Pulley>),
    /// The last pulley is an idler: nothing holds the end.
    EndsOnIdler(Handle<Pulley>),
    /// A via point is not on the carrier of its two pulleys.
    ViaNotOnCarrier(usize),
    /// A via point next to a pulley is off that pulley's plane (m).
    ViaOffPlane(usize, Handle<Pulley>, f64),
    /// A via point is within a pulley's radius of its axis.
    ViaInsidePulley(usize, Handle<Pulley>),
    /// At the zero configuration the tendon does not wrap this pulley
    /// (wrap angle, rad, outside (0, π)).
    NoContactAtZero(Handle<Pulley>, f64),
    /// Something the analysis already reports (unresolved names, a
    /// kinematic error).
    Incomplete,
}

/// One wrap with its pulley's geometry in the world at zero.
#[derive(Debug, Clone, Copy)]
struct W {
    pulley: Handle<Pulley>,
    joint: Handle<Joint>,
    sigma: f64,
    c: Vec3,
    a: Vec3,
    r: f64,
    parent: Handle<Link>,
    child: Handle<Link>,
    fixed: Option<Handle<Link>>,
    limits: Option<(f64, f64)>,
}

/// The geometry the routes are computed in.
struct Frames<'a> {
    robot: &'a Robot,
    poses: Vec<Iso3>,
    /// Rigid body of each robot link (links welded by fixed joints share one).
    body: &'a [Option<usize>],
    /// The `link` pulleys resolved to their arm joints.
    link_pulleys: &'a [LinkPulley],
    /// Each joint's origin and unit axis in the world at zero (by joint
    /// index): every wrap and pulley of a 1000-joint chain's 500,000 asks
    /// for its joint's.
    axes: Vec<Option<(Vec3, Vec3)>>,
}

impl Frames<'_> {
    fn same_body(&self, a: Handle<Link>, b: Handle<Link>) -> bool {
        a == b
            || matches!((self.body.get(a.index()), self.body.get(b.index())),
                (Some(Some(x)), Some(Some(y))) if x == y)
    }

    fn anchor(&self, link: Handle<Link>, world: Vec3) -> Anchor {
        let local = self
            .poses
            .get(link.index())
            .map_or(world, |p| p.inverse_transform_point(&world.into()).coords);
        Anchor { link, local, world }
    }

    fn to_world(&self, link: Handle<Link>, local: Vec3) -> Vec3 {
        self.poses
            .get(link.index())
            .map_or(local, |p| (p * nalgebra::Point3::from(local)).coords)
    }

    fn link_pulley(&self, h: Handle<Pulley>) -> Option<&LinkPulley> {
        self.link_pulleys.iter().find(|lp| lp.pulley == h)
    }
}

/// The routes of every tendon of `analysis` (of `robot`).
pub fn routes(robot: &Robot, analysis: &Analysed) -> Routes {
    let ext = analysis.ext();
    let incomplete = || Routes {
        pulleys: Vec::new(),
        tendons: ext
            .tendons
            .handles()
            .map(|tendon| TendonRoute {
                tendon,
                route: Err(NotRouted::Incomplete),
            })
            .collect(),
    };
    let Ok(kin) = super::kin::robot_kin(robot, &[], &[]) else {
        return incomplete();
    };
    let Ok(poses) = kin.model.zero_pose() else {
        return incomplete();
    };
    let axes = robot
        .joints
        .values()
        .map(|j| axis_at_zero(&poses, j))
        .collect();
    let f = Frames {
        robot,
        poses,
        body: &analysis.built().chain.body,
        link_pulleys: &analysis.built().chain.link_pulleys,
        axes,
    };
    let mut out = Routes::default();
    let mut used = vec![false; ext.pulleys.len()];
    for (h, t) in ext.tendons.iter() {
        let route = route(&f, analysis, h, t);
        if let Ok(r) = &route {
            for item in &r.path {
                if let PathItem::Wrap { pulley, .. } = item {
                    if let Some(u) = used.get_mut(pulley.index()) {
                        *u = true;
                    }
                }
            }
        }
        out.tendons.push(TendonRoute { tendon: h, route });
    }
    for (h, p) in ext.pulleys.iter() {
        if used.get(h.index()).copied().unwrap_or(false) {
            if let Some(g) = pulley_geom(&f, h, p) {
                out.pulleys.push(g);
            }
        }
    }
    out
}

/// The wrap's pulley, joint and world geometry at zero.
fn wrap_geom(
    f: &Frames<'_>,
    analysis: &Analysed,
    h: Handle<Pulley>,
    sense: i8,
) -> Result<W, NotRouted> {
    let p = analysis.ext().pulleys.get(h).ok_or(NotRouted::Incomplete)?;
    // A `link` pulley turns about its arm joint's axis; its sense is
    // written about its own joint's axis, flipped when that points the
    // other way (the analysis' rule, spec §2).
    let (joint, flip) = match &p.mount {
        Mount::Joint { joint: Some(j), .. } => (*j, 1.0),
        Mount::Link { .. } => {
            let lp = f.link_pulley(h).ok_or(NotRouted::LinkPulley(h))?;
            (lp.arm, if lp.flip { -1.0 } else { 1.0 })
        }
        Mount::Joint { joint: None, .. } | Mount::Invalid => return Err(NotRouted::Incomplete),
    };
    let j = f.robot.joints.get(joint).ok_or(NotRouted::Incomplete)?;
    let (Some(parent), Some(child)) = (j.parent, j.child) else {
        return Err(NotRouted::Incomplete);
    };
    let (c, a) = pulley_axis(f, h, p).ok_or(NotRouted::Incomplete)?;
    let limits = match (j.kind, &j.limit) {
        (Some(JointKind::Revolute), Some(l)) => Some((
            l.lower.as_ref().map_or(0.0, |v| v.value),
            l.upper.as_ref().map_or(0.0, |v| v.value),
        )),
        (Some(JointKind::Revolute), None) => Some((0.0, 0.0)),
        _ => None,
    };
    Ok(W {
        pulley: h,
        joint,
        sigma: f64::from(sense) * flip,
        c,
        a,
        r: p.radius.as_ref().ok_or(NotRouted::Incomplete)?.value,
        parent,
        child,
        fixed: p.fixed_to.as_deref().and_then(|(_, l)| *l),
        limits,
    })
}

/// A joint's origin moved `offset` along its unit axis, and that axis, in
/// the world at zero.
fn joint_axis(f: &Frames<'_>, j: Handle<Joint>, offset: f64) -> Option<(Vec3, Vec3)> {
    let (origin, a) = (*f.axes.get(j.index())?)?;
    Some((origin + a * offset, a))
}

/// A joint's origin and unit axis in the world at zero (`poses`: the
/// links' poses at zero).
fn axis_at_zero(poses: &[Iso3], j: &Joint) -> Option<(Vec3, Vec3)> {
    let parent = poses.get(j.parent?.index())?;
    let frame = parent * iso_from_xyz_rpy(j.origin.xyz, j.origin.rpy);
    let a = frame.rotation * Vec3::from(j.axis);
    let a = crate::kinematics::math::normalize(&a)?;
    Some((frame.translation.vector, a))
}

/// The pulley's centre and unit axis (its joint's way) in the world at
/// zero. A `joint` pulley: `offset` along the joint's axis from its
/// origin. A `link` pulley: on its arm joint's axis, in the plane of its
/// own joint's origin moved `offset` along its own axis (where the pulley
/// link is), the axis the arm joint's.
fn pulley_axis(f: &Frames<'_>, h: Handle<Pulley>, p: &Pulley) -> Option<(Vec3, Vec3)> {
    let offset = p.offset.as_ref().map_or(0.0, |o| o.value);
    match &p.mount {
        Mount::Joint { joint: Some(j), .. } => joint_axis(f, *j, offset),
        Mount::Link { .. } => {
            let lp = f.link_pulley(h)?;
            let (ac, aa) = joint_axis(f, lp.arm, 0.0)?;
            let (oc, _) = joint_axis(f, lp.own, offset)?;
            Some((ac + aa * aa.dot(&(oc - ac)), aa))
        }
        Mount::Joint { joint: None, .. } | Mount::Invalid => None,
    }
}

/// The cylinder of one pulley: on its fixed link or its joint's parent, or
/// for a `link` pulley in that link.
fn pulley_geom(f: &Frames<'_>, h: Handle<Pulley>, p: &Pulley) -> Option<PulleyGeom> {
    let (c, a) = pulley_axis(f, h, p)?;
    let link = match &p.mount {
        Mount::Joint { joint: Some(j), .. } => {
            let j = f.robot.joints.get(*j)?;
            p.fixed_to.as_deref().and_then(|(_, l)| *l).or(j.parent)?
        }
        Mount::Link { .. } => f.robot.joints.get(f.link_pulley(h)?.own)?.child?,
        Mount::Joint { joint: None, .. } | Mount::Invalid => return None,
    };
    let pose = f.poses.get(link.index())?;
    let radius = p.radius.as_ref()?.value;
    Some(PulleyGeom {
        pulley: h,
        link,
        centre: pose.inverse_transform_point(&c.into()).coords,
        axis: pose.inverse_transform_vector(&a),
        radius,
        width: p.width.as_ref().map_or(radius / 2.0, |w| w.value),
    })
}

/// The route of tendon `t`.
fn route(
    f: &Frames<'_>,
    analysis: &Analysed,
    h: Handle<Tendon>,
    t: &Tendon,
) -> Result<Route, NotRouted> {
    let mut ws = Vec::with_capacity(t.wraps.len());
    for w in &t.wraps {
        let (Some(p), Some(s)) = (w.pulley, &w.sense) else {
            return Err(NotRouted::Incomplete);
        };
        ws.push(wrap_geom(f, analysis, p, s.value)?);
    }
    let last = *ws.last().ok_or(NotRouted::Incomplete)?;
    let Some(end_link) = last.fixed else {
        return Err(NotRouted::EndsOnIdler(last.pulley));
    };
    let passive = ws.len() > 1 && ws.first().is_some_and(|w| w.fixed.is_some());
    // Tangent points on each pulley: toward the proximal and distal side.
    let mut prox: Vec<Option<Vec3>> = vec![None; ws.len()];
    let mut dist: Vec<Option<Vec3>> = vec![None; ws.len()];
    let mut between: Vec<(SiteRole, Vec<Anchor>)> = Vec::with_capacity(ws.len());
    for k in 0..ws.len().saturating_sub(1) {
        let (Some(a), Some(b)) = (ws.get(k), ws.get(k + 1)) else {
            return Err(NotRouted::Incomplete);
        };
        let carrier = carrier(f, a, b).ok_or(NotRouted::Incomplete)?;
        let vias: Vec<(usize, &Via)> = t
            .vias
            .iter()
            .enumerate()
            .filter(|(_, v)| v.after == k)
            .collect();
        let (ta, tb, sites) = if vias.is_empty() {
            pair_tangent(f, a, b, carrier)?
        } else {
            via_path(f, a, b, carrier, &vias)?
        };
        if let (Some(d), Some(p)) = (dist.get_mut(k), prox.get_mut(k + 1)) {
            (*d, *p) = (Some(ta), Some(tb));
        }
        let role = if vias.is_empty() {
            SiteRole::Segment
        } else {
            SiteRole::Via
        };
        between.push((role, sites));
    }
    let first = *ws.first().ok_or(NotRouted::Incomplete)?;
    let start_link = match (passive, first.fixed) {
        (true, Some(l)) => l,
        _ => first.parent,
    };
    let ends = Ends {
        start_link,
        passive,
        end_link,
    };
    assemble(f, h, &ws, &mut prox, &mut dist, &between, &ends)
}

/// The links the two ends are fixed in.
struct Ends {
    start_link: Handle<Link>,
    passive: bool,
    end_link: Handle<Link>,
}

/// The carrier of two consecutive wraps: the link (body) both joints touch.
fn carrier(f: &Frames<'_>, a: &W, b: &W) -> Option<Handle<Link>> {
    [a.child, a.parent]
        .into_iter()
        .find(|&l| f.same_body(l, b.parent) || f.same_body(l, b.child))
}

/// Signed angle from `u` to `v` about unit `w`, in (−π, π].
fn angle(u: &Vec3, v: &Vec3, w: &Vec3) -> f64 {
    w.dot(&u.cross(v)).atan2(u.dot(v))
}

/// `v` turned by `ang` about unit `axis`.
fn turn(v: &Vec3, axis: &Vec3, ang: f64) -> Vec3 {
    nalgebra::UnitQuaternion::from_axis_angle(&nalgebra::Unit::new_normalize(*axis), ang) * v
}

/// `v` without its component along unit `n`.
fn flat(v: &Vec3, n: &Vec3) -> Vec3 {
    v - n * n.dot(v)
}

/// The common tangent of two pulleys on parallel axes: the tangent points
/// on `a` (proximal) and `b`, and the sites on the carrier between them.
fn pair_tangent(
    f: &Frames<'_>,
    a: &W,
    b: &W,
    carrier: Handle<Link>,
) -> Result<(Vec3, Vec3, Vec<Anchor>), NotRouted> {
    let n = a.a;
    if n.cross(&b.a).norm() > PARALLEL_TOL {
        return Err(NotRouted::NotParallel(a.pulley, b.pulley));
    }
    let ea = a.sigma;
    let eb = b.sigma * n.dot(&b.a).signum();
    let d_vec = flat(&(a.c - b.c), &n);
    let len = d_vec.norm();
    let rho = ea * a.r - eb * b.r;
    if len <= rho.abs() * (1.0 + 1e-9) || len == 0.0 {
        return Err(NotRouted::NoTangent(a.pulley, b.pulley));
    }
    let dh = d_vec / len;
    let m = n.cross(&dh);
    let sb = -rho / len;
    let cb = (1.0 - sb * sb).max(0.0).sqrt();
    let d = dh * cb + m * sb;
    let u = n.cross(&d);
    let ta = a.c - u * (ea * a.r);
    let tb = b.c - u * (eb * b.r);
    let ha = n.dot(&a.c);
    let hb = n.dot(&b.c);
    let at = |s: f64, h: f64| {
        let p = ta + (tb - ta) * s;
        f.anchor(carrier, p + n * (h - n.dot(&p)))
    };
    let sites = if (ha - hb).abs() <= PLANE_TOL {
        vec![at(0.5, ha)]
    } else {
        vec![at(0.25, ha), at(0.75, hb)]
    };
    Ok((ta, tb, sites))
}

/// Tangent point on pulley `w` of the line to the external point `p`:
/// `toward` when the tendon moves from the pulley to `p`, else from `p`.
fn tangent_from(w: &W, p: &Vec3, toward: bool) -> Option<Vec3> {
    let v = flat(&(p - w.c), &w.a);
    let dist = v.norm();
    if dist <= w.r {
        return None;
    }
    let vh = v / dist;
    let (cosg, sing) = (w.r / dist, (1.0 - (w.r / dist).powi(2)).sqrt());
    let pick = |s: f64| {
        let rh = vh * cosg + w.a.cross(&vh) * (s * sing);
        let t = w.c + rh * w.r;
        let dir = if toward { p - t } else { t - p };
        let want = -(w.a.cross(&dir)) * w.sigma;
        (t, rh.dot(&want))
    };
    let (t1, g1) = pick(1.0);
    let (t2, g2) = pick(-1.0);
    Some(if g1 >= g2 { t1 } else { t2 })
}

/// The path between two pulleys through the user's via points.
fn via_path(
    f: &Frames<'_>,
    a: &W,
    b: &W,
    carrier: Handle<Link>,
    vias: &[(usize, &Via)],
) -> Result<(Vec3, Vec3, Vec<Anchor>), NotRouted> {
    let mut sites = Vec::with_capacity(vias.len());
    for (i, v) in vias {
        let (Some(link), Some(xyz)) = (v.link, &v.xyz) else {
            return Err(NotRouted::Incomplete);
        };
        if !f.same_body(link, carrier) {
            return Err(NotRouted::ViaNotOnCarrier(*i));
        }
        let world = f.to_world(link, Vec3::from(xyz.value));
        sites.push((*i, f.anchor(link, world)));
    }
    let (Some(&(i0, s0)), Some(&(i1, s1))) = (sites.first(), sites.last()) else {
        return Err(NotRouted::Incomplete);
    };
    for (i, s, w) in [(i0, s0, a), (i1, s1, b)] {
        let off = w.a.dot(&(s.world - w.c));
        if off.abs() > PLANE_TOL {
            return Err(NotRouted::ViaOffPlane(i, w.pulley, off));
        }
    }
    // The tendon moves toward the proximal end: from the first via onto `a`,
    // and from `b` toward the last via.
    let ta = tangent_from(a, &s0.world, false).ok_or(NotRouted::ViaInsidePulley(i0, a.pulley))?;
    let tb = tangent_from(b, &s1.world, true).ok_or(NotRouted::ViaInsidePulley(i1, b.pulley))?;
    Ok((ta, tb, sites.into_iter().map(|(_, s)| s).collect()))
}

/// The sign s of the wrap angle's change: φ = φ0 − σ s θ, +1 when the
/// tendon comes from the joint's parent side and leaves on its child side.
fn side_sign(f: &Frames<'_>, w: &W, x: Handle<Link>, y: Handle<Link>) -> Result<f64, NotRouted> {
    if f.same_body(x, y) {
        Ok(0.0)
    } else if f.same_body(x, w.parent) && f.same_body(y, w.child) {
        Ok(1.0)
    } else if f.same_body(x, w.child) && f.same_body(y, w.parent) {
        Ok(-1.0)
    } else {
        Err(NotRouted::Incomplete)
    }
}

/// A free end's wrap angle: the contact range centred on the limits.
fn free_wrap(e: f64, limits: Option<(f64, f64)>, max_wrap: f64) -> f64 {
    let (lo, hi) = limits.unwrap_or((0.0, 0.0));
    (max_wrap / 2.0 + e * (lo + hi) / 2.0).clamp(0.05 * max_wrap, 0.95 * max_wrap)
}

/// The margin below π that keeps MuJoCo's sidesite on the wrap's side:
/// the side point sits `gap` before the direction of the next site at
/// lift-off, so it stays between the two sites for wrap angles up to π − gap.
fn gap(next_len: f64, r: f64) -> f64 {
    (0.5 * (next_len / r).atan()).min(0.1)
}

/// The wrap angle of `w` between the tangent points (unit radials) `rd`
/// (distal side) and `rp` (proximal side), measured σ about the axis.
fn wrap_angle(w: &W, rd: &Vec3, rp: &Vec3) -> f64 {
    w.sigma * angle(rd, rp, &w.a)
}

/// The contact range over the joint: 0 < φ0 − e θ < max.
fn contact_range(phi0: f64, e: f64, max: f64) -> (f64, f64) {
    if e > 0.0 {
        (phi0 - max, phi0)
    } else if e < 0.0 {
        (-phi0, max - phi0)
    } else {
        (f64::NEG_INFINITY, f64::INFINITY)
    }
}

/// Links and sites around one wrap, as `assemble` finds them.
struct Around {
    x: Handle<Link>,
    y: Handle<Link>,
    /// The site after (world).
    after: Vec3,
}

/// Puts the path together: free ends placed, each wrap's contact and side.
fn assemble(
    f: &Frames<'_>,
    h: Handle<Tendon>,
    ws: &[W],
    prox: &mut [Option<Vec3>],
    dist: &mut [Option<Vec3>],
    between: &[(SiteRole, Vec<Anchor>)],
    ends: &Ends,
) -> Result<Route, NotRouted> {
    let n = ws.len();
    let (start, end) = place_ends(f, ws, prox, dist, between, ends)?;
    let site_of = |k: usize, first_site: bool| -> Option<Anchor> {
        let (_, s) = between.get(k)?;
        if first_site {
            s.first().copied()
        } else {
            s.last().copied()
        }
    };
    let mut path = vec![PathItem::Site {
        role: SiteRole::Start,
        at: start,
    }];
    let mut contact = Vec::with_capacity(n);
    for (k, w) in ws.iter().enumerate() {
        let before = if k == 0 {
            Some(start)
        } else {
            site_of(k - 1, false)
        };
        let after = if k + 1 == n {
            Some(end)
        } else {
            site_of(k, true)
        };
        let (Some(before), Some(after)) = (before, after) else {
            return Err(NotRouted::Incomplete);
        };
        let around = Around {
            x: before.link,
            y: after.link,
            after: after.world,
        };
        let (c, side) = wrap_contact(
            f,
            w,
            &around,
            prox.get(k).copied().flatten(),
            dist.get(k).copied().flatten(),
        )?;
        contact.push(c);
        path.push(PathItem::Wrap {
            pulley: w.pulley,
            side,
        });
        if let Some((role, sites)) = between.get(k) {
            for s in sites {
                path.push(PathItem::Site {
                    role: *role,
                    at: *s,
                });
            }
        }
    }
    path.push(PathItem::Site {
        role: SiteRole::End,
        at: end,
    });
    let (segments, straight) = segments(f, &path, prox, dist);
    let arcs: f64 = ws.iter().zip(&contact).map(|(w, c)| w.r * c.wrap0).sum();
    Ok(Route {
        tendon: h,
        path,
        segments,
        contact,
        length0: straight + arcs,
    })
}

/// Places the free ends: the last end tied to the last pulley's rim after
/// a wrap centred on its joint's limits, then the first end (along the
/// tangent from the link before the first joint, or tied to the first
/// pulley's rim for a passive tendon). Returns the two end sites.
fn place_ends(
    f: &Frames<'_>,
    ws: &[W],
    prox: &mut [Option<Vec3>],
    dist: &mut [Option<Vec3>],
    between: &[(SiteRole, Vec<Anchor>)],
    ends: &Ends,
) -> Result<(Anchor, Anchor), NotRouted> {
    let n = ws.len();
    let delta = (1.0 / RIM).acos();
    let (first, last) = (
        ws.first().ok_or(NotRouted::Incomplete)?,
        ws.last().ok_or(NotRouted::Incomplete)?,
    );
    if n == 1 {
        if let Some(d) = dist.first_mut() {
            *d = Some(first.c + any_perpendicular(&first.a) * first.r);
        }
    }
    // The last end: a free wrap from the proximal tangent point (n > 1).
    let site_of = |k: usize, first_site: bool| -> Option<Anchor> {
        let (_, s) = between.get(k)?;
        if first_site {
            s.first().copied()
        } else {
            s.last().copied()
        }
    };
    if n > 1 {
        let rp = unit(prox.last().copied().flatten(), last)?;
        let x = site_of(n - 2, false).ok_or(NotRouted::Incomplete)?.link;
        let e = last.sigma * side_sign(f, last, x, ends.end_link)?;
        let max = PI - gap(last.r * delta.tan(), last.r);
        let phi0 = free_wrap(e, last.limits, max);
        if let Some(d) = dist.last_mut() {
            *d = Some(last.c + turn(&rp, &last.a, -last.sigma * phi0) * last.r);
        }
    }
    let rd_last = unit(dist.last().copied().flatten(), last)?;
    let end = f.anchor(
        ends.end_link,
        last.c + turn(&rd_last, &last.a, -last.sigma * delta) * (last.r * RIM),
    );
    // The first end: a free wrap to the distal tangent point.
    let rd0 = unit(dist.first().copied().flatten(), first)?;
    let next0 = site_of(0, true).map_or(end.world, |s| s.world);
    let y0 = site_of(0, true).map_or(ends.end_link, |s| s.link);
    let e0 = first.sigma * side_sign(f, first, ends.start_link, y0)?;
    let td0 = first.c + rd0 * first.r;
    let max0 = PI - gap(flat(&(next0 - td0), &first.a).norm(), first.r);
    let phi0 = free_wrap(e0, first.limits, max0);
    let rp0 = turn(&rd0, &first.a, first.sigma * phi0);
    if let Some(p) = prox.first_mut() {
        *p = Some(first.c + rp0 * first.r);
    }
    let start_world = if ends.passive {
        first.c + turn(&rp0, &first.a, first.sigma * delta) * (first.r * RIM)
    } else {
        first.c + rp0 * first.r + first.a.cross(&rp0) * (first.sigma * 2.0 * first.r)
    };
    Ok((f.anchor(ends.start_link, start_world), end))
}

/// The unit radial of tangent point `t` on `w`.
fn unit(t: Option<Vec3>, w: &W) -> Result<Vec3, NotRouted> {
    let t = t.ok_or(NotRouted::Incomplete)?;
    crate::kinematics::math::normalize(&flat(&(t - w.c), &w.a)).ok_or(NotRouted::Incomplete)
}

/// One wrap's contact range and MuJoCo side point.
fn wrap_contact(
    f: &Frames<'_>,
    w: &W,
    around: &Around,
    tp: Option<Vec3>,
    td: Option<Vec3>,
) -> Result<(Contact, Anchor), NotRouted> {
    let rp = unit(tp, w)?;
    let rd = unit(td, w)?;
    let e = w.sigma * side_sign(f, w, around.x, around.y)?;
    let len1 = flat(&(around.after - (w.c + rd * w.r)), &w.a).norm();
    let g = gap(len1, w.r);
    let max = PI - g;
    let phi0 = wrap_angle(w, &rd, &rp);
    if !(-1e-9..max).contains(&phi0) {
        return Err(NotRouted::NoContactAtZero(w.pulley, phi0));
    }
    let dir = turn(&rp, &w.a, -w.sigma * ((len1 / w.r).atan() - g));
    let side = f.anchor(around.x, w.c + dir * (1.5 * w.r));
    Ok((
        Contact {
            pulley: w.pulley,
            joint: w.joint,
            wrap0: phi0,
            rate: -e,
            range: contact_range(phi0, e, max),
            max_wrap: max,
            limits: w.limits,
        },
        side,
    ))
}

/// The straight pieces: first end → first pulley, between pulleys (through
/// their sites), last pulley → last end; each in the frame of its link;
/// and their total length at zero.
fn segments(
    f: &Frames<'_>,
    path: &[PathItem],
    prox: &[Option<Vec3>],
    dist: &[Option<Vec3>],
) -> (Vec<Segment>, f64) {
    let mut out = Vec::new();
    let mut length = 0.0;
    let mut k = 0;
    let wrap = |item: &PathItem| match item {
        PathItem::Wrap { pulley, .. } => Some(*pulley),
        PathItem::Site { .. } => None,
    };
    // The next wrap at or after each item (one backward pass: linear).
    let mut next = vec![None; path.len()];
    let mut seen = None;
    for (slot, item) in next.iter_mut().zip(path).rev() {
        seen = wrap(item).or(seen);
        *slot = seen;
    }
    let mut before = None;
    for (i, pair) in path.windows(2).enumerate() {
        let [a, b] = pair else { continue };
        before = wrap(a).or(before);
        let after = next.get(i + 1).copied().flatten();
        let seg = match (a, b) {
            (PathItem::Site { at: p, .. }, PathItem::Site { at: q, .. }) => {
                Some((p.link, p.world, q.world))
            }
            (PathItem::Site { at: p, .. }, PathItem::Wrap { .. }) => {
                prox.get(k).copied().flatten().map(|t| (p.link, p.world, t))
            }
            (PathItem::Wrap { .. }, PathItem::Site { at: q, .. }) => {
                let s = dist.get(k).copied().flatten().map(|t| (q.link, t, q.world));
                k += 1;
                s
            }
            (PathItem::Wrap { .. }, PathItem::Wrap { .. }) => None,
        };
        if let Some((link, from, to)) = seg {
            length += (to - from).norm();
            out.push(Segment {
                link,
                from: f.anchor(link, from).local,
                to: f.anchor(link, to).local,
                between: [before, after],
            });
        }
    }
    (out, length)
}

/// T023 for every wrap of `r` whose contact range does not cover its
/// joint's limits.
pub fn lift_off(robot: &Robot, analysis: &Analysed, r: &Route) -> Vec<Diagnostic> {
    let Some(t) = analysis.ext().tendons.get(r.tendon) else {
        return Vec::new();
    };
    r.contact
        .iter()
        .filter(|c| c.narrower_than_limits())
        .map(|c| {
            let joint = robot.joints.get(c.joint).map_or("?", |j| j.name.value.as_str());
            let pulley = analysis.ext().pulleys.get(c.pulley).map_or("?", |p| p.name.value.as_str());
            let limits = c.limits.map_or_else(
                || "it has no limits".to_string(),
                |(a, b)| format!("its limits are [{}]", crate::xml::num::nums(&[a, b])),
            );
            Diagnostic::new(
                codes::TENDON_LIFTS_OFF,
                format!(
                    "tendon `{}` keeps contact with pulley `{pulley}` only for `{joint}` in ({}, {}) rad; {limits}",
                    t.name.value,
                    crate::xml::num::nums(&[c.range.0]),
                    crate::xml::num::nums(&[c.range.1]),
                ),
            )
            .at(t.span)
            .help("outside that range the wrap angle reaches 0 (the tendon lifts off) or π, and the tendon no longer follows A there")
        })
        .collect()
}
