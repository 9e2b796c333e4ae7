//! Lint: the rule registry and the passes that check a robot.
//!
//! Every rule has a stable code (see [`crate::diag::codes`], which declares
//! its severity, status and effect on each output) and a doc with fixed sections (what it checks, why, an example that
//! triggers it, the fix, and what urdfdom's `check_urdf` does with the
//! same input). `capstan rule CODE` prints the doc with what a finding
//! does to each `convert` output (from its code) and what each consumer
//! (urdfdom, ros2_control, MuJoCo, Gazebo) does with the same input
//! ([`consumers`]); `docs/rules.md` is generated from the same text.

pub mod consumers;
mod context;
mod registry;
pub mod rules;
pub mod select;
pub mod suppress;

#[cfg(test)]
mod real_robot_tests;
#[cfg(test)]
mod severity_tests;

pub use context::{JointsOf, LintContext};
pub use registry::{CheckUrdf, RENAMED, Rule, all_rules, find_rule, rules_markdown};
pub use select::{RuleFilter, check_selector};

use crate::diag::Diagnostic;

/// Runs every rule pass on a robot already read.
pub fn check(cx: &LintContext<'_>) -> Vec<Diagnostic> {
    let mut out = Vec::new();
    for rule in all_rules() {
        if let Some(f) = rule.check {
            f(cx, &mut out);
        }
    }
    out
}

/// Declares a rule: its doc comment becomes the rule's documentation.
macro_rules! declare_rule {
    (
        $(#[doc = $doc:literal])*
        pub static RULE = {
            code: $code:expr,
            name: $name:literal,
            check_urdf: $cu:ident,
            check: $check:expr $(,)?
        }
    ) => {
        $(#[doc = $doc])*
        pub static RULE: $crate::lint::Rule = $crate::lint::Rule {
            code: $code,
            name: $name,
            check_urdf: $crate::lint::CheckUrdf::$cu,
            doc: concat!($($doc, "\n"),*),
            check: $check,
        };
    };
}
pub(crate) use declare_rule;
