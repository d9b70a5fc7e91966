//! The build on several host threads, in place. Workers take tasks (a node and its positions'
//! slices of the orders and of the partition's scratch) from one stack. A task of more than
//! `task_at` triangles decides its node only and, if it splits, becomes two tasks on disjoint
//! halves of its slices (`split_at_mut`: no copy); a smaller one builds its whole subtree on
//! one thread. Each task lists its nodes in its own local numbering; when all are done and the
//! builder's arrays are freed, the lists are joined in simtrax's pre-order (a node's pair of
//! children, then the left child's descendants, then the right child's), which is the
//! numbering one thread gives: the tree is the same bit for bit whatever the number of threads
//! and however the tasks were scheduled.

use super::boxes::{Aabb, B4};
use super::builder::{Builder, Config, Labelled, Scratch};
use super::{interior_cost, sah_cost, BvhNode, BvhStats};
use std::sync::{Condvar, Mutex, MutexGuard};

/// What a task left: its nodes, or a split node whose children are two other tasks.
pub(super) enum Done {
    /// A subtree built on one thread: its root's record first, then its descendants (interior
    /// nodes index their left child in this list), and its SAH cost.
    Built(Vec<BvhNode>, f64),
    /// A node split by a task of its own (its child index is set when the lists are joined),
    /// and the ids of its left and right children's tasks.
    Split(BvhNode, usize, usize),
}

/// The results of every task, by task id; task 0 is the root.
pub(super) struct Parts(Vec<Option<Done>>);

struct Task<'a> {
    id: usize,
    /// Position of the task's first triangle in the whole triangle array.
    base: usize,
    depth: u32,
    bb: B4,
    order: [&'a mut [u32]; 3],
    tmp: &'a mut [u32],
}

struct State<'a> {
    tasks: Vec<Task<'a>>,
    /// Tasks taken and not yet finished.
    busy: usize,
    done: Vec<Option<Done>>,
}

struct Pool<'a> {
    state: Mutex<State<'a>>,
    wake: Condvar,
}

impl<'a> Pool<'a> {
    fn lock(&self) -> MutexGuard<'_, State<'a>> {
        // A worker that panicked held no lock while it worked; its panic is re-raised at the join.
        self.state.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// The next task, waiting while others are busy (they may add some); None when all is done.
    fn take(&self) -> Option<Task<'a>> {
        let mut st = self.lock();
        loop {
            if let Some(t) = st.tasks.pop() {
                st.busy += 1;
                return Some(t);
            }
            if st.busy == 0 {
                return None;
            }
            st = self.wake.wait(st).unwrap_or_else(|e| e.into_inner());
        }
    }
}

/// Marks a taken task finished when dropped, also when its worker panics (so that the other
/// workers stop waiting and the panic reaches the caller).
struct Busy<'p, 'a>(&'p Pool<'a>);

impl Drop for Busy<'_, '_> {
    fn drop(&mut self) {
        let mut st = self.0.lock();
        st.busy -= 1;
        if st.busy == 0 && st.tasks.is_empty() {
            self.0.wake.notify_all();
        }
    }
}

/// Build the tree over all positions of `order` (whose box is `root`) on `threads` threads,
/// tasks of more than `task_at` triangles splitting into two. Statistics are summed into
/// `stats`; the nodes come back as parts to [`join`] once the caller has freed the arrays.
#[allow(clippy::too_many_arguments)]
pub(super) fn build(lab: &Labelled<'_, Aabb>, perm: &[u32], order: [&mut [u32]; 3], tmp: &mut [u32], root: B4, cfg: Config, threads: usize, task_at: usize, stats: &mut BvhStats) -> Parts {
    let pool = Pool { state: Mutex::new(State { tasks: vec![Task { id: 0, base: 0, depth: 0, bb: root, order, tmp }], busy: 0, done: vec![None] }), wake: Condvar::new() };
    let parts = std::thread::scope(|scope| {
        let others: Vec<_> = (1..threads).map(|_| scope.spawn(|| work(&pool, lab, perm, cfg, task_at))).collect();
        let mut parts = vec![work(&pool, lab, perm, cfg, task_at)];
        for h in others {
            parts.push(h.join().unwrap_or_else(|p| std::panic::resume_unwind(p)));
        }
        parts
    });
    // Sums and maxima: the same whichever worker built what.
    for p in parts {
        stats.leaves += p.leaves;
        stats.max_depth = stats.max_depth.max(p.max_depth);
        stats.max_leaf_triangles = stats.max_leaf_triangles.max(p.max_leaf_triangles);
        stats.forced_splits += p.forced_splits;
    }
    let st = pool.state.into_inner().unwrap_or_else(|e| e.into_inner());
    Parts(st.done)
}

/// One worker: tasks until there are none; its share of the statistics. A task that builds its
/// subtree leaves its positions' x order final, and turns it from labels into input indices
/// (`perm`) there and then.
fn work(pool: &Pool<'_>, lab: &Labelled<'_, Aabb>, perm: &[u32], cfg: Config, task_at: usize) -> BvhStats {
    let mut stats = BvhStats::default();
    let mut scratch = Scratch::default();
    while let Some(task) = pool.take() {
        let _busy = Busy(pool);
        let Task { id, base, depth, bb, order, tmp } = task;
        let cnt = tmp.len();
        let mut nodes = vec![BvhNode { min: [0.0; 3], max: [0.0; 3], count: 0, index: 0 }];
        let mut b = Builder::new(lab, order, tmp, &mut scratch, base, cfg);
        if id == 0 {
            // the root: the other workers wait for its split
            b = b.axes_on_two_threads();
        }
        let done = if cnt > task_at {
            let children = b.node(&mut nodes, (0, 0, cnt, depth, bb), &mut stats);
            let (order, tmp) = b.into_slices();
            match children {
                None => {
                    order[0].iter_mut().for_each(|l| *l = perm[*l as usize]);
                    let cost = sah_cost(&nodes);
                    Done::Built(nodes, cost)
                }
                Some([(_, _, k, ldepth, lbb), (_, _, _, rdepth, rbb)]) => {
                    let [(ox, rx), (oy, ry), (oz, rz)] = order.map(|o| o.split_at_mut(k));
                    let (tl, tr) = tmp.split_at_mut(k);
                    let mut st = pool.lock();
                    let (l, r) = (st.done.len(), st.done.len() + 1);
                    st.done.extend([None, None]);
                    st.tasks.push(Task { id: r, base: base + k, depth: rdepth, bb: rbb, order: [rx, ry, rz], tmp: tr });
                    st.tasks.push(Task { id: l, base, depth: ldepth, bb: lbb, order: [ox, oy, oz], tmp: tl });
                    pool.wake.notify_all();
                    drop(st);
                    // The scratch grown for this node would stay resident; tasks are smaller.
                    scratch.trim(task_at);
                    Done::Split(nodes[0], l, r)
                }
            }
        } else {
            b.subtree(&mut nodes, 0, 0, cnt, depth, bb, &mut stats);
            let (order, _) = b.into_slices();
            order[0].iter_mut().for_each(|l| *l = perm[*l as usize]);
            let cost = sah_cost(&nodes);
            Done::Built(nodes, cost)
        };
        pool.lock().done[id] = Some(done);
    }
    stats
}

/// The parts' nodes as one list in simtrax's pre-order, each part freed once copied, and the
/// tree's SAH cost (each node's from its children's, as `sah_cost` takes it).
pub(super) fn join(parts: Parts) -> (Vec<BvhNode>, f64) {
    let mut done = parts.0;
    // A task's children have larger ids than it.
    let record = |d: &Option<Done>| match d {
        Some(Done::Built(v, _)) => v[0],
        Some(Done::Split(nd, ..)) => *nd,
        None => unreachable!("every task finished"),
    };
    let mut cost = vec![0f64; done.len()];
    for id in (0..done.len()).rev() {
        cost[id] = match &done[id] {
            Some(Done::Built(_, c)) => *c,
            Some(Done::Split(nd, l, r)) => interior_cost(nd, (&record(&done[*l]), cost[*l]), (&record(&done[*r]), cost[*r])),
            None => unreachable!("every task finished"),
        };
    }
    let total = 1 + done.iter().map(|d| match d {
        Some(Done::Built(v, _)) => v.len() - 1,
        Some(Done::Split(..)) => 2,
        None => unreachable!("every task finished"),
    }).sum::<usize>();
    let blank = BvhNode { min: [0.0; 3], max: [0.0; 3], count: 0, index: 0 };
    let mut out = Vec::with_capacity(total);
    out.push(blank);
    // (task, the slot of its node); the left child's task is taken first.
    let mut stack = vec![(0usize, 0usize)];
    while let Some((id, slot)) = stack.pop() {
        match done[id].take().expect("each task is placed once") {
            Done::Built(v, _) => {
                // local node j ≥ 1 goes to first + j − 1
                let first = out.len() as u32;
                let place = |mut nd: BvhNode| {
                    if !nd.is_leaf() {
                        nd.index = first + nd.index - 1;
                    }
                    nd
                };
                out[slot] = place(v[0]);
                out.extend(v[1..].iter().map(|&nd| place(nd)));
            }
            Done::Split(mut nd, l, r) => {
                let pair = out.len();
                nd.index = pair as u32;
                out[slot] = nd;
                out.extend([blank, blank]);
                stack.push((r, pair + 1));
                stack.push((l, pair));
            }
        }
    }
    debug_assert_eq!(out.len(), total);
    (out, cost[0])
}
