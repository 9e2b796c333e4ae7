//! The real-robot corpus (tests/corpus/, see its README): real robots from
//! public description repositories, each with an expectations file
//! (tests/corpus/robots/NAME.toml) that records the truth about it — its
//! exact lint errors, each a named real defect; that `capstan expand`
//! gives the reference xacro's bytes; what check_urdf says; whether MJCF
//! needs a flag; whether MuJoCo's own importer loads it. Where capstan is
//! known to be wrong today (issue 12's items), the file lists the bug under
//! `[[known]]`: the test tolerates it and prints it, and fails when the bug
//! is no longer observed ("stale: remove it"), so each fix must update the
//! file.

use crate::common;
use capstan::driver::session::Session;
use capstan::source::PackageResolver;
use common::mjcf::{Judge, Rng, check_with_mujoco, configs, judge_file};
use common::peers::*;
use serde::Deserialize;
use serde_json::{Value, json};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// How many robots the corpus must hold (issue 12: at least 30).
const MIN_ROBOTS: usize = 30;
/// How many of them MuJoCo's own importer must load (body poses compared):
/// 25 today; a robot whose expectations say `importer = true` fails on its
/// own, this guards against the comparison silently running on none.
const MIN_IMPORTER: usize = 20;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Spec {
    /// arm, gripper, hand, quadruped, humanoid, mobile base, …
    kind: String,
    /// `owner/name` of the public repository.
    source: String,
    /// The commit the files were taken from.
    commit: String,
    /// The licence (and the file that says it, where it is not the usual one).
    licence: String,
    /// The top-level file's path in the repository.
    path: String,
    /// Where it is installed, relative to tests/corpus (tools/corpus/import.py).
    file: String,
    /// Whether the file is xacro (default: a `.xacro` name). A `.urdf`
    /// that its own launch files run through xacro says `xacro = true`.
    xacro: Option<bool>,
    /// xacro args (`NAME:=VALUE`).
    #[serde(default)]
    args: Vec<String>,
    /// Why no mesh of this robot is copied (all are placeholders).
    #[serde(default)]
    placeholder_meshes: Option<String>,
    /// What urdfdom's check_urdf does with the (expanded) file.
    check_urdf: CheckUrdf,
    /// The exact lint errors: each a real defect.
    #[serde(default)]
    error: Vec<Defect>,
    /// capstan's known bugs on this robot (issue 12's items).
    #[serde(default)]
    known: Vec<Known>,
    mjcf: Mjcf,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct CheckUrdf {
    accepts: bool,
    why: Option<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Defect {
    code: String,
    count: usize,
    /// The defect, and which consumer refuses or misreads it.
    why: String,
}

#[derive(Debug, Deserialize, PartialEq, Eq, Clone, Copy)]
#[serde(rename_all = "kebab-case")]
enum What {
    /// capstan reports `count` errors `code` that are not defects.
    FalseError,
    /// A real defect capstan does not report (`count` findings; `code`
    /// names the rule that should, once it exists).
    MissedError,
    /// `capstan expand` differs from (or fails where) the reference xacro.
    Expand,
    /// `capstan convert --to mjcf` (with the flags below) refuses a model
    /// MuJoCo loads.
    Convert,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Known {
    /// The issue item, e.g. "12.3", or "new" for a bug found here.
    item: String,
    what: What,
    code: Option<String>,
    count: Option<usize>,
    why: String,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Mjcf {
    /// Flags `convert --to mjcf` needs.
    #[serde(default)]
    flags: Vec<String>,
    /// Why those flags (required when there are any).
    why: Option<String>,
    /// Whether a model MuJoCo compiles comes out (false only for a robot
    /// whose description is itself broken; `why` says how).
    #[serde(default = "yes")]
    converts: bool,
    /// Whether MuJoCo's own URDF importer loads the file (URIs made
    /// absolute, as a MuJoCo user must); when it does, body poses are
    /// compared.
    importer: bool,
    importer_why: Option<String>,
}

fn yes() -> bool {
    true
}

struct Robot {
    name: String,
    spec: Spec,
    top: PathBuf,
}

impl Robot {
    fn is_xacro(&self) -> bool {
        self.spec
            .xacro
            .unwrap_or(self.spec.file.ends_with(".xacro"))
    }

    /// The folder of the repository the robot comes from.
    fn source_dir(&self) -> PathBuf {
        let folder = self.spec.file.split('/').next().unwrap_or_default();
        corpus_dir().join(folder)
    }

    fn known(&self, what: What) -> impl Iterator<Item = &Known> {
        self.spec.known.iter().filter(move |k| k.what == what)
    }

    fn flags(&self) -> Vec<String> {
        let mut v: Vec<String> = self
            .spec
            .args
            .iter()
            .flat_map(|a| ["--arg".to_string(), a.clone()])
            .collect();
        v.extend(self.spec.mjcf.flags.iter().cloned());
        v
    }
}

fn corpus_dir() -> PathBuf {
    repo_dir().join("tests").join("corpus")
}

fn robots() -> Vec<Robot> {
    let dir = corpus_dir().join("robots");
    let mut paths: Vec<PathBuf> = std::fs::read_dir(&dir)
        .expect("tests/corpus/robots")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    paths.sort();
    paths
        .into_iter()
        .map(|p| {
            let text = std::fs::read_to_string(&p).expect("read spec");
            let spec: Spec =
                toml::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
            let name = p.file_stem().unwrap().to_string_lossy().into_owned();
            let top = corpus_dir().join(&spec.file);
            Robot { name, spec, top }
        })
        .collect()
}

/// capstan with no ROS environment: packages are found by the upward
/// package.xml search only, as on a machine without ROS.
fn capstan(args: &[&str], extra: &[String]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_capstan"))
        .args(args)
        .args(extra)
        .env_remove("ROS_PACKAGE_PATH")
        .env_remove("AMENT_PREFIX_PATH")
        .output()
        .expect("run capstan")
}

/// Error counts by code of `capstan lint` on the robot.
fn lint_errors(r: &Robot) -> BTreeMap<String, usize> {
    let top = r.top.to_string_lossy().into_owned();
    let args: Vec<String> = r
        .spec
        .args
        .iter()
        .flat_map(|a| ["--arg".to_string(), a.clone()])
        .collect();
    let out = capstan(&["lint", "--format", "json", "--no-config", &top], &args);
    let v: Value = serde_json::from_slice(&out.stdout)
        .unwrap_or_else(|e| panic!("{}: lint JSON: {e}\n{}", r.name, describe(&out)));
    let mut got = BTreeMap::new();
    for d in v["diagnostics"].as_array().expect("diagnostics") {
        if d["severity"] == json!("error") {
            *got.entry(d["code"].as_str().unwrap_or("?").to_string())
                .or_insert(0) += 1;
        }
    }
    got
}

#[test]
fn corpus_specs_are_complete() {
    let all = robots();
    assert!(all.len() >= MIN_ROBOTS, "{} robots", all.len());
    let readme = std::fs::read_to_string(corpus_dir().join("README.md")).expect("README");
    let mut bad = Vec::new();
    for r in &all {
        let s = &r.spec;
        let mut say = |m: String| bad.push(format!("{}: {m}", r.name));
        if !readme.contains(&format!("| {} |", r.name)) {
            say("not in tests/corpus/README.md's table (tools/corpus/import.py --table)".into());
        }
        if !r.top.is_file() || r.top.file_name() != Path::new(&s.path).file_name() {
            say(format!("no file {}", r.top.display()));
        }
        if s.commit.len() != 40 || !s.commit.bytes().all(|b| b.is_ascii_hexdigit()) {
            say(format!("commit `{}` is not a full hash", s.commit));
        }
        if !s.source.contains('/') || s.kind.is_empty() || s.licence.is_empty() {
            say("source, kind and licence must be given".into());
        }
        if !has_licence(&r.source_dir()) {
            say(format!("no licence file in {}", r.source_dir().display()));
        }
        let whys = s
            .error
            .iter()
            .map(|e| &e.why)
            .chain(s.known.iter().map(|k| &k.why));
        if whys.into_iter().any(|w| w.trim().is_empty()) {
            say("every error and known bug needs its reason".into());
        }
        if !s.mjcf.flags.is_empty() && s.mjcf.why.is_none() {
            say("mjcf flags without a reason".into());
        }
        if !s.mjcf.importer && s.mjcf.importer_why.is_none() {
            say("importer = false needs importer_why".into());
        }
        if !s.check_urdf.accepts && s.check_urdf.why.is_none() {
            say("check_urdf accepts = false needs why".into());
        }
        for k in &s.known {
            let counted = matches!(k.what, What::FalseError | What::MissedError);
            if counted && k.count.is_none() {
                say(format!("known {} ({:?}) needs a count", k.item, k.what));
            }
            if k.what == What::FalseError && k.code.is_none() {
                say(format!("known {} false error needs its code", k.item));
            }
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

/// A licence file (LICENSE*, COPYING*, LICENCE*) somewhere in the folder, or
/// a package.xml with a `<license>`.
fn has_licence(dir: &Path) -> bool {
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&d) else {
            continue;
        };
        for e in entries.filter_map(Result::ok) {
            let p = e.path();
            let n = e.file_name().to_string_lossy().to_ascii_uppercase();
            if p.is_dir() {
                stack.push(p);
                continue;
            }
            let licence_file = ["LICENSE", "LICENCE", "COPYING"]
                .iter()
                .any(|l| n.starts_with(l));
            let manifest = n == "PACKAGE.XML"
                && std::fs::read_to_string(&p).is_ok_and(|t| t.contains("<license"));
            if licence_file || manifest {
                return true;
            }
        }
    }
    false
}

/// What lint is expected to report today: the defects, plus the known false
/// errors, minus the known misses.
fn expected_today(r: &Robot) -> BTreeMap<String, usize> {
    let mut want: BTreeMap<String, usize> = BTreeMap::new();
    for e in &r.spec.error {
        *want.entry(e.code.clone()).or_insert(0) += e.count;
    }
    for k in r.known(What::FalseError) {
        let code = k.code.clone().unwrap_or_default();
        *want.entry(code).or_insert(0) += k.count.unwrap_or(0);
    }
    for k in r.known(What::MissedError) {
        if let Some(c) = &k.code {
            if let Some(n) = want.get_mut(c) {
                *n = n.saturating_sub(k.count.unwrap_or(0));
            }
        }
    }
    want.retain(|_, n| *n > 0);
    want
}

#[test]
fn corpus_lint_reports_exactly_the_real_defects() {
    let mut bad = Vec::new();
    let mut tolerated = Vec::new();
    for r in robots() {
        let got = lint_errors(&r);
        let want = expected_today(&r);
        if got != want {
            bad.push(format!(
                "{}: lint errors {got:?}, expected {want:?} (defects plus known false errors, minus known misses)",
                r.name
            ));
        }
        for k in r.known(What::FalseError) {
            let code = k.code.as_deref().unwrap_or("");
            let n = got.get(code).copied().unwrap_or(0);
            if n == 0 {
                bad.push(format!(
                    "{}: stale: known false error {code} (item {}) is no longer reported: remove it",
                    r.name, k.item
                ));
            } else {
                tolerated.push(format!(
                    "{}: {code} ×{n} (item {}): {}",
                    r.name, k.item, k.why
                ));
            }
        }
        for k in r.known(What::MissedError) {
            tolerated.push(format!(
                "{}: missed ×{} (item {}): {}",
                r.name,
                k.count.unwrap_or(0),
                k.item,
                k.why
            ));
        }
    }
    print_tolerated("lint", &tolerated);
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

fn print_tolerated(what: &str, lines: &[String]) {
    if !lines.is_empty() {
        eprintln!("corpus {what}: known capstan bugs tolerated:");
        for l in lines {
            eprintln!("  {l}");
        }
    }
}

/// The reference xacro's expansion of a xacro robot: Ok(text), or Err(stderr).
fn reference_xacro(py: &Path, r: &Robot, out: &Path) -> Result<String, String> {
    let search = format!("{}:{}", r.source_dir().display(), corpus_dir().display());
    let o = Command::new(py)
        .arg(peer_script("xacro.py"))
        .arg(&r.top)
        .args(&r.spec.args)
        .arg("-o")
        .arg(out)
        .env("CAPSTAN_PACKAGE_PATH", search)
        .env_remove("ROS_PACKAGE_PATH")
        .env_remove("AMENT_PREFIX_PATH")
        .output()
        .expect("run xacro.py");
    if o.status.success() {
        Ok(std::fs::read_to_string(out).expect("read expansion"))
    } else {
        Err(String::from_utf8_lossy(&o.stderr).into_owned())
    }
}

/// The URDF text a robot stands for: the reference expansion or the file.
fn urdf_text(py: &Path, r: &Robot, dir: &Path) -> String {
    if !r.is_xacro() {
        return std::fs::read_to_string(&r.top).expect("read urdf");
    }
    let out = dir.join(format!("{}.reference.urdf", r.name));
    reference_xacro(py, r, &out).unwrap_or_else(|e| panic!("{}: reference xacro: {e}", r.name))
}

#[test]
fn corpus_xacro_expands_like_the_reference_and_check_urdf_agrees() {
    let Some(py) = require_peer("python with the reference xacro", python()) else {
        return;
    };
    let Some(check_urdf) = require_peer("check_urdf", tool("check_urdf")) else {
        return;
    };
    let dir = scratch_dir("corpus_real_expand");
    let mut bad = Vec::new();
    let mut tolerated = Vec::new();
    for r in robots() {
        let text = urdf_text(&py, &r, &dir);
        let plain = dir.join(format!("{}.urdf", r.name));
        std::fs::write(&plain, &text).expect("write urdf");
        let accepted = Command::new(&check_urdf)
            .arg(&plain)
            .output()
            .expect("run check_urdf")
            .status
            .success();
        if accepted != r.spec.check_urdf.accepts {
            bad.push(format!("{}: check_urdf accepts: {accepted}", r.name));
        }
        if !r.is_xacro() {
            continue;
        }
        let ours = capstan(&["expand", &r.top.to_string_lossy()], &r.spec.args);
        let equal = ours.status.success() && ours.stdout == text.as_bytes();
        match (equal, r.known(What::Expand).next()) {
            (true, None) => {}
            (false, None) => bad.push(format!(
                "{}: capstan expand differs from the reference xacro: {}",
                r.name,
                first_difference(&ours, &text)
            )),
            (true, Some(k)) => bad.push(format!(
                "{}: stale: capstan expand now equals the reference (item {}): remove it",
                r.name, k.item
            )),
            (false, Some(k)) => {
                tolerated.push(format!("{}: expand (item {}): {}", r.name, k.item, k.why))
            }
        }
    }
    print_tolerated("expand", &tolerated);
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

fn first_difference(ours: &Output, reference: &str) -> String {
    if !ours.status.success() {
        return format!("capstan fails: {}", String::from_utf8_lossy(&ours.stderr));
    }
    let a = String::from_utf8_lossy(&ours.stdout);
    let line = a
        .lines()
        .zip(reference.lines())
        .position(|(x, y)| x != y)
        .unwrap_or(a.lines().count().min(reference.lines().count()));
    format!(
        "first difference at line {}: {:?} vs {:?}",
        line + 1,
        a.lines().nth(line),
        reference.lines().nth(line)
    )
}

/// The URDF with every mesh URI made an absolute path (MuJoCo's importer
/// reads neither `package://` nor `file://`), for MuJoCo's own import.
fn importer_copy(r: &Robot, text: &str, out: &Path) {
    let base = r.top.parent().expect("top dir");
    let resolver = PackageResolver::new();
    let mut s = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(i) = rest.find("filename=\"") {
        let (head, tail) = rest.split_at(i + "filename=\"".len());
        s.push_str(head);
        let end = tail.find('"').unwrap_or(tail.len());
        let uri = &tail[..end];
        match resolver.resolve_uri(uri, Some(base)) {
            Ok(p) if !uri.contains("${") => s.push_str(&p.to_string_lossy()),
            _ => s.push_str(uri),
        }
        rest = &tail[end..];
    }
    s.push_str(rest);
    std::fs::write(out, s).expect("write importer copy");
}

#[test]
fn corpus_converts_to_mjcf_that_mujoco_compiles_and_agrees_with_its_importer() {
    let Some(py) = require_peer("python with mujoco", python()) else {
        return;
    };
    let dir = scratch_dir("corpus_real_mjcf");
    let mut rng = Rng(0x2545_f491_4f6c_dd1d);
    let mut jobs = Vec::new();
    let mut bad = Vec::new();
    let mut tolerated = Vec::new();
    let mut judged = BTreeMap::new();
    for r in robots() {
        let out = dir.join(format!("{}.xml", r.name));
        let top = r.top.to_string_lossy().into_owned();
        let o = capstan(
            &[
                "convert",
                &top,
                "--to",
                "mjcf",
                "--color",
                "never",
                "-o",
                &out.to_string_lossy(),
            ],
            &r.flags(),
        );
        let known = r.known(What::Convert).next();
        match (o.status.success(), known, r.spec.mjcf.converts) {
            (true, Some(k), _) => bad.push(format!(
                "{}: stale: convert now succeeds (item {}): remove it",
                r.name, k.item
            )),
            (false, Some(k), _) => {
                tolerated.push(format!("{}: convert (item {}): {}", r.name, k.item, k.why));
                continue;
            }
            (false, None, false) => continue,
            (true, None, false) => bad.push(format!(
                "{}: converts although its expectations say it cannot",
                r.name
            )),
            (false, None, true) => {
                bad.push(format!("{}: convert failed: {}", r.name, describe(&o)));
                continue;
            }
            (true, None, true) => {}
        }
        let mut session = Session::default();
        session.expand.args = r
            .spec
            .args
            .iter()
            .filter_map(|a| a.split_once(":=").map(|(n, v)| (n.into(), v.into())))
            .collect();
        let robot = session.load_file(&r.top).robot.expect("robot");
        let urdf = dir.join(format!("{}.importer.urdf", r.name));
        importer_copy(&r, &urdf_text(&py, &r, &dir), &urdf);
        jobs.push(json!({"name": r.name, "mjcf": out, "urdf": urdf,
            "configs": configs(&robot, &mut rng)}));
        judged.insert(r.name.clone(), r);
    }
    let res = check_with_mujoco(&py, &dir, jobs);
    let mut compared = 0;
    for f in res["files"].as_array().expect("files") {
        let name = f["name"].as_str().unwrap_or("?");
        let r = &judged[name];
        // Mimic equalities must hold the model finite, but their residual is
        // not judged here: mjcf_check.py's stimulus (0.05 N·m on each
        // leader) is sized for grippers, and on the 4 g fingers of a
        // humanoid it exceeds what MuJoCo's soft equality holds (measured
        // 0.25 rad on unitree_h1_2). mjcf_peers.rs judges the residual on
        // example-robot-data's grippers.
        let j = Judge {
            mimic_tol: None,
            compare_mass: !has_placeholders(r),
        };
        let (b, loaded) = judge_file(f, &j);
        bad.extend(b);
        compared += usize::from(loaded);
        if loaded != r.spec.mjcf.importer {
            bad.push(format!(
                "{name}: MuJoCo's importer loaded: {loaded} ({})",
                f["importer"]["error"]
            ));
        }
    }
    print_tolerated("mjcf", &tolerated);
    eprintln!(
        "corpus mjcf: {} robots converted and compiled, {compared} compared with MuJoCo's importer",
        judged.len()
    );
    assert!(
        bad.is_empty(),
        "MuJoCo {}:\n{}",
        res["mujoco"],
        bad.join("\n")
    );
    assert!(
        compared >= MIN_IMPORTER,
        "only {compared} robots compared with MuJoCo's importer"
    );
}

/// Whether any mesh of the robot's repository folder is a placeholder.
fn has_placeholders(r: &Robot) -> bool {
    r.spec.placeholder_meshes.is_some() || r.source_dir().join("PLACEHOLDERS.txt").is_file()
}
