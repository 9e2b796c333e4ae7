//! Reading attribute values: strings, numbers and vectors, with spans and
//! diagnostics for what is missing or malformed.

use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::model::{Num, Pose, Spanned};
use crate::source::Span;
use crate::xml::{Attr, Document, Element, NodeId};
use std::fmt::Display;

/// A child element found by one walk of its parent's children.
pub type Found<'d> = Option<(NodeId, Element<'d>)>;

/// Collects diagnostics while reading one document.
pub struct Ctx<'d> {
    pub doc: &'d Document,
    pub diags: Vec<Diagnostic>,
    /// A link's `<visual>`s (`true`) and `<collision>`s in document order,
    /// found in one walk; kept between links so it is allocated once.
    pub parts: Vec<(bool, NodeId)>,
}

impl<'d> Ctx<'d> {
    pub fn new(doc: &'d Document) -> Ctx<'d> {
        Ctx::with(doc, Vec::new(), Vec::new())
    }

    /// A context that goes on with the findings and the list of parts of
    /// an earlier one (the reader of one child of the root at a time).
    pub fn with(doc: &'d Document, diags: Vec<Diagnostic>, parts: Vec<(bool, NodeId)>) -> Ctx<'d> {
        Ctx { doc, diags, parts }
    }

    /// The first child element of each of `names` (no namespace), found
    /// in one walk of the children instead of one walk per name.
    pub fn first_children<const N: usize>(
        &self,
        parent: NodeId,
        names: [&str; N],
    ) -> [Found<'d>; N] {
        let mut found = [None; N];
        for (id, e) in self.doc.child_elements(parent) {
            if e.ns().is_some() {
                continue;
            }
            let name = e.name();
            if let Some(slot) = names
                .iter()
                .position(|&n| n == name)
                .and_then(|i| found.get_mut(i))
                && slot.is_none()
            {
                *slot = Some((id, e));
            }
        }
        found
    }

    /// The later siblings of `first` named `local` (no namespace).
    pub fn later_siblings(
        &self,
        first: NodeId,
        local: &'static str,
    ) -> impl Iterator<Item = (NodeId, Element<'d>)> + use<'d> {
        let doc = self.doc;
        std::iter::successors(doc.next_sibling(first), move |&n| doc.next_sibling(n))
            .filter_map(move |n| doc.element(n).map(|e| (n, e)))
            .filter(move |(_, e)| e.ns().is_none() && e.name() == local)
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

    /// A required string attribute; reports U007 when missing. (`what`
    /// is only written out when it is missing, so callers pass a
    /// [`Display`] that formats lazily, not a `String` per element.)
    pub fn req_str(
        &mut self,
        el: Element<'_>,
        name: &str,
        what: impl Display,
    ) -> Option<Spanned<String>> {
        let v = self.str(el, name);
        if v.is_none() {
            self.missing(el, format_args!("attribute `{name}`"), what);
        }
        v
    }

    /// Reports a missing attribute or child element (U007).
    pub fn missing(&mut self, el: Element<'_>, item: impl Display, what: impl Display) {
        self.push(
            Diagnostic::new(codes::MISSING_ATTRIBUTE, format!("{what} has no {item}"))
                .at(el.start_tag())
                .with_label(format!("{item} required here")),
        );
    }

    /// A finite number attribute; reports U025 when malformed.
    pub fn num(&mut self, el: Element<'_>, name: &str) -> Num {
        let a = el.attr(name)?;
        self.num_of(a, name)
    }

    fn num_of(&mut self, a: Attr<'_>, name: &str) -> Num {
        match parse_number(a.value()) {
            Ok(v) => Some(Spanned::new(v, a.value_span())),
            Err(why) => {
                self.bad_number(a.value_span(), name, a.value(), why);
                None
            }
        }
    }

    /// A required number attribute (looked up once).
    pub fn req_num(&mut self, el: Element<'_>, name: &str, what: impl Display) -> Num {
        let Some(a) = el.attr(name) else {
            self.missing(el, format_args!("attribute `{name}`"), what);
            return None;
        };
        self.num_of(a, name)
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

    /// The pose an `<origin>` element holds (found by the caller), identity
    /// when there is none.
    pub fn origin_of(&mut self, el: Option<Element<'_>>) -> Pose {
        let Some(el) = el else {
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
    ) -> impl Iterator<Item = (NodeId, Element<'d>)> + use<'d> {
        // Borrows the document, not the context, so the caller may push
        // diagnostics while iterating.
        let doc = self.doc;
        doc.child_elements(parent)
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

/// "a <name>", written only when a diagnostic needs it.
#[derive(Clone, Copy)]
pub struct AnElement<'a>(pub &'a str);

impl Display for AnElement<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "a <{}>", self.0)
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
    // The plain decimal of the common case has no whitespace to trim (and
    // one with whitespace is not plain: it is read again trimmed).
    if let Some(v) = plain_decimal(s.as_bytes()) {
        return Ok(v);
    }
    let t = s.trim();
    if let Some(v) = plain_decimal(t.as_bytes()) {
        return Ok(v);
    }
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
    // Split once, keeping the first N parts; the count is checked before
    // any part is parsed, as before.
    let mut parts = [""; N];
    let mut found = 0;
    let mut put = |p| {
        if let Some(slot) = parts.get_mut(found) {
            *slot = p;
        }
        found += 1;
    };
    if s.is_ascii() {
        // What `split_whitespace` splits ASCII text at, a byte at a time
        // instead of a decoded character at a time (that was a third of
        // reading a vector).
        let b = s.as_bytes();
        let blank = |i: usize| {
            b.get(i)
                .is_some_and(|c| matches!(c, b' ' | b'\t' | b'\n' | b'\x0B' | b'\x0C' | b'\r'))
        };
        let mut i = 0;
        while i < b.len() {
            while blank(i) {
                i += 1;
            }
            let start = i;
            while i < b.len() && !blank(i) {
                i += 1;
            }
            if i > start {
                put(s.get(start..i).unwrap_or(""));
            }
        }
    } else {
        s.split_whitespace().for_each(put);
    }
    if found != N {
        return Err(format!("expected {N} numbers, found {found}"));
    }
    let mut out = [0.0; N];
    for (o, p) in out.iter_mut().zip(parts) {
        *o = parse_number(p)?;
    }
    Ok(out)
}

/// Powers of ten a double holds exactly.
const EXACT_POW10: [f64; 23] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16,
    1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
];

/// The common case of [`parse_number`] without the general parser: an
/// optional sign, digits with at most one `.`, an optional exponent of at
/// most three digits, a mantissa of at most 2^53 and a power of ten within
/// ±22. The mantissa and the power of ten are then exact doubles, so the
/// one multiplication or division is correctly rounded: the same double
/// `str::parse` gives (its own fast path, Clinger's). `None` for anything
/// else, which the general path reads.
fn plain_decimal(b: &[u8]) -> Option<f64> {
    let (neg, rest) = match b.split_first() {
        Some((b'-', rest)) => (true, rest),
        Some((b'+', rest)) => (false, rest),
        _ => (false, b),
    };
    if rest.is_empty() || rest.len() > 26 {
        return None;
    }
    let mut m: u64 = 0;
    let mut n_digits = 0usize;
    let mut frac: Option<i32> = None;
    let mut i = 0;
    while let Some(&c) = rest.get(i) {
        match c {
            b'0'..=b'9' => {
                // Wraps only past 19 digits, which are refused below.
                m = m.wrapping_mul(10).wrapping_add(u64::from(c - b'0'));
                n_digits += 1;
                if let Some(f) = frac.as_mut() {
                    *f += 1;
                }
            }
            b'.' if frac.is_none() => frac = Some(0),
            b'e' | b'E' => break,
            _ => return None,
        }
        i += 1;
    }
    if n_digits == 0 || n_digits > 19 || m > (1u64 << 53) {
        return None;
    }
    let mut exp: i32 = 0;
    if let Some(tail) = rest.get(i + 1..) {
        // An exponent: a sign, then one to three digits and nothing else.
        let (eneg, edigits) = match tail.split_first() {
            Some((b'-', r)) => (true, r),
            Some((b'+', r)) => (false, r),
            _ => (false, tail),
        };
        if edigits.is_empty() || edigits.len() > 3 {
            return None;
        }
        for &c in edigits {
            if !c.is_ascii_digit() {
                return None;
            }
            exp = exp * 10 + i32::from(c - b'0');
        }
        if eneg {
            exp = -exp;
        }
    }
    let p = exp - frac.unwrap_or(0);
    let scale = EXACT_POW10
        .get(usize::try_from(p.unsigned_abs()).ok()?)
        .copied()?;
    #[allow(clippy::cast_precision_loss, reason = "m <= 2^53 is exact as a double")]
    let m = m as f64;
    let v = if p < 0 { m / scale } else { m * scale };
    Some(if neg { -v } else { v })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The ASCII splitter of `parse_vec` splits where `split_whitespace`
    /// does: every ASCII byte between, before and after the numbers.
    #[test]
    fn vectors_split_as_split_whitespace() {
        for b in 0u8..128 {
            let c = char::from(b);
            for s in [
                format!("1{c}2 3"),
                format!("{c}1 2 3{c}"),
                format!("1 {c}{c}2 3"),
                format!("1 2{c}"),
            ] {
                let words: Vec<&str> = s.split_whitespace().collect();
                let want = if words.len() == 3 {
                    words
                        .iter()
                        .map(|w| parse_number(w))
                        .collect::<Result<Vec<_>, _>>()
                } else {
                    Err(format!("expected 3 numbers, found {}", words.len()))
                };
                assert_eq!(parse_vec::<3>(&s).map(Vec::from), want, "{s:?}");
            }
        }
        assert_eq!(parse_vec::<2>("1\u{a0}2").unwrap(), [1.0, 2.0]);
    }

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
        assert_eq!(
            parse_vec::<3>("1 x 2 3").unwrap_err(),
            "expected 3 numbers, found 4"
        );
    }

    /// Decimals the fast path must read as `str::parse` does, or leave to it.
    const EDGE_CASES: &[&str] = &[
        "0",
        "-0",
        "+0",
        "0.0",
        "-0.0",
        ".5",
        "5.",
        "-.5",
        "+.5",
        "1.233",
        "8.000",
        "0.050",
        "2.9",
        "-2.9",
        "40",
        "0.1",
        "0.2",
        "0.3",
        "123456789012345",
        "9007199254740992",
        "9007199254740993",
        "0.0000000000000000000001",
        "0.00000000000000000000001",
        "1234567890123456789",
        "12345678901234567890",
        "00000000000000000001",
        "3.14159265358979",
        "-1.5707963267948966",
        ".",
        "-",
        "+",
        "",
        "1..2",
        "1.2.3",
        "--1",
        "+-1",
        "1e3",
        "1-",
        " 1",
        "1 ",
        "1.233e-3",
        "8.000e-4",
        "1e22",
        "1e23",
        "1e-22",
        "1e-23",
        "5e+3",
        "5E3",
        ".5e1",
        "5.e1",
        "1e",
        "1e+",
        "1e-",
        "e5",
        ".e5",
        "1e1.5",
        "1e0003",
        "9007199254740992e-22",
        "123.456e-5",
        "-0e5",
        "1.5e-300",
    ];

    /// 20,000 pseudo-random decimals: 1–20 digits, a dot anywhere or
    /// none, a sign and an exponent in -15..15 half the time.
    fn generated_cases() -> Vec<String> {
        let mut cases = Vec::new();
        let mut x: u64 = 0x9E37_79B9_7F4A_7C15;
        for _ in 0..20_000 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let digits = (x % 20) as usize + 1;
            let mut s = String::new();
            if x & (1 << 40) != 0 {
                s.push('-');
            }
            let dot = (x >> 20) as usize % (digits + 2);
            let mut y = x;
            for i in 0..digits {
                if i == dot {
                    s.push('.');
                }
                s.push(char::from(b'0' + (y % 10) as u8));
                y = (y / 10) ^ (y << 7);
            }
            if x & (1 << 41) != 0 {
                s.push_str(&format!("e{}", (x >> 50) as i64 % 30 - 15));
            }
            cases.push(s);
        }
        cases
    }

    /// The fast path gives what the general parser gives, bit for bit,
    /// and leaves everything else to it.
    #[test]
    fn plain_decimals_match_the_general_parser() {
        let mut cases = generated_cases();
        cases.extend(EDGE_CASES.iter().map(|s| s.to_string()));
        for c in &cases {
            if let Some(v) = plain_decimal(c.as_bytes()) {
                let w: f64 = c.parse().unwrap();
                assert_eq!(v.to_bits(), w.to_bits(), "{c}");
            }
        }
        for c in [
            ".",
            "-",
            "",
            "1..2",
            "--1",
            "1e",
            "e5",
            "1e1.5",
            "1e23",
            "12345678901234567890",
        ] {
            assert!(plain_decimal(c.as_bytes()).is_none(), "{c}");
        }
        assert!(plain_decimal(b"1234567890123456789").is_none()); // > 2^53
    }
}
