//! Large, valid URDFs for benchmarks (`benches/lint.rs`,
//! `bench/compare_check_urdf.py` through `examples/gen_robot.rs`) and tests.
//!
//! Every link looks like a real robot's: an `<inertial>` with a physically
//! valid inertia tensor, a `<visual>` with a material and a `<collision>`,
//! cylinders with origins; every joint is a revolute with an origin, an
//! axis and a limit. About 660 bytes per link and joint, so a 20,000-link
//! robot is about 13.3 MB. The output passes `capstan lint`
//! and `check_urdf` without findings (with [`Options::mesh`], once the mesh
//! file exists next to the URDF).

use std::fmt::Write;

/// The shape of the kinematic tree.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    /// `link_0 → link_1 → … → link_{n−1}`: the deepest tree.
    Chain,
    /// A complete tree of the given branching factor, breadth first:
    /// the parent of `link_k` is `link_{(k−1)/b}`.
    Wide(usize),
}

/// What to generate.
#[derive(Clone, Copy, Debug)]
pub struct Options {
    pub shape: Shape,
    /// Number of links (joints: one fewer).
    pub links: usize,
    /// Visual geometry `<mesh filename="meshes/link.stl"/>` (relative to
    /// the URDF) instead of a cylinder, so the mesh-existence rule has a
    /// file to stat per link.
    pub mesh: bool,
}

impl Options {
    pub fn chain(links: usize) -> Options {
        Options {
            shape: Shape::Chain,
            links,
            mesh: false,
        }
    }

    pub fn wide(links: usize, branching: usize) -> Options {
        Options {
            shape: Shape::Wide(branching.max(1)),
            links,
            mesh: false,
        }
    }
}

/// The relative path of the mesh that [`Options::mesh`] refers to.
pub const MESH_PATH: &str = "meshes/link.stl";

/// A URDF document for `o`.
pub fn urdf(o: &Options) -> String {
    let n = o.links.max(1);
    let mut s = String::with_capacity(n * 680 + 256);
    let kind = match o.shape {
        Shape::Chain => "chain".to_string(),
        Shape::Wide(b) => format!("wide{b}"),
    };
    let _ = writeln!(s, "<?xml version=\"1.0\"?>");
    let _ = writeln!(s, "<robot name=\"bench_{kind}_{n}\">");
    s.push_str(" <material name=\"grey\">\n  <color rgba=\"0.6 0.6 0.6 1\"/>\n </material>\n");
    for k in 0..n {
        link(&mut s, k, o.mesh);
        if k > 0 {
            let parent = match o.shape {
                Shape::Chain => k - 1,
                Shape::Wide(b) => (k - 1) / b,
            };
            joint(&mut s, k, parent, o.shape);
        }
    }
    s.push_str("</robot>\n");
    s
}

fn link(s: &mut String, k: usize, mesh: bool) {
    // Vary the numbers a little so that number parsing sees real digits.
    let m = 1.0 + (k % 7) as f64 * 0.125;
    let r = 0.04 + (k % 5) as f64 * 0.002;
    let l = 0.1 + (k % 3) as f64 * 0.01;
    // Solid cylinder about z: ixx = iyy = m(3r² + l²)/12, izz = m r²/2.
    let ixx = m * (3.0 * r * r + l * l) / 12.0;
    let izz = m * r * r / 2.0;
    let z = l / 2.0;
    let visual = if mesh {
        format!("<mesh filename=\"{MESH_PATH}\" scale=\"{r:.3} {r:.3} {l:.3}\"/>")
    } else {
        format!("<cylinder radius=\"{r:.3}\" length=\"{l:.3}\"/>")
    };
    let _ = write!(
        s,
        " <link name=\"link_{k}\">
  <inertial>
   <origin xyz=\"0 0 {z:.3}\"/>
   <mass value=\"{m:.3}\"/>
   <inertia ixx=\"{ixx:.3e}\" ixy=\"0\" ixz=\"0\" iyy=\"{ixx:.3e}\" iyz=\"0\" izz=\"{izz:.3e}\"/>
  </inertial>
  <visual>
   <origin xyz=\"0 0 {z:.3}\"/>
   <geometry>{visual}</geometry>
   <material name=\"grey\"/>
  </visual>
  <collision>
   <geometry><cylinder radius=\"{r:.3}\" length=\"{l:.3}\"/></geometry>
  </collision>
 </link>
"
    );
}

fn joint(s: &mut String, k: usize, parent: usize, shape: Shape) {
    let len = 0.1 + (parent % 3) as f64 * 0.01;
    // Siblings of a wide tree fan out around their parent.
    let rpy = match shape {
        Shape::Chain => String::new(),
        Shape::Wide(b) => format!(
            " rpy=\"0 0 {:.3}\"",
            ((k - 1) % b) as f64 * std::f64::consts::TAU / b as f64
        ),
    };
    let axis = match k % 3 {
        0 => "0 0 1",
        1 => "0 1 0",
        _ => "1 0 0",
    };
    let _ = write!(
        s,
        " <joint name=\"joint_{k}\" type=\"revolute\">
  <parent link=\"link_{parent}\"/>
  <child link=\"link_{k}\"/>
  <origin xyz=\"0 0 {len:.3}\"{rpy}/>
  <axis xyz=\"{axis}\"/>
  <limit lower=\"-2.9\" upper=\"2.9\" effort=\"40\" velocity=\"2.5\"/>
 </joint>
"
    );
}

/// A mechanism as a URDF with the tendon extension: every link a small
/// cylinder with a valid inertia, every joint revolute about z (parents
/// and children as the mechanism says, 0.1 m apart), pulleys, tendons and
/// drives in the mechanism's order. Used to benchmark `capstan analyze` on
/// [`super::mechanism::chain`] and to write test mechanisms as files.
pub fn mechanism_urdf(m: &capstan::graph::Mechanism, name: &str) -> String {
    use capstan::graph::{Element, TendonKind};
    use std::fmt::Write;
    let mut s = String::with_capacity(128 * (m.links.len() + m.pulleys.len()));
    let _ = writeln!(
        s,
        "<robot name=\"{name}\" xmlns:capstan=\"urn:capstan:tendon:1\">"
    );
    for l in &m.links {
        let _ = writeln!(
            s,
            "  <link name=\"{l}\"><inertial><mass value=\"0.1\"/><inertia ixx=\"1e-4\" ixy=\"0\" ixz=\"0\" iyy=\"1e-4\" iyz=\"0\" izz=\"1e-4\"/></inertial></link>"
        );
    }
    for j in &m.joints {
        let (Some(p), Some(c)) = (m.links.get(j.parent), m.links.get(j.child)) else {
            continue;
        };
        let kind = if j.revolute { "revolute" } else { "prismatic" };
        let _ = writeln!(
            s,
            "  <joint name=\"{}\" type=\"{kind}\"><origin xyz=\"0 0 0.1\"/><parent link=\"{p}\"/><child link=\"{c}\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"1\"/></joint>",
            j.name
        );
    }
    for p in &m.pulleys {
        let Some(j) = m.joints.get(p.joint) else {
            continue;
        };
        let fixed = p
            .fixed_to
            .and_then(|l| m.links.get(l))
            .map(|l| format!(" fixed_to=\"{l}\""))
            .unwrap_or_default();
        let _ = writeln!(
            s,
            "  <capstan:pulley name=\"{}\" joint=\"{}\" radius=\"{}\"{fixed}/>",
            p.name, j.name, p.radius
        );
    }
    for e in &m.elements {
        match e {
            Element::Tendon(t) => {
                let kind = match t.kind {
                    TendonKind::Open => "open",
                    TendonKind::Endless => "endless",
                };
                let _ = write!(s, "  <capstan:tendon name=\"{}\" type=\"{kind}\">", t.name);
                for w in &t.wraps {
                    let Some(p) = m.pulleys.get(w.pulley) else {
                        continue;
                    };
                    let sense = if w.sense < 0 { "-" } else { "+" };
                    let _ = write!(s, "<capstan:wrap pulley=\"{}\" sense=\"{sense}\"/>", p.name);
                }
                if let Some(a) = &t.actuator {
                    let _ = write!(
                        s,
                        "<capstan:actuator name=\"{}\" reduction=\"{}\"/>",
                        a.name, a.reduction
                    );
                }
                s.push_str("</capstan:tendon>\n");
            }
            Element::Drive { name, joint } => {
                if let Some(j) = m.joints.get(*joint) {
                    let _ = writeln!(s, "  <capstan:drive joint=\"{}\" name=\"{name}\"/>", j.name);
                }
            }
        }
    }
    s.push_str("</robot>\n");
    s
}
