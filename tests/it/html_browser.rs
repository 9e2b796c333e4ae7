//! The HTML report and the SVG picture in a real browser (peer: Debian's
//! `chromium`, headless; PNGs decoded by Pillow in the peer venv through
//! `tools/peers/png_check.py`).
//!
//! - the report of the finger and of Example 3 screenshots to a page that is
//!   not blank, with the vertex and box colours of both pictures present in
//!   amounts only the drawn vertices (not the legends alone) give;
//! - `--dump-dom` of the loaded page has one `vertex`/`edge` element per
//!   vertex and edge of the analysis JSON's graph (and per URDF link/joint
//!   in the tree);
//! - `capstan graph --format svg` loads as an image of its own, with the
//!   mechanism graph left of the kinematic tree.

use crate::common;

use common::{capstan, example};

use common::peers::{
    chromium, describe, python_with_pillow, repo_dir, require_peer, scratch_dir, tool,
};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::sync::Mutex;

/// One browser at a time: the machine has two cores.
static BROWSER: Mutex<()> = Mutex::new(());

/// Colours of `capstan::emit::svg` (links, idlers, tree boxes).
const LINK_FILL: &str = capstan::emit::svg::LINK_FILL;
const TREE_FILL: &str = capstan::emit::svg::TREE_FILL;
const IDLER_FILL: &str = capstan::emit::svg::IDLER_FILL;

struct Peers {
    chromium: PathBuf,
    python: PathBuf,
}

fn peers() -> Option<Peers> {
    let chromium = require_peer("chromium", chromium())?;
    let python = require_peer("python with Pillow", python_with_pillow())?;
    Some(Peers { chromium, python })
}

/// `file://` URL of an absolute path (bytes outside [A-Za-z0-9/._~-] escaped).
fn file_url(p: &Path) -> String {
    let abs = p.canonicalize().unwrap();
    let mut url = String::from("file://");
    for b in abs.to_string_lossy().bytes() {
        if b.is_ascii_alphanumeric() || b"/._~-".contains(&b) {
            url.push(b as char);
        } else {
            url.push_str(&format!("%{b:02X}"));
        }
    }
    url
}

/// Runs headless chromium on `url` with a fresh profile in `dir`, at most
/// 60 s (GNU `timeout` kills the whole process group: chromium's helpers too).
fn headless(chromium: &Path, dir: &Path, window: (u32, u32), extra: &[&str], url: &str) -> Output {
    let _one = BROWSER.lock().unwrap_or_else(|e| e.into_inner());
    let profile = dir.join(format!(
        "profile-{}",
        extra.join("").replace(['-', '=', '/'], "")
    ));
    let _ = std::fs::remove_dir_all(&profile);
    std::fs::create_dir_all(&profile).unwrap();
    let mut args: Vec<String> = [
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-quic",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--hide-scrollbars",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    args.push(format!("--user-data-dir={}", profile.display()));
    args.push(format!("--window-size={},{}", window.0, window.1));
    args.extend(extra.iter().map(|s| s.to_string()));
    args.push(url.to_string());
    let mut cmd = match tool("timeout") {
        Some(t) => {
            let mut c = Command::new(t);
            c.args(["--kill-after=5", "60"]).arg(chromium);
            c
        }
        None => Command::new(chromium),
    };
    let out = cmd
        .args(&args)
        .stdin(Stdio::null())
        .output()
        .unwrap_or_else(|e| panic!("cannot run {}: {e}", chromium.display()));
    let _ = std::fs::remove_dir_all(&profile);
    out
}

fn screenshot(p: &Peers, dir: &Path, target: &Path, window: (u32, u32)) -> PathBuf {
    let shot = dir.join(format!(
        "{}.png",
        target.file_name().unwrap().to_string_lossy()
    ));
    let _ = std::fs::remove_file(&shot);
    let arg = format!("--screenshot={}", shot.display());
    let out = headless(&p.chromium, dir, window, &[&arg], &file_url(target));
    assert!(
        out.status.success() && shot.is_file(),
        "chromium screenshot of {}: {}",
        target.display(),
        describe(&out)
    );
    shot
}

fn dump_dom(p: &Peers, dir: &Path, target: &Path) -> String {
    let out = headless(
        &p.chromium,
        dir,
        (1280, 2000),
        &["--dump-dom"],
        &file_url(target),
    );
    assert!(
        out.status.success(),
        "chromium --dump-dom: {}",
        describe(&out)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// `png_check.py` facts; `colours` are (name, #rrggbb, x0, y0, x1, y1).
fn png_facts(p: &Peers, png: &Path, colours: &[(&str, &str, u32, u32, u32, u32)]) -> Value {
    let mut cmd = Command::new(&p.python);
    cmd.arg(repo_dir().join("tools/peers/png_check.py"))
        .arg(png);
    for (name, c, x0, y0, x1, y1) in colours {
        cmd.arg("--colour")
            .arg(format!("{name}={c}@{x0},{y0},{x1},{y1}"));
    }
    let out = cmd.stdin(Stdio::null()).output().unwrap();
    assert!(out.status.success(), "png_check: {}", describe(&out));
    serde_json::from_slice(&out.stdout).unwrap()
}

fn analysis(file: &str) -> Value {
    let out = capstan(&["analyze", file, "--format", "json"]);
    assert_eq!(out.status.code(), Some(0), "{}", describe(&out));
    serde_json::from_slice(&out.stdout).unwrap()
}

/// (links that are not the ground, idlers) of the analysis graph. The
/// ground is the link no thin edge enters.
fn vertex_kinds(v: &Value) -> (usize, usize) {
    let g = &v["graph"];
    let entered: Vec<&str> = g["edges"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|e| e["kind"] == "thin")
        .filter_map(|e| e["to"].as_str())
        .collect();
    let mut links = 0;
    let mut idlers = 0;
    for x in g["vertices"].as_array().unwrap() {
        match x["kind"].as_str() {
            Some("idler") => idlers += 1,
            _ if entered.contains(&x["name"].as_str().unwrap_or("")) => links += 1,
            _ => {}
        }
    }
    (links, idlers)
}

fn count_tag(text: &str, tag: &str) -> usize {
    text.matches(&format!("<{tag} ")).count()
}

/// The text of the `<svg … id="ID" …>…</svg>` element in `dom`.
fn svg_element<'a>(dom: &'a str, id: &str) -> &'a str {
    let at = dom
        .find(&format!("id=\"{id}\""))
        .unwrap_or_else(|| panic!("no #{id} in the DOM"));
    let start = dom[..at].rfind("<svg").expect("svg start");
    let end = dom[at..].find("</svg>").expect("svg end") + at;
    &dom[start..end]
}

/// Pixels a drawn shape gives at least: ellipses of 48×40 and boxes of
/// 44×32 or 56×32 cover ~1400 px or more with their label; the legend's
/// samples give under 600, so these bounds need the vertices themselves.
const PER_LINK: u64 = 1000;
const PER_IDLER: u64 = 700;

/// `capstan COMMAND FILE --format FORMAT -o OUT`, which must succeed.
fn render(command: &str, file: &str, format: &str, out: &std::path::Path) {
    let o = capstan(&[
        command,
        file,
        "--format",
        format,
        "-o",
        &out.display().to_string(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", describe(&o));
}

#[test]
fn html_report_screenshots_show_both_pictures() {
    let Some(p) = peers() else { return };
    let dir = scratch_dir("html_browser_report");
    for ex in ["tsai-lee-finger.urdf", "tsai-lee-example3.urdf"] {
        let f = example(ex);
        let v = analysis(&f);
        let html = dir.join(ex.replace(".urdf", ".html"));
        render("analyze", &f, "html", &html);
        let shot = screenshot(&p, &dir, &html, (1280, 2000));
        // Below the title and verdicts, anywhere across the page.
        let facts = png_facts(
            &p,
            &shot,
            &[
                ("link", LINK_FILL, 0, 150, 1280, 2000),
                ("idler", IDLER_FILL, 0, 150, 1280, 2000),
                ("tree", TREE_FILL, 0, 150, 1280, 2000),
            ],
        );
        assert_eq!(
            (facts["width"].as_u64(), facts["height"].as_u64()),
            (Some(1280), Some(2000))
        );
        assert!(
            facts["distinct_colours"].as_u64().unwrap() >= 200,
            "{ex}: {facts}"
        );
        assert!(
            facts["non_white_fraction"].as_f64().unwrap() > 0.05,
            "{ex}: {facts}"
        );
        let (links, idlers) = vertex_kinds(&v);
        let urdf = std::fs::read_to_string(&f).unwrap();
        let tree_links = count_tag(&urdf, "link") as u64 - 1;
        let c = &facts["counts"];
        assert!(
            c["link"].as_u64().unwrap() >= PER_LINK * links as u64,
            "{ex}: {facts}"
        );
        assert!(
            c["idler"].as_u64().unwrap() >= PER_IDLER * idlers as u64,
            "{ex}: {facts}"
        );
        assert!(
            c["tree"].as_u64().unwrap() >= PER_LINK * tree_links,
            "{ex}: {facts}"
        );
    }
}

#[test]
fn html_report_dom_has_every_vertex_and_edge() {
    let Some(p) = peers() else { return };
    let dir = scratch_dir("html_browser_dom");
    for ex in ["tsai-lee-finger.urdf", "tsai-lee-example3.urdf"] {
        let f = example(ex);
        let v = analysis(&f);
        let html = dir.join(ex.replace(".urdf", ".html"));
        render("analyze", &f, "html", &html);
        let dom = dump_dom(&p, &dir, &html);
        assert!(dom.contains("<table"), "{ex}: not the report:\n{dom}");
        let g = svg_element(&dom, "mechanism-graph");
        let nv = v["graph"]["vertices"].as_array().unwrap().len();
        let ne = v["graph"]["edges"].as_array().unwrap().len();
        assert_eq!(g.matches("class=\"vertex ").count(), nv, "{ex}");
        assert_eq!(g.matches("class=\"edge ").count(), ne, "{ex}");
        for kind in ["thin", "double", "heavy"] {
            let want = v["graph"]["edges"]
                .as_array()
                .unwrap()
                .iter()
                .filter(|e| e["kind"] == kind)
                .count();
            assert_eq!(
                g.matches(&format!("class=\"edge {kind}\"")).count(),
                want,
                "{ex} {kind}"
            );
        }
        let urdf = std::fs::read_to_string(&f).unwrap();
        let t = svg_element(&dom, "kinematic-tree");
        assert_eq!(
            t.matches("class=\"vertex ").count(),
            count_tag(&urdf, "link"),
            "{ex}"
        );
        assert_eq!(
            t.matches("class=\"edge ").count(),
            count_tag(&urdf, "joint"),
            "{ex}"
        );
        // The DH table has a row per chain joint of the JSON.
        let rows = v["equivalent_chain"]["chains"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c["rows"].as_array().unwrap().len())
            .sum::<usize>();
        let dh = &dom[dom.find("id=\"dh\"").unwrap()..];
        let dh = &dh[..dh.find("</section>").unwrap()];
        assert_eq!(
            dh.matches("<tr>").count(),
            rows + v["equivalent_chain"]["chains"].as_array().unwrap().len()
        );
    }
}

#[test]
fn svg_picture_loads_in_chromium() {
    let Some(p) = peers() else { return };
    let dir = scratch_dir("html_browser_svg");
    let f = example("tsai-lee-finger.urdf");
    let svg = dir.join("finger.svg");
    render("graph", &f, "svg", &svg);
    let text = std::fs::read_to_string(&svg).unwrap();
    let num = |key: &str, from: &str| -> f64 {
        let at = from.find(key).unwrap() + key.len();
        from[at..].split('"').next().unwrap().parse().unwrap()
    };
    let (w, h) = (num("width=\"", &text), num("height=\"", &text));
    let split = {
        let at = text.find("id=\"kinematic-tree\"").unwrap();
        num("translate(", &text[at..].replace(',', "\""))
    };
    let shot = screenshot(&p, &dir, &svg, (w.ceil() as u32, h.ceil() as u32));
    let (w, h, split) = (w as u32, h as u32, split as u32);
    let facts = png_facts(
        &p,
        &shot,
        &[
            ("graph_links", LINK_FILL, 0, 0, split, h),
            ("graph_idlers", IDLER_FILL, 0, 0, split, h),
            ("tree_in_graph", TREE_FILL, 0, 0, split, h),
            ("tree", TREE_FILL, split, 0, w, h),
            ("links_in_tree", LINK_FILL, split, 0, w, h),
        ],
    );
    assert!(
        facts["distinct_colours"].as_u64().unwrap() >= 100,
        "{facts}"
    );
    assert!(
        facts["non_white_fraction"].as_f64().unwrap() > 0.03,
        "{facts}"
    );
    let v = analysis(&f);
    let (links, idlers) = vertex_kinds(&v);
    let c = &facts["counts"];
    assert!(
        c["graph_links"].as_u64().unwrap() >= PER_LINK * links as u64,
        "{facts}"
    );
    assert!(
        c["graph_idlers"].as_u64().unwrap() >= PER_IDLER * idlers as u64,
        "{facts}"
    );
    assert!(c["tree"].as_u64().unwrap() >= PER_LINK * 3, "{facts}");
    // Anti-aliased blue edges can blend into the tree's colour here and there.
    assert!(c["tree_in_graph"].as_u64().unwrap() < PER_LINK, "{facts}");
    assert_eq!(c["links_in_tree"].as_u64(), Some(0), "{facts}");
}
