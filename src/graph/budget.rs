//! The resource guard of one analysis: a wall-clock deadline
//! (`--max-analysis-time`) and a bound on the memory of its dense matrices
//! (`--max-analysis-memory`).
//!
//! Every phase of the analysis (graph, elimination, row reduction, QR and
//! LU, the simplex, the writers of the dense matrices) polls [`tick`] or
//! [`expired`] in its loops and stops early once the deadline has passed;
//! a dense matrix is sized with [`reserve`] before it is allocated, and a
//! refusal stops the analysis the same way. [`run_guarded`] then says which
//! limit was hit and the caller drops whatever partial result came back.
//! The state lives in thread-locals so the kernels keep their signatures,
//! and each lint worker thread has its own. A kernel that stops early still
//! returns well-formed values (no panics); they are only never shown.

use std::cell::Cell;
use std::time::{Duration, Instant};

thread_local! {
    static DEADLINE: Cell<Option<Instant>> = const { Cell::new(None) };
    static HIT: Cell<bool> = const { Cell::new(false) };
    static TICKS: Cell<u32> = const { Cell::new(0) };
    static MEMORY: Cell<Option<u64>> = const { Cell::new(None) };
    static USED: Cell<u64> = const { Cell::new(0) };
    static REFUSED: Cell<Option<u64>> = const { Cell::new(None) };
}

/// The limits of one guarded run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Guard {
    /// Wall-clock limit from the start of the run (`None`: none).
    pub time: Option<Duration>,
    /// Most bytes of dense matrices over the run (`None`: none).
    pub memory: Option<u64>,
}

/// What stopped a guarded run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Stop {
    /// The deadline passed.
    pub time: bool,
    /// A dense matrix was refused: the bytes the run would have needed.
    pub memory: Option<u64>,
}

impl Stop {
    /// True when the run did not finish.
    pub fn stopped(&self) -> bool {
        self.time || self.memory.is_some()
    }
}

/// Runs `f` with a deadline `limit` from now (`None`: no limit); the bool
/// is true when `f` ran past the deadline. Nested calls keep the earlier
/// deadline and restore the outer state afterwards.
pub fn run<T>(limit: Option<Duration>, f: impl FnOnce() -> T) -> (T, bool) {
    let (out, stop) = run_guarded(
        Guard {
            time: limit,
            memory: MEMORY.get(),
        },
        f,
    );
    (out, stop.time)
}

/// Runs `f` under `guard`; the [`Stop`] says which limit `f` ran into. A
/// run that finished after its deadline counts as out of time even if no
/// kernel noticed. Nested calls keep the earlier deadline and the smaller
/// memory limit, and restore the outer state afterwards.
pub fn run_guarded<T>(guard: Guard, f: impl FnOnce() -> T) -> (T, Stop) {
    let outer = (DEADLINE.get(), HIT.get(), MEMORY.get(), USED.get());
    let outer_refused = REFUSED.get();
    let mine = guard.time.and_then(|l| Instant::now().checked_add(l));
    let deadline = match (outer.0, mine) {
        (Some(a), Some(b)) => Some(a.min(b)),
        (a, b) => a.or(b),
    };
    let memory = match (outer.2, guard.memory) {
        (Some(a), Some(b)) => Some(a.min(b)),
        (a, b) => a.or(b),
    };
    DEADLINE.set(deadline);
    HIT.set(false);
    MEMORY.set(memory);
    USED.set(if outer.2.is_some() { outer.3 } else { 0 });
    REFUSED.set(None);
    let out = f();
    let late = deadline.is_some_and(|d| Instant::now() >= d);
    let stop = Stop {
        time: HIT.get() || late,
        memory: REFUSED.get(),
    };
    DEADLINE.set(outer.0);
    MEMORY.set(outer.2);
    // An outer run shares the memory it granted; it is out of time too only
    // if it was its deadline that passed.
    USED.set(if outer.2.is_some() {
        USED.get()
    } else {
        outer.3
    });
    HIT.set(outer.1 || (stop.time && outer.0.is_some() && deadline == outer.0));
    REFUSED.set(outer_refused.or(stop.memory.filter(|_| outer.2.is_some())));
    (out, stop)
}

/// True once the current deadline has passed or a matrix was refused (and
/// from then on, within the same run). Reads the clock on every call: use
/// [`tick`] in tight loops.
pub fn expired() -> bool {
    if HIT.get() || REFUSED.get().is_some() {
        return true;
    }
    let over = DEADLINE.get().is_some_and(|d| Instant::now() >= d);
    if over {
        HIT.set(true);
    }
    over
}

/// [`expired`] for loops whose steps take microseconds: reads the clock on
/// one call in 64, so polling costs a few nanoseconds per step.
pub fn tick() -> bool {
    if HIT.get() || REFUSED.get().is_some() {
        return true;
    }
    let t = TICKS.get().wrapping_add(1);
    TICKS.set(t);
    t % 64 == 0 && expired()
}

/// The current run's deadline as a value another thread can poll (the
/// state is the calling thread's): a kernel that hands part of its columns
/// to a helper thread gives it one ([`remote`]).
#[derive(Clone, Copy, Debug)]
pub struct Remote {
    deadline: Option<Instant>,
    stopped: bool,
}

/// The calling thread's deadline and whether its run has stopped already.
pub fn remote() -> Remote {
    Remote {
        deadline: DEADLINE.get(),
        stopped: HIT.get() || REFUSED.get().is_some(),
    }
}

impl Remote {
    /// [`expired`] on the deadline this was taken from; the caller's own
    /// [`expired`] sees the same deadline pass once the helper returns.
    pub fn expired(&self) -> bool {
        self.stopped || self.deadline.is_some_and(|d| Instant::now() >= d)
    }
}

/// Accounts for a dense `rows × cols` matrix of f64 about to be allocated;
/// false (and the run stops) when it would take the run's dense matrices
/// over the memory limit. Reservations add up and are never returned, so
/// the bound is on everything allocated, not on the peak.
pub fn reserve(rows: usize, cols: usize) -> bool {
    let bytes = (rows as u64).saturating_mul(cols as u64).saturating_mul(8);
    let used = USED.get().saturating_add(bytes);
    if let Some(limit) = MEMORY.get() {
        if used > limit {
            REFUSED.set(Some(REFUSED.get().unwrap_or(used).max(used)));
            return false;
        }
    }
    USED.set(used);
    true
}

/// Bytes reserved so far in the current run.
pub fn reserved() -> u64 {
    USED.get()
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

    #[test]
    fn a_late_finish_is_out_of_time_though_nothing_polled() {
        let ((), hit) = run(Some(Duration::from_millis(1)), || {
            std::thread::sleep(Duration::from_millis(5));
        });
        assert!(hit);
    }

    #[test]
    fn tick_reads_the_clock_often_enough() {
        let (n, hit) = run(Some(Duration::ZERO), || {
            (0..1000).take_while(|_| !tick()).count()
        });
        assert!(hit && n < 64, "{n}");
    }

    #[test]
    fn reservations_add_up_to_the_limit_then_stop_the_run() {
        let guard = Guard {
            time: None,
            memory: Some(700),
        };
        let ((a, b, c, e), stop) = run_guarded(guard, || {
            (reserve(5, 10), reserve(5, 10), reserve(1, 1), expired())
        });
        assert!(a && !b && c && e, "{a} {b} {c} {e}");
        assert_eq!(stop.memory, Some(800), "400 + 400 bytes are over 700");
    }

    #[test]
    fn no_memory_limit_refuses_nothing() {
        let (ok, stop) = run_guarded(Guard::default(), || reserve(usize::MAX, usize::MAX));
        assert!(ok && !stop.stopped());
        assert_eq!(reserved(), 0, "outside a run nothing is counted");
    }
}
