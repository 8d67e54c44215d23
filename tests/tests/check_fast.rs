//! The fast accepting test of `check_rotation` (for f64 on x86-64 the SSE2
//! cross-product test, stricter than the ordered checks) against an
//! independent, ordered implementation of the contract: it must never
//! accept what the contract refuses, and `check_rotation` must answer
//! exactly as the ordered checks do, error and all, for every input.

use rotseq::{Angles, Real, SequenceKind, check_rotation};
use rotseq_tests::{Rng, ordered_check};

/// The fast test never accepts what the contract refuses, and the checked
/// answer is the ordered one (as text: NaN is not == itself).
fn agree(m: &[[f64; 3]; 3], tolerance: f64) -> bool {
    let want = ordered_check(m, tolerance);
    let fast = <f64 as Real>::rotation_accepted(m, tolerance);
    assert!(
        !fast || want.is_ok(),
        "fast test accepted {m:?} at tolerance {tolerance:e}: {want:?}"
    );
    let got = check_rotation(m, tolerance);
    assert_eq!(
        format!("{got:?}"),
        format!("{want:?}"),
        "{m:?} at {tolerance:e}"
    );
    let m32 = m.map(|r| r.map(|x| x as f32));
    let fast32 = <f32 as Real>::rotation_accepted(&m32, tolerance as f32);
    assert!(!fast32 || check_rotation(&m32, tolerance as f32).is_ok());
    fast
}

const TOLERANCES: [f64; 9] = [
    1e-6,
    0.0,
    f64::INFINITY,
    f64::NAN,
    -1.0,
    1e-15,
    1.0 / 17_592_186_044_416.0,
    0.0625,
    0.5,
];

fn rotation(rng: &mut Rng) -> [[f64; 3]; 3] {
    let k = SequenceKind::ALL[(rng.next_u64() % 12) as usize];
    let a = [
        rng.range(-3.2, 3.2),
        rng.range(-3.2, 3.2),
        rng.range(-3.2, 3.2),
    ];
    k.compose_rows(rotseq::Form::VectorIntrinsic, Angles::new(a[0], a[1], a[2]))
}

#[test]
fn rotations_take_the_fast_path() {
    // Else the tests below would only exercise the ordered path.
    let mut rng = Rng(11);
    for _ in 0..1000 {
        let m = rotation(&mut rng);
        assert!(agree(&m, 1e-6), "{m:?}");
        assert!(agree(&m, 1e-12), "{m:?}");
    }
}

#[test]
fn non_finite_entries_in_every_place() {
    let mut rng = Rng(12);
    let r = rotation(&mut rng);
    for bad in [f64::NAN, -f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for i in 0..9 {
            let mut m = r;
            m[i / 3][i % 3] = bad;
            for t in TOLERANCES {
                assert!(!agree(&m, t));
            }
            // Two at once, the other one later in the order.
            m[2][2] = f64::INFINITY;
            assert!(!agree(&m, f64::INFINITY));
        }
    }
}

#[test]
fn reflections_and_negative_zero_determinants() {
    let mut rng = Rng(13);
    for _ in 0..200 {
        let r = rotation(&mut rng);
        for flip in 0..3 {
            let mut m = r;
            m[flip] = m[flip].map(|x| -x);
            for t in TOLERANCES {
                assert!(!agree(&m, t));
            }
        }
        assert!(!agree(&r.map(|row| row.map(|x| -x)), f64::INFINITY));
    }
    // Determinant -0.0 and +0.0: not reflections; the deviation decides.
    let z = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 0.0]];
    let mut nz = z;
    nz[2][2] = -0.0;
    for m in [z, nz] {
        for t in TOLERANCES {
            agree(&m, t);
        }
    }
}

#[test]
fn deviations_either_side_of_the_tolerance() {
    // One row scaled, rows sheared, one entry moved, each by an amount
    // such that the deviation lands just below, at, or just above t.
    let mut rng = Rng(14);
    for _ in 0..300 {
        let r = rotation(&mut rng);
        for t in [1e-6, 1e-9, 0.01, 0.0625, 1.0 / 17_592_186_044_416.0] {
            for f in [0.01, 0.124, 0.126, 0.3, 0.49, 0.51, 0.99, 1.0, 1.01, 2.0] {
                let row = (rng.next_u64() % 3) as usize;
                let s = (1.0 + f * t).sqrt();
                let mut scaled = r;
                scaled[row] = scaled[row].map(|x| x * s);
                agree(&scaled, t);
                let mut shear = r;
                let other = (row + 1) % 3;
                for j in 0..3 {
                    shear[row][j] += f * t * r[other][j];
                }
                agree(&shear, t);
                let mut moved = r;
                moved[row][(rng.next_u64() % 3) as usize] += rng.range(-1.0, 1.0) * f * t;
                agree(&moved, t);
                // The third row as the cross product of the first two
                // plus a deviation: what the fast test bounds.
                let mut third = r;
                for x in &mut third[2] {
                    *x += rng.range(-1.0, 1.0) * f * t;
                }
                agree(&third, t);
            }
        }
    }
}

#[test]
fn accepted_near_the_tolerance_means_accepted() {
    // Random matrices near rotations, deviation of the order of t, many
    // times: everything the fast test accepts the contract accepts.
    let mut rng = Rng(15);
    let mut fast = 0;
    for _ in 0..20_000 {
        let r = rotation(&mut rng);
        let t = [1e-6, 1e-3, 0.0625, 1e-13][(rng.next_u64() % 4) as usize];
        let size = t * rng.range(0.0, 0.6);
        let m = r.map(|row| row.map(|x| x + rng.range(-size, size)));
        fast += usize::from(agree(&m, t));
    }
    assert!(fast > 1000, "{fast}");
}

#[test]
fn huge_entries_and_odd_tolerances() {
    let big = [1e154, 1e155, 1e200, f64::MAX, 1e-200, 5e-324];
    let mut rng = Rng(16);
    let r = rotation(&mut rng);
    for b in big {
        for i in 0..9 {
            let mut m = r;
            m[i / 3][i % 3] = b;
            for t in TOLERANCES {
                agree(&m, t);
            }
            agree(&[[b; 3]; 3], f64::INFINITY);
        }
        // A huge rotation-shaped matrix: squares overflow.
        let m = r.map(|row| row.map(|x| x * b));
        for t in TOLERANCES {
            agree(&m, t);
        }
    }
    for m in [
        [[0.0; 3]; 3],
        [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
    ] {
        for t in TOLERANCES {
            agree(&m, t);
        }
    }
}
