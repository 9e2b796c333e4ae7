//! What urdfdom (3.x, `urdf_parser/src/model.cpp` and `link.cpp`) makes of
//! a robot's visuals: which it keeps and which material each one gets.
//!
//! urdfdom's `parseURDF` registers every top-level `<material>` first (a
//! repeated name refuses the file: U006). Then it reads the `<link>`s in
//! document order; after each link, `assignMaterial` runs on each of its
//! visuals in order: a visual's material name that is already registered
//! (globally, or by an earlier visual) gives the visual the *registered*
//! material, whatever colour the visual writes itself; an unregistered name
//! with its own `<color rgba>` or `<texture filename>` registers the
//! visual's material under that name for every later visual; an
//! unregistered name with neither is "undefined" (a warning; the visual
//! has no colour) — even when a later link defines it. An empty name is
//! not looked up. `parseLink` stops at the first `<visual>` that
//! `parseVisual` refuses (no geometry, an unknown shape such as
//! `<capsule>`, a `<material>` without `name`): that visual and the later
//! ones are not read, so they register nothing.

use crate::model::{Handle, Link, MaterialRef, Robot, Shape, Visual};
use crate::source::Span;
use std::collections::BTreeMap;

/// A material as urdfdom registered it.
#[derive(Clone, Copy, Debug)]
pub struct Registered {
    /// The `<material>` element that registered the name.
    pub span: Span,
    pub color: Option<[f64; 4]>,
    /// The link whose visual registered it (`None`: a top-level material).
    pub link: Option<Handle<Link>>,
}

/// What urdfdom does with one visual's `<material>`.
#[derive(Clone, Copy, Debug)]
pub enum Outcome {
    /// The name was registered before: the visual gets that material.
    /// `differs`: the visual writes another colour of its own, which
    /// urdfdom ignores.
    Found { def: Registered, differs: bool },
    /// The visual's own colour or texture registers the name.
    Registers,
    /// A name only, not registered (yet): urdfdom warns "material '…'
    /// undefined" and the visual has no colour. `later`: a definition with
    /// a colour further on in the file (which MuJoCo's importer uses).
    Undefined { later: Option<Registered> },
}

/// One visual material that urdfdom reads.
#[derive(Clone, Copy, Debug)]
pub struct VisualMaterial<'r> {
    pub link: Handle<Link>,
    pub material: &'r MaterialRef,
    pub name: &'r str,
    pub outcome: Outcome,
}

/// Whether urdfdom's `parseVisual` accepts the visual.
pub fn visual_parses(v: &Visual) -> bool {
    let geometry = v
        .geometry
        .as_ref()
        .is_some_and(|g| !matches!(g.shape, Shape::Capsule { .. }));
    let material = v.material.as_ref().is_none_or(|m| m.name.is_some());
    geometry && material
}

/// The visuals urdfdom reads from a link: up to the first it refuses.
pub fn read_visuals(link: &Link) -> impl Iterator<Item = &Visual> {
    link.visuals.iter().take_while(|v| visual_parses(v))
}

fn inline(m: &MaterialRef) -> bool {
    m.color.is_some() || m.texture.is_some()
}

/// Calls `f` on every visual material urdfdom looks up, in its order, with
/// the outcome (an `Undefined`'s `later` left `None`: see
/// [`undefined_materials`]). No list is built: the 20,000-link chain's was
/// 3.4 MB at lint's peak for a rule that keeps none of it.
pub fn each_visual_material<'r>(robot: &'r Robot, mut f: impl FnMut(VisualMaterial<'r>)) {
    let mut registry: BTreeMap<&str, Registered> = BTreeMap::new();
    for m in robot.materials.values() {
        registry.entry(&m.name.value).or_insert(Registered {
            span: m.span,
            color: m.color,
            link: None,
        });
    }
    for (h, l) in robot.links.iter() {
        for v in read_visuals(l) {
            let Some(m) = &v.material else { continue };
            let Some(name) = m.name.as_ref().map(|n| n.value.as_str()) else {
                continue;
            };
            if name.is_empty() {
                continue;
            }
            let outcome = match registry.get(name) {
                Some(def) => Outcome::Found {
                    def: *def,
                    differs: m.color.is_some() && m.color() != def.color,
                },
                None if inline(m) => {
                    registry.insert(
                        name,
                        Registered {
                            span: m.span,
                            color: m.color(),
                            link: Some(h),
                        },
                    );
                    Outcome::Registers
                }
                None => Outcome::Undefined { later: None },
            };
            f(VisualMaterial {
                link: h,
                material: m,
                name,
                outcome,
            });
        }
    }
}

/// Every visual material urdfdom looks up, in its order, with the outcome.
pub fn visual_materials(robot: &Robot) -> Vec<VisualMaterial<'_>> {
    let mut out = Vec::new();
    each_visual_material(robot, |v| out.push(v));
    fill_later(&mut out);
    out
}

/// The visual materials urdfdom finds undefined, in its order, each with
/// its `later` definition: [`visual_materials`] filtered, but the whole
/// list is made only when some reference is undefined.
pub fn undefined_materials(robot: &Robot) -> Vec<VisualMaterial<'_>> {
    let mut any = false;
    each_visual_material(robot, |v| {
        any |= matches!(v.outcome, Outcome::Undefined { .. });
    });
    if !any {
        return Vec::new();
    }
    let mut all = visual_materials(robot);
    all.retain(|v| matches!(v.outcome, Outcome::Undefined { .. }));
    all
}

/// For each undefined reference, the first later visual that defines the
/// name with a colour.
fn fill_later<'r>(out: &mut [VisualMaterial<'r>]) {
    let defs: Vec<(usize, &'r str, Registered)> = out
        .iter()
        .enumerate()
        .filter(|(_, v)| v.material.color.is_some())
        .map(|(i, v)| {
            let def = Registered {
                span: v.material.span,
                color: v.material.color(),
                link: Some(v.link),
            };
            (i, v.name, def)
        })
        .collect();
    for (i, v) in out.iter_mut().enumerate() {
        if let Outcome::Undefined { later } = &mut v.outcome {
            *later = defs
                .iter()
                .find(|(j, n, _)| *j > i && *n == v.name)
                .map(|(_, _, d)| *d);
        }
    }
}
