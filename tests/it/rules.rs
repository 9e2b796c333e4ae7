//! Every rule's doc example triggers the rule, and urdfdom's check_urdf
//! does with it what the doc says (the check_urdf part needs the peer).

use crate::common;

use capstan::driver::session::Session;
use capstan::lint::{CheckUrdf, all_rules};
use common::peers::{require_peer, tool};
use std::path::PathBuf;
use std::process::Command;

fn scratch(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("rules")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn codes_for(text: &str, dir: &std::path::Path) -> Vec<&'static str> {
    let path = dir.join("example.urdf");
    std::fs::write(&path, text).unwrap();
    let mut s = Session::default();
    let loaded = s.load_file(&path);
    s.lint(&loaded).iter().map(|d| d.code.as_str()).collect()
}

#[test]
fn every_example_triggers_its_rule() {
    let mut with_example = 0;
    for r in all_rules() {
        let Some(example) = r.example() else {
            // Not UTF-8, past a resource limit, past a rule's bound (X005:
            // a million segment–shape pairs, tests/it/tendon_clearance.rs):
            // no small XML example can show them.
            assert!(
                matches!(r.code.as_str(), "X002" | "X003" | "X005"),
                "{} has no ```xml example",
                r.code
            );
            continue;
        };
        with_example += 1;
        let dir = scratch(r.code.as_str());
        let codes = codes_for(&example, &dir);
        assert!(
            codes.contains(&r.code.as_str()),
            "{} example gave {codes:?}:\n{example}",
            r.code
        );
    }
    assert!(with_example >= 30);
}

#[test]
fn check_urdf_behaves_as_documented() {
    let Some(check_urdf) = require_peer("check_urdf", tool("check_urdf")) else {
        return;
    };
    let mut wrong = Vec::new();
    for r in all_rules() {
        let (Some(example), false) = (r.example(), r.check_urdf == CheckUrdf::NotApplicable) else {
            continue;
        };
        let dir = scratch(&format!("cu-{}", r.code));
        let path = dir.join("example.urdf");
        std::fs::write(&path, &example).unwrap();
        let out = Command::new(&check_urdf).arg(&path).output().unwrap();
        let accepted = out.status.success();
        let expected = r.check_urdf == CheckUrdf::Accepts;
        if accepted != expected {
            wrong.push(format!(
                "{} doc says check_urdf {:?}, it {}:\n{}{}",
                r.code,
                r.check_urdf,
                if accepted { "accepted" } else { "rejected" },
                String::from_utf8_lossy(&out.stdout),
                String::from_utf8_lossy(&out.stderr)
            ));
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}
