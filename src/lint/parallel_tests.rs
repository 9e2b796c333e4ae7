//! The rule passes over a large robot give the same findings, in the same
//! order, on two threads as on one ([`super::check`]).

use super::LintContext;
use crate::driver::session::Session;

/// A chain of `n` links whose links and joints trip a dozen rules in turn.
fn robot(n: usize) -> String {
    let mut s =
        String::from("<robot name=\"r\"><material name=\"m\"><color rgba=\"1 0 0 1\"/></material>");
    for i in 0..n {
        let inertial = match i % 6 {
            0 => {
                "<inertial><mass value=\"-1\"/><inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>"
            }
            1 => {
                "<inertial><mass value=\"1\"/><inertia ixx=\"-1\" iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>"
            }
            2 => "<inertial><mass value=\"1\"/></inertial>",
            3 => {
                "<inertial><mass value=\"1\"/><inertia ixx=\"1\" iyy=\"1\" izz=\"5\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>"
            }
            _ => {
                "<inertial><mass value=\"1\"/><inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>"
            }
        };
        let material = match i % 5 {
            0 => "<material name=\"nowhere\"/>",
            1 => "<material/>",
            _ => "<material name=\"m\"/>",
        };
        s.push_str(&format!(
            "<link name=\"l{i}\">{inertial}<visual><geometry><box size=\"1 1 1\"/></geometry>{material}</visual></link>"
        ));
        if i == 0 {
            continue;
        }
        let (kind, extra) = match i % 7 {
            0 => ("revolute", "<axis xyz=\"0 0 0\"/>"),
            1 => (
                "revolute",
                "<axis xyz=\"0 0 2\"/><limit lower=\"1\" upper=\"-1\" effort=\"1\" velocity=\"1\"/>",
            ),
            2 => (
                "revolute",
                "<limit lower=\"-1\" upper=\"1\" effort=\"-1\" velocity=\"1\"/>",
            ),
            3 => ("continuous", "<mimic joint=\"nowhere\"/>"),
            4 => ("continuous", "<mimic joint=\"SELF\"/>"),
            5 => ("prismatic", ""),
            _ => ("fixed", ""),
        };
        let extra = extra.replace("SELF", &format!("j{i}"));
        s.push_str(&format!(
            "<joint name=\"j{i}\" type=\"{kind}\"><parent link=\"l{}\"/><child link=\"l{i}\"/>{extra}</joint>",
            i - 1
        ));
    }
    s.push_str("</robot>");
    s
}

#[test]
fn two_threads_find_what_one_finds_in_the_same_order() {
    for n in [50, 4200] {
        let mut s = Session::default();
        let loaded = s.load_bytes("r.urdf".into(), None, robot(n).as_bytes());
        let (Some(doc), Some(r)) = (&loaded.doc, &loaded.robot) else {
            panic!("not read: {:?}", loaded.diags);
        };
        let cx = |parallel| {
            let mut cx = LintContext::new(r, doc, &s.sources, &s.resolver, None, None);
            cx.parallel = parallel;
            super::check(&cx)
        };
        let one = cx(false);
        let two = cx(true);
        let mut codes: Vec<_> = one.iter().map(|d| d.code.as_str()).collect();
        codes.sort_unstable();
        codes.dedup();
        assert!(codes.len() >= 10, "{n}: {codes:?}");
        assert_eq!(format!("{one:?}"), format!("{two:?}"), "{n}");
    }
}
