//! Distance in units in the last place: the one definition that the
//! crate's unit tests, rotseq-tests (re-exported there) and the fuzz
//! targets measure accuracy with. Not public API (hidden, may change).

/// Distance in units in the last place, through the ordered integer
/// images of the floats (so 0.0 and -0.0 are 0 apart, and the count is
/// exact across binades and signs).
pub fn ulps64(a: f64, b: f64) -> u64 {
    let key = |x: f64| {
        let i = x.to_bits() as i64;
        if i < 0 { i64::MIN - i } else { i }
    };
    key(a).abs_diff(key(b))
}

/// [`ulps64`] in single precision.
pub fn ulps32(a: f32, b: f32) -> u32 {
    let key = |x: f32| {
        let i = x.to_bits() as i32;
        if i < 0 { i32::MIN - i } else { i }
    };
    key(a).abs_diff(key(b))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn neighbours_signs_and_zeros() {
        // Independent of the key: adjacent bit patterns of one sign are 1
        // apart; across zero the count is the sum of both sides' steps
        // from +-0, and the two zeros are 0 apart.
        let x = 1.5f64;
        assert_eq!(ulps64(x, f64::from_bits(x.to_bits() + 3)), 3);
        assert_eq!(ulps64(0.0, -0.0), 0);
        let tiny = f64::from_bits(1);
        assert_eq!(ulps64(tiny, -tiny), 2);
        assert_eq!(ulps64(-tiny, 2.0 * tiny), 3);
        assert_eq!(ulps32(1.0, f32::from_bits(1.0f32.to_bits() - 1)), 1);
        assert_eq!(ulps32(-0.0, f32::from_bits(2)), 2);
        assert_eq!(
            ulps32(f32::MIN_POSITIVE, -f32::MIN_POSITIVE),
            2 * f32::MIN_POSITIVE.to_bits()
        );
    }
}
