//! Reading attribute values: strings, numbers and vectors, with spans and
//! diagnostics for what is missing or malformed.

use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::model::{Num, Pose, Spanned};
use crate::source::Span;
use crate::xml::{Document, Element, NodeId};

/// Collects diagnostics while reading one document.
pub struct Ctx<'d> {
    pub doc: &'d Document,
    pub diags: Vec<Diagnostic>,
}

impl<'d> Ctx<'d> {
    pub fn new(doc: &'d Document) -> Ctx<'d> {
        Ctx {
            doc,
            diags: Vec::new(),
        }
    }

    pub fn push(&mut self, d: Diagnostic) {
        self.diags.push(d);
    }

    /// Anchors the findings pushed since `from` that have no anchor yet at
    /// `node` (the element they were found in: a visual, a transmission).
    pub fn anchor_since(&mut self, from: usize, node: NodeId) {
        crate::diag::anchor_since(&mut self.diags, from, node.into());
    }

    /// A string attribute.
    pub fn str(&self, el: Element<'_>, name: &str) -> Option<Spanned<String>> {
        el.attr(name)
            .map(|a| Spanned::new(a.value().to_string(), a.value_span()))
    }

    /// A required string attribute; reports U007 when missing.
    pub fn req_str(&mut self, el: Element<'_>, name: &str, what: &str) -> Option<Spanned<String>> {
        let v = self.str(el, name);
        if v.is_none() {
            self.missing(el, &format!("attribute `{name}`"), what);
        }
        v
    }

    /// Reports a missing attribute or child element (U007).
    pub fn missing(&mut self, el: Element<'_>, item: &str, what: &str) {
        self.push(
            Diagnostic::new(codes::MISSING_ATTRIBUTE, format!("{what} has no {item}"))
                .at(el.start_tag())
                .with_label(format!("{item} required here")),
        );
    }

    /// A finite number attribute; reports U025 when malformed.
    pub fn num(&mut self, el: Element<'_>, name: &str) -> Num {
        let a = el.attr(name)?;
        match parse_number(a.value()) {
            Ok(v) => Some(Spanned::new(v, a.value_span())),
            Err(why) => {
                self.bad_number(a.value_span(), name, a.value(), why);
                None
            }
        }
    }

    /// A required number attribute.
    pub fn req_num(&mut self, el: Element<'_>, name: &str, what: &str) -> Num {
        if el.attr(name).is_none() {
            self.missing(el, &format!("attribute `{name}`"), what);
            return None;
        }
        self.num(el, name)
    }

    /// A vector of `N` numbers; `None` when absent or malformed (reported).
    pub fn vec<const N: usize>(&mut self, el: Element<'_>, name: &str) -> Option<([f64; N], Span)> {
        let a = el.attr(name)?;
        match parse_vec::<N>(a.value()) {
            Ok(v) => Some((v, a.value_span())),
            Err(why) => {
                self.bad_number(a.value_span(), name, a.value(), why);
                None
            }
        }
    }

    pub fn bad_number(&mut self, span: Span, name: &str, value: &str, why: String) {
        self.push(
            Diagnostic::new(
                codes::INVALID_NUMBER,
                format!("`{name}` = \"{}\": {why}", clip(value)),
            )
            .at(span)
            .with_label(why)
            .help("write finite decimal numbers, e.g. `0.05` or `1e-3`"),
        );
    }

    /// `<origin xyz rpy>` child of `parent`, identity when absent.
    pub fn origin(&mut self, parent: NodeId) -> Pose {
        let Some((_, el)) = self.child(parent, "origin") else {
            return Pose::default();
        };
        let xyz = self.vec::<3>(el, "xyz").map_or([0.0; 3], |v| v.0);
        let rpy = self.vec::<3>(el, "rpy").map_or([0.0; 3], |v| v.0);
        Pose {
            xyz,
            rpy,
            span: Some(el.start_tag()),
        }
    }

    /// The first child element named `local` (no namespace).
    pub fn child(&self, parent: NodeId, local: &str) -> Option<(NodeId, Element<'d>)> {
        self.doc
            .child_elements(parent)
            .find(|(_, e)| e.ns().is_none() && e.name() == local)
    }

    /// All child elements named `local` (no namespace).
    pub fn children(
        &self,
        parent: NodeId,
        local: &'static str,
    ) -> impl Iterator<Item = (NodeId, Element<'d>)> + 'd {
        self.doc
            .child_elements(parent)
            .filter(move |(_, e)| e.ns().is_none() && e.name() == local)
    }

    /// Text of a child element, trimmed, with its span.
    pub fn child_text(&self, parent: NodeId, local: &str) -> Option<Spanned<String>> {
        let (id, el) = self.child(parent, local)?;
        let t = self.doc.text(id);
        let span = self.doc.span(id).unwrap_or(el.start_tag());
        Some(Spanned::new(t.trim().to_string(), span))
    }

    /// A number held as a child element's text (`<mechanicalReduction>50</…>`).
    pub fn child_num(&mut self, parent: NodeId, local: &str) -> Num {
        let t = self.child_text(parent, local)?;
        match parse_number(&t.value) {
            Ok(v) => Some(Spanned::new(v, t.span)),
            Err(why) => {
                self.bad_number(t.span, local, &t.value, why);
                None
            }
        }
    }
}

fn clip(s: &str) -> String {
    if s.chars().count() > 40 {
        let head: String = s.chars().take(40).collect();
        format!("{head}…")
    } else {
        s.to_string()
    }
}

/// Parses one finite number as urdfdom would (surrounding whitespace ok).
pub fn parse_number(s: &str) -> Result<f64, String> {
    let t = s.trim();
    if t.is_empty() {
        return Err("empty, expected a number".into());
    }
    // Compared without case in place (no lowercased copy per number).
    let plain = t.trim_start_matches(['+', '-']).as_bytes();
    let head = plain.get(..3).unwrap_or(plain);
    if head.eq_ignore_ascii_case(b"inf") || head.eq_ignore_ascii_case(b"nan") {
        return Err(format!("`{t}` is not a finite number"));
    }
    if !t
        .bytes()
        .all(|b| b.is_ascii_digit() || matches!(b, b'.' | b'e' | b'E' | b'+' | b'-'))
    {
        return Err(format!("`{}` is not a number", clip(t)));
    }
    match t.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err(format!("`{}` overflows a double", clip(t))),
        Err(_) => Err(format!("`{}` is not a number", clip(t))),
    }
}

/// Parses exactly `N` whitespace-separated finite numbers.
pub fn parse_vec<const N: usize>(s: &str) -> Result<[f64; N], String> {
    // Counted, then parsed: the count is checked first, as before, without
    // a list of the parts.
    let found = s.split_whitespace().count();
    if found != N {
        return Err(format!("expected {N} numbers, found {found}"));
    }
    let mut out = [0.0; N];
    for (o, p) in out.iter_mut().zip(s.split_whitespace()) {
        *o = parse_number(p)?;
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers() {
        assert_eq!(parse_number(" 1e-3 ").unwrap(), 1e-3);
        assert_eq!(parse_number("-.5").unwrap(), -0.5);
        assert!(parse_number("nan").is_err());
        assert!(parse_number("-inf").is_err());
        assert!(parse_number("1e999").is_err());
        assert!(parse_number("abc").is_err());
        assert!(parse_number("0x10").is_err());
        assert!(parse_number("").is_err());
        assert_eq!(parse_vec::<3>("1 2\t3").unwrap(), [1.0, 2.0, 3.0]);
        assert!(parse_vec::<3>("1 2").is_err());
        assert!(parse_vec::<3>("1 2 3 4").is_err());
    }
}
