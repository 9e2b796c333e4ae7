//! The one-pass reader of the common document.
//!
//! Most files are plain: an XML declaration, elements with ASCII names and
//! quoted attributes, text and comments. This reader scans such a file once,
//! byte by byte, and builds the tree through the same [`Builder`] methods as
//! the quick-xml reader, so the tree and the warnings are the same.
//!
//! It gives up ([`GiveUp`]) on everything else: a DOCTYPE, CDATA, a
//! non-ASCII name, an odd tag, and every error, even one it could report.
//! The caller then reads the file again with quick-xml from the start, whose
//! diagnostics are the ones users see. So the only cost of giving up is the
//! time already spent, and this reader never has to agree with quick-xml's
//! error messages, only with the trees it builds (`tests` below compares
//! both readers on every file of the repository and on broken variants).

use super::{Builder, Fatal, Kind, Next, TagAttr};
use crate::xml::Document;

/// The fast reader stopped; read the file with quick-xml instead.
pub(super) struct GiveUp;

impl From<Fatal> for GiveUp {
    fn from(_: Fatal) -> GiveUp {
        GiveUp
    }
}

/// The class of each byte: [`WS`], [`START`] (may start a name), [`NAME`]
/// (may follow the first byte of a name), [`STOP`] (ends a quoted value or
/// needs a look: quotes, `<`, `&`, tab, newline, carriage return).
/// Non-ASCII bytes are in no class: a non-ASCII name is not one this reader
/// reads.
// Evaluated at compile time: an index out of bounds would not compile.
#[allow(clippy::indexing_slicing)]
static CLASS: [u8; 256] = {
    let mut t = [0u8; 256];
    let mut i = 0;
    while i < 256 {
        let b = i as u8;
        let mut c = 0;
        if matches!(b, b' ' | b'\t' | b'\r' | b'\n') {
            c |= WS;
        }
        if b.is_ascii_alphabetic() || b == b'_' || b == b':' {
            c |= START | NAME;
        }
        if b.is_ascii_digit() || b == b'-' || b == b'.' {
            c |= NAME;
        }
        if matches!(b, b'"' | b'\'' | b'<' | b'&' | b'\t' | b'\n' | b'\r') {
            c |= STOP;
        }
        t[i] = c;
        i += 1;
    }
    t
};
const WS: u8 = 1;
const START: u8 = 2;
const NAME: u8 = 4;
const STOP: u8 = 8;

fn class(b: u8) -> u8 {
    CLASS.get(usize::from(b)).copied().unwrap_or(0)
}

fn is_ws(b: u8) -> bool {
    class(b) & WS != 0
}

impl<'a> Builder<'a> {
    /// Reads the whole text; `Err` when the quick-xml reader must read it.
    pub(super) fn run_fast(&mut self) -> Result<(), GiveUp> {
        self.run_fast_from(0).map(|_| ())
    }

    /// Reads from offset `i` to the end of the text, or, for a fragment,
    /// up to the end tag of its stand-in root: gives where it stopped.
    pub(super) fn run_fast_from(&mut self, mut i: usize) -> Result<usize, GiveUp> {
        let text: &'a str = self.text;
        let b = text.as_bytes();
        if text.starts_with('\u{FEFF}') {
            return Err(GiveUp);
        }
        let mut split = self.window.as_deref().and_then(|w| w.split());
        loop {
            let rest = b.get(i..).unwrap_or(&[]);
            let mut lt = memchr::memchr2(b'<', b'&', rest).map_or(b.len(), |p| i + p);
            let plain = b.get(lt) != Some(&b'&');
            if !plain {
                lt = memchr::memchr(b'<', b.get(lt..).unwrap_or(&[])).map_or(b.len(), |p| lt + p);
            }
            if lt > i {
                self.pending_text = Some((i, lt));
                self.pending_plain = plain;
            }
            let next = match b.get(lt + 1) {
                None => Next::Other,
                Some(b'/') => Next::End,
                Some(b'!' | b'?') => Next::Other,
                Some(_) => Next::Start,
            };
            if self.fragment && matches!(next, Next::End) && self.stack.len() == 1 {
                return Ok(i);
            }
            self.flush_text(next)?;
            if lt >= b.len() {
                if self.fragment {
                    return Err(GiveUp);
                }
                self.doc.shrink_to_fit();
                self.finish()?;
                return Ok(lt);
            }
            if split == Some(lt) && matches!(next, Next::Start) {
                split = None;
                if let Some(stop) = self.adopt() {
                    i = stop;
                    continue;
                }
            }
            self.check_count(lt)?;
            i = match b.get(lt + 1) {
                Some(b'/') => self.fast_end(lt)?,
                Some(b'!') => self.fast_comment(lt)?,
                Some(b'?') => self.fast_pi(lt)?,
                _ => self.fast_start(lt)?,
            };
        }
    }

    /// The start tag at `lt`; gives the offset after it.
    fn fast_start(&mut self, lt: usize) -> Result<usize, GiveUp> {
        let text: &'a str = self.text;
        let b = text.as_bytes();
        let at = |p: usize| b.get(p).copied().unwrap_or(0);
        if self.stack.len() >= self.opts.max_depth {
            return Err(GiveUp);
        }
        let n0 = lt + 1;
        if class(at(n0)) & START == 0 {
            return Err(GiveUp);
        }
        let mut p = n0 + 1;
        while class(at(p)) & NAME != 0 {
            p += 1;
        }
        let name: &'a str = text.get(n0..p).ok_or(GiveUp)?;
        self.start_tag();
        let mut out = std::mem::take(&mut self.scratch);
        out.clear();
        let (end, empty) = loop {
            match at(p) {
                b'>' => break (p + 1, false),
                b'/' if at(p + 1) == b'>' => break (p + 2, true),
                c if is_ws(c) => {}
                _ => return Err(GiveUp),
            }
            while is_ws(at(p)) {
                p += 1;
            }
            if matches!(at(p), b'>' | b'/') {
                continue;
            }
            p = self.fast_attr(p, &mut out)?;
        };
        self.scratch = out;
        self.open_with(n0, name, lt, end, empty)?;
        Ok(end)
    }

    /// The attribute at `p` of a start tag, into `out`; gives the offset
    /// after its closing quote.
    fn fast_attr(&mut self, mut p: usize, out: &mut Vec<TagAttr>) -> Result<usize, GiveUp> {
        let text: &'a str = self.text;
        let b = text.as_bytes();
        let at = |p: usize| b.get(p).copied().unwrap_or(0);
        let k0 = p;
        if class(at(p)) & START == 0 {
            return Err(GiveUp);
        }
        p += 1;
        while class(at(p)) & NAME != 0 {
            p += 1;
        }
        let key: &'a str = text.get(k0..p).ok_or(GiveUp)?;
        while is_ws(at(p)) {
            p += 1;
        }
        if at(p) != b'=' {
            return Err(GiveUp);
        }
        p += 1;
        while is_ws(at(p)) {
            p += 1;
        }
        let quote = at(p);
        if quote != b'"' && quote != b'\'' {
            return Err(GiveUp);
        }
        // The value, to the closing quote: a byte loop, values are
        // short. It notes whether there is anything to unescape.
        let v0 = p + 1;
        let mut v1 = v0;
        let mut plain = true;
        loop {
            let c = *b.get(v1).ok_or(GiveUp)?;
            if class(c) & STOP != 0 {
                if c == quote {
                    break;
                }
                if c == b'<' {
                    return Err(GiveUp);
                }
                if c != b'"' && c != b'\'' {
                    plain = false;
                }
            }
            v1 += 1;
        }
        let raw: &'a str = text.get(v0..v1).ok_or(GiveUp)?;
        self.push_attr(k0, key, v0, raw, plain, out)?;
        Ok(v1 + 1)
    }

    /// The end tag at `lt`: it must close the open element.
    fn fast_end(&mut self, lt: usize) -> Result<usize, GiveUp> {
        let b = self.text.as_bytes();
        let c0 = lt + 2;
        let gt = c0 + memchr::memchr(b'>', b.get(c0..).ok_or(GiveUp)?).ok_or(GiveUp)?;
        let mut c1 = gt;
        while c1 > c0 && b.get(c1 - 1).is_some_and(|&c| is_ws(c)) {
            c1 -= 1;
        }
        let open = *self.stack.last().ok_or(GiveUp)?;
        let expected = self.doc.element(open).ok_or(GiveUp)?.name().as_bytes();
        if b.get(c0..c1) != Some(expected) {
            return Err(GiveUp);
        }
        self.close(lt, gt + 1);
        Ok(gt + 1)
    }

    /// A comment at `lt` (`<!` that is not a comment is a DOCTYPE or CDATA:
    /// quick-xml reads those).
    fn fast_comment(&mut self, lt: usize) -> Result<usize, GiveUp> {
        let b = self.text.as_bytes();
        let c0 = lt + 4;
        if b.get(lt..c0) != Some(b"<!--") || b.get(c0) == Some(&b'-') {
            return Err(GiveUp);
        }
        let c1 = c0 + memchr::memmem::find(b.get(c0..).ok_or(GiveUp)?, b"-->").ok_or(GiveUp)?;
        let content = b.get(c0..c1).ok_or(GiveUp)?;
        // `--` inside a comment is an error, and `--->` an odd end.
        if content.ends_with(b"-") || memchr::memmem::find(content, b"--").is_some() {
            return Err(GiveUp);
        }
        let end = c1 + 3;
        self.leaf(Kind::Comment, Document::source_str(c0, c1), lt, end)?;
        Ok(end)
    }

    /// A processing instruction or the XML declaration at `lt`.
    fn fast_pi(&mut self, lt: usize) -> Result<usize, GiveUp> {
        let b = self.text.as_bytes();
        let c0 = lt + 2;
        if b.get(c0) == Some(&b'>') {
            return Err(GiveUp);
        }
        let c1 = c0 + memchr::memmem::find(b.get(c0..).ok_or(GiveUp)?, b"?>").ok_or(GiveUp)?;
        let content = b.get(c0..c1).ok_or(GiveUp)?;
        let decl = content.starts_with(b"xml") && content.get(3).is_none_or(|&c| is_ws(c));
        let kind = if decl { Kind::Decl } else { Kind::Pi };
        let end = c1 + 2;
        self.leaf(kind, Document::source_str(c0, c1), lt, end)?;
        Ok(end)
    }
}

/// Whether the one-pass reader reads `text`. When it does, the quick-xml
/// reader must build the same tree and warnings, with the blank texts and
/// without: this panics where they differ. The tests below and the
/// `readers_agree` fuzz target (`fuzz/`) run it.
#[cfg(any(test, feature = "fuzz-hooks"))]
pub fn readers_agree(text: &str) -> bool {
    use super::ParseOptions;
    use crate::source::{FileId, Text};
    // The namespace index is a hash map: its order is not the tree's.
    fn tree(b: &mut Builder<'_>) -> String {
        b.doc.ns_index = Default::default();
        format!("{:?}\n{:?}", b.doc, b.diags)
    }
    let text = Text::from(text);
    let lean = ParseOptions {
        blank_text: false,
        ..ParseOptions::default()
    };
    let mut read = false;
    for opts in [ParseOptions::default(), lean] {
        let mut fast = Builder::new(&text, FileId::default(), &opts);
        if fast.run_fast().is_err() {
            continue;
        }
        read = true;
        let mut slow = Builder::new(&text, FileId::default(), &opts);
        let slow = match slow.run() {
            Ok(()) => tree(&mut slow),
            Err(d) => format!("error {d:?}"),
        };
        assert_eq!(
            tree(&mut fast),
            slow,
            "the readers differ on {text:?} ({opts:?})"
        );
    }
    read
}

#[cfg(test)]
mod tests {
    use super::readers_agree as same;

    #[test]
    fn plain_documents_are_read_fast_and_alike() {
        for text in [
            "<?xml version=\"1.0\"?>\n<robot name=\"r\">\n <link name='a'/>\n</robot>\n",
            "<robot name=\"r\"><!-- c --><?pi x?><link name=\"a&amp;b\"/></robot>",
            "<a x = \"1\"\ty='2' z=\"&#x41;&lt;\">t&gt;ext &#65;<b\n/><c></c ></a>",
            "<r xmlns:x=\"u\"><x:a x:b=\"1\"/><y:c/></r>",
            "<r a=\"tab\there\" b=\"line\nbreak\r\n\"/>",
            "<r>>text with a greater-than</r>",
            "<?xml?><r/>",
            "<?xmlfoo bar?><r/>",
            "<??><r/>",
            "<r a=\"1\" b=\"2\" c=\"3\" d=\"4\" e=\"5\" f=\"6\" g=\"7\" h=\"8\" i=\"9\" j=\"10\"/>",
        ] {
            assert!(same(text), "the fast reader gave up on {text:?}");
        }
    }

    #[test]
    fn the_fast_reader_gives_up_on_what_it_does_not_read() {
        for text in [
            "<!DOCTYPE r><r/>",
            "<r><![CDATA[x]]></r>",
            "<r é=\"1\"/>",
            "<é/>",
            "\u{FEFF}<r/>",
            "<r a=\"1\"b=\"2\"/>",
            "<r a=1/>",
            "<r a/>",
            "<r a=\"<\"/>",
            "<r a=\"1\" a=\"2\"/>",
            "<r><!-- a -- b --></r>",
            "<r><!----></r>",
            "<r><!-- a---></r>",
            "<?><r/>",
            "<r></s>",
            "</r>",
            "<r>",
            "<r/><s/>",
            "text<r/>",
            "<r>&bad;</r>",
            "<r a=\"&\"/>",
            "< r/>",
            "<r / >",
            "",
        ] {
            assert!(!same(text), "the fast reader read {text:?}");
        }
    }

    /// Every XML file of the repository, and some of them cut short at
    /// many places and with bytes changed: whenever the fast reader reads a
    /// text, the quick-xml reader builds the same tree and warnings.
    #[test]
    fn the_readers_agree_on_the_repository_and_broken_variants() {
        let files = crate::xml::repository_files(&["urdf", "xacro", "xml", "dae", "sdf", "launch"]);
        assert!(files.len() > 50, "found only {} files", files.len());
        let mut fast_whole = 0;
        for (i, path) in files.iter().enumerate() {
            let Ok(text) = std::fs::read_to_string(path) else {
                continue;
            };
            if same(&text) {
                fast_whole += 1;
            }
            // One small file in eight is cut and changed at many places.
            if text.len() > 8_000 || i % 8 != 0 {
                continue;
            }
            let step = (text.len() / 24).max(1);
            for cut in (0..text.len()).step_by(step) {
                if let Some(head) = text.get(..cut) {
                    same(head);
                }
                for sub in ["<", ">", "\"", "'", "&", "/", "-", "=", " ", "?", "!", "x"] {
                    let (Some(a), Some(b)) = (text.get(..cut), text.get(cut + 1..)) else {
                        continue;
                    };
                    same(&format!("{a}{sub}{b}"));
                }
            }
        }
        assert!(
            fast_whole * 2 > files.len(),
            "the fast reader read only {fast_whole} of {} files",
            files.len()
        );
    }
}
