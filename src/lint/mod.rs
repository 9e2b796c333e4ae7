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
mod parallel_tests;
#[cfg(test)]
mod real_robot_tests;
#[cfg(test)]
mod severity_tests;

pub use context::{JointsOf, LintContext};
pub use registry::{CheckUrdf, RENAMED, Rule, all_rules, find_rule, rules_markdown};
pub use select::{RuleFilter, check_selector};

use crate::diag::Diagnostic;

/// Runs every rule pass on a robot already read, in the registry's order.
/// The passes over a large robot (with [`LintContext::parallel`]) run on
/// two threads, each taking the next pass not yet taken; the findings are
/// then put in the registry's order, so they are the same either way.
pub fn check(cx: &LintContext<'_>) -> Vec<Diagnostic> {
    let passes: Vec<Pass> = all_rules().iter().filter_map(|r| r.check).collect();
    let large = cx.robot.links.len() + cx.robot.joints.len() >= PARALLEL_RULES_MIN;
    if !(cx.parallel && large) {
        let mut out = Vec::new();
        for f in passes {
            f(cx, &mut out);
        }
        return out;
    }
    let next = std::sync::atomic::AtomicUsize::new(0);
    let work = || {
        let mut done: Vec<(usize, Vec<Diagnostic>)> = Vec::new();
        loop {
            let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            let Some(f) = passes.get(i) else {
                return done;
            };
            let mut out = Vec::new();
            f(cx, &mut out);
            done.push((i, out));
        }
    };
    let mut done = std::thread::scope(|s| {
        let other = std::thread::Builder::new().spawn_scoped(s, work);
        let mut mine = work();
        // A thread that could not start took no pass; one that panicked
        // left its passes to be run again here.
        let theirs = other.ok().and_then(|h| h.join().ok());
        mine.extend(theirs.unwrap_or_default());
        mine
    });
    done.sort_by_key(|(i, _)| *i);
    // A pass neither thread finished (the other panicked) runs here.
    let mut out = Vec::new();
    let mut have = done.into_iter().peekable();
    for (i, f) in passes.iter().enumerate() {
        match have.next_if(|(j, _)| *j == i) {
            Some((_, found)) => out.extend(found),
            None => f(cx, &mut out),
        }
    }
    out
}

/// A rule's pass over the IR.
type Pass = fn(&LintContext<'_>, &mut Vec<Diagnostic>);

/// The fewest links and joints whose rules run on two threads: below it,
/// a thread costs more than it saves (the passes over the 2,000-link
/// chain are about 2 ms).
const PARALLEL_RULES_MIN: usize = 8192;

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
