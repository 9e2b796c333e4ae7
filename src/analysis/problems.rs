//! [`graph::Problem`]s (indices) as diagnostics (names and spans).

use super::build::Built;
use crate::coupling::Analysis;
use crate::diag::Diagnostic;
use crate::diag::{Limit, codes};
use crate::graph::{ActuatorField, CarrierFault, Problem, Site};
use crate::model::{ExtElement, Extension, Robot, Tendon};
use crate::source::Span;

/// Names and spans of the mechanism's items.
#[derive(Clone, Copy)]
pub struct Names<'a> {
    pub robot: &'a Robot,
    pub ext: &'a Extension,
    pub built: &'a Built,
}

impl Names<'_> {
    fn link(&self, l: usize) -> String {
        self.built
            .mech
            .links
            .get(l)
            .cloned()
            .unwrap_or_else(|| format!("#{l}"))
    }
    fn joint(&self, j: usize) -> String {
        let name = self.built.mech.joints.get(j).map(|j| j.name.clone());
        name.unwrap_or_else(|| format!("#{j}"))
    }
    fn joint_span(&self, j: usize) -> Option<Span> {
        let h = self.built.chain.joints.get(j)?;
        self.robot.joints.get(*h).map(|j| j.name.span)
    }
    fn pulley_ir(&self, p: usize) -> Option<&crate::model::Pulley> {
        self.ext.pulleys.get(*self.built.pulleys.get(p)?)
    }
    fn pulley(&self, p: usize) -> String {
        self.pulley_ir(p)
            .map_or(format!("#{p}"), |x| x.name.value.as_str().to_owned())
    }
    fn pulley_span(&self, p: usize) -> Option<Span> {
        self.pulley_ir(p).map(|x| x.span)
    }
    fn tendon_ir(&self, e: usize) -> Option<&Tendon> {
        match self.built.elements.get(e)? {
            ExtElement::Tendon(h) => self.ext.tendons.get(*h),
            ExtElement::Drive(_) => None,
        }
    }
    fn element(&self, e: usize) -> String {
        match self.built.elements.get(e) {
            Some(ExtElement::Tendon(h)) => self.ext.tendons.get(*h).map(|t| t.name.value.clone()),
            Some(ExtElement::Drive(h)) => self
                .ext
                .drives
                .get(*h)
                .map(|d| d.display_name().to_string()),
            None => None,
        }
        .unwrap_or_else(|| format!("#{e}"))
    }
    fn element_span(&self, e: usize) -> Option<Span> {
        match self.built.elements.get(e)? {
            ExtElement::Tendon(h) => self.ext.tendons.get(*h).map(|t| t.span),
            ExtElement::Drive(h) => self.ext.drives.get(*h).map(|d| d.span),
        }
    }
    fn wrap_span(&self, e: usize, w: usize) -> Option<Span> {
        self.tendon_ir(e)?.wraps.get(w).map(|w| w.span)
    }
    fn fixed_to_span(&self, p: usize) -> Option<Span> {
        let ir = self.pulley_ir(p)?;
        ir.fixed_to
            .as_deref()
            .map(|(n, _)| n.span)
            .or(Some(ir.span))
    }
    fn site_span(&self, s: Site) -> Option<Span> {
        match s {
            Site::Joint(j) => self.joint_span(j),
            Site::Pulley(p) => self.pulley_span(p),
            Site::Wrap { element, wrap } => self.wrap_span(element, wrap),
            Site::Drive(e) => self.element_span(e),
        }
    }
    /// The first extension element, for findings about the whole mechanism.
    fn first_span(&self) -> Span {
        let first = self.ext.pulleys.values().next().map(|p| p.span);
        first.unwrap_or(self.robot.span)
    }
    fn links(&self, ls: &[usize]) -> String {
        let names: Vec<String> = ls.iter().map(|&l| format!("`{}`", self.link(l))).collect();
        names.join(", ")
    }
}

/// Diagnostics for every problem of an analysis.
pub fn diagnostics(n: &Names<'_>, an: &Analysis) -> Vec<Diagnostic> {
    let joints = an.coupling.as_ref().map(|c| c.joints.clone());
    an.problems
        .iter()
        .map(|p| one(n, p, joints.as_deref().unwrap_or(&[])))
        .collect()
}

fn err(code: crate::diag::Code, msg: String, span: Option<Span>, n: &Names<'_>) -> Diagnostic {
    Diagnostic::new(code, msg).at(span.unwrap_or(n.first_span()))
}

fn pair(n: &Names<'_>, p: &[usize; 2]) -> String {
    format!("`{}` → `{}`", n.pulley(p[0]), n.pulley(p[1]))
}

/// The certificate direction by joint names, e.g. `j1 = 1, j2 = -0.5`.
pub fn direction_text(n: &Names<'_>, theta: &[usize], x: &[f64]) -> String {
    let parts: Vec<String> = theta
        .iter()
        .zip(x)
        .map(|(&j, v)| format!("{} = {v}", n.joint(j)))
        .collect();
    parts.join(", ")
}

/// [`direction_text`] of the joints that move only (x ≠ 0).
pub fn moving_text(n: &Names<'_>, theta: &[usize], x: &[f64]) -> String {
    let parts: Vec<String> = theta
        .iter()
        .zip(x)
        .filter(|(_, v)| **v != 0.0)
        .map(|(&j, v)| format!("{} = {v}", n.joint(j)))
        .collect();
    parts.join(", ")
}

fn one(n: &Names<'_>, p: &Problem, theta: &[usize]) -> Diagnostic {
    use Problem::*;
    match p {
        BadIndex { .. }
        | JointSelfLoop { .. }
        | LinkHasTwoParents { .. }
        | NoRoot
        | SeveralRoots { .. }
        | Unreachable { .. } => structure(n, p),
        BadRadius { .. }
        | PulleyOnNonRevolute { .. }
        | FixedToNotOnJoint { .. }
        | DriveOnNonRevolute { .. } => mounts(n, p),
        EmptyRoute { .. }
        | BadSense { .. }
        | SingleWrapNotFixedToChild { .. }
        | NoCarrier { .. }
        | EndsOnIdler { .. }
        | PassiveWithActuator { .. }
        | BadActuator { .. }
        | OppositeRouting { .. } => routes(n, p),
        DegeneratePair { .. }
        | NoTransferVertex { .. }
        | MissingCircuit { .. }
        | DependentPairs { .. }
        | Unanchored { .. }
        | NotControllable { .. }
        | Numerical { .. }
        | OutOfTime { .. }
        | OutOfMemory { .. } => graph(n, p, theta),
    }
}

/// A problem of a group below with no message of its own (none: each group
/// matches all of its variants).
fn generic(n: &Names<'_>, p: &Problem) -> Diagnostic {
    err(codes::TENDON_CHAIN_NOT_TREE, p.to_string(), None, n)
}

/// The chain is not one tree, or a reference does not resolve.
fn structure(n: &Names<'_>, p: &Problem) -> Diagnostic {
    use Problem::*;
    match p {
        BadIndex {
            site,
            target,
            index,
        } => err(
            codes::TENDON_UNKNOWN_NAME,
            format!("a reference to {target:?} #{index} does not resolve"),
            n.site_span(*site),
            n,
        ),
        JointSelfLoop { joint } => tree(
            n,
            format!("joint `{}` connects a body to itself", n.joint(*joint)),
            n.joint_span(*joint),
        ),
        LinkHasTwoParents {
            link,
            first,
            second,
        } => tree(
            n,
            format!(
                "link `{}` is the child of joints `{}` and `{}`",
                n.link(*link),
                n.joint(*first),
                n.joint(*second)
            ),
            n.joint_span(*second),
        ),
        NoRoot => tree(n, "every link of the chain has a parent joint".into(), None),
        SeveralRoots { roots } => tree(
            n,
            format!("links {} have no parent joint", n.links(roots)),
            None,
        ),
        Unreachable { links } => tree(
            n,
            format!("links {} lie on a cycle of joints", n.links(links)),
            None,
        ),
        _ => generic(n, p),
    }
}

/// Pulleys and drives on joints that cannot carry them.
fn mounts(n: &Names<'_>, p: &Problem) -> Diagnostic {
    use Problem::*;
    match p {
        BadRadius { pulley, radius } => err(
            codes::PULLEY_BAD_RADIUS,
            format!(
                "pulley `{}` has radius {radius}; it must be finite and > 0",
                n.pulley(*pulley)
            ),
            n.pulley_span(*pulley),
            n,
        ),
        PulleyOnNonRevolute { pulley, joint } => err(
            codes::TENDON_JOINT_NOT_REVOLUTE,
            format!(
                "pulley `{}` is on joint `{}`, which is not revolute or continuous",
                n.pulley(*pulley),
                n.joint(*joint)
            ),
            n.pulley_span(*pulley),
            n,
        )
        .help("pulleys turn about revolute or continuous joints"),
        FixedToNotOnJoint { pulley, link } => fixed_to(n, *pulley, *link),
        DriveOnNonRevolute { drive, joint } => err(
            codes::TENDON_JOINT_NOT_REVOLUTE,
            format!(
                "drive `{}` is on joint `{}`, which is not revolute or continuous",
                n.element(*drive),
                n.joint(*joint)
            ),
            n.element_span(*drive),
            n,
        ),
        _ => generic(n, p),
    }
}

/// Tendons whose route cannot work.
fn routes(n: &Names<'_>, p: &Problem) -> Diagnostic {
    use Problem::*;
    match p {
        EmptyRoute { tendon } => err(
            codes::TENDON_EMPTY_ROUTE,
            format!("tendon `{}` has no <capstan:wrap>", n.element(*tendon)),
            n.element_span(*tendon),
            n,
        )
        .help("list the pulleys it passes, proximal first: <capstan:wrap pulley=\"…\" sense=\"+\"/>"),
        BadSense { tendon, wrap, sense } => err(
            codes::TENDON_BAD_ATTRIBUTE,
            format!("tendon `{}`: sense {sense}; use + or -", n.element(*tendon)),
            n.wrap_span(*tendon, *wrap),
            n,
        ),
        SingleWrapNotFixedToChild { tendon, pulley } => single(n, *tendon, *pulley),
        NoCarrier { tendon, wrap, fault } => no_carrier(n, *tendon, *wrap, *fault),
        EndsOnIdler { tendon, pulley } => err(
            codes::TENDON_END_NOT_ANCHORED,
            format!("open tendon `{}` ends on idler `{}`: nothing anchors its end", n.element(*tendon), n.pulley(*pulley)),
            n.tendon_ir(*tendon).and_then(|t| t.wraps.last()).map(|w| w.span),
            n,
        )
        .help("end the tendon on a pulley with `fixed_to` its joint's child link"),
        PassiveWithActuator { tendon } => err(
            codes::PASSIVE_TENDON_WITH_ACTUATOR,
            format!("tendon `{}` starts on a fixed pulley, so it is passive, but it has an actuator", n.element(*tendon)),
            n.tendon_ir(*tendon).and_then(|t| t.actuator.as_ref()).map(|a| a.span).or(n.element_span(*tendon)),
            n,
        )
        .help("remove the <capstan:actuator>, or start the tendon on an idler"),
        BadActuator { tendon, field, value } => actuator(n, *tendon, *field, *value),
        OppositeRouting { pulleys, tendons } => err(
            codes::TENDON_OPPOSITE_ROUTING,
            format!(
                "tendons `{}` and `{}` wrap pulleys {} with opposite routing, which locks the joint",
                n.element(tendons[0]), n.element(tendons[1]), pair(n, pulleys)
            ),
            n.element_span(tendons[1]),
            n,
        )
        .help("route both the same way (same pair of senses), or use different pulleys"),
        _ => generic(n, p),
    }
}

/// Findings of the mechanism graph, the verdicts and the limits.
fn graph(n: &Names<'_>, p: &Problem, theta: &[usize]) -> Diagnostic {
    use Problem::*;
    match p {
        DegeneratePair { pulleys, .. } => err(
            codes::DEGENERATE_PULLEY_PAIR,
            format!("pulleys {} are both rigid with the same body: the pair does nothing", pair(n, pulleys)),
            n.pulley_span(pulleys[1]),
            n,
        ),
        NoTransferVertex { pulleys } | MissingCircuit { pulleys } => err(
            codes::TENDON_NO_CARRIER,
            format!("pulleys {} close no circuit with a transfer vertex (carrier)", pair(n, pulleys)),
            n.pulley_span(pulleys[1]),
            n,
        ),
        DependentPairs { dof, paper_dof } => err(
            codes::DEPENDENT_PULLEY_PAIRS,
            format!("the pulley pairs are dependent: {dof} degrees of freedom, where F = n - 1 - p gives {paper_dof}"),
            None,
            n,
        ),
        Unanchored { tendon } => err(
            codes::TENDON_END_NOT_ANCHORED,
            format!("tendon `{}`: its input is not determined by the joint angles (it ends on idlers nothing anchors)", n.element(*tendon)),
            n.element_span(*tendon),
            n,
        )
        .help("end the tendon on a pulley with `fixed_to` its joint's child link"),
        NotControllable { direction } if n.ext.is_v11() => err(
            codes::NOT_CONTROLLABLE,
            format!(
                "the mechanism is not restrained: no admissible input and no spring resists the joint motion {}",
                moving_text(n, theta, direction)
            ),
            None,
            n,
        )
        .help("add a return spring on one of these joints, or tendons or drives (n joints driven only by open tendons need n + 1)"),
        NotControllable { direction } => err(
            codes::NOT_CONTROLLABLE,
            format!(
                "the mechanism is not controllable: no admissible inputs resist the joint motion {}",
                direction_text(n, theta, direction)
            ),
            None,
            n,
        )
        .help("add tendons or drives; n joints driven only by open tendons need at least n + 1"),
        Numerical { what } => err(
            codes::NOT_CONTROLLABLE,
            format!("controllability could not be decided: {what} gave up"),
            None,
            n,
        ),
        OutOfTime { limit_ms } => limit(
            n,
            Limit::MaxAnalysisTime,
            format!(
                "the tendon analysis ran longer than {} s and was stopped",
                *limit_ms as f64 / 1000.0
            ),
        ),
        OutOfMemory {
            limit_bytes,
            needed_bytes,
        } => limit(
            n,
            Limit::MaxAnalysisMemory,
            format!(
                "the tendon analysis needs at least {needed_bytes} bytes of dense matrices, over the limit of {limit_bytes}, and was stopped before allocating them"
            ),
        ),

        _ => generic(n, p),
    }
}

/// X003 for a resource limit of the analysis, with the flag that raises it.
fn limit(n: &Names<'_>, limit: Limit, what: String) -> Diagnostic {
    err(codes::RESOURCE_LIMIT, limit.message(what), None, n).help(limit.help())
}

fn tree(n: &Names<'_>, msg: String, span: Option<Span>) -> Diagnostic {
    err(
        codes::TENDON_CHAIN_NOT_TREE,
        format!("the tendon analysis needs one tree of links: {msg}"),
        span,
        n,
    )
    .help("make the links one tree rooted at the base (pulley links and fixed joints aside)")
}

fn fixed_to(n: &Names<'_>, pulley: usize, link: usize) -> Diagnostic {
    let j = n.built.mech.pulleys.get(pulley).map(|p| p.joint);
    let on = j.map(|j| n.joint(j)).unwrap_or_default();
    err(
        codes::PULLEY_FIXED_TO_NOT_ON_JOINT,
        format!(
            "pulley `{}` is fixed to link `{}`, which is neither the parent nor the child of its joint `{on}`",
            n.pulley(pulley),
            n.link(link)
        ),
        n.fixed_to_span(pulley),
        n,
    )
    .help("fix it to the joint's parent or child link, or drop `fixed_to` for an idler")
}

fn single(n: &Names<'_>, tendon: usize, pulley: usize) -> Diagnostic {
    err(
        codes::TENDON_SINGLE_WRAP_NOT_FIXED,
        format!(
            "tendon `{}` has a single wrap, on pulley `{}`, which is not fixed to its joint's child link",
            n.element(tendon),
            n.pulley(pulley)
        ),
        n.wrap_span(tendon, 0),
        n,
    )
    .help("give the pulley `fixed_to` the child link, or route the tendon over more pulleys")
}

fn no_carrier(n: &Names<'_>, tendon: usize, wrap: usize, fault: CarrierFault) -> Diagnostic {
    let t = n.tendon_ir(tendon);
    let name = |w: usize| {
        t.and_then(|t| t.wraps.get(w))
            .and_then(|w| w.pulley_name.as_ref())
            .map_or("?".to_string(), |p| p.value.as_str().to_owned())
    };
    let (a, b) = (name(wrap.saturating_sub(1)), name(wrap));
    let why = match fault {
        CarrierFault::SameAxis => "both turn about the same joint axis",
        CarrierFault::DistalFirst => "they are listed distal first",
        CarrierFault::NotAdjacent => "their joints are not consecutive in the chain",
    };
    let mut d = err(
        codes::TENDON_NO_CARRIER,
        format!(
            "tendon `{}`: pulleys `{a}` and `{b}` have no carrier: {why}",
            n.element(tendon)
        ),
        n.wrap_span(tendon, wrap),
        n,
    )
    .help("list one pulley per joint axis, from the root outwards, on consecutive axes");
    if let Some(s) = n.wrap_span(tendon, wrap.saturating_sub(1)) {
        d = d.also(s, "previous wrap");
    }
    d
}

fn actuator(n: &Names<'_>, tendon: usize, field: ActuatorField, value: f64) -> Diagnostic {
    let attr = match field {
        ActuatorField::Reduction => "reduction",
        ActuatorField::MaxTension => "max_tension",
        ActuatorField::MaxTorque => "max_torque",
    };
    let act = n.tendon_ir(tendon).and_then(|t| t.actuator.as_ref());
    let span = act.and_then(|a| match field {
        ActuatorField::Reduction => a.reduction.as_ref().map(|v| v.span),
        ActuatorField::MaxTension => a.max_tension.as_ref().map(|v| v.span),
        ActuatorField::MaxTorque => a.max_torque.as_ref().map(|v| v.span),
    });
    err(
        codes::TENDON_BAD_ATTRIBUTE,
        format!(
            "tendon `{}`: actuator `{attr}` is {value}; it must be finite and > 0",
            n.element(tendon)
        ),
        span.or(act.map(|a| a.span)),
        n,
    )
}
