//! Transmission blocks as XML specs: ros2_control `<transmission>` (in a
//! `<ros2_control>` block) and ROS 1 `<transmission>`.

use super::tree::Spec;
use crate::analysis::Form;
use crate::analysis::plan::{Block, Plan};
use crate::model::Robot;

/// Shortest round-trip form (exponent form when tiny or huge); `-0` as `0`.
pub use crate::xml::num::num as fmt_num;

/// Row-major, space separated; rounding noise below 1e-12 of the largest
/// entry is written 0.
fn flat(m: &nalgebra::DMatrix<f64>) -> String {
    let scale = m.iter().fold(0.0f64, |s, x| s.max(x.abs()));
    let mut v = Vec::new();
    for r in 0..m.nrows() {
        for c in 0..m.ncols() {
            let x = m[(r, c)];
            v.push(fmt_num(if x.abs() <= 1e-12 * scale { 0.0 } else { x }));
        }
    }
    v.join(" ")
}

/// The transmission's name: its actuators joined, then `_transmission`.
pub fn block_name(plan: &Plan, b: &Block) -> String {
    let names: Vec<&str> = b
        .actuators
        .iter()
        .filter_map(|&i| plan.actuators.get(i))
        .map(|a| a.name.as_str())
        .collect();
    format!("{}_transmission", names.join("_"))
}

/// (actuator, joint) items in the order the plugin takes them, with their
/// reductions: `(actuator index, ar)` and `(joint index in block, jr)`.
type Items = (Vec<(usize, f64)>, Vec<(usize, f64)>);

fn items(b: &Block) -> Items {
    let acts = |order: &[usize], ar: &[f64]| {
        order
            .iter()
            .zip(ar)
            .filter_map(|(&k, &r)| b.actuators.get(k).map(|&a| (a, r)))
            .collect::<Vec<_>>()
    };
    match &b.form {
        Form::Simple { reduction } => (
            b.actuators.iter().map(|&a| (a, 1.0)).collect(),
            vec![(0, *reduction)],
        ),
        Form::Differential {
            actuators,
            joints,
            ar,
            jr,
        }
        | Form::FourBar {
            actuators,
            joints,
            ar,
            jr,
        } => (
            acts(actuators, ar),
            joints.iter().copied().zip(jr.iter().copied()).collect(),
        ),
        Form::General => (
            b.actuators.iter().map(|&a| (a, 1.0)).collect(),
            (0..b.joints.len()).map(|j| (j, 1.0)).collect(),
        ),
    }
}

/// `<param>`s of the general form: the matrix and its pseudo-inverse.
fn general_params(b: &Block) -> Vec<Spec> {
    let p = |n: &str, v: String| Spec::new("param").attr("name", n).text(v);
    let inv = b
        .matrix
        .clone()
        .pseudo_inverse(1e-12)
        .unwrap_or_else(|_| nalgebra::DMatrix::zeros(b.matrix.ncols(), b.matrix.nrows()));
    vec![
        p("rows", b.matrix.nrows().to_string()),
        p("cols", b.matrix.ncols().to_string()),
        p("matrix", flat(&b.matrix)),
        p("inverse", flat(&inv)),
    ]
}

/// A ros2_control `<transmission>`.
pub fn ros2(robot: &Robot, plan: &Plan, b: &Block) -> Spec {
    let (acts, joints) = items(b);
    let mut t = Spec::new("transmission")
        .attr("name", block_name(plan, b))
        .child(Spec::new("plugin").text(b.form.plugin()));
    for (k, (a, r)) in acts.iter().enumerate() {
        let name = plan.actuators.get(*a).map_or("?", |x| x.name.as_str());
        let mut s = Spec::new("actuator")
            .attr("name", name)
            .attr("role", format!("actuator{}", k + 1));
        if !matches!(b.form, Form::Simple { .. } | Form::General) {
            s = s.child(Spec::new("mechanical_reduction").text(fmt_num(*r)));
        }
        t = t.child(s);
    }
    for (k, (j, r)) in joints.iter().enumerate() {
        let name = b.joints.get(*j).map_or("?", |&h| robot.joint_name(h));
        let mut s = Spec::new("joint")
            .attr("name", name)
            .attr("role", format!("joint{}", k + 1));
        if !matches!(b.form, Form::General) {
            s = s.child(Spec::new("mechanical_reduction").text(fmt_num(*r)));
        }
        t = t.child(s);
    }
    if matches!(b.form, Form::General) {
        for p in general_params(b) {
            t = t.child(p);
        }
    }
    t
}

/// A ROS 1 `<transmission>` (reductions on the actuator for Simple, as the
/// ROS 1 loader reads them; roles as child elements).
pub fn ros1(robot: &Robot, plan: &Plan, b: &Block, interface: &str) -> Spec {
    let (acts, joints) = items(b);
    let two = matches!(b.form, Form::Differential { .. } | Form::FourBar { .. });
    let mut t = Spec::new("transmission")
        .attr("name", block_name(plan, b))
        .child(Spec::new("type").text(b.form.plugin()));
    for (k, (j, r)) in joints.iter().enumerate() {
        let name = b.joints.get(*j).map_or("?", |&h| robot.joint_name(h));
        let mut s = Spec::new("joint")
            .attr("name", name)
            .child(Spec::new("hardwareInterface").text(interface));
        if two {
            s = s
                .child(Spec::new("role").text(format!("joint{}", k + 1)))
                .child(Spec::new("mechanicalReduction").text(fmt_num(*r)));
        }
        t = t.child(s);
    }
    for (k, (a, r)) in acts.iter().enumerate() {
        let name = plan.actuators.get(*a).map_or("?", |x| x.name.as_str());
        let red = match b.form {
            Form::Simple { reduction } => reduction,
            _ => *r,
        };
        let mut s = Spec::new("actuator").attr("name", name);
        if two {
            s = s.child(Spec::new("role").text(format!("actuator{}", k + 1)));
        }
        s = s.child(Spec::new("mechanicalReduction").text(fmt_num(red)));
        t = t.child(s);
    }
    if matches!(b.form, Form::General) {
        for p in general_params(b) {
            t = t.child(p);
        }
    }
    t
}
