//! `capstan graph --format svg|dot` and `capstan analyze --format html`
//! without any peer tool: the SVG is well-formed XML (read back with
//! capstan's own `xml` module), has one element per vertex and edge of the
//! analysis graph, is byte-identical across runs, escapes hostile names;
//! the HTML page is self-contained; `-o` writes atomically and never over
//! the input.

use crate::common;
use crate::testgen;

use common::{capstan, example};

use capstan::xml::{Document, NodeId, ParseOptions, parse};
use common::peers::{describe, repo_dir, scratch_dir};
use serde_json::Value;

const EXAMPLES: [&str; 4] = [
    "tsai-lee-finger.urdf",
    "tsai-lee-example1.urdf",
    "tsai-lee-example3.urdf",
    "tsai-lee-fig4.urdf",
];

fn ok_stdout(args: &[&str]) -> String {
    let out = capstan(args);
    assert_eq!(out.status.code(), Some(0), "{args:?}: {}", describe(&out));
    String::from_utf8(out.stdout).unwrap()
}

fn analysis(file: &str) -> Value {
    serde_json::from_str(&ok_stdout(&["analyze", file, "--format", "json"])).unwrap()
}

fn svg_doc(text: &str) -> Document {
    let (doc, diags) = parse(
        &capstan::source::Text::from(text),
        Default::default(),
        &ParseOptions::default(),
    );
    assert!(diags.is_empty(), "{diags:?}");
    doc.expect("well-formed SVG")
}

/// The element with attribute `id`, anywhere.
fn by_id(doc: &Document, id: &str) -> NodeId {
    let root = doc.root.unwrap();
    doc.descendants(root)
        .find(|&n| doc.element(n).and_then(|e| e.attr_value("id")) == Some(id))
        .unwrap_or_else(|| panic!("no element with id {id}"))
}

/// `<g>` elements below `at` whose class list starts with `class`.
fn classed<'a>(doc: &'a Document, at: NodeId, class: &str) -> Vec<capstan::xml::Element<'a>> {
    doc.descendants(at)
        .filter_map(|n| doc.element(n))
        .filter(|e| {
            e.name() == "g"
                && e.attr_value("class")
                    .and_then(|c| c.split(' ').next())
                    .is_some_and(|c| c == class)
        })
        .collect()
}

fn count_tag(text: &str, tag: &str) -> usize {
    text.matches(&format!("<{tag} ")).count()
}

#[test]
fn svg_is_well_formed_and_has_every_vertex_and_edge() {
    for ex in EXAMPLES {
        let f = example(ex);
        let v = analysis(&f);
        let svg = ok_stdout(&["graph", &f, "--format", "svg"]);
        let doc = svg_doc(&svg);
        let root = doc.element(doc.root.unwrap()).unwrap();
        assert_eq!(root.name(), "svg");
        assert_eq!(root.attr_value("xmlns"), Some("http://www.w3.org/2000/svg"));
        let g = by_id(&doc, "mechanism-graph");
        let vertices = v["graph"]["vertices"].as_array().unwrap();
        let edges = v["graph"]["edges"].as_array().unwrap();
        let drawn_v = classed(&doc, g, "vertex");
        let drawn_e = classed(&doc, g, "edge");
        assert_eq!(drawn_v.len(), vertices.len(), "{ex}");
        assert_eq!(drawn_e.len(), edges.len(), "{ex}");
        // Same names, same order; every edge kind drawn with its own style.
        for (d, j) in drawn_v.iter().zip(vertices) {
            assert_eq!(d.attr_value("data-name"), j["name"].as_str(), "{ex}");
        }
        for (d, j) in drawn_e.iter().zip(edges) {
            let class = d.attr_value("class").unwrap();
            assert_eq!(
                class,
                format!("edge {}", j["kind"].as_str().unwrap()),
                "{ex}"
            );
            assert_eq!(d.attr_value("data-from"), j["from"].as_str());
            assert_eq!(d.attr_value("data-to"), j["to"].as_str());
        }
        let transfer: Vec<&str> = v["graph"]["f_circuits"]
            .as_array()
            .unwrap()
            .iter()
            .filter_map(|c| c["transfer_vertex"].as_str())
            .collect();
        for d in &drawn_v {
            let marked = d.attr_value("class").unwrap().contains("transfer");
            let name = d.attr_value("data-name").unwrap();
            assert_eq!(marked, transfer.contains(&name), "{ex} {name}");
        }
        // The kinematic tree: one box per URDF link, one edge per joint.
        let urdf = std::fs::read_to_string(&f).unwrap();
        let t = by_id(&doc, "kinematic-tree");
        assert_eq!(
            classed(&doc, t, "vertex").len(),
            count_tag(&urdf, "link"),
            "{ex}"
        );
        assert_eq!(
            classed(&doc, t, "edge").len(),
            count_tag(&urdf, "joint"),
            "{ex}"
        );
    }
}

#[test]
fn pictures_and_pages_are_byte_identical_across_runs() {
    for ex in EXAMPLES {
        let f = example(ex);
        for args in [
            vec!["graph", f.as_str(), "--format", "svg"],
            vec!["graph", f.as_str(), "--format", "dot"],
            vec!["analyze", f.as_str(), "--format", "html"],
        ] {
            let a = ok_stdout(&args);
            assert_eq!(a, ok_stdout(&args), "{args:?}");
        }
    }
}

#[test]
fn dot_keeps_the_mechanism_graph_first_and_adds_the_tree() {
    let dot = ok_stdout(&["graph", &example("tsai-lee-finger.urdf")]);
    let (first, second) = dot.split_once("}\ndigraph ").expect("two graphs");
    assert!(first.starts_with("graph \"finger\" {\n"), "{dot}");
    assert!(!first.contains("->"), "{dot}");
    assert!(second.starts_with("\"finger kinematic tree\" {"), "{dot}");
    assert!(
        second.contains("\"link1\" -> \"link2\" [label=\"j2 (revolute)\"];"),
        "{dot}"
    );
    assert_eq!(
        dot,
        ok_stdout(&["graph", &example("tsai-lee-finger.urdf"), "--format", "dot"])
    );
}

/// The finger with a hostile robot, link and joint name.
fn hostile() -> std::path::PathBuf {
    let text = std::fs::read_to_string(example("tsai-lee-finger.urdf")).unwrap();
    let text = text
        .replace(
            "name=\"finger\"",
            "name=\"&lt;/title&gt;&lt;script&gt;x&lt;/script&gt;\"",
        )
        .replace("\"link3\"", "\"&lt;&amp;&quot;&apos;&gt;\"")
        .replace("\"j3\"", "\"j&quot;3&lt;\"");
    let dir = scratch_dir("pictures_hostile");
    let p = dir.join("hostile.urdf");
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn hostile_names_are_escaped() {
    let p = hostile();
    let f = p.display().to_string();
    let svg = ok_stdout(&["graph", &f, "--format", "svg"]);
    let doc = svg_doc(&svg);
    let g = by_id(&doc, "mechanism-graph");
    let names: Vec<&str> = classed(&doc, g, "vertex")
        .iter()
        .filter_map(|e| e.attr_value("data-name"))
        .collect();
    assert!(names.contains(&"<&\"'>"), "{names:?}");
    let t = by_id(&doc, "kinematic-tree");
    let joints: Vec<&str> = classed(&doc, t, "edge")
        .iter()
        .filter_map(|e| e.attr_value("data-name"))
        .collect();
    assert!(joints.contains(&"j\"3<"), "{joints:?}");
    assert!(!svg.contains("<script"), "{svg}");
    assert!(svg.contains("&lt;&amp;&quot;&#39;&gt;"));

    let html = ok_stdout(&["analyze", &f, "--format", "html"]);
    assert!(!html.contains("<script"), "{html}");
    assert!(!html.contains("<&\"'>"));
    assert!(html.contains("&lt;&amp;&quot;&#39;&gt;"));
    assert!(html.contains("j&quot;3&lt;"));
    assert!(html.contains("<title>&lt;/title&gt;&lt;script&gt;x&lt;/script&gt; — capstan"));
    let dot = ok_stdout(&["graph", &f]);
    assert!(dot.contains("\"<&\\\"'>\""), "{dot}");
}

#[test]
fn html_is_self_contained_and_shows_the_json_numbers() {
    let f = example("tsai-lee-finger.urdf");
    let html = ok_stdout(&["analyze", &f, "--format", "html"]);
    assert!(html.starts_with("<!DOCTYPE html>"));
    for bad in ["<script", "<link", "src=", "href=", "url(", "@import"] {
        assert!(!html.contains(bad), "{bad} in the page");
    }
    let without_ns = html.replace("xmlns=\"http://www.w3.org/2000/svg\"", "");
    assert!(!without_ns.contains("http://") && !without_ns.contains("https://"));
    assert_eq!(html.matches("<svg ").count(), 2);
    // Every number of A, as JSON writes it, is in the page.
    let v = analysis(&f);
    for row in v["A"].as_array().unwrap() {
        for x in row.as_array().unwrap() {
            assert!(html.contains(&format!(">{x}</td>")), "A entry {x}");
        }
    }
    for row in &v["equivalent_chain"]["chains"][0]["rows"]
        .as_array()
        .unwrap()[..]
    {
        assert!(
            html.contains(&format!(">{}</td>", row["alpha"])),
            "alpha {}",
            row["alpha"]
        );
    }
    assert!(html.contains("<div class=\"v\">yes</div>"), "controllable");
    // The SVG inside the page is the same drawing as `graph --format svg`.
    let svg = ok_stdout(&["graph", &f, "--format", "svg"]);
    let edges = |s: &str| s.matches("<g class=\"edge ").count();
    assert_eq!(edges(&html), edges(&svg));
}

#[test]
fn blocked_analysis_still_gives_a_page() {
    let bad = repo_dir().join("tests/bad/tendon/T009-tendon-no-carrier.urdf");
    let out = capstan(&["analyze", &bad.display().to_string(), "--format", "html"]);
    assert_eq!(out.status.code(), Some(1), "{}", describe(&out));
    let html = String::from_utf8(out.stdout).unwrap();
    assert!(html.contains("T009"), "{html}");
    assert!(html.ends_with("</html>\n"));
}

#[test]
fn output_files_are_written_whole_and_never_over_the_input() {
    let dir = scratch_dir("pictures_output");
    let f = example("tsai-lee-finger.urdf");
    let svg = dir.join("sub").join("finger.svg");
    let out = capstan(&[
        "graph",
        &f,
        "--format",
        "svg",
        "-o",
        &svg.display().to_string(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", describe(&out));
    assert!(out.stdout.is_empty());
    assert_eq!(
        std::fs::read_to_string(&svg).unwrap(),
        ok_stdout(&["graph", &f, "--format", "svg"])
    );
    let html = dir.join("finger.html");
    let out = capstan(&[
        "analyze",
        &f,
        "--format",
        "html",
        "-o",
        &html.display().to_string(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", describe(&out));
    assert_eq!(
        std::fs::read_to_string(&html).unwrap(),
        ok_stdout(&["analyze", &f, "--format", "html"])
    );
    let json = dir.join("finger.json");
    let out = capstan(&[
        "analyze",
        &f,
        "--format",
        "json",
        "-o",
        &json.display().to_string(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", describe(&out));
    assert_eq!(
        std::fs::read_to_string(&json).unwrap(),
        ok_stdout(&["analyze", &f, "--format", "json"])
    );
    let leftovers: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().ends_with(".tmp"))
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
    // The input is never the output.
    let copy = dir.join("copy.urdf");
    std::fs::copy(&f, &copy).unwrap();
    let c = copy.display().to_string();
    for args in [
        vec!["graph", c.as_str(), "--format", "svg", "-o", c.as_str()],
        vec!["analyze", c.as_str(), "--format", "html", "-o", c.as_str()],
    ] {
        let out = capstan(&args);
        assert_eq!(out.status.code(), Some(2), "{}", describe(&out));
        assert!(String::from_utf8_lossy(&out.stderr).contains("P001"));
    }
    assert_eq!(std::fs::read(&copy).unwrap(), std::fs::read(&f).unwrap());
}

/// A mechanism too large to draw (a 60-joint chain with 61 open tendons:
/// about 1,900 vertices) gets the note in the SVG and the HTML page, while
/// DOT and the page's f-circuit table still list every vertex, edge and
/// f-circuit of the analysis JSON: the graph section is streamed to them
/// and only counted for the picture.
#[test]
fn large_mechanisms_get_a_note_but_every_edge_in_dot() {
    let dir = scratch_dir("pictures_large");
    let file = dir.join("chain60.urdf");
    let m = testgen::mechanism::chain(60);
    std::fs::write(&file, testgen::robot::mechanism_urdf(&m, "chain60")).unwrap();
    let f = file.display().to_string();
    let v = analysis(&f);
    let g = &v["graph"];
    let (nv, ne, nc) = (
        g["vertices"].as_array().unwrap().len(),
        g["edges"].as_array().unwrap().len(),
        g["f_circuits"].as_array().unwrap().len(),
    );
    assert!(nv > capstan::emit::svg::MAX_DRAWN_VERTICES, "{nv} vertices");

    let svg = ok_stdout(&["graph", &f, "--format", "svg"]);
    let doc = svg_doc(&svg);
    let panel = by_id(&doc, "mechanism-graph");
    assert!(classed(&doc, panel, "vertex").is_empty());
    assert!(svg.contains("Too large to draw legibly"), "{svg}");
    assert!(svg.contains(&format!("{nv} vertices")), "{svg}");
    // The kinematic tree (61 links) is still drawn.
    assert_eq!(
        classed(&doc, by_id(&doc, "kinematic-tree"), "vertex").len(),
        61
    );

    let dot = ok_stdout(&["graph", &f]);
    let (mech, _tree) = dot.split_once("}\ndigraph ").expect("two graphs");
    assert_eq!(mech.matches(" -- ").count(), ne);
    assert_eq!(
        mech.lines()
            .filter(|l| l.ends_with(';') && !l.contains(" -- "))
            .count(),
        nv + 1,
        "the node default line and one line per vertex"
    );

    let html = ok_stdout(&["analyze", &f, "--format", "html"]);
    assert!(html.contains("Too large to draw legibly"));
    let table = html.split("<table id=\"f-circuits\">").nth(1).unwrap();
    let table = table.split("</table>").next().unwrap();
    assert_eq!(
        table.matches("<tr>").count(),
        nc + 1,
        "header and one row per f-circuit"
    );
}
