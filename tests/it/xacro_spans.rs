//! Spans, call chains, warnings and limits of the xacro expander, and the
//! CLI around it (`capstan expand`, xacro input to `capstan lint`).

use crate::common;

use common::capstan;

use capstan::driver::session::Session;
use capstan::source::{PackageResolver, SourceMap};
use capstan::xacro::expand::{ExpandOptions, Expansion, expand_file};
use capstan::xml::NodeKind;
use std::fs;
use std::path::{Path, PathBuf};

fn scratch(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("xacro_spans")
        .join(name);
    let _ = fs::remove_dir_all(&d);
    fs::create_dir_all(&d).unwrap();
    d
}

fn robot(body: &str) -> String {
    format!(
        "<?xml version=\"1.0\"?>\n<robot name=\"r\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">\n{body}</robot>\n"
    )
}

fn expand(dir: &Path, files: &[(&str, &str)], opts: &ExpandOptions) -> (Expansion, SourceMap) {
    for (n, t) in files {
        fs::write(dir.join(n), t).unwrap();
    }
    let mut sm = SourceMap::new();
    let x = expand_file(
        &dir.join(files[0].0),
        &mut sm,
        &PackageResolver::new(),
        opts,
    );
    (x, sm)
}

const MACRO: &str = "<xacro:macro name=\"wheel\" params=\"n\">\n  <link name=\"${n}\"/>\n</xacro:macro>\n<xacro:wheel n=\"a\"/>\n<xacro:wheel n=\"b\"/>\n";

#[test]
fn output_nodes_point_into_the_macro_body_and_know_their_call_site() {
    let dir = scratch("spans");
    let (x, sm) = expand(
        &dir,
        &[("r.xacro", &robot(MACRO))],
        &ExpandOptions::default(),
    );
    let doc = x.doc.as_ref().expect("expanded");
    let root = doc.root.unwrap();
    let links: Vec<_> = doc.child_elements(root).map(|(id, _)| id).collect();
    assert_eq!(links.len(), 2);
    let src = &sm.get(doc.span(links[0]).unwrap().file).unwrap().text;
    for (i, &l) in links.iter().enumerate() {
        let span = doc.span(l).unwrap();
        assert_eq!(&src[span.range()], "<link name=\"${n}\"/>");
        let chain = x.call_chain(l);
        assert_eq!(chain.len(), 1);
        assert_eq!(chain[0].macro_name, "wheel");
        let call = &src[chain[0].call_span.range()];
        assert_eq!(call, format!("<xacro:wheel n=\"{}\"/>", ["a", "b"][i]));
        let NodeKind::Element(e) = doc.node(l).unwrap() else {
            panic!()
        };
        assert_eq!(
            &src[e.attrs().next().unwrap().span().range()],
            "name=\"${n}\""
        );
    }
}

#[test]
fn errors_in_macros_name_the_macro_and_the_call_site() {
    let dir = scratch("err");
    let body = "<xacro:macro name=\"m\" params=\"a\">\n  <link name=\"${a + b}\"/>\n</xacro:macro>\n<xacro:macro name=\"outer\">\n  <xacro:m a=\"1\"/>\n</xacro:macro>\n<xacro:outer/>\n";
    let (x, sm) = expand(
        &dir,
        &[("r.xacro", &robot(body))],
        &ExpandOptions::default(),
    );
    assert!(x.doc.is_none());
    let d = x.diags.iter().find(|d| d.is_error()).unwrap();
    assert_eq!(d.message, "name 'b' is not defined");
    let f = sm.get(d.span.unwrap().file).unwrap();
    assert_eq!(f.line_col(d.span.unwrap().start as usize).line, 4);
    let notes = d.notes.join("\n");
    assert!(
        notes.contains("when evaluating expression 'a + b'"),
        "{notes}"
    );
    assert!(
        notes.contains("in macro `m` (defined at") && notes.contains("r.xacro:7:3"),
        "{notes}"
    );
    assert!(
        notes.contains("inside macro `outer`") && notes.contains("r.xacro:9:1"),
        "{notes}"
    );
}

#[test]
fn warnings_for_unused_args_shadowing_and_empty_robots() {
    let dir = scratch("warn");
    let body = "<xacro:arg name=\"used\" default=\"1\"/>\n<xacro:arg name=\"unused\" default=\"1\"/>\n<xacro:property name=\"p\" value=\"1\"/>\n<xacro:macro name=\"m\">\n<xacro:property name=\"p\" value=\"2\"/>\n</xacro:macro>\n<xacro:m/>\n<link name=\"$(arg used)\"/>\n";
    let (x, _) = expand(
        &dir,
        &[("r.xacro", &robot(body))],
        &ExpandOptions::default(),
    );
    let codes: Vec<_> = x
        .diags
        .iter()
        .map(|d| (d.code.as_str(), d.message.clone()))
        .collect();
    assert!(
        codes
            .iter()
            .any(|(c, m)| *c == "XA003" && m.contains("`unused`")),
        "{codes:?}"
    );
    assert!(
        !codes.iter().any(|(_, m)| m.contains("`used`")),
        "{codes:?}"
    );
    assert!(codes.iter().any(|(c, _)| *c == "XA004"), "{codes:?}");
    let (x, _) = expand(
        &dir,
        &[(
            "e.xacro",
            &robot("<xacro:macro name=\"only\"><link name=\"x\"/></xacro:macro>\n"),
        )],
        &ExpandOptions::default(),
    );
    assert!(
        x.diags.iter().any(|d| d.code.as_str() == "XA005"),
        "{:?}",
        x.diags
    );
}

#[test]
fn limits_stop_runaway_expansions_with_clear_errors() {
    let dir = scratch("limits");
    let rec = robot(
        "<xacro:macro name=\"r\" params=\"n\"><xacro:r n=\"${n+1}\"/></xacro:macro>\n<xacro:r n=\"0\"/>\n",
    );
    let (x, _) = expand(&dir, &[("r.xacro", &rec)], &ExpandOptions::default());
    let d = x.diags.iter().find(|d| d.is_error()).unwrap();
    assert_eq!(d.code.as_str(), "X003");
    assert!(
        d.message.contains("macro calls nested deeper than"),
        "{}",
        d.message
    );

    let inc = robot("<xacro:include filename=\"i.xacro\"/>\n");
    let (x, _) = expand(&dir, &[("i.xacro", &inc)], &ExpandOptions::default());
    let d = x.diags.iter().find(|d| d.is_error()).unwrap();
    assert_eq!(d.code.as_str(), "X003");
    assert!(
        d.message.contains("includes nested deeper"),
        "{}",
        d.message
    );

    let wide = robot(
        "<xacro:macro name=\"t\" params=\"n\"><xacro:if value=\"${n}\"><link name=\"a\"/><xacro:t n=\"${n-1}\"/><xacro:t n=\"${n-1}\"/></xacro:if></xacro:macro>\n<xacro:t n=\"30\"/>\n",
    );
    let opts = ExpandOptions {
        max_nodes: 10_000,
        ..Default::default()
    };
    let (x, _) = expand(&dir, &[("w.xacro", &wide)], &opts);
    let d = x.diags.iter().find(|d| d.is_error()).unwrap();
    assert!(d.message.contains("exceeds 10000 nodes"), "{}", d.message);

    // Close to the nesting limit, from a test thread's small stack.
    let nested = robot(
        "<xacro:macro name=\"r\" params=\"n\"><a><b><xacro:if value=\"${n < 490}\"><xacro:r n=\"${n+1}\"/></xacro:if></b></a></xacro:macro>\n<xacro:r n=\"0\"/>\n",
    );
    let (x, _) = expand(&dir, &[("n.xacro", &nested)], &ExpandOptions::default());
    assert!(x.doc.is_some(), "{:?}", x.diags);
    let unbounded = nested.replace("${n < 490}", "1");
    let (x, _) = expand(&dir, &[("u.xacro", &unbounded)], &ExpandOptions::default());
    assert_eq!(
        x.diags.iter().find(|d| d.is_error()).unwrap().code.as_str(),
        "X003"
    );

    let deep = robot(&format!(
        "<link name=\"${{{}1{}}}\"/>\n",
        "(".repeat(150),
        ")".repeat(150)
    ));
    let (x, _) = expand(&dir, &[("d.xacro", &deep)], &ExpandOptions::default());
    assert!(x.diags.iter().any(|d| d.is_error()), "{:?}", x.diags);
}

#[test]
fn session_lints_xacro_and_points_into_the_macro() {
    let dir = scratch("session");
    let body = "<xacro:macro name=\"w\" params=\"n m\">\n<link name=\"${n}\"><inertial><mass value=\"${m}\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>\n</xacro:macro>\n<link name=\"base\"/>\n<xacro:w n=\"a\" m=\"$(arg mass)\"/>\n<joint name=\"j\" type=\"fixed\"><parent link=\"base\"/><child link=\"a\"/></joint>\n";
    let p = dir.join("r.urdf.xacro");
    fs::write(&p, robot(body)).unwrap();
    let mut s = Session::default();
    s.expand.args.push(("mass".into(), "-2".into()));
    let loaded = s.load_file(&p);
    let diags = s.lint(&loaded);
    let d = diags
        .iter()
        .find(|d| d.code.as_str() == "U025")
        .expect("negative mass finding");
    assert!(
        d.notes
            .iter()
            .any(|n| n.contains("macro `w` called at") && n.contains(":7:1")),
        "{:?}",
        d.notes
    );
    let f = s.sources.get(d.span.unwrap().file).unwrap();
    assert!(f.name.ends_with("r.urdf.xacro"));
}

#[test]
fn cli_expand_writes_atomically_and_refuses_to_overwrite_the_input() {
    let dir = scratch("cli");
    let p = dir.join("r.xacro");
    fs::write(
        &p,
        robot("<xacro:arg name=\"n\" default=\"d\"/>\n<link name=\"$(arg n)\"/>\n"),
    )
    .unwrap();
    let ps = p.to_str().unwrap();
    let out = capstan(&["expand", ps, "n:=given"]);
    assert!(out.status.success());
    assert!(String::from_utf8_lossy(&out.stdout).contains("<link name=\"given\"/>"));
    let o = dir.join("sub").join("out.urdf");
    let out = capstan(&["expand", ps, "-o", o.to_str().unwrap()]);
    assert!(out.status.success(), "{out:?}");
    assert!(
        fs::read_to_string(&o)
            .unwrap()
            .contains("<link name=\"d\"/>")
    );
    let leftovers: Vec<_> = fs::read_dir(dir.join("sub")).unwrap().collect();
    assert_eq!(leftovers.len(), 1);
    let out = capstan(&["expand", ps, "-o", ps]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("refusing to overwrite"));
    let bad = dir.join("bad.xacro");
    fs::write(&bad, robot("<link name=\"${nope}\"/>\n")).unwrap();
    let out = capstan(&["expand", bad.to_str().unwrap(), "--color=never"]);
    // An error in the xacro is a finding (exit 1, as in lint); 2 is for
    // usage and I/O errors.
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("bad.xacro:3:7"), "{err}");
    let out = capstan(&["lint", bad.to_str().unwrap(), "--color=never"]);
    assert!(
        String::from_utf8_lossy(&out.stdout).contains("error[XA001]"),
        "{out:?}"
    );
    let needs = dir.join("needs.urdf.xacro");
    fs::write(&needs, robot("<link name=\"$(arg n)\"/>\n")).unwrap();
    let out = capstan(&["lint", needs.to_str().unwrap(), "--color=never"]);
    assert_eq!(out.status.code(), Some(1), "{out:?}");
    let out = capstan(&[
        "lint",
        needs.to_str().unwrap(),
        "--arg",
        "n:=x",
        "--color=never",
    ]);
    assert_eq!(out.status.code(), Some(0), "{out:?}");
}

/// Regression inputs the fuzz targets found (`tests/xacro/fuzz/`), expanded
/// from memory (no disk) with the limits the fuzzers use.
#[test]
fn fuzz_regressions_stop_quickly_with_a_diagnostic() {
    use capstan::xacro::expand::{MemoryFiles, expand_text};
    use std::sync::Arc;
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/xacro/fuzz");
    // quadratic_splice: a doubly recursive macro whose body has a few
    // nodes. Each splice of an expanded body searched for every node's
    // place from a stale hint, O(k²) in the body size k: over 10 s to reach
    // 100 000 nodes. Now it stops at the node limit at once.
    // The fuzzer's file has a run of NUL bytes in a text node; XML forbids
    // them and capstan refuses such a file as binary (source::not_xml), so
    // they are dropped here: the regression is the splice, not the bytes.
    let text = fs::read_to_string(dir.join("quadratic_splice.xacro"))
        .unwrap()
        .replace('\0', "");
    let opts = ExpandOptions {
        max_nodes: 100_000,
        files: Arc::new(MemoryFiles::new()),
        ..Default::default()
    };
    let t0 = std::time::Instant::now();
    let mut sm = SourceMap::new();
    let x = expand_text(
        Path::new("quadratic_splice.xacro"),
        text,
        &mut sm,
        &PackageResolver::new(),
        &opts,
    );
    let secs = t0.elapsed().as_secs_f64();
    let d = x.diags.iter().find(|d| d.is_error()).unwrap();
    assert!(d.message.contains("exceeds 100000 nodes"), "{}", d.message);
    assert!(d.span.is_some(), "{d:?}");
    assert!(secs < 10.0, "took {secs:.1} s");
}
