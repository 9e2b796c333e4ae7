//! The expanded DOM as an [`xml::Document`](crate::xml::Document) whose
//! spans point into the xacro sources.

use super::dom::{ChainId, DKind, Dom, Id};
use crate::source::{FileId, SourceMap};
use crate::xml::{Document, NodeId};
use std::path::Path;
use std::sync::Arc;

/// Convert; also returns the chain of every document node (by index).
pub fn to_document(
    dom: &Dom,
    top: &[Id],
    sources: &SourceMap,
    _path: &Path,
) -> (Document, Vec<ChainId>) {
    let file = top
        .iter()
        .find(|&&t| dom.is_element(t))
        .map_or(FileId::default(), |&t| dom.span(t).file);
    let mut doc = Document::new(file);
    if let Some(f) = sources.get(file) {
        doc.source = f.text.clone();
    }
    let mut chains = Vec::new();
    let mut ns: Vec<(String, Arc<str>)> = Vec::new();
    for &t in top {
        if let Some(id) = convert(dom, t, &mut doc, &mut chains, &mut ns) {
            if dom.is_element(t) {
                doc.root = Some(id);
            }
            doc.top.push(id);
        }
    }
    (doc, chains)
}

fn resolve(ns: &[(String, Arc<str>)], prefix: &str) -> Option<Arc<str>> {
    ns.iter()
        .rev()
        .find(|(p, _)| p == prefix)
        .map(|(_, u)| u.clone())
        .filter(|u| !u.is_empty())
}

fn convert(
    dom: &Dom,
    id: Id,
    doc: &mut Document,
    chains: &mut Vec<ChainId>,
    ns: &mut Vec<(String, Arc<str>)>,
) -> Option<NodeId> {
    let span = dom.span(id);
    let mark = ns.len();
    let nid = match *dom.kind(id)? {
        DKind::Element { name, attrs } => {
            let (name, attrs) = (dom.s(name), dom.attr_list(attrs));
            for a in attrs {
                let (key, value) = (dom.s(a.name), dom.s(a.value));
                if key == "xmlns" {
                    ns.push((String::new(), Arc::from(value)));
                } else if let Some(p) = key.strip_prefix("xmlns:") {
                    ns.push((p.to_string(), Arc::from(value)));
                }
            }
            let prefix = name.split_once(':').map_or("", |(p, _)| p);
            let el_ns = resolve(ns, prefix);
            let nid = doc.push_element(name, el_ns.as_deref(), span);
            for a in attrs {
                let key = dom.s(a.name);
                let a_ns = key
                    .split_once(':')
                    .and_then(|(p, _)| (p != "xmlns").then(|| resolve(ns, p)).flatten());
                doc.push_attr(nid, key, a_ns.as_deref(), dom.s(a.value), a.span);
            }
            nid
        }
        DKind::Text(t) => doc.push_text(dom.s(t), false, span),
        DKind::CData(t) => doc.push_text(dom.s(t), true, span),
        DKind::Comment(c) => doc.push_comment(dom.s(c), span),
        DKind::Pi(p) => doc.push_pi(dom.s(p), span),
        DKind::DocType(d) => doc.push_doctype(dom.s(d), span),
    };
    chains.push(dom.chain(id));
    for c in dom.children(id) {
        if let Some(cid) = convert(dom, c, doc, chains, ns) {
            doc.append(nid, cid);
        }
    }
    ns.truncate(mark);
    Some(nid)
}
