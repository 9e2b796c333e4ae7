//! `<xacro:macro>` definitions and calls (`grab_macro`,
//! `handle_macro_call`, `resolve_macro`).

use super::dom::{Id, Str};
use super::error::XResult;
use super::params::parse_macro_arg;
use super::table::{self, Entry, TableRef, eval_in, new_table, set_item};
use super::{Chain, Expander, MEntry, MTableRef, Macro, codes, new_mtable};
use crate::diag::Limit;
use foldhash::HashMap;
use std::rc::Rc;

impl Expander<'_> {
    pub(super) fn grab_macro(&mut self, elt: Id, macros: &MTableRef) -> XResult<()> {
        self.remove_previous_comments(elt);
        let [mut name] = self.check_attrs(elt, ["name"], ["params"])?;
        let params = self.dom.attr(elt, "params").unwrap_or("").to_string();
        if name == "call" {
            return Err(self.err(elt, "Invalid use of macro name 'call'"));
        }
        if name.contains('.') {
            return Err(self.err(
                elt,
                format!("macro names must not contain '.' (reserved for namespaces): {name}"),
            ));
        }
        if let Some(stripped) = name.strip_prefix("xacro:") {
            self.warn_at(
                codes::XACRO_WARNING,
                elt,
                format!("macro names must not contain prefix 'xacro:': {name}"),
            );
            name = stripped.to_string();
        }
        let mut list = Vec::new();
        let mut defaults = HashMap::default();
        let mut rest = params.as_str();
        while !rest.is_empty() {
            let ((p, value), r) = parse_macro_arg(rest);
            if p.is_empty() {
                break;
            }
            if let Some(v) = value {
                defaults.insert(p.clone(), v);
            }
            list.push(Rc::from(p));
            rest = r;
        }
        let m = Macro {
            name: name.clone(),
            body: elt,
            params: list,
            defaults,
            def_span: self.dom.span(elt),
        };
        macros
            .borrow_mut()
            .map
            .insert(name, MEntry::Macro(Rc::new(m)));
        self.dom.detach(elt);
        Ok(())
    }

    fn resolve_macro(
        &self,
        fullname: &str,
        macros: &MTableRef,
        symbols: &TableRef,
    ) -> Option<(MTableRef, TableRef, Rc<Macro>)> {
        if let Some(MEntry::Macro(m)) = super::mget(macros, fullname) {
            return Some((macros.clone(), symbols.clone(), m));
        }
        let mut parts: Vec<&str> = fullname.split('.').collect();
        let name = parts.pop()?;
        if parts.is_empty() {
            return None;
        }
        let (mut ms, mut ss) = (macros.clone(), symbols.clone());
        for ns in parts {
            let MEntry::Ns(m2) = super::mget(&ms, ns)? else {
                return None;
            };
            let Some(Entry::Ns(s2)) = table::get_entry(&ss, ns) else {
                return None;
            };
            ms = m2;
            ss = s2;
        }
        match super::mget(&ms, name)? {
            MEntry::Macro(m) => Some((ms, ss, m)),
            MEntry::Ns(_) => None,
        }
    }

    pub(super) fn handle_macro_call(
        &mut self,
        node: Id,
        macros: &MTableRef,
        symbols: &TableRef,
    ) -> XResult<()> {
        let mut tag = self.dom.tag(node).unwrap_or("").to_string();
        if tag == "xacro:call" {
            let [name] = self.reqd_attrs(node, ["macro"])?;
            if name.is_empty() {
                return Err(self.err(node, "xacro:call is missing the 'macro' attribute"));
            }
            let name = self.eval_attr_str(node, "macro", name, symbols)?;
            self.dom.remove_attr(node, "macro");
            tag = format!("xacro:{name}");
            self.dom.rename(node, &tag);
        }
        let name = tag.get(6..).unwrap_or("");
        let Some((scoped_macros, scoped_symbols, m)) = self.resolve_macro(name, macros, symbols)
        else {
            return Err(self.err(node, format!("unknown macro name: {tag}")));
        };
        let call_span = self.dom.span(node);
        let parent_chain = self.dom.chain(node);
        self.chains.push(Chain {
            parent: parent_chain,
            macro_name: m.name.clone(),
            def_span: m.def_span,
            call_span,
        });
        let chain = u32::try_from(self.chains.len() - 1).unwrap_or(u32::MAX);
        if self.macrostack.len() >= self.opts.max_macro_depth {
            return Err(self.limit(
                node,
                Limit::MaxMacroDepth,
                format!(
                    "macro calls nested deeper than {} (runaway recursion in macro `{}`?)",
                    self.opts.max_macro_depth, m.name
                ),
            ));
        }
        self.macrostack.push((m.clone(), call_span));
        let r = self.expand_call(
            node,
            &m,
            chain,
            (macros, symbols),
            (&scoped_macros, &scoped_symbols),
        );
        self.macrostack.pop();
        r
    }

    fn expand_call(
        &mut self,
        node: Id,
        m: &Rc<Macro>,
        chain: u32,
        (macros, symbols): (&MTableRef, &TableRef),
        (scoped_macros, scoped_symbols): (&MTableRef, &TableRef),
    ) -> XResult<()> {
        let body = self.dom.clone_deep(m.body, Some(chain));
        let local = new_table(Some(scoped_symbols.clone()), false);
        let local_macros = new_mtable(Some(scoped_macros.clone()));
        let mut params = m.params.clone();
        for a in self.dom.attrs(node).to_vec() {
            let (name, value) = (self.dom.s(a.name), self.dom.s(a.value));
            let Some(pos) = params.iter().position(|p| **p == *name) else {
                return Err(self.err(node, format!("Invalid parameter \"{name}\"")));
            };
            let key = params.remove(pos);
            let v = eval_in(value, symbols, &self.sh).map_err(|e| self.eval_error(e, a.span))?;
            set_item(&local, key, Entry::Val(v), false, &self.sh);
            self.dom
                .set_attr_named(node, a.name, Str::default(), a.span);
        }
        self.eval_all(node, macros, symbols)?;
        let mut block = self.dom.first_child_element(node);
        for p in params.clone() {
            if p.starts_with('*') {
                let Some(b) = block else {
                    return Err(self.err(node, "Not enough blocks"));
                };
                params.retain(|q| *q != p);
                set_item(&local, p.clone(), Entry::Block(b), true, &self.sh);
                block = self.dom.next_sibling_element(b);
            }
        }
        if let Some(b) = block {
            let t = self.dom.tag(b).unwrap_or("").to_string();
            return Err(self.err(b, format!("Unused block \"{t}\"")));
        }
        for p in params.clone() {
            if p.starts_with('*') {
                continue;
            }
            let Some((fwd, default)) = m.defaults.get(&*p) else {
                continue;
            };
            if fwd.is_none() && default.is_none() {
                continue;
            }
            let v = self.eval_default_arg(node, fwd.as_deref(), default.as_deref(), symbols)?;
            set_item(&local, p.clone(), Entry::Val(v), false, &self.sh);
            params.retain(|q| *q != p);
        }
        if !params.is_empty() {
            return Err(self.err(node, format!("Undefined parameters [{}]", params.join(","))));
        }
        self.eval_all(body, &local_macros, &local)?;
        self.remove_previous_comments(node);
        if let Some(p) = self.dom.parent(node) {
            // (a copy only when there is a namespace to import)
            if self
                .dom
                .attrs(body)
                .iter()
                .any(|a| self.dom.s(a.name).starts_with("xmlns:"))
            {
                let attrs = self.dom.attrs(body).to_vec();
                self.import_xml_namespaces(p, &attrs);
            }
        }
        self.dom.replace_node(node, &[body], true);
        Ok(())
    }

    fn eval_default_arg(
        &self,
        node: Id,
        forward: Option<&str>,
        default: Option<&str>,
        symbols: &TableRef,
    ) -> XResult<crate::xacro::eval::Value> {
        let span = self.dom.span(node);
        if let Some(f) = forward {
            let found = table::get(symbols, f, &self.sh)
                .map_err(|e| self.eval_error(e, span))?
                .or_else(|| crate::xacro::eval::builtins::xacro_global(f));
            match found {
                Some(v) => return Ok(v),
                None if default.is_none() => {
                    return Err(self.err(node, format!("Undefined property to forward: {f}")));
                }
                None => {}
            }
        }
        eval_in(default.unwrap_or(""), symbols, &self.sh).map_err(|e| self.eval_error(e, span))
    }
}
