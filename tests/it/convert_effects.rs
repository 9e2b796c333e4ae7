//! Every rule's declared effect on each output (`diag::codes`: blocks,
//! repairable, degrades, none) is what `capstan convert` does with the
//! rule's own doc example (the one `capstan rule CODE` prints): converted
//! to MJCF, loaded in MuJoCo (peer); to URDF, parsed by check_urdf (peer);
//! to parameters where the example has the tendon extension.
//!
//! What the test expects is worked out from the registry alone: the lint
//! findings of the example and each one's declared effect. A degrading
//! finding must leave out the part it names (counted in the MJCF against
//! the example) and come out as a warning saying "left out of the MJCF"; a
//! degrading finding about no such part (a bad number outside any
//! transmission or visual) must block.

use crate::common;

use capstan::diag::codes::{Effect, Flag, Output, Part};
use capstan::diag::{Diagnostic, Severity};
use capstan::driver::session::Session;
use capstan::lint::{CheckUrdf, Rule, all_rules};
use common::peers::{python, require_peer, tool};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output as Run};

fn scratch(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("convert_effects")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A rule's example written as `example.urdf`, with its lint findings.
struct Case {
    rule: &'static Rule,
    dir: PathBuf,
    text: String,
    findings: Vec<Diagnostic>,
}

impl Case {
    fn file(&self) -> PathBuf {
        self.dir.join("example.urdf")
    }

    fn convert(&self, to: &str, out: &Path, flags: &[&str]) -> Run {
        let file = self.file();
        let mut args = vec![
            "convert",
            file.to_str().unwrap(),
            "--to",
            to,
            "--color",
            "never",
            "-o",
            out.to_str().unwrap(),
        ];
        args.extend(flags);
        common::capstan(&args)
    }

    fn errors(&self) -> impl Iterator<Item = &Diagnostic> {
        self.findings
            .iter()
            .filter(|d| d.severity == Severity::Error)
    }

    fn has_extension(&self) -> bool {
        self.text.contains("urn:capstan:tendon:1")
    }

    /// Whether the finding lies inside an element of one of `parts`
    /// (found by the example's text: between `<visual` and `</visual>`, …).
    fn inside(&self, d: &Diagnostic, parts: &[Part]) -> bool {
        let Some(at) = d.span.map(|s| s.start as usize) else {
            return parts.iter().any(|p| !p.anchored());
        };
        parts.iter().any(|p| match p {
            Part::Actuator => {
                within(&self.text, at, "<transmission", "</transmission>")
                    || within(&self.text, at, "<ros2_control", "</ros2_control>")
            }
            Part::Visual | Part::Colour => within(&self.text, at, "<visual", "</visual>"),
            Part::Limit | Part::Equality => within(&self.text, at, "<joint", "</joint>"),
            Part::RobotName | Part::LaterMaterials | Part::Constraint | Part::ExtraMaterials => {
                true
            }
        })
    }
}

/// Whether byte `at` of `text` is between an `open` and the next `close`.
fn within(text: &str, at: usize, open: &str, close: &str) -> bool {
    let mut from = 0;
    while let Some(i) = text[from..].find(open) {
        let start = from + i;
        let end = text[start..].find(close).map_or(text.len(), |j| start + j);
        if (start..end).contains(&at) {
            return true;
        }
        from = start + open.len();
    }
    false
}

/// Every rule's example, in a folder of `test`'s own (the tests run in
/// parallel processes).
fn cases(test: &str) -> Vec<Case> {
    let mut out = Vec::new();
    for r in all_rules() {
        let Some(text) = r.example() else { continue };
        let dir = scratch(&format!("{test}/{}", r.code.as_str()));
        std::fs::write(dir.join("example.urdf"), &text).unwrap();
        let mut s = Session::default();
        let loaded = s.load_file(&dir.join("example.urdf"));
        let findings = s.lint(&loaded);
        assert!(
            findings.iter().any(|d| d.code == r.code),
            "{}: its example does not trigger it",
            r.code
        );
        out.push(Case {
            rule: r,
            dir,
            text,
            findings,
        });
    }
    assert!(out.len() >= 60, "only {} examples", out.len());
    out
}

/// A finding's effect on `out`: its code's, except that a mesh lint cannot
/// find (U028, no effect itself: the MJCF writer resolves meshes on its
/// own) is one the writer cannot find either, which it reports as M005,
/// repairable by `--skip-bad-meshes`.
fn effect(d: &Diagnostic, out: Output) -> Effect {
    if out == Output::Mjcf && d.code == capstan::diag::codes::MESH_NOT_FOUND {
        return capstan::diag::codes::MJCF_MESH.effect(out);
    }
    d.code.effect(out)
}

/// What the registry says converting `c` must do to `out` with the repair
/// flags `on`: `Err(codes)` = blocked by those codes.
fn expected(c: &Case, out: Output, on: &[Flag]) -> Result<(), Vec<String>> {
    // Errors, and findings of any severity of a code that needs a repair
    // flag (U025's virtual links are warnings that still block MJCF).
    let blockers: Vec<String> = c
        .findings
        .iter()
        .filter(|d| {
            d.severity == Severity::Error || matches!(effect(d, out), Effect::Repairable(_))
        })
        .filter(|d| match effect(d, out) {
            Effect::Blocks => true,
            Effect::Repairable(f) => !on.contains(&f),
            Effect::Degrades(parts) => out == Output::Mjcf && !c.inside(d, parts),
            Effect::None => false,
        })
        .map(|d| match effect(d, out) == d.code.effect(out) {
            true => d.code.as_str().to_string(),
            false => "M005".to_string(),
        })
        .collect();
    if blockers.is_empty() {
        Ok(())
    } else {
        Err(blockers)
    }
}

fn flags_of(c: &Case) -> Vec<Flag> {
    let mut v: Vec<Flag> = c
        .findings
        .iter()
        .filter_map(|d| match effect(d, Output::Mjcf) {
            Effect::Repairable(f) => Some(f),
            _ => None,
        })
        .collect();
    v.sort_by_key(|f| f.as_str());
    v.dedup();
    v
}

fn stderr(o: &Run) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// A refused conversion: exit 1, no file, the blocking codes as errors.
fn check_blocked(c: &Case, o: &Run, out: &Path, codes: &[String], bad: &mut Vec<String>) {
    let err = stderr(o);
    if o.status.code() != Some(1) || out.exists() {
        bad.push(format!(
            "{}: {codes:?} block, but convert exited {:?} (output written: {}):\n{err}",
            c.rule.code,
            o.status.code(),
            out.exists()
        ));
        return;
    }
    // A blocking warning (a repairable code's, U025's virtual links) is
    // shown as a warning; the refusal itself is the error.
    for code in codes {
        let shown = |sev: &str| err.contains(&format!("{sev}[{code}]"));
        if !shown("error") && !shown("warning") {
            bad.push(format!(
                "{}: refused without error[{code}]:\n{err}",
                c.rule.code
            ));
        }
    }
}

fn count(text: &str, pat: &str) -> usize {
    text.matches(pat).count()
}

/// The MJCF leaves out what each degrading finding names, and says so.
fn check_degraded(c: &Case, mjcf: &str, err: &str, bad: &mut Vec<String>) {
    for d in &c.findings {
        let Effect::Degrades(parts) = d.code.effect(Output::Mjcf) else {
            continue;
        };
        // A code's effect is what its errors do.
        if d.severity != Severity::Error {
            continue;
        }
        if d.severity == Severity::Error && !err.contains(&format!("warning[{}]", d.code)) {
            bad.push(format!(
                "{}: no warning[{}] for a degrading finding:\n{err}",
                c.rule.code, d.code
            ));
        }
        let Some(part) = parts.iter().find(|p| c.inside(d, std::slice::from_ref(p))) else {
            continue;
        };
        if !err.contains("left out of the MJCF") {
            bad.push(format!(
                "{}: {} left {part:?} out without saying so:\n{err}",
                c.rule.code, d.code
            ));
        }
        let x = &c.text;
        let absent = match part {
            // Fewer actuators than the input's sources of them (its
            // transmissions, drives and tendon actuators), or none to leave.
            Part::Actuator => {
                let sources = count(x, "<transmission")
                    + count(x, "<capstan:drive")
                    + count(x, "<capstan:actuator");
                sources == 0 || count(mjcf, "<motor") < sources
            }
            Part::Visual => count(mjcf, "group=\"1\"") < count(x, "<visual"),
            Part::Colour => {
                count(mjcf, " rgba=") + count(mjcf, " material=") < count(x, "<material")
            }
            Part::Limit => {
                count(mjcf, " range=") + count(mjcf, "actuatorfrcrange")
                    < count(x, "type=\"revolute\"")
                        + count(x, "type=\"prismatic\"")
                        + count(x, "effort=")
            }
            Part::Equality => count(mjcf, "polycoef") < count(x, "<mimic"),
            Part::RobotName => mjcf.contains("model=\"example\""),
            Part::LaterMaterials => count(mjcf, "<material") < count(x, "<material name"),
            Part::Constraint => true,
            Part::ExtraMaterials => {
                count(mjcf, " rgba=") + count(mjcf, " material=") < count(x, "<material")
            }
        };
        if !absent {
            bad.push(format!(
                "{}: {} declares it leaves out {part:?}, but the MJCF has it:\n{mjcf}",
                c.rule.code, d.code
            ));
        }
    }
}

/// Converts every example to MJCF (with and without the repair flags)
/// and returns the files MuJoCo must load.
fn mjcf_outcomes(cases: &[Case], bad: &mut Vec<String>) -> Vec<(String, PathBuf)> {
    let mut to_load = Vec::new();
    for c in cases {
        let flags = flags_of(c);
        let mut runs = vec![(Vec::new(), "plain")];
        if !flags.is_empty() {
            runs.push((flags.clone(), "flags"));
        }
        for (on, tag) in runs {
            let out = c.dir.join(format!("{tag}.xml"));
            let args: Vec<&str> = on.iter().map(|f| f.as_str()).collect();
            let o = c.convert("mjcf", &out, &args);
            match expected(c, Output::Mjcf, &on) {
                Err(codes) => check_blocked(c, &o, &out, &codes, bad),
                Ok(()) if !o.status.success() || !out.exists() => bad.push(format!(
                    "{} ({tag}): the registry says MJCF is written, convert exited {:?}:\n{}",
                    c.rule.code,
                    o.status.code(),
                    stderr(&o)
                )),
                Ok(()) => {
                    let mjcf = std::fs::read_to_string(&out).unwrap();
                    check_degraded(c, &mjcf, &stderr(&o), bad);
                    to_load.push((format!("{} ({tag})", c.rule.code), out));
                }
            }
        }
    }
    to_load
}

fn mujoco_loads(py: &Path, files: &[(String, PathBuf)], bad: &mut Vec<String>) -> usize {
    let script = common::peers::repo_dir().join("tools/peers/mujoco_load.py");
    let out = Command::new(py)
        .arg(script)
        .args(files.iter().map(|(_, p)| p))
        .output()
        .unwrap();
    let mut loaded = 0;
    for line in String::from_utf8_lossy(&out.stdout).lines() {
        let v: Value = serde_json::from_str(line).unwrap();
        let file = v["file"].as_str().unwrap_or("?");
        let name = files
            .iter()
            .find(|(_, p)| Path::new(file) == p)
            .map_or(file, |(n, _)| n.as_str());
        if v["ok"] == true {
            loaded += 1;
        } else {
            bad.push(format!("{name}: MuJoCo refuses the MJCF: {}", v["error"]));
        }
    }
    loaded
}

#[test]
fn every_rule_example_converts_to_mjcf_as_its_code_declares() {
    let Some(py) = require_peer("python with mujoco", python()) else {
        return;
    };
    let cases = cases("mjcf");
    let mut bad = Vec::new();
    let files = mjcf_outcomes(&cases, &mut bad);
    let loaded = mujoco_loads(&py, &files, &mut bad);
    assert!(bad.is_empty(), "{}", bad.join("\n\n"));
    assert_eq!(loaded, files.len(), "every written MJCF must load");
    // Each kind of effect is exercised by some example.
    let kinds = |e: fn(Effect) -> bool| cases.iter().any(|c| e(c.rule.code.effect(Output::Mjcf)));
    assert!(kinds(|e| e == Effect::Blocks));
    assert!(kinds(|e| matches!(e, Effect::Repairable(_))));
    assert!(kinds(|e| matches!(e, Effect::Degrades(_))));
    assert!(kinds(|e| e == Effect::None));
    assert!(loaded >= 30, "only {loaded} MJCF files loaded");
}

/// check_urdf's exit status on `file`, its output discarded; `None` when
/// it has not finished in 20 s.
fn judge(check_urdf: &Path, file: &Path) -> Option<std::process::ExitStatus> {
    use std::process::Stdio;
    let mut child = Command::new(check_urdf)
        .arg(file)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    crate::common::wait_at_most(&mut child, std::time::Duration::from_secs(20))
}

#[test]
fn every_rule_example_converts_to_urdf_and_parameters_as_its_code_declares() {
    let Some(check_urdf) = require_peer("check_urdf", tool("check_urdf")) else {
        return;
    };
    let mut bad = Vec::new();
    let mut parsed = 0;
    for c in cases("urdf") {
        let out = c.dir.join("out.urdf");
        let o = c.convert("urdf", &out, &[]);
        match expected(&c, Output::Urdf, &[]) {
            Err(codes) => check_blocked(&c, &o, &out, &codes, &mut bad),
            Ok(()) if !o.status.success() => bad.push(format!(
                "{}: the registry says URDF is written, convert exited {:?}:\n{}",
                c.rule.code,
                o.status.code(),
                stderr(&o)
            )),
            Ok(()) => {
                // The writer copies the input's own defects: check_urdf
                // judges the output as it judges the input.
                let (Some(run), Some(input)) =
                    (judge(&check_urdf, &out), judge(&check_urdf, &c.file()))
                else {
                    // check_urdf prints a cyclic tree forever (U011's
                    // doc): nothing to compare.
                    continue;
                };
                // A `.urdf` that uses xacro (U034) is written from its
                // expansion: the output is the repaired file, which
                // check_urdf must accept.
                if c.findings
                    .iter()
                    .any(|d| d.code == capstan::diag::codes::UNEXPANDED_XACRO)
                {
                    if !run.success() {
                        bad.push(format!(
                            "{}: check_urdf refuses the expanded output",
                            c.rule.code
                        ));
                    }
                    parsed += 1;
                    continue;
                }
                if run.success() != input.success() {
                    bad.push(format!(
                        "{}: check_urdf accepts the input: {}, the output: {}",
                        c.rule.code,
                        input.success(),
                        run.success()
                    ));
                }
                let doc = c.rule.check_urdf;
                if doc != CheckUrdf::NotApplicable
                    && c.errors().all(|d| d.code == c.rule.code)
                    && run.success() != (doc == CheckUrdf::Accepts)
                {
                    bad.push(format!(
                        "{}: check_urdf on the output: {doc:?} expected",
                        c.rule.code
                    ));
                }
                parsed += 1;
            }
        }
        if !c.has_extension() {
            continue;
        }
        let out = c.dir.join("out.yaml");
        let o = c.convert("yaml", &out, &[]);
        match expected(&c, Output::Yaml, &[]) {
            Err(codes) => check_blocked(&c, &o, &out, &codes, &mut bad),
            Ok(()) if !o.status.success() => bad.push(format!(
                "{}: the registry says parameters are written, convert exited {:?}:\n{}",
                c.rule.code,
                o.status.code(),
                stderr(&o)
            )),
            Ok(()) => {
                let text = std::fs::read_to_string(&out).unwrap();
                if yaml_rust2::YamlLoader::load_from_str(&text).is_err() {
                    bad.push(format!("{}: the parameters are not YAML", c.rule.code));
                }
            }
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n\n"));
    assert!(parsed >= 30, "only {parsed} URDF outputs");
}

/// What docs/rules.md says MuJoCo's own URDF importer does with each rule's
/// example (`src/lint/consumers.rs`: "refuses …" or not) is what it does.
#[test]
fn mujoco_own_import_of_every_example_is_as_documented() {
    let Some(py) = require_peer("python with mujoco", python()) else {
        return;
    };
    let mut files = Vec::new();
    let mut said = Vec::new();
    for c in cases("import") {
        let Some(k) = capstan::lint::consumers::of(c.rule.code) else {
            continue;
        };
        // Judged where the example has no finding of another rule that
        // MuJoCo refuses (many minimal examples also have a massless link).
        let refused = |d: &Diagnostic| {
            capstan::lint::consumers::of(d.code).is_some_and(|o| o.mujoco.starts_with("refuses"))
        };
        let other = c
            .findings
            .iter()
            .any(|d| d.code != c.rule.code && refused(d));
        if k.mujoco.starts_with("never sees it") || other {
            continue;
        }
        files.push((c.rule.code.as_str().to_string(), c.file()));
        said.push((c.file(), k.mujoco.starts_with("refuses"), k.mujoco));
    }
    let script = common::peers::repo_dir().join("tools/peers/mujoco_load.py");
    let out = Command::new(&py)
        .arg(script)
        .args(files.iter().map(|(_, p)| p))
        .output()
        .unwrap();
    let mut bad = Vec::new();
    let mut seen = 0;
    for line in String::from_utf8_lossy(&out.stdout).lines() {
        let v: Value = serde_json::from_str(line).unwrap();
        let file = PathBuf::from(v["file"].as_str().unwrap_or("?"));
        let Some((_, refuses, text)) = said.iter().find(|(p, _, _)| *p == file) else {
            continue;
        };
        seen += 1;
        let name = &files.iter().find(|(_, p)| *p == file).unwrap().0;
        if (v["ok"] != true) != *refuses {
            bad.push(format!(
                "{name}: docs say MuJoCo {text:?}; its import gave ok={} ({})",
                v["ok"], v["error"]
            ));
        }
    }
    assert_eq!(seen, files.len(), "every example was loaded");
    assert!(seen >= 20, "only {seen} examples judged");
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

/// The four models of issue 12 item 2 that `convert --to mjcf` refused
/// although MuJoCo loads them: a mimic joint with a command interface
/// (R008, MoveIt's panda), a non-numeric `<mechanicalReduction>` (R002 +
/// U026, pybullet's xArm: R002 now says it is not a number), a zero-radius
/// visual sphere (U027, pybullet's laikago; with and without `--no-visual`)
/// and an uncontrollable tendon mechanism (T014). Each converts, says what
/// it left out, and MuJoCo loads the result.
#[test]
fn the_issue_models_convert_and_load() {
    let Some(py) = require_peer("python with mujoco", python()) else {
        return;
    };
    let dir = scratch("issue-models");
    let robot = r#"<?xml version="1.0"?>
<robot name="r">
  <link name="base"/>
  <link name="a">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <visual><geometry><sphere radius="0"/></geometry></visual>
    <visual><geometry><box size="0.1 0.1 0.1"/></geometry></visual>
  </link>
  <link name="b">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="j1"/></joint>
  <transmission name="t1">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="j1"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="m1"><mechanicalReduction>fifty</mechanicalReduction></actuator>
  </transmission>
  <ros2_control name="rc" type="system">
    <hardware><plugin>mock_components/GenericSystem</plugin></hardware>
    <joint name="j1"><command_interface name="position"/><state_interface name="position"/></joint>
    <joint name="j2"><command_interface name="position"/><state_interface name="position"/></joint>
  </ros2_control>
</robot>
"#;
    let file = dir.join("robot.urdf");
    std::fs::write(&file, robot).unwrap();
    let lint = common::capstan(&["lint", "--color", "never", file.to_str().unwrap()]);
    let lint_out = String::from_utf8_lossy(&lint.stdout).into_owned() + &stderr(&lint);
    for want in ["R002", "U026", "U027", "R008"] {
        assert!(
            lint_out.contains(&format!("[{want}]")),
            "{want}:\n{lint_out}"
        );
    }
    assert!(
        lint_out.contains("has a <mechanicalReduction> that is not a number"),
        "{lint_out}"
    );
    assert!(
        !lint_out.contains("has no <mechanicalReduction>"),
        "{lint_out}"
    );
    let t014 =
        common::peers::repo_dir().join("tests/bad/tendon/T014-mechanism-not-controllable.urdf");
    let mut files = Vec::new();
    for (name, input, flags) in [
        ("plain", file.clone(), vec![]),
        ("no-visual", file.clone(), vec!["--no-visual"]),
        ("t014", t014.clone(), vec![]),
    ] {
        let out = dir.join(format!("{name}.xml"));
        let mut args = vec![
            "convert",
            input.to_str().unwrap(),
            "--to",
            "mjcf",
            "--color",
            "never",
            "-o",
            out.to_str().unwrap(),
        ];
        args.extend(flags);
        let o = common::capstan(&args);
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(0), "{name}:\n{err}");
        assert!(!err.contains("error["), "{name}:\n{err}");
        if name == "t014" {
            assert!(err.contains("warning[T014]"), "{err}");
        } else {
            for w in ["R002", "R008"] {
                assert!(err.contains(&format!("warning[{w}]")), "{name} {w}:\n{err}");
            }
            assert!(err.contains("left out of the MJCF"), "{name}:\n{err}");
            let mjcf = std::fs::read_to_string(&out).unwrap();
            assert!(!mjcf.contains("size=\"0\""), "{mjcf}");
        }
        files.push((name.to_string(), out));
    }
    // T014 never blocks URDF or the parameters either.
    for to in ["urdf", "yaml"] {
        let out = dir.join(format!("t014.{to}"));
        let o = common::capstan(&[
            "convert",
            t014.to_str().unwrap(),
            "--to",
            to,
            "--color",
            "never",
            "-o",
            out.to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(0), "{to}:\n{}", stderr(&o));
    }
    let mut bad = Vec::new();
    assert_eq!(mujoco_loads(&py, &files, &mut bad), files.len(), "{bad:?}");
}
