//! simtrax's remaining options (simtrax-options.md): every one is accepted, so a simtrax
//! command line runs unchanged. `--print-instructions`, `--load-mem-file` and
//! `--serial-execution` are implemented; the others belong to models traxsim does not have
//! (legacy BVH layouts, animation, snooping caches, multi-context thread processors, ...) and
//! each prints one `warning:` line saying why it has no effect. A value equal to simtrax's
//! default changes nothing in simtrax either and prints nothing (simtrax's sample script passes
//! `--threads-per-proc 1 --simd-width 1`).

use std::path::PathBuf;

/// The options of simtrax's that traxsim accepts for compatibility.
#[derive(clap::Args, Debug, Clone, Default)]
#[command(next_help_heading = "simtrax compatibility (accepted; see docs/traxsim.md)")]
pub struct Compat {
    /// Print the assembled program, one instruction per line, before the run.
    #[arg(long = "print-instructions")]
    pub print_instructions: bool,
    /// Load global memory from --mem-file (raw little-endian words, as --write-mem-file
    /// writes them) instead of building it from a scene.
    #[arg(long = "load-mem-file")]
    pub load_mem_file: bool,
    /// One host thread (simtrax's serial mode; results are the same for any thread count).
    #[arg(long = "serial-execution")]
    pub serial_execution: bool,
    /// Hardware thread contexts per thread processor (only 1 is modelled).
    #[arg(long = "threads-per-proc", value_name = "K")]
    pub threads_per_proc: Option<i64>,
    /// Threads that fetch together (only 1 is modelled).
    #[arg(long = "simd-width", value_name = "K")]
    pub simd_width: Option<i64>,
    /// Context scheduling for --threads-per-proc (simple, prestall, poststall).
    #[arg(long = "scheduling", value_name = "SCHEME")]
    pub scheduling: Option<String>,
    /// L1 snooping between TMs (not modelled).
    #[arg(long = "cache-snoop")]
    pub cache_snoop: bool,
    /// Every L1 access misses (not modelled).
    #[arg(long = "l1-off")]
    pub l1_off: bool,
    /// Every L2 access misses (not modelled).
    #[arg(long = "l2-off")]
    pub l2_off: bool,
    /// Same-word reads share an L1 bank (not modelled).
    #[arg(long = "l1-read-copy")]
    pub l1_read_copy: bool,
    /// Wait for the DRAM queues to drain before ending (no effect: see docs/traxsim.md).
    #[arg(long = "wait-usimm")]
    pub wait_usimm: bool,
    /// simtrax's legacy triangle layout with edges.
    #[arg(long = "triangles-store-edges")]
    pub triangles_store_edges: bool,
    /// simtrax's legacy packed split axes.
    #[arg(long = "pack-split-axis")]
    pub pack_split_axis: bool,
    /// simtrax's legacy stream boundaries.
    #[arg(long = "pack-stream-boundaries")]
    pub pack_stream_boundaries: bool,
    /// simtrax's legacy parent pointers.
    #[arg(long = "store-parent-pointers")]
    pub store_parent_pointers: bool,
    /// simtrax's legacy BVH subtrees.
    #[arg(long = "subtree-size", value_name = "N")]
    pub subtree_size: Option<i64>,
    /// simtrax's grid acceleration structure.
    #[arg(long = "usegrid", value_name = "D")]
    pub usegrid: Option<i64>,
    /// simtrax's custom memory loaders.
    #[arg(long = "custom-mem-loader", value_name = "N")]
    pub custom_mem_loader: Option<i64>,
    /// Animation: the first keyframe.
    #[arg(long = "first-keyframe", value_name = "FILE")]
    pub first_keyframe: Option<PathBuf>,
    /// Animation: frames to render.
    #[arg(long = "num-frames", value_name = "N")]
    pub num_frames: Option<i64>,
    /// Animation: BVH rebuild period.
    #[arg(long = "rebuild-every", value_name = "N")]
    pub rebuild_every: Option<i64>,
    /// Snapshots of the framebuffer every N stores (through ImageMagick in simtrax).
    #[arg(long = "incremental-output", value_name = "N")]
    pub incremental_output: Option<i64>,
    /// simtrax's memory trace file.
    #[arg(long = "memory-trace")]
    pub memory_trace: bool,
    /// simtrax's register dump of one thread processor.
    #[arg(long = "proc-register-trace", value_name = "TP")]
    pub proc_register_trace: Option<i64>,
    /// simtrax's progress report every N atomic increments.
    #[arg(long = "atominc-report", value_name = "N")]
    pub atominc_report: Option<i64>,
    /// simtrax's interactive debugger.
    #[arg(long = "debug")]
    pub debug: bool,
    /// Tile width (simtrax stores no tiles; it ignores the value too).
    #[arg(long = "tile-width", value_name = "W")]
    pub tile_width: Option<i64>,
    /// Tile height (simtrax ignores the value too).
    #[arg(long = "tile-height", value_name = "H")]
    pub tile_height: Option<i64>,
    /// simtrax's per-cycle system info (simtrax ignores it too).
    #[arg(long = "with-per-cycle")]
    pub with_per_cycle: bool,
}

impl super::Args {
    /// Fold simtrax's spellings into traxsim's options: `--serial-execution` is one host
    /// thread; a bare `--profile` followed by the kernel (`--profile k.s`, which simtrax never
    /// needs since it takes `--load-assembly`) profiles that kernel rather than writing to it.
    pub fn apply_compat(&mut self) {
        if self.compat.serial_execution {
            self.sim_threads = 1;
        }
        // a repeated --background keeps its last three values
        if self.background.len() > 3 {
            self.background.drain(..self.background.len() - 3);
        }
        if self.kernel.is_none()
            && self.load_assembly.is_none()
            && let Some(Some(p)) = &self.profile
            && p.extension().is_some_and(|e| e == "s" || e == "asm")
        {
            self.kernel = Some(p.clone());
            self.profile = Some(None);
        }
    }
}

impl Compat {
    /// One line per option given that has no effect here, each saying why.
    pub fn warnings(&self) -> Vec<String> {
        let mut w = Vec::new();
        let mut warn = |given: bool, opt: &str, why: &str| {
            if given {
                w.push(format!("{opt} has no effect: {why}"));
            }
        };
        let not = |v: Option<i64>, default: i64| v.is_some_and(|v| v != default);
        warn(not(self.threads_per_proc, 1), "--threads-per-proc", "traxsim models one thread context per thread processor (simtrax's multi-context mode is broken with HALT); use --num-thread-procs");
        warn(not(self.simd_width, 1), "--simd-width", "traxsim threads fetch independently (no SIMD fetch groups)");
        warn(self.scheduling.as_deref().is_some_and(|s| s != "simple"), "--scheduling", "it schedules contexts of --threads-per-proc, which traxsim does not model");
        warn(self.cache_snoop, "--cache-snoop", "traxsim's L1s do not snoop each other");
        warn(self.l1_off, "--l1-off", "traxsim always models the L1");
        warn(self.l2_off, "--l2-off", "traxsim always models the L2");
        warn(self.l1_read_copy, "--l1-read-copy", "traxsim's L1 banks take one access per cycle, as simtrax's default");
        warn(self.wait_usimm, "--wait-usimm", "traxsim's DRAM model completes every write when it is issued, so there is no queue to drain");
        let legacy = "the BVH and triangles keep the standard layout (docs/memory-image.md)";
        warn(self.triangles_store_edges, "--triangles-store-edges", legacy);
        warn(self.pack_split_axis, "--pack-split-axis", legacy);
        warn(self.pack_stream_boundaries, "--pack-stream-boundaries", legacy);
        warn(self.store_parent_pointers, "--store-parent-pointers", legacy);
        warn(not(self.subtree_size, 0), "--subtree-size", legacy);
        warn(not(self.usegrid, 0), "--usegrid", "traxsim builds a BVH (simtrax's grid crashes)");
        warn(not(self.custom_mem_loader, 0), "--custom-mem-loader", "traxsim builds the standard memory image (use --layout simtrax, --no-scene or --load-mem-file)");
        let anim = "traxsim renders one frame of a static scene";
        warn(self.first_keyframe.is_some(), "--first-keyframe", anim);
        warn(not(self.num_frames, 1), "--num-frames", anim);
        warn(not(self.rebuild_every, 0), "--rebuild-every", anim);
        warn(self.incremental_output.is_some(), "--incremental-output", "traxsim writes the image once, after the run");
        warn(self.memory_trace, "--memory-trace", "traxsim writes no memory trace (see --issue-verbosity and --trace-cycles)");
        warn(self.proc_register_trace.is_some_and(|v| v >= 0), "--proc-register-trace", "traxsim dumps no registers (see --issue-verbosity)");
        warn(not(self.atominc_report, 0), "--atominc-report", "traxsim prints no atomic-increment progress (the progress bar shows the run's)");
        warn(self.debug, "--debug", "traxsim has no interactive debugger (a fault reports the thread, PC, instruction and source line)");
        warn(not(self.tile_width, 16), "--tile-width", "the memory image has no tiles (simtrax ignores it too)");
        warn(not(self.tile_height, 16), "--tile-height", "the memory image has no tiles (simtrax ignores it too)");
        warn(self.with_per_cycle, "--with-per-cycle", "simtrax ignores it too");
        w
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_silent_and_every_other_value_warns_once() {
        let quiet = Compat { threads_per_proc: Some(1), simd_width: Some(1), scheduling: Some("simple".into()), num_frames: Some(1), ..Default::default() };
        assert!(quiet.warnings().is_empty());
        let loud = Compat { threads_per_proc: Some(4), l1_off: true, debug: true, ..Default::default() };
        let w = loud.warnings();
        assert_eq!(w.len(), 3, "{w:?}");
        assert!(w[0].starts_with("--threads-per-proc has no effect: "), "{w:?}");
    }
}
