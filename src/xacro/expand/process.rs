//! The in-order single pass: a port of the reference's `eval_all` and
//! the handlers it dispatches to.

use super::dom::{DKind, Id, is_blank};
use super::error::{XError, XResult};
use super::table::{self, Entry, TableRef, eval_in, eval_in_into};
use super::{Expander, MTableRef, codes};
use crate::diag::Limit;
use crate::xacro::eval::{EvalError, Value, get_boolean_text, get_boolean_value, py_str};
use std::borrow::Cow;

/// What an element is to the pass, by its tag.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Tag {
    InsertBlock,
    Include,
    Property,
    Macro,
    Arg,
    Element,
    Attribute,
    If,
    Unless,
    /// `xacro:call`, or any other `xacro:` name: a macro call.
    Call,
    /// Not a `xacro:` element.
    Plain,
}

impl Tag {
    fn of(tag: &str) -> Tag {
        match tag {
            "xacro:insert_block" => Tag::InsertBlock,
            "xacro:include" => Tag::Include,
            "xacro:property" => Tag::Property,
            "xacro:macro" => Tag::Macro,
            "xacro:arg" => Tag::Arg,
            "xacro:element" => Tag::Element,
            "xacro:attribute" => Tag::Attribute,
            "xacro:if" => Tag::If,
            "xacro:unless" => Tag::Unless,
            t if t.starts_with("xacro:") => Tag::Call,
            _ => Tag::Plain,
        }
    }
}

impl Expander<'_> {
    /// `eval_all(node, macros, symbols)`.
    pub(super) fn eval_all(
        &mut self,
        node: Id,
        macros: &MTableRef,
        symbols: &TableRef,
    ) -> XResult<()> {
        self.depth += 1;
        if self.depth > self.opts.max_depth {
            return Err(self.limit(
                node,
                Limit::ExpandDepth,
                format!(
                    "expansion nested deeper than {} levels (macro recursion?)",
                    self.opts.max_depth
                ),
            ));
        }
        let r = self.eval_all_inner(node, macros, symbols);
        self.depth -= 1;
        r
    }

    fn eval_all_inner(&mut self, node: Id, macros: &MTableRef, symbols: &TableRef) -> XResult<()> {
        self.eval_attrs(node, symbols)?;
        self.dom.remove_attr(node, "xmlns:xacro");
        let mut cur = self.dom.first_child(node);
        let mut eval_comments = false;
        while let Some(n) = cur {
            self.check_size(n)?;
            let next = self.dom.next_sibling(n);
            match self.dom.kind(n).copied() {
                Some(DKind::Element { name, .. }) => {
                    let tag = Tag::of(self.dom.s(name));
                    eval_comments = false;
                    let again = self.element(n, tag, macros, symbols)?;
                    self.flush_messages(Some(n));
                    if again {
                        continue; // xacro:element: re-process the renamed node
                    }
                }
                Some(DKind::Text(t)) if has_dollar(self.dom.s(t)) => {
                    let mut buf = std::mem::take(&mut self.buf);
                    buf.clear();
                    let r = eval_in_into(self.dom.s(t), symbols, &self.sh, &mut buf)
                        .map_err(|e| self.eval_error(e, self.dom.span(n)));
                    if r.is_ok() {
                        if !is_blank(&buf) {
                            eval_comments = false;
                        }
                        let v = self.dom.make(&buf);
                        if let Some(DKind::Text(d)) = self.dom.kind_mut(n) {
                            *d = v;
                        }
                    }
                    self.buf = buf;
                    r?;
                }
                // No `$`: evaluating gives the text back.
                Some(DKind::Text(t)) if !is_blank(self.dom.s(t)) => eval_comments = false,
                Some(DKind::Text(_)) => {}
                Some(DKind::Comment(c)) => {
                    let text = self.dom.s(c);
                    if text.contains("xacro:eval-comments") {
                        eval_comments = !text.contains("xacro:eval-comments:off");
                        self.dom.detach(n);
                    } else if eval_comments {
                        let v = self.eval_str(text, symbols, n)?;
                        if v.contains("--") || v.ends_with('-') {
                            return Err(self.err(
                                n,
                                format!(
                                    "'--' is not allowed in a comment node, nor a '-' at its end: {}",
                                    crate::xacro::eval::py_repr(&Value::str(&v))
                                ),
                            ));
                        }
                        let v = self.dom.make(&v);
                        if let Some(DKind::Comment(d)) = self.dom.kind_mut(n) {
                            *d = v;
                        }
                    }
                }
                _ => {}
            }
            cur = next;
        }
        Ok(())
    }

    fn eval_attrs(&mut self, node: Id, symbols: &TableRef) -> XResult<()> {
        let mut i = 0;
        while let Some(&a) = self.dom.attrs(node).get(i) {
            if self.dom.s(a.name).starts_with("xacro:") {
                self.dom.remove_attr_at(node, i);
                continue;
            }
            if has_dollar(self.dom.s(a.value)) {
                let mut buf = std::mem::take(&mut self.buf);
                buf.clear();
                let r = eval_in_into(self.dom.s(a.value), symbols, &self.sh, &mut buf)
                    .map_err(|e| self.eval_error(e, a.span));
                if r.is_ok() {
                    self.dom.set_attr_at(node, i, &buf);
                }
                self.buf = buf;
                r?;
            }
            // Without `$` the value evaluates to itself.
            i += 1;
        }
        Ok(())
    }

    /// Evaluate text to its `str()`.
    pub(super) fn eval_str(&self, text: &str, symbols: &TableRef, at: Id) -> XResult<String> {
        eval_in(text, symbols, &self.sh)
            .map(|v| py_str(&v))
            .map_err(|e| self.eval_error(e, self.dom.span(at)))
    }

    /// Evaluate an attribute of `node` (typed).
    pub(super) fn eval_attr(
        &self,
        node: Id,
        name: &str,
        text: &str,
        symbols: &TableRef,
    ) -> XResult<Value> {
        eval_in(text, symbols, &self.sh)
            .map_err(|e| self.eval_error(e, self.dom.attr_span(node, name)))
    }

    /// `str()` of attribute `name`'s text `text`: the text itself, not
    /// copied, when it has no `$`.
    pub(super) fn eval_attr_str(
        &self,
        node: Id,
        name: &str,
        text: String,
        symbols: &TableRef,
    ) -> XResult<String> {
        let made = match table::str_in(&text, symbols, &self.sh) {
            Ok(Cow::Borrowed(_)) => None,
            Ok(Cow::Owned(s)) => Some(s),
            Err(e) => return Err(self.eval_error(e, self.dom.attr_span(node, name))),
        };
        Ok(made.unwrap_or(text))
    }

    /// A condition attribute (`value` of `xacro:if`, `remove` of a
    /// property, …) as xacro's `get_boolean_value` reads it. `raw` is the
    /// attribute as written (`None` when absent), which errors quote.
    pub(super) fn bool_attr(
        &self,
        elt: Id,
        attr: &str,
        text: &str,
        raw: Option<&str>,
        table: &TableRef,
    ) -> XResult<bool> {
        // (what the reference reports: the raw text, or `str(None)`)
        let cond = raw.unwrap_or("None");
        let b = if text.contains('$') {
            let v = self.eval_attr(elt, attr, text, table)?;
            get_boolean_value(&v, cond)
        } else {
            get_boolean_text(text, cond) // (the text is its own value)
        };
        b.map_err(|e| self.eval_error(e, self.dom.attr_span(elt, attr)))
    }

    /// Returns `true` when the node must be processed again.
    fn element(
        &mut self,
        n: Id,
        tag: Tag,
        macros: &MTableRef,
        symbols: &TableRef,
    ) -> XResult<bool> {
        match tag {
            Tag::InsertBlock => self.insert_block(n, macros, symbols)?,
            Tag::Include => self.process_include(n, macros, symbols)?,
            Tag::Property => self.grab_property(n, symbols)?,
            Tag::Macro => self.grab_macro(n, macros)?,
            Tag::Arg => self.xacro_arg(n, symbols)?,
            Tag::Element => {
                let [raw] = self.reqd_attrs(n, ["xacro:name"])?;
                let v = self.eval_attr(n, "xacro:name", &raw, symbols)?;
                if !v.truthy() {
                    return Err(self.err(n, "xacro:element: empty name"));
                }
                let name = py_str(&v);
                self.check_name(n, "xacro:element", "element", &name)?;
                self.dom.remove_attr(n, "xacro:name");
                self.dom.rename(n, &name);
                return Ok(true);
            }
            Tag::Attribute => {
                let [name, value] = self.reqd_attrs(n, ["name", "value"])?;
                let name = self.eval_attr(n, "name", &name, symbols)?;
                let value = self.eval_attr(n, "value", &value, symbols)?;
                if !name.truthy() {
                    return Err(self.err(n, "xacro:attribute: empty name"));
                }
                let value = match &value {
                    Value::Str(s) => s.to_string(),
                    // minidom writes a falsy non-string as nothing and
                    // crashes on a truthy one (`'int' object has no attribute 'replace'`)
                    v if !v.truthy() => String::new(),
                    v => {
                        return Err(self.err(
                            n,
                            format!(
                                "xacro:attribute value must be a string, not {} `{}` (the reference xacro crashes writing it); write it as text, e.g. value=\"${{str(...)}}\"",
                                v.type_name(),
                                py_str(v)
                            ),
                        ));
                    }
                };
                let name = py_str(&name);
                self.check_name(n, "xacro:attribute", "attribute", &name)?;
                if let Some(p) = self.dom.parent(n) {
                    let span = self.dom.span(n);
                    let value = self.dom.make(&value);
                    self.dom.set_attr(p, &name, value, span);
                }
                self.dom.detach(n);
            }
            Tag::If | Tag::Unless => {
                self.remove_previous_comments(n);
                let [cond] = self.check_attrs(n, ["value"], [])?;
                let mut keep = self.bool_attr(n, "value", &cond, Some(&cond), symbols)?;
                if tag == Tag::Unless {
                    keep = !keep;
                }
                if keep {
                    self.eval_all(n, macros, symbols)?;
                    self.dom.replace_node(n, &[n], true);
                } else {
                    self.dom.detach(n);
                }
            }
            Tag::Call => self.handle_macro_call(n, macros, symbols)?,
            Tag::Plain => self.eval_all(n, macros, symbols)?,
        }
        Ok(false)
    }

    fn insert_block(&mut self, n: Id, macros: &MTableRef, symbols: &TableRef) -> XResult<()> {
        let [name] = self.check_attrs(n, ["name"], [])?;
        let (block, content_only) = match table::get_entry(symbols, &format!("**{name}")) {
            Some(Entry::Block(b)) => (b, true),
            _ => match table::get_entry(symbols, &format!("*{name}")) {
                Some(Entry::Block(b)) => (b, false),
                _ => {
                    let e = self.err(n, format!("Undefined block \"{name}\""));
                    return Err(e);
                }
            },
        };
        let copy = self.dom.clone_deep(block, None);
        self.eval_all(copy, macros, symbols)?;
        self.dom.replace_node(n, &[copy], content_only);
        Ok(())
    }

    fn xacro_arg(&mut self, n: Id, symbols: &TableRef) -> XResult<()> {
        let [name, default] = self.check_attrs(n, ["name", "default"], [])?;
        self.declared_args.push((name.clone(), self.dom.span(n)));
        if !self.sh.args.borrow().contains_key(&name) {
            let v = self.eval_attr(n, "default", &default, symbols)?;
            self.sh.args.borrow_mut().insert(name, py_str(&v));
        }
        self.remove_previous_comments(n);
        self.dom.detach(n);
        Ok(())
    }

    /// xacro's `remove_previous_comments`.
    pub(super) fn remove_previous_comments(&mut self, node: Id) {
        let next = self.dom.next_sibling(node);
        let mut prev = self.dom.prev_sibling(node);
        while let Some(p) = prev {
            let mut q = Some(p);
            if let Some(&DKind::Text(t)) = self.dom.kind(p) {
                let t = self.dom.s(t);
                if !t.is_empty() && is_blank(t) && t.matches('\n').count() <= 1 {
                    q = self.dom.prev_sibling(p);
                }
            }
            match q {
                Some(c) if matches!(self.dom.kind(c), Some(DKind::Comment(_))) => {
                    prev = self.dom.prev_sibling(c);
                    self.dom.detach(c);
                }
                _ => {
                    if let Some(nx) = next {
                        let s = self.singleton();
                        if s != nx {
                            self.dom.insert_before(s, nx);
                        }
                    }
                    return;
                }
            }
        }
    }

    /// A generated element or attribute name must be an XML Name, or the
    /// output would not parse (the reference writes it as it is).
    fn check_name(&self, n: Id, tag: &str, what: &str, name: &str) -> XResult<()> {
        if crate::xml::is_name(name) {
            return Ok(());
        }
        Err(self.err(
            n,
            format!(
                "{tag}: {} is not a valid XML {what} name",
                crate::xacro::eval::py_repr(&Value::str(name))
            ),
        ))
    }

    /// Required attributes (`reqd_attrs`): missing ones are errors.
    pub(super) fn reqd_attrs<const N: usize>(
        &self,
        n: Id,
        names: [&str; N],
    ) -> XResult<[String; N]> {
        let mut out: [String; N] = std::array::from_fn(|_| String::new());
        for (slot, name) in out.iter_mut().zip(names) {
            match self.dom.attr(n, name) {
                Some(v) => *slot = v.to_string(),
                None => {
                    let tag = self.dom.tag(n).unwrap_or("");
                    return Err(self.err(n, format!("{tag}: missing attribute '{name}'")));
                }
            }
        }
        Ok(out)
    }

    /// `check_attrs`: required ones, plus a warning for unknown attributes.
    pub(super) fn check_attrs<const N: usize, const M: usize>(
        &mut self,
        n: Id,
        required: [&str; N],
        optional: [&str; M],
    ) -> XResult<[String; N]> {
        let out = self.reqd_attrs(n, required)?;
        let extra: Vec<String> = self
            .dom
            .attrs(n)
            .iter()
            .map(|a| self.dom.s(a.name))
            .filter(|a| !required.contains(a) && !optional.contains(a) && !a.starts_with("xmlns:"))
            .map(str::to_string)
            .collect();
        if !extra.is_empty() {
            let tag = self.dom.tag(n).unwrap_or("").to_string();
            self.warn_at(
                codes::XACRO_WARNING,
                n,
                format!("{tag}: unknown attribute(s): {}", extra.join(", ")),
            );
        }
        Ok(out)
    }

    /// An error for an evaluation failure at `span`.
    pub(super) fn eval_error(&self, e: EvalError, span: crate::source::Span) -> Box<XError> {
        let mut x = XError::new(codes::XACRO_ERROR, e.message.clone(), Some(span));
        x.notes.extend(e.context.iter().cloned());
        x.notes.extend(self.location_notes());
        if e.kind == crate::xacro::eval::ErrorKind::Limit {
            x.code = codes::RESOURCE_LIMIT;
            x.help = e.limit.map(Limit::help);
        }
        x
    }
}

/// Whether `s` holds a `$` (could hold `${…}` or `$(…)`): asked of every
/// text and attribute value. Most are short (indentation, numbers,
/// names), for which a byte loop beats starting a vector search; the
/// `memchr` crate's beats core's `str::contains` on long ones.
fn has_dollar(s: &str) -> bool {
    if s.len() < 32 {
        s.bytes().any(|b| b == b'$')
    } else {
        memchr::memchr(b'$', s.as_bytes()).is_some()
    }
}
