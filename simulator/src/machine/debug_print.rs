//! `PRINT` and `PRINTF`.
//!
//! Output lines start with `<Thread: N>` (the global thread index) where simtrax prints a
//! host pointer, so output is the same from run to run.

use super::fault::FaultKind;
use super::thread::Thread;
use super::LOCAL_STORE_BYTES;
use super::env::Env;

/// C's `%f` of a float promoted to double (glibc spelling of infinities and NaNs).
pub fn c_float(v: f64, precision: usize) -> String {
    if v.is_nan() {
        return if v.is_sign_negative() { "-nan".into() } else { "nan".into() };
    }
    if v.is_infinite() {
        return if v < 0.0 { "-inf".into() } else { "inf".into() };
    }
    format!("{v:.precision$}")
}

/// `PRINT r`: the register as signed, unsigned and float. Register 0 prints an empty line,
/// as on simtrax.
pub fn print_register<E: Env>(sh: &mut E, th: &Thread, reg: u16) {
    let v = th.regs[reg as usize];
    let line = if reg == 0 {
        "\n".to_string()
    } else {
        let name = sh.reg_names().get(reg as usize).map(String::as_str).unwrap_or("?");
        format!(
            "<Thread: {}> Register {reg} (\"{name}\") has value {}, {}, {}\n",
            th.gid, v as i32, v, c_float(f32::from_bits(v) as f64, 6)
        )
    };
    sh.print(line.as_bytes());
}

fn local_u32(th: &Thread, a: u32) -> Result<u32, FaultKind> {
    if a as usize + 4 > LOCAL_STORE_BYTES {
        return Err(FaultKind::LocalOutOfBounds { addr: a, size: 4 });
    }
    let a = a as usize;
    Ok(u32::from_le_bytes([th.local[a], th.local[a + 1], th.local[a + 2], th.local[a + 3]]))
}

fn local_cstr(th: &Thread, a: u32) -> Result<Vec<u8>, FaultKind> {
    let start = a as usize;
    if start >= LOCAL_STORE_BYTES {
        return Err(FaultKind::LocalOutOfBounds { addr: a, size: 1 });
    }
    match th.local[start..].iter().position(|&c| c == 0) {
        Some(n) => Ok(th.local[start..start + n].to_vec()),
        None => Err(FaultKind::UnterminatedString { addr: a }),
    }
}

/// `PRINTF r`: the word at local address `[r]` holds the format string's address; the
/// arguments follow at `r + 12`, one 4-byte slot each, except `%f`, which reads an 8-byte
/// double at the next multiple of 8 (simtrax's protocol). Supported: flags `-0+ `, width,
/// precision, and `d i u x X c s f %`.
pub fn printf<E: Env>(sh: &mut E, th: &Thread, a: u32) -> Result<(), FaultKind> {
    let fmt = local_cstr(th, local_u32(th, a)?)?;
    let mut arg = a.wrapping_add(12);
    let mut out = format!("<Thread: {}> ", th.gid).into_bytes();
    let mut i = 0;
    while i < fmt.len() {
        let c = fmt[i];
        i += 1;
        if c != b'%' {
            out.push(c);
            continue;
        }
        let mut left = false;
        let mut zero = false;
        let mut plus = false;
        let mut space = false;
        while i < fmt.len() && matches!(fmt[i], b'-' | b'0' | b'+' | b' ') {
            match fmt[i] {
                b'-' => left = true,
                b'0' => zero = true,
                b'+' => plus = true,
                _ => space = true,
            }
            i += 1;
        }
        let mut width = 0usize;
        while i < fmt.len() && fmt[i].is_ascii_digit() {
            width = width * 10 + (fmt[i] - b'0') as usize;
            i += 1;
        }
        let mut precision = None;
        if i < fmt.len() && fmt[i] == b'.' {
            i += 1;
            let mut p = 0;
            while i < fmt.len() && fmt[i].is_ascii_digit() {
                p = p * 10 + (fmt[i] - b'0') as usize;
                i += 1;
            }
            precision = Some(p);
        }
        while i < fmt.len() && matches!(fmt[i], b'l' | b'h') {
            i += 1;
        }
        let Some(&conv) = fmt.get(i) else { break };
        i += 1;
        let mut take = || -> Result<u32, FaultKind> {
            let v = local_u32(th, arg)?;
            arg = arg.wrapping_add(4);
            Ok(v)
        };
        // bytes, not text: `%c` of 200 is the one byte 200, as in C
        let body: Vec<u8> = match conv {
            b'%' => {
                out.push(b'%');
                continue;
            }
            b'd' | b'i' => {
                let v = take()? as i32;
                let s = v.unsigned_abs().to_string();
                let sign = if v < 0 { "-" } else if plus { "+" } else if space { " " } else { "" };
                format!("{sign}{s}").into_bytes()
            }
            b'u' => take()?.to_string().into_bytes(),
            b'x' => format!("{:x}", take()?).into_bytes(),
            b'X' => format!("{:X}", take()?).into_bytes(),
            b'c' => vec![take()? as u8],
            b's' => local_cstr(th, take()?)?,
            b'f' | b'F' => {
                arg = (arg + 7) & !7;
                let lo = local_u32(th, arg)? as u64;
                let hi = local_u32(th, arg + 4)? as u64;
                arg += 8;
                let v = f64::from_bits(hi << 32 | lo);
                let s = c_float(v, precision.unwrap_or(6));
                // -0.0 and negative NaNs carry their own sign, as with glibc
                let positive = !v.is_sign_negative();
                let sign = if plus && positive { "+" } else if space && positive { " " } else { "" };
                format!("{sign}{s}").into_bytes()
            }
            other => {
                // unknown conversion: print it as written, use no argument
                vec![b'%', other]
            }
        };
        let pad = width.saturating_sub(body.len());
        if left {
            out.extend_from_slice(&body);
            out.extend(std::iter::repeat_n(b' ', pad));
        } else if zero && conv != b's' && conv != b'c' {
            let (sign, digits) = if matches!(body.first(), Some(b'-' | b'+' | b' ')) { body.split_at(1) } else { (&[][..], &body[..]) };
            out.extend_from_slice(sign);
            out.extend(std::iter::repeat_n(b'0', pad));
            out.extend_from_slice(digits);
        } else {
            out.extend(std::iter::repeat_n(b' ', pad));
            out.extend_from_slice(&body);
        }
    }
    if out.last() != Some(&b'\n') {
        out.push(b'\n');
    }
    sh.print(&out);
    Ok(())
}
