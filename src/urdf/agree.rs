//! Checks that the ways of reading a URDF agree, for the tests
//! (`window_tests.rs`) and the `readers_agree` fuzz target (`fuzz/`):
//! [`super::parse_and_read`] (each link and joint read as the parser
//! completes it, then forgotten) against [`crate::xml::parse`] then
//! [`super::read`], and the file read in two halves against one parse.
//! Each panics where the two differ.

use crate::source::{FileId, Text};
use crate::xml::ParseOptions;

/// The debug form with every node number and anchor masked.
fn masked(debug: String) -> String {
    const MARKS: [&str; 2] = ["NodeId(", "Anchor("];
    let mut out = String::with_capacity(debug.len());
    let mut rest = debug.as_str();
    while let Some(at) = MARKS.iter().filter_map(|m| rest.find(m)).min() {
        let (head, tail) = rest.split_at(at + MARKS[0].len());
        out.push_str(head);
        out.push('_');
        rest = tail.trim_start_matches(|c: char| c.is_ascii_digit());
    }
    out.push_str(rest);
    out
}

/// Both ways of reading `text` agree (this panics where they do not);
/// whether it parsed.
pub fn windowed_agree(text: &str, opts: &ParseOptions) -> bool {
    let text = Text::from(text);
    let (doc, mut diags) = crate::xml::parse(&text, FileId::default(), opts);
    let robot = doc.as_ref().map(|d| {
        let (robot, rd) = super::read(d);
        diags.extend(rd);
        robot
    });
    let (wdoc, wrobot, wdiags) = super::parse_and_read(&text, FileId::default(), opts, false);
    assert_eq!(doc.is_some(), wdoc.is_some());
    assert_eq!(
        masked(format!("{robot:?}")),
        masked(format!("{wrobot:?}")),
        "robot of {:?}",
        text.get(..80.min(text.len()))
    );
    assert_eq!(
        masked(format!("{diags:?}")),
        masked(format!("{wdiags:?}")),
        "findings of {:?}",
        text.get(..80.min(text.len()))
    );
    // The windowed tree is never larger.
    if let (Some(d), Some(w)) = (&doc, &wdoc) {
        assert!(w.len() <= d.len());
    }
    doc.is_some()
}

/// The file read in two halves, the second from `at` on another thread,
/// against one parse: the same document, robot and findings, node numbers
/// and all; whether the second half was taken.
pub fn halves_agree(text: &Text, opts: &ParseOptions, at: usize) -> bool {
    let file = FileId::default();
    let (doc, robot, diags, _) = super::parse_and_read_at(text, file, opts, None);
    let (hdoc, hrobot, hdiags, taken) = super::parse_and_read_at(text, file, opts, Some(at));
    let head = text.get(..80.min(text.len()));
    // The namespace index is a hash map: its order is not the tree's.
    let tree = |d: Option<crate::xml::Document>| {
        d.map(|d| {
            let mut s = format!("{d:?}");
            if let Some(i) = s.find("ns_index") {
                s.truncate(i);
            }
            s
        })
    };
    assert_eq!(tree(doc), tree(hdoc), "tree of {head:?} split at {at}");
    assert_eq!(
        format!("{robot:?}"),
        format!("{hrobot:?}"),
        "robot of {head:?} split at {at}"
    );
    assert_eq!(
        format!("{diags:?}"),
        format!("{hdiags:?}"),
        "findings of {head:?} split at {at}"
    );
    taken
}
