//! The wall-clock guard of one analysis (`--max-analysis-time`).
//!
//! The analysis kernels (elimination, row reduction, the simplex) poll
//! [`expired`] at their loop heads and stop early once the deadline has
//! passed; [`run`] then reports that the limit was hit and the caller drops
//! whatever partial result came back. The deadline lives in a thread-local
//! so the kernels keep their signatures, and each lint worker thread has its
//! own. A kernel that stops early still returns well-formed values (right
//! dimensions, no panics); they are only never shown.

use std::cell::Cell;
use std::time::{Duration, Instant};

thread_local! {
    static DEADLINE: Cell<Option<Instant>> = const { Cell::new(None) };
    static HIT: Cell<bool> = const { Cell::new(false) };
}

/// Runs `f` with a deadline `limit` from now (`None`: no limit); the bool
/// is true when `f` ran past the deadline. Nested calls keep the earlier
/// deadline and restore the outer state afterwards.
pub fn run<T>(limit: Option<Duration>, f: impl FnOnce() -> T) -> (T, bool) {
    let outer = (DEADLINE.get(), HIT.get());
    let mine = limit.and_then(|l| Instant::now().checked_add(l));
    let deadline = match (outer.0, mine) {
        (Some(a), Some(b)) => Some(a.min(b)),
        (a, b) => a.or(b),
    };
    DEADLINE.set(deadline);
    HIT.set(false);
    let out = f();
    let hit = HIT.get();
    DEADLINE.set(outer.0);
    // The outer run is out of time too only if it was its deadline that passed.
    HIT.set(outer.1 || (hit && outer.0.is_some() && deadline == outer.0));
    (out, hit)
}

/// True once the current deadline has passed (and from then on, within
/// the same [`run`]).
pub fn expired() -> bool {
    if HIT.get() {
        return true;
    }
    let over = DEADLINE.get().is_some_and(|d| Instant::now() >= d);
    if over {
        HIT.set(true);
    }
    over
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_limit_never_expires() {
        let (v, hit) = run(None, || {
            std::thread::sleep(Duration::from_millis(2));
            expired()
        });
        assert!(!v && !hit);
    }

    #[test]
    fn zero_limit_expires_and_restores() {
        let (v, hit) = run(Some(Duration::ZERO), expired);
        assert!(v && hit);
        assert!(!expired(), "outside run there is no deadline");
    }

    #[test]
    fn inner_limit_cannot_extend_outer() {
        let ((inner, inner_hit), outer_hit) = run(Some(Duration::ZERO), || {
            run(Some(Duration::from_secs(3600)), expired)
        });
        assert!(inner && inner_hit && outer_hit);
    }
}
