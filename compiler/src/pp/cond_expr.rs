//! Evaluation of `#if` / `#elif` controlling expressions (C99 6.10.1) after `defined` has been
//! replaced and macros expanded. Arithmetic is in `i64` (C's `intmax_t`); identifiers that are
//! left are 0. Precedence climbing, with a depth guard so `((((...` cannot overflow the stack.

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

struct P<'a> {
    toks: &'a [ETok],
    pos: usize,
    end: Span,
    depth: usize,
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

    fn expr(&mut self) -> Result<i64, CondError> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return err(self.span(), "expression nests too deeply");
        }
        let c = self.binary(0)?;
        let r = if self.peek() == Some(&Token::Question) {
            self.bump();
            let a = self.expr()?;
            if self.peek() != Some(&Token::Colon) {
                return err(self.span(), "expected `:` in conditional expression");
            }
            self.bump();
            let b = self.expr()?;
            if c != 0 { a } else { b }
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

    fn binary(&mut self, min: u8) -> Result<i64, CondError> {
        let mut lhs = self.unary()?;
        while let Some(p) = self.peek().and_then(Self::prec) {
            if p <= min {
                break;
            }
            let op_span = self.span();
            let op = self.peek().cloned().unwrap_or(Token::BadToken);
            self.bump();
            let rhs = self.binary(p)?;
            use Token::*;
            lhs = match op {
                OrOr => ((lhs != 0) || (rhs != 0)) as i64,
                AndAnd => ((lhs != 0) && (rhs != 0)) as i64,
                Pipe => lhs | rhs,
                Caret => lhs ^ rhs,
                Amp => lhs & rhs,
                EqEq => (lhs == rhs) as i64,
                Ne => (lhs != rhs) as i64,
                Lt => (lhs < rhs) as i64,
                Gt => (lhs > rhs) as i64,
                Le => (lhs <= rhs) as i64,
                Ge => (lhs >= rhs) as i64,
                Shl => lhs.wrapping_shl((rhs & 63) as u32),
                Shr => lhs.wrapping_shr((rhs & 63) as u32),
                Plus => lhs.wrapping_add(rhs),
                Minus => lhs.wrapping_sub(rhs),
                Star => lhs.wrapping_mul(rhs),
                Slash | Percent if rhs == 0 => return err(op_span, "division by zero in `#if`"),
                Slash => lhs.wrapping_div(rhs),
                Percent => lhs.wrapping_rem(rhs),
                _ => lhs,
            };
        }
        Ok(lhs)
    }

    fn unary(&mut self) -> Result<i64, CondError> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return err(self.span(), "expression nests too deeply");
        }
        let span = self.span();
        let v = match self.peek().cloned() {
            Some(Token::Minus) => {
                self.bump();
                self.unary()?.wrapping_neg()
            }
            Some(Token::Plus) => {
                self.bump();
                self.unary()?
            }
            Some(Token::Tilde) => {
                self.bump();
                !self.unary()?
            }
            Some(Token::Bang) => {
                self.bump();
                (self.unary()? == 0) as i64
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
                c as i64
            }
            Some(t) if t.ident_text().is_some() => {
                self.bump();
                0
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

/// The value of an integer pp-number in `#if` (suffixes `u`/`l` ignored, up to 64 bits).
fn int_value(text: &str) -> Option<i64> {
    let t = text.trim_end_matches(['u', 'U', 'l', 'L']);
    let (radix, digits) = if let Some(h) = t.strip_prefix("0x").or_else(|| t.strip_prefix("0X")) {
        (16, h)
    } else if t.len() > 1 && t.starts_with('0') {
        (8, &t[1..])
    } else {
        (10, t)
    };
    u64::from_str_radix(digits, radix).ok().map(|v| v as i64)
}

/// Evaluate an expanded `#if` expression. `end` is where "expected an expression" points.
pub fn eval(toks: &[ETok], end: Span) -> Result<i64, CondError> {
    let mut p = P {
        toks,
        pos: 0,
        end,
        depth: 0,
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
