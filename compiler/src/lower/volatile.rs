//! `volatile` accesses in CLIF: calls of compiler builtins, never `load`/`store`.
//!
//! C's `volatile` (C99 6.7.3p6) means every access in the source happens, in order, in memory:
//! a value is never kept in a register from one access to the next, two reads are never merged
//! into one, a store is never removed because a later store overwrites it, and nothing is
//! moved past another volatile access. Cranelift has no volatile memory flag: its alias
//! analysis forwards stores to loads, removes redundant loads and dead stores for any `load`
//! and `store`, whatever their flags. So a volatile access is a call instead:
//!
//! | builtin | CLIF | TRaX |
//! |---|---|---|
//! | `u3:1` | `v = call u3:1(addr)` (`v` an `i32` or `f32`) | `lw v, 0(addr)` |
//! | `u3:2` / `u3:3` | `v = call u3:2(addr)` (`i32`) | `lb` / `lbu` |
//! | `u3:4` / `u3:5` | `v = call u3:4(addr)` (`i32`) | `lh` / `lhu` |
//! | `u3:6` | `call u3:6(v, addr)` (`v` an `i32` or `f32`) | `sw v, 0(addr)` |
//! | `u3:7` / `u3:8` | `call u3:7(v, addr)` (`i32`) | `sb` / `sh` |
//!
//! `addr` is a local-memory byte address (an `iadd` of a constant into it is folded into the
//! instruction's offset, as for any access). Every pass already treats a call as an effect it
//! must keep and keep in order with memory accesses and other calls (that is what makes
//! `printf`, `u3:0`, safe), and an address passed to a call escapes, so the promotion of stack
//! slots (`opt/mem2reg.rs`) leaves a volatile object in memory. New passes need no rule of
//! their own beyond that one: a call is opaque. The back end selects each call as the single
//! local-store instruction, so a volatile access costs what a plain one does; the scheduler
//! and the delay-slot filler order it with other memory accesses as they order any `lw`/`sw`
//! (a thread's local store is private, so no other agent sees the order of accesses to
//! different bytes). Global memory is only reached through `loadi`/`storei` and friends,
//! which `volatile` does not apply to.

/// The first volatile builtin index (`u3:1`).
pub const BUILTIN_VOLATILE_FIRST: u32 = 1;
/// The last volatile builtin index (`u3:8`).
pub const BUILTIN_VOLATILE_LAST: u32 = 8;

/// One kind of volatile access: its width and, for narrow loads, how it extends.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VolatileAccess {
    /// Load a word (`u3:1`).
    LoadWord,
    /// Load a byte, sign-extended (`u3:2`) or zero-extended (`u3:3`).
    LoadByte {
        /// Sign-extend.
        signed: bool,
    },
    /// Load a halfword, sign-extended (`u3:4`) or zero-extended (`u3:5`).
    LoadHalf {
        /// Sign-extend.
        signed: bool,
    },
    /// Store a word (`u3:6`).
    StoreWord,
    /// Store the low byte (`u3:7`).
    StoreByte,
    /// Store the low halfword (`u3:8`).
    StoreHalf,
}

impl VolatileAccess {
    /// The builtin's index in namespace [`super::NS_BUILTIN`].
    pub fn index(self) -> u32 {
        match self {
            VolatileAccess::LoadWord => 1,
            VolatileAccess::LoadByte { signed: true } => 2,
            VolatileAccess::LoadByte { signed: false } => 3,
            VolatileAccess::LoadHalf { signed: true } => 4,
            VolatileAccess::LoadHalf { signed: false } => 5,
            VolatileAccess::StoreWord => 6,
            VolatileAccess::StoreByte => 7,
            VolatileAccess::StoreHalf => 8,
        }
    }

    /// The access a builtin index denotes.
    pub fn from_index(i: u32) -> Option<VolatileAccess> {
        Some(match i {
            1 => VolatileAccess::LoadWord,
            2 => VolatileAccess::LoadByte { signed: true },
            3 => VolatileAccess::LoadByte { signed: false },
            4 => VolatileAccess::LoadHalf { signed: true },
            5 => VolatileAccess::LoadHalf { signed: false },
            6 => VolatileAccess::StoreWord,
            7 => VolatileAccess::StoreByte,
            8 => VolatileAccess::StoreHalf,
            _ => return None,
        })
    }

    /// Whether it writes memory.
    pub fn is_store(self) -> bool {
        matches!(self, VolatileAccess::StoreWord | VolatileAccess::StoreByte | VolatileAccess::StoreHalf)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn indices_round_trip_and_stay_in_the_builtin_range() {
        for i in BUILTIN_VOLATILE_FIRST..=BUILTIN_VOLATILE_LAST {
            let a = VolatileAccess::from_index(i).expect("every index in the range is an access");
            assert_eq!(a.index(), i);
            assert_eq!(a.is_store(), i >= 6);
        }
        assert_eq!(VolatileAccess::from_index(super::super::BUILTIN_PRINTF), None);
    }
}
