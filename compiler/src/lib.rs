//! traxcc
