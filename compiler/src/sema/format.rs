//! `printf` format strings: the conversions a format asks for, checked against what both
//! traxsim's `PRINTF` and the host's C library print the same way.
//!
//! Accepted: flags `-0+ `, a decimal width, a precision (`%f` only), the conversions
//! `d i u x X c s f %`, and the length modifier `l` on the integer conversions (a `long`) and
//! on `%f` (which C99 ignores there). Everything else (`h`, `hh`, `ll`, `*`, `#`, `%e`, `%g`,
//! `%p`, ...) is refused, because traxsim would print it differently from C or read the wrong
//! argument.

/// What kind of argument a conversion consumes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ArgClass {
    /// `%d %i %u %x %X %c`: an `int` or `unsigned` (after the integer promotions), one word.
    Int,
    /// `%ld %li %lu %lx %lX`: a `long` or `unsigned long` (one word on TRaX).
    Long,
    /// `%f`: a `float`, promoted to `double` (two words, 8-aligned, in the argument block).
    Float,
    /// `%s`: a pointer to a NUL-terminated array of `char` (one word, its local address).
    Str,
}

/// One conversion that consumes an argument.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Conversion {
    /// The conversion as written, e.g. `%-8.3f`.
    pub spec: String,
    /// The argument it consumes.
    pub class: ArgClass,
}

/// Why a format is refused.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FormatError {
    /// What is wrong.
    pub message: String,
    /// A suggestion.
    pub help: Option<String>,
}

fn refuse(message: impl Into<String>, help: Option<&str>) -> FormatError {
    FormatError { message: message.into(), help: help.map(str::to_string) }
}

const SUPPORTED: &str = "the supported conversions are `%d %i %u %x %X %c %s %f %%` (and `%ld %lu %lx` for `long`), with flags `-0+ `, a width, and a precision for `%f`";

/// The conversions of `fmt` (the bytes up to the terminating NUL) in order.
pub fn parse(fmt: &[u8]) -> Result<Vec<Conversion>, FormatError> {
    let mut out = vec![];
    let mut i = 0;
    while i < fmt.len() {
        if fmt[i] != b'%' {
            i += 1;
            continue;
        }
        let start = i;
        i += 1;
        let mut flags = vec![];
        while i < fmt.len() && matches!(fmt[i], b'-' | b'0' | b'+' | b' ' | b'#') {
            if fmt[i] == b'#' {
                return Err(refuse("the `#` flag is not supported in a `printf` format", Some(SUPPORTED)));
            }
            flags.push(fmt[i]);
            i += 1;
        }
        let mut width = false;
        while i < fmt.len() && fmt[i].is_ascii_digit() {
            width = true;
            i += 1;
        }
        let mut precision = false;
        if i < fmt.len() && fmt[i] == b'.' {
            precision = true;
            i += 1;
            while i < fmt.len() && fmt[i].is_ascii_digit() {
                i += 1;
            }
        }
        let mut long = 0;
        while fmt.get(i) == Some(&b'l') {
            long += 1;
            i += 1;
        }
        let Some(&c) = fmt.get(i) else {
            return Err(refuse("the format ends in the middle of a conversion", Some("write `%%` for a percent sign")));
        };
        i += 1;
        let spec = String::from_utf8_lossy(&fmt[start..i]).into_owned();
        if c == b'*' {
            return Err(refuse(format!("`*` widths and precisions are not supported (in `{spec}`)"), Some("write the width as a number")));
        }
        if long > 1 {
            return Err(refuse(
                format!("`{spec}` needs `long long`, which traxcc does not have"),
                Some("kernel integers are 32 bits: write `%ld` for a `long`, `%d` for an `int`"),
            ));
        }
        let class = match c {
            b'%' => {
                if !flags.is_empty() || width || precision || long > 0 {
                    return Err(refuse(format!("`{spec}` is not a valid conversion"), Some("write `%%` for a percent sign")));
                }
                continue;
            }
            b'd' | b'i' | b'u' | b'x' | b'X' if long == 1 => ArgClass::Long,
            b'd' | b'i' | b'u' | b'x' | b'X' | b'c' if long == 0 => ArgClass::Int,
            // `%lf` is `%f` in C99 (7.19.6.1p7).
            b'f' => ArgClass::Float,
            b's' if long == 0 => ArgClass::Str,
            b'c' | b's' => {
                return Err(refuse(format!("`{spec}` needs wide characters, which kernels do not have"), Some("write `%c` or `%s`")));
            }
            b'h' | b'L' | b'q' | b'j' | b'z' | b't' => {
                return Err(refuse(
                    format!("the length modifier in `{spec}...` is not supported"),
                    Some("`char` and `short` arguments are promoted to `int`: write `%d`, `%u` or `%x` (`%ld` for a `long`)"),
                ));
            }
            _ => {
                // The conversion byte may be any byte (not a whole UTF-8 character): shown as
                // `\xNN` after the text before it.
                let shown = if c.is_ascii_graphic() {
                    spec.clone()
                } else {
                    format!("{}\\x{c:02x}", String::from_utf8_lossy(&fmt[start..i - 1]))
                };
                return Err(refuse(format!("`{shown}` is not a supported conversion"), Some(SUPPORTED)));
            }
        };
        if precision && matches!(class, ArgClass::Int | ArgClass::Long | ArgClass::Str) {
            return Err(refuse(
                format!("a precision is only supported with `%f`, not in `{spec}`"),
                Some("traxsim ignores the precision of integer conversions; use a width with the `0` flag, e.g. `%03d`"),
            ));
        }
        if matches!(c, b'c' | b's') && flags.iter().any(|f| *f != b'-') {
            return Err(refuse(format!("`{spec}`: only the `-` flag is defined for `%{}`", c as char), None));
        }
        out.push(Conversion { spec, class });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn classes(f: &str) -> Result<Vec<ArgClass>, String> {
        parse(f.as_bytes()).map(|v| v.into_iter().map(|c| c.class).collect()).map_err(|e| e.message)
    }

    #[test]
    fn conversions_and_classes() {
        use ArgClass::*;
        assert_eq!(classes("x = %d, %u %x%X %c %f %%\n"), Ok(vec![Int, Int, Int, Int, Int, Float]));
        assert_eq!(classes("%s|%-8s|%8s %ld %lu %lx %lf"), Ok(vec![Str, Str, Str, Long, Long, Long, Float]));
        assert_eq!(classes("%-8.3f|%+05d|% i|%08.2f"), Ok(vec![Float, Int, Int, Float]));
        assert_eq!(parse(b"%-8.3f").unwrap()[0].spec, "%-8.3f");
        assert_eq!(classes("no conversions"), Ok(vec![]));
    }

    #[test]
    fn refused() {
        assert!(parse("%\u{e9}".as_bytes()).is_err_and(|e| e.message.contains("%\\xc3")));
        for f in ["%.3s", "%05s", "%lld", "%hd", "%hhx", "%lc", "%ls", "%e", "%g", "%p", "%*d", "%#x", "%.3d", "%5%", "%", "abc %", "%05c", "%F", "%n"] {
            assert!(parse(f.as_bytes()).is_err(), "{f} must be refused");
        }
    }
}
