//! traxsim: a simulator of the TRaX ray-tracing processor, compatible with simtrax.
//!
//! * [`machine`]: architectural state and the semantics of every instruction.
//! * [`functional`]: the untimed runner.
//! * [`scene`]: OBJ/MTL/view/light loading, the BVH builder and the global-memory image.
//! * [`output`]: framebuffer to PNG/PPM.

pub mod cli;
pub mod config;
pub mod functional;
pub mod machine;
pub mod output;
pub mod run;
pub mod scene;
pub mod testing;
