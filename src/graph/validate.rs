//! Checks every index and every local rule of a [`Mechanism`] before analysis.

use super::mechanism::{ActuatorSpec, Element, Mechanism, TendonKind, TendonSpec};
use super::problem::{ActuatorField, CarrierFault, Problem, Site, Target};

/// All problems of `m` that can be seen without building the graph. Never panics.
pub fn validate(m: &Mechanism) -> Vec<Problem> {
    let mut out = Vec::new();
    check_joints(m, &mut out);
    check_pulleys(m, &mut out);
    for (e, element) in m.elements.iter().enumerate() {
        match element {
            Element::Tendon(t) => check_tendon(m, e, t, &mut out),
            Element::Drive { joint, .. } => check_drive(m, e, *joint, &mut out),
        }
    }
    out
}

fn bad(site: Site, target: Target, index: usize) -> Problem {
    Problem::BadIndex {
        site,
        target,
        index,
    }
}

fn check_joints(m: &Mechanism, out: &mut Vec<Problem>) {
    for (j, joint) in m.joints.iter().enumerate() {
        for link in [joint.parent, joint.child] {
            if link >= m.links.len() {
                out.push(bad(Site::Joint(j), Target::Link, link));
            }
        }
    }
}

fn check_pulleys(m: &Mechanism, out: &mut Vec<Problem>) {
    for (p, pulley) in m.pulleys.iter().enumerate() {
        if !(pulley.radius.is_finite() && pulley.radius > 0.0) {
            out.push(Problem::BadRadius {
                pulley: p,
                radius: pulley.radius,
            });
        }
        let Some(joint) = m.joint(pulley.joint) else {
            out.push(bad(Site::Pulley(p), Target::Joint, pulley.joint));
            continue;
        };
        if !joint.revolute {
            out.push(Problem::PulleyOnNonRevolute {
                pulley: p,
                joint: pulley.joint,
            });
        }
        if let Some(link) = pulley.fixed_to {
            if link >= m.links.len() {
                out.push(bad(Site::Pulley(p), Target::Link, link));
            } else if link != joint.parent && link != joint.child {
                out.push(Problem::FixedToNotOnJoint { pulley: p, link });
            }
        }
    }
}

fn check_drive(m: &Mechanism, e: usize, joint: usize, out: &mut Vec<Problem>) {
    match m.joint(joint) {
        None => out.push(bad(Site::Drive(e), Target::Joint, joint)),
        Some(j) if !j.revolute => out.push(Problem::DriveOnNonRevolute { drive: e, joint }),
        Some(_) => {}
    }
}

fn check_tendon(m: &Mechanism, e: usize, t: &TendonSpec, out: &mut Vec<Problem>) {
    if t.wraps.is_empty() {
        out.push(Problem::EmptyRoute { tendon: e });
        return;
    }
    let mut all_valid = true;
    for (w, wrap) in t.wraps.iter().enumerate() {
        if wrap.sense != 1 && wrap.sense != -1 {
            out.push(Problem::BadSense {
                tendon: e,
                wrap: w,
                sense: wrap.sense,
            });
        }
        if m.pulley(wrap.pulley)
            .and_then(|p| m.joint(p.joint))
            .is_none()
        {
            all_valid = false;
            if m.pulley(wrap.pulley).is_none() {
                out.push(bad(
                    Site::Wrap {
                        element: e,
                        wrap: w,
                    },
                    Target::Pulley,
                    wrap.pulley,
                ));
            }
        }
    }
    if !all_valid {
        return;
    }
    check_route(m, e, t, out);
    check_ends(m, e, t, out);
    if let Some(a) = &t.actuator {
        check_actuator(e, a, out);
    }
}

/// Joint of the pulley of wrap `w`; only called once indices are known valid.
fn axis(m: &Mechanism, pulley: usize) -> Option<(usize, usize, usize)> {
    let p = m.pulley(pulley)?;
    let j = m.joint(p.joint)?;
    Some((p.joint, j.parent, j.child))
}

/// The carrier fault of a proximal wrap on pulley `i` followed by pulley `k`, if any.
pub(crate) fn carrier_fault(m: &Mechanism, i: usize, k: usize) -> Option<CarrierFault> {
    let (a, pa, ca) = axis(m, i)?;
    let (b, pb, cb) = axis(m, k)?;
    if a == b {
        Some(CarrierFault::SameAxis)
    } else if ca == pb {
        None
    } else if pa == cb {
        Some(CarrierFault::DistalFirst)
    } else {
        Some(CarrierFault::NotAdjacent)
    }
}

fn check_route(m: &Mechanism, e: usize, t: &TendonSpec, out: &mut Vec<Problem>) {
    for (w, pair) in t.wraps.windows(2).enumerate() {
        let [a, b] = pair else { continue };
        if let Some(fault) = carrier_fault(m, a.pulley, b.pulley) {
            out.push(Problem::NoCarrier {
                tendon: e,
                wrap: w + 1,
                fault,
            });
        }
    }
}

fn check_ends(m: &Mechanism, e: usize, t: &TendonSpec, out: &mut Vec<Problem>) {
    let (Some(first), Some(last)) = (t.wraps.first(), t.wraps.last()) else {
        return;
    };
    let (Some(p_first), Some(p_last)) = (m.pulley(first.pulley), m.pulley(last.pulley)) else {
        return;
    };
    if t.wraps.len() == 1 {
        let child = m.joint(p_first.joint).map(|j| j.child);
        if p_first.fixed_to.is_none() || p_first.fixed_to != child {
            out.push(Problem::SingleWrapNotFixedToChild {
                tendon: e,
                pulley: first.pulley,
            });
        }
        return;
    }
    if m.is_passive(t) && t.actuator.is_some() {
        out.push(Problem::PassiveWithActuator { tendon: e });
    }
    if t.kind == TendonKind::Open && p_last.fixed_to.is_none() {
        out.push(Problem::EndsOnIdler {
            tendon: e,
            pulley: last.pulley,
        });
    }
}

fn check_actuator(e: usize, a: &ActuatorSpec, out: &mut Vec<Problem>) {
    let positive = |v: f64| v.is_finite() && v > 0.0;
    if !positive(a.reduction) {
        out.push(Problem::BadActuator {
            tendon: e,
            field: ActuatorField::Reduction,
            value: a.reduction,
        });
    }
    if let Some(v) = a.max_tension.filter(|&v| !positive(v)) {
        out.push(Problem::BadActuator {
            tendon: e,
            field: ActuatorField::MaxTension,
            value: v,
        });
    }
    if let Some(v) = a.max_torque.filter(|&v| !positive(v)) {
        out.push(Problem::BadActuator {
            tendon: e,
            field: ActuatorField::MaxTorque,
            value: v,
        });
    }
}
