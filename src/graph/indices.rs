//! [`Indices`]: a short list of indices held inline, for the per-pair lists
//! of the graph (the tendons over a pulley pair, an f-circuit's path and
//! edges). A 1000-joint chain has 500,000 pairs, each with one tendon and a
//! path of four vertices: 1.5 million small `Vec`s before, none now.

use std::fmt;

/// A list of indices: up to `N` inline, a `Vec` beyond. Reads as a slice;
/// compares, and prints with `{:?}`, as one.
#[derive(Clone)]
pub struct Indices<const N: usize>(Repr<N>);

#[derive(Clone)]
enum Repr<const N: usize> {
    Inline { len: u8, items: [usize; N] },
    Heap(Vec<usize>),
}

impl<const N: usize> Indices<N> {
    /// An empty list.
    pub fn new() -> Self {
        Indices(Repr::Inline {
            len: 0,
            items: [0; N],
        })
    }

    /// Appends `x`; past `N` items the list moves to the heap.
    pub fn push(&mut self, x: usize) {
        match &mut self.0 {
            Repr::Inline { len, items } => {
                if let Some(slot) = items.get_mut(usize::from(*len)) {
                    *slot = x;
                    *len += 1;
                } else {
                    let mut v = Vec::with_capacity(N * 2 + 1);
                    v.extend_from_slice(items);
                    v.push(x);
                    self.0 = Repr::Heap(v);
                }
            }
            Repr::Heap(v) => v.push(x),
        }
    }

    pub fn as_slice(&self) -> &[usize] {
        match &self.0 {
            Repr::Inline { len, items } => items.get(..usize::from(*len)).unwrap_or_default(),
            Repr::Heap(v) => v,
        }
    }
}

impl<const N: usize> Default for Indices<N> {
    fn default() -> Self {
        Self::new()
    }
}

impl<const N: usize> std::ops::Deref for Indices<N> {
    type Target = [usize];
    fn deref(&self) -> &[usize] {
        self.as_slice()
    }
}

impl<const N: usize> From<&[usize]> for Indices<N> {
    fn from(s: &[usize]) -> Self {
        let mut items = [0; N];
        match (items.get_mut(..s.len()), u8::try_from(s.len())) {
            (Some(to), Ok(len)) => {
                to.copy_from_slice(s);
                Indices(Repr::Inline { len, items })
            }
            _ => Indices(Repr::Heap(s.to_vec())),
        }
    }
}

impl<const N: usize> From<Vec<usize>> for Indices<N> {
    fn from(v: Vec<usize>) -> Self {
        if v.len() <= N {
            Indices::from(v.as_slice())
        } else {
            Indices(Repr::Heap(v))
        }
    }
}

impl<const N: usize> FromIterator<usize> for Indices<N> {
    fn from_iter<I: IntoIterator<Item = usize>>(iter: I) -> Self {
        let mut out = Indices::new();
        for x in iter {
            out.push(x);
        }
        out
    }
}

impl<'a, const N: usize> IntoIterator for &'a Indices<N> {
    type Item = &'a usize;
    type IntoIter = std::slice::Iter<'a, usize>;
    fn into_iter(self) -> Self::IntoIter {
        self.as_slice().iter()
    }
}

impl<const N: usize> PartialEq for Indices<N> {
    fn eq(&self, other: &Self) -> bool {
        self.as_slice() == other.as_slice()
    }
}

impl<const N: usize> Eq for Indices<N> {}

impl<const N: usize> PartialEq<Vec<usize>> for Indices<N> {
    fn eq(&self, other: &Vec<usize>) -> bool {
        self.as_slice() == other.as_slice()
    }
}

impl<const N: usize> fmt::Debug for Indices<N> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.as_slice().fmt(f)
    }
}

#[cfg(test)]
mod tests {
    use super::Indices;

    #[test]
    fn inline_then_heap_reads_as_the_items_pushed() {
        let mut l = Indices::<2>::new();
        let mut v = Vec::new();
        for x in [7, 3, 9, 1, 4] {
            l.push(x);
            v.push(x);
            assert_eq!(l.as_slice(), v.as_slice());
            assert_eq!(l, Indices::<2>::from(v.as_slice()));
            assert_eq!(l, Indices::<2>::from(v.clone()));
            assert_eq!(format!("{l:?}"), format!("{v:?}"));
        }
        let collected: Indices<3> = v.iter().copied().collect();
        assert_eq!(collected, v);
        assert!(Indices::<1>::new().is_empty());
    }
}
