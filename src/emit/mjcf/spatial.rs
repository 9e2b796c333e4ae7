//! `--tendons spatial`: the tendon extension's tendons as MuJoCo
//! `<spatial>` tendons routed over cylinder geoms, from the routes of
//! [`crate::analysis::route`] (docs/mjcf.md, "Spatial tendons").
//!
//! Each pulley a routed tendon wraps is a cylinder (group 1, no contact,
//! no mass) on its joint axis, in the body of the link it is fixed to (an
//! idler: its joint's parent). Each routed tendon gets its sites (first
//! end, the segments' midpoints or the user's via points, last end) and
//! one side site per wrap, in the bodies the route puts them in; the
//! `<spatial>` element lists them with the geoms in path order. MuJoCo's
//! length of a spatial tendon is its path length L = L0 − s, so its
//! Jacobian is −(row of A) and its motor's gear is −g (the writer in
//! `tendons.rs`): the moment, and so `qfrc_actuator`, is that of the fixed
//! tendon; a position actuator is a `<general>` whose bias subtracts L0, so
//! its control is still the length drawn out. A `link` pulley's cylinder is
//! in the pulley link's own body (it turns about its own axis, the arm
//! joint's). A tendon that has no route stays a fixed tendon with M013; a
//! route whose contact range is narrower than a joint's limits is T023.

use super::names::NameSet;
use crate::analysis::Analysed;
use crate::analysis::route::{self, NotRouted, PathItem, Route, SiteRole};
use crate::diag::{Diagnostic, codes};
use crate::emit::xml::El;
use crate::kinematics::math::{Vec3, z_to};
use crate::model::{Handle, Link, Robot, Tendon};
use crate::xml::num::nums;
use std::collections::BTreeMap;

/// What the spatial mapping adds to the document.
#[derive(Debug, Default)]
pub struct Spatial {
    /// Geoms and sites per robot link index (a `world` link's go in the
    /// world body: see [`Spatial::world`]).
    pub extras: Vec<Vec<El>>,
    /// Items on a `world` link, in the world body.
    pub world: Vec<El>,
    /// The `<spatial>` element (unnamed) of each routed tendon and its
    /// length at `qpos0` (m, [`Route::length0`]).
    tendons: BTreeMap<usize, (El, f64)>,
}

impl Spatial {
    /// The `<spatial>` element of tendon `h` and its length at `qpos0`,
    /// when it has a route.
    pub fn tendon(&self, h: Handle<Tendon>) -> Option<(&El, f64)> {
        self.tendons.get(&h.index()).map(|(el, l0)| (el, *l0))
    }
}

/// Plans the spatial tendons of a complete analysis; `None` (nothing
/// written) when it is not complete (the tendon writer reports M012).
pub fn plan(
    robot: &Robot,
    analysis: &Analysed,
    is_world: impl Fn(Handle<Link>) -> bool,
    diags: &mut Vec<Diagnostic>,
) -> Option<Spatial> {
    analysis.complete().ok()?;
    let routes = route::routes(robot, analysis);
    let mut out = Spatial {
        extras: vec![Vec::new(); robot.links.len()],
        ..Spatial::default()
    };
    let mut geoms = NameSet::default();
    let mut geom_names = BTreeMap::new();
    for g in &routes.pulleys {
        let Some(p) = analysis.ext().pulleys.get(g.pulley) else {
            continue;
        };
        let name = geoms.claim(&format!("pulley_{}", p.name.value));
        let rot = z_to(&g.axis);
        let el = El::new("geom")
            .attr("name", &name)
            .attr("type", "cylinder")
            .attr_nums("size", &[g.radius, g.width / 2.0])
            .attr_nums("pos", &vec3(&g.centre))
            .attr_nums("quat", &[rot.w, rot.i, rot.j, rot.k])
            .attr("contype", "0")
            .attr("conaffinity", "0")
            .attr("group", "1")
            .attr("density", "0")
            .attr("rgba", "0.8 0.6 0.2 1");
        out.place(g.link, el, &is_world);
        geom_names.insert(g.pulley.index(), name);
    }
    let mut sites = NameSet::default();
    for tr in &routes.tendons {
        let Some(t) = analysis.ext().tendons.get(tr.tendon) else {
            continue;
        };
        match &tr.route {
            Ok(r) => {
                let el = out.route_sites(
                    robot,
                    analysis,
                    r,
                    &t.name.value,
                    &geom_names,
                    &mut sites,
                    &is_world,
                );
                out.tendons.insert(tr.tendon.index(), (el, r.length0));
                // With via points the route is the user's, and lint reports
                // its T023 (already among the writer's findings).
                if t.vias.is_empty() {
                    diags.extend(route::lift_off(robot, analysis, r));
                }
            }
            Err(why) => diags.push(not_routed(robot, analysis, t, why)),
        }
    }
    Some(out)
}

impl Spatial {
    /// Puts `el` in `link`'s body (or the world body).
    fn place(&mut self, link: Handle<Link>, el: El, is_world: &impl Fn(Handle<Link>) -> bool) {
        if is_world(link) {
            self.world.push(el);
        } else if let Some(slot) = self.extras.get_mut(link.index()) {
            slot.push(el);
        }
    }

    /// The sites of one route in their bodies, and its `<spatial>` element.
    #[allow(clippy::too_many_arguments)]
    fn route_sites(
        &mut self,
        robot: &Robot,
        analysis: &Analysed,
        r: &Route,
        tendon: &str,
        geoms: &BTreeMap<usize, String>,
        names: &mut NameSet,
        is_world: &impl Fn(Handle<Link>) -> bool,
    ) -> El {
        let _ = robot;
        let mut el = El::new("spatial")
            .attr("width", "0.001")
            .attr("rgba", "0.9 0.2 0.2 1");
        let mut n_seg = 0;
        for item in &r.path {
            match item {
                PathItem::Site { role, at } => {
                    let want = match role {
                        SiteRole::Start => format!("{tendon}_start"),
                        SiteRole::End => format!("{tendon}_end"),
                        SiteRole::Segment | SiteRole::Via => {
                            n_seg += 1;
                            format!(
                                "{tendon}_{}{n_seg}",
                                if *role == SiteRole::Via { "via" } else { "s" }
                            )
                        }
                    };
                    let name = names.claim(&want);
                    self.place(at.link, site(&name, &at.local), is_world);
                    el.push(El::new("site").attr("site", name));
                }
                PathItem::Wrap { pulley, side } => {
                    let pname = analysis
                        .ext()
                        .pulleys
                        .get(*pulley)
                        .map_or("?", |p| p.name.value.as_str());
                    let name = names.claim(&format!("{tendon}_side_{pname}"));
                    self.place(side.link, site(&name, &side.local), is_world);
                    let geom = geoms.get(&pulley.index()).cloned().unwrap_or_default();
                    el.push(El::new("geom").attr("geom", geom).attr("sidesite", name));
                }
            }
        }
        el
    }
}

/// A small site at `pos`.
fn site(name: &str, pos: &Vec3) -> El {
    El::new("site")
        .attr("name", name)
        .attr_nums("pos", &vec3(pos))
        .attr("size", "0.001")
        .attr("group", "3")
}

fn vec3(v: &Vec3) -> [f64; 3] {
    [v.x, v.y, v.z]
}

fn pulley_name(analysis: &Analysed, h: Handle<crate::model::Pulley>) -> String {
    analysis
        .ext()
        .pulleys
        .get(h)
        .map_or_else(|| "?".to_string(), |p| p.name.value.as_str().to_owned())
}

/// M013: the tendon stays a fixed tendon, and why.
fn not_routed(robot: &Robot, analysis: &Analysed, t: &Tendon, why: &NotRouted) -> Diagnostic {
    let name = &t.name.value;
    let p = |h| pulley_name(analysis, h);
    let link = |i: usize| {
        t.vias
            .get(i)
            .and_then(|v| v.link_name.as_ref())
            .map_or("?", |n| n.value.as_str())
            .to_string()
    };
    let (what, help) = match why {
        NotRouted::NotParallel(a, b) => (
            format!("the axes of pulleys `{}` and `{}` are not parallel", p(*a), p(*b)),
            "give the path between them with <capstan:via link=\"CARRIER\" xyz=\"…\"/> points in both pulleys' planes (docs/mjcf.md)".to_string(),
        ),
        NotRouted::NoTangent(a, b) => (
            format!("pulleys `{}` and `{}` overlap: they have no common tangent on the side their senses give", p(*a), p(*b)),
            "check the radii, the senses and the joint origins".to_string(),
        ),
        NotRouted::LinkPulley(a) => (
            format!("pulley `{}` is given by `link` and is coaxial with no arm joint", p(*a)),
            "see T013: the pulley link's joint must share its axis with an arm joint".to_string(),
        ),
        NotRouted::EndsOnIdler(a) => (
            format!("its last pulley `{}` is an idler: nothing holds the end", p(*a)),
            "fix the last pulley to its link with `fixed_to`".to_string(),
        ),
        NotRouted::ViaNotOnCarrier(i) => (
            format!("via point {} is on link `{}`, not on the carrier of its two pulleys", i + 1, link(*i)),
            "a via point between two pulleys belongs to the link that holds both axes".to_string(),
        ),
        NotRouted::ViaOffPlane(i, a, off) => (
            format!("via point {} is {} m off the plane of pulley `{}`", i + 1, nums(&[*off]), p(*a)),
            "put the via point next to a pulley in that pulley's plane (perpendicular to its axis, through its centre)".to_string(),
        ),
        NotRouted::ViaInsidePulley(i, a) => (
            format!("via point {} is within the radius of pulley `{}`", i + 1, p(*a)),
            "move the via point outside the pulley".to_string(),
        ),
        NotRouted::NoContactAtZero(a, phi) => (
            format!("at the zero configuration it does not wrap pulley `{}` (wrap angle {} rad)", p(*a), nums(&[*phi])),
            "the tendon leaves that pulley at the zero configuration; check the senses and the geometry".to_string(),
        ),
        NotRouted::Incomplete => (
            "its sites could not be placed on the links its joints join".to_string(),
            "route the tendon over consecutive axes, proximal to distal".to_string(),
        ),
    };
    let _ = robot;
    Diagnostic::new(
        codes::MJCF_TENDON_NOT_ROUTED,
        format!("tendon `{name}` is written as a fixed tendon, not a spatial one: {what}"),
    )
    .at(t.span)
    .help(help)
}
