//! traxcc: a C99-subset compiler for the TRaX ray-tracing processor.
pub mod diag;
pub mod pp;
pub mod sema;
pub mod source;
pub mod syntax;
