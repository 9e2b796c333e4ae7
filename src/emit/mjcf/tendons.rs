//! The tendon extension → MJCF fixed tendons, tendon and joint motors and
//! tendon equalities (docs/mjcf.md, "Tendon extension").
//!
//! Signs and units: each actuated tendon t becomes `<fixed name=t>` with
//! the coefficients of its row of A, so MuJoCo's tendon length is
//! L = s = A θ (metres drawn out at the first end, positive when pulled).
//! Its `<motor tendon=t gear=g>` has g = reduction / R_first, so the
//! actuator length is the motor angle (rad, positive when pulling), the
//! actuator force F the motor torque (N·m) and the tension f = g F:
//! positive control pulls. Open tendons pull only (force and control
//! range `[0, max_tension / g]`), endless ones both ways
//! (`±max_torque / reduction`, the torque at the first pulley over the
//! reduction). Drives become `<motor joint>`. Every row of C becomes a
//! fixed tendon held at its length at `qpos0` (θ = 0) by a `<tendon>`
//! equality with `polycoef="0 0 0 0 0"`. Version 1.1: a position
//! actuator is a tendon `<position>` with `kp` the tendon's stiffness (on
//! a spatial tendon a `<general>` that subtracts its length at `qpos0`), a
//! spring the joint's `stiffness`/`springref` (docs/mjcf-equilibrium.md).

use super::parts::Parts;
use super::spatial::Spatial;
use crate::analysis::{Analysed, Complete, InputPhysics};
use crate::coupling::{Coupling, InputKind};
use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::emit::xml::El;
use crate::graph::{Element, Mechanism, TendonKind, TendonSpec};
use crate::model::{ExtElement, Robot};
use crate::xml::num::nums;

/// Adds the extension's tendons, actuators and constraints to `parts`;
/// with `spatial`, each routed tendon is its `<spatial>` element.
pub fn add(
    robot: &Robot,
    analysis: &Analysed,
    spatial: Option<&Spatial>,
    parts: &mut Parts,
    diags: &mut Vec<Diagnostic>,
) {
    let complete = match analysis.complete() {
        Ok(c) => c,
        Err(_) => {
            diags.push(Diagnostic::new(
                codes::MJCF_TENDONS_SKIPPED,
                "the tendon extension has problems (see `capstan analyze`): no MJCF tendons or tendon actuators written",
            ));
            return;
        }
    };
    let coupling = complete.coupling();
    let Some(columns) = column_joints(robot, complete, coupling) else {
        diags.push(Diagnostic::new(
            codes::MJCF_TENDONS_SKIPPED,
            "the tendon extension names a joint the mechanism cannot map back to the robot: no MJCF tendons written",
        ));
        return;
    };
    let mech = analysis.mechanism();
    let physics = |i: usize| {
        analysis
            .statics()
            .and_then(|s| s.inputs.get(i).copied())
            .unwrap_or_default()
    };
    let routed = |element: usize| -> Option<(&El, f64)> {
        let Some(ExtElement::Tendon(h)) = analysis.built().elements.get(element) else {
            return None;
        };
        spatial?.tendon(*h)
    };
    let mut tendon_row = 0;
    for (i, input) in coupling.inputs.iter().enumerate() {
        match (input.kind, mech.elements.get(input.element)) {
            (InputKind::Drive, Some(Element::Drive { name, joint })) => {
                if let Some(j) = mech_joint_name(robot, complete, *joint) {
                    let el = parts.motor(name, ("joint", j), 1.0);
                    parts.actuators.push(el);
                }
            }
            (_, Some(Element::Tendon(t))) => {
                let row = row_coefs(&columns, coupling, tendon_row);
                tendon_row += 1;
                let physics = physics(i);
                actuated(mech, t, &row, routed(input.element), physics, parts);
            }
            _ => {}
        }
    }
    let inputs: Vec<usize> = coupling.inputs.iter().map(|i| i.element).collect();
    let passive_routes: Option<Vec<(&str, &El)>> = mech
        .elements
        .iter()
        .enumerate()
        .filter(|(e, el)| matches!(el, Element::Tendon(_)) && !inputs.contains(e))
        .map(|(e, el)| match el {
            Element::Tendon(t) => routed(e).map(|(r, _)| (t.name.as_str(), r)),
            Element::Drive { .. } => None,
        })
        .collect();
    match passive_routes {
        Some(routes) if !routes.is_empty() => passive_spatial(&routes, parts),
        _ => passive(&columns, coupling, parts),
    }
}

/// Spatial: each passive tendon held at its length at `qpos0` (its own
/// row of the passive constraints; together they span C's rows).
fn passive_spatial(routes: &[(&str, &El)], parts: &mut Parts) {
    for (name, el) in routes {
        let name = parts.spatial(name, el);
        parts.equalities.push(
            El::new("tendon")
                .attr("name", format!("{name}_holds"))
                .attr("tendon1", name)
                .attr("polycoef", "0 0 0 0 0"),
        );
    }
}

/// MJCF joint name of every θ column (`None` if one has none).
fn column_joints<'a>(robot: &'a Robot, done: Complete<'_>, c: &Coupling) -> Option<Vec<&'a str>> {
    c.joints
        .iter()
        .map(|&j| mech_joint_name(robot, done, j))
        .collect()
}

/// The robot joint name of mechanism joint `j`.
fn mech_joint_name<'a>(robot: &'a Robot, done: Complete<'_>, j: usize) -> Option<&'a str> {
    let h = done.analysed().built().chain.joints.get(j)?;
    robot.joints.get(*h).map(|j| j.name.value.as_str())
}

/// Row `r` of A paired with the column joints.
fn row_coefs<'a>(columns: &[&'a str], c: &Coupling, r: usize) -> Vec<(&'a str, f64)> {
    if r >= c.a.nrows() {
        return Vec::new();
    }
    let row = c.a.row(r);
    columns
        .iter()
        .zip(row.iter())
        .map(|(j, v)| (*j, *v))
        .collect()
}

/// Motor gear of a tendon: reduction over the first pulley's radius.
pub fn gear(mech: &Mechanism, t: &TendonSpec) -> Option<f64> {
    let radius = mech.pulley(t.wraps.first()?.pulley)?.radius;
    let reduction = t.actuator.as_ref().map_or(1.0, |a| a.reduction);
    let g = reduction / radius;
    g.is_finite().then_some(g)
}

/// The fixed tendon and actuator of one actuated tendon: a `<motor>`
/// (force control), or a `<position>` with `kp` = the tendon's stiffness
/// (1.1 `control="position"`, docs/mjcf-equilibrium.md).
/// With `route` (a spatial tendon, length L0 − s, and its L0) the motor's
/// gear is −g, so its moment g·A and its force are the fixed tendon's, and
/// a position actuator subtracts L0 (see [`position`]).
fn actuated(
    mech: &Mechanism,
    t: &TendonSpec,
    row: &[(&str, f64)],
    route: Option<(&El, f64)>,
    physics: InputPhysics,
    parts: &mut Parts,
) {
    let Some(g) = gear(mech, t) else { return };
    let (tendon, sign, length0) = match route {
        Some((el, l0)) => (parts.spatial(&t.name, el), -1.0, Some(l0)),
        None => (parts.fixed(&t.name, row), 1.0, None),
    };
    let act = t.actuator.as_ref();
    let want = act
        .map(|a| a.name.as_str())
        .filter(|n| !n.is_empty())
        .unwrap_or(&t.name);
    if let (true, Some(k)) = (physics.position, physics.stiffness) {
        position(mech, t, want, (&tendon, length0), k, parts);
        return;
    }
    let mut el = parts.motor(want, ("tendon", &tendon), sign * g);
    let reduction = act.map_or(1.0, |a| a.reduction);
    let range = match t.kind {
        TendonKind::Open => {
            let hi = act
                .and_then(|a| a.max_tension)
                .map_or(f64::INFINITY, |f| f / g);
            Some([0.0, hi])
        }
        TendonKind::Endless => act
            .and_then(|a| a.max_torque)
            .map(|m| [-m / reduction, m / reduction]),
    };
    if let Some(r) = range {
        let text = range_text(r);
        el.set("ctrlrange", &text);
        el.set("forcerange", text);
    }
    parts.actuators.push(el);
}

/// A position actuator on `tendon`: gear 1, so the control is the
/// commanded drawn-out length (m) and the force, clipped to `forcerange`,
/// the tension k (s_cmd − s). Open: `forcerange="0 HI"` (HI = max_tension
/// or inf), so a slack tendon carries exactly 0; endless: both ways,
/// ±max_torque / R_first when given. No `ctrlrange`, `kv` 0.
///
/// On a spatial tendon (`length0` = Some(L0)) MuJoCo's length is
/// L = L0 − s, so the same law is a `<general>` with gear −1 (actuator
/// length −L = s − L0, moment A), gain k and affine bias (−k·L0, −k):
/// F = k·ctrl − k·L0 − k·(s − L0) = k (ctrl − s): the control is still
/// the length drawn out and the force the tension.
fn position(
    mech: &Mechanism,
    t: &TendonSpec,
    want: &str,
    (tendon, length0): (&str, Option<f64>),
    k: f64,
    parts: &mut Parts,
) {
    let name = parts.actuator_names.claim(want);
    let mut el = match length0 {
        None => El::new("position")
            .attr("name", name)
            .attr("tendon", tendon)
            .attr_num("kp", k),
        Some(l0) => El::new("general")
            .attr("name", name)
            .attr("tendon", tendon)
            .attr("gear", "-1")
            .attr_num("gainprm", k)
            .attr("biastype", "affine")
            .attr_nums("biasprm", &[-k * l0, -k]),
    };
    let act = t.actuator.as_ref();
    let range = match t.kind {
        TendonKind::Open => Some([
            0.0,
            act.and_then(|a| a.max_tension).unwrap_or(f64::INFINITY),
        ]),
        TendonKind::Endless => {
            let radius = t
                .wraps
                .first()
                .and_then(|w| mech.pulley(w.pulley))
                .map(|p| p.radius);
            act.and_then(|a| a.max_torque)
                .zip(radius)
                .map(|(m, r)| [-m / r, m / r])
        }
    };
    if let Some(r) = range {
        el.set("forcerange", range_text(r));
    }
    parts.actuators.push(el);
}

/// A range as MJCF reads it (`inf` for an unbounded end).
fn range_text(r: [f64; 2]) -> String {
    if r[1].is_infinite() {
        format!("{} inf", nums(&r[..1]))
    } else {
        nums(&r)
    }
}

/// One fixed tendon and equality per row of C.
fn passive(columns: &[&str], c: &Coupling, parts: &mut Parts) {
    for (k, row) in c.constraints.row_iter().enumerate() {
        let coefs: Vec<(&str, f64)> = columns
            .iter()
            .zip(row.iter())
            .map(|(j, v)| (*j, *v))
            .collect();
        let name = parts.fixed(&format!("capstan_constraint_{}", k + 1), &coefs);
        parts.equalities.push(
            El::new("tendon")
                .attr("name", format!("{name}_holds"))
                .attr("tendon1", name)
                .attr("polycoef", "0 0 0 0 0"),
        );
    }
}
