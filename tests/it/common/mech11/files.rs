//! The generated mechanisms as files: URDF with the extension (1.1 or its
//! version-1 subset) and MJCF in the form of docs/mjcf-equilibrium.md.

use super::{Control, Element, Joint, Kind, LIMIT, Mech, Tendon};
use nalgebra::DMatrix;
use std::fmt::Write;

/// URDF `<limit effort>` and MJCF `actuatorfrcrange` (N·m): far above
/// what the commands load a joint with, so it never clamps.
const EFFORT: f64 = 100.0;

fn fmt3(v: &[f64; 3]) -> String {
    format!("{} {} {}", v[0], v[1], v[2])
}

impl Mech {
    /// URDF with the tendon extension 1.1 (springs, tendon stiffness,
    /// actuator control).
    pub fn urdf(&self) -> String {
        self.urdf_text(true)
    }

    /// The same URDF without the 1.1 additions: what version 1 reads.
    pub fn urdf_v1(&self) -> String {
        self.urdf_text(false)
    }

    fn urdf_text(&self, v11: bool) -> String {
        let mut s = String::new();
        let _ = writeln!(s, "<?xml version=\"1.0\"?>");
        let _ = writeln!(
            s,
            "<robot name=\"{}\" xmlns:capstan=\"urn:capstan:tendon:1\">",
            self.name
        );
        let _ = writeln!(s, "  <link name=\"base\"/>");
        for l in &self.links[1..] {
            let i = l.inertia;
            let _ = writeln!(
                s,
                "  <link name=\"{}\"><inertial><origin xyz=\"{}\"/><mass value=\"{}\"/><inertia ixx=\"{}\" ixy=\"0\" ixz=\"0\" iyy=\"{}\" iyz=\"0\" izz=\"{}\"/></inertial></link>",
                l.name,
                fmt3(&l.com),
                l.mass,
                i[0],
                i[1],
                i[2]
            );
        }
        for j in &self.joints {
            self.urdf_joint(&mut s, j);
        }
        self.urdf_extension(&mut s, v11);
        s.push_str("</robot>\n");
        s
    }

    fn urdf_joint(&self, s: &mut String, j: &Joint) {
        let kind = if j.continuous {
            "continuous"
        } else {
            "revolute"
        };
        let range = if j.continuous {
            String::new()
        } else {
            format!(" lower=\"{}\" upper=\"{LIMIT}\"", -LIMIT)
        };
        let _ = writeln!(
            s,
            "  <joint name=\"{}\" type=\"{kind}\"><parent link=\"{}\"/><child link=\"{}\"/><origin xyz=\"{}\"/><axis xyz=\"{}\"/><limit{range} effort=\"{EFFORT}\" velocity=\"10\"/></joint>",
            j.name,
            self.links[j.parent].name,
            self.links[j.child].name,
            fmt3(&j.xyz),
            fmt3(&j.axis)
        );
    }

    fn urdf_extension(&self, s: &mut String, v11: bool) {
        let mut t_index = 0;
        for e in &self.elements {
            if let Element::Tendon(t) = e {
                t_index += 1;
                self.urdf_pulleys(s, t, t_index);
            }
        }
        if v11 {
            for j in &self.joints {
                if let Some(sp) = j.spring {
                    let rest = if sp.rest == 0.0 {
                        String::new()
                    } else {
                        format!(" rest=\"{}\"", sp.rest)
                    };
                    let _ = writeln!(
                        s,
                        "  <capstan:spring joint=\"{}\" stiffness=\"{}\"{rest}/>",
                        j.name, sp.stiffness
                    );
                }
            }
        }
        let mut t_index = 0;
        for e in &self.elements {
            match e {
                Element::Tendon(t) => {
                    t_index += 1;
                    urdf_tendon(s, t, t_index, v11);
                }
                Element::Drive { name, joint } => {
                    let _ = writeln!(
                        s,
                        "  <capstan:drive joint=\"{}\" name=\"{name}\"/>",
                        self.joints[*joint].name
                    );
                }
            }
        }
    }

    /// One pulley per wrap: the last fixed to its joint's child link, a
    /// passive tendon's first fixed to its joint's parent, idlers between.
    fn urdf_pulleys(&self, s: &mut String, t: &Tendon, t_index: usize) {
        let last = t.wraps.len() - 1;
        for (k, w) in t.wraps.iter().enumerate() {
            let j = &self.joints[w.joint];
            let fixed = if k == last {
                format!(" fixed_to=\"{}\"", self.links[j.child].name)
            } else if k == 0 && t.kind == Kind::Passive {
                format!(" fixed_to=\"{}\"", self.links[j.parent].name)
            } else {
                String::new()
            };
            let _ = writeln!(
                s,
                "  <capstan:pulley name=\"p{t_index}_{}\" joint=\"{}\" radius=\"{}\"{fixed}/>",
                k + 1,
                j.name,
                w.radius
            );
        }
    }

    /// MJCF as docs/mjcf-equilibrium.md prescribes (and capstan's writer
    /// writes today for version-1 items).
    pub fn mjcf(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(s, "<mujoco model=\"{}\">", self.name);
        s.push_str("  <compiler angle=\"radian\" autolimits=\"true\" inertiafromgeom=\"false\"/>\n  <worldbody>\n    <body name=\"base\">\n");
        self.mjcf_bodies(&mut s, 0, 3);
        s.push_str("    </body>\n  </worldbody>\n  <tendon>\n");
        let cols = self.column_names();
        for info in self.inputs() {
            if let Some(t) = &info.tendon {
                mjcf_fixed(&mut s, t, &cols, &info.row);
            }
        }
        let c = rref(&self.c());
        for (k, row) in c.row_iter().enumerate() {
            let row: Vec<f64> = row.iter().copied().collect();
            mjcf_fixed(
                &mut s,
                &format!("capstan_constraint_{}", k + 1),
                &cols,
                &row,
            );
        }
        s.push_str("  </tendon>\n");
        if c.nrows() > 0 {
            s.push_str("  <equality>\n");
            for k in 1..=c.nrows() {
                let _ = writeln!(
                    s,
                    "    <tendon name=\"capstan_constraint_{k}_holds\" tendon1=\"capstan_constraint_{k}\" polycoef=\"0 0 0 0 0\"/>"
                );
            }
            s.push_str("  </equality>\n");
        }
        s.push_str("  <actuator>\n");
        for info in self.inputs() {
            s.push_str(&mjcf_actuator(self, &info));
        }
        s.push_str("  </actuator>\n</mujoco>\n");
        s
    }

    /// The bodies hanging from link `l`, nested.
    fn mjcf_bodies(&self, s: &mut String, l: usize, depth: usize) {
        let pad = "  ".repeat(depth);
        for j in self.joints.iter().filter(|j| j.parent == l) {
            let link = &self.links[j.child];
            let i = link.inertia;
            let _ = writeln!(
                s,
                "{pad}<body name=\"{}\" pos=\"{}\">",
                link.name,
                fmt3(&j.xyz)
            );
            let _ = writeln!(
                s,
                "{pad}  <inertial pos=\"{}\" mass=\"{}\" diaginertia=\"{} {} {}\"/>",
                fmt3(&link.com),
                link.mass,
                i[0],
                i[1],
                i[2]
            );
            let range = if j.continuous {
                String::new()
            } else {
                format!(" range=\"{} {LIMIT}\"", -LIMIT)
            };
            let spring = j.spring.map_or(String::new(), |sp| {
                let rest = if sp.rest == 0.0 {
                    String::new()
                } else {
                    format!(" springref=\"{}\"", sp.rest)
                };
                format!(" stiffness=\"{}\"{rest}", sp.stiffness)
            });
            let _ = writeln!(
                s,
                "{pad}  <joint name=\"{}\" type=\"hinge\" axis=\"{}\"{range} actuatorfrcrange=\"{} {EFFORT}\"{spring}/>",
                j.name,
                fmt3(&j.axis),
                -EFFORT
            );
            self.mjcf_bodies(s, j.child, depth + 1);
            let _ = writeln!(s, "{pad}</body>");
        }
    }
}

fn urdf_tendon(s: &mut String, t: &Tendon, t_index: usize, v11: bool) {
    let kind = match t.kind {
        Kind::Open => "open",
        Kind::Endless | Kind::Passive => "endless",
    };
    let stiffness = match (v11, t.stiffness) {
        (true, Some(k)) => format!(" stiffness=\"{k}\""),
        _ => String::new(),
    };
    let _ = writeln!(
        s,
        "  <capstan:tendon name=\"{}\" type=\"{kind}\"{stiffness}>",
        t.name
    );
    for (k, w) in t.wraps.iter().enumerate() {
        let sense = if w.sense > 0 { "+" } else { "-" };
        let _ = writeln!(
            s,
            "    <capstan:wrap pulley=\"p{t_index}_{}\" sense=\"{sense}\"/>",
            k + 1
        );
    }
    if t.kind != Kind::Passive {
        let control = if v11 && t.control == Control::Position {
            " control=\"position\""
        } else {
            ""
        };
        let _ = writeln!(
            s,
            "    <capstan:actuator name=\"a_{}\" reduction=\"{}\"{control}/>",
            t.name, t.reduction
        );
    }
    s.push_str("  </capstan:tendon>\n");
}

fn mjcf_fixed(s: &mut String, name: &str, cols: &[String], row: &[f64]) {
    let _ = writeln!(s, "    <fixed name=\"{name}\">");
    for (j, v) in cols.iter().zip(row) {
        if *v != 0.0 {
            let _ = writeln!(s, "      <joint joint=\"{j}\" coef=\"{v}\"/>");
        }
    }
    s.push_str("    </fixed>\n");
}

/// One actuator: a drive's joint motor, a force tendon's `<motor>` (gear
/// reduction / R_first), a position tendon's `<position>` (gear 1, kp the
/// tendon stiffness); open tendons never push (`forcerange="0 inf"`, and
/// a motor's `ctrlrange` too).
fn mjcf_actuator(m: &Mech, info: &super::InputInfo) -> String {
    let Some(tendon) = &info.tendon else {
        let joint = m
            .columns()
            .into_iter()
            .zip(&info.row)
            .find(|(_, v)| **v != 0.0)
            .map(|(j, _)| j);
        let name = joint.map_or("", |j| m.joints[j].name.as_str());
        return format!("    <motor name=\"{}\" joint=\"{name}\"/>\n", info.actuator);
    };
    let pull = if info.open {
        " forcerange=\"0 inf\""
    } else {
        ""
    };
    if info.position {
        let kp = info.stiffness.unwrap_or(0.0);
        return format!(
            "    <position name=\"{}\" tendon=\"{tendon}\" kp=\"{kp}\"{pull}/>\n",
            info.actuator
        );
    }
    let ctrl = if info.open {
        " ctrlrange=\"0 inf\""
    } else {
        ""
    };
    format!(
        "    <motor name=\"{}\" tendon=\"{tendon}\" gear=\"{}\"{ctrl}{pull}/>\n",
        info.actuator, info.gear
    )
}

/// Reduced row echelon form with partial pivoting, rows below 1e-12 of
/// the largest entry dropped: how capstan writes C.
pub fn rref(c: &DMatrix<f64>) -> DMatrix<f64> {
    let mut m = c.clone();
    let (rows, cols) = m.shape();
    let tol = 1e-12 * m.amax().max(f64::MIN_POSITIVE);
    let mut r = 0;
    for col in 0..cols {
        if r == rows {
            break;
        }
        let Some(p) = (r..rows).max_by(|&a, &b| m[(a, col)].abs().total_cmp(&m[(b, col)].abs()))
        else {
            break;
        };
        if m[(p, col)].abs() <= tol {
            continue;
        }
        m.swap_rows(r, p);
        let pivot = m[(r, col)];
        for j in 0..cols {
            m[(r, j)] /= pivot;
        }
        for i in (0..rows).filter(|&i| i != r) {
            let f = m[(i, col)];
            for j in 0..cols {
                let v = m[(r, j)];
                m[(i, j)] -= f * v;
            }
        }
        r += 1;
    }
    m.rows(0, r).into_owned()
}
