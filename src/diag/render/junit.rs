//! JUnit XML: one test suite per file, one failing test case per
//! diagnostic (a clean file is one passing case), as ruff does.

use super::FileReport;

pub fn junit(files: &[FileReport]) -> String {
    let s = super::summarize(files);
    let failures: usize = files
        .iter()
        .map(|f| f.count.max(usize::from(f.io_error)))
        .sum();
    let tests: usize = files.iter().map(|f| f.count.max(1)).sum();
    let mut out = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    out.push_str(&format!(
        "<testsuites name=\"capstan\" tests=\"{tests}\" failures=\"{failures}\" errors=\"{}\">\n",
        s.errors
    ));
    for f in files {
        let n = f.count;
        out.push_str(&format!(
            "  <testsuite name=\"{}\" tests=\"{}\" failures=\"{n}\">\n",
            escape_attr(&xml_safe(&f.path)),
            n.max(1)
        ));
        if n == 0 {
            out.push_str(&format!(
                "    <testcase name=\"lint\" classname=\"{}\"/>\n",
                escape_attr(&xml_safe(&f.path))
            ));
        }
        for d in &f.located {
            let message = xml_safe(&d.message);
            let file = xml_safe(&d.file);
            let at = match (d.line, d.column) {
                (Some(l), Some(c)) => format!("{l}:{c}"),
                _ => "file".to_string(),
            };
            out.push_str(&format!(
                "    <testcase name=\"{} at {at}\" classname=\"{}\">\n      <failure message=\"{}\" type=\"{}\">{}:{at}: {} {}</failure>\n    </testcase>\n",
                escape_attr(d.code),
                escape_attr(&xml_safe(&f.path)),
                escape_attr(&message),
                escape_attr(d.severity.as_str()),
                escape_attr(&file),
                escape_attr(d.code),
                escape_attr(&message),
            ));
        }
        out.push_str("  </testsuite>\n");
    }
    out.push_str("</testsuites>\n");
    out
}

/// Text every XML 1.0 reader accepts: control characters (which XML 1.0
/// forbids even as character references) and the non-characters U+FFFE and
/// U+FFFF escaped as `\u{…}`, long messages cut.
fn xml_safe(s: &str) -> String {
    let m = crate::diag::text::message(s);
    if !m.contains(['\u{fffe}', '\u{ffff}']) {
        return m.into_owned();
    }
    m.replace('\u{fffe}', "\\u{fffe}")
        .replace('\u{ffff}', "\\u{ffff}")
}

/// `& < > "` as entities: what is left to escape in an attribute value or
/// in character data once [`xml_safe`] has escaped every control character
/// (so `diag` needs nothing from the `xml` layer above it).
fn escape_attr(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            _ => out.push(c),
        }
    }
    out
}
