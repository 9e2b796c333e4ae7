//! Numbers as capstan writes them into XML (MJCF, URDF, SVG) and quotes
//! them in messages: the shortest text that reads back to the same `f64`
//! (Rust's `{}`), switching to exponent form for very small or large
//! magnitudes so the text stays short. `-0` is written `0`.

/// One number.
pub fn num(v: f64) -> String {
    if v == 0.0 {
        return "0".to_string();
    }
    let a = v.abs();
    if (1e-5..1e16).contains(&a) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

/// Numbers separated by spaces.
pub fn nums(vs: &[f64]) -> String {
    vs.iter().map(|&v| num(v)).collect::<Vec<_>>().join(" ")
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
    }
}
