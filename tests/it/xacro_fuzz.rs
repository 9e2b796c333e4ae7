//! Fuzz-style differential test: random compositions of xacro features
//! (properties lazy and eager, arithmetic and math, strings, macros with
//! defaults, `^|` and block parameters, nested calls, if/unless,
//! xacro:element/attribute, comments) expanded by capstan and by the
//! reference xacro must give the same bytes, or both fail. Seeded, so a
//! failure names a reproducible case; the files are kept under target/.

use crate::common;

use common::peers::{peer_script, python, require_peer, scratch_dir};
use std::fmt::Write;
use std::process::{Command, Stdio};

/// A small deterministic generator (xorshift), so no dependency is needed.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        let mut x = self.0;
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        self.0 = x;
        x
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
    fn pick<'a>(&mut self, xs: &[&'a str]) -> &'a str {
        xs[self.below(xs.len())]
    }
}

fn expr(r: &mut Rng, props: &[String], depth: usize) -> String {
    let leaf = |r: &mut Rng| -> String {
        match r.below(5) {
            0 if !props.is_empty() => props[r.below(props.len())].clone(),
            1 => format!("{}", r.below(20)),
            2 => format!("{}.{}", r.below(5), r.below(1000)),
            3 => r.pick(&["pi", "1e-3", "0.1", "2.5", "-1"]).to_string(),
            _ => format!("{}", r.below(7) as f64 / 4.0),
        }
    };
    if depth == 0 {
        return leaf(r);
    }
    match r.below(8) {
        0 => format!(
            "({} + {})",
            expr(r, props, depth - 1),
            expr(r, props, depth - 1)
        ),
        1 => format!(
            "{} * {}",
            expr(r, props, depth - 1),
            expr(r, props, depth - 1)
        ),
        2 => format!(
            "({} - {})",
            expr(r, props, depth - 1),
            expr(r, props, depth - 1)
        ),
        3 => format!(
            "{}({})",
            r.pick(&["sin", "cos", "fabs", "radians", "floor"]),
            expr(r, props, depth - 1)
        ),
        6 => format!("sqrt(fabs({}))", expr(r, props, depth - 1)),
        4 => format!("{} / 4", expr(r, props, depth - 1)),
        5 => format!(
            "max({}, {})",
            expr(r, props, depth - 1),
            expr(r, props, depth - 1)
        ),
        _ => format!(
            "({} if {} > 1 else {})",
            expr(r, props, depth - 1),
            leaf(r),
            leaf(r)
        ),
    }
}

fn document(seed: u64) -> String {
    let mut r = Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1);
    let mut s = String::new();
    s.push_str("<?xml version=\"1.0\"?>\n<robot name=\"fuzz\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">\n");
    let mut props: Vec<String> = Vec::new();
    for i in 0..1 + r.below(5) {
        let name = format!("p{i}");
        let value = expr(&mut r, &props, 2);
        let lazy = if r.below(3) == 0 {
            " lazy_eval=\"false\""
        } else {
            ""
        };
        let _ = writeln!(
            s,
            "  <xacro:property name=\"{name}\" value=\"${{{value}}}\"{lazy}/>"
        );
        props.push(name);
    }
    if r.below(2) == 0 {
        let _ = writeln!(
            s,
            "  <xacro:property name=\"label\" value=\"{}\"/>",
            r.pick(&["arm", "finger_1", "'quoted'", "x y"])
        );
    }
    let _ = writeln!(
        s,
        "  <!-- {} -->",
        r.pick(&["a comment", "links follow", "ünïcode ✓"])
    );
    let _ = writeln!(
        s,
        "  <xacro:macro name=\"seg\" params=\"n len:=0.1 *shape mass:=^|1.5\">"
    );
    let _ = writeln!(s, "    <link name=\"seg_${{n}}\">");
    let _ = writeln!(
        s,
        "      <inertial><mass value=\"${{mass}}\"/><origin xyz=\"0 0 ${{len/2}}\"/></inertial>"
    );
    let _ = writeln!(
        s,
        "      <visual><geometry><xacro:insert_block name=\"shape\"/></geometry></visual>"
    );
    let _ = writeln!(s, "    </link>");
    let _ = writeln!(s, "  </xacro:macro>");
    let _ = writeln!(s, "  <xacro:macro name=\"pair\" params=\"a b\">");
    let _ = writeln!(
        s,
        "    <xacro:seg n=\"${{a}}\"><box size=\"${{b}} ${{b}} ${{b}}\"/></xacro:seg>"
    );
    let _ = writeln!(
        s,
        "    <xacro:seg n=\"${{a}}_2\" len=\"${{b*2}}\"><sphere radius=\"${{b}}\"/></xacro:seg>"
    );
    let _ = writeln!(s, "  </xacro:macro>");
    for k in 0..1 + r.below(4) {
        let e = expr(&mut r, &props, 1);
        match r.below(5) {
            0 => {
                let _ = writeln!(
                    s,
                    "  <xacro:seg n=\"{k}\" len=\"${{{e}}}\"><cylinder radius=\"0.01\" length=\"${{{e}}}\"/></xacro:seg>"
                );
            }
            1 => {
                let _ = writeln!(s, "  <xacro:pair a=\"q{k}\" b=\"${{fabs({e}) + 0.01}}\"/>");
            }
            2 => {
                let _ = writeln!(
                    s,
                    "  <xacro:if value=\"${{{e} > 0.5}}\">\n    <link name=\"if_{k}\"/>\n  </xacro:if>"
                );
                let _ = writeln!(
                    s,
                    "  <xacro:unless value=\"${{{e} > 0.5}}\">\n    <link name=\"unless_{k}\"/>\n  </xacro:unless>"
                );
            }
            3 => {
                let _ = writeln!(
                    s,
                    "  <xacro:element xacro:name=\"link\" name=\"el_{k}\"><xacro:attribute name=\"type\" value=\"t${{{e}}}\"/></xacro:element>"
                );
            }
            _ => {
                let _ = writeln!(
                    s,
                    "  <link name=\"text_{k}\"><note>v=${{{e}}} and $${{literal}}</note></link>"
                );
            }
        }
    }
    s.push_str("</robot>\n");
    s
}

#[test]
fn random_compositions_match_the_reference() {
    let Some(py) = require_peer("python with the reference xacro", python()) else {
        return;
    };
    let dir = scratch_dir("xacro_fuzz");
    let cases: u64 = std::env::var("CAPSTAN_XACRO_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(100);
    let mut mismatches = Vec::new();
    let mut both_ok = 0;
    for seed in 1..=cases {
        let file = dir.join(format!("case{seed}.urdf.xacro"));
        std::fs::write(&file, document(seed)).unwrap();
        let ours = Command::new(env!("CARGO_BIN_EXE_capstan"))
            .arg("expand")
            .arg(&file)
            .stdin(Stdio::null())
            .output()
            .unwrap();
        let theirs = Command::new(&py)
            .arg(peer_script("xacro.py"))
            .arg(&file)
            .stdin(Stdio::null())
            .output()
            .unwrap();
        match (ours.status.success(), theirs.status.success()) {
            (true, true) => {
                if ours.stdout != theirs.stdout {
                    mismatches.push(format!("seed {seed}: outputs differ ({})", file.display()));
                } else {
                    both_ok += 1;
                }
            }
            (false, false) => {
                if std::env::var_os("CAPSTAN_XACRO_FUZZ_VERBOSE").is_some() {
                    eprintln!(
                        "seed {seed}: both fail: {}",
                        String::from_utf8_lossy(&theirs.stderr)
                    );
                }
            }
            (o, t) => mismatches.push(format!(
                "seed {seed}: capstan {} but the reference {} ({}): {}{}",
                if o { "succeeds" } else { "fails" },
                if t { "succeeds" } else { "fails" },
                file.display(),
                String::from_utf8_lossy(&ours.stderr),
                String::from_utf8_lossy(&theirs.stderr)
            )),
        }
    }
    assert!(mismatches.is_empty(), "{}", mismatches.join("\n"));
    assert!(
        both_ok * 2 >= cases as usize,
        "most random cases should be valid xacro ({both_ok}/{cases})"
    );
}
