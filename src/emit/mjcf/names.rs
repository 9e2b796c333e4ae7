//! Unique names within one MJCF namespace (joints, meshes, actuators…).

use std::collections::BTreeSet;

/// Names taken so far.
#[derive(Debug, Default, Clone)]
pub struct NameSet {
    taken: BTreeSet<String>,
}

impl NameSet {
    /// A set already holding `names`.
    pub fn with<'a>(names: impl IntoIterator<Item = &'a str>) -> NameSet {
        NameSet {
            taken: names.into_iter().map(str::to_string).collect(),
        }
    }

    /// `want` if free, else `want_2`, `want_3`, …; the result is taken.
    pub fn claim(&mut self, want: &str) -> String {
        let mut name = want.to_string();
        let mut n = 2;
        while self.taken.contains(&name) {
            name = format!("{want}_{n}");
            n += 1;
        }
        self.taken.insert(name.clone());
        name
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn claims_unique() {
        let mut s = NameSet::with(["a"]);
        assert_eq!(s.claim("a"), "a_2");
        assert_eq!(s.claim("a"), "a_3");
        assert_eq!(s.claim("b"), "b");
    }
}
