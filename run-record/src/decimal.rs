//! f64 as decimal text, byte for byte what Rust's `Display` writes (`format!("{x}")`): the
//! shortest digits that read back to the same double, never in exponent form (`0.000001`,
//! `100000000000000000000`), `-0` for negative zero, `NaN`, `inf`, `-inf`.
//!
//! Why not `Display` itself: writing the run CSVs was a third of the main job's time, most of it
//! in core's float formatting and a `String` per value. ryu finds the same shortest digits several
//! times faster (docs/performance.md); this module only moves its decimal point to where
//! `Display` puts it. The test below checks the bytes against `Display` on millions of doubles.

/// Appends `x` to `out` as `format!("{x}")` would write it.
pub fn push_f64(out: &mut Vec<u8>, x: f64) {
    if !x.is_finite() {
        let text: &[u8] = if x.is_nan() {
            b"NaN"
        } else if x > 0.0 {
            b"inf"
        } else {
            b"-inf"
        };
        out.extend_from_slice(text);
        return;
    }
    if x == 0.0 {
        out.extend_from_slice(if x.is_sign_negative() { b"-0" } else { b"0" });
        return;
    }
    if may_be_a_tie(x) {
        // `Display` rounds a tie between two shortest candidates up, ryu to the even one.
        use std::io::Write;
        write!(out, "{x}").expect("writing to a Vec cannot fail");
        return;
    }
    let mut buffer = ryu::Buffer::new();
    let text = buffer.format_finite(x).as_bytes();
    if !text.contains(&b'e') {
        // ryu's decimal form (1e-5 ≤ |x| < 1e16): Display's, but for the ".0" of an integer.
        out.extend_from_slice(text.strip_suffix(b".0").unwrap_or(text));
        return;
    }
    // Otherwise ryu writes `[-]d[.ddd]e[-]exp`, for |x| < 1e-5 or ≥ 1e16: the shortest digits
    // (the first nonzero, none of them a trailing zero), the decimal point 1 + exp places after the
    // first. Display writes them as 0.000ddd or as ddd000.
    let (negative, text) = match text.split_first() {
        Some((b'-', rest)) => (true, rest),
        _ => (false, text),
    };
    let e = text.iter().position(|&c| c == b'e').expect("ryu's exponent form has an e");
    let point = 1 + parse_exponent(&text[e + 1..]);
    let mut digits = [0u8; 17];
    let mut n = 0;
    for &c in text[..e].iter().filter(|&&c| c != b'.') {
        digits[n] = c;
        n += 1;
    }
    let digits = &digits[..n];
    if negative {
        out.push(b'-');
    }
    if point <= 0 {
        out.extend_from_slice(b"0.");
        out.extend(std::iter::repeat_n(b'0', point.unsigned_abs() as usize));
        out.extend_from_slice(digits);
    } else {
        // point ≥ 17 ≥ the number of digits: an integer.
        out.extend_from_slice(digits);
        out.extend(std::iter::repeat_n(b'0', point as usize - digits.len()));
    }
}

/// Whether the exact value of `x` could lie halfway between two shortest decimal candidates, the
/// one case in which ryu and `Display` choose differently (ryu the even one, `Display` the one
/// above). A tie needs an exact decimal expansion of at most 18 significant digits, one more than
/// the candidates. With `x = m·2^e`, `m` odd, that expansion is `m·5^-e` for `e < 0`, of at least
/// 19 digits when `e ≤ -26` (5^26 > 10^18); an integer below 2^53 is a tie of no candidates (they
/// would lie 5 or more from it, beyond half its unit in the last place). What is left, values
/// with few significant bits such as 1.5 and magnitudes from 2^53, is rare in a run and goes to
/// `Display`.
fn may_be_a_tie(x: f64) -> bool {
    let bits = x.to_bits();
    let biased = ((bits >> 52) & 0x7ff) as i32;
    if biased == 0 {
        return true; // subnormal (zero never reaches here: it is written as "0" or "-0" below)
    }
    let mantissa = (bits & ((1 << 52) - 1)) | (1 << 52);
    let e = biased - 1075 + mantissa.trailing_zeros() as i32;
    (-25..0).contains(&e) || x.abs() >= 9_007_199_254_740_992.0
}

fn parse_exponent(text: &[u8]) -> i32 {
    let (sign, digits) = match text.split_first() {
        Some((b'-', rest)) => (-1, rest),
        _ => (1, text),
    };
    sign * digits.iter().fold(0i32, |e, &d| e * 10 + i32::from(d - b'0'))
}

#[cfg(test)]
mod tests {
    use super::push_f64;

    fn text(x: f64) -> String {
        let mut out = Vec::new();
        push_f64(&mut out, x);
        String::from_utf8(out).unwrap()
    }

    fn check(x: f64) {
        assert_eq!(text(x), format!("{x}"), "bits {:#018x}", x.to_bits());
    }

    #[test]
    fn special_values_and_edges() {
        for x in [
            0.0,
            -0.0,
            1.0,
            -1.0,
            0.1,
            1.5,
            -1.2,
            100.0,
            1e15,
            1e16,
            1e17,
            1e21,
            1e22,
            1e23,
            123456789.125,
            0.000001,
            1e-7,
            f64::MIN_POSITIVE,
            f64::from_bits(1),
            f64::MAX,
            f64::MIN,
            f64::EPSILON,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            std::f64::consts::PI,
        ] {
            check(x);
        }
    }

    #[test]
    fn every_power_of_ten_and_its_neighbours() {
        for e in -325..=308 {
            let x: f64 = format!("1e{e}").parse().unwrap();
            for y in [x, f64::from_bits(x.to_bits() + 1), f64::from_bits(x.to_bits().max(1) - 1)] {
                check(y);
                check(-y);
            }
        }
    }

    #[test]
    fn random_doubles_read_as_display_writes_them() {
        // Every bit pattern is equally likely (all exponents), then values of the size a run
        // records (uniform in ±1000 and rounded decimals such as 0.01 steps).
        let mut state = 0x9e37_79b9_7f4a_7c15_u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        for _ in 0..1_000_000 {
            check(f64::from_bits(next()));
            let u = (next() >> 11) as f64 / (1u64 << 53) as f64;
            check(2000.0 * u - 1000.0);
            check((next() % 3_000_000) as f64 * 0.01);
            // Few significant bits (an odd m of 1 to 53 bits times 2^e): the exact expansions
            // are short, where ties live, on both sides of the bound of `may_be_a_tie`.
            let bits = 1 + next() % 53;
            let m = (next() >> (64 - bits)) | 1;
            let e = (next() % 140) as i32 - 80;
            check(m as f64 * 2f64.powi(e));
        }
    }
}
