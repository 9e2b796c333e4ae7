//! The MJCF writer on generated models. An [`arbitrary`] [`Model`] is a
//! tree of links and joints (every URDF joint type, axes, limits,
//! dynamics, mimics, inertials with physically valid tensors, every
//! geometry, materials) plus, optionally, tendon-extension pulleys,
//! tendons and drives. It is rendered to URDF text, read and linted like a
//! file (`Session`), validated for MJCF and written. The writer must not
//! panic, and a document it writes must be well-formed XML (parsed back
//! with `capstan::xml`) with a `<mujoco>` root.
#![no_main]

use arbitrary::Arbitrary;
use capstan::driver::session::Session;
use capstan::emit::mjcf::{Inputs, Options, emit, validate};
use capstan::source::{PackageResolver, SourceMap};
use capstan::xml::{ParseOptions, parse};
use libfuzzer_sys::fuzz_target;
use std::fmt::Write;

const MAX_LINKS: usize = 24;

/// A number from a small integer: `n / 64` (sign kept), a few exact values.
#[derive(Arbitrary, Debug, Clone, Copy)]
enum Num {
    Small(i8),
    Milli(i16),
    Zero,
    One,
    Pi,
}

impl Num {
    fn v(self) -> f64 {
        match self {
            Num::Small(n) => f64::from(n) / 64.0,
            Num::Milli(n) => f64::from(n) / 1000.0,
            Num::Zero => 0.0,
            Num::One => 1.0,
            Num::Pi => std::f64::consts::PI,
        }
    }
}

/// A strictly positive number in (0, 4].
#[derive(Arbitrary, Debug, Clone, Copy)]
struct Pos(u8);

impl Pos {
    fn v(self) -> f64 {
        (f64::from(self.0) + 1.0) / 64.0
    }
}

#[derive(Arbitrary, Debug, Clone, Copy)]
struct Origin {
    xyz: Option<[Num; 3]>,
    rpy: Option<[Num; 3]>,
}

#[derive(Arbitrary, Debug)]
struct Inertial {
    origin: Origin,
    mass: Pos,
    /// Principal moments; made to satisfy the triangle inequality.
    moments: [Pos; 3],
}

#[derive(Arbitrary, Debug)]
enum Shape {
    Box([Pos; 3]),
    Cylinder(Pos, Pos),
    Sphere(Pos),
    Capsule(Pos, Pos),
    /// A mesh in a package that does not exist (the writer refuses, or
    /// skips it with `skip_bad_meshes`).
    Mesh(Option<[Pos; 3]>),
}

#[derive(Arbitrary, Debug)]
struct Geom {
    origin: Origin,
    shape: Shape,
    named: bool,
    /// Index into the materials (visuals only).
    material: Option<u8>,
}

#[derive(Arbitrary, Debug)]
struct Link {
    inertial: Option<Inertial>,
    visuals: Vec<Geom>,
    collisions: Vec<Geom>,
}

#[derive(Arbitrary, Debug, Clone, Copy, PartialEq)]
enum JointType {
    Revolute,
    Continuous,
    Prismatic,
    Fixed,
    Floating,
    Planar,
}

#[derive(Arbitrary, Debug)]
enum Axis {
    Default,
    X,
    Y,
    Z,
    NegZ,
    Any([Num; 3]),
}

#[derive(Arbitrary, Debug)]
struct Joint {
    /// Parent: `parent % (index + 1)` among the links made so far.
    parent: u8,
    ty: JointType,
    origin: Origin,
    axis: Axis,
    /// lower, upper (upper ≥ lower), effort, velocity.
    limit: Option<(Num, Pos, Pos, Pos)>,
    dynamics: Option<(Pos, Pos)>,
    /// Mimic an earlier joint: index, multiplier, offset.
    mimic: Option<(u8, Num, Num)>,
}

#[derive(Arbitrary, Debug)]
struct Pulley {
    /// A joint index (the mechanism wants revolute joints; others give
    /// diagnostics).
    joint: u8,
    radius: Pos,
    /// Fixed to the joint's child link.
    fixed: bool,
}

#[derive(Arbitrary, Debug)]
struct Tendon {
    endless: bool,
    /// (pulley index, sense +).
    wraps: Vec<(u8, bool)>,
    actuator: Option<Pos>,
}

#[derive(Arbitrary, Debug)]
struct Model {
    named: bool,
    materials: Vec<[u8; 4]>,
    root: Link,
    links: Vec<(Joint, Link)>,
    pulleys: Vec<Pulley>,
    tendons: Vec<Tendon>,
    drives: Vec<u8>,
    floating_base: bool,
    no_visual: bool,
    fix_inertia: bool,
    skip_bad_meshes: bool,
    pulley_geoms: bool,
    spatial_tendons: bool,
}

fn origin(s: &mut String, o: &Origin) {
    if o.xyz.is_none() && o.rpy.is_none() {
        return;
    }
    s.push_str("<origin");
    if let Some([x, y, z]) = o.xyz {
        let _ = write!(s, " xyz=\"{} {} {}\"", x.v(), y.v(), z.v());
    }
    if let Some([r, p, y]) = o.rpy {
        let _ = write!(s, " rpy=\"{} {} {}\"", r.v(), p.v(), y.v());
    }
    s.push_str("/>");
}

fn geom(s: &mut String, tag: &str, g: &Geom, k: usize, materials: usize) {
    let _ = write!(s, "<{tag}");
    if g.named {
        let _ = write!(s, " name=\"{tag}{k}\"");
    }
    s.push('>');
    origin(s, &g.origin);
    s.push_str("<geometry>");
    match &g.shape {
        Shape::Box([a, b, c]) => {
            let _ = write!(s, "<box size=\"{} {} {}\"/>", a.v(), b.v(), c.v());
        }
        Shape::Cylinder(r, l) => {
            let _ = write!(s, "<cylinder radius=\"{}\" length=\"{}\"/>", r.v(), l.v());
        }
        Shape::Sphere(r) => {
            let _ = write!(s, "<sphere radius=\"{}\"/>", r.v());
        }
        Shape::Capsule(r, l) => {
            let _ = write!(s, "<capsule radius=\"{}\" length=\"{}\"/>", r.v(), l.v());
        }
        Shape::Mesh(scale) => {
            s.push_str("<mesh filename=\"package://no_such_package/m.stl\"");
            if let Some([a, b, c]) = scale {
                let _ = write!(s, " scale=\"{} {} {}\"", a.v(), b.v(), c.v());
            }
            s.push_str("/>");
        }
    }
    s.push_str("</geometry>");
    if tag == "visual"
        && let Some(m) = g.material
        && materials > 0
    {
        let _ = write!(s, "<material name=\"m{}\"/>", usize::from(m) % materials);
    }
    let _ = write!(s, "</{tag}>");
}

fn link(s: &mut String, k: usize, l: &Link, materials: usize) {
    let _ = write!(s, "<link name=\"l{k}\">");
    if let Some(i) = &l.inertial {
        let mut m: Vec<f64> = i.moments.iter().map(|p| p.v()).collect();
        m.sort_by(f64::total_cmp);
        m[2] = m[2].min(m[0] + m[1]);
        s.push_str("<inertial>");
        origin(s, &i.origin);
        let _ = write!(
            s,
            "<mass value=\"{}\"/><inertia ixx=\"{}\" ixy=\"0\" ixz=\"0\" iyy=\"{}\" iyz=\"0\" izz=\"{}\"/></inertial>",
            i.mass.v(),
            m[0],
            m[1],
            m[2]
        );
    }
    for (n, g) in l.visuals.iter().take(3).enumerate() {
        geom(s, "visual", g, n, materials);
    }
    for (n, g) in l.collisions.iter().take(3).enumerate() {
        geom(s, "collision", g, n, materials);
    }
    s.push_str("</link>\n");
}

fn type_name(t: JointType) -> &'static str {
    match t {
        JointType::Revolute => "revolute",
        JointType::Continuous => "continuous",
        JointType::Prismatic => "prismatic",
        JointType::Fixed => "fixed",
        JointType::Floating => "floating",
        JointType::Planar => "planar",
    }
}

fn urdf(m: &Model) -> String {
    let mut s = String::from("<?xml version=\"1.0\"?>\n<robot");
    if m.named {
        s.push_str(" name=\"gen\"");
    }
    s.push_str(" xmlns:capstan=\"urn:capstan:tendon:1\">\n");
    let materials = m.materials.len().min(4);
    for (k, c) in m.materials.iter().take(4).enumerate() {
        let f = |b: u8| f64::from(b) / 255.0;
        let _ = writeln!(
            s,
            "<material name=\"m{k}\"><color rgba=\"{} {} {} {}\"/></material>",
            f(c[0]),
            f(c[1]),
            f(c[2]),
            f(c[3])
        );
    }
    link(&mut s, 0, &m.root, materials);
    let links = &m.links[..m.links.len().min(MAX_LINKS)];
    for (i, (j, l)) in links.iter().enumerate() {
        let child = i + 1;
        link(&mut s, child, l, materials);
        let parent = usize::from(j.parent) % child;
        let _ = write!(
            s,
            "<joint name=\"j{child}\" type=\"{}\"><parent link=\"l{parent}\"/><child link=\"l{child}\"/>",
            type_name(j.ty)
        );
        origin(&mut s, &j.origin);
        match &j.axis {
            Axis::Default => {}
            Axis::X => s.push_str("<axis xyz=\"1 0 0\"/>"),
            Axis::Y => s.push_str("<axis xyz=\"0 1 0\"/>"),
            Axis::Z => s.push_str("<axis xyz=\"0 0 1\"/>"),
            Axis::NegZ => s.push_str("<axis xyz=\"0 0 -1\"/>"),
            Axis::Any([x, y, z]) => {
                let (x, y, z) = (x.v(), y.v(), z.v());
                let n = (x * x + y * y + z * z).sqrt();
                if n > 1e-3 {
                    let _ = write!(s, "<axis xyz=\"{} {} {}\"/>", x / n, y / n, z / n);
                }
            }
        }
        let needs_limit = matches!(j.ty, JointType::Revolute | JointType::Prismatic);
        match (&j.limit, needs_limit) {
            (Some((lo, span, effort, vel)), _) => {
                let _ = write!(
                    s,
                    "<limit lower=\"{}\" upper=\"{}\" effort=\"{}\" velocity=\"{}\"/>",
                    lo.v(),
                    lo.v() + span.v(),
                    effort.v(),
                    vel.v()
                );
            }
            (None, true) => {
                s.push_str("<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>")
            }
            (None, false) => {}
        }
        if let Some((d, f)) = j.dynamics {
            let _ = write!(
                s,
                "<dynamics damping=\"{}\" friction=\"{}\"/>",
                d.v(),
                f.v()
            );
        }
        if let Some((k, mul, off)) = j.mimic
            && i > 0
        {
            let target = usize::from(k) % i + 1;
            let _ = write!(
                s,
                "<mimic joint=\"j{target}\" multiplier=\"{}\" offset=\"{}\"/>",
                mul.v(),
                off.v()
            );
        }
        s.push_str("</joint>\n");
    }
    let joints = links.len();
    if joints > 0 {
        let pulleys = &m.pulleys[..m.pulleys.len().min(12)];
        for (p, pl) in pulleys.iter().enumerate() {
            let j = usize::from(pl.joint) % joints + 1;
            let _ = write!(
                s,
                "<capstan:pulley name=\"p{p}\" joint=\"j{j}\" radius=\"{}\"",
                pl.radius.v()
            );
            if pl.fixed {
                let _ = write!(s, " fixed_to=\"l{j}\"");
            }
            s.push_str("/>\n");
        }
        if !pulleys.is_empty() {
            for (t, td) in m.tendons.iter().take(6).enumerate() {
                let _ = write!(
                    s,
                    "<capstan:tendon name=\"t{t}\" type=\"{}\">",
                    if td.endless { "endless" } else { "open" }
                );
                for &(p, plus) in td.wraps.iter().take(8) {
                    let _ = write!(
                        s,
                        "<capstan:wrap pulley=\"p{}\" sense=\"{}\"/>",
                        usize::from(p) % pulleys.len(),
                        if plus { "+" } else { "-" }
                    );
                }
                if let Some(a) = td.actuator {
                    let _ = write!(
                        s,
                        "<capstan:actuator name=\"a{t}\" max_torque=\"{}\"/>",
                        a.v()
                    );
                }
                s.push_str("</capstan:tendon>\n");
            }
        }
        for (d, &j) in m.drives.iter().take(4).enumerate() {
            let _ = writeln!(
                s,
                "<capstan:drive joint=\"j{}\" name=\"d{d}\"/>",
                usize::from(j) % joints + 1
            );
        }
    }
    s.push_str("</robot>\n");
    s
}

fuzz_target!(|m: Model| {
    let text = urdf(&m);
    let mut s = Session::new(PackageResolver::new(), Default::default());
    let loaded = s.load_text("gen.urdf".into(), None, text.clone(), false);
    let Some(robot) = &loaded.robot else {
        panic!("generated URDF is not read: {:?}\n{text}", loaded.diags);
    };
    let analysis = s.analysis(&loaded);
    let lint = s.lint_with(&loaded, analysis.as_ref());
    let opts = Options {
        floating_base: m.floating_base,
        no_visual: m.no_visual,
        fix_inertia: m.fix_inertia,
        skip_bad_meshes: m.skip_bad_meshes,
        mesh_dir: None,
        pulley_geoms: m.pulley_geoms,
        spatial_tendons: m.spatial_tendons,
    };
    let Ok(v) = validate(robot, &lint, &opts) else {
        return;
    };
    let inputs = Inputs {
        resolver: &s.resolver,
        base_dir: None,
        fallback_name: "gen",
        analysis: analysis.as_ref(),
        reader: &s.reader,
    };
    let Ok(out) = emit(&v, &inputs, &opts) else {
        return;
    };
    let mut sm = SourceMap::new();
    let mjcf = capstan::source::Text::from(out.text.as_str());
    let id = sm.add("out.xml", None, mjcf.clone());
    let (doc, diags) = parse(&mjcf, id, &ParseOptions::default());
    let Some(doc) = doc else {
        panic!(
            "MJCF output is not well-formed XML: {diags:?}\n{}\nfrom\n{text}",
            out.text
        );
    };
    let root = doc.root.and_then(|r| doc.element(r)).map(|e| e.name());
    assert_eq!(root, Some("mujoco"), "{}", out.text);
});
