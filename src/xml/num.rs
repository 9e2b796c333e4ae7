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

/// Powers of ten exactly representable as `f64`.
const POW10: [f64; 9] = [1.0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8];

/// Writes `v` the way `{}` does when it has at most 8 decimals and a
/// magnitude in [1e-5, 1e7) — most numbers of a robot description, which
/// were written that way — without the formatting machinery; `false` (and
/// nothing written) otherwise.
///
/// Why it is `{}`: `{}` writes the shortest digits that read back to `v`,
/// in fixed notation in this range. With `d` decimals the candidates are
/// the integers `m` near `v·10^d`; `m / 10^d` is one correctly rounded
/// division of two exact numbers, so it equals `v` exactly when the text
/// `m·10^-d` reads back to `v`. The smallest such `d` gives the shortest
/// digits. In this range only one `m` per `d` can read back (the spacing
/// 10^-d ≥ 1e-8 is over four times the ulp of `v` < 1e7), and rounding
/// the product finds it (its error is under 0.25 of a unit of `m`).
fn push_short(out: &mut String, v: f64) -> bool {
    let a = v.abs();
    if !(1e-5..1e7).contains(&a) {
        return false;
    }
    for (d, &scale) in POW10.iter().enumerate() {
        let m = (a * scale).round();
        if m / scale != a {
            continue;
        }
        // m < 1e15 < 2^53: an exact integer.
        let m = m as u64;
        let p = 10u64.pow(d as u32);
        let (int, frac) = (m / p, m % p);
        if v < 0.0 {
            out.push('-');
        }
        push_u64(out, int);
        if d > 0 {
            out.push('.');
            let mut digits = [b'0'; 8];
            let mut f = frac;
            for slot in digits.iter_mut().take(d).rev() {
                *slot = b'0' + (f % 10) as u8;
                f /= 10;
            }
            for &c in digits.iter().take(d) {
                out.push(char::from(c));
            }
        }
        return true;
    }
    false
}

fn push_u64(out: &mut String, mut n: u64) {
    let mut buf = [0u8; 20];
    let mut i = buf.len();
    loop {
        i -= 1;
        if let Some(slot) = buf.get_mut(i) {
            *slot = b'0' + (n % 10) as u8;
        }
        n /= 10;
        if n == 0 || i == 0 {
            break;
        }
    }
    for &c in buf.get(i..).unwrap_or(&[]) {
        out.push(char::from(c));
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
