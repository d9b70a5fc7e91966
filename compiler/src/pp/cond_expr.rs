//! Evaluation of `#if` / `#elif` controlling expressions (C99 6.10.1) after `defined` has been
//! replaced and macros expanded. Arithmetic is in `intmax_t` and `uintmax_t` (64 bits): an
//! operand of unsigned type makes the operation unsigned, as C's usual arithmetic conversions
//! do, so `#if 0u - 1 > 0` holds and `#if -1 < 0u` does not. Identifiers that are left are 0.
//! Operands that are not evaluated (`0 && 1 / 0`) may divide by zero. Precedence climbing, with
//! a depth guard so `((((...` cannot overflow the stack.

use super::expand::ETok;
use crate::source::Span;
use crate::syntax::token::Token;

/// An evaluation failure: what and where.
#[derive(Debug)]
pub struct CondError {
    /// Where.
    pub span: Span,
    /// What.
    pub message: String,
}

const MAX_DEPTH: usize = 256;

/// A value of an `#if` expression: C99 6.10.1p4 evaluates in `intmax_t` and `uintmax_t`
/// (64 bits here), so `0u - 1` is the largest value and `#if 0u - 1 > 0` holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Val {
    /// The bits.
    pub bits: u64,
    /// Whether the type is `uintmax_t`.
    pub unsigned: bool,
}

impl Val {
    fn signed(v: i64) -> Val {
        Val {
            bits: v as u64,
            unsigned: false,
        }
    }
    fn truth(b: bool) -> Val {
        Val::signed(b as i64)
    }
    fn nonzero(self) -> bool {
        self.bits != 0
    }
}

struct P<'a> {
    toks: &'a [ETok],
    pos: usize,
    end: Span,
    depth: usize,
    /// Nesting inside operands that are not evaluated (`0 && x`, the arm `?:` skips): their
    /// division by zero is no error (C99 6.6p3).
    skipped: usize,
}

fn err<T>(span: Span, message: impl Into<String>) -> Result<T, CondError> {
    Err(CondError {
        span,
        message: message.into(),
    })
}

impl P<'_> {
    fn peek(&self) -> Option<&Token> {
        self.toks.get(self.pos).map(|t| &t.tok)
    }
    fn span(&self) -> Span {
        self.toks.get(self.pos).map(|t| t.span).unwrap_or(self.end)
    }
    fn bump(&mut self) {
        self.pos += 1;
    }
    fn deeper(&mut self) -> Result<(), CondError> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return err(self.span(), "expression nests too deeply");
        }
        Ok(())
    }
    /// Parse an operand that is evaluated only when `eval`.
    fn operand<T>(&mut self, eval: bool, f: impl FnOnce(&mut Self) -> Result<T, CondError>) -> Result<T, CondError> {
        self.skipped += usize::from(!eval);
        let r = f(self);
        self.skipped -= usize::from(!eval);
        r
    }

    fn expr(&mut self) -> Result<Val, CondError> {
        self.deeper()?;
        let c = self.binary(0)?;
        let r = if self.peek() == Some(&Token::Question) {
            self.bump();
            let a = self.operand(c.nonzero(), |p| p.expr())?;
            if self.peek() != Some(&Token::Colon) {
                return err(self.span(), "expected `:` in conditional expression");
            }
            self.bump();
            let b = self.operand(!c.nonzero(), |p| p.expr())?;
            // the usual arithmetic conversions of the two arms give the result's type
            let v = if c.nonzero() { a } else { b };
            Val {
                bits: v.bits,
                unsigned: a.unsigned || b.unsigned,
            }
        } else {
            c
        };
        self.depth -= 1;
        Ok(r)
    }

    fn prec(t: &Token) -> Option<u8> {
        use Token::*;
        Some(match t {
            OrOr => 1,
            AndAnd => 2,
            Pipe => 3,
            Caret => 4,
            Amp => 5,
            EqEq | Ne => 6,
            Lt | Gt | Le | Ge => 7,
            Shl | Shr => 8,
            Plus | Minus => 9,
            Star | Slash | Percent => 10,
            _ => return None,
        })
    }

    fn binary(&mut self, min: u8) -> Result<Val, CondError> {
        let mut lhs = self.unary()?;
        while let Some(p) = self.peek().and_then(Self::prec) {
            if p <= min {
                break;
            }
            let op_span = self.span();
            let op = self.peek().cloned().unwrap_or(Token::BadToken);
            self.bump();
            use Token::*;
            // `&&` and `||` do not evaluate their right operand when the left decides.
            let eval_rhs = match op {
                AndAnd => lhs.nonzero(),
                OrOr => !lhs.nonzero(),
                _ => true,
            };
            let rhs = self.operand(eval_rhs, |s| s.binary(p))?;
            let unsigned = lhs.unsigned || rhs.unsigned;
            let (a, b) = (lhs.bits, rhs.bits);
            let (sa, sb) = (a as i64, b as i64);
            let arith = |bits: u64| Val { bits, unsigned };
            let less = |x: u64, y: u64| if unsigned { x < y } else { (x as i64) < (y as i64) };
            lhs = match op {
                OrOr => Val::truth(lhs.nonzero() || rhs.nonzero()),
                AndAnd => Val::truth(lhs.nonzero() && rhs.nonzero()),
                Pipe => arith(a | b),
                Caret => arith(a ^ b),
                Amp => arith(a & b),
                EqEq => Val::truth(a == b),
                Ne => Val::truth(a != b),
                Lt => Val::truth(less(a, b)),
                Gt => Val::truth(less(b, a)),
                Le => Val::truth(!less(b, a)),
                Ge => Val::truth(!less(a, b)),
                // A shift has the type of its left operand.
                Shl => Val { bits: a.wrapping_shl((b & 63) as u32), unsigned: lhs.unsigned },
                Shr if lhs.unsigned => Val { bits: a.wrapping_shr((b & 63) as u32), unsigned: true },
                Shr => Val::signed(sa.wrapping_shr((b & 63) as u32)),
                Plus => arith(a.wrapping_add(b)),
                Minus => arith(a.wrapping_sub(b)),
                Star => arith(a.wrapping_mul(b)),
                Slash | Percent if b == 0 => {
                    if self.skipped > 0 {
                        arith(0)
                    } else {
                        return err(op_span, "division by zero in `#if`");
                    }
                }
                Slash if unsigned => arith(a / b),
                Percent if unsigned => arith(a % b),
                Slash => arith(sa.wrapping_div(sb) as u64),
                Percent => arith(sa.wrapping_rem(sb) as u64),
                _ => lhs,
            };
        }
        Ok(lhs)
    }

    fn unary(&mut self) -> Result<Val, CondError> {
        self.deeper()?;
        let span = self.span();
        let v = match self.peek().cloned() {
            Some(Token::Minus) => {
                self.bump();
                let v = self.unary()?;
                Val { bits: v.bits.wrapping_neg(), ..v }
            }
            Some(Token::Plus) => {
                self.bump();
                self.unary()?
            }
            Some(Token::Tilde) => {
                self.bump();
                let v = self.unary()?;
                Val { bits: !v.bits, ..v }
            }
            Some(Token::Bang) => {
                self.bump();
                Val::truth(!self.unary()?.nonzero())
            }
            Some(Token::LParen) => {
                self.bump();
                let v = self.expr()?;
                if self.peek() != Some(&Token::RParen) {
                    return err(self.span(), "expected `)`");
                }
                self.bump();
                v
            }
            Some(Token::Number(text)) => {
                self.bump();
                int_value(&text).ok_or_else(|| CondError {
                    span,
                    message: format!("`{text}` is not an integer constant"),
                })?
            }
            Some(Token::CharLit(c)) => {
                self.bump();
                Val::signed(c as i64)
            }
            Some(t) if t.ident_text().is_some() => {
                self.bump();
                Val::signed(0)
            }
            Some(t) => {
                return err(
                    span,
                    format!("unexpected {} in `#if` expression", t.describe()),
                );
            }
            None => return err(span, "expected an expression"),
        };
        self.depth -= 1;
        Ok(v)
    }
}

/// The value of an integer pp-number in `#if`: `uintmax_t` with a `u` suffix or when it does
/// not fit in `intmax_t` (as gcc: "so large that it is unsigned"), else `intmax_t`.
fn int_value(text: &str) -> Option<Val> {
    let t = text.trim_end_matches(['l', 'L']);
    let (t, suffix_u) = match t.strip_suffix(['u', 'U']) {
        Some(t) => (t.trim_end_matches(['l', 'L']), true),
        None => (t, false),
    };
    let (radix, digits) = if let Some(h) = t.strip_prefix("0x").or_else(|| t.strip_prefix("0X")) {
        (16, h)
    } else if t.len() > 1 && t.starts_with('0') {
        (8, &t[1..])
    } else {
        (10, t)
    };
    u64::from_str_radix(digits, radix).ok().map(|bits| Val {
        bits,
        unsigned: suffix_u || bits > i64::MAX as u64,
    })
}

/// Evaluate an expanded `#if` expression. `end` is where "expected an expression" points.
pub fn eval(toks: &[ETok], end: Span) -> Result<Val, CondError> {
    let mut p = P {
        toks,
        pos: 0,
        end,
        depth: 0,
        skipped: 0,
    };
    let v = p.expr()?;
    if p.pos < toks.len() {
        return err(
            p.span(),
            format!(
                "unexpected {} after `#if` expression",
                toks[p.pos].tok.describe()
            ),
        );
    }
    Ok(v)
}
