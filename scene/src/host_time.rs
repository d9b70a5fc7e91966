//! Host time and memory: measurements of wall clock and CPU time (user + system) of the process, so that
//! phase times mean something on a shared machine (a loaded host stretches wall-clock time;
//! CPU time grows only with the work done, plus cache effects).

use std::time::{Duration, Instant};

/// CPU time (user + system) used so far by every thread of this process.
pub fn process_cpu() -> Duration {
    let mut ru = std::mem::MaybeUninit::<libc::rusage>::zeroed();
    // SAFETY: getrusage writes the struct it is given; RUSAGE_SELF is always valid.
    let ru = unsafe {
        if libc::getrusage(libc::RUSAGE_SELF, ru.as_mut_ptr()) != 0 {
            return Duration::ZERO;
        }
        ru.assume_init()
    };
    let tv = |t: libc::timeval| Duration::new(t.tv_sec as u64, t.tv_usec as u32 * 1000);
    tv(ru.ru_utime) + tv(ru.ru_stime)
}

/// Make the allocator hand large blocks (1 MiB and more) straight back to the system when they
/// are freed. glibc otherwise raises its mmap threshold to the largest block freed so far (up to
/// 32 MiB): after the OBJ text is freed, the BVH builder's arrays come from the heap, stay
/// resident when freed and the memory image is allocated beside them (on dragon-871k, 209 MiB
/// peak instead of 145). Called once at start-up by the `traxsim` binary.
pub fn return_freed_memory() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: mallopt only changes a tuning parameter of the allocator; it is called before any
    // other thread exists.
    unsafe {
        libc::mallopt(libc::M_MMAP_THRESHOLD, 1 << 20);
    }
}

/// A started measurement of both clocks.
#[derive(Clone, Copy, Debug)]
pub struct Stopwatch {
    wall: Instant,
    cpu: Duration,
}

/// Wall-clock and CPU time of one stretch of work.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Elapsed {
    /// Wall-clock time.
    pub wall: Duration,
    /// CPU time of the whole process (all host threads) over the same stretch.
    pub cpu: Duration,
}

impl Stopwatch {
    /// Start now.
    pub fn start() -> Stopwatch {
        Stopwatch { wall: Instant::now(), cpu: process_cpu() }
    }
    /// Time since the start.
    pub fn elapsed(&self) -> Elapsed {
        Elapsed { wall: self.wall.elapsed(), cpu: process_cpu().saturating_sub(self.cpu) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cpu_time_grows_with_work() {
        let w = Stopwatch::start();
        let mut x = 0u64;
        let t0 = Instant::now();
        while t0.elapsed() < Duration::from_millis(30) {
            x = std::hint::black_box(x.wrapping_mul(6364136223846793005).wrapping_add(1));
        }
        let e = w.elapsed();
        assert!(e.wall >= Duration::from_millis(30));
        // Process CPU time counts every thread, and the test harness runs other tests in this
        // process meanwhile: it can exceed the wall-clock time, but not by more than the
        // host's cores allow.
        let cores = std::thread::available_parallelism().map_or(1, |n| n.get()) as u32;
        assert!(e.cpu > Duration::ZERO && e.cpu <= e.wall * cores + Duration::from_millis(20), "{e:?}");
    }
}
