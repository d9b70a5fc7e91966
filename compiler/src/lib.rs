//! traxcc: a C99-subset compiler for the TRaX ray-tracing processor.
pub mod backend;
pub mod codegen;
pub mod diag;
pub mod driver;
pub mod lower;
pub mod opt;
pub mod pp;
pub mod sema;
pub mod source;
pub mod syntax;
pub mod timing;

/// Report an internal compiler error: a broken invariant of traxcc itself, never a problem
/// with the user's program. It panics with a message that says so; the driver turns the
/// panic into exit code 101 after printing it.
#[macro_export]
macro_rules! ice {
    ($stage:expr, $($arg:tt)*) => {
        panic!("internal compiler error in stage `{}`: {}", $stage, format_args!($($arg)*))
    };
}
