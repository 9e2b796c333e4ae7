//! Which rules are on: selectors (a code, a rule name, a code prefix or
//! `ALL`), as `capstan.toml`, `--select`/`--ignore` and suppression comments
//! write them.

use super::{all_rules, find_rule};
use crate::diag::{Code, codes};

/// Which rules are on.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RuleFilter {
    /// `None`: every rule.
    pub select: Option<Vec<String>>,
    pub ignore: Vec<String>,
}

impl RuleFilter {
    /// Whether diagnostics with `code` are shown. I/O errors always are.
    pub fn enabled(&self, code: Code) -> bool {
        if code == codes::IO_ERROR {
            return true;
        }
        let selected = self
            .select
            .as_ref()
            .is_none_or(|s| s.iter().any(|sel| matches(sel, code)));
        selected && !self.ignore.iter().any(|sel| matches(sel, code))
    }

    /// `other` applied on top of `self` (command line over config).
    pub fn then(&self, other: &RuleFilter) -> RuleFilter {
        RuleFilter {
            select: other.select.clone().or_else(|| self.select.clone()),
            ignore: self.ignore.iter().chain(&other.ignore).cloned().collect(),
        }
    }
}

/// Whether selector `sel` (code, name, prefix or ALL) covers `code`.
pub fn matches(sel: &str, code: Code) -> bool {
    if sel.eq_ignore_ascii_case("ALL") {
        return true;
    }
    if let Some(r) = find_rule(sel) {
        return r.code == code;
    }
    code.starts_with(&sel.to_ascii_uppercase())
}

/// Checks that a selector names at least one rule.
pub fn check_selector(sel: &str) -> Result<(), String> {
    let ok = sel.eq_ignore_ascii_case("ALL")
        || find_rule(sel).is_some()
        || all_rules()
            .iter()
            .any(|r| r.code.starts_with(&sel.to_ascii_uppercase()) && !sel.is_empty());
    if ok {
        Ok(())
    } else {
        Err(format!(
            "unknown rule code `{sel}` (run `capstan rule` for the list)"
        ))
    }
}
