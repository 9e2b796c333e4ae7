//! The reader of the tendon-routing extension (`urn:capstan:tendon:1`; the
//! contract is the shared spec, the reader's own choices are in
//! `docs/analysis.md`): the extension elements among the robot's `other`
//! nodes → [`crate::model::Extension`], names resolved once into handles,
//! every malformed item a T-coded diagnostic. What the extension *means*
//! (the equivalent chain, the mechanism, its analysis) is
//! [`crate::analysis`].

mod attrs;
mod extract;
mod read;
mod resolve;

pub use extract::extension_document;
pub use read::{is_ext, present};

use crate::diag::Diagnostic;
use crate::model::{Extension, Robot};
use crate::xml::Document;

/// The resource limits of the extension (`docs/limits.md`): past
/// `max_pulleys` pulleys or `max_wraps` wraps the reader stops and nothing
/// is analysed; past `max_analysis_time`, or when its dense matrices would
/// take more than `max_analysis_memory` bytes, the analysis is stopped. Each
/// is reported as X003 with the limit's name.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TendonLimits {
    /// Most `<capstan:pulley>` elements (`--max-pulleys`).
    pub max_pulleys: usize,
    /// Most `<capstan:wrap>` elements over all tendons (`--max-wraps`).
    pub max_wraps: usize,
    /// Longest analysis (`--max-analysis-time`); `None`: no limit.
    pub max_analysis_time: Option<std::time::Duration>,
    /// Most bytes of dense matrices in one analysis
    /// (`--max-analysis-memory`); 0: no limit.
    pub max_analysis_memory: u64,
}

impl Default for TendonLimits {
    fn default() -> Self {
        TendonLimits {
            max_pulleys: 1_000_000,
            max_wraps: 2_000_000,
            max_analysis_time: Some(std::time::Duration::from_secs(60)),
            max_analysis_memory: 1 << 30,
        }
    }
}

impl TendonLimits {
    /// `max_analysis_time` in seconds, 0 for none (the CLI's form).
    pub fn max_analysis_secs(&self) -> f64 {
        self.max_analysis_time.map_or(0.0, |d| d.as_secs_f64())
    }

    /// The limit for `secs` seconds (0: none); `None` if `secs` is not a
    /// finite number ≥ 0.
    pub fn analysis_time(secs: f64) -> Option<Option<std::time::Duration>> {
        if secs == 0.0 {
            return Some(None);
        }
        std::time::Duration::try_from_secs_f64(secs).ok().map(Some)
    }
}

/// What the reader made of a robot's extension elements.
#[derive(Debug, Clone)]
pub struct Read {
    /// The IR, names resolved (unless `limited`).
    pub ext: Extension,
    /// The reader's diagnostics (T-coded; X003 for a count limit).
    pub diags: Vec<Diagnostic>,
    /// A count limit stopped the reader: the extension is not analysed.
    pub limited: bool,
}

/// Reads the extension elements of `robot` under `limits`; `None` when it
/// has none.
pub fn read(doc: &Document, robot: &Robot, limits: &TendonLimits) -> Option<Read> {
    if !present(doc, robot) {
        return None;
    }
    let mut sink = attrs::Sink::default();
    let (mut ext, limited) = read::read_elements(doc, robot, limits, &mut sink);
    if !limited {
        resolve::resolve(robot, &mut ext, &mut sink);
    }
    Some(Read {
        ext,
        diags: sink.diags,
        limited,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::diag::codes;
    use crate::source::FileId;

    /// A duplicate pulley name is reported once, wraps resolve to the
    /// first definition (guessed in order or looked up), and
    /// `Extension::pulley` finds the same one.
    #[test]
    fn pulleys_resolve_to_the_first_definition_of_their_name() {
        let text = crate::source::Text::from(
            r#"<robot name="r" xmlns:capstan="urn:capstan:tendon:1">
  <link name="a"/><link name="b"/>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <capstan:pulley name="p" joint="j" radius="0.01"/>
  <capstan:pulley name="q" joint="j" radius="0.02"/>
  <capstan:pulley name="p" joint="j" radius="0.03"/>
  <capstan:tendon name="t" type="open">
    <capstan:wrap pulley="q"/><capstan:wrap pulley="p"/><capstan:wrap pulley="nope"/>
  </capstan:tendon>
</robot>"#,
        );
        let (doc, _) = crate::xml::parse(&text, FileId::default(), &Default::default());
        let Some(doc) = doc else {
            panic!("the test file does not parse");
        };
        let (robot, _) = crate::urdf::read(&doc);
        let Some(r) = read(&doc, &robot, &TendonLimits::default()) else {
            panic!("no extension read");
        };
        let first_p = r.ext.pulley("p");
        assert_eq!(first_p.map(|h| h.index()), Some(0));
        assert_eq!(r.ext.pulley("q").map(|h| h.index()), Some(1));
        assert_eq!(r.ext.pulley("nope"), None);
        let t = r.ext.tendons.values().next();
        let wraps: Vec<_> = t
            .map(|t| t.wraps.iter().map(|w| w.pulley).collect())
            .unwrap_or_default();
        assert_eq!(wraps, vec![r.ext.pulley("q"), first_p, None]);
        let codes: Vec<_> = r.diags.iter().map(|d| d.code.as_str()).collect();
        assert_eq!(
            codes
                .iter()
                .filter(|c| **c == codes::TENDON_DUPLICATE_NAME.as_str())
                .count(),
            1,
            "{codes:?}"
        );
        assert!(
            codes.contains(&codes::TENDON_UNKNOWN_NAME.as_str()),
            "{codes:?}"
        );
    }
}
