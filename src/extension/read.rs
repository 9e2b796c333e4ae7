//! Reading the extension elements (`urn:capstan:tendon:1`) among the robot's
//! `other` nodes into the [`Extension`] IR. Names are resolved afterwards by
//! [`super::resolve`].

use super::TendonLimits;
use super::attrs::{Sink, name_of};
use crate::diag::Diagnostic;
use crate::diag::{Limit, codes};
use crate::model::{
    Actuator, Control, Drive, ExtElement, Extension, Handle, Mount, Pulley, Robot, Spanned, Spring,
    TENDON_NS, Tendon, TendonType, Wrap,
};
use crate::xml::{Attr, Document, Element, NodeId};
use std::fmt;

/// Whether `el` is an element of the extension namespace.
pub fn is_ext(el: Element<'_>) -> bool {
    el.ns() == Some(TENDON_NS)
}

/// True when the robot has at least one extension element.
pub fn present(doc: &Document, robot: &Robot) -> bool {
    robot
        .other
        .iter()
        .filter_map(|&id| doc.element(id))
        .any(is_ext)
}

/// Reads every extension element in document order. The bool is true when
/// a count limit stopped the reader (reported as X003 at the element past it).
pub fn read_elements(
    doc: &Document,
    robot: &Robot,
    limits: &TendonLimits,
    sink: &mut Sink,
) -> (Extension, bool) {
    let ids = robot.other.as_slice();
    // The pulley list sized up front (at most the limit): grown by
    // doubling, its copies of a 1000-joint chain's 500,000 pulleys were 5%
    // of the analysis.
    let declared = count_pulleys(doc, ids).min(limits.max_pulleys);
    if ids.len() >= SPLIT_MIN
        && let Some(ext) = read_halves(doc, ids, limits, sink, declared)
    {
        return (ext, false);
    }
    let part = read_part(doc, ids, limits, sink, declared);
    (part.ext, part.limited)
}

/// The fewest elements [`read_elements`] reads in two halves at once.
const SPLIT_MIN: usize = 1 << 14;

/// The `<capstan:pulley>` elements among `ids`.
fn count_pulleys(doc: &Document, ids: &[NodeId]) -> usize {
    ids.iter()
        .filter_map(|&id| doc.element(id))
        .filter(|&el| is_ext(el) && el.local_name() == "pulley")
        .count()
}

/// What [`read_part`] read of a run of elements, with what the limits of
/// a reading of everything would need of it.
struct Part {
    ext: Extension,
    limited: bool,
    /// Pulley elements, read or not.
    pulleys: usize,
    /// Wraps of the tendons read.
    wraps: usize,
    /// The most wraps, counted from the part's start, that a limit check
    /// of the part asked for: its wraps before a tendon and that tendon's.
    need: usize,
}

/// Reads the extension elements among `ids`, in order, counting against
/// `limits` from zero; `reserve`: room for that many pulleys.
fn read_part(
    doc: &Document,
    ids: &[NodeId],
    limits: &TendonLimits,
    sink: &mut Sink,
    reserve: usize,
) -> Part {
    let mut p = Part {
        ext: Extension::default(),
        limited: false,
        pulleys: 0,
        wraps: 0,
        need: 0,
    };
    p.ext.pulleys.reserve(reserve);
    let ext = &mut p.ext;
    for &id in ids {
        let Some(el) = doc.element(id) else { continue };
        if !is_ext(el) {
            continue;
        }
        match el.local_name() {
            "pulley" => {
                p.pulleys += 1;
                if p.pulleys > limits.max_pulleys {
                    sink.push(over_limit(
                        el,
                        Limit::MaxPulleys,
                        format!("more than {} pulleys", limits.max_pulleys),
                    ));
                    p.limited = true;
                    return p;
                }
                if let Some(pulley) = read_pulley(sink, id, el) {
                    ext.pulleys.push(pulley);
                }
            }
            "tendon" => {
                let budget = limits.max_wraps.saturating_sub(p.wraps);
                // One pass counts the wraps (the list is sized from it); the
                // one past the limit is looked for only when there is one.
                let n_wraps = doc.child_elements(id).filter(|&(_, c)| is_wrap(c)).count();
                p.need = p.need.max(p.wraps.saturating_add(n_wraps));
                if n_wraps > budget
                    && let Some(over) = nth_wrap(doc, id, budget)
                {
                    sink.push(over_limit(
                        over,
                        Limit::MaxWraps,
                        format!("more than {} wraps over all tendons", limits.max_wraps),
                    ));
                    p.limited = true;
                    return p;
                }
                if let Some(t) = read_tendon(doc, sink, id, el, n_wraps) {
                    p.wraps += t.wraps.len();
                    let h = ext.tendons.push(t);
                    ext.elements.push(ExtElement::Tendon(h));
                }
            }
            "drive" => {
                let h = ext.drives.push(read_drive(sink, id, el));
                ext.elements.push(ExtElement::Drive(h));
            }
            "spring" => ext.springs.push(read_spring(sink, id, el)),
            other => sink.push(unknown_element(el, other, "<robot>")),
        }
    }
    p
}

/// [`read_part`] of the first half of `ids` here and of the second on a
/// helper thread (when there is a second core), joined: the same list and
/// findings as one reading of everything, since each element is read on its
/// own. `None` (nothing pushed to `sink`) when a count limit falls in either
/// half or on the whole, or no thread started: then everything is read
/// again in one go, to stop where that reading stops.
fn read_halves(
    doc: &Document,
    ids: &[NodeId],
    limits: &TendonLimits,
    sink: &mut Sink,
    declared: usize,
) -> Option<Extension> {
    if std::thread::available_parallelism().map_or(1, |n| n.get()) < 2 {
        return None;
    }
    let (first, second) = ids.split_at(half_of_text(doc, ids));
    let (a, sa, b, sb) = std::thread::scope(|s| {
        let helper = std::thread::Builder::new()
            .spawn_scoped(s, || {
                // The wrap lists and boxed attributes are small allocations
                // on the new thread's heap (about 40 bytes a wrap).
                crate::source::warm_heap((second.len() * 24).min(16 << 20));
                let mut sb = Sink::default();
                let reserve = count_pulleys(doc, second).min(limits.max_pulleys);
                (read_part(doc, second, limits, &mut sb, reserve), sb)
            })
            .ok()?;
        let mut sa = Sink::default();
        let reserve = count_pulleys(doc, first).min(declared);
        let a = read_part(doc, first, limits, &mut sa, reserve);
        let (b, sb) = helper.join().ok()?;
        Some((a, sa, b, sb))
    })?;
    let over = a.pulleys.saturating_add(b.pulleys) > limits.max_pulleys
        || a.wraps.saturating_add(b.need) > limits.max_wraps;
    if a.limited || b.limited || over {
        return None;
    }
    let mut ext = a.ext;
    append(&mut ext, b.ext);
    sink.diags.extend(sa.diags);
    sink.diags.extend(sb.diags);
    Some(ext)
}

/// Where `ids` (in document order) split their text in two about equal
/// parts: the reading's work goes with the text (a tendon of 1000 wraps is
/// one element). Not past the middle element when the spans say nothing
/// (elements built in memory, from another file).
fn half_of_text(doc: &Document, ids: &[NodeId]) -> usize {
    let start = |id: &NodeId| doc.span(*id).map_or(0, |s| s.start);
    let (Some(lo), Some(hi)) = (ids.first(), ids.last()) else {
        return 0;
    };
    let (lo, hi) = (start(lo), doc.span(*hi).map_or(0, |s| s.end));
    let mid = lo + hi.saturating_sub(lo) / 2;
    let at = ids.partition_point(|id| start(id) < mid);
    if at == 0 || at >= ids.len() {
        ids.len() / 2
    } else {
        at
    }
}

/// Appends the items of `more`, read after those of `ext`, renumbering its
/// tendons and drives.
fn append(ext: &mut Extension, more: Extension) {
    let (tendons, drives) = (ext.tendons.len(), ext.drives.len());
    // Each arena taken as it is, not copied (250,000 pulleys of the
    // 1000-joint chain are 38 MB).
    ext.pulleys.append(more.pulleys);
    ext.tendons.append(more.tendons);
    ext.drives.append(more.drives);
    ext.springs.extend(more.springs);
    ext.elements
        .extend(more.elements.into_iter().map(|e| match e {
            ExtElement::Tendon(h) => ExtElement::Tendon(Handle::new(h.index() + tendons)),
            ExtElement::Drive(h) => ExtElement::Drive(Handle::new(h.index() + drives)),
        }));
}

/// Whether `c` is a `<capstan:wrap>`.
fn is_wrap(c: Element<'_>) -> bool {
    c.local_name() == "wrap" && is_ext(c)
}

/// The wrap element of tendon `id` past the first `budget` wraps, if any.
fn nth_wrap(doc: &Document, id: NodeId, budget: usize) -> Option<Element<'_>> {
    doc.child_elements(id)
        .map(|(_, c)| c)
        .filter(|&c| is_wrap(c))
        .nth(budget)
}

/// X003 for a count limit of the extension, at the element past it.
fn over_limit(el: Element<'_>, limit: Limit, what: String) -> Diagnostic {
    limit
        .exceeded(format!("{what}; the tendon extension was not analysed"))
        .at(el.start_tag())
        .with_label("past the limit")
}

fn unknown_element(el: Element<'_>, local: &str, parent: &str) -> Diagnostic {
    Diagnostic::new(
        codes::TENDON_BAD_ATTRIBUTE,
        format!(
            "`{}` is not an element of the tendon extension here",
            el.name()
        ),
    )
    .at(el.start_tag())
    .with_label(format!("unknown `{local}` in {parent}"))
    .help("the extension has <pulley>, <tendon> (with <wrap>, <via>, <actuator>), <drive> and <spring>")
}

/// The attributes each element may carry (schema/capstan-tendon.xsd agrees).
fn allowed(local: &str) -> &'static [&'static str] {
    match local {
        "pulley" => &PULLEY_ATTRS,
        "tendon" => &["name", "type", "stiffness"],
        "wrap" => &WRAP_ATTRS,
        "via" => &["link", "xyz"],
        "actuator" => &["name", "reduction", "max_tension", "max_torque", "control"],
        "drive" => &["joint", "name"],
        "spring" => &["joint", "stiffness", "rest"],
        _ => &[],
    }
}

/// Reports unqualified attributes the extension does not define (T003);
/// attributes in other namespaces are left to their owners.
fn check_attrs(sink: &mut Sink, el: Element<'_>) {
    let ok = allowed(el.local_name());
    for a in el.attrs() {
        if !ok.contains(&a.name()) {
            not_allowed(sink, el, a, ok);
        }
    }
}

/// [`check_attrs`] and the attributes of `el` in one pass: `found[i]` is
/// the first attribute named `ok[i]` (what `el.attr(ok[i])` gives), where
/// `ok` is [`allowed`]`(el.local_name())`. Hundreds of thousands of pulleys
/// and wraps are read this way, each attribute list walked once.
fn scan<'a, const N: usize>(
    sink: &mut Sink,
    el: Element<'a>,
    ok: &'static [&'static str; N],
) -> [Option<Attr<'a>>; N] {
    let mut found = [None; N];
    for a in el.attrs() {
        let name = a.name();
        match ok.iter().position(|&k| k == name) {
            Some(i) => {
                if let Some(slot @ None) = found.get_mut(i) {
                    *slot = Some(a);
                }
            }
            None => not_allowed(sink, el, a, ok),
        }
    }
    found
}

/// T003 for attribute `a` of `el`, not in `ok`, unless it is a namespace
/// declaration or in another namespace.
fn not_allowed(sink: &mut Sink, el: Element<'_>, a: Attr<'_>, ok: &[&str]) {
    let is_ns_decl = a.name() == "xmlns" || a.name().starts_with("xmlns:");
    if is_ns_decl || a.ns().is_some() {
        return;
    }
    sink.push(
        Diagnostic::new(
            codes::TENDON_BAD_ATTRIBUTE,
            format!("`<{}>` has no attribute `{}`", el.name(), a.name()),
        )
        .at(a.name_span())
        .with_label("unknown attribute")
        .help(format!("its attributes are: {}", ok.join(", "))),
    );
}

/// The attributes of `<pulley>` and `<wrap>` (as [`allowed`] lists them).
const PULLEY_ATTRS: [&str; 7] = [
    "name", "joint", "link", "radius", "fixed_to", "offset", "width",
];
const WRAP_ATTRS: [&str; 2] = ["pulley", "sense"];

/// "pulley `NAME`", written only into a message (a 1000-joint chain has
/// 500,000 pulleys, most with nothing to report).
struct PulleyWhat<'a>(&'a crate::model::Name);

impl fmt::Display for PulleyWhat<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "pulley `{}`", self.0)
    }
}

/// "a <wrap> of WHAT", written only into a message.
struct WrapOf<'a>(&'a str);

impl fmt::Display for WrapOf<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "a <wrap> of {}", self.0)
    }
}

fn read_pulley(sink: &mut Sink, id: NodeId, el: Element<'_>) -> Option<Pulley> {
    let [name, joint, link, radius, fixed_to, offset, width] = scan(sink, el, &PULLEY_ATTRS);
    let name = sink.req_name_of(el, name, "name", "a <capstan:pulley>")?;
    let what = PulleyWhat(&name.value);
    let mount = match (name_of(joint), name_of(link)) {
        (Some(j), None) => Mount::Joint {
            name: j,
            joint: None,
        },
        (None, Some(l)) => Mount::Link {
            name: l,
            link: None,
        },
        (j, _) => {
            let both = j.is_some();
            sink.push(
                Diagnostic::new(
                    codes::TENDON_BAD_ATTRIBUTE,
                    format!(
                        "{what} has {} of `joint` and `link`; give exactly one",
                        if both { "both" } else { "neither" }
                    ),
                )
                .at(el.start_tag())
                .help("`joint=\"J\"` for a pulley on J's axis, `link=\"L\"` for a pulley modelled as link L"),
            );
            Mount::Invalid
        }
    };
    let radius = read_radius(sink, el, radius, &what);
    let fixed_to = name_of(fixed_to).map(|n| Box::new((n, None)));
    if fixed_to.is_some() && matches!(mount, Mount::Link { .. }) {
        sink.push(
            Diagnostic::new(
                codes::TENDON_BAD_ATTRIBUTE,
                format!("{what}: `fixed_to` is for pulleys given by `joint`"),
            )
            .at(el.start_tag())
            .help("a `link` pulley is an idler on its arm joint; remove `fixed_to`"),
        );
    }
    let offset = sink
        .num_of(offset, "offset", &what, codes::TENDON_BAD_ATTRIBUTE)
        .map(Box::new);
    let width = sink.positive_of(width, "width", &what).map(Box::new);
    Some(Pulley {
        name,
        span: el.start_tag(),
        node: id,
        mount,
        radius,
        fixed_to,
        offset,
        width,
    })
}

/// `radius` (`a`, found already): required, finite, > 0 (T002 otherwise).
fn read_radius(
    sink: &mut Sink,
    el: Element<'_>,
    a: Option<Attr<'_>>,
    what: &dyn fmt::Display,
) -> crate::model::Num {
    let Some(a) = a else {
        sink.push(
            Diagnostic::new(codes::PULLEY_BAD_RADIUS, format!("{what} has no `radius`"))
                .at(el.start_tag())
                .with_label("`radius` required here")
                .help("give the pitch radius in metres, e.g. radius=\"0.01\""),
        );
        return None;
    };
    let v = sink.num_of(Some(a), "radius", what, codes::PULLEY_BAD_RADIUS)?;
    if v.value > 0.0 {
        return Some(v);
    }
    sink.push(
        Diagnostic::new(
            codes::PULLEY_BAD_RADIUS,
            format!("{what} has radius {}; it must be > 0", a.value()),
        )
        .at(v.span)
        .with_label("not > 0")
        .help("give the pitch radius in metres, e.g. radius=\"0.01\""),
    );
    None
}

/// `n_wraps`: the number of its `<capstan:wrap>` children.
fn read_tendon(
    doc: &Document,
    sink: &mut Sink,
    id: NodeId,
    el: Element<'_>,
    n_wraps: usize,
) -> Option<Tendon> {
    check_attrs(sink, el);
    let name = sink.req_str(el, "name", "a <capstan:tendon>")?;
    let what = format!("tendon `{}`", name.value);
    let kind = match el.attr("type") {
        None => {
            sink.missing(el, "type", &what);
            None
        }
        Some(a) => match a.value() {
            "open" => Some(TendonType::Open),
            "endless" => Some(TendonType::Endless),
            other => {
                sink.push(
                    Diagnostic::new(
                        codes::TENDON_BAD_ATTRIBUTE,
                        format!("{what} has type `{other}`; use `open` or `endless`"),
                    )
                    .at(a.value_span()),
                );
                None
            }
        },
    };
    let mut t = Tendon {
        name,
        span: el.start_tag(),
        node: id,
        kind,
        wraps: Vec::new(),
        actuator: None,
        stiffness: sink.stiffness(el, &what, false),
        vias: Vec::new(),
    };
    t.wraps.reserve_exact(n_wraps);
    for (_, child) in doc.child_elements(id) {
        read_tendon_child(sink, &mut t, child, &what);
    }
    let last = t.wraps.len().saturating_sub(1);
    for v in t
        .vias
        .iter()
        .filter(|v| v.after >= last && !t.wraps.is_empty())
    {
        sink.push(via_outside(v.span, &what, "after the last <wrap>"));
    }
    t.vias.retain(|v| v.after < last);
    Some(t)
}

/// T003: a via point that is not between two wraps.
fn via_outside(span: crate::source::Span, what: &str, place: &str) -> Diagnostic {
    Diagnostic::new(
        codes::TENDON_BAD_ATTRIBUTE,
        format!("{what} has a <via> {place}; via points go between two wraps"),
    )
    .at(span)
    .with_label("not between two wraps")
    .help("put each <capstan:via> after the <wrap> it leaves and before the next one")
}

/// `<capstan:via link xyz>` (1.1): `link` and `xyz` required, xyz three
/// finite numbers (T003 otherwise); `after` the wrap it follows.
fn read_via(sink: &mut Sink, el: Element<'_>, what: &str, after: usize) -> crate::model::Via {
    check_attrs(sink, el);
    let w = format!("a <via> of {what}");
    let link_name = sink.req_str(el, "link", &w);
    let xyz = match el.attr("xyz") {
        None => {
            sink.missing(el, "xyz", &w);
            None
        }
        Some(a) => match crate::urdf::values::parse_vec::<3>(a.value()) {
            Ok(v) => Some(Spanned::new(v, a.value_span())),
            Err(why) => {
                sink.push(
                    Diagnostic::new(
                        codes::TENDON_BAD_ATTRIBUTE,
                        format!("{w}: `xyz` = \"{}\": {why}", a.value()),
                    )
                    .at(a.value_span())
                    .with_label(why)
                    .help("write three finite numbers in metres, in the link's frame, e.g. `0.02 0 0`"),
                );
                None
            }
        },
    };
    crate::model::Via {
        span: el.start_tag(),
        after,
        link_name,
        link: None,
        xyz,
    }
}

fn read_tendon_child(sink: &mut Sink, t: &mut Tendon, child: Element<'_>, what: &str) {
    if !is_ext(child) {
        sink.push(unknown_element(child, child.local_name(), what));
        return;
    }
    match child.local_name() {
        "wrap" => {
            if t.actuator.is_some() {
                sink.push(order_error(child, what, "a <wrap> after the <actuator>"));
            }
            t.wraps.push(read_wrap(sink, child, what));
        }
        "via" => {
            if t.actuator.is_some() {
                sink.push(order_error(child, what, "a <via> after the <actuator>"));
            }
            let Some(after) = t.wraps.len().checked_sub(1) else {
                sink.push(via_outside(
                    child.start_tag(),
                    what,
                    "before the first <wrap>",
                ));
                return;
            };
            let v = read_via(sink, child, what, after);
            t.vias.push(v);
        }
        "actuator" => {
            if t.actuator.is_some() {
                sink.push(order_error(child, what, "a second <actuator>"));
                return;
            }
            t.actuator = Some(read_actuator(sink, child, what));
        }
        other => sink.push(unknown_element(child, other, what)),
    }
}

fn order_error(el: Element<'_>, what: &str, item: &str) -> Diagnostic {
    Diagnostic::new(codes::TENDON_BAD_ATTRIBUTE, format!("{what} has {item}"))
        .at(el.start_tag())
        .help("list the wraps first, then at most one <actuator>")
}

fn read_wrap(sink: &mut Sink, el: Element<'_>, what: &str) -> Wrap {
    // One pass over the attributes, and the description made only for a
    // message: a 1000-joint chain has 500,000 wraps (issue 14 item 1).
    let [pulley, sense] = scan(sink, el, &WRAP_ATTRS);
    let pulley_name = sink.req_name_of(el, pulley, "pulley", &WrapOf(what));
    let sense = match sense {
        None => {
            sink.missing(el, "sense", &WrapOf(what));
            None
        }
        Some(a) => match a.value().trim() {
            "+" => Some(Spanned::new(1, a.value_span())),
            "-" => Some(Spanned::new(-1, a.value_span())),
            other => {
                sink.push(
                    Diagnostic::new(
                        codes::TENDON_BAD_ATTRIBUTE,
                        format!("{what}: wrap sense `{other}`; use `+` or `-`"),
                    )
                    .at(a.value_span()),
                );
                None
            }
        },
    };
    Wrap {
        span: el.start_tag(),
        pulley_name,
        pulley: None,
        sense,
    }
}

fn read_actuator(sink: &mut Sink, el: Element<'_>, what: &str) -> Actuator {
    check_attrs(sink, el);
    let w = format!("the actuator of {what}");
    Actuator {
        span: el.start_tag(),
        name: sink.req_str(el, "name", &w),
        reduction: sink.num(el, "reduction", &w, codes::TENDON_BAD_ATTRIBUTE),
        max_tension: sink.num(el, "max_tension", &w, codes::TENDON_BAD_ATTRIBUTE),
        max_torque: sink.num(el, "max_torque", &w, codes::TENDON_BAD_ATTRIBUTE),
        control: read_control(sink, el, &w),
    }
}

/// `control="force|position"` (T003 for another value).
fn read_control(sink: &mut Sink, el: Element<'_>, what: &str) -> Option<Spanned<Control>> {
    let a = el.attr("control")?;
    let c = match a.value().trim() {
        "force" => Control::Force,
        "position" => Control::Position,
        other => {
            sink.push(
                Diagnostic::new(
                    codes::TENDON_BAD_ATTRIBUTE,
                    format!("{what}: control `{other}`; use `force` or `position`"),
                )
                .at(a.value_span())
                .with_label("unknown control"),
            );
            return None;
        }
    };
    Some(Spanned::new(c, a.value_span()))
}

/// `<capstan:spring joint stiffness rest>`: `joint` and `stiffness`
/// required, stiffness finite and ≥ 0 (T018), rest finite.
fn read_spring(sink: &mut Sink, id: NodeId, el: Element<'_>) -> Spring {
    check_attrs(sink, el);
    let joint_name = sink.req_str(el, "joint", "a <capstan:spring>");
    let what = match &joint_name {
        Some(j) => format!("the spring on `{}`", j.value),
        None => "a <capstan:spring>".to_string(),
    };
    let stiffness = if el.attr("stiffness").is_some() {
        sink.stiffness(el, &what, true)
    } else {
        sink.missing(el, "stiffness", &what);
        None
    };
    Spring {
        span: el.start_tag(),
        node: id,
        joint_name,
        joint: None,
        stiffness,
        rest: sink.num(el, "rest", &what, codes::BAD_STIFFNESS),
    }
}

fn read_drive(sink: &mut Sink, id: NodeId, el: Element<'_>) -> Drive {
    check_attrs(sink, el);
    Drive {
        span: el.start_tag(),
        node: id,
        name: sink.req_str(el, "name", "a <capstan:drive>"),
        joint_name: sink.req_str(el, "joint", "a <capstan:drive>"),
        joint: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A robot whose extension elements are each kind, good and bad, in
    /// turn: more of them than [`SPLIT_MIN`], so it is read in two halves.
    fn robot_text() -> String {
        let mut t = String::from(
            r#"<robot name="r" xmlns:capstan="urn:capstan:tendon:1"><link name="a"/><link name="b"/><joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>"#,
        );
        for i in 0..SPLIT_MIN + 99 {
            let prev = i.saturating_sub(2);
            t += &match i % 8 {
                0 => format!(
                    r#"<capstan:tendon name="t{i}" type="open"><capstan:wrap pulley="p{prev}" sense="+"/><capstan:wrap pulley="q" sense="x"/></capstan:tendon>"#
                ),
                1 => format!(r#"<capstan:drive joint="j" name="d{i}"/>"#),
                2 => r#"<capstan:spring joint="j" stiffness="-1"/>"#.to_string(),
                3 => r#"<capstan:bogus/>"#.to_string(),
                4 => format!(r#"<capstan:pulley name="p{i}" joint="j" radius="0" width="2" offset="x"/>"#),
                5 => r#"<capstan:tendon type="open"><capstan:wrap pulley="q" sense="+"/><capstan:wrap pulley="q" sense="+"/><capstan:wrap pulley="q" sense="+"/></capstan:tendon>"#.to_string(),
                _ => format!(r#"<capstan:pulley name="p{i}" joint="j" radius="0.01" fixed_to="b"/>"#),
            };
        }
        t + "</robot>"
    }

    /// Reading in two halves gives what one reading gives (items, their
    /// handles, the findings in order), and under count limits that fall
    /// in either half or only on the whole (a tendon without a name has its
    /// wraps counted against the limit but not added), one reading's stop.
    #[test]
    fn two_halves_read_as_one() {
        let text = crate::source::Text::from(robot_text());
        let (doc, _) =
            crate::xml::parse(&text, crate::source::FileId::default(), &Default::default());
        let doc = doc.unwrap();
        let (robot, _) = crate::urdf::read(&doc);
        let one = |limits: &TendonLimits| {
            let mut sink = Sink::default();
            let p = read_part(&doc, &robot.other, limits, &mut sink, 0);
            (
                format!("{:?}", p.ext),
                p.limited,
                format!("{:?}", sink.diags),
            )
        };
        let read = |limits: &TendonLimits| {
            let mut sink = Sink::default();
            let (ext, limited) = read_elements(&doc, &robot, limits, &mut sink);
            (format!("{ext:?}"), limited, format!("{:?}", sink.diags))
        };
        let all = TendonLimits::default();
        let mut sink = Sink::default();
        if std::thread::available_parallelism().map_or(1, |n| n.get()) >= 2 {
            assert!(read_halves(&doc, &robot.other, &all, &mut sink, 0).is_some());
        }
        assert_eq!(read(&all), one(&all));
        let whole = read_part(&doc, &robot.other, &all, &mut Sink::default(), 0);
        let (pulleys, wraps) = (whole.pulleys, whole.wraps);
        let near = (wraps - 6..wraps + 4).chain([wraps / 3, wraps * 2]);
        for max_wraps in near {
            let l = TendonLimits { max_wraps, ..all };
            assert_eq!(read(&l), one(&l), "max_wraps {max_wraps}");
        }
        for max_pulleys in [pulleys / 3, pulleys - 5, pulleys + 40] {
            let l = TendonLimits { max_pulleys, ..all };
            assert_eq!(read(&l), one(&l), "max_pulleys {max_pulleys}");
        }
    }
}
