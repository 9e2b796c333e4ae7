//! A URDF that is read as xacro only because its root declares
//! `xmlns:xacro` and it uses a substitution: what urdfdom and MuJoCo see
//! when they read the file as it is (U034).

use crate::diag::Diagnostic;
use crate::diag::codes;
use crate::xml::Document;

/// URDF attributes that urdfdom and MuJoCo parse as numbers.
const NUMERIC: &[(&str, &[&str])] = &[
    ("origin", &["xyz", "rpy"]),
    ("axis", &["xyz"]),
    ("limit", &["lower", "upper", "effort", "velocity"]),
    ("dynamics", &["damping", "friction"]),
    ("mass", &["value"]),
    ("inertia", &["ixx", "ixy", "ixz", "iyy", "iyz", "izz"]),
    ("box", &["size"]),
    ("cylinder", &["radius", "length"]),
    ("capsule", &["radius", "length"]),
    ("sphere", &["radius"]),
    ("mesh", &["scale"]),
    ("color", &["rgba"]),
    ("mimic", &["multiplier", "offset"]),
    (
        "safety_controller",
        &[
            "soft_lower_limit",
            "soft_upper_limit",
            "k_position",
            "k_velocity",
        ],
    ),
    ("calibration", &["rising", "falling"]),
];

/// Every number attribute of the unexpanded `raw` document (outside xacro
/// elements) that holds `${…}` or `$(…)`: U034 errors.
pub fn check(raw: &Document) -> Vec<Diagnostic> {
    let mut out = Vec::new();
    let mut stack: Vec<_> = raw.root.into_iter().collect();
    while let Some(id) = stack.pop() {
        let Some(el) = raw.element(id) else { continue };
        if el.ns().is_some() {
            continue;
        }
        let numeric = NUMERIC
            .iter()
            .find(|(n, _)| *n == el.name())
            .map_or(&[][..], |(_, a)| *a);
        for a in el.attrs().filter(|a| numeric.contains(&a.name())) {
            if a.value().contains("${") || a.value().contains("$(") {
                out.push(finding(el.name(), a));
            }
        }
        let children: Vec<_> = raw.child_elements(id).map(|(c, _)| c).collect();
        stack.extend(children.into_iter().rev());
    }
    out
}

fn finding(element: &str, a: crate::xml::Attr<'_>) -> Diagnostic {
    Diagnostic::new(
        codes::UNEXPANDED_XACRO,
        format!(
            "<{element} {}> holds an unexpanded xacro substitution; urdfdom and MuJoCo read this .urdf as it is and refuse it",
            a.name()
        ),
    )
    .at(a.value_span())
    .with_label("not a number until xacro runs")
    .note("capstan expanded the file as xacro because its root declares xmlns:xacro; the other findings are about the expansion")
    .help("run xacro and ship its output, or rename the file to .urdf.xacro so every tool expands it")
}
