//! [`super::parse_and_read`] against [`crate::xml::parse`] then
//! [`super::read`]: the same robot and the same findings for every file of
//! the repository and for broken variants of some, with and without the
//! blank texts. Only the node numbers differ (the
//! forgotten subtrees renumber the nodes after them), so they are masked.

use super::agree::{halves_agree, windowed_agree as agree};
use crate::source::{FileId, Text};
use crate::xml::ParseOptions;

fn all_ways(text: &str) -> bool {
    let lean = ParseOptions {
        blank_text: false,
        ..ParseOptions::default()
    };
    let mut parsed = false;
    for opts in [ParseOptions::default(), lean] {
        parsed = agree(text, &opts);
    }
    parsed
}

#[test]
fn windowed_reading_agrees_on_the_repository_and_broken_variants() {
    let files = crate::xml::repository_files(&["urdf", "xacro", "xml"]);
    assert!(files.len() > 50, "found only {} files", files.len());
    let mut parsed = 0;
    for (i, path) in files.iter().enumerate() {
        let Ok(text) = std::fs::read_to_string(path) else {
            continue;
        };
        if all_ways(&text) {
            parsed += 1;
        }
        if text.len() > 20_000 || i % 6 != 0 {
            continue;
        }
        // Cut short (the parse fails after some children were read), and
        // with CDATA at the end, which the one-pass reader gives up on (the
        // parse starts again after every child was read once).
        let step = (text.len() / 12).max(1);
        for cut in (0..text.len()).step_by(step) {
            if let Some(head) = text.get(..cut) {
                all_ways(head);
            }
        }
        if let Some(at) = text.rfind("</robot>") {
            let (a, b) = text.split_at(at);
            assert_eq!(all_ways(&format!("{a}<![CDATA[ ]]>{b}")), all_ways(&text));
        }
    }
    assert!(
        parsed * 2 > files.len(),
        "only {parsed} of {} files parsed",
        files.len()
    );
}

/// A node limit falls at the same node whether subtrees are forgotten or
/// not: forgotten nodes count.
#[test]
fn the_node_limit_counts_forgotten_nodes() {
    let link =
        "<link name=\"l\"><visual><geometry><box size=\"1 1 1\"/></geometry></visual></link>";
    let text = format!("<robot name=\"r\">{}</robot>", link.repeat(10));
    for max_nodes in [3, 7, 20, 40, 45, 46, 60] {
        let opts = ParseOptions {
            max_nodes,
            ..ParseOptions::default()
        };
        agree(&text, &opts);
    }
}

/// Links and joints are forgotten, the rest is kept, and so is a link with
/// a `capstan:` comment (a suppression), but not one with another comment.
#[test]
fn what_is_forgotten() {
    let text = Text::from(
        "<robot name=\"r\"><material name=\"m\"><color rgba=\"1 0 0 1\"/></material>\
         <link name=\"a\"><visual><geometry><box size=\"1 1 1\"/></geometry></visual></link>\
         <link name=\"b\"><!-- capstan: ignore U000 --><inertial><mass value=\"1\"/></inertial></link>\
         <link name=\"c\"><!-- a note --><inertial><mass value=\"1\"/></inertial></link>\
         <joint name=\"j\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\
         <transmission name=\"t\"><type>x</type></transmission></robot>",
    );
    let opts = ParseOptions::default();
    let (doc, robot, _) = super::parse_and_read(&text, FileId::default(), &opts, false);
    let doc = doc.unwrap_or_else(|| panic!("parses"));
    assert!(robot.is_some_and(|r| r.links.len() == 3 && r.joints.len() == 1));
    let root = doc.root.unwrap_or_else(|| panic!("has a root"));
    let children = doc
        .child_elements(root)
        .map(|(id, e)| format!("{}:{}", e.name(), doc.child_elements(id).count()))
        .collect::<Vec<_>>()
        .join(" ");
    assert_eq!(
        children,
        "material:1 link:0 link:1 link:0 joint:0 transmission:1"
    );
}

/// Every `<` of a file as the guessed start of the second half: a child
/// of the root or not, inside a comment, an end tag. The second half is
/// taken only where it reads as the one parse would, and then changes
/// nothing.
#[test]
fn reading_in_two_halves_agrees_at_every_split() {
    let lean = ParseOptions {
        blank_text: false,
        ..ParseOptions::default()
    };
    let mut taken = 0;
    for path in crate::xml::repository_files(&["urdf"]) {
        let Ok(text) = std::fs::read_to_string(path) else {
            continue;
        };
        if text.len() > 30_000 {
            continue;
        }
        let text = Text::from(text);
        for (at, _) in text.match_indices('<') {
            if halves_agree(&text, &lean, at) {
                taken += 1;
            }
        }
    }
    assert!(taken > 200, "the second half was taken only {taken} times");
}

/// The second half is not taken where the one parse would read it
/// otherwise (a default namespace on the root, a material or comment in
/// it, blanks kept), and a node limit falls where it falls in one parse.
#[test]
fn the_second_half_is_refused_when_it_would_read_otherwise() {
    let link = |i: usize| {
        format!(
            "\n  <link name=\"l{i}\"><visual><geometry><box size=\"1 1 1\"/></geometry></visual></link>"
        )
    };
    let body: String = (0..8).map(link).collect();
    let at = |t: &str| t.find("<link name=\"l4\"").unwrap_or(0);
    let lean = ParseOptions {
        blank_text: false,
        ..ParseOptions::default()
    };
    let plain = Text::from(format!("<robot name=\"r\">{body}\n</robot>"));
    assert!(halves_agree(&plain, &lean, at(&plain)));
    assert!(!halves_agree(&plain, &ParseOptions::default(), at(&plain)));
    let default_ns = Text::from(format!(
        "<robot xmlns=\"urn:x\" name=\"r\">{body}\n</robot>"
    ));
    assert!(!halves_agree(&default_ns, &lean, at(&default_ns)));
    let tail = format!("{body}<material name=\"m\"/><!-- c --></robot>");
    let with_more = Text::from(format!("<robot name=\"r\">{tail}"));
    assert!(!halves_agree(&with_more, &lean, at(&with_more)));
    for max_nodes in [10, 25, 30, 33, 34, 40] {
        let opts = ParseOptions { max_nodes, ..lean };
        halves_agree(&plain, &opts, at(&plain));
    }
}
