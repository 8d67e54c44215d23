//! The input classes of the report, built from the conventions'
//! elementary rotations ([`crate::matrices`]), not from rotseq's generated
//! compose, so a mistake there cannot hide itself.

use crate::matrices::{self, compose_sc};
use crate::rng::Rng;
use crate::{Case, M3, Prec};
use core::f64::consts::PI;

/// `m` rounded entry by entry to `T`.
pub fn round<T: Prec>(m: &M3<f64>) -> M3<T> {
    matrices::map(m, |&x| <T as rotseq::Real>::from_f64(x))
}

/// `m` as f64 (exact).
pub fn widen<T: Prec>(m: &M3<T>) -> M3<f64> {
    matrices::map(m, |&x| x.to_f64())
}

/// A uniformly random rotation, computed in f64 and rounded to `T` (so
/// orthonormal to about one `T` epsilon).
pub fn uniform<T: Prec>(rng: &mut Rng) -> M3<T> {
    round(&matrices::random_rotation(rng))
}

/// An outer angle, uniform in (-pi, pi).
fn outer(rng: &mut Rng) -> f64 {
    rng.range(-PI, PI)
}

/// (sin, cos) of a middle angle at distance `d` from one of the two
/// singular values (chosen by `first`): Cardan pi/2 or -pi/2, Euler 0 or
/// pi. Exact (`d` = 0) when asked.
fn middle_sc(euler: bool, first: bool, d: f64) -> (f64, f64) {
    let (sd, cd) = d.sin_cos();
    let sign = if first { 1.0 } else { -1.0 };
    if euler {
        (sd, sign * cd)
    } else {
        (sign * cd, sd)
    }
}

/// A rotation `d` radians from gimbal lock with rounding noise in every
/// entry: T composed in f64 and rounded to `T`, then M = A (A^T T)
/// computed in `T` with A a random rotation. The noise is what measured
/// data has: the entries that vanish at lock are no longer exact
/// multiples of one cosine.
pub fn near_lock<T: Prec>(case: Case, rng: &mut Rng, d: f64) -> M3<T> {
    let first = rng.coin();
    let mid = middle_sc(case.kind.is_euler(), first, d);
    let (a1, a3) = (outer(rng), outer(rng));
    let t: M3<T> = round(&compose_sc(
        case.kind,
        case.form,
        [a1.sin_cos(), mid, a3.sin_cos()],
    ));
    let a: M3<T> = uniform(rng);
    matrices::mul(&a, &matrices::mul(&matrices::transpose(&a), &t))
}

/// A rotation exactly at gimbal lock: the middle rotation has sine and
/// cosine exactly (+-1, 0) or (0, +-1), the outer ones are computed in
/// `T`, and the product is taken in `T`, so the four entries that vanish at
/// lock are exact zeros.
pub fn exact_lock<T: Prec>(case: Case, rng: &mut Rng) -> M3<T> {
    let first = rng.coin();
    let (s, c) = middle_sc(case.kind.is_euler(), first, 0.0);
    let sc = |x: f64| -> (T, T) { rotseq::Real::sin_cos(<T as rotseq::Real>::from_f64(x)) };
    compose_sc(
        case.kind,
        case.form,
        [
            sc(outer(rng)),
            (
                <T as rotseq::Real>::from_f64(s),
                <T as rotseq::Real>::from_f64(c),
            ),
            sc(outer(rng)),
        ],
    )
}

/// A uniformly random rotation plus `p` times a matrix of entries uniform
/// in [-1, 1] (in f64, then rounded to `T`), and the rotation nearest to
/// the rounded matrix (polar factor, rotseq::nearest_rotation in f64).
pub fn non_orthonormal<T: Prec>(rng: &mut Rng, p: f64) -> (M3<T>, M3<f64>) {
    let r = matrices::random_rotation(rng);
    let mut noisy = r;
    for x in noisy.iter_mut().flatten() {
        *x += p * rng.range(-1.0, 1.0);
    }
    let m: M3<T> = round(&noisy);
    let w = widen(&m);
    let q = rotseq::nearest_rotation(&nalgebra::Matrix3::from_fn(|i, j| w[i][j]))
        .expect("a small perturbation of a rotation has full rank");
    let q = core::array::from_fn(|i| core::array::from_fn(|j| q.matrix()[(i, j)]));
    (m, q)
}

/// Smallest distance from gimbal lock of the forward-error class, rad.
pub const FORWARD_MARGIN: f64 = 0.1;

/// Angles inside rotseq's ranges and at least [`FORWARD_MARGIN`] from
/// lock, rounded to `T` (the reference takes them as exact).
pub fn forward_angles<T: Prec>(case: Case, rng: &mut Rng) -> [T; 3] {
    let m = FORWARD_MARGIN;
    let a2 = if case.kind.is_euler() {
        rng.range(m, PI - m)
    } else {
        rng.range(-PI / 2.0 + m, PI / 2.0 - m)
    };
    [outer(rng), a2, outer(rng)].map(<T as rotseq::Real>::from_f64)
}

/// The other angle triple of the same rotation (Cardan: a1 + pi,
/// pi - a2, a3 + pi; Euler: a1 + pi, -a2, a3 + pi): a library with other
/// ranges may return it, and the forward error takes the nearer one.
pub fn twin(euler: bool, a: [f64; 3]) -> [f64; 3] {
    let a2 = if euler { -a[1] } else { PI - a[1] };
    [a[0] + PI, a2, a[2] + PI]
}

/// `x` wrapped into [-pi, pi]. Small differences are returned as they
/// are: `(x + pi) mod 2 pi - pi` would round away everything below the
/// ulp of pi, which is the size of the errors measured.
pub fn wrap(x: f64) -> f64 {
    let mut y = x;
    while y > PI {
        y -= 2.0 * PI;
    }
    while y < -PI {
        y += 2.0 * PI;
    }
    y
}
