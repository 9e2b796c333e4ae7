//! `capstan convert --to yaml`: a ros2 parameter file for a coupling-aware
//! controller (`<node>: ros__parameters: …`), built as a JSON value so the
//! schema can describe it and the YAML writer can print it.
//!
//! Matrices are flat row-major arrays with `rows` and `cols` (ros2
//! parameters hold no nested arrays; `data` is left out when empty, as
//! ros2 parameters hold no empty arrays). Unknown values are left out, since
//! parameters cannot be null; a tension limit not given is `-1.0`.

use crate::analysis::{Complete, Plan};
use crate::coupling::{Coupling, InputKind};
use crate::model::Robot;
use nalgebra::DMatrix;
use serde_json::{Map, Value, json};

/// Version of the parameter layout.
pub const PARAMS_VERSION: u32 = 1;

fn num(x: f64) -> Value {
    if x == 0.0 || !x.is_finite() {
        json!(0.0)
    } else {
        json!(x)
    }
}

/// `{rows, cols, data}` of `m`, row-major.
fn flat(m: &DMatrix<f64>) -> Value {
    let data: Vec<Value> = (0..m.nrows())
        .flat_map(|r| (0..m.ncols()).map(move |c| (r, c)))
        .map(|(r, c)| num(m[(r, c)]))
        .collect();
    if data.is_empty() {
        return json!({"rows": m.nrows(), "cols": m.ncols()});
    }
    json!({"rows": m.nrows(), "cols": m.ncols(), "data": data})
}

fn kind(k: InputKind) -> &'static str {
    match k {
        InputKind::Open => "open",
        InputKind::Endless => "endless",
        InputKind::Drive => "drive",
    }
}

/// The parameter file as a value: `{node: {ros__parameters: {…}}}`.
pub fn params(robot: &Robot, complete: Complete<'_>, plan: &Plan, node: &str) -> Option<Value> {
    let c: &Coupling = complete.coupling();
    let report = complete.analysed();
    let joints: Vec<String> = c
        .joints
        .iter()
        .map(|&j| {
            report
                .built()
                .chain
                .joints
                .get(j)
                .map_or("?".to_string(), |&h| robot.joint_name(h).to_string())
        })
        .collect();
    let acts = &plan.actuators;
    let mut p = Map::new();
    p.insert("capstan_version".into(), json!(PARAMS_VERSION));
    p.insert("joints".into(), json!(joints));
    p.insert(
        "actuators".into(),
        json!(acts.iter().map(|a| a.name.clone()).collect::<Vec<_>>()),
    );
    p.insert(
        "actuator_kinds".into(),
        json!(acts.iter().map(|a| kind(a.kind)).collect::<Vec<_>>()),
    );
    p.insert(
        "reductions".into(),
        Value::Array(acts.iter().map(|a| num(a.reduction)).collect()),
    );
    p.insert(
        "tension_limits".into(),
        Value::Array(acts.iter().map(|a| num(a.limit.unwrap_or(-1.0))).collect()),
    );
    p.insert("A".into(), flat(&c.a));
    p.insert("A_rot".into(), flat(&c.a_rot));
    if let Ok(f) = &c.factor {
        p.insert("B".into(), flat(&f.b));
        p.insert(
            "R".into(),
            Value::Array(f.r.iter().map(|&x| num(x)).collect()),
        );
    }
    if let Some(inv) = &c.inverse {
        p.insert("A_rot_inverse".into(), flat(inv.matrix()));
    }
    p.insert("constraints".into(), flat(&c.constraints));
    p.insert("tension_null_space".into(), flat(&c.tension_null_space));
    if let Some(s) = report.statics() {
        // Version 1.1: an underactuated coupling is no fixed ratio, so a
        // controller needs the springs and the equilibrium maps (spec §6).
        p.insert("restrained".into(), json!(s.restraint.restrained));
        let vector = |v: &[f64]| Value::Array(v.iter().map(|&x| num(x)).collect());
        p.insert("joint_stiffness".into(), vector(&s.springs.stiffness));
        p.insert("joint_spring_reference".into(), vector(&s.springs.rest));
        if let Some(g) = &s.compliance {
            p.insert("G".into(), flat(g));
        }
        if let Some(h) = &s.posture_map {
            p.insert("H".into(), flat(h));
        }
    }
    let mut top = Map::new();
    top.insert(
        node.to_string(),
        json!({"ros__parameters": Value::Object(p)}),
    );
    Some(Value::Object(top))
}
