//! Shared by the R rules: the transmission plugins capstan knows, and the
//! joint→actuator matrix a declared transmission states (formats.md §3.7).

use crate::analysis::recognize::form_matrix;
use crate::model::{Num, Ros2Transmission, Transmission};
use nalgebra::DMatrix;

pub const SIMPLE: &str = "transmission_interface/SimpleTransmission";
pub const DIFFERENTIAL: &str = "transmission_interface/DifferentialTransmission";
pub const FOUR_BAR: &str = "transmission_interface/FourBarLinkageTransmission";
pub use crate::analysis::GENERAL_PLUGIN as GENERAL;

/// Number of (actuators, joints) a plugin takes (`None`: any, the general form).
pub fn arity(plugin: &str) -> Option<Option<(usize, usize)>> {
    match plugin {
        SIMPLE => Some(Some((1, 1))),
        DIFFERENTIAL | FOUR_BAR => Some(Some((2, 2))),
        GENERAL => Some(None),
        _ => None,
    }
}

fn val(n: &Num, default: f64) -> f64 {
    n.as_ref().map_or(default, |v| v.value)
}

/// The general form's `<param name>` numbers.
fn param(doc: &crate::xml::Document, node: Option<crate::xml::NodeId>, name: &str) -> Vec<f64> {
    let Some(id) = node else { return Vec::new() };
    doc.child_elements(id)
        .find(|(_, e)| e.local_name() == "param" && e.attr_value("name") == Some(name))
        .map(|(pid, _)| {
            doc.text(pid)
                .split_whitespace()
                .filter_map(|x| x.parse().ok())
                .collect()
        })
        .unwrap_or_default()
}

/// `x_a = M x_j` of a ros2_control transmission (actuators and joints in
/// document order, as the loaders take them).
pub fn ros2_matrix(doc: &crate::xml::Document, t: &Ros2Transmission) -> Option<DMatrix<f64>> {
    let node = Some(t.node);
    let plugin = t.plugin.as_ref()?.value.as_str();
    let ar: Vec<f64> = t
        .actuators
        .iter()
        .map(|a| val(&a.mechanical_reduction, 1.0))
        .collect();
    let jr: Vec<f64> = t
        .joints
        .iter()
        .map(|j| val(&j.mechanical_reduction, 1.0))
        .collect();
    two_or_simple(plugin, &ar, &jr, jr.first().copied()).or_else(|| {
        (plugin == GENERAL).then(|| general(doc, node, t.actuators.len(), t.joints.len()))?
    })
}

fn two_or_simple(
    plugin: &str,
    ar: &[f64],
    jr: &[f64],
    simple: Option<f64>,
) -> Option<DMatrix<f64>> {
    let pair = |v: &[f64]| -> Option<[f64; 2]> { Some([*v.first()?, *v.get(1)?]) };
    match plugin {
        SIMPLE if ar.len() == 1 && jr.len() == 1 => Some(DMatrix::from_element(1, 1, simple?)),
        DIFFERENTIAL if ar.len() == 2 && jr.len() == 2 => {
            Some(form_matrix(pair(ar)?, pair(jr)?, true))
        }
        FOUR_BAR if ar.len() == 2 && jr.len() == 2 => {
            Some(form_matrix(pair(ar)?, pair(jr)?, false))
        }
        _ => None,
    }
}

fn general(
    doc: &crate::xml::Document,
    node: Option<crate::xml::NodeId>,
    rows: usize,
    cols: usize,
) -> Option<DMatrix<f64>> {
    let data = param(doc, node, "matrix");
    (data.len() == rows * cols && rows > 0).then(|| DMatrix::from_row_slice(rows, cols, &data))
}

/// Sort key of a ROS 1 role (`joint1` before `joint2`; no role last).
fn role_key(r: &Option<crate::model::Spanned<String>>) -> String {
    r.as_ref().map_or("~".to_string(), |r| r.value.clone())
}

/// `x_a = M x_j` of a ROS 1 transmission, with the actuator and joint
/// names in the matrix's order (sorted by role, as the ROS 1 loaders do).
pub fn ros1_matrix(
    doc: &crate::xml::Document,
    t: &Transmission,
) -> Option<(DMatrix<f64>, Vec<String>, Vec<String>)> {
    let plugin = t.kind.as_ref()?.value.as_str();
    let mut acts: Vec<_> = t.actuators.iter().collect();
    let mut joints: Vec<_> = t.joints.iter().collect();
    acts.sort_by_key(|a| role_key(&a.role));
    joints.sort_by_key(|j| role_key(&j.role));
    let ar: Vec<f64> = acts
        .iter()
        .map(|a| val(&a.mechanical_reduction, 1.0))
        .collect();
    let jr: Vec<f64> = joints
        .iter()
        .map(|j| val(&j.mechanical_reduction, 1.0))
        .collect();
    let m = two_or_simple(plugin, &ar, &jr, ar.first().copied()).or_else(|| {
        (plugin == GENERAL).then(|| general(doc, Some(t.node), acts.len(), joints.len()))?
    })?;
    let name = |n: &Option<crate::model::Spanned<String>>| {
        n.as_ref().map_or(String::new(), |n| n.value.clone())
    };
    Some((
        m,
        acts.iter().map(|a| name(&a.name)).collect(),
        joints.iter().map(|j| name(&j.name)).collect(),
    ))
}

/// A matrix as text, rows in brackets.
pub fn show(m: &DMatrix<f64>) -> String {
    let rows: Vec<String> = (0..m.nrows())
        .map(|r| {
            let v: Vec<String> = (0..m.ncols())
                .map(|c| crate::xml::num::num(m[(r, c)]))
                .collect();
            format!("[{}]", v.join(", "))
        })
        .collect();
    format!("[{}]", rows.join(", "))
}

/// A name or `?`.
pub fn tname(n: &Option<crate::model::Spanned<String>>) -> &str {
    n.as_ref().map_or("?", |n| n.value.as_str())
}

/// What the extension compiles to.
pub struct Derived<'a> {
    pub plan: &'a crate::analysis::Plan,
}

/// What the extension of the linted robot compiles to, when it has one and
/// its analysis is complete (analysed once per file by the session, see
/// [`crate::lint::LintContext::analysis`]).
pub fn derived<'a>(cx: &crate::lint::LintContext<'a>) -> Option<Derived<'a>> {
    let plan = cx.analysis?.complete().ok()?.plan(cx.robot);
    Some(Derived { plan })
}

/// Whether a ROS 1 transmission is a `transmission_interface/…` class
/// (the format of formats.md §3.5), rather than another stack's.
pub fn is_transmission_interface(t: &Transmission) -> bool {
    t.kind
        .as_ref()
        .is_some_and(|k| k.value.starts_with("transmission_interface/") || k.value == GENERAL)
}
