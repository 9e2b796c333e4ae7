//! Numbers as capstan writes them into XML (MJCF, URDF, SVG) and quotes
//! them in messages: the shortest text that reads back to the same `f64`
//! (Rust's `{}`), switching to exponent form for very small or large
//! magnitudes so the text stays short. `-0` is written `0`.

/// One number.
pub fn num(v: f64) -> String {
    let mut s = String::new();
    push_num(&mut s, v);
    s
}

/// Appends [`num`]`(v)` to `out` (no allocation of its own: a converted
/// model writes hundreds of thousands of numbers).
pub fn push_num(out: &mut String, v: f64) {
    use std::fmt::Write;
    if v == 0.0 {
        out.push('0');
        return;
    }
    let a = v.abs();
    if push_short(out, v) {
        return;
    }
    // Writing into a String cannot fail.
    let _ = if (1e-5..1e16).contains(&a) {
        write!(out, "{v}")
    } else {
        write!(out, "{v:e}")
    };
}

/// Writes `v` the way `{}` does when [`short_decimal`] finds its digits
/// (most numbers of a robot description, which were written as short
/// decimals), without the formatting machinery; `false` (and nothing
/// written) otherwise. `{}` never uses an exponent, so the fixed form of
/// the shortest digits is its text.
fn push_short(out: &mut String, v: f64) -> bool {
    let Some((m, k)) = short_decimal(v) else {
        return false;
    };
    let p = 10u64.pow(k);
    if v < 0.0 {
        out.push('-');
    }
    push_digits(m / p, 0, out);
    if k > 0 {
        out.push('.');
        push_digits(m % p, k as usize, out);
    }
    true
}

/// `|f|` as `m / 10^k` with the fewest decimals `k` that read back as `f`,
/// when that decimal is the only one with `k` decimals that does (so it is
/// the shortest round-trip digits: Rust's `{}` and Python's `repr`) and
/// `f` is written without an exponent (1e-4 <= |f| < 1e15). `None`
/// otherwise, and the general path decides.
///
/// `m as f64 / 10^k` is the correctly rounded quotient of two exact
/// values, i.e. exactly what reading the decimal back gives. Requiring
/// `ulp * 10^k < 0.5` makes the decimals with `k` places further apart
/// than the values that read back as `f`, so there is at most one, and
/// the rounded product `|f| * 10^k` is within 0.1 of it when it exists
/// (so no fewer decimals were missed either).
pub(crate) fn short_decimal(f: f64) -> Option<(u64, u32)> {
    let a = f.abs();
    if !(1e-4..1e15).contains(&a) {
        return None;
    }
    let ulp = f64::from_bits(a.to_bits() + 1) - a;
    let mut p = 1.0f64;
    for k in 0..=15u32 {
        if ulp * p >= 0.5 {
            return None;
        }
        let x = a * p;
        if x >= 9.0e15 {
            return None;
        }
        let m = x.round();
        if m / p == a {
            // m < 9e15 < 2^63: exact as an integer
            return Some((m as u64, k));
        }
        p *= 10.0;
    }
    None
}

/// The decimal digits of `v`, zero-padded to `width` (`{v:0width$}`
/// without the formatting machinery).
pub(crate) fn push_digits(mut v: u64, width: usize, out: &mut String) {
    let mut buf = [b'0'; 20];
    let mut n = 0;
    loop {
        if let Some(d) = buf.get_mut(19 - n) {
            *d = b'0' + (v % 10) as u8;
        }
        n += 1;
        v /= 10;
        if v == 0 || n == buf.len() {
            break;
        }
    }
    for _ in n..width {
        out.push('0');
    }
    for &d in buf.get(20 - n..).unwrap_or(&[]) {
        out.push(char::from(d));
    }
}

/// Numbers separated by spaces.
pub fn nums(vs: &[f64]) -> String {
    let mut s = String::with_capacity(vs.len() * 8);
    for (i, &v) in vs.iter().enumerate() {
        if i > 0 {
            s.push(' ');
        }
        push_num(&mut s, v);
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_round_trip() {
        for v in [0.1, 1.0 / 3.0, 1e-7, 123456.789, -2.5e-12, 1e300, 0.3, 7.0] {
            let back: f64 = num(v).parse().unwrap_or(f64::NAN);
            assert_eq!(back, v, "{}", num(v));
        }
        assert_eq!(num(-0.0), "0");
        assert_eq!(num(7.0), "7");
        assert_eq!(num(1e-7), "1e-7");
        assert_eq!(nums(&[1.5, -0.0]), "1.5 0");
        assert_eq!(nums(&[]), "");
        assert_eq!(nums(&[f64::NAN, f64::INFINITY, -1e-9]), "NaN inf -1e-9");
    }

    /// The short path writes what `{}` writes, on numbers with few
    /// decimals, on their neighbours one ulp away, and on random doubles.
    #[test]
    fn the_short_path_is_rusts_display() {
        fn check(v: f64) {
            let mut s = String::new();
            if push_short(&mut s, v) {
                assert_eq!(s, format!("{v}"), "{v:e}");
            }
        }
        let mut x: u64 = 0x9E37_79B9_7F4A_7C15;
        let mut next = || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            x
        };
        let mut short = 0;
        for _ in 0..300_000 {
            let r = next();
            let d = (r % 9) as i32;
            let m = (r >> 8) % 10u64.pow(7 + d as u32);
            let v = m as f64 / 10f64.powi(d);
            for w in [
                v,
                -v,
                f64::from_bits(v.to_bits() + 1),
                f64::from_bits(v.to_bits().saturating_sub(1)),
            ] {
                check(w);
            }
            let small = (r >> 20) as f64 * 1e-12 / 10f64.powi(d);
            check(small);
            check(f64::from_bits(next()));
            let mut s = String::new();
            if push_short(&mut s, v) {
                short += 1;
            }
        }
        assert!(short > 100_000, "the short path wrote only {short}");
        for v in [
            1e-5,
            9.99999999e-6,
            1e7,
            9999999.99999999,
            0.1,
            0.3,
            1.0 / 3.0,
            2.5,
            1233e-6,
            100.0,
        ] {
            check(v);
            check(-v);
        }
    }
}
