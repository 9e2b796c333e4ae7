//! CPython 3.11's `hash()`, which decides the iteration order of sets.
//!
//! Integers, floats, tuples and frozensets hash as in CPython. Strings hash
//! with SipHash-1-3 over CPython's compact representation (1, 2 or 4 bytes a
//! character) keyed as CPython is with `PYTHONHASHSEED=0`: Python itself
//! picks a random key per process, so the order of a set of strings is only
//! reproducible with that setting, and capstan always uses it. Objects that
//! CPython hashes by address (`None`, functions, NaN) get a fixed hash here;
//! xacro's namespaces are dicts, so unhashable.

use super::error::{EvalError, EvalResult};
use super::value::Value;

/// `sys.hash_info.modulus`: the Mersenne prime 2^61 - 1.
const MODULUS: u64 = (1 << 61) - 1;
/// `sys.hash_info.width` bits minus the 3 of the modulus: 61.
const BITS: u32 = 61;
/// `sys.hash_info.inf`.
const HASH_INF: i64 = 314_159;
/// The hash capstan gives values CPython hashes by address.
const ADDRESS_HASH: i64 = 0x5f5e_1000;

/// Python `hash(v)`, or `TypeError: unhashable type`.
pub fn py_hash(v: &Value) -> EvalResult<i64> {
    match v {
        Value::None => Ok(ADDRESS_HASH),
        Value::Bool(b) => Ok(i64::from(*b)),
        Value::Int(i) => Ok(int_hash(*i)),
        Value::Float(f) => Ok(float_hash(*f)),
        Value::Complex(re, im) => Ok(complex_hash(*re, *im)),
        Value::Str(s) => Ok(str_hash(s)),
        Value::Tuple(items) => tuple_hash(items),
        Value::Set(s) if s.is_frozen() => Ok(s.frozen_hash()),
        Value::Range(a, b, s) => range_hash(*a, *b, *s),
        Value::Builtin(_) | Value::Lambda(_) | Value::Method(_) => Ok(ADDRESS_HASH),
        other => Err(EvalError::type_err(format!(
            "unhashable type: '{}'",
            other.type_name()
        ))),
    }
}

fn fix_minus_one(h: i64) -> i64 {
    if h == -1 { -2 } else { h }
}

/// `long_hash` for a 64-bit integer.
pub fn int_hash(i: i64) -> i64 {
    let m = (i.unsigned_abs() % MODULUS) as i64;
    fix_minus_one(if i < 0 { -m } else { m })
}

/// `_Py_HashDouble` (a NaN hashes by address in CPython; here it is 0).
pub fn float_hash(v: f64) -> i64 {
    if v.is_infinite() {
        return if v > 0.0 { HASH_INF } else { -HASH_INF };
    }
    if v.is_nan() {
        return 0;
    }
    let (mut m, mut e) = super::mathmod::frexp(v);
    let sign: u64 = if m < 0.0 {
        m = -m;
        u64::MAX
    } else {
        1
    };
    let mut x: u64 = 0;
    while m != 0.0 {
        x = ((x << 28) & MODULUS) | x >> (BITS - 28);
        m *= 268_435_456.0;
        e -= 28;
        let y = m as u64;
        m -= y as f64;
        x += y;
        if x >= MODULUS {
            x -= MODULUS;
        }
    }
    let bits = BITS as i32;
    let e = if e >= 0 {
        e % bits
    } else {
        bits - 1 - ((-1 - e) % bits)
    } as u32;
    x = ((x << e) & MODULUS) | x >> (BITS - e);
    fix_minus_one(x.wrapping_mul(sign) as i64)
}

/// `complex_hash`.
fn complex_hash(re: f64, im: f64) -> i64 {
    let h = (float_hash(re) as u64).wrapping_add(1_000_003u64.wrapping_mul(float_hash(im) as u64));
    fix_minus_one(h as i64)
}

/// `tuplehash` (xxHash-based, CPython 3.8+).
fn tuple_hash(items: &[Value]) -> EvalResult<i64> {
    const P1: u64 = 11_400_714_785_074_694_791;
    const P2: u64 = 14_029_467_366_897_019_727;
    const P5: u64 = 2_870_177_450_012_600_261;
    let mut acc = P5;
    for item in items {
        let lane = py_hash(item)? as u64;
        acc = acc.wrapping_add(lane.wrapping_mul(P2));
        acc = acc.rotate_left(31);
        acc = acc.wrapping_mul(P1);
    }
    acc = acc.wrapping_add((items.len() as u64) ^ (P5 ^ 3_527_539));
    if acc == u64::MAX {
        return Ok(1_546_275_796);
    }
    Ok(acc as i64)
}

/// `range_hash`: the hash of `(len, start, step)`, with `None` for the
/// parts an empty or one-item range does not depend on.
fn range_hash(a: i64, b: i64, s: i64) -> EvalResult<i64> {
    let n = super::value::range_len(a, b, s);
    let len = Value::Int(i64::try_from(n).unwrap_or(i64::MAX));
    let t = match n {
        0 => vec![len, Value::None, Value::None],
        1 => vec![len, Value::Int(a), Value::None],
        _ => vec![len, Value::Int(a), Value::Int(s)],
    };
    tuple_hash(&t)
}

/// `unicode_hash` with `PYTHONHASHSEED=0`: SipHash-1-3, key zero, over the
/// string's PEP 393 representation.
pub fn str_hash(s: &str) -> i64 {
    if s.is_empty() {
        return 0;
    }
    let max = s.chars().map(u32::from).max().unwrap_or(0);
    let mut bytes = Vec::with_capacity(s.len() * 4);
    for c in s.chars().map(u32::from) {
        if max < 0x100 {
            bytes.push(c as u8);
        } else if max < 0x1_0000 {
            bytes.extend_from_slice(&(c as u16).to_le_bytes());
        } else {
            bytes.extend_from_slice(&c.to_le_bytes());
        }
    }
    fix_minus_one(siphash13(0, 0, &bytes) as i64)
}

fn sip_round(v: &mut [u64; 4]) {
    v[0] = v[0].wrapping_add(v[1]);
    v[1] = v[1].rotate_left(13) ^ v[0];
    v[0] = v[0].rotate_left(32);
    v[2] = v[2].wrapping_add(v[3]);
    v[3] = v[3].rotate_left(16) ^ v[2];
    v[0] = v[0].wrapping_add(v[3]);
    v[3] = v[3].rotate_left(21) ^ v[0];
    v[2] = v[2].wrapping_add(v[1]);
    v[1] = v[1].rotate_left(17) ^ v[2];
    v[2] = v[2].rotate_left(32);
}

/// SipHash-1-3 (one compression round, three finalization rounds).
fn siphash13(k0: u64, k1: u64, src: &[u8]) -> u64 {
    let mut v = [
        k0 ^ 0x736f_6d65_7073_6575,
        k1 ^ 0x646f_7261_6e64_6f6d,
        k0 ^ 0x6c79_6765_6e65_7261,
        k1 ^ 0x7465_6462_7974_6573,
    ];
    let mut chunks = src.chunks_exact(8);
    for c in &mut chunks {
        let mut w = [0u8; 8];
        w.copy_from_slice(c);
        let mi = u64::from_le_bytes(w);
        v[3] ^= mi;
        sip_round(&mut v);
        v[0] ^= mi;
    }
    let mut tail = [0u8; 8];
    for (d, s) in tail.iter_mut().zip(chunks.remainder()) {
        *d = *s;
    }
    let b = ((src.len() as u64) << 56) | u64::from_le_bytes(tail);
    v[3] ^= b;
    sip_round(&mut v);
    v[0] ^= b;
    v[2] ^= 0xff;
    sip_round(&mut v);
    sip_round(&mut v);
    sip_round(&mut v);
    (v[0] ^ v[1]) ^ (v[2] ^ v[3])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hashes_match_cpython_with_seed_zero() {
        // Values printed by CPython 3.11 with PYTHONHASHSEED=0.
        assert_eq!(str_hash("a"), 4_644_417_185_603_328_019);
        assert_eq!(float_hash(1.5), 1_152_921_504_606_846_977);
        assert_eq!(int_hash(-1), -2);
        assert_eq!(
            tuple_hash(&[Value::Int(1), Value::Int(2)]).ok(),
            Some(-3_550_055_125_485_641_917)
        );
    }
}
