//! traxsim: a simulator of the TRaX ray-tracing processor, compatible with simtrax.
//!
//! * [`machine`]: architectural state and the semantics of every instruction.
//! * [`functional`]: the untimed runner.
//! * [`scene`]: OBJ/MTL/view/light loading, the BVH builder and the global-memory image (the
//!   trax-scene crate, re-exported with [`output`] and [`host_time`]).
//! * [`timing`]: the cycle-level model.
//! * [`report`], [`profile`]: what a run reports; [`power`]: its area and energy.
//! * [`output`]: framebuffer to PNG/PPM.
//! * [`reference`]: the accuracy toolkit (the trax-accuracy crate, re-exported); `--reference`
//!   and `--compare` are run by [`cli::reference`] and [`run`].

pub mod bench;
pub mod cli;
pub mod config;
pub mod functional;
pub mod inputs;
pub mod interrupt;
pub mod levels;
pub mod machine;
pub mod power;
pub mod profile;
pub mod progress;
pub mod report;
pub mod run;
pub mod shape;
pub mod sweep;
pub mod testing;
pub mod timing;
pub mod verbose;

// The scene side and the accuracy toolkit are crates of their own (docs/ARCHITECTURE.md); their
// old paths under traxsim stay valid.
pub use trax_accuracy as reference;
pub use trax_scene as scene;
pub use trax_scene::{host_time, output};
