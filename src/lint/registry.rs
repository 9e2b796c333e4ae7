//! The table of every rule.

use super::{LintContext, rules};
use crate::diag::{Diagnostic, Severity};

/// Whether a rule is settled.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Status {
    Preview,
    Stable,
    Deprecated,
}

/// What urdfdom's `check_urdf` does with a file that triggers the rule
/// (checked against the real tool by `tests/rules_check_urdf.rs`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CheckUrdf {
    /// check_urdf rejects the file too.
    Rejects,
    /// check_urdf accepts the file silently.
    Accepts,
    /// Not applicable (e.g. the example cannot be written as a file here).
    NotApplicable,
}

/// One lint rule.
pub struct Rule {
    pub code: &'static str,
    pub name: &'static str,
    pub severity: Severity,
    pub status: Status,
    pub check_urdf: CheckUrdf,
    /// Markdown: what, why, example, fix, check_urdf.
    pub doc: &'static str,
    /// The pass, for rules checked on the IR (others are reported by the
    /// readers while reading).
    pub check: Option<fn(&LintContext<'_>, &mut Vec<Diagnostic>)>,
}

impl Rule {
    /// The first line of the doc.
    pub fn summary(&self) -> &'static str {
        self.doc
            .lines()
            .map(str::trim)
            .find(|l| !l.is_empty())
            .unwrap_or("")
    }

    /// The XML example of the doc (the first ```xml block).
    pub fn example(&self) -> Option<String> {
        let start = self.doc.find("```xml")? + "```xml".len();
        let rest = self.doc.get(start..)?;
        let end = rest.find("```")?;
        let body: Vec<&str> = rest
            .get(..end)?
            .lines()
            .map(|l| l.strip_prefix(' ').unwrap_or(l))
            .collect();
        Some(body.join("\n").trim().to_string() + "\n")
    }
}

/// Every rule, in code order.
pub fn all_rules() -> &'static [&'static Rule] {
    RULES
}

/// Finds a rule by code (`U004`) or name (`duplicate-link`).
pub fn find_rule(key: &str) -> Option<&'static Rule> {
    RULES
        .iter()
        .copied()
        .find(|r| r.code.eq_ignore_ascii_case(key) || r.name == key)
}

static RULES: &[&Rule] = &[
    &rules::not_a_robot::RULE,
    &rules::missing_robot_name::RULE,
    &rules::invalid_version::RULE,
    &rules::duplicate_link::RULE,
    &rules::duplicate_joint::RULE,
    &rules::duplicate_material::RULE,
    &rules::missing_attribute::RULE,
    &rules::unknown_joint_type::RULE,
    &rules::joint_missing_link::RULE,
    &rules::multiple_parents::RULE,
    &rules::kinematic_cycle::RULE,
    &rules::no_root::RULE,
    &rules::multiple_roots::RULE,
    &rules::no_links::RULE,
    &rules::zero_axis::RULE,
    &rules::non_unit_axis::RULE,
    &rules::missing_limit::RULE,
    &rules::limit_order::RULE,
    &rules::negative_limit::RULE,
    &rules::mimic_unknown_joint::RULE,
    &rules::mimic_self::RULE,
    &rules::mimic_cycle::RULE,
    &rules::mimic_type_mismatch::RULE,
    &rules::invalid_inertia::RULE,
    &rules::nonpositive_mass::RULE,
    &rules::invalid_number::RULE,
    &rules::invalid_geometry::RULE,
    &rules::mesh_not_found::RULE,
    &rules::undefined_material::RULE,
    &rules::transmission_unknown_joint::RULE,
    &rules::xml_syntax::RULE,
    &rules::not_utf8::RULE,
    &rules::resource_limit::RULE,
    &rules::unbound_prefix::RULE,
    &rules::xacro_error::RULE,
    &rules::xacro_warning::RULE,
    &rules::xacro_unused_arg::RULE,
    &rules::xacro_shadowed::RULE,
    &rules::xacro_empty::RULE,
    &rules::xacro_message::RULE,
];

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::BTreeSet;

    #[test]
    fn codes_and_names_are_unique_and_docs_complete() {
        let mut codes = BTreeSet::new();
        let mut names = BTreeSet::new();
        for r in all_rules() {
            assert!(codes.insert(r.code), "duplicate code {}", r.code);
            assert!(names.insert(r.name), "duplicate name {}", r.name);
            for section in ["## Why", "## Example", "## Fix", "## check_urdf"] {
                assert!(r.doc.contains(section), "{} lacks {section}", r.code);
            }
            assert!(!r.summary().is_empty());
        }
        let sorted: Vec<_> = all_rules().iter().map(|r| r.code).collect();
        let mut s2 = sorted.clone();
        s2.sort();
        assert_eq!(sorted, s2, "keep RULES in code order");
    }
}
