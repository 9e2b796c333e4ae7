//! docs/rules.md is generated from the rules' doc comments; this fails when
//! it is stale. `CAPSTAN_UPDATE_DOCS=1 cargo test --test it rules_doc` rewrites it.

use std::path::Path;

#[test]
fn docs_rules_md_is_current() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/rules.md");
    let want = capstan::lint::rules_markdown();
    if std::env::var_os("CAPSTAN_UPDATE_DOCS").is_some() {
        std::fs::write(&path, &want).unwrap();
        return;
    }
    let have = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        have == want,
        "docs/rules.md is stale: run `CAPSTAN_UPDATE_DOCS=1 cargo test --test it rules_doc` (or `capstan rule --format markdown > docs/rules.md`)"
    );
}

#[test]
fn rule_lookup_by_code_name_and_case() {
    use capstan::lint::{RENAMED, all_rules, find_rule};
    for r in all_rules() {
        assert_eq!(
            find_rule(r.code.as_str()).map(|x| x.code.as_str()),
            Some(r.code.as_str())
        );
        assert_eq!(find_rule(r.name).map(|x| x.code), Some(r.code));
        assert_eq!(
            find_rule(&r.code.as_str().to_ascii_lowercase()).map(|x| x.code.as_str()),
            Some(r.code.as_str())
        );
    }
    for (old, new) in RENAMED {
        assert_eq!(
            find_rule(old).map(|r| r.code.as_str()),
            Some(*new),
            "renamed code {old} must resolve"
        );
    }
    assert!(find_rule("Z999").is_none());
}

/// Every rule says, in docs/rules.md, what a finding does to each `convert`
/// output and what each consumer does with the same input (issue 12 item 2);
/// the urdfdom line agrees with what `tests/it/rules.rs` checks against the
/// real check_urdf.
#[test]
fn every_rule_documents_its_effects_and_the_consumers() {
    use capstan::lint::{CheckUrdf, all_rules, consumers};
    let md = capstan::lint::rules_markdown();
    let mut bad = Vec::new();
    for r in all_rules() {
        let Some(c) = consumers::of(r.code) else {
            bad.push(format!("{}: no entry in src/lint/consumers.rs", r.code));
            continue;
        };
        for (who, s) in [
            ("urdfdom", c.urdfdom),
            ("ros2_control", c.ros2_control),
            ("MuJoCo", c.mujoco),
            ("Gazebo", c.gazebo),
        ] {
            if s.trim().is_empty() {
                bad.push(format!("{}: nothing said for {who}", r.code));
            }
        }
        let refuses = c.urdfdom.starts_with("refuses");
        match r.check_urdf {
            CheckUrdf::Rejects if !refuses => bad.push(format!(
                "{}: check_urdf rejects the example, the urdfdom line says: {}",
                r.code, c.urdfdom
            )),
            CheckUrdf::Accepts if refuses => bad.push(format!(
                "{}: check_urdf accepts the example, the urdfdom line says: {}",
                r.code, c.urdfdom
            )),
            _ => {}
        }
        let section = md
            .split(&format!("\n## {}\n", r.code))
            .nth(1)
            .and_then(|s| s.split("\n## ").next())
            .unwrap_or("");
        for want in [
            "Effect on `convert`",
            "MJCF: ",
            "URDF: ",
            "parameters (YAML): ",
            "What the consumers do with the same input",
            c.urdfdom,
            c.ros2_control,
            c.mujoco,
            c.gazebo,
        ] {
            if !section.contains(want) {
                bad.push(format!(
                    "{}: docs/rules.md's section lacks {want:?}",
                    r.code
                ));
            }
        }
    }
    for code in consumers::codes() {
        if !all_rules().iter().any(|r| r.code.as_str() == code) {
            bad.push(format!("src/lint/consumers.rs: {code} is no rule"));
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}
