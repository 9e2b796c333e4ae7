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
    // Writing into a String cannot fail.
    let _ = if (1e-5..1e16).contains(&a) {
        write!(out, "{v}")
    } else {
        write!(out, "{v:e}")
    };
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
}
