//! Constant evaluation on HIR: integer constant expressions (array sizes, `case` labels),
//! global initialisers, and the constant checks of some warnings.
//!
//! Arithmetic follows what the lowered code does at run time: `int` wraps (two's complement),
//! float-to-int conversion saturates (`fcvt_to_sint_sat`), `>>` is arithmetic on `int`.

use super::hir::{BinOp, Const, Expr, ExprKind, UnOp};
use super::types::Ty;
use crate::source::Span;

/// Why an expression has no constant value.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EvalError {
    /// It reads memory, calls a function or has side effects.
    NotConst(Span),
    /// Division or remainder by zero.
    DivZero(Span),
}

/// The value of a constant expression, in the expression's type.
pub fn eval(e: &Expr) -> Result<Const, EvalError> {
    match &e.kind {
        ExprKind::Const(c) => Ok(*c),
        ExprKind::Convert(a) => Ok(convert(eval(a)?, &a.ty, &e.ty)),
        ExprKind::Unary(op, a) => {
            let v = eval(a)?;
            Ok(match (op, v) {
                (UnOp::Neg, Const::Float(f)) => Const::Float(-f),
                (UnOp::Neg, Const::Int(i)) => Const::Int(i.wrapping_neg()),
                (UnOp::BitNot, Const::Int(i)) => Const::Int(!i),
                (UnOp::Not, v) => Const::Int(!truthy(v) as u32),
                (UnOp::BitNot, Const::Float(_)) => return Err(EvalError::NotConst(e.span)),
            })
        }
        ExprKind::Binary(op, a, b) => binary(*op, eval(a)?, eval(b)?, &a.ty, e.span),
        ExprKind::Logical(and, a, b) => {
            let x = truthy(eval(a)?);
            if *and && !x {
                return Ok(Const::Int(0));
            }
            if !*and && x {
                return Ok(Const::Int(1));
            }
            Ok(Const::Int(truthy(eval(b)?) as u32))
        }
        ExprKind::Cond(c, a, b) => {
            if truthy(eval(c)?) {
                eval(a)
            } else {
                eval(b)
            }
        }
        _ => Err(EvalError::NotConst(e.span)),
    }
}

/// Nonzero?
pub fn truthy(c: Const) -> bool {
    match c {
        Const::Int(i) => i != 0,
        Const::Float(f) => f != 0.0,
    }
}

/// Convert a constant between scalar types. A `char` or `short` value is held sign- or
/// zero-extended to 32 bits, as the lowered code holds it in a register.
pub fn convert(c: Const, from: &Ty, to: &Ty) -> Const {
    match (c, to) {
        (c, Ty::Bool) => Const::Int(truthy(c) as u32),
        (Const::Int(i), Ty::Float) => Const::Float(if from.is_signed() {
            i as i32 as f32
        } else {
            i as f32
        }),
        (Const::Float(f), Ty::Uint | Ty::ULong | Ty::Ptr(..)) => Const::Int(f as u32),
        // Narrower targets go through `int` (saturating), then wrap, as the lowered code does.
        (Const::Float(f), t) if t.is_integer() => Const::Int(narrow(f as i32 as u32, t)),
        (Const::Int(i), t) => Const::Int(narrow(i, t)),
        (c, _) => c,
    }
}

/// The 32-bit register value of integer bits `i` converted to type `t` (C99 6.3.1.3: modulo
/// 2^n for unsigned types; gcc's modulo for signed ones).
pub fn narrow(i: u32, t: &Ty) -> u32 {
    match t {
        Ty::Char | Ty::SChar => i as u8 as i8 as i32 as u32,
        Ty::UChar => i & 0xff,
        Ty::Short => i as u16 as i16 as i32 as u32,
        Ty::UShort => i & 0xffff,
        _ => i,
    }
}

fn binary(op: BinOp, a: Const, b: Const, ty: &Ty, span: Span) -> Result<Const, EvalError> {
    use BinOp::*;
    if let (Const::Float(x), Const::Float(y)) = (a, b) {
        let r = match op {
            Add => Const::Float(x + y),
            Sub => Const::Float(x - y),
            Mul => Const::Float(x * y),
            Div => Const::Float(x / y),
            Eq => Const::Int((x == y) as u32),
            Ne => Const::Int((x != y) as u32),
            Lt => Const::Int((x < y) as u32),
            Le => Const::Int((x <= y) as u32),
            Gt => Const::Int((x > y) as u32),
            Ge => Const::Int((x >= y) as u32),
            _ => return Err(EvalError::NotConst(span)),
        };
        return Ok(r);
    }
    let (Const::Int(x), Const::Int(y)) = (a, b) else {
        return Err(EvalError::NotConst(span));
    };
    let signed = ty.is_signed();
    let (sx, sy) = (x as i32, y as i32);
    let cmp = |c: bool| Ok(Const::Int(c as u32));
    let v = match op {
        Add => x.wrapping_add(y),
        Sub => x.wrapping_sub(y),
        Mul => x.wrapping_mul(y),
        Div | Rem if y == 0 => return Err(EvalError::DivZero(span)),
        Div if signed => sx.wrapping_div(sy) as u32,
        Div => x / y,
        Rem if signed => sx.wrapping_rem(sy) as u32,
        Rem => x % y,
        Shl => x.wrapping_shl(y),
        Shr if signed => sx.wrapping_shr(y) as u32,
        Shr => x.wrapping_shr(y),
        And => x & y,
        Or => x | y,
        Xor => x ^ y,
        Eq => return cmp(x == y),
        Ne => return cmp(x != y),
        Lt => return cmp(if signed { sx < sy } else { x < y }),
        Le => return cmp(if signed { sx <= sy } else { x <= y }),
        Gt => return cmp(if signed { sx > sy } else { x > y }),
        Ge => return cmp(if signed { sx >= sy } else { x >= y }),
    };
    Ok(Const::Int(v))
}

/// The little-endian bytes of a constant of scalar type `ty` (as many as the type's size).
pub fn bytes(c: Const, ty: &Ty) -> Vec<u8> {
    let n = ty.scalar().map_or(4, |s| s.bytes()) as usize;
    match (c, ty) {
        (c, Ty::Bool) => vec![truthy(c) as u8],
        (Const::Int(i), _) => i.to_le_bytes()[..n].to_vec(),
        (Const::Float(f), _) => f.to_bits().to_le_bytes().to_vec(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn int(v: i32) -> Expr {
        Expr::konst(Const::Int(v as u32), Ty::Int, Span::default())
    }
    fn bin(op: BinOp, a: Expr, b: Expr) -> Expr {
        let ty = if op.is_compare() {
            Ty::Int
        } else {
            a.ty.clone()
        };
        Expr {
            kind: ExprKind::Binary(op, Box::new(a), Box::new(b)),
            ty,
            span: Span::default(),
        }
    }

    #[test]
    fn signed_and_unsigned_arithmetic() {
        assert_eq!(
            eval(&bin(BinOp::Div, int(-7), int(2))),
            Ok(Const::Int(-3i32 as u32))
        );
        assert_eq!(
            eval(&bin(BinOp::Shr, int(-8), int(1))),
            Ok(Const::Int(-4i32 as u32))
        );
        assert_eq!(eval(&bin(BinOp::Lt, int(-1), int(1))), Ok(Const::Int(1)));
        let u = |v: u32| Expr::konst(Const::Int(v), Ty::Uint, Span::default());
        assert_eq!(eval(&bin(BinOp::Lt, u(u32::MAX), u(1))), Ok(Const::Int(0)));
        assert!(matches!(
            eval(&bin(BinOp::Rem, int(1), int(0))),
            Err(EvalError::DivZero(_))
        ));
    }

    #[test]
    fn conversions_saturate_like_the_lowered_code() {
        assert_eq!(
            convert(Const::Float(1e20), &Ty::Float, &Ty::Int),
            Const::Int(i32::MAX as u32)
        );
        assert_eq!(
            convert(Const::Float(-2.7), &Ty::Float, &Ty::Int),
            Const::Int(-2i32 as u32)
        );
        assert_eq!(
            convert(Const::Int(-1i32 as u32), &Ty::Int, &Ty::Float),
            Const::Float(-1.0)
        );
        assert_eq!(
            convert(Const::Int(u32::MAX), &Ty::Uint, &Ty::Float),
            Const::Float(4294967296.0)
        );
        assert_eq!(
            convert(Const::Float(0.5), &Ty::Float, &Ty::Bool),
            Const::Int(1)
        );
        assert_eq!(convert(Const::Int(200), &Ty::Int, &Ty::Char), Const::Int(-56i32 as u32));
        assert_eq!(convert(Const::Int(-1i32 as u32), &Ty::Int, &Ty::UChar), Const::Int(255));
        assert_eq!(convert(Const::Int(0x18000), &Ty::Int, &Ty::Short), Const::Int(-32768i32 as u32));
        assert_eq!(convert(Const::Int(-56i32 as u32), &Ty::Char, &Ty::Float), Const::Float(-56.0));
        assert_eq!(convert(Const::Float(300.5), &Ty::Float, &Ty::UChar), Const::Int(44));
        assert_eq!(bytes(Const::Int(-2i32 as u32), &Ty::Short), vec![0xfe, 0xff]);
    }
}
