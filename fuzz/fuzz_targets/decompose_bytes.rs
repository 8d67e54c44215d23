//! Fuzzes decomposition on arbitrary bytes read as nine f64 and nine f32
//! (every bit pattern: NaN payloads, infinities, subnormals, huge values):
//! nothing panics; for finite input the unchecked path gives finite
//! angles in range; the checked path answers Ok exactly as the unchecked
//! one or with a typed error, and Ok only for what passes the check. The
//! batch path gives finite angles too, with the scalar path's lock state.
#![no_main]

use libfuzzer_sys::fuzz_target;
use rotseq::batch::{self, BatchReal};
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
        assert_eq!(d.lock.is_locked(), u.lock.is_locked(), "{m:?}: {d:?} vs {u:?}");
        if finite {
            assert!(d.angles.to_array().iter().all(|a| a.is_finite()), "{m:?} -> batch {d:?}");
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

fuzz_target!(|data: &[u8]| {
    let Some((&selector, rest)) = data.split_first() else {
        return;
    };
    let kind = SequenceKind::ALL[usize::from(selector % 12)];
    let form = Form::ALL[usize::from(selector / 12 % 4)];
    if let Some(m) = floats::<f64, 8>(rest, f64::from_le_bytes) {
        one(&m, kind, form);
    }
    if let Some(m) = floats::<f32, 4>(rest, f32::from_le_bytes) {
        one(&m, kind, form);
    }
});
