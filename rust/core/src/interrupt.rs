//! Stopping a long computation from outside: Ctrl-C in Python.
//!
//! The engine's long loops (the expansion's support queries, the reference enumerations'
//! subsets, d(W*)'s bases, the LPs' pivots ([`crate::lp`]) and the closure test's passes, the
//! antipodal rays, the planar enumeration's pairs and the arrangement sweep's lines) call
//! [`poll`] at every step. Outside [`watched`], a poll is a
//! thread-local read and nothing else. Inside it, every few polls look at the clock (every
//! one while polls come more than a few ms apart, up to every 64th in a fast loop), and at
//! most every [`CHECK_INTERVAL`] it calls the watcher's hook (the Python bindings run the
//! pending signal handlers there); once the hook says stop, every poll returns
//! [`Error::Interrupted`].
//!
//! Worker threads of [`crate::parallel`] share the watching thread's stop flag (they never call
//! the hook: Python runs signal handlers on its main thread only), and the watching thread,
//! which waits for them, calls the hook between waits.

use std::cell::RefCell;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

use crate::error::{Error, Result};

/// How often a watched computation calls its hook, at most.
pub const CHECK_INTERVAL: Duration = Duration::from_millis(50);

/// A hook that took `t` is not called again for `HOOK_SHARE · t` (when that is longer than
/// [`CHECK_INTERVAL`], and at most [`LONGEST_INTERVAL`]), so hooks take at most 1/`HOOK_SHARE`
/// of the time. The Python bindings' hook takes the GIL, and while another Python thread
/// computes it waits for it up to that thread's switch interval (5 ms): every 50 ms that
/// slowed such a process by ~15 %.
const HOOK_SHARE: u32 = 50;

/// The longest wait between two calls of the hook (one that runs a slow signal handler, say).
const LONGEST_INTERVAL: Duration = Duration::from_secs(1);

/// The most polls between two looks at the clock: a poll then costs a thread-local decrement.
/// A watch starts at one and doubles its stride while looks come less than
/// [`CHECK_INTERVAL`] / 8 apart, halving it when they come more than half of it apart: with a
/// fixed 64, a loop polling every 40 ms (an expansion in R¹²) saw Ctrl-C after 2.5 s.
const POLLS_PER_CHECK: u32 = 64;

/// What the current thread's polls report to.
struct Watch {
    shared: Shared,
    countdown: u32,
    /// Polls between looks at the clock now (1 to [`POLLS_PER_CHECK`]).
    stride: u32,
    last_look: Option<Instant>,
    next_check: Option<Instant>,
}

thread_local! {
    static WATCH: RefCell<Option<Watch>> = const { RefCell::new(None) };
}

/// Runs `work` with `hook` watching it: `hook` returns true to stop the computation, whose
/// polls then fail with [`Error::Interrupted`]. Nested calls keep the outer watch.
pub fn watched<T>(hook: fn() -> bool, work: impl FnOnce() -> T) -> T {
    let shared = Shared {
        stop: Arc::new(AtomicBool::new(false)),
        hook: Some(hook),
    };
    with_watch(shared, work)
}

/// `Err(Error::Interrupted)` once the watch of this computation says stop; `Ok` otherwise, and
/// always outside [`watched`].
pub fn poll() -> Result<()> {
    WATCH.with(|w| match w.borrow_mut().as_mut() {
        None => Ok(()),
        Some(watch) => watch.poll(),
    })
}

impl Watch {
    /// The polls until the next look at the clock, after a look at `now` ([`POLLS_PER_CHECK`]).
    fn next_stride(&mut self, now: Instant) -> u32 {
        if let Some(last) = self.last_look.replace(now) {
            let apart = now - last;
            if apart < CHECK_INTERVAL / 8 {
                self.stride = (2 * self.stride).min(POLLS_PER_CHECK);
            } else if apart > CHECK_INTERVAL / 2 {
                self.stride = (self.stride / 2).max(1);
            }
        }
        self.stride
    }

    fn poll(&mut self) -> Result<()> {
        self.countdown -= 1;
        if self.countdown == 0 {
            self.countdown = POLLS_PER_CHECK;
            if self.shared.has_hook() {
                let now = Instant::now();
                self.countdown = self.next_stride(now);
                match self.next_check {
                    None => self.next_check = Some(now + CHECK_INTERVAL),
                    Some(at) if now >= at => {
                        self.shared.check();
                        let spent = now.elapsed();
                        let wait = (HOOK_SHARE * spent).clamp(CHECK_INTERVAL, LONGEST_INTERVAL);
                        self.next_check = Some(now + wait);
                    }
                    Some(_) => {}
                }
            }
        }
        if self.shared.stopped() {
            Err(Error::Interrupted)
        } else {
            Ok(())
        }
    }
}

/// A watch's stop flag and hook, which a parallel computation hands to its workers.
#[derive(Clone)]
pub(crate) struct Shared {
    stop: Arc<AtomicBool>,
    /// The watching thread's hook; `None` on a worker thread.
    hook: Option<fn() -> bool>,
}

impl Shared {
    /// This thread's watch, if any.
    pub(crate) fn current() -> Option<Shared> {
        WATCH.with(|w| w.borrow().as_ref().map(|watch| watch.shared.clone()))
    }

    /// Whether this is the watching thread's own watch, whose hook the waiting thread calls.
    pub(crate) fn has_hook(&self) -> bool {
        self.hook.is_some()
    }

    /// Calls the hook, if any, and raises the stop flag when it says so.
    pub(crate) fn check(&self) {
        if self.hook.is_some_and(|hook| hook()) {
            self.stop.store(true, Ordering::Relaxed);
        }
    }

    fn stopped(&self) -> bool {
        self.stop.load(Ordering::Relaxed)
    }

    /// Runs `work` on a worker thread under this watch's stop flag (without its hook).
    pub(crate) fn on_worker<T>(&self, work: impl FnOnce() -> T) -> T {
        let worker = Shared {
            stop: Arc::clone(&self.stop),
            hook: None,
        };
        with_watch(worker, work)
    }
}

/// Installs a watch of `shared` on this thread for the duration of `work`, panics included;
/// a thread watched already (nested work, or the calling thread running a worker's share)
/// keeps its watch.
fn with_watch<T>(shared: Shared, work: impl FnOnce() -> T) -> T {
    struct Reset;
    impl Drop for Reset {
        fn drop(&mut self) {
            WATCH.with(|w| *w.borrow_mut() = None);
        }
    }
    if WATCH.with(|w| w.borrow().is_some()) {
        return work();
    }
    let watch = Watch {
        shared,
        countdown: 1,
        stride: 1,
        last_look: None,
        next_check: None,
    };
    WATCH.with(|w| *w.borrow_mut() = Some(watch));
    let _reset = Reset;
    work()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn stop() -> bool {
        true
    }

    fn go_on() -> bool {
        false
    }

    /// Polls until the watch says stop; the number of polls it took, or `None` after `limit`.
    fn polls_until_stopped(limit: usize) -> Option<usize> {
        (1..=limit).find(|_| poll().is_err())
    }

    #[test]
    fn unwatched_polls_never_stop() {
        assert!(polls_until_stopped(10_000).is_none());
    }

    #[test]
    fn a_watch_stops_once_its_hook_says_so() {
        let started = Instant::now();
        let polls = watched(stop, || {
            let mut polls = None;
            while polls.is_none() && started.elapsed() < Duration::from_secs(5) {
                polls = polls_until_stopped(1000);
            }
            polls
        });
        assert!(polls.is_some());
        assert!(started.elapsed() >= CHECK_INTERVAL);
        // The watch ends with `watched`.
        assert!(poll().is_ok());
        let kept_going = watched(go_on, || {
            let until = Instant::now() + 3 * CHECK_INTERVAL;
            while Instant::now() < until {
                if poll().is_err() {
                    return false;
                }
            }
            true
        });
        assert!(kept_going);
    }

    #[test]
    fn sparse_polls_look_at_the_clock_each_time() {
        // A loop polling every 20 ms stops within a few of them (64 polls before the first
        // look at the clock took 1.3 s), and a fast one after it still stops.
        let started = Instant::now();
        let polls = watched(stop, || {
            polls_until_stopped_by(200, || std::thread::sleep(Duration::from_millis(20)))
        });
        assert!(polls.is_some_and(|p| p <= 8), "{polls:?}");
        assert!(started.elapsed() < Duration::from_millis(500));
    }

    fn polls_until_stopped_by(limit: usize, work: impl Fn()) -> Option<usize> {
        (1..=limit).find(|_| {
            work();
            poll().is_err()
        })
    }

    #[test]
    fn a_watched_expansion_and_enumeration_stop() {
        use crate::{quality, Method, Metric, Request, WrenchSystem};
        // Seconds of work each (thousands of wrenches under linf; 5e7 subsets), stopped at the
        // first check of the hook.
        let mut rng = crate::lp::SplitMix::new(5);
        let rows: Vec<f64> = (0..6 * 2000).map(|_| rng.unit() - 0.5).collect();
        let many = WrenchSystem::new(6, Vec::new(), rows).unwrap();
        let fewer = WrenchSystem::new(6, Vec::new(), many.unisense()[..6 * 60].to_vec()).unwrap();
        let by_expansion = Request::new(Metric::Linf);
        let by_brute = Request {
            method: Method::Brute,
            ..Request::new(Metric::L1)
        };
        for (ws, req) in [(&many, by_expansion), (&fewer, by_brute)] {
            let started = Instant::now();
            let stopped = watched(stop, || quality(ws, &req));
            assert!(
                matches!(stopped, Err(Error::Interrupted)),
                "{:?}",
                req.method
            );
            assert!(started.elapsed() < Duration::from_secs(10));
        }
    }

    #[test]
    fn workers_share_the_stop_flag() {
        let shared = watched(stop, || Shared::current().unwrap());
        assert!(shared.has_hook());
        shared.check();
        assert!(shared.stopped());
        let on_worker = std::thread::spawn(move || shared.on_worker(|| polls_until_stopped(1000)))
            .join()
            .unwrap();
        assert_eq!(on_worker, Some(1));
    }
}
