//! traxsim: a simulator of the TRaX ray-tracing processor, compatible with simtrax.
//!
//! * [`machine`]: architectural state and the semantics of every instruction.
//! * [`functional`]: the untimed runner.
//! * [`scene`]: OBJ/MTL/view/light loading, the BVH builder and the global-memory image.
//! * [`timing`]: the cycle-level model.
//! * [`report`], [`profile`]: what a run reports; [`power`]: its area and energy.
//! * [`output`]: framebuffer to PNG/PPM.

pub mod bench;
pub mod cli;
pub mod config;
pub mod functional;
pub mod inputs;
pub mod host_time;
pub mod interrupt;
pub mod machine;
pub mod output;
pub mod power;
pub mod profile;
pub mod progress;
pub mod reference;
pub mod report;
pub mod run;
pub mod scene;
pub mod shape;
pub mod sweep;
pub mod testing;
pub mod timing;
pub mod verbose;
