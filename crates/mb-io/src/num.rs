//! Fast, exact decimal parsing for the text readers.
//!
//! Scan files are mostly short decimals (`-1234.5678`, `2.84217e-14`). For those we use
//! Clinger's fast path (W. D. Clinger, "How to read floating point numbers accurately", PLDI
//! 1990): when the decimal significand has at most 19 digits, fits in 2^53 and the decimal
//! exponent is within ±22, `m · 10^e` (or `m / 10^-e`) is a single correctly rounded IEEE
//! operation on two exactly representable values, hence the correctly rounded result. Anything
//! else (long significands, big exponents, `nan`, `inf`) falls back to the standard library's
//! `str::parse::<f64>`, so the result always equals `str::parse` (a proptest checks this).

const POW10: [f64; 23] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16,
    1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
];

/// Parse a decimal number; `None` when the text is not a number in Rust's float syntax.
#[inline]
pub(crate) fn parse_f64(s: &[u8]) -> Option<f64> {
    match parse_prefix(s, 0) {
        Some((v, end)) if end == s.len() => Some(v),
        _ => slow(s),
    }
}

/// The standard library's parse of a token.
#[cold]
pub(crate) fn slow(s: &[u8]) -> Option<f64> {
    std::str::from_utf8(s).ok()?.parse::<f64>().ok()
}

/// Clinger fast path on the longest numeric prefix of `s[i..]` (`[+-]digits[.digits][e[+-]digits]`):
/// `Some((value, end))` when that prefix is a number the fast path can represent exactly, else
/// `None`. The value equals `str::parse` of `s[i..end]`; callers must check that the token
/// really ends at `end`.
#[inline(always)]
pub(crate) fn parse_prefix(s: &[u8], start: usize) -> Option<(f64, usize)> {
    let n = s.len();
    let mut i = start;
    let neg = i < n && s[i] == b'-';
    if i < n && (s[i] == b'-' || s[i] == b'+') {
        i += 1;
    }
    // Digits (leading zeros included) are counted by position; more than 19 could overflow
    // the u64 significand, so such numbers take the slow path.
    let int_start = i;
    let mut mant: u64 = 0;
    while i < n {
        let d = s[i].wrapping_sub(b'0');
        if d > 9 {
            break;
        }
        mant = mant.wrapping_mul(10).wrapping_add(u64::from(d));
        i += 1;
    }
    let mut ndig = i - int_start;
    let mut frac = 0usize;
    if i < n && s[i] == b'.' {
        i += 1;
        let f0 = i;
        while i < n {
            let d = s[i].wrapping_sub(b'0');
            if d > 9 {
                break;
            }
            mant = mant.wrapping_mul(10).wrapping_add(u64::from(d));
            i += 1;
        }
        frac = i - f0;
        ndig += frac;
    }
    if ndig == 0 || ndig > 19 {
        return None;
    }
    let mut exp: i32 = 0;
    if i < n && (s[i] | 0x20) == b'e' {
        let mut j = i + 1;
        let eneg = j < n && s[j] == b'-';
        if j < n && (s[j] == b'-' || s[j] == b'+') {
            j += 1;
        }
        let estart = j;
        while j < n {
            let d = s[j].wrapping_sub(b'0');
            if d > 9 {
                break;
            }
            if exp < 10_000 {
                exp = exp * 10 + i32::from(d);
            }
            j += 1;
        }
        if j > estart {
            i = j;
            if eneg {
                exp = -exp;
            }
        } else {
            // `1e` / `1e+`: not part of the number; the caller sees the token continue.
            exp = 0;
        }
    }
    if mant > (1u64 << 53) {
        return None;
    }
    let e10 = exp - frac as i32;
    let m = mant as f64;
    let v = if mant == 0 {
        0.0
    } else if (0..=22).contains(&e10) {
        m * POW10[e10 as usize]
    } else if (-22..0).contains(&e10) {
        m / POW10[(-e10) as usize]
    } else {
        return None;
    };
    Some((if neg { -v } else { v }, i))
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn known_values() {
        for s in [
            "0",
            "-0",
            "1",
            "10.1",
            "-0.0662149",
            "2.84217e-14",
            "3.55271e-15",
            "1e22",
            "1e23",
            "123456789012345678901234",
            ".5",
            "5.",
            "+7",
            "1E5",
            "nan",
            "inf",
            "-inf",
            "NaN",
            "0.1",
            "9007199254740993",
            "1e-400",
            "1e400",
        ] {
            let a = parse_f64(s.as_bytes());
            let b = s.parse::<f64>().ok();
            assert_eq!(a.map(f64::to_bits), b.map(f64::to_bits), "{s}");
        }
        for s in [
            "", "-", ".", "e5", "1e", "1e+", "1.2.3", "abc", "1,5", "0x10", "--1",
        ] {
            assert_eq!(parse_f64(s.as_bytes()), None, "{s}");
        }
    }

    proptest! {
        #[test]
        fn equals_std_on_decimals(m in -1_000_000_000i64..1_000_000_000, scale in 0u32..12, e in -30i32..30, exp_form in any::<bool>()) {
            let base = m as f64 / 10f64.powi(scale as i32);
            let s = if exp_form { format!("{base}e{e}") } else { format!("{base:.prec$}", prec = scale as usize) };
            let a = parse_f64(s.as_bytes()).map(f64::to_bits);
            let b = s.parse::<f64>().ok().map(f64::to_bits);
            prop_assert_eq!(a, b, "{}", s);
        }

        #[test]
        fn equals_std_on_any_ascii(s in "[-+0-9.eE]{0,24}") {
            let a = parse_f64(s.as_bytes()).map(f64::to_bits);
            let b = s.parse::<f64>().ok().map(f64::to_bits);
            prop_assert_eq!(a, b, "{}", s);
        }
    }
}
