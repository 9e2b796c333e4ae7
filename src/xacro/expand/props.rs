//! `<xacro:property>` (the reference's `grab_property`).

use super::dom::Id;
use super::error::XResult;
use super::table::{self, Entry, TableRef, set_item};
use super::{Expander, codes};

/// Python keywords that cannot be names (`ast.parse` rejects them).
const KEYWORDS: [&str; 35] = [
    "False", "None", "True", "and", "as", "assert", "async", "await", "break", "class", "continue",
    "def", "del", "elif", "else", "except", "finally", "for", "from", "global", "if", "import",
    "in", "is", "lambda", "nonlocal", "not", "or", "pass", "raise", "return", "try", "while",
    "with", "yield",
];

/// xacro's `is_valid_name`: a Python identifier that is not a keyword.
pub fn is_valid_name(name: &str) -> bool {
    let mut chars = name.chars();
    let Some(first) = chars.next() else {
        return false;
    };
    (first == '_' || first.is_alphabetic())
        && chars.all(|c| c == '_' || c.is_alphanumeric())
        && !KEYWORDS.contains(&name)
}

impl Expander<'_> {
    pub(super) fn grab_property(&mut self, elt: Id, table: &TableRef) -> XResult<()> {
        self.remove_previous_comments(elt);
        let [name] = self.check_attrs(
            elt,
            ["name"],
            ["value", "default", "remove", "scope", "lazy_eval"],
        )?;
        let opt = |k: &str| self.dom.attr(elt, k).map(str::to_string);
        let (value, default, remove, scope, lazy) = (
            opt("value"),
            opt("default"),
            opt("remove"),
            opt("scope"),
            opt("lazy_eval"),
        );
        let name = self.eval_attr_str(elt, "name", name, table)?;
        if !is_valid_name(&name) {
            return Err(self.err(
                elt,
                format!("Property names must be valid python identifiers: {name}"),
            ));
        }
        if name.starts_with("__") {
            return Err(self.err(
                elt,
                format!("Property names must not start with double underscore:{name}"),
            ));
        }
        let rm_text = remove.as_deref().unwrap_or("false");
        let rm = self.bool_attr(elt, "remove", rm_text, remove.as_deref(), table)?;
        if usize::from(value.is_some()) + usize::from(default.is_some()) + usize::from(rm) > 1 {
            return Err(self.err(
                elt,
                format!(
                    "Property attributes default, value, and remove are mutually exclusive: {name}"
                ),
            ));
        }
        if rm && table::contains(table, &name) {
            table::remove(table, &name, &self.sh);
            self.dom.detach(elt);
            return Ok(());
        }
        let mut value = value;
        if let Some(d) = default {
            if scope.is_some() {
                self.warn_at(
                    codes::XACRO_WARNING,
                    elt,
                    format!("{name}: default property value can only be defined on local scope"),
                );
            }
            if table::contains(table, &name) {
                self.dom.detach(elt);
                return Ok(());
            }
            value = Some(d);
        }
        let (key, entry) = match value {
            Some(v) => (name.clone(), Entry::Lazy(v)),
            None => (format!("**{name}"), Entry::Block(elt)),
        };
        self.dom.detach(elt);
        let lazy_text = lazy.as_deref().unwrap_or("true");
        let mut lazy_eval = self.bool_attr(elt, "lazy_eval", lazy_text, lazy.as_deref(), table)?;
        let target = match scope.as_deref() {
            Some("global") => {
                lazy_eval = false;
                table::top(table)
            }
            Some("parent") => {
                let parent = table.borrow().parent.clone();
                let Some(mut t) = parent else {
                    // The reference fails here: `'dict' object has no attribute '_setitem'`.
                    return Err(self.err(
                        elt,
                        format!("{name}: scope=\"parent\" at the document level: there is no parent scope"),
                    ));
                };
                lazy_eval = false;
                if !table.borrow().is_ns {
                    loop {
                        let up = if t.borrow().is_ns {
                            t.borrow().parent.clone()
                        } else {
                            None
                        };
                        match up {
                            Some(u) => t = u,
                            None => break,
                        }
                    }
                }
                t
            }
            _ => table.clone(),
        };
        let entry = match entry {
            Entry::Lazy(raw) if !lazy_eval => {
                Entry::Val(self.eval_attr(elt, "value", &raw, table)?)
            }
            e => e,
        };
        let outer = self.shadowed(&key, &target);
        set_item(&target, key.as_str(), entry, lazy_eval, &self.sh);
        if let Some(outer) = outer {
            self.check_shadowing(elt, &key, &target, &outer, scope.as_deref());
        }
        Ok(())
    }

    /// The outer entry a property defined inside a macro would hide.
    fn shadowed(&self, key: &str, target: &TableRef) -> Option<Entry> {
        if self.macrostack.is_empty() || key.starts_with('*') || target.borrow().is_ns {
            return None;
        }
        let parent = target.borrow().parent.clone()?;
        table::get_entry(&parent, key)
    }

    /// Warn when a property defined inside a macro hides an outer one with
    /// another value (an identical re-definition, as a file included again
    /// inside a macro makes, changes nothing and is silent).
    fn check_shadowing(
        &mut self,
        elt: Id,
        key: &str,
        target: &TableRef,
        outer: &Entry,
        scope: Option<&str>,
    ) {
        let same = match (outer, table::get_entry(target, key)) {
            (Entry::Val(a), Some(Entry::Val(b))) => *a == b,
            (Entry::Lazy(a), Some(Entry::Lazy(b))) => *a == b,
            _ => false,
        };
        if same {
            return;
        }
        self.warn_at(
            codes::XACRO_SHADOWED,
            elt,
            format!("property `{key}` defined in a macro shadows a property of an outer scope with another value"),
        );
        let help = match scope {
            Some("parent") => {
                "scope=\"parent\" sets it in the calling macro's scope, which still hides the outer one; use scope=\"global\" to set it everywhere"
            }
            _ => {
                "the outer value is unchanged after the macro; use scope=\"parent\" or scope=\"global\" to set it"
            }
        };
        if let Some(d) = self.diags.last_mut() {
            d.help = Some(help.into());
        }
    }
}
