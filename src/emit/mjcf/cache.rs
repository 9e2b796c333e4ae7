//! The content-hash cache of converted meshes (issue 14 item 4): a second
//! `convert --to mjcf` into the same mesh folder converts no mesh again.
//!
//! The folder holds the OBJ files and a manifest, [`MANIFEST`], one line
//! per OBJ: its file name, the key (SHA-256 of [`CONVERTER_VERSION`], the
//! converter's kind and the source's bytes), the SHA-256 and length of the
//! OBJ. A cached OBJ is used only when its source's key is in the manifest
//! and the file there is a regular file (not a link) of that length and
//! hash, which capstan's OBJ reader reads back; anything else (a changed
//! source, a truncated, edited or replaced OBJ, a malformed manifest line)
//! is a miss and the mesh is converted again. Since a converter's output
//! is a function of its input and version, a hit is byte for byte what
//! converting would write. Nothing here writes: the manifest is one more
//! [`super::GeneratedFile`], written after the meshes by the caller.

use super::trimesh::TriMesh;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

/// The manifest's file name in the mesh folder.
pub const MANIFEST: &str = ".capstan-mesh-cache";

/// The manifest's first line.
const HEADER: &str = "# capstan mesh cache 1: OBJ key sha256 bytes";

/// The converters' version: change it whenever the OBJ written for the
/// same source bytes changes (the COLLADA reader, the STL readers, the
/// OBJ writer), so older cache entries are misses.
pub const CONVERTER_VERSION: &str = "capstan-mesh-obj 1";

/// The largest manifest or cached OBJ read back (a bigger one is a miss).
const MAX_CACHED: u64 = 1 << 30;

/// One cached OBJ.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Entry {
    /// Hex SHA-256 of the converter version, kind and source bytes.
    pub key: String,
    /// Hex SHA-256 of the OBJ.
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
    /// The OBJ's hex SHA-256 (verified).
    pub sha: String,
    pub mesh: TriMesh,
}

/// The key of a source converted by `kind` (`dae`, `stl`).
pub fn key(kind: &str, source: &[u8]) -> String {
    let mut h = Sha256::new();
    h.update(CONVERTER_VERSION.as_bytes());
    h.update(b"\0");
    h.update(kind.as_bytes());
    h.update(b"\0");
    h.update(source);
    hex(&h.finish())
}

/// Hex SHA-256 of `bytes`.
pub fn sha256_hex(bytes: &[u8]) -> String {
    let mut h = Sha256::new();
    h.update(bytes);
    hex(&h.finish())
}

fn hex(d: &[u8]) -> String {
    d.iter().fold(String::with_capacity(64), |mut s, b| {
        let _ = write!(s, "{b:02x}");
        s
    })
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
            let is_hash = |s: &str| s.len() == 64 && s.bytes().all(|b| b.is_ascii_hexdigit());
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
/// and capstan's OBJ reader reads it.
fn verify(dir: &Path, name: &str, e: &Entry) -> Option<Hit> {
    if !plain_name(name) {
        return None;
    }
    let obj = read_regular(&dir.join(name), MAX_CACHED.min(e.len))?;
    if obj.len() as u64 != e.len || sha256_hex(&obj) != e.sha {
        return None;
    }
    let mesh = TriMesh::from_obj(std::str::from_utf8(&obj).ok()?)?;
    Some(Hit {
        name: name.to_string(),
        obj,
        sha: e.sha.clone(),
        mesh,
    })
}

/// SHA-256 (FIPS 180-4), for the cache keys: no dependency for 60 lines.
struct Sha256 {
    state: [u32; 8],
    block: Vec<u8>,
    length: u64,
}

const K: [u32; 64] = [
    0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
    0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
    0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
    0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
    0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
    0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
    0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
    0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2,
];

impl Sha256 {
    fn new() -> Sha256 {
        Sha256 {
            state: [
                0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a, 0x510e527f, 0x9b05688c, 0x1f83d9ab,
                0x5be0cd19,
            ],
            block: Vec::with_capacity(64),
            length: 0,
        }
    }

    fn update(&mut self, mut data: &[u8]) {
        self.length = self.length.wrapping_add(data.len() as u64);
        if !self.block.is_empty() {
            let take = (64 - self.block.len()).min(data.len());
            let (head, rest) = data.split_at(take);
            self.block.extend_from_slice(head);
            data = rest;
            if self.block.len() == 64 {
                let block = std::mem::take(&mut self.block);
                self.compress(&block);
                self.block = block;
                self.block.clear();
            }
        }
        let mut chunks = data.chunks_exact(64);
        for c in &mut chunks {
            self.compress(c);
        }
        self.block.extend_from_slice(chunks.remainder());
    }

    fn finish(mut self) -> [u8; 32] {
        let bits = self.length.wrapping_mul(8);
        let mut tail = std::mem::take(&mut self.block);
        tail.push(0x80);
        while tail.len() % 64 != 56 {
            tail.push(0);
        }
        tail.extend_from_slice(&bits.to_be_bytes());
        for c in tail.chunks_exact(64) {
            self.compress(c);
        }
        let mut out = [0u8; 32];
        for (o, s) in out.chunks_exact_mut(4).zip(self.state) {
            o.copy_from_slice(&s.to_be_bytes());
        }
        out
    }

    #[allow(
        clippy::indexing_slicing,
        reason = "w is [u32; 64] indexed by 16..64 minus at most 16, and chunks_exact(4) gives 4 bytes"
    )]
    fn compress(&mut self, block: &[u8]) {
        let mut w = [0u32; 64];
        for (wi, c) in w.iter_mut().zip(block.chunks_exact(4)) {
            *wi = u32::from_be_bytes([c[0], c[1], c[2], c[3]]);
        }
        for i in 16..64 {
            let s0 = w[i - 15].rotate_right(7) ^ w[i - 15].rotate_right(18) ^ (w[i - 15] >> 3);
            let s1 = w[i - 2].rotate_right(17) ^ w[i - 2].rotate_right(19) ^ (w[i - 2] >> 10);
            w[i] = w[i - 16]
                .wrapping_add(s0)
                .wrapping_add(w[i - 7])
                .wrapping_add(s1);
        }
        let [mut a, mut b, mut c, mut d, mut e, mut f, mut g, mut h] = self.state;
        for (k, wi) in K.iter().zip(w) {
            let s1 = e.rotate_right(6) ^ e.rotate_right(11) ^ e.rotate_right(25);
            let ch = (e & f) ^ (!e & g);
            let t1 = h
                .wrapping_add(s1)
                .wrapping_add(ch)
                .wrapping_add(*k)
                .wrapping_add(wi);
            let s0 = a.rotate_right(2) ^ a.rotate_right(13) ^ a.rotate_right(22);
            let maj = (a & b) ^ (a & c) ^ (b & c);
            let t2 = s0.wrapping_add(maj);
            h = g;
            g = f;
            f = e;
            e = d.wrapping_add(t1);
            d = c;
            c = b;
            b = a;
            a = t1.wrapping_add(t2);
        }
        for (s, v) in self.state.iter_mut().zip([a, b, c, d, e, f, g, h]) {
            *s = s.wrapping_add(v);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sha256_matches_the_fips_vectors() {
        assert_eq!(
            sha256_hex(b"abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
        );
        assert_eq!(
            sha256_hex(b""),
            "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855"
        );
        let long = b"abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq";
        assert_eq!(
            sha256_hex(long),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1"
        );
        // Split updates give the same digest as one.
        let data: Vec<u8> = (0..1000u32).map(|i| (i * 7 % 251) as u8).collect();
        for cut in [0, 1, 63, 64, 65, 500, 999] {
            let mut h = Sha256::new();
            h.update(&data[..cut]);
            h.update(&data[cut..]);
            assert_eq!(hex(&h.finish()), sha256_hex(&data), "cut at {cut}");
        }
    }

    #[test]
    fn malformed_manifest_lines_are_dropped() {
        let dir = std::env::temp_dir().join(format!("capstan-cache-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let h = "a".repeat(64);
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
