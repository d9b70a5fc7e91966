//! Lvalues: where a place is (memory address + constant byte offset, or a run of SSA
//! variables), and loading/storing whole values leaf by leaf.

use super::func::{FnLower, Storage};
use crate::ice;
use crate::sema::consteval;
use crate::sema::hir::{Const, ExprKind, GlobalId, LocalId, Place, PlaceKind};
use crate::sema::types::{Scalar, Ty};
use super::volatile::VolatileAccess;
use cranelift_codegen::ir::{InstBuilder, MemFlagsData, Value, types};

/// A resolved place.
pub(super) enum Loc {
    /// Bytes at `addr + off` of local memory; `volatile` accesses go through the builtins of
    /// `volatile.rs`.
    Mem {
        addr: Value,
        off: i32,
        readonly: bool,
        volatile: bool,
    },
    /// Leaves `leaf..` of a local's variables.
    Vars { local: LocalId, leaf: u32 },
}

impl FnLower<'_> {
    fn leaf_offset_of_field(&self, st: &Ty, field: u32) -> (u32, u32, Ty) {
        let Ty::Struct(id) = st else {
            ice!(
                "lower",
                "field of non-struct `{}`",
                self.prog.structs.name(st)
            )
        };
        let def = self.prog.structs.get(*id);
        let leaves_before: u32 = def.fields[..field as usize]
            .iter()
            .map(|f| self.prog.structs.leaf_count(&f.ty))
            .sum();
        let f = &def.fields[field as usize];
        (f.offset, leaves_before, f.ty.clone())
    }

    /// Resolve a place. Subexpressions (pointers, indices) are evaluated here, once.
    pub fn place(&mut self, p: &Place) -> Loc {
        match &p.kind {
            PlaceKind::Local(id) => match &self.storage[id.0 as usize] {
                Storage::Vars(_) => Loc::Vars {
                    local: *id,
                    leaf: 0,
                },
                Storage::Slot(ss) => {
                    let ss = *ss;
                    let addr = self.b.ins().stack_addr(types::I32, ss, 0);
                    Loc::Mem {
                        addr,
                        off: 0,
                        readonly: false,
                        volatile: p.volatile,
                    }
                }
            },
            PlaceKind::Global(g) => {
                let addr = self.global_addr(*g);
                let gl = &self.prog.globals[g.0 as usize];
                // A `const` global is never written, unless it is also volatile (then each
                // read must happen).
                let readonly = gl.konst && !p.volatile;
                Loc::Mem {
                    addr,
                    off: 0,
                    readonly,
                    volatile: p.volatile,
                }
            }
            PlaceKind::Compound(id, init) => {
                self.decl(*id, Some(init));
                self.place(&Place {
                    kind: PlaceKind::Local(*id),
                    ty: p.ty.clone(),
                    konst: false,
                    volatile: p.volatile,
                    span: p.span,
                })
            }
            PlaceKind::Deref(e) => {
                let addr = self.scalar(e);
                Loc::Mem {
                    addr,
                    off: 0,
                    readonly: false,
                    volatile: p.volatile,
                }
            }
            PlaceKind::Field(base, i) => {
                let (off, leaf, _) = self.leaf_offset_of_field(&base.ty, *i);
                match self.place(base) {
                    Loc::Mem {
                        addr,
                        off: o,
                        readonly,
                        volatile,
                    } => Loc::Mem {
                        addr,
                        off: o + off as i32,
                        readonly,
                        volatile: volatile || p.volatile,
                    },
                    Loc::Vars { local, leaf: l } => Loc::Vars {
                        local,
                        leaf: l + leaf,
                    },
                }
            }
            PlaceKind::Index(base, idx) => {
                let elem = &p.ty;
                let size = self.prog.structs.size(elem);
                let konst = match consteval::eval(idx) {
                    Ok(Const::Int(v)) => Some(v as i32),
                    _ => None,
                };
                let loc = self.place(base);
                match (loc, konst) {
                    (
                        Loc::Mem {
                            addr,
                            off,
                            readonly,
                            volatile,
                        },
                        Some(k),
                    ) => Loc::Mem {
                        addr,
                        off: off + k * size as i32,
                        readonly,
                        volatile,
                    },
                    (
                        Loc::Mem {
                            addr,
                            off,
                            readonly,
                            volatile,
                        },
                        None,
                    ) => {
                        let i = self.scalar(idx);
                        let scaled = self.scale(i, size);
                        let addr = self.b.ins().iadd(addr, scaled);
                        Loc::Mem {
                            addr,
                            off,
                            readonly,
                            volatile,
                        }
                    }
                    (Loc::Vars { local, leaf }, Some(k)) => Loc::Vars {
                        local,
                        leaf: leaf + k as u32 * self.prog.structs.leaf_count(elem),
                    },
                    (Loc::Vars { .. }, None) => {
                        ice!("lower", "dynamic index into SSA local in `{}`", self.f.name)
                    }
                }
            }
        }
    }

    /// `i * size` in bytes.
    pub fn scale(&mut self, i: Value, size: u32) -> Value {
        if size == 1 {
            return i;
        }
        let s = self.b.ins().iconst(types::I32, size as i64);
        self.b.ins().imul(i, s)
    }

    /// The address of a memory place.
    pub fn addr_of(&mut self, loc: &Loc) -> Value {
        match loc {
            Loc::Mem { addr, off: 0, .. } => *addr,
            Loc::Mem { addr, off, .. } => self.b.ins().iadd_imm_s(*addr, *off as i64),
            Loc::Vars { .. } => ice!("lower", "address of an SSA local in `{}`", self.f.name),
        }
    }

    fn vars(&self, local: LocalId) -> &[cranelift_frontend::Variable] {
        match &self.storage[local.0 as usize] {
            Storage::Vars(v) => v,
            Storage::Slot(_) => ice!("lower", "local {} is in memory", local.0),
        }
    }

    /// Load every leaf of a value of type `ty`.
    pub fn load(&mut self, loc: &Loc, ty: &Ty) -> Vec<Value> {
        match loc {
            Loc::Vars { local, leaf } => {
                let n = self.prog.structs.leaf_count(ty);
                let vars: Vec<_> = self
                    .vars(*local)
                    .get(*leaf as usize..(*leaf + n) as usize)
                    .map(|v| v.to_vec())
                    .unwrap_or_else(|| ice!("lower", "leaf out of range"));
                vars.into_iter().map(|v| self.b.use_var(v)).collect()
            }
            Loc::Mem {
                addr,
                off,
                readonly,
                volatile,
            } => {
                let mut flags = MemFlagsData::trusted();
                if *readonly {
                    // A `const` global is never written.
                    flags = flags.with_readonly();
                }
                let leaves = self.prog.structs.leaves(ty);
                let mut out = vec![];
                for (o, s) in leaves {
                    let at = *off + o as i32;
                    if *volatile {
                        out.push(self.volatile_load(s, *addr, at));
                        continue;
                    }
                    // Its address is valid wherever the load goes (`can_move`) when it is the
                    // global itself plus a constant inside it; an index may be guarded.
                    let flags = if *readonly && self.inside_global(*addr, at, s.bytes()) { flags.with_can_move() } else { flags };
                    out.push(self.load_leaf(s, flags, *addr, at));
                }
                out
            }
        }
    }

    /// One scalar from memory: narrow integers are extended to the `i32` that holds them.
    fn load_leaf(&mut self, s: Scalar, flags: MemFlagsData, addr: Value, off: i32) -> Value {
        let ins = self.b.ins();
        match s {
            Scalar::Bool => ins.load(types::I8, flags, addr, off),
            Scalar::I8 { signed: true } => ins.sload8(types::I32, flags, addr, off),
            Scalar::I8 { signed: false } => ins.uload8(types::I32, flags, addr, off),
            Scalar::I16 { signed: true } => ins.sload16(types::I32, flags, addr, off),
            Scalar::I16 { signed: false } => ins.uload16(types::I32, flags, addr, off),
            Scalar::I32 => ins.load(types::I32, flags, addr, off),
            Scalar::F32 => ins.load(types::F32, flags, addr, off),
        }
    }

    /// One scalar to memory, as many bytes as it has.
    fn store_leaf(&mut self, s: Scalar, v: Value, addr: Value, off: i32) {
        let flags = MemFlagsData::trusted();
        let ins = self.b.ins();
        match s {
            Scalar::I8 { .. } => ins.istore8(flags, v, addr, off),
            Scalar::I16 { .. } => ins.istore16(flags, v, addr, off),
            Scalar::Bool | Scalar::I32 | Scalar::F32 => ins.store(flags, v, addr, off),
        };
    }

    /// A volatile read (a `u3:1..5` call, see `volatile.rs`).
    fn volatile_load(&mut self, s: Scalar, addr: Value, off: i32) -> Value {
        let a = if off == 0 { addr } else { self.b.ins().iadd_imm_s(addr, off as i64) };
        let (access, ty) = match s {
            Scalar::Bool => (VolatileAccess::LoadByte { signed: false }, types::I32),
            Scalar::I8 { signed } => (VolatileAccess::LoadByte { signed }, types::I32),
            Scalar::I16 { signed } => (VolatileAccess::LoadHalf { signed }, types::I32),
            Scalar::I32 => (VolatileAccess::LoadWord, types::I32),
            Scalar::F32 => (VolatileAccess::LoadWord, types::F32),
        };
        let r = self.builtin_ref(access.index(), vec![types::I32], vec![ty]);
        let call = self.b.ins().call(r, &[a]);
        let v = self.b.inst_results(call)[0];
        if s == Scalar::Bool { self.b.ins().ireduce(types::I8, v) } else { v }
    }

    /// A volatile write (a `u3:6..8` call).
    fn volatile_store(&mut self, s: Scalar, v: Value, addr: Value, off: i32) {
        let a = if off == 0 { addr } else { self.b.ins().iadd_imm_s(addr, off as i64) };
        let (access, v) = match s {
            Scalar::Bool => (VolatileAccess::StoreByte, self.b.ins().uextend(types::I32, v)),
            Scalar::I8 { .. } => (VolatileAccess::StoreByte, v),
            Scalar::I16 { .. } => (VolatileAccess::StoreHalf, v),
            Scalar::I32 | Scalar::F32 => (VolatileAccess::StoreWord, v),
        };
        let vt = self.b.func.dfg.value_type(v);
        let r = self.builtin_ref(access.index(), vec![vt, types::I32], vec![]);
        self.b.ins().call(r, &[v, a]);
    }

    /// Store every leaf of a value of type `ty`.
    pub fn store(&mut self, loc: &Loc, ty: &Ty, vals: &[Value]) {
        match loc {
            Loc::Vars { local, leaf } => {
                let n = self.prog.structs.leaf_count(ty) as usize;
                if vals.len() != n {
                    ice!("lower", "storing {} leaves into {n}", vals.len());
                }
                let vars: Vec<_> = self.vars(*local)[*leaf as usize..*leaf as usize + n].to_vec();
                for (v, x) in vars.into_iter().zip(vals) {
                    self.b.def_var(v, *x);
                }
            }
            Loc::Mem { addr, off, volatile, .. } => {
                let leaves = self.prog.structs.leaves(ty);
                if vals.len() != leaves.len() {
                    ice!(
                        "lower",
                        "storing {} leaves into {}",
                        vals.len(),
                        leaves.len()
                    );
                }
                for ((o, s), x) in leaves.into_iter().zip(vals) {
                    let at = *off + o as i32;
                    if *volatile {
                        self.volatile_store(s, *x, *addr, at);
                    } else {
                        self.store_leaf(s, *x, *addr, at);
                    }
                }
            }
        }
    }

    /// A `const` global read at a constant offset: the constant itself (so `const` tables
    /// indexed by constants cost nothing).
    pub fn const_global_load(&mut self, p: &Place) -> Option<Vec<Value>> {
        if p.volatile {
            return None;
        }
        let (g, off) = self.const_global_offset(p)?;
        let gl = &self.prog.globals[g.0 as usize];
        let init = &gl.init;
        let leaves = self.prog.structs.leaves(&p.ty);
        // A word holding an address is only known to the assembler.
        let end = off + self.prog.structs.size(&p.ty);
        if gl.relocs.iter().any(|r| r.offset < end && off < r.offset + 4) {
            return None;
        }
        let mut out = vec![];
        for (o, s) in leaves {
            let at = (off + o) as usize;
            let bytes = init.get(at..at + s.bytes() as usize)?;
            let raw = bytes.iter().rev().fold(0u32, |w, b| w << 8 | *b as u32);
            let v = match s {
                Scalar::Bool => self.b.ins().iconst(types::I8, raw as i64),
                Scalar::I8 { signed: true } => self.b.ins().iconst(types::I32, raw as u8 as i8 as i64),
                Scalar::I16 { signed: true } => self.b.ins().iconst(types::I32, raw as u16 as i16 as i64),
                Scalar::I8 { signed: false } | Scalar::I16 { signed: false } | Scalar::I32 => {
                    self.b.ins().iconst(types::I32, raw as i32 as i64)
                }
                Scalar::F32 => self.b.ins().f32const(f32::from_bits(raw)),
            };
            out.push(v);
        }
        Some(out)
    }

    fn const_global_offset(&self, p: &Place) -> Option<(GlobalId, u32)> {
        match &p.kind {
            PlaceKind::Global(g) if self.prog.globals[g.0 as usize].konst && !self.prog.globals[g.0 as usize].volatile => Some((*g, 0)),
            PlaceKind::Field(b, i) => {
                let (g, o) = self.const_global_offset(b)?;
                Some((g, o + self.leaf_offset_of_field(&b.ty, *i).0))
            }
            PlaceKind::Index(b, idx) => {
                let (g, o) = self.const_global_offset(b)?;
                let ExprKind::Const(Const::Int(k)) = idx.kind else {
                    return None;
                };
                Some((g, o + k * self.prog.structs.size(&p.ty)))
            }
            _ => None,
        }
    }
}
