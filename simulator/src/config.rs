//! simtrax configuration files (`--config-file`): the parser and the built-in default live in
//! `trax-isa` ([`trax_isa::config`]), shared with traxcc's scheduler; this module re-exports
//! them under the simulator's name.

pub use trax_isa::config::*;
