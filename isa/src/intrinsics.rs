//! The kernel-language intrinsics (`loadf`, `atomicinc`, ...): their names, signatures and
//! the TRaX instructions they stand for. Shared by the compiler's lowering and instruction
//! selection.
