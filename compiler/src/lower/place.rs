//! Lvalues: where a place is (memory address + constant byte offset, or a run of SSA
//! variables), and loading/storing whole values leaf by leaf.

use super::clif_ty;
use super::func::{FnLower, Storage};
use crate::ice;
use crate::sema::consteval;
use crate::sema::hir::{Const, ExprKind, GlobalId, LocalId, Place, PlaceKind};
use crate::sema::types::{Scalar, Ty};
use cranelift_codegen::ir::{InstBuilder, MemFlagsData, Value, types};

/// A resolved place.
pub(super) enum Loc {
    /// Bytes at `addr + off` of local memory.
    Mem {
        addr: Value,
        off: i32,
        readonly: bool,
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
                    }
                }
            },
            PlaceKind::Global(g) => {
                let addr = self.global_addr(*g);
                let readonly = self.prog.globals[g.0 as usize].konst;
                Loc::Mem {
                    addr,
                    off: 0,
                    readonly,
                }
            }
            PlaceKind::Compound(id, init) => {
                self.decl(*id, Some(init));
                self.place(&Place {
                    kind: PlaceKind::Local(*id),
                    ty: p.ty.clone(),
                    konst: false,
                    span: p.span,
                })
            }
            PlaceKind::Deref(e) => {
                let addr = self.scalar(e);
                Loc::Mem {
                    addr,
                    off: 0,
                    readonly: false,
                }
            }
            PlaceKind::Field(base, i) => {
                let (off, leaf, _) = self.leaf_offset_of_field(&base.ty, *i);
                match self.place(base) {
                    Loc::Mem {
                        addr,
                        off: o,
                        readonly,
                    } => Loc::Mem {
                        addr,
                        off: o + off as i32,
                        readonly,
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
                        },
                        Some(k),
                    ) => Loc::Mem {
                        addr,
                        off: off + k * size as i32,
                        readonly,
                    },
                    (
                        Loc::Mem {
                            addr,
                            off,
                            readonly,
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
            } => {
                let mut flags = MemFlagsData::trusted();
                if *readonly {
                    // A `const` global is never written.
                    flags = flags.with_readonly();
                }
                self.prog
                    .structs
                    .leaves(ty)
                    .into_iter()
                    .map(|(o, s)| {
                        let at = *off + o as i32;
                        // Its address is valid wherever the load goes (`can_move`) when it is the
                        // global itself plus a constant inside it; an index may be guarded.
                        let flags = if *readonly && self.inside_global(*addr, at, clif_ty(s).bytes()) { flags.with_can_move() } else { flags };
                        self.b.ins().load(clif_ty(s), flags, *addr, at)
                    })
                    .collect()
            }
        }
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
            Loc::Mem { addr, off, .. } => {
                let leaves = self.prog.structs.leaves(ty);
                if vals.len() != leaves.len() {
                    ice!(
                        "lower",
                        "storing {} leaves into {}",
                        vals.len(),
                        leaves.len()
                    );
                }
                for ((o, _), x) in leaves.into_iter().zip(vals) {
                    self.b
                        .ins()
                        .store(MemFlagsData::trusted(), *x, *addr, *off + o as i32);
                }
            }
        }
    }

    /// A `const` global read at a constant offset: the constant itself (so `const` tables
    /// indexed by constants cost nothing).
    pub fn const_global_load(&mut self, p: &Place) -> Option<Vec<Value>> {
        let (g, off) = self.const_global_offset(p)?;
        let init = &self.prog.globals[g.0 as usize].init;
        let mut out = vec![];
        for (o, s) in self.prog.structs.leaves(&p.ty) {
            let at = (off + o) as usize;
            let v = match s {
                Scalar::Bool => self.b.ins().iconst(types::I8, *init.get(at)? as i64),
                Scalar::I32 => {
                    let w = u32::from_le_bytes(init.get(at..at + 4)?.try_into().ok()?);
                    self.b.ins().iconst(types::I32, w as i32 as i64)
                }
                Scalar::F32 => {
                    let w = u32::from_le_bytes(init.get(at..at + 4)?.try_into().ok()?);
                    self.b.ins().f32const(f32::from_bits(w))
                }
            };
            out.push(v);
        }
        Some(out)
    }

    fn const_global_offset(&self, p: &Place) -> Option<(GlobalId, u32)> {
        match &p.kind {
            PlaceKind::Global(g) if self.prog.globals[g.0 as usize].konst => Some((*g, 0)),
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
