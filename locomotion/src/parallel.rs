//! A work queue over scoped threads: `n` independent jobs, results in job order.

use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

/// `f(0) .. f(n - 1)` on `threads` threads (at least 1, at most `n`), each thread taking the
/// next unstarted job; `done()` is called once per finished job. Returns the results in job
/// order, so the outcome does not depend on which thread ran what.
pub fn map_indexed<T: Send>(n: usize, threads: usize, f: &(dyn Fn(usize) -> T + Sync), done: &(dyn Fn() + Sync)) -> Vec<T> {
    let next = AtomicUsize::new(0);
    let slots: Mutex<Vec<Option<T>>> = Mutex::new((0..n).map(|_| None).collect());
    std::thread::scope(|s| {
        for _ in 0..threads.clamp(1, n.max(1)) {
            s.spawn(|| {
                loop {
                    let k = next.fetch_add(1, Ordering::Relaxed);
                    if k >= n {
                        break;
                    }
                    let r = f(k);
                    slots.lock().unwrap_or_else(|e| e.into_inner())[k] = Some(r);
                    done();
                }
            });
        }
    });
    slots.into_inner().unwrap_or_else(|e| e.into_inner()).into_iter().map(|r| r.expect("every job ran")).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn results_are_in_job_order_and_every_job_runs_once() {
        let count = AtomicUsize::new(0);
        for threads in [1, 2, 5, 100] {
            count.store(0, Ordering::Relaxed);
            let out = map_indexed(37, threads, &|k| k * k, &|| {
                count.fetch_add(1, Ordering::Relaxed);
            });
            assert_eq!(out, (0..37).map(|k| k * k).collect::<Vec<_>>());
            assert_eq!(count.load(Ordering::Relaxed), 37);
        }
        assert!(map_indexed(0, 2, &|k| k, &|| {}).is_empty());
    }
}
