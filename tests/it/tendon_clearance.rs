//! T024, the tendon clearance rule (issue 16 part 2): a two-finger hand
//! whose first finger's proximal phalanx is too wide, so that the second
//! finger's tendon runs through it, against the same hand with the
//! phalanx at its true width; and every example stays clean.

use std::path::{Path, PathBuf};
use std::process::Command;

fn scratch(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("tendon_clearance")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

const INERTIAL: &str = r#"<inertial><mass value="0.05"/><inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/></inertial>"#;

/// Two fingers on a palm, side by side 30 mm apart along y, each with two
/// phalanges 40 mm long (joints about y) and one tendon over a pulley on
/// each joint. `width` is the y extent of finger `a`'s proximal box.
fn hand(width: f64) -> String {
    let mut s = String::from(
        "<?xml version=\"1.0\"?>\n<robot name=\"hand\" xmlns:capstan=\"urn:capstan:tendon:1\">\n",
    );
    s.push_str(&format!(
        "  <link name=\"palm\">{INERTIAL}<collision><origin xyz=\"-0.03 0.015 0\"/><geometry><box size=\"0.05 0.06 0.02\"/></geometry></collision></link>\n"
    ));
    for (f, y) in [("a", 0.0), ("b", 0.03)] {
        for (k, parent, x) in [(1, "palm".to_string(), 0.0), (2, format!("{f}1"), 0.04)] {
            let w = if f == "a" && k == 1 { width } else { 0.02 };
            let (jy, jx) = if k == 1 { (y, x) } else { (0.0, x) };
            s.push_str(&format!(
                "  <link name=\"{f}{k}\">{INERTIAL}<collision><origin xyz=\"0.02 0 0\"/><geometry><box size=\"0.04 {w} 0.02\"/></geometry></collision></link>\n"
            ));
            s.push_str(&format!(
                "  <joint name=\"j{f}{k}\" type=\"revolute\"><parent link=\"{parent}\"/><child link=\"{f}{k}\"/><origin xyz=\"{jx} {jy} 0\"/><axis xyz=\"0 1 0\"/><limit lower=\"-0.5\" upper=\"1.2\" effort=\"1\" velocity=\"1\"/></joint>\n"
            ));
            s.push_str(&format!(
                "  <capstan:drive joint=\"j{f}{k}\" name=\"m{f}{k}\"/>\n"
            ));
        }
        s.push_str(&format!(
            "  <capstan:pulley name=\"p{f}1\" joint=\"j{f}1\" radius=\"0.005\"/>\n  <capstan:pulley name=\"p{f}2\" joint=\"j{f}2\" radius=\"0.005\" fixed_to=\"{f}2\"/>\n"
        ));
        s.push_str(&format!(
            "  <capstan:tendon name=\"t{f}\" type=\"open\">\n    <capstan:wrap pulley=\"p{f}1\" sense=\"+\"/>\n    <capstan:wrap pulley=\"p{f}2\" sense=\"+\"/>\n  </capstan:tendon>\n"
        ));
    }
    s.push_str("</robot>\n");
    s
}

fn lint(path: &Path) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_capstan"))
        .arg("lint")
        .arg(path)
        .output()
        .expect("capstan runs");
    String::from_utf8_lossy(&out.stdout).into_owned() + &String::from_utf8_lossy(&out.stderr)
}

/// The line of finger `b`'s `<capstan:tendon>` (1-based).
fn tendon_line(text: &str, name: &str) -> usize {
    let needle = format!("<capstan:tendon name=\"{name}\"");
    text.lines().position(|l| l.contains(&needle)).unwrap() + 1
}

#[test]
fn too_wide_phalanx_in_the_next_fingers_path_is_t024() {
    let dir = scratch("wide");
    let text = hand(0.08);
    let path = dir.join("hand.urdf");
    std::fs::write(&path, &text).unwrap();
    let out = lint(&path);
    assert_eq!(out.matches("warning[T024]").count(), 1, "{out}");
    assert!(
        out.contains(
            "tendon `tb` passes through the collision geometry of link `a1` between pulleys `pb1` and `pb2` at the zero configuration"
        ),
        "{out}"
    );
    let at = format!("{}:{}:3", path.display(), tendon_line(&text, "tb"));
    assert!(out.contains(&at), "no {at} in\n{out}");
}

#[test]
fn true_width_phalanx_is_clean() {
    let dir = scratch("fixed");
    let path = dir.join("hand.urdf");
    std::fs::write(&path, hand(0.02)).unwrap();
    let out = lint(&path);
    assert!(!out.contains("T024"), "{out}");
    assert!(out.contains("All checks passed"), "{out}");
}

/// A phalanx that reaches the other finger only when that finger bends:
/// the finding names a configuration away from zero, within the limits.
#[test]
fn a_collision_found_only_away_from_zero_names_its_configuration() {
    let dir = scratch("bent");
    // A block under finger b's distal phalanx, 15 mm wide toward finger a
    // and just beyond its joint: clear of finger a's tendon at zero, in its
    // path when `jb2` bends.
    let text = hand(0.02).replace(
        "<link name=\"b2\">",
        "<link name=\"b2\"><collision><origin xyz=\"0.005 -0.015 -0.012\"/><geometry><box size=\"0.01 0.04 0.01\"/></geometry></collision>",
    );
    let path = dir.join("hand.urdf");
    std::fs::write(&path, &text).unwrap();
    let out = lint(&path);
    assert!(!out.contains("at the zero configuration"), "{out}");
    assert!(out.contains("warning[T024]: tendon `ta`"), "{out}");
    assert!(
        out.contains("link `b2` between pulleys `pa1` and `pa2` at "),
        "{out}"
    );
}

#[test]
fn every_example_is_clean() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples");
    let mut seen = 0;
    for e in std::fs::read_dir(&root).unwrap().flatten() {
        let p = e.path();
        if p.extension().is_some_and(|x| x == "urdf") {
            let out = lint(&p);
            assert!(!out.contains("T024"), "{}:\n{out}", p.display());
            seen += 1;
        }
    }
    assert!(seen >= 6, "only {seen} examples");
}
