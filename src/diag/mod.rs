//! Diagnostics: capstan's own data model, rendered by [`render`] (human,
//! JSON, SARIF, GitHub, JUnit).
//!
//! Every stage (XML, URDF reader, extension reader, analysis, writers)
//! reports problems as [`Diagnostic`] values and keeps going; only the CLI
//! decides what they mean for the exit code.

pub mod codes;
pub mod limit;
pub mod located;
pub mod render;
pub mod text;

pub use codes::Code;
pub use limit::Limit;

use crate::source::Span;

/// How bad a finding is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Severity {
    Error,
    Warning,
    Info,
}

impl Severity {
    pub fn as_str(self) -> &'static str {
        match self {
            Severity::Error => "error",
            Severity::Warning => "warning",
            Severity::Info => "info",
        }
    }
}

/// A secondary location with a message.
#[derive(Clone, Debug, PartialEq)]
pub struct Label {
    pub span: Span,
    pub message: String,
}

/// One finding.
#[derive(Clone, Debug, PartialEq)]
pub struct Diagnostic {
    /// Stable code, e.g. `U003` (see `capstan rule CODE`).
    pub code: Code,
    /// The code's declared severity (see [`Diagnostic::new`]).
    pub severity: Severity,
    pub message: String,
    /// Primary location. `None` for findings about a whole file that
    /// could not be read.
    pub span: Option<Span>,
    /// Message under the primary caret.
    pub label: Option<String>,
    pub labels: Vec<Label>,
    pub help: Option<String>,
    pub notes: Vec<String>,
    /// The file a span-less diagnostic is about, as shown to the user.
    pub file_name: Option<String>,
    /// The element the finding is about, where a writer could leave it out
    /// (a transmission, a visual, a joint): see [`codes::Part`].
    pub anchor: Option<Anchor>,
}

/// The XML element a finding is about: a node of the document it was read
/// from (`xml::NodeId` converts into it). Writers use it to leave out
/// exactly that element when the finding's code says it only degrades them
/// ([`codes::Effect::Degrades`]); it is not shown to users.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Anchor(pub u32);

impl Diagnostic {
    /// A finding with `code`, at the severity the code declares.
    pub fn new(code: Code, message: impl Into<String>) -> Diagnostic {
        Diagnostic::at_severity(code, code.severity(), message)
    }

    /// A finding with `code` at the second severity it declares (see
    /// [`Code::also`]); the declared one if it has none.
    pub fn secondary(code: Code, message: impl Into<String>) -> Diagnostic {
        Diagnostic::at_severity(code, code.also().unwrap_or(code.severity()), message)
    }

    fn at_severity(code: Code, severity: Severity, message: impl Into<String>) -> Diagnostic {
        Diagnostic {
            code,
            severity,
            message: message.into(),
            span: None,
            label: None,
            labels: Vec::new(),
            help: None,
            notes: Vec::new(),
            file_name: None,
            anchor: None,
        }
    }

    /// Says which element the finding is about (see [`Anchor`]).
    pub fn about(mut self, anchor: impl Into<Anchor>) -> Diagnostic {
        self.anchor = Some(anchor.into());
        self
    }

    pub fn at(mut self, span: Span) -> Diagnostic {
        self.span = Some(span);
        self
    }

    pub fn at_opt(mut self, span: Option<Span>) -> Diagnostic {
        self.span = span.or(self.span);
        self
    }

    pub fn with_label(mut self, label: impl Into<String>) -> Diagnostic {
        self.label = Some(label.into());
        self
    }

    pub fn also(mut self, span: Span, message: impl Into<String>) -> Diagnostic {
        self.labels.push(Label {
            span,
            message: message.into(),
        });
        self
    }

    pub fn help(mut self, help: impl Into<String>) -> Diagnostic {
        self.help = Some(help.into());
        self
    }

    pub fn note(mut self, note: impl Into<String>) -> Diagnostic {
        self.notes.push(note.into());
        self
    }

    pub fn in_file(mut self, name: impl Into<String>) -> Diagnostic {
        self.file_name = Some(name.into());
        self
    }

    pub fn is_error(&self) -> bool {
        self.severity == Severity::Error
    }
}

/// Anchors the findings of `diags` from index `from` on that have no anchor
/// yet at `anchor` (the element a reader or rule was looking at).
pub fn anchor_since(diags: &mut [Diagnostic], from: usize, anchor: Anchor) {
    for d in diags.iter_mut().skip(from) {
        d.anchor.get_or_insert(anchor);
    }
}

/// Sorts diagnostics into the stable output order: file, position, code.
pub fn sort(diags: &mut [Diagnostic]) {
    diags.sort_by(|a, b| {
        let ka = (a.span.map(|s| (s.file, s.start, s.end)), a.code, &a.message);
        let kb = (b.span.map(|s| (s.file, s.start, s.end)), b.code, &b.message);
        ka.cmp(&kb)
    });
}
