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
