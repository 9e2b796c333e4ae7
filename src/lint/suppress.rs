//! Inline suppression comments.
//!
//! `<!-- capstan: ignore U024 -->` just before an element (only whitespace
//! and other comments between) silences those codes for diagnostics inside
//! that element. `<!-- capstan: ignore-file U028 -->` anywhere silences them
//! in the whole file. Codes may be names or prefixes, separated by commas
//! or spaces. A code that names no rule is itself an error (S001).

use super::select::{check_selector, matches};
use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::source::Span;
use crate::xml::{Document, NodeId, NodeKind};

struct Suppression {
    start: u32,
    end: u32,
    codes: Vec<String>,
}

/// Removes suppressed diagnostics; adds S001 for malformed suppressions.
/// `source`: the one text the document was parsed from, if it was (not
/// expanded from xacro); every comment is then a part of it, so a text
/// without `capstan:` has no suppression and the nodes are not walked
/// (a scan of the text is a tenth of a pass over the 20,000-link chain's
/// million nodes).
pub fn apply(doc: &Document, source: Option<&str>, diags: Vec<Diagnostic>) -> Vec<Diagnostic> {
    if source.is_some_and(|t| memchr::memmem::find(t.as_bytes(), b"capstan:").is_none()) {
        return diags;
    }
    let (sups, mut bad) = collect(doc);
    if sups.is_empty() && bad.is_empty() {
        return diags;
    }
    let mut out: Vec<Diagnostic> = diags
        .into_iter()
        .filter(|d| !suppressed(doc, &sups, d))
        .collect();
    out.append(&mut bad);
    out
}

fn suppressed(doc: &Document, sups: &[Suppression], d: &Diagnostic) -> bool {
    let Some(span) = d.span.filter(|s| s.file == doc.file) else {
        return false;
    };
    sups.iter().any(|s| {
        s.start <= span.start && span.start <= s.end && s.codes.iter().any(|c| matches(c, d.code))
    })
}

/// Most files hold no `capstan:` comment: one pass over the node list says
/// so without walking the tree in document order.
fn has_capstan_comment(doc: &Document) -> bool {
    (0..doc.len()).any(|i| {
        doc.node(NodeId(u32::try_from(i).unwrap_or(u32::MAX)))
            .is_some_and(|n| matches!(n, NodeKind::Comment(t) if t.contains("capstan:")))
    })
}

fn collect(doc: &Document) -> (Vec<Suppression>, Vec<Diagnostic>) {
    let mut sups = Vec::new();
    let mut bad = Vec::new();
    if !has_capstan_comment(doc) {
        return (sups, bad);
    }
    let mut next = NextElements::default();
    let mut ids: Vec<NodeId> = doc.top.clone();
    if let Some(root) = doc.root {
        ids.extend(doc.descendants(root));
    }
    for id in ids {
        let Some(NodeKind::Comment(text)) = doc.node(id) else {
            continue;
        };
        let span = doc.span(id).unwrap_or(Span::point(doc.file, 0));
        let Some(rest) = text.trim().strip_prefix("capstan:") else {
            continue;
        };
        let rest = rest.trim();
        let (whole_file, list) = if let Some(l) = rest.strip_prefix("ignore-file") {
            (true, l)
        } else if let Some(l) = rest.strip_prefix("ignore") {
            (false, l)
        } else {
            bad.push(
                Diagnostic::new(
                    codes::INVALID_SUPPRESSION,
                    "a `capstan:` comment must say `ignore` or `ignore-file`",
                )
                .at(span)
                .help("write <!-- capstan: ignore U024 --> before the element"),
            );
            continue;
        };
        let list: Vec<String> = list
            .split(|c: char| c == ',' || c.is_whitespace())
            .filter(|s| !s.is_empty())
            .map(str::to_string)
            .collect();
        if list.is_empty() {
            bad.push(
                Diagnostic::new(
                    codes::INVALID_SUPPRESSION,
                    "a suppression comment names no rule",
                )
                .at(span)
                .help("name the codes to silence: <!-- capstan: ignore U024 -->"),
            );
            continue;
        }
        if let Some(e) = list.iter().find_map(|c| check_selector(c).err()) {
            bad.push(Diagnostic::new(codes::INVALID_SUPPRESSION, e).at(span));
            continue;
        }
        let range = if whole_file {
            Some((0, u32::MAX))
        } else {
            next.after(doc, id)
                .and_then(|e| doc.span(e))
                .map(|s| (s.start, s.end))
        };
        match range {
            Some((start, end)) => sups.push(Suppression {
                start,
                end,
                codes: list,
            }),
            None => bad.push(
                Diagnostic::new(
                    codes::INVALID_SUPPRESSION,
                    "a suppression comment must come just before an element",
                )
                .at(span)
                .help("use `ignore-file` to silence a rule in the whole file"),
            ),
        }
    }
    (sups, bad)
}

/// The element after each comment among its siblings, skipping whitespace
/// and comments: each list of siblings is walked once, backwards, the first
/// time one of its comments is asked about (200,000 comments on one line
/// were quadratic when each searched its own way forward).
#[derive(Default)]
struct NextElements {
    done: std::collections::HashSet<Option<NodeId>>,
    next: std::collections::HashMap<NodeId, NodeId>,
}

impl NextElements {
    fn after(&mut self, doc: &Document, comment: NodeId) -> Option<NodeId> {
        doc.span(comment)?;
        let parent = doc.parent(comment);
        if self.done.insert(parent) {
            let siblings: Vec<NodeId> = match parent {
                Some(p) => doc.element(p)?.children().collect(),
                None => doc.top.clone(),
            };
            let mut next = None;
            for &s in siblings.iter().rev() {
                match doc.node(s) {
                    Some(NodeKind::Element(_)) => next = Some(s),
                    Some(NodeKind::Text { value, .. }) if value.trim().is_empty() => {}
                    Some(NodeKind::Comment(_)) => {
                        if let Some(e) = next {
                            self.next.insert(s, e);
                        }
                    }
                    _ => next = None,
                }
            }
        }
        self.next.get(&comment).copied()
    }
}
