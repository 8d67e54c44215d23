//! Fuzzes decomposition on arbitrary bytes read as nine f64 and nine f32
//! (every bit pattern: NaN payloads, infinities, subnormals, huge values):
//! nothing panics; for finite input the unchecked path gives finite
//! angles in range; the checked path answers Ok exactly as the unchecked
//! one or with a typed error, and Ok only for what passes the check. The
//! batch path gives finite angles too, with the scalar path's lock state.
//! The scalar decomposition runs on the polynomial atan2
//! ([`Real::atan2_poly`]); each pair of entries is also fed to it directly
//! and held to its bound against libm (f64: 2 ulp; f32: 1 ulp of the
//! rounded f64 value), NaN exactly where libm gives NaN, and the pair
//! kernel ([`Real::atan2_poly_pair`], a3 and a1 together) to the single
//! calls, bit for bit.
#![no_main]

use libfuzzer_sys::fuzz_target;
use rotseq::batch::{self, BatchReal};
use rotseq::ulps::{ulps32, ulps64};
use rotseq::{Form, Real, SequenceKind, check_rotation};

fn floats<T: Copy, const W: usize>(data: &[u8], from: fn([u8; W]) -> T) -> Option<[[T; 3]; 3]> {
    if data.len() < 9 * W {
        return None;
    }
    let v: [T; 9] = core::array::from_fn(|i| from(data[i * W..(i + 1) * W].try_into().unwrap()));
    Some([[v[0], v[1], v[2]], [v[3], v[4], v[5]], [v[6], v[7], v[8]]])
}

fn one<T: BatchReal>(m: &[[T; 3]; 3], kind: SequenceKind, form: Form) {
    let u = kind.decompose_unchecked(form, m);
    let finite = m.iter().flatten().all(|x| x.is_finite());
    // The batch path (SIMD lanes where the CPU has them: 9 copies fill
    // whole blocks and a tail) keeps the same promise and the same lock
    // decision.
    let ms = [*m; 9];
    let mut out = batch::buffer::<T>(ms.len());
    kind.decompose_batch(form, &ms, &mut out).unwrap();
    for d in &out {
        assert_eq!(
            d.lock.is_locked(),
            u.lock.is_locked(),
            "{m:?}: {d:?} vs {u:?}"
        );
        if finite {
            assert!(
                d.angles.to_array().iter().all(|a| a.is_finite()),
                "{m:?} -> batch {d:?}"
            );
        }
    }
    if finite {
        let [a1, a2, a3] = u.angles.to_array();
        assert!([a1, a2, a3].iter().all(|a| a.is_finite()), "{m:?} -> {u:?}");
        let pi = T::PI;
        assert!(
            a1 > -pi && a1 <= pi && a3 > -pi && a3 <= pi,
            "{m:?} -> {u:?}"
        );
        if kind.is_euler() {
            assert!(a2 >= T::ZERO && a2 <= pi, "{m:?} -> {u:?}");
        } else {
            let half = pi / T::from_f64(2.0);
            assert!(a2 >= -half && a2 <= half, "{m:?} -> {u:?}");
        }
        assert!(u.singularity_distance >= T::ZERO, "{m:?} -> {u:?}");
    }
    match kind.decompose(form, m) {
        Ok(d) => {
            assert!(finite);
            assert!(check_rotation(m, T::DEFAULT_TOLERANCE).is_ok());
            assert_eq!(d, u);
        }
        Err(e) => assert!(!e.to_string().is_empty()),
    }
}

fn atan2_bounds(m64: Option<[[f64; 3]; 3]>, m32: Option<[[f32; 3]; 3]>) {
    // The pair kernel (a3 and a1 of a decomposition) on consecutive pairs
    // of entries equals the single calls bit for bit, NaN where they are.
    let same64 = |a: f64, b: f64| a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan());
    let same32 = |a: f32, b: f32| a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan());
    if let Some(m) = m64 {
        let e: Vec<f64> = m.iter().flatten().copied().collect();
        for w in e.windows(4) {
            let got = f64::atan2_poly_pair([w[0], w[2]], [w[1], w[3]]);
            let want = [w[0].atan2_poly(w[1]), w[2].atan2_poly(w[3])];
            assert!(
                same64(got[0], want[0]) && same64(got[1], want[1]),
                "{w:?}: {got:?}"
            );
        }
    }
    if let Some(m) = m32 {
        let e: Vec<f32> = m.iter().flatten().copied().collect();
        for w in e.windows(4) {
            let got = f32::atan2_poly_pair([w[0], w[2]], [w[1], w[3]]);
            let want = [w[0].atan2_poly(w[1]), w[2].atan2_poly(w[3])];
            assert!(
                same32(got[0], want[0]) && same32(got[1], want[1]),
                "{w:?}: {got:?}"
            );
        }
    }
    if let Some(m) = m64 {
        for (y, x) in m.iter().flatten().zip(m.iter().flatten().skip(1)) {
            let (got, want) = (y.atan2_poly(*x), y.atan2(*x));
            assert_eq!(got.is_nan(), want.is_nan(), "({y:e}, {x:e})");
            if !want.is_nan() {
                assert!(
                    ulps64(got, want) <= 2,
                    "({y:e}, {x:e}): {got:e} vs libm {want:e}"
                );
            }
        }
    }
    if let Some(m) = m32 {
        for (y, x) in m.iter().flatten().zip(m.iter().flatten().skip(1)) {
            let got = y.atan2_poly(*x);
            let want = f64::from(*y).atan2(f64::from(*x)) as f32;
            assert_eq!(got.is_nan(), want.is_nan(), "f32 ({y:e}, {x:e})");
            if !want.is_nan() {
                assert!(
                    ulps32(got, want) <= 1,
                    "f32 ({y:e}, {x:e}): {got:e} vs {want:e}"
                );
            }
        }
    }
}

fuzz_target!(|data: &[u8]| {
    let Some((&selector, rest)) = data.split_first() else {
        return;
    };
    let kind = SequenceKind::ALL[usize::from(selector % 12)];
    let form = Form::ALL[usize::from(selector / 12 % 4)];
    let m64 = floats::<f64, 8>(rest, f64::from_le_bytes);
    let m32 = floats::<f32, 4>(rest, f32::from_le_bytes);
    atan2_bounds(m64, m32);
    if let Some(m) = m64 {
        one(&m, kind, form);
    }
    if let Some(m) = m32 {
        one(&m, kind, form);
    }
});
