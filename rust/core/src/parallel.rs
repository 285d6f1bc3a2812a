//! The thread pools of the parallel work: batch scoring ([`crate::batch`]), the reference
//! enumerations of 7.1 ([`crate::brute`]) and the selection methods ([`crate::selection`]).
//!
//! rayon's global pool is not used, because it does not survive `fork`. Python's
//! `multiprocessing` forks by default on Linux. A child forked after the pool's threads started
//! inherits the pool without its threads, and its first parallel call waits forever.
//!
//! The pools here belong to the process that built them, one per size. A fork handler
//! (`pthread_atfork`) counts the forks in each child, so a forked child finds its inherited
//! pools stale and builds its own. It leaks the parent's pools: dropping them would signal
//! threads that do not exist there. The process id is checked as well, for a platform without
//! the handler (a process id alone would be fooled by a descendant given, by reuse, the id of an
//! ancestor that had scored and has since ended).

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex, Once, TryLockError};

use rayon::prelude::*;
use rayon::{ThreadPool, ThreadPoolBuilder};

use crate::error::{invalid, Error, Result};
use crate::interrupt::Shared;

/// How many pools of distinct sizes are kept (the oldest goes first).
const KEPT_POOLS: usize = 4;

/// Which process this is: its id, and how many forks led to it since the fork handler was
/// installed (see [`Process::current`]).
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
struct Process {
    pid: u32,
    forks: usize,
}

/// Incremented in the child of every fork, by the handler [`watch_forks`] installs.
static FORKS: AtomicUsize = AtomicUsize::new(0);

impl Process {
    fn current() -> Self {
        watch_forks();
        Process {
            pid: std::process::id(),
            forks: FORKS.load(Ordering::Relaxed),
        }
    }
}

/// Installs the fork handler once per process (a forked child inherits it).
fn watch_forks() {
    static INSTALLED: Once = Once::new();
    #[cfg(unix)]
    INSTALLED.call_once(|| {
        extern "C" fn in_child() {
            FORKS.fetch_add(1, Ordering::Relaxed);
        }
        // SAFETY: the handler only increments an atomic, which is async-signal-safe, as a
        // handler run in a forked child must be. Should installing fail (ENOMEM), the process
        // id still tells a forked child from its parent.
        unsafe { libc::pthread_atfork(None, None, Some(in_child)) };
    });
    #[cfg(not(unix))]
    INSTALLED.call_once(|| {});
}

/// The pools of one process, by size (0: rayon's default, one thread per core or
/// `RAYON_NUM_THREADS`).
struct Kept {
    owner: Option<Process>,
    pools: Vec<(usize, Arc<ThreadPool>)>,
}

static KEPT: Mutex<Kept> = Mutex::new(Kept {
    owner: None,
    pools: Vec::new(),
});

/// Runs `f` on a pool of `workers` threads (`None`: one per core), which the parallel iterators
/// inside `f` then use. On a thread of such a pool already (nested parallel work), `None` runs
/// `f` where it is, on that pool.
pub fn run<R: Send>(workers: Option<usize>, f: impl FnOnce() -> R + Send) -> Result<R> {
    if workers.is_none() && rayon::current_thread_index().is_some() {
        return Ok(f());
    }
    Ok(pool(pool_size(workers)?)?.install(f))
}

/// The most worker threads a pool may have. The work is bound by the cores, so more threads
/// than this only cost their start: a million took over a minute to fail ("Resource
/// temporarily unavailable").
pub const MAX_WORKERS: usize = 1024;

/// The size of the kept pool for `workers` threads (0: one per core).
fn pool_size(workers: Option<usize>) -> Result<usize> {
    match workers {
        Some(0) => Err(invalid("workers", "must be at least 1")),
        Some(w) if w > MAX_WORKERS => Err(invalid(
            "workers",
            format!("{w} is above the limit of {MAX_WORKERS} threads"),
        )),
        Some(w) => Ok(w),
        None => Ok(0),
    }
}

/// `f(0..count)` collected in order: on the calling thread for `workers == Some(1)` or at most
/// one item, on a pool otherwise, the workers under the calling thread's watch
/// ([`crate::interrupt`]) if it has one. An error is the one of the smallest index, whatever
/// the workers: items past an error already seen are skipped, those before it still run.
pub fn map_indexed<T, F>(count: usize, workers: Option<usize>, f: F) -> Result<Vec<T>>
where
    T: Send,
    F: Fn(usize) -> Result<T> + Sync + Send,
{
    // One item gains nothing from a pool, and handing it to one costs two thread wake-ups
    // (~20 µs, as much as scoring a grasp).
    let serial = match workers {
        Some(0) => false, // `run` rejects it
        Some(1) => true,
        _ => count <= 1,
    };
    if serial {
        return (0..count).map(f).collect();
    }
    let watch = Shared::current();
    let first_error = AtomicUsize::new(usize::MAX);
    let all = || {
        let each: Vec<Option<Result<T>>> = (0..count)
            .into_par_iter()
            .map(|i| {
                if i > first_error.load(Ordering::Relaxed) {
                    return None;
                }
                let r = match &watch {
                    Some(w) => w.on_worker(|| f(i)),
                    None => f(i),
                };
                if r.is_err() {
                    first_error.fetch_min(i, Ordering::Relaxed);
                }
                Some(r)
            })
            .collect();
        // Skipped items all follow the least failed index, where the collection stops.
        each.into_iter()
            .map(|r| {
                r.unwrap_or_else(|| {
                    Err(Error::Numerical("an item skipped before any error".into()))
                })
            })
            .collect()
    };
    match &watch {
        Some(w) if w.has_hook() && rayon::current_thread_index().is_none() => {
            watched_on_pool(workers, all, w)
        }
        _ => run(workers, all)?,
    }
}

/// `job` on a pool of `workers` threads while the calling thread, which is being watched
/// ([`crate::interrupt`]), calls the watch's hook between waits for it: a thread that waits
/// inside `install` could not. The workers see the stop flag at their next poll.
fn watched_on_pool<T: Send>(
    workers: Option<usize>,
    job: impl FnOnce() -> Result<T> + Send,
    watch: &Shared,
) -> Result<T> {
    let pool = pool(pool_size(workers)?)?;
    let (done, finished) = std::sync::mpsc::channel();
    pool.in_place_scope(|scope| {
        scope.spawn(move |_| {
            // The receiver waits below until this arrives; it cannot have gone.
            let _ = done.send(job());
        });
        loop {
            match finished.recv_timeout(crate::interrupt::CHECK_INTERVAL) {
                Ok(results) => return results,
                Err(std::sync::mpsc::RecvTimeoutError::Timeout) => watch.check(),
                Err(std::sync::mpsc::RecvTimeoutError::Disconnected) => {
                    // The job panicked before sending; the scope re-raises the panic.
                    return Err(Error::Numerical("a worker thread failed".into()));
                }
            }
        }
    })
}

/// The kept pool of `size` threads (0: rayon's default), built on first use in this process.
pub(crate) fn pool(size: usize) -> Result<Arc<ThreadPool>> {
    let process = Process::current();
    if let Some(p) = with_kept(process, |kept| find(kept, size)).flatten() {
        return Ok(p);
    }
    // Built outside the lock: starting threads takes ~50 µs each.
    let built = Arc::new(
        ThreadPoolBuilder::new()
            .num_threads(size)
            .build()
            .map_err(|e| Error::Numerical(format!("cannot start worker threads: {e}")))?,
    );
    let kept = with_kept(process, |kept| {
        if let Some(p) = find(kept, size) {
            return (p, None); // another thread built one meanwhile
        }
        let oldest = (kept.pools.len() == KEPT_POOLS).then(|| kept.pools.remove(0));
        kept.pools.push((size, Arc::clone(&built)));
        (Arc::clone(&built), oldest)
    });
    // The evicted pool is dropped here, outside the lock; its threads end once no caller
    // holds it.
    Ok(kept.map_or(built, |(p, _oldest)| p))
}

fn find(kept: &Kept, size: usize) -> Option<Arc<ThreadPool>> {
    kept.pools
        .iter()
        .find(|(s, _)| *s == size)
        .map(|(_, p)| Arc::clone(p))
}

/// How many times [`with_kept`] tries the lock, yielding in between, before it goes without.
const LOCK_TRIES: usize = 1000;

/// `f` on the kept pools of `process` (the current one); `None` (the caller goes without the cache) when the lock
/// stays taken. It is held only for a lookup or a push, so another thread releases it within
/// a few tries; but a child forked while another thread held it inherits it locked for good,
/// and must not wait for it.
fn with_kept<T>(process: Process, f: impl FnOnce(&mut Kept) -> T) -> Option<T> {
    let mut tries = 0;
    let mut kept = loop {
        match KEPT.try_lock() {
            Ok(guard) => break guard,
            // The list is only pushed to and removed from: a panic cannot leave it half-written.
            Err(TryLockError::Poisoned(poisoned)) => break poisoned.into_inner(),
            Err(TryLockError::WouldBlock) if tries < LOCK_TRIES => {
                tries += 1;
                std::thread::yield_now();
            }
            Err(TryLockError::WouldBlock) => return None,
        }
    };
    if kept.owner != Some(process) {
        // The first call, or a forked child: the parent's pools have no threads here.
        std::mem::forget(std::mem::take(&mut kept.pools));
        kept.owner = Some(process);
    }
    Some(f(&mut kept))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn worker_counts_are_bounded() {
        assert!(matches!(
            pool_size(Some(0)),
            Err(Error::InvalidInput {
                name: "workers",
                ..
            })
        ));
        assert_eq!(pool_size(Some(MAX_WORKERS)).unwrap(), MAX_WORKERS);
        assert!(matches!(
            run(Some(MAX_WORKERS + 1), || ()),
            Err(Error::InvalidInput {
                name: "workers",
                ..
            })
        ));
    }

    #[test]
    fn pools_are_kept_per_size_and_the_oldest_goes() {
        // A size no other test uses. The tests running beside this one use at most three other
        // sizes (0, 2, 3), too few to evict it between its two lookups.
        let first = pool(17).unwrap();
        assert_eq!(first.current_num_threads(), 17);
        assert!(Arc::ptr_eq(&first, &pool(17).unwrap()));
        for w in 18..18 + KEPT_POOLS {
            assert_eq!(pool(w).unwrap().current_num_threads(), w);
        }
        assert!(!Arc::ptr_eq(&first, &pool(17).unwrap()));
    }

    #[test]
    fn nested_work_stays_on_its_pool() {
        let sizes = run(Some(3), || {
            (0..8)
                .into_par_iter()
                .map(|_| run(None, rayon::current_num_threads).unwrap())
                .collect::<Vec<_>>()
        })
        .unwrap();
        assert_eq!(sizes, vec![3; 8]);
        assert!(run(Some(0), || ()).is_err());
    }

    #[test]
    fn one_item_runs_on_the_calling_thread() {
        for workers in [None, Some(2), Some(3)] {
            let on = map_indexed(1, workers, |_| Ok(rayon::current_thread_index())).unwrap();
            assert_eq!(on, vec![None]);
        }
        assert!(map_indexed(1, Some(0), Ok).is_err());
        assert!(map_indexed(0, Some(0), Ok).is_err());
    }

    #[cfg(unix)]
    #[test]
    fn a_forked_child_counts_as_another_process() {
        let parent = Process::current();
        assert_eq!(parent, Process::current());
        // SAFETY: the child only reads an atomic and its process id, then leaves by `_exit`,
        // all async-signal-safe, as a child forked from the multithreaded test harness needs.
        let child = unsafe { libc::fork() };
        assert!(child >= 0, "fork failed");
        if child == 0 {
            let seen = Process::current();
            let ok = seen.forks == parent.forks + 1 && seen != parent;
            unsafe { libc::_exit(if ok { 0 } else { 1 }) };
        }
        let mut status = 0;
        assert_eq!(unsafe { libc::waitpid(child, &mut status, 0) }, child);
        assert!(libc::WIFEXITED(status) && libc::WEXITSTATUS(status) == 0);
        // A fork is counted in the child only: the parent is still the same process.
        assert_eq!(parent, Process::current());
    }

    #[test]
    fn a_watched_map_stops_its_workers() {
        fn stop() -> bool {
            true
        }
        let started = std::time::Instant::now();
        for workers in [Some(1), Some(2), None] {
            let stopped = crate::interrupt::watched(stop, || {
                map_indexed(4, workers, |_| loop {
                    crate::interrupt::poll()?;
                    if started.elapsed().as_secs() > 20 {
                        return Ok(());
                    }
                })
            });
            assert!(matches!(stopped, Err(Error::Interrupted)), "{workers:?}");
        }
    }

    #[test]
    fn every_worker_count_gives_the_serial_result() {
        let serial = map_indexed(1000, Some(1), |i| Ok(i * i)).unwrap();
        for workers in [None, Some(2), Some(3), Some(3)] {
            assert_eq!(map_indexed(1000, workers, |i| Ok(i * i)).unwrap(), serial);
        }
        assert!(map_indexed(10, Some(0), Ok).is_err());
        for workers in [Some(1), Some(2), None] {
            let failed = map_indexed(1000, workers, |i| match i % 97 {
                57 => Err(invalid("wrenches", format!("bad {i}"))),
                _ => Ok(i),
            });
            assert_eq!(failed, Err(invalid("wrenches", "bad 57")));
        }
    }
}
