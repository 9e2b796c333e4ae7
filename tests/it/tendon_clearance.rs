//! T024, the tendon clearance rule (issue 16 part 2): a two-finger hand
//! whose first finger's proximal phalanx is too wide, so that the second
//! finger's tendon runs through it, against the same hand with the
//! phalanx at its true width, as a box and as STL, OBJ and COLLADA meshes;
//! `--clearance-samples`; the bound past which it says it did not run
//! (X005); mimic joints following their leaders; and every example stays
//! clean.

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
    fingers(&["a", "b"], width)
}

/// `hand` with any number of fingers, 30 mm apart.
fn fingers(names: &[&str], width: f64) -> String {
    let mut s = String::from(
        "<?xml version=\"1.0\"?>\n<robot name=\"hand\" xmlns:capstan=\"urn:capstan:tendon:1\">\n",
    );
    s.push_str(&format!(
        "  <link name=\"palm\">{INERTIAL}<collision><origin xyz=\"-0.03 0.015 0\"/><geometry><box size=\"0.05 0.06 0.02\"/></geometry></collision></link>\n"
    ));
    for (i, f) in names.iter().enumerate() {
        let y = 0.03 * i as f64;
        for (k, parent, x) in [(1, "palm".to_string(), 0.0), (2, format!("{f}1"), 0.04)] {
            let w = if *f == "a" && k == 1 { width } else { 0.02 };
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
    lint_with(path, &[]).1
}

/// `capstan lint PATH FLAGS…`: exit status and output.
fn lint_with(path: &Path, flags: &[&str]) -> (i32, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_capstan"))
        .arg("lint")
        .arg(path)
        .args(flags)
        .output()
        .expect("capstan runs");
    let text =
        String::from_utf8_lossy(&out.stdout).into_owned() + &String::from_utf8_lossy(&out.stderr);
    (out.status.code().unwrap_or(-1), text)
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

/// The examples, and the four routed with via points (whose tendons, unlike
/// the examples' fixed ones, have segments to check).
#[test]
fn every_example_is_clean() {
    let repo = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut seen = 0;
    for dir in ["examples", "tests/data/mjcf/spatial"] {
        for e in std::fs::read_dir(repo.join(dir)).unwrap().flatten() {
            let p = e.path();
            if p.extension().is_some_and(|x| x == "urdf") {
                let out = lint(&p);
                assert!(!out.contains("T024"), "{}:\n{out}", p.display());
                seen += 1;
            }
        }
    }
    assert!(seen >= 10, "only {seen} examples");
}

/// Finger `a`'s proximal box replaced by the unit cube of `tests/data/mesh`
/// in format `ext`, scaled to `0.04 × width × 0.02` (copied beside the
/// file: a relative path).
fn mesh_hand(dir: &Path, ext: &str, width: f64) -> PathBuf {
    let data = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/mesh");
    std::fs::copy(
        data.join(format!("box.{ext}")),
        dir.join(format!("box.{ext}")),
    )
    .unwrap();
    let text = hand(0.02).replacen(
        "<box size=\"0.04 0.02 0.02\"/>",
        &format!("<mesh filename=\"box.{ext}\" scale=\"0.04 {width} 0.02\"/>"),
        1,
    );
    assert!(
        text.contains("<mesh"),
        "finger a's first box is the first one"
    );
    let path = dir.join("hand.urdf");
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn too_wide_mesh_phalanx_is_t024_in_each_format() {
    for ext in ["stl", "obj", "dae"] {
        let dir = scratch(&format!("mesh-wide-{ext}"));
        let out = lint(&mesh_hand(&dir, ext, 0.08));
        assert_eq!(out.matches("warning[T024]").count(), 1, "{ext}: {out}");
        assert!(
            out.contains("tendon `tb` passes through the collision geometry of link `a1` between pulleys `pb1` and `pb2` at the zero configuration"),
            "{ext}: {out}"
        );
    }
}

#[test]
fn true_width_mesh_phalanx_is_clean() {
    for ext in ["stl", "obj", "dae"] {
        let dir = scratch(&format!("mesh-fixed-{ext}"));
        let out = lint(&mesh_hand(&dir, ext, 0.02));
        assert!(!out.contains("T024"), "{ext}: {out}");
        assert!(out.contains("All checks passed"), "{ext}: {out}");
    }
}

/// A mesh that is missing is U028's (once), one that cannot be read is
/// left out: neither stops the check of the other shapes, nor is reported
/// by T024.
#[test]
fn a_missing_or_unreadable_mesh_is_left_out() {
    let dir = scratch("mesh-bad");
    let data = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/mesh");
    std::fs::copy(data.join("broken.stl"), dir.join("broken.stl")).unwrap();
    for (file, missing) in [("gone.stl", true), ("broken.stl", false)] {
        // Finger a's proximal box a bad mesh, finger b's still too wide
        // for finger a's tendon.
        let text = hand(0.02)
            .replacen(
                "<box size=\"0.04 0.02 0.02\"/>",
                &format!("<mesh filename=\"{file}\"/>"),
                1,
            )
            .replace(
                "<link name=\"b1\">",
                "<link name=\"b1\"><collision><origin xyz=\"0.02 -0.03 0\"/><geometry><box size=\"0.01 0.01 0.04\"/></geometry></collision>",
            );
        let path = dir.join("hand.urdf");
        std::fs::write(&path, &text).unwrap();
        let out = lint(&path);
        assert_eq!(
            out.matches("[U028]").count(),
            usize::from(missing),
            "{file}: {out}"
        );
        assert_eq!(out.matches("warning[T024]").count(), 1, "{file}: {out}");
        assert!(
            out.contains("tendon `ta`") && out.contains("link `b1`"),
            "{file}: {out}"
        );
    }
}

/// Finger `a` held straight (its first joint within ±0.05), and a 20 mm
/// cube on an arm 100 mm long that swings about y above finger `a`'s first
/// phalanx: the cube crosses that finger's tendon only while the arm's
/// joint `js` is within about (0.2, 0.8), never at 0 or at its limits ±1.
/// `mimic` is a `<mimic>` element for `js`, or empty.
fn swing(mimic: &str) -> String {
    let (s, c) = (0.5f64.sin() * 0.1, 0.5f64.cos() * 0.1);
    hand(0.02)
        .replacen(
            "<limit lower=\"-0.5\" upper=\"1.2\"",
            "<limit lower=\"-0.05\" upper=\"0.05\"",
            1,
        )
        .replace(
            "</robot>",
            &format!(
                "  <link name=\"arm\">{INERTIAL}<collision><origin xyz=\"{s} 0 {}\"/><geometry><box size=\"0.02 0.02 0.02\"/></geometry></collision></link>\n  <joint name=\"js\" type=\"revolute\"><parent link=\"palm\"/><child link=\"arm\"/><origin xyz=\"0.02 0 0.1\"/><axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>{mimic}</joint>\n  <capstan:drive joint=\"js\" name=\"ms\"/>\n</robot>",
                -c
            ),
        )
}

/// The value of joint `name` in the configuration a T024 message names.
fn value_in(out: &str, name: &str) -> f64 {
    let at = out
        .find(&format!("{name} = "))
        .unwrap_or_else(|| panic!("no {name} in {out}"));
    let rest = &out[at + name.len() + 3..];
    let end = rest
        .find(|c: char| !(c.is_ascii_digit() || c == '.' || c == '-' || c == 'e'))
        .unwrap();
    rest[..end].parse().unwrap()
}

#[test]
fn clearance_samples_set_the_random_configurations() {
    let dir = scratch("samples");
    let path = dir.join("hand.urdf");
    std::fs::write(&path, swing("")).unwrap();
    // Zero and the corners only: the cube is never in the way.
    let (_, none) = lint_with(&path, &["--clearance-samples", "0"]);
    assert!(!none.contains("T024"), "{none}");
    // The default 32 and 10,000 random configurations find it.
    for flags in [&[][..], &["--clearance-samples", "10000"][..]] {
        let (_, out) = lint_with(&path, flags);
        assert!(
            out.contains("warning[T024]: tendon `ta` passes through the collision geometry of link `arm` between pulleys `pa1` and `pa2` at "),
            "{flags:?}: {out}"
        );
        let js = value_in(&out, "js");
        assert!((0.15..0.85).contains(&js), "js = {js}: {out}");
    }
}

#[test]
fn clearance_samples_past_the_limit_are_refused() {
    let dir = scratch("samples-limit");
    let path = dir.join("hand.urdf");
    std::fs::write(&path, hand(0.02)).unwrap();
    let (code, out) = lint_with(&path, &["--clearance-samples", "10001"]);
    assert_eq!(code, 2, "{out}");
    assert!(
        out.contains(
            "--clearance-samples takes at most 10000 configurations (docs/limits.md), got 10001"
        ),
        "{out}"
    );
    let (code, out) = lint_with(&path, &["--clearance-samples", "10000"]);
    assert_eq!(code, 0, "{out}");
}

/// A mimic joint takes its leader's value: `js = 0.1 · jb1` never reaches
/// the cube's window (sampled on its own, `js` would: the test above), and
/// `js = 0.5 · jb1` does at `jb1`'s upper limit 1.2, which holding `js` at
/// zero would miss; an offset alone puts it there at every configuration.
#[test]
fn mimic_joints_follow_their_leaders() {
    let dir = scratch("mimic");
    let path = dir.join("hand.urdf");
    std::fs::write(&path, swing("<mimic joint=\"jb1\" multiplier=\"0.1\"/>")).unwrap();
    let (_, out) = lint_with(&path, &["--clearance-samples", "10000"]);
    assert!(!out.contains("T024"), "{out}");

    std::fs::write(&path, swing("<mimic joint=\"jb1\" multiplier=\"0.5\"/>")).unwrap();
    let (_, out) = lint_with(&path, &["--clearance-samples", "0"]);
    assert!(out.contains("warning[T024]: tendon `ta`"), "{out}");
    assert_eq!(value_in(&out, "jb1"), 1.2, "{out}");
    assert_eq!(value_in(&out, "js"), 0.6, "{out}");

    std::fs::write(
        &path,
        swing("<mimic joint=\"jb1\" multiplier=\"0\" offset=\"0.5\"/>"),
    )
    .unwrap();
    let (_, out) = lint_with(&path, &["--clearance-samples", "0"]);
    assert!(
        out.contains("link `arm` between pulleys `pa1` and `pa2` at js = 0.5\n"),
        "{out}"
    );
}

/// Fifty fingers (at least one segment each) and 20,000 more collision
/// boxes on the palm: past 1,000,000 segment–shape pairs the check is not
/// run, and X005 says so at the first tendon.
#[test]
fn past_the_pair_bound_x005_says_t024_did_not_run() {
    let dir = scratch("pairs");
    let names: Vec<String> = (0..50).map(|i| format!("f{i}_")).collect();
    let names: Vec<&str> = names.iter().map(String::as_str).collect();
    let boxes = "<collision><geometry><box size=\"0.001 0.001 0.001\"/></geometry></collision>"
        .repeat(20_000);
    let text = fingers(&names, 0.02).replacen("</link>", &format!("{boxes}</link>"), 1);
    let path = dir.join("hand.urdf");
    std::fs::write(&path, &text).unwrap();
    let start = std::time::Instant::now();
    let (_, out) = lint_with(&path, &["--color", "never"]);
    let took = start.elapsed();
    assert!(!out.contains("T024]"), "{out}");
    assert_eq!(out.matches("warning[X005]").count(), 1, "{out}");
    assert!(
        out.contains("tendon-clearance (T024) was not run: ")
            && out.contains("past its bound of 1000000"),
        "{out}"
    );
    let at = format!("{}:{}:3", path.display(), tendon_line(&text, "tf0_"));
    assert!(out.contains(&at), "no {at} in\n{out}");
    assert!(took.as_secs() < 20, "{took:?}");
}

/// A binary STL of a flat `n` × `n` grid of squares, two triangles each.
fn grid_stl(n: usize) -> Vec<u8> {
    let mut b = vec![0u8; 80];
    b.extend_from_slice(&((2 * n * n) as u32).to_le_bytes());
    let h = 0.01 / n as f32;
    for i in 0..n {
        for k in 0..n {
            let (x, y) = (i as f32 * h, k as f32 * h);
            let q = [[x, y], [x + h, y], [x + h, y + h], [x, y + h]];
            for t in [[0, 1, 2], [0, 2, 3]] {
                b.extend_from_slice(&[0u8; 12]);
                for v in t {
                    for c in [q[v][0], q[v][1], 0.0] {
                        b.extend_from_slice(&c.to_le_bytes());
                    }
                }
                b.extend_from_slice(&[0u8; 2]);
            }
        }
    }
    b
}

/// A 20,000-triangle collision mesh at 51 scales on the palm (each scale is
/// its own solid): past 1,000,000 mesh triangles the check is not run and
/// X005 says so at the first tendon, whatever the segment–shape pairs.
#[test]
fn past_the_triangle_bound_x005_says_t024_did_not_run() {
    let dir = scratch("triangles");
    std::fs::write(dir.join("grid.stl"), grid_stl(100)).unwrap();
    let meshes: String = (0..51)
        .map(|i| {
            let s = format!("1.{i:03}");
            format!(
                "<collision><origin xyz=\"-0.2 0 0\"/><geometry><mesh filename=\"grid.stl\" scale=\"{s} {s} {s}\"/></geometry></collision>"
            )
        })
        .collect();
    let text = hand(0.02).replacen("</link>", &format!("{meshes}</link>"), 1);
    let path = dir.join("hand.urdf");
    std::fs::write(&path, &text).unwrap();
    let (_, out) = lint_with(&path, &["--color", "never"]);
    assert!(!out.contains("T024]"), "{out}");
    assert_eq!(out.matches("warning[X005]").count(), 1, "{out}");
    assert!(
        out.contains("tendon-clearance (T024) was not run: ")
            && out.contains("triangles or more, past its bound of 1000000"),
        "{out}"
    );
    let at = format!("{}:{}:3", path.display(), tendon_line(&text, "ta"));
    assert!(out.contains(&at), "no {at} in\n{out}");
    // One scale fewer is 1,000,000 triangles: inside the bound, checked.
    let inside = text.replace("scale=\"1.050 1.050 1.050\"", "scale=\"1.000 1.000 1.000\"");
    assert_ne!(inside, text);
    std::fs::write(&path, &inside).unwrap();
    let (_, out) = lint_with(&path, &["--color", "never"]);
    assert!(!out.contains("X005"), "{out}");
}
