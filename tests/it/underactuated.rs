//! Version 1.1 in capstan's analysis (issue 13): the restrained verdict on
//! hand-made pairs on both sides of the boundary (a spring added or removed
//! flips it) with its certificate checked, and G, H and the equilibrium
//! under commands (slack open tendons included) against the independent
//! reference `common/equilibrium.rs` to 1e-10 on generated mechanisms.

use crate::common;

use capstan::analysis::Analysed;
use capstan::coupling::statics::{Command as CCommand, equilibrium};
use capstan::diag::Severity;
use capstan::driver::session::Session;
use common::equilibrium::{Command, compliance, posture_map, solve};
use common::mech11::Mech;
use nalgebra::{DMatrix, DVector};

/// The analysis of `urdf` and its error codes.
fn analyse(name: &str, urdf: &str) -> (Analysed, Vec<String>) {
    let mut s = Session::default();
    let loaded = s.load_text(format!("{name}.urdf"), None, urdf.to_string(), false);
    let report = s.analysis(&loaded).expect("extension");
    let codes = report
        .diagnostics()
        .iter()
        .filter(|d| d.severity == Severity::Error)
        .map(|d| d.code.as_str().to_string())
        .collect();
    (report, codes)
}

const LINK: &str = r#"<inertial><mass value="0.1"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial>"#;

/// A two-joint planar finger: `extension` is the capstan part.
fn finger(extension: &str) -> String {
    format!(
        r#"<?xml version="1.0"?>
<robot name="f" xmlns:capstan="urn:capstan:tendon:1">
  <link name="base"/><link name="l1">{LINK}</link><link name="l2">{LINK}</link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0.05 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <capstan:pulley name="p1" joint="j1" radius="0.01"/>
  <capstan:pulley name="p2" joint="j2" radius="0.008" fixed_to="l2"/>
  <capstan:pulley name="q1" joint="j1" radius="0.01" fixed_to="l1"/>
{extension}
</robot>
"#
    )
}

const FLEXOR: &str = r#"<capstan:tendon name="flexor" type="open"><capstan:wrap pulley="p1" sense="+"/><capstan:wrap pulley="p2" sense="+"/><capstan:actuator name="m"/></capstan:tendon>"#;
const ENDLESS: &str = r#"<capstan:tendon name="loop" type="endless"><capstan:wrap pulley="p1" sense="+"/><capstan:wrap pulley="p2" sense="+"/><capstan:actuator name="m"/></capstan:tendon>"#;
const J1_ONLY: &str = r#"<capstan:tendon name="t1" type="open"><capstan:wrap pulley="q1" sense="+"/><capstan:actuator name="m1"/></capstan:tendon>"#;

fn spring(joint: &str, k: f64) -> String {
    format!(r#"<capstan:spring joint="{joint}" stiffness="{k}"/>"#)
}

/// The certificate of a verdict "not restrained": C x = 0, K x = 0, M x ≥ 0
/// on open rows and = 0 on the others, x ≠ 0.
fn check_certificate(an: &Analysed) -> Vec<f64> {
    let c = an.coupling().expect("coupling");
    let st = an.statics().expect("1.1 statics");
    let x = st.restraint.direction.clone().expect("certificate");
    let xv = DVector::from_column_slice(&x);
    assert!(xv.amax() > 0.0, "x = 0");
    assert!((&c.constraints * &xv).amax() <= 1e-12, "C x ≠ 0");
    for (k, v) in st.springs.stiffness.iter().zip(&x) {
        assert!(*k == 0.0 || *v == 0.0, "a spring resists x = {x:?}");
    }
    let mx = &c.m * &xv;
    for (i, inp) in c.inputs.iter().enumerate() {
        if inp.kind == capstan::coupling::InputKind::Open {
            assert!(mx[i] >= -1e-12, "an open tendon resists x: {mx}");
        } else {
            assert!(mx[i].abs() <= 1e-12, "a two-way input resists x: {mx}");
        }
    }
    x
}

#[test]
fn a_spring_added_or_removed_flips_restrained() {
    // (extension, restrained, the joints the certificate moves)
    let cases: Vec<(String, bool, Vec<usize>)> = vec![
        (
            format!("{FLEXOR}{}{}", spring("j1", 0.2), spring("j2", 0.1)),
            true,
            vec![],
        ),
        (format!("{FLEXOR}{}", spring("j1", 0.2)), false, vec![1]),
        (format!("{FLEXOR}{}", spring("j2", 0.1)), false, vec![0]),
        (format!("{FLEXOR}{}", spring("j2", 0.0)), false, vec![0, 1]),
        (format!("{ENDLESS}{}", spring("j2", 0.1)), true, vec![]),
        (
            format!(
                "{ENDLESS}<capstan:tendon name=\"x\" type=\"open\" stiffness=\"100\"><capstan:wrap pulley=\"q1\" sense=\"+\"/><capstan:actuator name=\"m1\"/></capstan:tendon>"
            ),
            false,
            vec![0, 1],
        ),
        (format!("{J1_ONLY}{}", spring("j1", 0.3)), true, vec![]),
        (format!("{J1_ONLY}{}", spring("j2", 0.3)), false, vec![0]),
    ];
    for (k, (ext, restrained, moving)) in cases.iter().enumerate() {
        let (an, codes) = analyse(&format!("case{k}"), &finger(ext));
        let st = an.statics().expect("1.1 statics");
        assert_eq!(st.restraint.restrained, *restrained, "case {k}: {ext}");
        let t014 = codes.iter().any(|c| c == "T014");
        assert_eq!(t014, !restrained, "case {k}: codes {codes:?}");
        if !restrained {
            let x = check_certificate(&an);
            let moves: Vec<usize> = (0..x.len()).filter(|&j| x[j] != 0.0).collect();
            assert_eq!(&moves, moving, "case {k}: x = {x:?}");
            let msg = an
                .diagnostics()
                .iter()
                .find(|d| d.code.as_str() == "T014")
                .map(|d| d.message.clone())
                .unwrap_or_default();
            assert!(msg.contains("not restrained"), "{msg}");
            for j in moving {
                assert!(msg.contains(&format!("j{} = ", j + 1)), "{msg}");
            }
        } else {
            assert!(st.restraint.direction.is_none());
        }
    }
}

#[test]
fn underactuated_by_design_has_no_lint_error_and_names_the_spring_motions() {
    let (an, codes) = analyse(
        "finger",
        &finger(&format!(
            "{FLEXOR}{}{}",
            spring("j1", 0.2),
            spring("j2", 0.1)
        )),
    );
    assert!(codes.is_empty(), "{codes:?}");
    let c = an.coupling().unwrap();
    assert!(!c.controllability.controllable);
    let st = an.statics().unwrap();
    assert_eq!(st.restraint.underactuation, 1);
    assert_eq!(st.restraint.spring_set.len(), 1);
    // The motion the springs set is the one the tendon does not see.
    let x = DVector::from_column_slice(&st.restraint.spring_set[0]);
    assert!((&c.m * &x).amax() <= 1e-12, "{x}");
    assert_eq!(st.restraint.spring_set[0], vec![-0.8, 1.0]);
}

#[test]
fn a_version_1_file_has_no_statics() {
    let (an, _) = analyse("v1", &finger(FLEXOR));
    assert!(an.statics().is_none());
}

/// capstan's analysis of a generated 1.1 mechanism, its θ joints by name.
fn capstan_of(m: &Mech) -> Option<Analysed> {
    let (an, codes) = analyse(&m.name, &m.urdf());
    assert!(
        codes.iter().all(|c| c == "T014"),
        "{}: {codes:?}\n{}",
        m.name,
        m.urdf()
    );
    an.coupling()?;
    Some(an)
}

fn to_capstan(c: &Command) -> CCommand {
    match *c {
        Command::Force(f) => CCommand::Force(f),
        Command::Elastic { s, stiffness } => CCommand::Elastic { s, stiffness },
        Command::Length(s) => CCommand::Length(s),
    }
}

/// The joint order of capstan's θ equals the generator's.
fn same_columns(an: &Analysed, m: &Mech) {
    let c = an.coupling().unwrap();
    let want = m.inputs();
    let rows: Vec<Vec<f64>> = want.iter().map(|i| i.row.clone()).collect();
    let mm = DMatrix::from_fn(rows.len(), m.columns().len(), |i, j| rows[i][j]);
    assert_eq!(c.m.shape(), mm.shape(), "{}", m.name);
    assert!((&c.m - &mm).amax() <= 1e-15, "{}: M", m.name);
}

#[test]
fn g_and_h_equal_the_reference() {
    let (mut g_n, mut h_n) = (0, 0);
    for seed in 0..300 {
        let m = Mech::generate(seed);
        let Some(an) = capstan_of(&m) else { continue };
        same_columns(&an, &m);
        let c = an.coupling().unwrap();
        // A generated mechanism with no 1.1 item is a version 1 file.
        let Some(st) = an.statics() else { continue };
        let k = DVector::from_column_slice(&st.springs.stiffness);
        assert_eq!(st.springs.stiffness, m.springs().0, "{}", m.name);
        assert_eq!(st.springs.rest, m.springs().1, "{}", m.name);
        let g_ref = compliance(&k, &c.m, &m.c());
        assert_eq!(
            st.compliance.is_some(),
            g_ref.is_some(),
            "{}: G exists",
            m.name
        );
        if let (Some(g), Some(r)) = (&st.compliance, &g_ref) {
            let d = (g - r).amax();
            assert!(
                d <= 1e-10 * (1.0 + r.amax()),
                "{}: G differs by {d:e}",
                m.name
            );
            g_n += 1;
        }
        let h_ref = posture_map(&k, &c.m, &m.c());
        assert_eq!(
            st.posture_map.is_some(),
            h_ref.is_some(),
            "{}: H exists",
            m.name
        );
        if let (Some(h), Some(r)) = (&st.posture_map, &h_ref) {
            let d = (h - r).amax();
            assert!(
                d <= 1e-10 * (1.0 + r.amax()),
                "{}: H differs by {d:e}",
                m.name
            );
            h_n += 1;
        }
    }
    eprintln!("G compared on {g_n} mechanisms, H on {h_n}");
    assert!(g_n >= 50 && h_n >= 50, "G {g_n}, H {h_n}");
}

#[test]
fn equilibria_equal_the_reference_slack_tendons_included() {
    let (mut n, mut slack, mut lengths) = (0, 0, 0);
    for seed in 0..300 {
        let m = Mech::generate(seed);
        let Some(cmds) = m.commands(seed) else {
            continue;
        };
        let Some(an) = capstan_of(&m) else { continue };
        let c = an.coupling().unwrap();
        let Some(st) = an.statics() else { continue };
        let want = solve(&m.problem(&cmds)).unwrap();
        let ours: Vec<CCommand> = cmds.iter().map(to_capstan).collect();
        let got =
            equilibrium(c, &st.springs, &ours).unwrap_or_else(|e| panic!("{}: {e:?}", m.name));
        let d = (DVector::from_column_slice(&got.theta) - &want.theta).amax();
        assert!(d <= 1e-10, "{}: θ differs by {d:e}", m.name);
        for (i, (a, b)) in got.tension.iter().zip(&want.tension).enumerate() {
            assert!(
                (a - b).abs() <= 1e-8 * (1.0 + b.abs()),
                "{}: tension {i}: {a} vs {b}",
                m.name
            );
        }
        assert_eq!(got.taut, want.taut, "{}", m.name);
        slack += usize::from(got.taut.iter().any(|t| !t));
        n += 1;
        // The same posture held by lengths: every force input of a tendon
        // held at the length it reached (inextensible), where that leaves
        // the posture unique.
        let held: Vec<Command> = cmds
            .iter()
            .zip(m.inputs())
            .zip(&want.length)
            .map(|((c, info), s)| match c {
                Command::Force(_) if info.tendon.is_some() && !info.open => Command::Length(*s),
                other => *other,
            })
            .collect();
        if let Ok(want2) = solve(&m.problem(&held)) {
            let ours: Vec<CCommand> = held.iter().map(to_capstan).collect();
            let got2 = equilibrium(c, &st.springs, &ours)
                .unwrap_or_else(|e| panic!("{} held: {e:?}", m.name));
            let d = (DVector::from_column_slice(&got2.theta) - &want2.theta).amax();
            assert!(d <= 1e-10, "{} held lengths: θ differs by {d:e}", m.name);
            lengths += 1;
        }
    }
    eprintln!("{n} equilibria, {slack} with a slack tendon, {lengths} under held lengths");
    assert!(
        n >= 150 && slack >= 15 && lengths >= 30,
        "{n} {slack} {lengths}"
    );
}

/// The finger closed by the flexor against two springs, with an open
/// elastic extensor on its own pulleys under a position actuator.
fn finger_with_extensor() -> String {
    finger(&format!(
        r#"{FLEXOR}{}{}
  <capstan:pulley name="e1" joint="j1" radius="0.01"/>
  <capstan:pulley name="e2" joint="j2" radius="0.008" fixed_to="l2"/>
  <capstan:tendon name="ext" type="open" stiffness="500"><capstan:wrap pulley="e1" sense="-"/><capstan:wrap pulley="e2" sense="-"/><capstan:actuator name="e" control="position"/></capstan:tendon>"#,
        spring("j1", 0.2),
        spring("j2", 0.1)
    ))
}

/// The folder of the CLI test's files (kept across calls).
fn cli_dir() -> std::path::PathBuf {
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("underactuated_cli");
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// `capstan analyze FILE --format json` with extra arguments.
fn analyze_json(name: &str, urdf: &str, extra: &[&str]) -> serde_json::Value {
    let dir = cli_dir();
    let path = dir.join(format!("{name}.urdf"));
    std::fs::write(&path, urdf).unwrap();
    let mut args = vec!["analyze", path.to_str().unwrap(), "--format", "json"];
    args.extend_from_slice(extra);
    let out = common::capstan(&args);
    assert!(
        out.status.code() == Some(0),
        "{name}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

fn vector(v: &serde_json::Value) -> Vec<f64> {
    v.as_array()
        .unwrap_or_else(|| panic!("not an array: {v}"))
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// Issue 13 item 3: `analyze --tension` and `--length` give the rest
/// posture the reference gives, slack tendons included, and the document
/// carries the springs, the verdict, G and H.
#[test]
fn analyze_tension_and_length_give_the_reference_equilibrium() {
    let urdf = finger_with_extensor();
    let a = [0.01, 0.008];
    let e = [-0.01, -0.008];
    let problem = |flex: Command, ext: Command| {
        common::equilibrium::Problem::new(&[0.2, 0.1], &[0.0, 0.0])
            .input(&a, true, flex)
            .input(&e, true, ext)
    };
    // (arguments, the flexor's and extensor's commands, the extensor slack)
    let elastic = |s| Command::Elastic {
        s,
        stiffness: 500.0,
    };
    let cases: Vec<(Vec<&str>, Command, Command, bool)> = vec![
        (
            vec!["--tension", "flexor=2"],
            Command::Force(2.0),
            elastic(0.0),
            false,
        ),
        (
            vec!["--tension", "flexor=2", "--length", "ext=-0.003"],
            Command::Force(2.0),
            elastic(-0.003),
            true,
        ),
        (
            vec!["--length", "flexor=0.004", "ext=-0.01"],
            Command::Length(0.004),
            elastic(-0.01),
            true,
        ),
        (
            vec!["--length", "flexor=0.004", "ext=-0.002"],
            Command::Length(0.004),
            elastic(-0.002),
            false,
        ),
    ];
    for (args, flex, ext, slack) in cases {
        let v = analyze_json("finger_ext", &urdf, &args);
        assert_eq!(v["restrained"], true, "{args:?}");
        assert_eq!(v["controllable"], false, "{args:?}");
        // The extensor is the flexor reversed: one motion the inputs do not set.
        assert_eq!(v["underactuation"], 1, "{args:?}");
        let want = solve(&problem(flex, ext)).unwrap();
        let eq = &v["equilibrium"];
        assert!(eq["error"].is_null(), "{args:?}: {eq}");
        let theta = vector(&eq["theta"]);
        let d = (DVector::from_column_slice(&theta) - &want.theta).amax();
        assert!(d <= 1e-10, "{args:?}: θ {theta:?} vs {}", want.theta);
        let f = vector(&eq["tensions"]);
        for (got, w) in f.iter().zip(&want.tension) {
            assert!(
                (got - w).abs() <= 1e-8 * (1.0 + w.abs()),
                "{args:?}: {f:?} vs {:?}",
                want.tension
            );
        }
        assert_eq!(eq["taut"][1], want.taut[1], "{args:?}: {eq}");
        assert_eq!(
            !want.taut[1], slack,
            "{args:?}: the case is not what it claims"
        );
        if slack {
            assert_eq!(f[1], 0.0, "{args:?}: a slack tendon carries nothing");
        }
    }
    // The flexor alone: θ = G f with G = K⁻¹ aᵀ, and H = K⁻¹aᵀ (a K⁻¹ aᵀ)⁻¹.
    let v = analyze_json(
        "finger",
        &finger(&format!(
            "{FLEXOR}{}{}",
            spring("j1", 0.2),
            spring("j2", 0.1)
        )),
        &["--tension", "flexor=2"],
    );
    let g: Vec<Vec<f64>> = v["compliance"]
        .as_array()
        .unwrap()
        .iter()
        .map(vector)
        .collect();
    assert!(
        (g[0][0] - 0.05).abs() < 1e-15 && (g[1][0] - 0.08).abs() < 1e-15,
        "{g:?}"
    );
    let h: Vec<Vec<f64>> = v["posture_map"]
        .as_array()
        .unwrap()
        .iter()
        .map(vector)
        .collect();
    assert!(
        (h[0][0] - 0.05 / 0.00114).abs() < 1e-9 && (h[1][0] - 0.08 / 0.00114).abs() < 1e-9,
        "{h:?}"
    );
    let theta = vector(&v["equilibrium"]["theta"]);
    assert!(
        (theta[0] - 0.1).abs() < 1e-15 && (theta[1] - 0.16).abs() < 1e-15,
        "{theta:?}"
    );
    // A name that is no input is a usage error.
    let dir = cli_dir();
    let path = dir.join("finger_ext.urdf");
    let out = common::capstan(&["analyze", path.to_str().unwrap(), "--tension", "nope=1"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("`nope` is not an input"), "{stderr}");
    // Text, YAML and HTML show the same equilibrium.
    for (format, needle) in [
        ("text", "equilibrium under flexor tension 2"),
        ("yaml", "equilibrium:"),
        ("html", "Equilibrium under flexor tension 2"),
    ] {
        let out = common::capstan(&[
            "analyze",
            path.to_str().unwrap(),
            "--format",
            format,
            "--tension",
            "flexor=2",
        ]);
        let s = String::from_utf8_lossy(&out.stdout);
        assert!(s.contains(needle), "{format}: no `{needle}`:\n{s}");
    }
}

/// Issue 13 item 5: a controller gets the springs, the verdict, G and H in
/// `convert --to yaml`'s parameter file (an underactuated coupling is no
/// fixed ratio a `<mimic>` could hold), equal to the analysis; a version-1
/// file's parameters have none of them.
#[test]
fn the_controller_parameters_carry_the_springs_g_and_h() {
    use yaml_rust2::{Yaml, YamlLoader};
    let params = |name: &str, urdf: &str| -> Yaml {
        let path = cli_dir().join(format!("{name}.urdf"));
        std::fs::write(&path, urdf).unwrap();
        let out = common::capstan(&["convert", path.to_str().unwrap(), "--to", "yaml"]);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let docs = YamlLoader::load_from_str(&String::from_utf8_lossy(&out.stdout)).unwrap();
        docs[0]["capstan_coupling_controller"]["ros__parameters"].clone()
    };
    let nums = |y: &Yaml| -> Vec<f64> {
        y.as_vec()
            .unwrap_or_else(|| panic!("not a list: {y:?}"))
            .iter()
            .map(|v| v.as_f64().or_else(|| v.as_i64().map(|i| i as f64)).unwrap())
            .collect()
    };
    let same = |y: &Yaml, m: &DMatrix<f64>, what: &str| {
        assert_eq!(y["rows"].as_i64(), Some(m.nrows() as i64), "{what}");
        assert_eq!(y["cols"].as_i64(), Some(m.ncols() as i64), "{what}");
        let data = nums(&y["data"]);
        for (k, v) in data.iter().enumerate() {
            let want = m[(k / m.ncols(), k % m.ncols())];
            assert!(
                (v - want).abs() <= 1e-12 * want.abs().max(1.0),
                "{what}[{k}]: {v} vs {want}"
            );
        }
    };
    let urdf = finger_with_extensor();
    let (an, codes) = analyse("params_extensor", &urdf);
    assert!(codes.is_empty(), "{codes:?}");
    let st = an.statics().expect("a 1.1 file has statics");
    let p = params("params_extensor", &urdf);
    assert_eq!(p["restrained"].as_bool(), Some(st.restraint.restrained));
    assert_eq!(nums(&p["joint_stiffness"]), st.springs.stiffness);
    assert_eq!(nums(&p["joint_spring_reference"]), st.springs.rest);
    let g = st.compliance.as_ref().expect("G exists for the finger");
    same(&p["G"], g, "G");
    // H exists only where held lengths set a posture: absent here, present
    // (and equal) for the one-tendon file of T022 whose golden holds it.
    assert!(
        st.posture_map.is_none() && p["H"].is_badvalue(),
        "{:?}",
        p["H"]
    );
    let t022 = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/bad/tendon/T022-spring-outside-analysis.urdf"),
    )
    .unwrap();
    let (an, _) = analyse("params_t022", &t022);
    let h = an.statics().and_then(|s| s.posture_map.clone()).expect("H");
    same(&params("params_t022", &t022)["H"], &h, "H");
    let v1 = params("params_v1", &finger(FLEXOR));
    for key in [
        "restrained",
        "joint_stiffness",
        "joint_spring_reference",
        "G",
        "H",
    ] {
        assert!(
            v1[key].is_badvalue(),
            "{key} in a version-1 file's parameters"
        );
    }
}

/// Issue 13 item 5: `convert --to urdf` writes a `<mimic>` only for a
/// fixed ratio. One flexor closing two sprung joints couples them through
/// the springs, which no `<mimic>` can say: C006 names both joints and the
/// output has no mimic; a 1.1 finger whose inputs set both joints gets no
/// C006.
#[test]
fn an_underactuated_coupling_is_said_not_mimicked() {
    let convert = |name: &str, urdf: &str| {
        let path = cli_dir().join(format!("{name}.urdf"));
        std::fs::write(&path, urdf).unwrap();
        let out = common::capstan(&["convert", path.to_str().unwrap(), "--to", "urdf"]);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        (
            String::from_utf8_lossy(&out.stdout).into_owned(),
            String::from_utf8_lossy(&out.stderr).into_owned(),
        )
    };
    let sprung = finger(&format!(
        "{FLEXOR}{}{}",
        spring("j1", 0.2),
        spring("j2", 0.1)
    ));
    let (urdf, err) = convert("mimic_underactuated", &sprung);
    assert!(err.contains("C006") && err.contains("`j1`, `j2`"), "{err}");
    assert!(!urdf.contains("<mimic"), "{urdf}");
    // The extensor of `finger_with_extensor` runs parallel to the flexor
    // (rank 1): still underactuated. A tendon on j1 alone gives rank 2.
    let (_, err) = convert("mimic_extensor", &finger_with_extensor());
    assert!(err.contains("C006"), "{err}");
    let full = finger(&format!(
        "{FLEXOR}{J1_ONLY}{}{}",
        spring("j1", 0.2),
        spring("j2", 0.1)
    ));
    let (_, err) = convert("mimic_full_rank", &full);
    assert!(!err.contains("C006"), "{err}");
}
