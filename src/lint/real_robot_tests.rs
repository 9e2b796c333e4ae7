//! The findings issue 12's real-robot corpus called for, on small files:
//! urdfdom's material registration (U029, U006), virtual links (U025),
//! the new rules U031–U035, an empty robot name (U002) and XA004's
//! shadowing only on a change of value.

use crate::diag::{Code, Diagnostic, Severity, codes};
use crate::driver::session::Session;
use std::path::PathBuf;

fn lint_as(name: &str, text: &str) -> Vec<Diagnostic> {
    let mut s = Session::default();
    let loaded = s.load_bytes(name.into(), Some(PathBuf::from(name)), text.as_bytes());
    s.lint(&loaded)
}

fn found(diags: &[Diagnostic], code: Code) -> Vec<(Severity, String)> {
    diags
        .iter()
        .filter(|d| d.code == code)
        .map(|d| (d.severity, d.message.clone()))
        .collect()
}

fn box_visual(material: &str) -> String {
    format!("<visual><geometry><box size=\"1 1 1\"/></geometry>{material}</visual>")
}

const BLUE: &str = r#"<material name="blue"><color rgba="0 0 1 1"/></material>"#;
const RED_BLUE: &str = r#"<material name="blue"><color rgba="1 0 0 1"/></material>"#;
const NAME_ONLY: &str = r#"<material name="blue"/>"#;

fn robot(links: &[(&str, String)]) -> String {
    let mut s = String::from("<robot name=\"r\">");
    for (name, body) in links {
        s.push_str(&format!("<link name=\"{name}\">{body}</link>"));
    }
    s.push_str("</robot>");
    s
}

#[test]
fn u029_follows_urdfdoms_registration_order() {
    // a: before the definition (urdfdom warns); b: defines it; c: after it.
    let text = robot(&[
        ("a", box_visual(NAME_ONLY)),
        ("b", box_visual(BLUE)),
        ("c", box_visual(NAME_ONLY)),
    ]);
    let d = lint_as("m.urdf", &text);
    let u029 = found(&d, codes::UNDEFINED_MATERIAL);
    assert_eq!(u029.len(), 1, "{u029:?}");
    assert!(u029[0].1.contains("link `a`") && u029[0].1.contains("before it is defined"));
    // Within one link, the order of the visuals counts too.
    let text = robot(&[("a", box_visual(NAME_ONLY) + &box_visual(BLUE))]);
    assert_eq!(
        found(&lint_as("m.urdf", &text), codes::UNDEFINED_MATERIAL).len(),
        1
    );
    let text = robot(&[("a", box_visual(BLUE) + &box_visual(NAME_ONLY))]);
    assert!(found(&lint_as("m.urdf", &text), codes::UNDEFINED_MATERIAL).is_empty());
    // Defined nowhere.
    let text = robot(&[("a", box_visual(NAME_ONLY))]);
    let u029 = found(&lint_as("m.urdf", &text), codes::UNDEFINED_MATERIAL);
    assert!(u029[0].1.contains("which is not defined"), "{u029:?}");
}

#[test]
fn a_visual_urdfdom_refuses_registers_nothing() {
    // The capsule visual stops urdfdom's parseLink: its material and the
    // next visual's are never registered.
    let capsule = r#"<visual><geometry><capsule radius="0.1" length="1"/></geometry></visual>"#;
    let text = robot(&[
        ("a", capsule.to_string() + &box_visual(BLUE)),
        ("b", box_visual(NAME_ONLY)),
    ]);
    let d = lint_as("m.urdf", &text);
    assert_eq!(found(&d, codes::UNDEFINED_MATERIAL).len(), 1, "{d:#?}");
    let u035 = found(&d, codes::CAPSULE_GEOMETRY);
    assert_eq!(u035.len(), 1);
    assert_eq!(u035[0].0, Severity::Warning);
    assert!(u035[0].1.contains("urdfdom"));
}

#[test]
fn u006_warns_of_a_visual_redefinition_only_with_another_colour() {
    let same = robot(&[("a", box_visual(BLUE)), ("b", box_visual(BLUE))]);
    assert!(found(&lint_as("m.urdf", &same), codes::DUPLICATE_MATERIAL).is_empty());
    let other = robot(&[("a", box_visual(BLUE)), ("b", box_visual(RED_BLUE))]);
    let u006 = found(&lint_as("m.urdf", &other), codes::DUPLICATE_MATERIAL);
    assert_eq!(u006.len(), 1);
    assert_eq!(u006[0].0, Severity::Warning);
    assert!(u006[0].1.contains("link `b`"));
}

fn chain(child_body: &str, below: &str) -> String {
    format!(
        r#"<robot name="r"><link name="base"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<link name="v">{child_body}</link>{below}
<joint name="j" type="continuous"><parent link="base"/><child link="v"/></joint></robot>"#
    )
}

#[test]
fn a_virtual_link_is_a_u025_warning_and_a_massless_body_an_error() {
    let visual_only = chain(&box_visual(""), "");
    let u025 = found(&lint_as("v.urdf", &visual_only), codes::NONPOSITIVE_MASS);
    assert_eq!(u025.len(), 1);
    assert_eq!(u025[0].0, Severity::Warning);
    assert!(u025[0].1.contains("virtual link"));
    let collision = r#"<collision><geometry><box size="1 1 1"/></geometry></collision>"#;
    let u025 = found(
        &lint_as("v.urdf", &chain(collision, "")),
        codes::NONPOSITIVE_MASS,
    );
    assert_eq!(u025, [(Severity::Error, u025[0].1.clone())]);
    // Mass below it (through a moving joint) is not a virtual link.
    let heavy = r#"<link name="w"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="k" type="continuous"><parent link="v"/><child link="w"/></joint>"#;
    let u025 = found(
        &lint_as("v.urdf", &chain("", heavy)),
        codes::NONPOSITIVE_MASS,
    );
    assert_eq!(u025.len(), 1);
    assert_eq!(u025[0].0, Severity::Error);
}

#[test]
fn u033_a_moving_mass_with_an_all_zero_or_tiny_inertia() {
    let zero = r#"<inertial><mass value="1"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>"#;
    let tiny = r#"<inertial><mass value="1"/><inertia ixx="1e-20" ixy="0" ixz="0" iyy="1e-20" iyz="0" izz="1e-20"/></inertial>"#;
    for body in [zero, tiny] {
        let d = lint_as("z.urdf", &chain(body, ""));
        assert_eq!(found(&d, codes::MASS_WITHOUT_INERTIA).len(), 1, "{body}");
        assert!(found(&d, codes::INVALID_INERTIA).is_empty());
    }
    // A welded link with inertia gives the body its inertia.
    let welded = r#"<link name="w"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
<joint name="k" type="fixed"><parent link="v"/><child link="w"/></joint>"#;
    let d = lint_as("z.urdf", &chain(zero, welded));
    assert!(found(&d, codes::MASS_WITHOUT_INERTIA).is_empty());
}

#[test]
fn u031_and_u032_materials_of_one_visual() {
    let nameless = robot(&[(
        "a",
        box_visual(r#"<material><color rgba="0 0 1 1"/></material>"#),
    )]);
    let d = lint_as("m.urdf", &nameless);
    assert_eq!(found(&d, codes::MATERIAL_WITHOUT_NAME).len(), 1);
    let three = robot(&[("a", box_visual(&format!("{BLUE}{RED_BLUE}{BLUE}")))]);
    let d = lint_as("m.urdf", &three);
    assert_eq!(found(&d, codes::REPEATED_MATERIAL).len(), 2);
    assert!(found(&d, codes::DUPLICATE_MATERIAL).is_empty());
}

#[test]
fn u002_only_for_a_missing_name() {
    let empty = r#"<robot name=""><link name="a"/></robot>"#;
    assert!(found(&lint_as("n.urdf", empty), codes::MISSING_ROBOT_NAME).is_empty());
    let missing = r#"<robot><link name="a"/></robot>"#;
    assert_eq!(
        found(&lint_as("n.urdf", missing), codes::MISSING_ROBOT_NAME).len(),
        1
    );
}

const XACRO_NS: &str = r#"xmlns:xacro="http://www.ros.org/wiki/xacro""#;

#[test]
fn u034_an_unexpanded_number_in_a_urdf_read_as_xacro() {
    let text = format!(
        r#"<robot name="r" {XACRO_NS}><link name="${{'a'}}"/><link name="b"/>
<joint name="j" type="fixed"><parent link="a"/><child link="b"/><origin xyz="$(optenv B_XYZ 0 0 1)"/></joint></robot>"#
    );
    let d = lint_as("h.urdf", &text);
    let u034 = found(&d, codes::UNEXPANDED_XACRO);
    assert_eq!(u034.len(), 1, "{d:#?}");
    assert!(u034[0].1.contains("<origin xyz>"));
    // The expansion is still what the other rules read: no other error.
    assert!(d.iter().filter(|d| d.is_error()).count() == 1, "{d:#?}");
    // A .xacro file is meant to be expanded.
    assert!(found(&lint_as("h.urdf.xacro", &text), codes::UNEXPANDED_XACRO).is_empty());
}

fn xacro_with_macro(inner: &str) -> String {
    format!(
        r#"<robot name="r" {XACRO_NS}><xacro:property name="width" value="1"/>
<xacro:macro name="m">{inner}</xacro:macro><xacro:macro name="outer"><xacro:property name="width" value="3"/><xacro:m/></xacro:macro>
<xacro:outer/><xacro:m/><link name="base_${{width}}"/></robot>"#
    )
}

fn xa004_helps(text: &str) -> Vec<String> {
    let mut s = Session::default();
    let loaded = s.load_bytes("s.urdf.xacro".into(), None, text.as_bytes());
    s.lint(&loaded)
        .into_iter()
        .filter(|d| d.code == codes::XACRO_SHADOWED)
        .map(|d| d.help.unwrap_or_default())
        .collect()
}

#[test]
fn xa004_only_on_a_change_of_value_and_never_suggests_what_the_line_does() {
    // `outer` sets width = 3 over the top-level 1 (a change, each time);
    // `m` sets len again: at the top level and inside `outer`.
    let same = xacro_with_macro(r#"<xacro:property name="width" value="1"/>"#);
    // m at the top level: 1 over 1, silent; inside outer: 1 over 3.
    assert_eq!(xa004_helps(&same).len(), 2);
    let other = xacro_with_macro(r#"<xacro:property name="width" value="2"/>"#);
    assert_eq!(xa004_helps(&other).len(), 3);
    // scope="parent": at the top level it sets the document's own value
    // (nothing hidden); inside `outer` it sets outer's, hiding the top
    // level's: the help must not suggest scope="parent" again.
    let parent = xacro_with_macro(r#"<xacro:property name="width" value="2" scope="parent"/>"#);
    let helps = xa004_helps(&parent);
    assert_eq!(helps.len(), 2, "{helps:?}");
    let on_parent_line: Vec<_> = helps
        .iter()
        .filter(|h| h.contains("calling macro"))
        .collect();
    assert_eq!(on_parent_line.len(), 1, "{helps:?}");
    assert!(!on_parent_line[0].contains("use scope=\"parent\""));
}
