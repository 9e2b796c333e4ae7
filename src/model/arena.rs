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
#[derive(Debug, Clone)]
pub struct Arena<T> {
    items: Vec<T>,
}

impl<T> Default for Arena<T> {
    fn default() -> Self {
        Arena { items: Vec::new() }
    }
}

impl<T> Arena<T> {
    pub fn new() -> Arena<T> {
        Arena::default()
    }
    /// Room for `n` more items without growing.
    pub fn reserve(&mut self, n: usize) {
        self.items.reserve_exact(n);
    }
    /// The items in order, taken out of the arena.
    pub fn into_values(self) -> std::vec::IntoIter<T> {
        self.items.into_iter()
    }
    pub fn push(&mut self, item: T) -> Handle<T> {
        let h = Handle::new(self.items.len());
        self.items.push(item);
        h
    }
    pub fn get(&self, h: Handle<T>) -> Option<&T> {
        self.items.get(h.index())
    }
    pub fn get_mut(&mut self, h: Handle<T>) -> Option<&mut T> {
        self.items.get_mut(h.index())
    }
    pub fn len(&self) -> usize {
        self.items.len()
    }
    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }
    pub fn iter(&self) -> impl ExactSizeIterator<Item = (Handle<T>, &T)> + DoubleEndedIterator {
        self.items
            .iter()
            .enumerate()
            .map(|(i, t)| (Handle::new(i), t))
    }
    pub fn handles(
        &self,
    ) -> impl ExactSizeIterator<Item = Handle<T>> + DoubleEndedIterator + use<T> {
        (0..self.items.len()).map(Handle::new)
    }
    pub fn values(&self) -> std::slice::Iter<'_, T> {
        self.items.iter()
    }
    pub fn values_mut(&mut self) -> std::slice::IterMut<'_, T> {
        self.items.iter_mut()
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
        &self.items[h.index()]
    }
}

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
    pub fn new(arena: &Arena<T>, mut firsts: Vec<Handle<T>>) -> NameIndex<T> {
        let name = |h: &Handle<T>| arena.get(*h).map_or(&[][..], |t| t.name_bytes());
        firsts.sort_unstable_by(|a, b| name(a).cmp(name(b)));
        NameIndex { sorted: firsts }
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
