//! The source map: every file capstan reads gets a [`FileId`]; every item
//! that came from a file carries a [`Span`] (file and byte range) so that a
//! diagnostic can show `file:line:col` and a snippet.

mod decode;
mod read;
mod resolve;

pub use decode::{DecodeError, NotXml, decode, decode_owned, not_xml};
pub use read::{DEFAULT_MAX_FILE_SIZE, FileKey, FileKind, ReadError, Reader, kind_of, warm_heap};
pub use resolve::{PackageResolver, ResolveError, Resolved};

use std::path::{Path, PathBuf};
use std::sync::Arc;

/// A file's text, shared by the source map, the tree read from it and the
/// readers that keep ranges of it. It holds a `String` (an `Arc<str>`
/// would need its bytes copied next to the count): the buffer a file was
/// read into becomes its text as it is, so a 13 MB file is not copied once
/// more, into pages that then fault in, on its way to the parser.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Text(Arc<String>);

impl Text {
    pub fn as_str(&self) -> &str {
        self.0.as_str()
    }

    /// Whether both are the same text (not only equal ones).
    pub fn ptr_eq(a: &Text, b: &Text) -> bool {
        Arc::ptr_eq(&a.0, &b.0)
    }
}

impl std::ops::Deref for Text {
    type Target = str;
    fn deref(&self) -> &str {
        self.0.as_str()
    }
}

impl AsRef<str> for Text {
    fn as_ref(&self) -> &str {
        self.0.as_str()
    }
}

impl From<String> for Text {
    fn from(s: String) -> Text {
        Text(Arc::new(s))
    }
}

impl From<&str> for Text {
    fn from(s: &str) -> Text {
        Text(Arc::new(s.to_string()))
    }
}

impl From<&String> for Text {
    fn from(s: &String) -> Text {
        Text(Arc::new(s.clone()))
    }
}

/// Index of a file in a [`SourceMap`]. It stores the index plus one, so
/// that `Option<Span>` and [`Num`](crate::model::Num) have a niche: every
/// optional span in the model is 12 bytes, not 16, and every number 24,
/// not 32 (the 20,000-link chain's joints were 448 bytes each).
#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct FileId(std::num::NonZeroU32);

impl FileId {
    /// The id of the file at `index` (the first file is 0). An index of
    /// `u32::MAX` saturates to the id of `u32::MAX - 1`: no source map
    /// holds that many files.
    pub const fn new(index: u32) -> FileId {
        FileId(std::num::NonZeroU32::MIN.saturating_add(index))
    }

    /// The index of the file, 0 for the first.
    pub const fn index(self) -> u32 {
        self.0.get() - 1
    }
}

/// The first file.
impl Default for FileId {
    fn default() -> FileId {
        FileId::new(0)
    }
}

/// Printed as the index, the way the derived form printed the plain
/// number.
impl std::fmt::Debug for FileId {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_tuple("FileId").field(&self.index()).finish()
    }
}

/// A byte range in one file. `start..end`, `end` exclusive.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
pub struct Span {
    pub file: FileId,
    pub start: u32,
    pub end: u32,
}

impl Span {
    pub fn new(file: FileId, start: usize, end: usize) -> Span {
        Span {
            file,
            start: clamp_u32(start),
            end: clamp_u32(end.max(start)),
        }
    }

    /// A zero-width span at `offset`.
    pub fn point(file: FileId, offset: usize) -> Span {
        Span::new(file, offset, offset)
    }

    pub fn len(&self) -> usize {
        (self.end - self.start) as usize
    }

    pub fn is_empty(&self) -> bool {
        self.end == self.start
    }

    pub fn range(&self) -> std::ops::Range<usize> {
        self.start as usize..self.end as usize
    }
}

fn clamp_u32(v: usize) -> u32 {
    u32::try_from(v).unwrap_or(u32::MAX)
}

/// One file's text and line index.
#[derive(Debug)]
pub struct SourceFile {
    /// Path as given by the user (used in diagnostics).
    pub name: String,
    /// Path on disk, when the file came from disk.
    pub path: Option<PathBuf>,
    pub text: Text,
    /// Built the first time a line or column is asked for: most files of
    /// a run have no finding to place (the 440,000 lines of a 20,000-link
    /// chain otherwise cost 3% of `lint`).
    index: std::sync::OnceLock<LineIndex>,
}

/// Where lines start, and characters before each block.
#[derive(Debug)]
struct LineIndex {
    line_starts: Vec<u32>,
    /// Characters before each `MARK`-byte block: a column is counted from
    /// the nearest mark, so that thousands of diagnostics on one long line
    /// cost linear time, not each a scan from the line's start.
    char_marks: Vec<u32>,
}

/// Bytes between two entries of `LineIndex::char_marks`.
const MARK: usize = 4096;

/// Whether `b` starts a character (is not a UTF-8 continuation byte).
fn starts_char(b: u8) -> bool {
    (b as i8) >= -0x40
}

/// A line and column, both 1-based; the column counts characters.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct LineCol {
    pub line: usize,
    pub col: usize,
}

impl SourceFile {
    pub fn new(name: String, path: Option<PathBuf>, text: Text) -> SourceFile {
        SourceFile {
            name,
            path,
            text,
            index: std::sync::OnceLock::new(),
        }
    }

    fn index(&self) -> &LineIndex {
        self.index.get_or_init(|| LineIndex::new(&self.text))
    }
}

impl LineIndex {
    fn new(text: &str) -> LineIndex {
        // Eight bytes at a time (SWAR): a word's newlines are the zero
        // bytes of `word ^ 0x0a…`, its continuation bytes (`10xxxxxx`) are
        // counted from their top two bits. 1.66 M -> 0.76 M instructions
        // for PR2's 44 files, against one loop testing each byte for both
        // (issue 14 item 3).
        let bytes = text.as_bytes();
        let mut line_starts = Vec::with_capacity(bytes.len() / 32 + 1);
        line_starts.push(0u32);
        let mut char_marks = Vec::with_capacity(bytes.len() / MARK + 1);
        let mut chars = 0usize;
        for (k, block) in bytes.chunks(MARK).enumerate() {
            char_marks.push(clamp_u32(chars));
            let base = k * MARK;
            let words = block.chunks_exact(8);
            let tail = words.remainder();
            for (w, word) in words.enumerate() {
                let mut b8 = [0u8; 8];
                b8.copy_from_slice(word);
                let v = u64::from_le_bytes(b8);
                const LOW7: u64 = 0x7f7f_7f7f_7f7f_7f7f;
                let x = v ^ 0x0a0a_0a0a_0a0a_0a0a;
                let mut nl = !(((x & LOW7) + LOW7) | x | LOW7);
                while nl != 0 {
                    let j = (nl.trailing_zeros() / 8) as usize;
                    line_starts.push(clamp_u32(base + w * 8 + j + 1));
                    nl &= nl - 1;
                }
                let cont = v & !(v << 1) & 0x8080_8080_8080_8080;
                chars += 8 - cont.count_ones() as usize;
            }
            let at = block.len() - tail.len();
            for (j, &b) in tail.iter().enumerate() {
                if b == b'\n' {
                    line_starts.push(clamp_u32(base + at + j + 1));
                }
                chars += usize::from(starts_char(b));
            }
        }
        if text.len() % MARK == 0 {
            // The end of the text starts a block of its own.
            char_marks.push(clamp_u32(chars));
        }
        LineIndex {
            line_starts,
            char_marks,
        }
    }
}

impl SourceFile {
    /// Characters in `text[..offset]`, counted from the nearest mark.
    fn chars_before(&self, offset: usize) -> usize {
        let block = offset / MARK;
        let Some(&mark) = self.index().char_marks.get(block) else {
            return 0;
        };
        let rest = self
            .text
            .as_bytes()
            .get(block * MARK..offset)
            .unwrap_or(&[]);
        mark as usize + rest.iter().filter(|&&b| starts_char(b)).count()
    }

    /// Zero-based line index containing `offset`.
    pub fn line_index(&self, offset: usize) -> usize {
        let off = clamp_u32(offset.min(self.text.len()));
        match self.index().line_starts.binary_search(&off) {
            Ok(i) => i,
            Err(i) => i.saturating_sub(1),
        }
    }

    /// 1-based line and column (in characters) of a byte offset.
    pub fn line_col(&self, offset: usize) -> LineCol {
        let offset = floor_char_boundary(&self.text, offset.min(self.text.len()));
        let line = self.line_index(offset);
        let start = self.line_start(line);
        let col = self.chars_before(offset) - self.chars_before(start);
        LineCol {
            line: line + 1,
            col: col + 1,
        }
    }

    /// Byte offset where zero-based line `line` starts.
    pub fn line_start(&self, line: usize) -> usize {
        self.index()
            .line_starts
            .get(line)
            .map_or(self.text.len(), |&s| s as usize)
    }

    /// The text of zero-based line `line`, without its line terminator.
    pub fn line_text(&self, line: usize) -> &str {
        let start = self.line_start(line);
        let end = self.line_start(line + 1).min(self.text.len());
        let s = self.text.get(start..end).unwrap_or("");
        s.trim_end_matches(['\n', '\r'])
    }

    pub fn line_count(&self) -> usize {
        self.index().line_starts.len()
    }

    /// Directory of the file on disk, for resolving relative paths.
    pub fn dir(&self) -> Option<&Path> {
        self.path.as_deref().and_then(Path::parent)
    }
}

fn floor_char_boundary(s: &str, mut i: usize) -> usize {
    while i > 0 && !s.is_char_boundary(i) {
        i -= 1;
    }
    i
}

/// All files read in one run.
#[derive(Debug, Default)]
pub struct SourceMap {
    files: Vec<SourceFile>,
}

impl SourceMap {
    pub fn new() -> SourceMap {
        SourceMap::default()
    }

    /// Adds a file and returns its id.
    pub fn add(
        &mut self,
        name: impl Into<String>,
        path: Option<PathBuf>,
        text: impl Into<Text>,
    ) -> FileId {
        let id = FileId::new(clamp_u32(self.files.len()));
        self.files
            .push(SourceFile::new(name.into(), path, text.into()));
        id
    }

    pub fn get(&self, id: FileId) -> Option<&SourceFile> {
        self.files.get(id.index() as usize)
    }

    pub fn len(&self) -> usize {
        self.files.len()
    }

    pub fn is_empty(&self) -> bool {
        self.files.is_empty()
    }

    /// `name:line:col` of the start of a span.
    pub fn location(&self, span: Span) -> Option<(String, LineCol)> {
        let f = self.get(span.file)?;
        Some((f.name.clone(), f.line_col(span.start as usize)))
    }

    /// The source text a span covers.
    pub fn slice(&self, span: Span) -> &str {
        self.get(span.file)
            .and_then(|f| f.text.get(span.range()))
            .unwrap_or("")
    }
}

#[cfg(test)]
mod tests {
    /// The word-at-a-time scan of `SourceFile::new` finds what a byte loop finds.
    #[test]
    fn line_and_char_scan_matches_bytewise() {
        let pieces = [
            "a", "\n", "é", "日本", "🦀", "\r\n", "xyzw", "\n\n", "\u{80}",
        ];
        let mut x = 0x2545_F491_4F6C_DD1Du64;
        for len in [0usize, 1, 7, 8, 9, 4095, 4096, 4097, 9000, 20000] {
            let mut t = String::new();
            while t.len() < len {
                x ^= x << 13;
                x ^= x >> 7;
                x ^= x << 17;
                t.push_str(pieces[(x % pieces.len() as u64) as usize]);
            }
            let f = SourceFile::new("t".into(), None, t.clone().into());
            let mut lines = vec![0u32];
            let mut marks = Vec::new();
            let mut chars = 0u32;
            for (i, b) in t.bytes().enumerate() {
                if i % MARK == 0 {
                    marks.push(chars);
                }
                if b == b'\n' {
                    lines.push(i as u32 + 1);
                }
                chars += u32::from(starts_char(b));
            }
            if t.len() % MARK == 0 {
                marks.push(chars);
            }
            assert_eq!(f.index().line_starts, lines, "{len}");
            assert_eq!(f.index().char_marks, marks, "{len}");
        }
    }

    use super::*;

    #[test]
    fn line_col_counts_chars() {
        let mut sm = SourceMap::new();
        let id = sm.add("a.urdf", None, "ab\ncé d\n\nx");
        let f = sm.get(id).unwrap();
        assert_eq!(f.line_col(0), LineCol { line: 1, col: 1 });
        assert_eq!(f.line_col(3), LineCol { line: 2, col: 1 });
        // 'é' is two bytes: "cé " -> 'd' at byte 7 is column 4
        assert_eq!(f.line_col(7), LineCol { line: 2, col: 4 });
        assert_eq!(f.line_col(9), LineCol { line: 3, col: 1 });
        assert_eq!(f.line_col(10), LineCol { line: 4, col: 1 });
        assert_eq!(f.line_text(1), "cé d");
        // inside a multi-byte char: floor to the boundary
        assert_eq!(f.line_col(5), LineCol { line: 2, col: 2 });
        // past the end: clamp
        assert_eq!(f.line_col(1000).line, 4);
    }

    /// Columns counted from the marks equal a plain count from the line's
    /// start, on lines longer than several marks with multi-byte characters
    /// straddling the mark boundaries, and at the very end of the text.
    #[test]
    fn line_col_from_marks_equals_counting_from_the_line_start() {
        let line: String = (0..3 * MARK)
            .map(|i| ['a', 'é', '€', '𝄞'][i % 7 % 4])
            .collect();
        let text = format!("x\n{line}\n{line}");
        let mut sm = SourceMap::new();
        let id = sm.add("long.urdf", None, text.as_str());
        let f = sm.get(id).unwrap();
        for off in (0..=text.len())
            .filter(|&o| text.is_char_boundary(o))
            .step_by(97)
        {
            let line = text[..off].matches('\n').count();
            let start = text[..off].rfind('\n').map_or(0, |i| i + 1);
            let want = LineCol {
                line: line + 1,
                col: text[start..off].chars().count() + 1,
            };
            assert_eq!(f.line_col(off), want, "offset {off}");
        }
        let end = text.len();
        let last = text.rfind('\n').unwrap() + 1;
        assert_eq!(f.line_col(end).col, text[last..].chars().count() + 1);
    }
}
