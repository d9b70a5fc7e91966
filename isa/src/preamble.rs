//! The canonical file prologue: register declarations and the start-up code, exactly as
//! simtrax's linker (`ln.py`) writes them, so every program traxcc or a user writes this way
//! runs on simtrax unchanged.

use crate::regs::canonical_names;

/// The 68 `REG` lines of the canonical register list (indices 4..=71).
pub fn register_declarations() -> String {
    canonical_names().iter().map(|n| format!("\tREG\t{n}\n")).collect()
}

/// The start-up code: clear `$zero` and `$gp`, set `$sp` to `stack_top`, run the
/// constructors, call `main`, then `HALT` when it returns.
pub fn startup(stack_top: u32) -> String {
    format!(
        ".TRaX_START_PREAMBLE:\n\txor_m\t$zero, $zero, $zero\n\txor_m\t$gp, $gp, $gp\n\tLOADIMM\t$sp, {stack_top}\n\
         \tbal\t$ra, .TRaX_INIT\n\tnop\n.start:\n\tbal\t$ra, main\n\tnop\n\tHALT\n"
    )
}

/// Initial stack pointer of the canonical preamble (a byte address in the local store).
pub const DEFAULT_STACK_TOP: u32 = 8192;

/// The label that must end the file; the assembler's start-up stub follows it.
pub const INIT_LABEL: &str = ".TRaX_INIT:";

/// Register declarations followed by the start-up code.
pub fn preamble() -> String {
    format!("{}{}", register_declarations(), startup(DEFAULT_STACK_TOP))
}
