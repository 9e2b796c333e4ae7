//! Arenas and typed handles: the IR's items live in vectors and refer to
//! each other by index, resolved once by the reader.

use std::fmt;
use std::marker::PhantomData;
use std::num::NonZeroU32;

/// An index into an [`Arena<T>`]. Held as the index plus one, so an
/// `Option<Handle<T>>` is 4 bytes, not 8 (a joint holds two).
pub struct Handle<T> {
    index: NonZeroU32,
    _marker: PhantomData<fn() -> T>,
}

impl<T> Handle<T> {
    pub fn new(index: usize) -> Handle<T> {
        let plus_one = u32::try_from(index)
            .ok()
            .and_then(|i| i.checked_add(1))
            .and_then(NonZeroU32::new)
            .unwrap_or(NonZeroU32::MAX);
        Handle {
            index: plus_one,
            _marker: PhantomData,
        }
    }
    pub fn index(self) -> usize {
        (self.index.get() - 1) as usize
    }
}

impl<T> Clone for Handle<T> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<T> Copy for Handle<T> {}
impl<T> PartialEq for Handle<T> {
    fn eq(&self, o: &Self) -> bool {
        self.index == o.index
    }
}
impl<T> Eq for Handle<T> {}
impl<T> PartialOrd for Handle<T> {
    fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}
impl<T> Ord for Handle<T> {
    fn cmp(&self, o: &Self) -> std::cmp::Ordering {
        self.index.cmp(&o.index)
    }
}
impl<T> std::hash::Hash for Handle<T> {
    fn hash<H: std::hash::Hasher>(&self, h: &mut H) {
        // The index itself, as before the offset (hash orders unchanged).
        (self.index.get() - 1).hash(h)
    }
}
impl<T> fmt::Debug for Handle<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "#{}", self.index())
    }
}

/// A growable store of `T`s addressed by [`Handle<T>`].
///
/// The items are one vector, or two when another arena was appended to a
/// non-empty one ([`Arena::append`]): the second is then taken as it is,
/// not copied (the second half of a large file's links and joints, read on
/// another thread, are 7 MB of the 20,000-link chain). Handles and
/// iteration see one sequence either way.
#[derive(Clone)]
pub struct Arena<T> {
    items: Vec<T>,
    /// The items after `items`; empty unless `items` is not.
    tail: Vec<T>,
}

impl<T> Default for Arena<T> {
    fn default() -> Self {
        Arena {
            items: Vec::new(),
            tail: Vec::new(),
        }
    }
}

impl<T: fmt::Debug> fmt::Debug for Arena<T> {
    /// The items as one list, however they are held.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Arena")
            .field("items", &self.values().collect::<Vec<_>>())
            .finish()
    }
}

impl<T> Arena<T> {
    pub fn new() -> Arena<T> {
        Arena::default()
    }
    /// The vector new items go to.
    fn last(&mut self) -> &mut Vec<T> {
        if self.tail.is_empty() {
            &mut self.items
        } else {
            &mut self.tail
        }
    }
    /// Room for `n` more items without growing.
    pub fn reserve(&mut self, n: usize) {
        self.last().reserve_exact(n);
    }
    /// The items in order, taken out of the arena.
    pub fn into_values(self) -> std::iter::Chain<std::vec::IntoIter<T>, std::vec::IntoIter<T>> {
        self.items.into_iter().chain(self.tail)
    }
    /// Moves every item of `other` to the end of this arena, in order. The
    /// first arena appended to a non-empty one is kept as it is, not copied.
    pub fn append(&mut self, other: Arena<T>) {
        for mut part in [other.items, other.tail] {
            if part.is_empty() {
                continue;
            }
            if self.items.is_empty() {
                self.items = part;
            } else if self.tail.is_empty() {
                self.tail = part;
            } else {
                self.tail.append(&mut part);
            }
        }
    }
    pub fn push(&mut self, item: T) -> Handle<T> {
        let h = Handle::new(self.len());
        self.last().push(item);
        h
    }
    pub fn get(&self, h: Handle<T>) -> Option<&T> {
        let i = h.index();
        match self.items.get(i) {
            Some(t) => Some(t),
            None => self.tail.get(i.checked_sub(self.items.len())?),
        }
    }
    pub fn get_mut(&mut self, h: Handle<T>) -> Option<&mut T> {
        let i = h.index();
        let head = self.items.len();
        match i.checked_sub(head) {
            None => self.items.get_mut(i),
            Some(j) => self.tail.get_mut(j),
        }
    }
    pub fn len(&self) -> usize {
        self.items.len() + self.tail.len()
    }
    pub fn is_empty(&self) -> bool {
        self.items.is_empty() && self.tail.is_empty()
    }
    pub fn iter(&self) -> impl ExactSizeIterator<Item = (Handle<T>, &T)> + DoubleEndedIterator {
        self.values().enumerate().map(|(i, t)| (Handle::new(i), t))
    }
    pub fn handles(
        &self,
    ) -> impl ExactSizeIterator<Item = Handle<T>> + DoubleEndedIterator + use<T> {
        (0..self.len()).map(Handle::new)
    }
    pub fn values(&self) -> Values<'_, T> {
        Values {
            head: self.items.iter(),
            tail: self.tail.iter(),
        }
    }
    pub fn values_mut(&mut self) -> ValuesMut<'_, T> {
        ValuesMut {
            head: self.items.iter_mut(),
            tail: self.tail.iter_mut(),
        }
    }
}

impl<T> std::ops::Index<Handle<T>> for Arena<T> {
    type Output = T;
    /// Handles come from the same arena (the reader resolves them), so
    /// indexing cannot fail for handles the IR holds.
    #[allow(
        clippy::indexing_slicing,
        reason = "a handle is issued by the arena it indexes (the reader resolves names once); Arena::get is the checked form"
    )]
    fn index(&self, h: Handle<T>) -> &T {
        let i = h.index();
        let head = self.items.len();
        if i < head {
            &self.items[i]
        } else {
            &self.tail[i - head]
        }
    }
}

/// The items of an [`Arena`] in order ([`Arena::values`]).
pub struct Values<'a, T> {
    head: std::slice::Iter<'a, T>,
    tail: std::slice::Iter<'a, T>,
}

impl<'a, T> Iterator for Values<'a, T> {
    type Item = &'a T;
    fn next(&mut self) -> Option<&'a T> {
        self.head.next().or_else(|| self.tail.next())
    }
    fn size_hint(&self) -> (usize, Option<usize>) {
        let n = self.head.len() + self.tail.len();
        (n, Some(n))
    }
}

impl<T> DoubleEndedIterator for Values<'_, T> {
    fn next_back(&mut self) -> Option<Self::Item> {
        self.tail.next_back().or_else(|| self.head.next_back())
    }
}

impl<T> ExactSizeIterator for Values<'_, T> {}

impl<T> Clone for Values<'_, T> {
    fn clone(&self) -> Self {
        Values {
            head: self.head.clone(),
            tail: self.tail.clone(),
        }
    }
}

/// The items of an [`Arena`] in order, to change ([`Arena::values_mut`]).
pub struct ValuesMut<'a, T> {
    head: std::slice::IterMut<'a, T>,
    tail: std::slice::IterMut<'a, T>,
}

impl<'a, T> Iterator for ValuesMut<'a, T> {
    type Item = &'a mut T;
    fn next(&mut self) -> Option<&'a mut T> {
        self.head.next().or_else(|| self.tail.next())
    }
    fn size_hint(&self) -> (usize, Option<usize>) {
        let n = self.head.len() + self.tail.len();
        (n, Some(n))
    }
}

impl<T> DoubleEndedIterator for ValuesMut<'_, T> {
    fn next_back(&mut self) -> Option<Self::Item> {
        self.tail.next_back().or_else(|| self.head.next_back())
    }
}

impl<T> ExactSizeIterator for ValuesMut<'_, T> {}

/// Handles by name, borrowing the names from their arena: lookups only,
/// never iterated, so the hash order shows nowhere. Keyed by the names'
/// bytes: a [`Name`](super::Name) gives them as they are, where its `&str`
/// checks their UTF-8 again (117 instructions a name, for each of the
/// 20,000-link chain's joints' links, and each of 500,000 pulleys).
pub type ByName<'a, T> = foldhash::HashMap<&'a [u8], Handle<T>>;

/// An item with a name its arena is indexed by.
pub trait Named {
    fn name(&self) -> &str;
    /// The name's bytes, which order as the name does (`str`s compare
    /// bytewise): what a [`NameIndex`] sorts and searches by. A
    /// [`Name`](super::Name) gives them without checking its UTF-8 again
    /// (that was 15% of `lint` of the 20,000-link chain, in the sort).
    fn name_bytes(&self) -> &[u8] {
        self.name().as_bytes()
    }
}

/// The first 16 bytes of `name`, zeros after a shorter one, as a number
/// that orders as they do. Two names whose keys differ order as their keys
/// (at the first byte where the keys differ, either both names have that
/// byte, or the one that ended is a prefix of the other); equal keys say
/// nothing, and the names are compared whole.
fn prefix_key(name: &[u8]) -> u128 {
    let mut k = [0u8; 16];
    for (slot, b) in k.iter_mut().zip(name) {
        *slot = *b;
    }
    u128::from_be_bytes(k)
}

/// The handles of an arena's first definitions, sorted by name and looked
/// up by binary search against the arena's own names: 4 bytes a name, not
/// the copy of each name a `BTreeMap<String, Handle>` held (the
/// 20,000-link chain's two maps were ~3 MB of lint's peak).
#[derive(Debug, Clone)]
pub struct NameIndex<T> {
    sorted: Vec<Handle<T>>,
}

impl<T> Default for NameIndex<T> {
    fn default() -> Self {
        NameIndex { sorted: Vec::new() }
    }
}

impl<T: Named> NameIndex<T> {
    /// The index of `firsts`, handles of `arena` with distinct names.
    pub fn new(arena: &Arena<T>, firsts: Vec<Handle<T>>) -> NameIndex<T> {
        let name = |h: Handle<T>| arena.get(h).map_or(&[][..], |t| t.name_bytes());
        // Sorted by each name's first 16 bytes as one number, then by the
        // whole name where those are equal: the same order, with most
        // comparisons one instruction, not a call reaching into the arena
        // (the sorts of the 20,000-link chain's names were 7% of its lint).
        let mut keyed: Vec<(u128, Handle<T>)> = firsts
            .into_iter()
            .map(|h| (prefix_key(name(h)), h))
            .collect();
        keyed.sort_unstable_by(|a, b| a.0.cmp(&b.0).then_with(|| name(a.1).cmp(name(b.1))));
        NameIndex {
            sorted: keyed.into_iter().map(|(_, h)| h).collect(),
        }
    }
    /// The handle named `name` (`arena` is the one the index was built on).
    pub fn get(&self, arena: &Arena<T>, name: &str) -> Option<Handle<T>> {
        let i = self
            .sorted
            .binary_search_by(|h| {
                let n = arena.get(*h).map_or(&[][..], |t| t.name_bytes());
                n.cmp(name.as_bytes())
            })
            .ok()?;
        self.sorted.get(i).copied()
    }
    pub fn len(&self) -> usize {
        self.sorted.len()
    }
    pub fn is_empty(&self) -> bool {
        self.sorted.is_empty()
    }
    /// The indexed handles in name order.
    pub fn handles(&self) -> impl ExactSizeIterator<Item = Handle<T>> + '_ {
        self.sorted.iter().copied()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, Clone, PartialEq)]
    struct N(Vec<u8>);
    impl Named for N {
        fn name(&self) -> &str {
            std::str::from_utf8(&self.0).unwrap_or("")
        }
        fn name_bytes(&self) -> &[u8] {
            &self.0
        }
    }

    fn arena(items: &[u32]) -> Arena<u32> {
        let mut a = Arena::new();
        for &i in items {
            a.push(i);
        }
        a
    }

    /// Everything an arena shows, in one list per view.
    fn views(a: &mut Arena<u32>) -> Vec<Vec<u32>> {
        let by_handle = a.handles().map(|h| a[h]).collect();
        let by_get = a.handles().map(|h| *a.get(h).unwrap()).collect();
        let by_iter = a.iter().map(|(h, v)| v + 1000 * h.index() as u32).collect();
        let back = a.values().rev().copied().collect();
        let mixed = {
            // from both ends at once, across the two parts
            let mut it = a.values();
            let mut out = Vec::new();
            while let (Some(x), y) = (it.next(), it.next_back()) {
                out.push(*x);
                out.extend(y.copied());
            }
            out
        };
        let lens = vec![
            a.len() as u32,
            a.values().len() as u32,
            a.iter().len() as u32,
        ];
        for v in a.values_mut() {
            *v += 1;
        }
        let after_mut = a.values().copied().collect();
        let last = a.handles().next_back().map(|h| {
            *a.get_mut(h).unwrap() += 1;
            a[h]
        });
        vec![
            by_handle,
            by_get,
            by_iter,
            back,
            mixed,
            lens,
            after_mut,
            last.into_iter().collect(),
        ]
    }

    #[test]
    fn an_appended_arena_is_one_sequence() {
        // one vector, and the same items as two (append takes the second
        // as it is), then pushed to and appended again (a copy)
        let mut one = arena(&[1, 2, 3, 4, 5, 6, 7]);
        let mut two = arena(&[1, 2, 3]);
        two.append(arena(&[4, 5]));
        assert!(!two.tail.is_empty());
        two.push(6);
        two.append(arena(&[7]));
        assert_eq!(format!("{one:?}"), format!("{two:?}"));
        assert_eq!(views(&mut one), views(&mut two));
        assert_eq!(
            one.into_values().collect::<Vec<_>>(),
            two.into_values().collect::<Vec<_>>()
        );
        // appended to an empty arena, or an empty one appended
        let mut three = Arena::new();
        three.append(arena(&[1, 2]));
        three.append(Arena::new());
        assert!(three.tail.is_empty());
        assert_eq!(three.values().copied().collect::<Vec<_>>(), [1, 2]);
        // out of range is none, in either part
        assert_eq!(three.get(Handle::new(2)), None);
        let mut four = arena(&[1]);
        four.append(arena(&[2]));
        assert_eq!(four.get(Handle::new(2)), None);
        assert_eq!(four.get_mut(Handle::new(5)), None);
    }

    #[test]
    fn name_index_orders_bytewise() {
        // names sharing their first 16 bytes, prefixes of each other,
        // bytes 0 and 255 (an arena built by hand can hold any bytes)
        let mut names: Vec<Vec<u8>> = vec![
            b"".to_vec(),
            b"a".to_vec(),
            b"a\0".to_vec(),
            b"a\0b".to_vec(),
            b"ab".to_vec(),
            vec![0xff; 20],
            vec![0xff; 16],
            b"link_0123456789ab".to_vec(),
            b"link_0123456789aa".to_vec(),
            b"link_0123456789a".to_vec(),
            b"link_0123456789".to_vec(),
            b"link_0123456789abc".to_vec(),
        ];
        let mut seed = 7u64;
        for _ in 0..500 {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let len = (seed >> 59) as usize + 12;
            let name: Vec<u8> = (0..len)
                .map(|i| b"ab_\0"[((seed >> (i % 60)) & 3) as usize])
                .collect();
            if !names.contains(&name) {
                names.push(name);
            }
        }
        let mut a = Arena::new();
        let firsts: Vec<Handle<N>> = names.iter().map(|n| a.push(N(n.clone()))).collect();
        let index = NameIndex::new(&a, firsts);
        let got: Vec<&[u8]> = index.handles().map(|h| a[h].0.as_slice()).collect();
        let mut want: Vec<&[u8]> = names.iter().map(Vec::as_slice).collect();
        want.sort();
        assert_eq!(got, want);
    }
}
