//! Independent items spread over host threads, results in item order.
//!
//! A worker that panics takes the whole call down with its panic (re-raised on the caller's
//! thread): a missing result must never look like a result, and a table generated from the
//! results must not silently lose rows.

/// `f(i)` for every `i` in `0..n`, in that order, computed on up to `threads` host threads
/// (items dealt round-robin, so expensive neighbours are shared). The result does not depend
/// on `threads`.
pub fn map_ordered<T: Send>(n: usize, threads: usize, f: impl Fn(usize) -> T + Sync) -> Vec<T> {
    let threads = threads.clamp(1, n.max(1));
    let f = &f;
    let chunks: Vec<Vec<(usize, T)>> = std::thread::scope(|s| {
        let jobs: Vec<_> = (0..threads).map(|k| s.spawn(move || (k..n).step_by(threads).map(|i| (i, f(i))).collect())).collect();
        jobs.into_iter().map(|j| j.join().unwrap_or_else(|panic| std::panic::resume_unwind(panic))).collect()
    });
    let mut out: Vec<Option<T>> = (0..n).map(|_| None).collect();
    for (i, v) in chunks.into_iter().flatten() {
        out[i] = Some(v);
    }
    out.into_iter().enumerate().map(|(i, v)| v.unwrap_or_else(|| unreachable!("item {i} was dealt to a worker"))).collect()
}

/// The host's parallelism (1 if unknown).
pub fn host_threads() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn results_come_in_item_order_for_any_thread_count() {
        let want: Vec<usize> = (0..37).map(|i| i * i).collect();
        for threads in [1, 2, 3, 8, 100] {
            assert_eq!(map_ordered(37, threads, |i| i * i), want, "{threads} threads");
        }
        assert!(map_ordered(0, 4, |i| i).is_empty());
    }

    #[test]
    #[should_panic(expected = "item 5 fails")]
    fn a_panicking_worker_fails_the_call() {
        map_ordered(9, 3, |i| if i == 5 { panic!("item 5 fails") } else { i });
    }
}
