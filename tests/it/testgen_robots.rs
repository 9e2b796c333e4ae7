//! The generators of `bench/testgen/` (benchmarks, examples, tests) give
//! what they promise: robots that lint clean, the requested shape, the
//! documented size.

use crate::testgen::robot::{Options, urdf};
use capstan::driver::session::Session;

fn lint(text: String) -> Vec<capstan::diag::Diagnostic> {
    let mut s = Session::default();
    let l = s.load_text("gen.urdf".into(), None, text, false);
    s.lint(&l)
}

#[test]
fn chain_and_wide_lint_clean() {
    for o in [Options::chain(50), Options::wide(50, 10), Options::chain(1)] {
        let d = lint(urdf(&o));
        assert!(d.is_empty(), "{o:?}: {d:#?}");
    }
}

#[test]
fn shapes() {
    let mut s = Session::default();
    let l = s.load_text("w.urdf".into(), None, urdf(&Options::wide(111, 10)), false);
    let r = l.robot.unwrap();
    assert_eq!(r.links.len(), 111);
    assert_eq!(r.joints.len(), 110);
    let text = urdf(&Options::wide(111, 10));
    assert!(text.contains("<parent link=\"link_10\"/>\n  <child link=\"link_110\"/>"));
    let text = urdf(&Options::chain(3));
    assert!(text.contains("<parent link=\"link_1\"/>\n  <child link=\"link_2\"/>"));
}

#[test]
fn size_per_link() {
    let n = 2000;
    let bytes = urdf(&Options::chain(n)).len();
    // About 660 bytes a link + joint, so 20,000 links is about 13.3 MB.
    assert!((620 * n..700 * n).contains(&bytes), "{bytes}");
}
