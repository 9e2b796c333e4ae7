//! The resource limits an input can hit (`docs/limits.md`), each reported as
//! X003 naming it. Most have a `--max-…` flag of the same name that raises
//! it; a few are fixed guards against runaway input.

use super::{Diagnostic, codes};

/// A resource limit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Limit {
    MaxFileSize,
    MaxXmlDepth,
    MaxXmlNodes,
    MaxMacroDepth,
    MaxIncludeDepth,
    MaxExpandNodes,
    MaxGlobEntries,
    MaxExprLen,
    MaxExprDepth,
    MaxExprSteps,
    MaxExprSize,
    MaxPulleys,
    MaxWraps,
    MaxAnalysisTime,
    MaxAnalysisMemory,
    MaxOutputSize,
    /// Fixed: nesting of the xacro expansion itself.
    ExpandDepth,
    /// Fixed: nesting of one expression's evaluation.
    ExprEvalDepth,
    /// Fixed: nesting of lambda calls.
    ExprCallDepth,
}

impl Limit {
    /// Every limit, in `docs/limits.md`'s order.
    pub const ALL: [Limit; 19] = [
        Limit::MaxFileSize,
        Limit::MaxXmlDepth,
        Limit::MaxXmlNodes,
        Limit::MaxMacroDepth,
        Limit::MaxIncludeDepth,
        Limit::MaxExpandNodes,
        Limit::MaxGlobEntries,
        Limit::MaxExprLen,
        Limit::MaxExprDepth,
        Limit::MaxExprSteps,
        Limit::MaxExprSize,
        Limit::MaxPulleys,
        Limit::MaxWraps,
        Limit::MaxAnalysisTime,
        Limit::MaxAnalysisMemory,
        Limit::MaxOutputSize,
        Limit::ExpandDepth,
        Limit::ExprEvalDepth,
        Limit::ExprCallDepth,
    ];

    /// The limit a message `limit `NAME` exceeded: …` names (one made in a
    /// layer below `diag`, such as `source::ReadError::limit_message`).
    pub fn named_in(message: &str) -> Option<Limit> {
        let name = message.strip_prefix("limit `")?.split('`').next()?;
        Limit::ALL.into_iter().find(|l| l.name() == name)
    }

    /// X003 for a finished limit message, with the help of the limit it
    /// names (no position yet).
    pub fn diagnostic(message: String) -> Diagnostic {
        let help = Limit::named_in(&message).map(Limit::help);
        let d = Diagnostic::new(codes::RESOURCE_LIMIT, message);
        match help {
            Some(h) => d.help(h),
            None => d,
        }
    }

    /// The limit's name, as in `docs/limits.md` (and its flag, `--NAME`).
    pub fn name(self) -> &'static str {
        match self {
            Limit::MaxFileSize => "max-file-size",
            Limit::MaxXmlDepth => "max-xml-depth",
            Limit::MaxXmlNodes => "max-xml-nodes",
            Limit::MaxMacroDepth => "max-macro-depth",
            Limit::MaxIncludeDepth => "max-include-depth",
            Limit::MaxExpandNodes => "max-expand-nodes",
            Limit::MaxGlobEntries => "max-glob-entries",
            Limit::MaxExprLen => "max-expr-len",
            Limit::MaxExprDepth => "max-expr-depth",
            Limit::MaxExprSteps => "max-expr-steps",
            Limit::MaxExprSize => "max-expr-size",
            Limit::MaxPulleys => "max-pulleys",
            Limit::MaxWraps => "max-wraps",
            Limit::MaxAnalysisTime => "max-analysis-time",
            Limit::MaxAnalysisMemory => "max-analysis-memory",
            Limit::MaxOutputSize => "max-output-size",
            Limit::ExpandDepth => "expand-depth",
            Limit::ExprEvalDepth => "expr-eval-depth",
            Limit::ExprCallDepth => "expr-call-depth",
        }
    }

    /// Whether a command-line flag (`--NAME`) raises it.
    pub fn has_flag(self) -> bool {
        !matches!(
            self,
            Limit::ExpandDepth | Limit::ExprEvalDepth | Limit::ExprCallDepth
        )
    }

    /// The message of a finding past the limit: `limit `NAME` exceeded: WHAT`.
    pub fn message(self, what: impl std::fmt::Display) -> String {
        format!("limit `{}` exceeded: {what}", self.name())
    }

    /// The help line: which flag raises it, or that it is a fixed guard.
    pub fn help(self) -> String {
        let name = self.name();
        if self.has_flag() {
            format!("raise it with --{name} if the file is genuine")
        } else {
            format!("`{name}` is a fixed guard against runaway input (docs/limits.md)")
        }
    }

    /// X003 for this limit, with its message and help (no position yet).
    pub fn exceeded(self, what: impl std::fmt::Display) -> Diagnostic {
        Diagnostic::new(codes::RESOURCE_LIMIT, self.message(what)).help(self.help())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn message_and_help() {
        let d = Limit::MaxWraps.exceeded("more than 3 wraps");
        assert_eq!(d.message, "limit `max-wraps` exceeded: more than 3 wraps");
        assert_eq!(
            d.help.as_deref(),
            Some("raise it with --max-wraps if the file is genuine")
        );
        let d = Limit::diagnostic("limit `max-output-size` exceeded: big".into());
        assert_eq!(
            d.help.as_deref(),
            Some("raise it with --max-output-size if the file is genuine")
        );
        assert_eq!(Limit::named_in("limit `nope` exceeded"), None);
        assert_eq!(
            Limit::ExprCallDepth.help(),
            "`expr-call-depth` is a fixed guard against runaway input (docs/limits.md)"
        );
    }
}
