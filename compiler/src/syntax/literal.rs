//! Classifying preprocessing numbers into C constants (translation phase 7), and character
//! escapes.
//!
//! Types follow C99 6.4.4.1 with 32-bit `long` (ILP32, as MIPS o32): an unsuffixed decimal
//! constant is `int` and must fit it (`long` has the same range, and C would move on to
//! `long long`, which traxcc lacks); an unsuffixed octal or hex constant is `int` or else
//! `unsigned`; a `u` suffix makes it `unsigned`, an `l` suffix `long` (or `unsigned long` for an
//! octal or hex one that needs it), `ul` `unsigned long`; `ll` is refused (E2006). Floating
//! constants are `float` with or without the `f` suffix (the documented deviation, like gcc's
//! `-fsingle-precision-constant`).

use super::token::IntLit;

/// Why a number is not a valid constant: the message and, where it helps, a hint.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LitError {
    /// Which code to report.
    pub kind: LitErrorKind,
    /// The message.
    pub message: String,
    /// Optional help.
    pub help: Option<String>,
}

/// Category of a literal error.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LitErrorKind {
    /// Not a well-formed constant (E0004).
    Invalid,
    /// Integer does not fit (E0005).
    TooLarge,
    /// Float overflows (E0006).
    FloatRange,
    /// `long double` constant (E2001).
    Unsupported,
    /// `long long` constant (E2006).
    LongLong,
}

fn err(kind: LitErrorKind, message: impl Into<String>, help: Option<&str>) -> LitError {
    LitError {
        kind,
        message: message.into(),
        help: help.map(str::to_string),
    }
}

/// A classified number.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Number {
    /// Integer constant.
    Int(IntLit),
    /// Floating constant.
    Float(f32),
}

/// Classify a preprocessing number.
pub fn number(text: &str) -> Result<Number, LitError> {
    let lower = text.to_ascii_lowercase();
    let is_hex = lower.starts_with("0x");
    let looks_float = if is_hex {
        lower.contains('.') || lower.contains('p')
    } else {
        lower.contains('.') || lower.contains('e')
    };
    if looks_float {
        if is_hex {
            return Err(err(
                LitErrorKind::Invalid,
                format!("hexadecimal floating constant `{text}` is not supported"),
                Some("write the value in decimal"),
            ));
        }
        return float(text).map(Number::Float);
    }
    int(text).map(Number::Int)
}

fn int(text: &str) -> Result<IntLit, LitError> {
    let lower = text.to_ascii_lowercase();
    let (radix, digits_start) = if lower.starts_with("0x") {
        (16, 2)
    } else if lower.starts_with('0') && lower.len() > 1 {
        (8, 1)
    } else {
        (10, 0)
    };
    let body = &lower[digits_start..];
    let digits_end = body
        .find(|c: char| !c.is_digit(radix))
        .unwrap_or(body.len());
    let (digits, suffix) = body.split_at(digits_end);
    if digits.is_empty() && radix == 16 {
        return Err(err(
            LitErrorKind::Invalid,
            format!("hexadecimal constant `{text}` has no digits"),
            None,
        ));
    }
    let (mut unsigned, mut long) = (false, 0);
    for c in suffix.chars() {
        match c {
            'u' if !unsigned => unsigned = true,
            'l' if long < 2 => long += 1,
            _ => {
                let what = if radix == 8 && c.is_ascii_digit() {
                    format!("invalid digit `{c}` in octal constant `{text}`")
                } else {
                    format!("invalid suffix `{suffix}` on integer constant `{text}`")
                };
                return Err(err(LitErrorKind::Invalid, what, None));
            }
        }
    }
    if long > 1 {
        return Err(err(
            LitErrorKind::LongLong,
            format!("`long long` constant `{text}` is not supported"),
            Some("TRaX integers are 32 bits: write `l` for a (32-bit) `long`, or no suffix"),
        ));
    }
    let long = long == 1;
    let value = if digits.is_empty() {
        Some(0)
    } else {
        u64::from_str_radix(digits, radix).ok()
    };
    let too_large = || {
        err(
            LitErrorKind::TooLarge,
            format!("integer constant `{text}` is too large"),
            None,
        )
    };
    let value = match value {
        Some(v) if v <= u32::MAX as u64 => v as u32,
        _ => return Err(too_large()),
    };
    if unsigned {
        return Ok(IntLit { value, unsigned: true, long });
    }
    if value <= i32::MAX as u32 {
        return Ok(IntLit { value, unsigned: false, long });
    }
    if radix == 10 {
        let ty = if long { "long" } else { "int" };
        return Err(LitError {
            help: Some(format!(
                "`{text}` does not fit in `{ty}` (32 bits); write `{}u` for an unsigned constant",
                text.trim_end_matches(['l', 'L'])
            ) + if long { "l" } else { "" }),
            ..err(
                LitErrorKind::TooLarge,
                format!("integer constant `{text}` is too large for `{ty}`"),
                None,
            )
        });
    }
    Ok(IntLit { value, unsigned: true, long })
}

fn float(text: &str) -> Result<f32, LitError> {
    let invalid = || {
        err(
            LitErrorKind::Invalid,
            format!("invalid floating constant `{text}`"),
            None,
        )
    };
    let b = text.as_bytes();
    let mut i = 0;
    let mut mantissa_digits = 0;
    while i < b.len() && b[i].is_ascii_digit() {
        i += 1;
        mantissa_digits += 1;
    }
    if i < b.len() && b[i] == b'.' {
        i += 1;
        while i < b.len() && b[i].is_ascii_digit() {
            i += 1;
            mantissa_digits += 1;
        }
    }
    if mantissa_digits == 0 {
        return Err(invalid());
    }
    if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
        i += 1;
        if i < b.len() && (b[i] == b'+' || b[i] == b'-') {
            i += 1;
        }
        let start = i;
        while i < b.len() && b[i].is_ascii_digit() {
            i += 1;
        }
        if i == start {
            return Err(LitError {
                message: format!("exponent of floating constant `{text}` has no digits"),
                ..invalid()
            });
        }
    }
    let (num, suffix) = text.split_at(i);
    match suffix {
        "" | "f" | "F" => {}
        "l" | "L" => {
            return Err(err(
                LitErrorKind::Unsupported,
                format!("`long double` constant `{text}` is not supported"),
                Some("drop the `l` suffix; floating constants are `float`"),
            ));
        }
        _ => {
            return Err(LitError {
                message: format!("invalid suffix `{suffix}` on floating constant `{text}`"),
                ..invalid()
            });
        }
    }
    let v: f32 = num.parse().map_err(|_| invalid())?;
    if v.is_infinite() {
        return Err(err(
            LitErrorKind::FloatRange,
            format!("floating constant `{text}` is too large for `float`"),
            None,
        ));
    }
    Ok(v)
}

/// Decode one escape sequence; `s` starts just after the backslash. Returns the value and the
/// rest of the text.
pub fn escape(s: &str) -> Result<(u32, &str), &'static str> {
    let mut it = s.char_indices();
    let (_, c) = it.next().ok_or("incomplete escape sequence")?;
    let simple = match c {
        'n' => Some(10),
        't' => Some(9),
        'r' => Some(13),
        'a' => Some(7),
        'b' => Some(8),
        'f' => Some(12),
        'v' => Some(11),
        '\\' => Some(92),
        '\'' => Some(39),
        '"' => Some(34),
        '?' => Some(63),
        _ => None,
    };
    if let Some(v) = simple {
        return Ok((v, &s[1..]));
    }
    if c.is_digit(8) {
        let n = s
            .bytes()
            .take(3)
            .take_while(|b| b.is_ascii_digit() && *b < b'8')
            .count();
        let v = u32::from_str_radix(&s[..n], 8).map_err(|_| "bad octal escape")?;
        if v > 255 {
            return Err("octal escape sequence out of range");
        }
        return Ok((v, &s[n..]));
    }
    if c == 'x' {
        let n = s[1..].bytes().take_while(|b| b.is_ascii_hexdigit()).count();
        if n == 0 {
            return Err("\\x used with no following hex digits");
        }
        let v = u32::from_str_radix(&s[1..1 + n], 16)
            .map_err(|_| "hex escape sequence out of range")?;
        if v > 255 {
            return Err("hex escape sequence out of range");
        }
        return Ok((v, &s[1 + n..]));
    }
    Err("unknown escape sequence")
}

/// Decode the raw text between the quotes of one string literal into its bytes (escapes
/// resolved, no NUL appended). Characters outside ASCII are kept as their UTF-8 bytes.
pub fn string_bytes(raw: &str) -> Result<Vec<u8>, &'static str> {
    let mut out = Vec::with_capacity(raw.len());
    let mut rest = raw;
    while let Some(i) = rest.find('\\') {
        out.extend_from_slice(&rest.as_bytes()[..i]);
        let (v, r) = escape(&rest[i + 1..])?;
        out.push(v as u8);
        rest = r;
    }
    out.extend_from_slice(rest.as_bytes());
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn strings() {
        assert_eq!(string_bytes(r#"a\n\t\\\"\0\x41z"#), Ok(b"a\n\t\\\"\0Az".to_vec()));
        assert_eq!(string_bytes("plain"), Ok(b"plain".to_vec()));
        assert!(string_bytes(r"\q").is_err());
    }

    fn i(v: u32, unsigned: bool) -> Result<Number, LitErrorKind> {
        Ok(Number::Int(IntLit { value: v, unsigned, long: false }))
    }
    fn l(v: u32, unsigned: bool) -> Result<Number, LitErrorKind> {
        Ok(Number::Int(IntLit { value: v, unsigned, long: true }))
    }
    fn k(s: &str) -> Result<Number, LitErrorKind> {
        number(s).map_err(|e| e.kind)
    }

    #[test]
    fn integers_get_c_types() {
        assert_eq!(k("0"), i(0, false));
        assert_eq!(k("42"), i(42, false));
        assert_eq!(k("2147483647"), i(i32::MAX as u32, false));
        assert_eq!(k("2147483648"), Err(LitErrorKind::TooLarge));
        assert_eq!(k("2147483648u"), i(1 << 31, true));
        assert_eq!(k("0xFFFFFFFF"), i(u32::MAX, true));
        assert_eq!(k("0x7fffffff"), i(i32::MAX as u32, false));
        assert_eq!(k("017"), i(15, false));
        assert_eq!(k("08"), Err(LitErrorKind::Invalid));
        assert_eq!(k("0x"), Err(LitErrorKind::Invalid));
        assert_eq!(k("1uu"), Err(LitErrorKind::Invalid));
        assert_eq!(k("10L"), l(10, false));
        assert_eq!(k("100000l"), l(100000, false));
        assert_eq!(k("10UL"), l(10, true));
        assert_eq!(k("10lu"), l(10, true));
        assert_eq!(k("0xffffffffL"), l(u32::MAX, true));
        assert_eq!(k("2147483648L"), Err(LitErrorKind::TooLarge));
        assert_eq!(k("10LL"), Err(LitErrorKind::LongLong));
        assert_eq!(k("10ull"), Err(LitErrorKind::LongLong));
        assert_eq!(k("99999999999999999999999999"), Err(LitErrorKind::TooLarge));
        assert_eq!(k("12abc"), Err(LitErrorKind::Invalid));
    }

    #[test]
    fn floats_are_float() {
        assert_eq!(k("1.5"), Ok(Number::Float(1.5)));
        assert_eq!(k("1.5f"), Ok(Number::Float(1.5)));
        assert_eq!(k(".25"), Ok(Number::Float(0.25)));
        assert_eq!(k("1."), Ok(Number::Float(1.0)));
        assert_eq!(k("1e3"), Ok(Number::Float(1000.0)));
        assert_eq!(k("2.5E-1F"), Ok(Number::Float(0.25)));
        assert_eq!(k("1e"), Err(LitErrorKind::Invalid));
        assert_eq!(k("1e99"), Err(LitErrorKind::FloatRange));
        assert_eq!(k("1.0L"), Err(LitErrorKind::Unsupported));
        assert_eq!(k("1.2.3"), Err(LitErrorKind::Invalid));
        assert_eq!(k("0x1p3"), Err(LitErrorKind::Invalid));
    }

    #[test]
    fn escapes() {
        assert_eq!(escape("n"), Ok((10, "")));
        assert_eq!(escape("x41z"), Ok((65, "z")));
        assert_eq!(escape("101"), Ok((65, "")));
        assert_eq!(escape("0"), Ok((0, "")));
        assert!(escape("q").is_err());
        assert!(escape("x").is_err());
        assert!(escape("xfff").is_err());
    }
}
