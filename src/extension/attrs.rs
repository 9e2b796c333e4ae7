//! Attribute helpers for the extension reader: every problem is a T-coded
//! diagnostic with the attribute's span.

use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::model::{Name, Num, Spanned};
use crate::urdf::values::parse_number;
use crate::xml::{Attr, Element};
use std::fmt::Display;

/// Collects the reader's diagnostics.
#[derive(Default)]
pub struct Sink {
    pub diags: Vec<Diagnostic>,
}

impl Sink {
    pub fn push(&mut self, d: Diagnostic) {
        self.diags.push(d);
    }

    /// Reports a bad or missing attribute (T003) at `el`'s start tag.
    pub fn missing<W: Display + ?Sized>(&mut self, el: Element<'_>, attr: &str, what: &W) {
        self.push(
            Diagnostic::new(
                codes::TENDON_BAD_ATTRIBUTE,
                format!("{what} has no `{attr}` attribute"),
            )
            .at(el.start_tag())
            .with_label(format!("`{attr}` required here")),
        );
    }

    /// A required string attribute (T003 when missing).
    pub fn req_str<W: Display + ?Sized>(
        &mut self,
        el: Element<'_>,
        attr: &str,
        what: &W,
    ) -> Option<Spanned<String>> {
        self.req_str_of(el, el.attr(attr), attr, what)
    }

    /// [`Sink::req_str`] of `a`, the attribute `attr` of `el` found already.
    pub fn req_str_of<W: Display + ?Sized>(
        &mut self,
        el: Element<'_>,
        a: Option<Attr<'_>>,
        attr: &str,
        what: &W,
    ) -> Option<Spanned<String>> {
        let v = str_of(a);
        if v.is_none() {
            self.missing(el, attr, what);
        }
        v
    }

    /// [`Sink::req_str_of`] as a [`Name`]: the names of pulleys and wraps
    /// (a 1000-joint chain has 500,000 of each), inline up to 22 bytes.
    pub fn req_name_of<W: Display + ?Sized>(
        &mut self,
        el: Element<'_>,
        a: Option<Attr<'_>>,
        attr: &str,
        what: &W,
    ) -> Option<Spanned<Name>> {
        let v = name_of(a);
        if v.is_none() {
            self.missing(el, attr, what);
        }
        v
    }

    /// An optional finite number (T003 when malformed, `code` overrides).
    pub fn num<W: Display + ?Sized>(
        &mut self,
        el: Element<'_>,
        attr: &str,
        what: &W,
        code: crate::diag::Code,
    ) -> Num {
        self.num_of(el.attr(attr), attr, what, code)
    }

    /// [`Sink::num`] of `a`, the attribute `attr` found already.
    pub fn num_of<W: Display + ?Sized>(
        &mut self,
        a: Option<Attr<'_>>,
        attr: &str,
        what: &W,
        code: crate::diag::Code,
    ) -> Num {
        let a = a?;
        match parse_number(a.value()) {
            Ok(v) => Some(Spanned::new(v, a.value_span())),
            Err(why) => {
                self.push(
                    Diagnostic::new(code, format!("{what}: `{attr}` = \"{}\": {why}", a.value()))
                        .at(a.value_span())
                        .with_label(why)
                        .help("write a finite decimal number, e.g. `0.01`"),
                );
                None
            }
        }
    }

    /// An optional `stiffness`: finite and ≥ 0 (`zero_ok`, a spring) or
    /// > 0 (a tendon); T018 otherwise.
    pub fn stiffness<W: Display + ?Sized>(
        &mut self,
        el: Element<'_>,
        what: &W,
        zero_ok: bool,
    ) -> Num {
        let v = self.num(el, "stiffness", what, codes::BAD_STIFFNESS)?;
        if v.value > 0.0 || (zero_ok && v.value == 0.0) {
            return Some(v);
        }
        let (bound, help) = if zero_ok {
            (
                "≥ 0",
                "a spring's stiffness is N·m/rad (N/m on a prismatic joint), 0 or more",
            )
        } else {
            (
                "> 0",
                "a tendon's stiffness is N/m; leave it out for an inextensible tendon",
            )
        };
        self.push(
            Diagnostic::new(
                codes::BAD_STIFFNESS,
                format!("{what}: `stiffness` is {}; it must be {bound}", v.value),
            )
            .at(v.span)
            .with_label(format!("not {bound}"))
            .help(help),
        );
        None
    }

    /// An optional number that must be finite and > 0 (T003 otherwise), of
    /// `a`, the attribute `attr` found already.
    pub fn positive_of<W: Display + ?Sized>(
        &mut self,
        a: Option<Attr<'_>>,
        attr: &str,
        what: &W,
    ) -> Num {
        let v = self.num_of(a, attr, what, codes::TENDON_BAD_ATTRIBUTE)?;
        if v.value > 0.0 {
            return Some(v);
        }
        self.push(
            Diagnostic::new(
                codes::TENDON_BAD_ATTRIBUTE,
                format!("{what}: `{attr}` is {}; it must be > 0", v.value),
            )
            .at(v.span)
            .with_label("not > 0"),
        );
        None
    }
}

/// The value of attribute `a` with its span.
pub fn str_of(a: Option<Attr<'_>>) -> Option<Spanned<String>> {
    a.map(|a| Spanned::new(a.value().to_string(), a.value_span()))
}

/// The value of attribute `a` with its span, as a [`Name`] (no allocation
/// for a value of up to 22 bytes).
pub fn name_of(a: Option<Attr<'_>>) -> Option<Spanned<Name>> {
    a.map(|a| Spanned::new(Name::from(a.value()), a.value_span()))
}
