//! `set` and `frozenset`: a port of CPython 3.11's `Objects/setobject.c`.
//!
//! The iteration order of a Python set is the order of its hash table, so
//! the table, its probing (9 linear probes, then perturbation), its resizing
//! and the exact sequence of insertions and deletions each operation makes
//! are reproduced; with [`super::hash::py_hash`] that gives `str()` and
//! `list()` of a set the same order as CPython (for strings: as CPython
//! with `PYTHONHASHSEED=0`). Values are immutable, so every operation
//! builds a new set; the algorithms are those of the in-place C functions
//! applied to a fresh copy, in the same order.

use super::error::{EvalError, EvalResult};
use super::hash::py_hash;
use super::value::{Dict, Value};

/// `PySet_MINSIZE`.
const MINSIZE: usize = 8;
/// `LINEAR_PROBES`.
const LINEAR_PROBES: usize = 9;
/// `PERTURB_SHIFT`.
const PERTURB_SHIFT: u32 = 5;

#[derive(Clone)]
enum Slot {
    Empty,
    /// A deleted entry (CPython's `dummy`, hash -1).
    Dummy,
    Active(i64, Value),
}

impl Slot {
    fn hash(&self) -> i64 {
        match self {
            Slot::Empty => 0,
            Slot::Dummy => -1,
            Slot::Active(h, _) => *h,
        }
    }
}

/// A set or frozenset.
#[derive(Clone)]
pub struct PySet {
    table: Vec<Slot>,
    fill: usize,
    used: usize,
    frozen: bool,
}

/// What an operand of a set operation is, for the paths CPython takes.
pub enum Other<'a> {
    /// Another set or frozenset.
    Set(&'a PySet),
    /// An exact `dict` (its keys, with their hashes).
    Dict(&'a Dict),
    /// Any other iterable, already materialized.
    Items(Vec<Value>),
}

impl PySet {
    /// An empty set (`frozen`: a frozenset).
    pub fn new(frozen: bool) -> PySet {
        PySet {
            table: vec![Slot::Empty; MINSIZE],
            fill: 0,
            used: 0,
            frozen,
        }
    }

    /// `set(other)` / `frozenset(other)` (`make_new_set`).
    pub fn from_other(other: &Other<'_>, frozen: bool) -> EvalResult<PySet> {
        let mut s = PySet::new(frozen);
        s.update_internal(other)?;
        Ok(s)
    }

    /// Whether this is a frozenset.
    pub fn is_frozen(&self) -> bool {
        self.frozen
    }

    /// The Python type name.
    pub fn type_name(&self) -> &'static str {
        if self.frozen { "frozenset" } else { "set" }
    }

    /// Number of items.
    pub fn len(&self) -> usize {
        self.used
    }

    /// Whether the set is empty.
    pub fn is_empty(&self) -> bool {
        self.used == 0
    }

    /// The items in iteration (table) order.
    pub fn iter(&self) -> impl Iterator<Item = &Value> {
        self.entries().map(|(_, v)| v)
    }

    fn entries(&self) -> impl Iterator<Item = (i64, &Value)> {
        self.table.iter().filter_map(|s| match s {
            Slot::Active(h, v) => Some((*h, v)),
            _ => None,
        })
    }

    fn mask(&self) -> usize {
        self.table.len() - 1
    }

    /// The first probe and the perturbation of `hash`.
    fn start(hash: i64, mask: usize) -> (usize, u64) {
        ((hash as u64 as usize) & mask, hash as u64)
    }

    fn next_probe(i: usize, perturb: &mut u64, mask: usize) -> usize {
        *perturb >>= PERTURB_SHIFT;
        (i.wrapping_mul(5)
            .wrapping_add(1)
            .wrapping_add(*perturb as usize))
            & mask
    }

    /// `set_lookkey`: the index of the active entry equal to `key`.
    fn lookup(&self, key: &Value, hash: i64) -> Option<usize> {
        let mask = self.mask();
        let (mut i, mut perturb) = Self::start(hash, mask);
        loop {
            let probes = if i + LINEAR_PROBES <= mask {
                LINEAR_PROBES
            } else {
                0
            };
            for j in i..=i + probes {
                match self.table.get(j)? {
                    Slot::Empty => return None,
                    Slot::Active(h, k) if *h == hash && k.py_eq(key) => return Some(j),
                    _ => {}
                }
            }
            i = Self::next_probe(i, &mut perturb, mask);
        }
    }

    /// `set_add_entry`.
    fn add_entry(&mut self, key: Value, hash: i64) {
        let mask = self.mask();
        let (mut i, mut perturb) = Self::start(hash, mask);
        let mut freeslot: Option<usize> = None;
        let empty = 'probe: loop {
            let probes = if i + LINEAR_PROBES <= mask {
                LINEAR_PROBES
            } else {
                0
            };
            for j in i..=i + probes {
                match self.table.get(j) {
                    None | Some(Slot::Empty) => break 'probe j,
                    Some(Slot::Active(h, k)) if *h == hash && k.py_eq(&key) => return,
                    Some(Slot::Dummy) => freeslot = Some(j),
                    Some(Slot::Active(..)) => {}
                }
            }
            i = Self::next_probe(i, &mut perturb, mask);
        };
        if let Some(f) = freeslot {
            self.used += 1;
            self.put(f, hash, key);
            return;
        }
        self.fill += 1;
        self.used += 1;
        self.put(empty, hash, key);
        if self.fill * 5 >= mask * 3 {
            self.resize(self.growth());
        }
    }

    fn put(&mut self, at: usize, hash: i64, key: Value) {
        if let Some(slot) = self.table.get_mut(at) {
            *slot = Slot::Active(hash, key);
        }
    }

    fn growth(&self) -> usize {
        if self.used > 50_000 {
            self.used * 2
        } else {
            self.used * 4
        }
    }

    /// `set_insert_clean`: insert a key known to be absent into a table
    /// without dummies.
    fn insert_clean(table: &mut [Slot], key: Value, hash: i64) {
        let mask = table.len() - 1;
        let (mut i, mut perturb) = Self::start(hash, mask);
        loop {
            let probes = if i + LINEAR_PROBES <= mask {
                LINEAR_PROBES
            } else {
                0
            };
            for j in i..=i + probes {
                if let Some(slot @ Slot::Empty) = table.get_mut(j) {
                    *slot = Slot::Active(hash, key);
                    return;
                }
            }
            i = Self::next_probe(i, &mut perturb, mask);
        }
    }

    /// `set_table_resize`: a table of the smallest power of two above
    /// `minused`, refilled in the old table's order.
    fn resize(&mut self, minused: usize) {
        let mut newsize = MINSIZE;
        while newsize <= minused {
            newsize <<= 1;
        }
        if newsize == MINSIZE && self.table.len() == MINSIZE && self.fill == self.used {
            return;
        }
        let old = std::mem::replace(&mut self.table, vec![Slot::Empty; newsize]);
        self.fill = self.used;
        for slot in old {
            if let Slot::Active(h, k) = slot {
                Self::insert_clean(&mut self.table, k, h);
            }
        }
    }

    /// `set_discard_entry`: whether the key was there.
    fn discard_entry(&mut self, key: &Value, hash: i64) -> bool {
        match self.lookup(key, hash) {
            Some(i) => {
                if let Some(slot) = self.table.get_mut(i) {
                    *slot = Slot::Dummy;
                }
                self.used -= 1;
                true
            }
            None => false,
        }
    }

    fn clear(&mut self) {
        *self = PySet::new(self.frozen);
    }

    /// `set_contains_key`, with CPython's retry of an unhashable set key as
    /// a frozenset.
    pub fn contains(&self, key: &Value) -> EvalResult<bool> {
        let hash = match (key, py_hash(key)) {
            (_, Ok(h)) => h,
            (Value::Set(s), Err(_)) => s.as_frozen().frozen_hash(),
            (_, Err(e)) => return Err(e),
        };
        Ok(self.lookup(key, hash).is_some())
    }

    fn as_frozen(&self) -> PySet {
        let mut f = self.copy();
        f.frozen = true;
        f
    }

    /// `set_merge`.
    fn merge(&mut self, other: &PySet) {
        if other.used == 0 {
            return;
        }
        if (self.fill + other.used) * 5 >= self.mask() * 3 {
            self.resize((self.used + other.used) * 2);
        }
        if self.fill == 0 && self.mask() == other.mask() && other.fill == other.used {
            self.table.clone_from(&other.table);
            self.fill = other.fill;
            self.used = other.used;
            return;
        }
        if self.fill == 0 {
            self.fill = other.used;
            self.used = other.used;
            for (h, k) in other.entries() {
                Self::insert_clean(&mut self.table, k.clone(), h);
            }
            return;
        }
        for (h, k) in other.entries() {
            self.add_entry(k.clone(), h);
        }
    }

    /// `set_update_internal`.
    fn update_internal(&mut self, other: &Other<'_>) -> EvalResult<()> {
        match other {
            Other::Set(s) => self.merge(s),
            Other::Dict(d) => {
                if (self.fill + d.len()) * 5 >= self.mask() * 3 {
                    self.resize((self.used + d.len()) * 2);
                }
                for k in d.keys() {
                    let h = py_hash(k)?;
                    self.add_entry(k.clone(), h);
                }
            }
            Other::Items(items) => {
                for k in items {
                    let h = py_hash(k)?;
                    self.add_entry(k.clone(), h);
                }
            }
        }
        Ok(())
    }

    /// `set_copy` (a new set of the same type, built by `set_merge`).
    pub fn copy(&self) -> PySet {
        let mut s = PySet::new(self.frozen);
        s.merge(self);
        s
    }

    /// `set_union` (`a | b` is the one-operand case).
    pub fn union(&self, others: &[(Other<'_>, bool)]) -> EvalResult<PySet> {
        let mut r = self.copy();
        for (o, is_self) in others {
            if !is_self {
                r.update_internal(o)?;
            }
        }
        Ok(r)
    }

    /// `set_intersection` (`is_self`: the operand is this very object).
    pub fn intersection(&self, other: &Other<'_>, is_self: bool) -> EvalResult<PySet> {
        if is_self {
            return Ok(self.copy());
        }
        let mut r = PySet::new(self.frozen);
        match other {
            Other::Set(o) => {
                let (big, small) = if o.len() > self.len() {
                    (*o, self)
                } else {
                    (self, *o)
                };
                for (h, k) in small.entries() {
                    if big.lookup(k, h).is_some() {
                        r.add_entry(k.clone(), h);
                    }
                }
            }
            Other::Dict(d) => {
                let keys: Vec<Value> = d.keys().cloned().collect();
                self.intersect_items(&keys, &mut r)?;
            }
            Other::Items(items) => self.intersect_items(items, &mut r)?,
        }
        Ok(r)
    }

    fn intersect_items(&self, items: &[Value], r: &mut PySet) -> EvalResult<()> {
        for k in items {
            let h = py_hash(k)?;
            if self.lookup(k, h).is_some() {
                r.add_entry(k.clone(), h);
                if r.len() >= self.len() {
                    break;
                }
            }
        }
        Ok(())
    }

    /// `set_difference_update_internal`.
    fn difference_update(&mut self, other: &Other<'_>, is_self: bool) -> EvalResult<()> {
        if is_self {
            self.clear();
            return Ok(());
        }
        match other {
            Other::Set(o) => {
                let narrowed;
                let o = if (o.len() >> 3) > self.len() {
                    narrowed = self.intersection(other, false)?;
                    &narrowed
                } else {
                    *o
                };
                for (h, k) in o.entries() {
                    self.discard_entry(k, h);
                }
            }
            Other::Dict(d) => {
                for k in d.keys() {
                    let h = py_hash(k)?;
                    self.discard_entry(k, h);
                }
            }
            Other::Items(items) => {
                for k in items {
                    let h = py_hash(k)?;
                    self.discard_entry(k, h);
                }
            }
        }
        if self.fill - self.used > self.mask() / 4 {
            self.resize(self.growth());
        }
        Ok(())
    }

    /// `set_difference` (`a - b`).
    pub fn difference(&self, other: &Other<'_>, is_self: bool) -> EvalResult<PySet> {
        let other_size = match other {
            Other::Set(o) => o.len(),
            Other::Dict(d) => d.len(),
            Other::Items(_) => usize::MAX,
        };
        if other_size == usize::MAX || (self.len() >> 2) > other_size {
            let mut r = self.copy();
            r.difference_update(other, is_self)?;
            return Ok(r);
        }
        let mut r = PySet::new(self.frozen);
        for (h, k) in self.entries() {
            let found = match other {
                Other::Set(o) => o.lookup(k, h).is_some(),
                Other::Dict(d) => d.get(k).is_some(),
                Other::Items(_) => false,
            };
            if !found {
                r.add_entry(k.clone(), h);
            }
        }
        Ok(r)
    }

    /// `set_difference_multi`.
    pub fn difference_multi(&self, others: &[(Other<'_>, bool)]) -> EvalResult<PySet> {
        let Some(((first, first_self), rest)) = others.split_first() else {
            return Ok(self.copy());
        };
        let mut r = self.difference(first, *first_self)?;
        for (o, _) in rest {
            // `r` is a new object: never the operand itself.
            r.difference_update(o, false)?;
        }
        Ok(r)
    }

    /// `set_intersection_multi`.
    pub fn intersection_multi(&self, others: &[(Other<'_>, bool)]) -> EvalResult<PySet> {
        let Some(((first, first_self), rest)) = others.split_first() else {
            return Ok(self.copy());
        };
        let mut r = self.intersection(first, *first_self)?;
        for (o, _) in rest {
            r = r.intersection(o, false)?;
        }
        Ok(r)
    }

    /// `set_symmetric_difference` (`a ^ b`).
    pub fn symmetric_difference(&self, other: &Other<'_>) -> EvalResult<PySet> {
        let mut r = PySet::from_other(other, self.frozen)?;
        r.symmetric_difference_update(self);
        Ok(r)
    }

    /// `set_symmetric_difference_update` with a set operand.
    fn symmetric_difference_update(&mut self, other: &PySet) {
        for (h, k) in other.entries() {
            if !self.discard_entry(k, h) {
                self.add_entry(k.clone(), h);
            }
        }
    }

    /// `set_issubset`.
    pub fn is_subset(&self, other: &PySet) -> bool {
        self.len() <= other.len() && self.entries().all(|(h, k)| other.lookup(k, h).is_some())
    }

    /// `set_isdisjoint`.
    pub fn is_disjoint(&self, other: &PySet) -> bool {
        let (big, small) = if other.len() > self.len() {
            (other, self)
        } else {
            (self, other)
        };
        small.entries().all(|(h, k)| big.lookup(k, h).is_none())
    }

    /// `==` between two sets.
    pub fn set_eq(&self, other: &PySet) -> bool {
        self.len() == other.len() && self.is_subset(other)
    }

    /// `frozenset_hash`.
    pub fn frozen_hash(&self) -> i64 {
        fn shuffle(h: u64) -> u64 {
            ((h ^ 89_869_747) ^ (h << 16)).wrapping_mul(3_644_798_167)
        }
        let mut hash: u64 = 0;
        for slot in &self.table {
            hash ^= shuffle(slot.hash() as u64);
        }
        if (self.table.len() - self.fill) & 1 == 1 {
            hash ^= shuffle(0);
        }
        if (self.fill - self.used) & 1 == 1 {
            hash ^= shuffle(u64::MAX);
        }
        hash ^= (self.used as u64 + 1).wrapping_mul(1_927_868_237);
        hash ^= (hash >> 11) ^ (hash >> 25);
        hash = hash.wrapping_mul(69_069).wrapping_add(907_133_923);
        if hash == u64::MAX {
            hash = 590_923_713;
        }
        hash as i64
    }
}

/// `TypeError` for an operand a set method cannot iterate.
pub fn not_iterable(v: &Value) -> EvalError {
    EvalError::type_err(format!("'{}' object is not iterable", v.type_name()))
}
