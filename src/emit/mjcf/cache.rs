//! The content-hash cache of converted meshes (issue 14 item 4): a second
//! `convert --to mjcf` into the same mesh folder converts no mesh again.
//!
//! The folder holds the OBJ files and a manifest, [`MANIFEST`], one line
//! per OBJ: its file name, the key (the content hash of
//! [`CONVERTER_VERSION`], the converter's kind and the source's bytes), the
//! content hash and length of the OBJ. The content hash is the standard
//! library's SipHash-1-3 with its fixed keys (64 bits, about 2 GB/s; SHA-256
//! cost as much as the conversion itself): it guards against stale and
//! corrupted entries, not against someone who can write the mesh folder,
//! who could write any OBJ there with or without a cache. Should the
//! standard library change the algorithm, every entry is a miss. A cached OBJ is used only when its source's key is in the manifest
//! and the file there is a regular file (not a link) of that length and
//! hash, which capstan's OBJ reader reads back; anything else (a changed
//! source, a truncated, edited or replaced OBJ, a malformed manifest line)
//! is a miss and the mesh is converted again. Since a converter's output
//! is a function of its input and version, a hit is byte for byte what
//! converting would write. Nothing here writes: the manifest is one more
//! [`super::GeneratedFile`], written after the meshes by the caller.

use crate::mesh::trimesh::TriMesh;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

/// The manifest's file name in the mesh folder.
pub const MANIFEST: &str = ".capstan-mesh-cache";

/// The manifest's first line.
const HEADER: &str = "# capstan mesh cache 1: OBJ key hash bytes (SipHash-1-3)";

/// The converters' version: change it whenever the OBJ written for the
/// same source bytes changes (the COLLADA reader, the STL readers, the
/// OBJ writer), so older cache entries are misses.
pub const CONVERTER_VERSION: &str = "capstan-mesh-obj 1";

/// The largest manifest or cached OBJ read back (a bigger one is a miss).
const MAX_CACHED: u64 = 1 << 30;

/// One cached OBJ.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Entry {
    /// Hex content hash of the converter version, kind and source bytes.
    pub key: String,
    /// Hex content hash of the OBJ.
    pub sha: String,
    pub len: u64,
}

/// The manifest as read (valid lines only), by OBJ file name.
#[derive(Clone, Debug, Default)]
pub struct Manifest {
    pub entries: BTreeMap<String, Entry>,
    /// The manifest's text on disk (`None`: none there).
    pub on_disk: Option<String>,
}

/// A verified cache entry: the OBJ's name, bytes and triangles.
#[derive(Clone, Debug)]
pub struct Hit {
    pub name: String,
    pub obj: Vec<u8>,
    /// The OBJ's hex content hash (verified).
    pub sha: String,
    pub mesh: TriMesh,
}

/// The key of a source converted by `kind` (`dae`, `stl`).
pub fn key(kind: &str, source: &[u8]) -> String {
    hash_parts(&[CONVERTER_VERSION.as_bytes(), kind.as_bytes(), source])
}

/// The hex content hash of `bytes`.
pub fn content_hash(bytes: &[u8]) -> String {
    hash_parts(&[bytes])
}

/// SipHash-1-3 (keys 0, 0) over each part with its length, as 16 hex digits.
fn hash_parts(parts: &[&[u8]]) -> String {
    use std::hash::Hasher;
    #[allow(
        deprecated,
        reason = "SipHasher13 is not public; DefaultHasher::new is SipHash-1-3 with fixed keys"
    )]
    let mut h = std::hash::DefaultHasher::new();
    for p in parts {
        h.write_u64(p.len() as u64);
        h.write(p);
    }
    format!("{:016x}", h.finish())
}

/// A regular file (never through a link) of at most `max` bytes.
fn read_regular(path: &Path, max: u64) -> Option<Vec<u8>> {
    let meta = std::fs::symlink_metadata(path).ok()?;
    if !meta.file_type().is_file() || meta.len() > max {
        return None;
    }
    std::fs::read(path).ok()
}

/// An OBJ name the cache may use: one plain component ending in `.obj`.
fn plain_name(name: &str) -> bool {
    name.ends_with(".obj")
        && !name.starts_with('.')
        && !name.contains(['/', '\\', '\0'])
        && !name.chars().any(char::is_control)
}

impl Manifest {
    /// The manifest of `dir` (empty when missing or unreadable).
    pub fn load(dir: &Path) -> Manifest {
        let Some(text) =
            read_regular(&dir.join(MANIFEST), 16 << 20).and_then(|b| String::from_utf8(b).ok())
        else {
            return Manifest::default();
        };
        let mut entries = BTreeMap::new();
        for line in text.lines().filter(|l| !l.starts_with('#')) {
            let mut w = line.split(' ');
            let (Some(name), Some(key), Some(sha), Some(len), None) =
                (w.next(), w.next(), w.next(), w.next(), w.next())
            else {
                continue;
            };
            let is_hash = |s: &str| s.len() == 16 && s.bytes().all(|b| b.is_ascii_hexdigit());
            let Ok(len) = len.parse::<u64>() else {
                continue;
            };
            if plain_name(name) && is_hash(key) && is_hash(sha) {
                let e = Entry {
                    key: key.to_string(),
                    sha: sha.to_string(),
                    len,
                };
                entries.insert(name.to_string(), e);
            }
        }
        Manifest {
            entries,
            on_disk: Some(text),
        }
    }

    /// The manifest's text, names in order.
    pub fn render(&self) -> String {
        let mut s = format!("{HEADER}\n");
        for (name, e) in &self.entries {
            let _ = writeln!(s, "{name} {} {} {}", e.key, e.sha, e.len);
        }
        s
    }

    /// A cached OBJ in `dir` for `key` that is still what was written: the
    /// entry named `prefer` first, then the others in name order.
    pub fn lookup(&self, dir: &Path, key: &str, prefer: Option<&str>) -> Option<Hit> {
        let preferred = prefer.and_then(|p| self.entries.get_key_value(p));
        let others = self
            .entries
            .iter()
            .filter(|(n, _)| Some(n.as_str()) != prefer);
        preferred
            .into_iter()
            .chain(others)
            .filter(|(_, e)| e.key == key)
            .find_map(|(name, e)| verify(dir, name, e))
    }
}

/// The OBJ `name` in `dir` if it is the regular file the entry describes
/// (its length and hash: the bytes capstan wrote) and the OBJ reader reads
/// it.
fn verify(dir: &Path, name: &str, e: &Entry) -> Option<Hit> {
    if !plain_name(name) {
        return None;
    }
    let obj = read_regular(&dir.join(name), MAX_CACHED.min(e.len))?;
    if obj.len() as u64 != e.len || content_hash(&obj) != e.sha {
        return None;
    }
    let mesh = crate::mesh::obj::read(std::str::from_utf8(&obj).ok()?).ok()?;
    Some(Hit {
        name: name.to_string(),
        obj,
        sha: e.sha.clone(),
        mesh,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_hash_sees_every_byte_and_the_converter() {
        let data: Vec<u8> = (0..5000u32).map(|i| (i * 7 % 251) as u8).collect();
        let base = content_hash(&data);
        assert_eq!(base.len(), 16);
        assert_eq!(base, content_hash(&data.clone()), "stable");
        for at in [0, 1, 63, 64, 2500, 4999] {
            let mut d = data.clone();
            d[at] ^= 1;
            assert_ne!(content_hash(&d), base, "a flipped bit at {at}");
        }
        assert_ne!(content_hash(&data[..4999]), base, "truncated");
        assert_ne!(
            key("dae", &data),
            key("stl-ascii", &data),
            "the converter is in the key"
        );
        assert_ne!(key("dae", &data), content_hash(&data));
    }

    #[test]
    fn malformed_manifest_lines_are_dropped() {
        let dir = std::env::temp_dir().join(format!("capstan-cache-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let h = "a".repeat(16);
        let text = format!(
            "{HEADER}\nok.obj {h} {h} 3\n../up.obj {h} {h} 3\nshort.obj {h} 3\nx.obj {h} zz 3\n.hidden.obj {h} {h} 3\n"
        );
        std::fs::write(dir.join(MANIFEST), &text).unwrap();
        let m = Manifest::load(&dir);
        assert_eq!(m.entries.keys().collect::<Vec<_>>(), ["ok.obj"]);
        assert_eq!(m.on_disk.as_deref(), Some(text.as_str()));
        // The entry's file is missing: no hit.
        assert!(m.lookup(&dir, &h, None).is_none());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
