//! Tests of the whole derivation against independent statements.
//!
//! Eq. 1.9 typed in by hand, the identities of docs/CONVENTIONS.md, and
//! evaluation of every derived formula at many random angles, singular ones
//! included.

use rotseq_engine::symbolic::{Angle, Arg, Env, Factor, Mat3, Poly, pass};
use rotseq_engine::{Derivation, Family, Form, MiddleTrig, Sequence};
use std::f64::consts::{FRAC_PI_2, PI};

/// A small deterministic generator (xorshift64*), so tests need no crate.
struct Rng(u64);

impl Rng {
    fn new(seed: u64) -> Rng {
        Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }
    /// Uniform in [0, 1).
    fn unit(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let x = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D);
        (x >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
}

fn s(a: Angle) -> Poly {
    Poly::sin(a)
}
fn c(a: Angle) -> Poly {
    Poly::cos(a)
}
const P: Angle = Angle::A1; // phi
const T: Angle = Angle::A2; // theta
const S: Angle = Angle::A3; // psi

fn prod(fs: &[Poly]) -> Poly {
    fs.iter().fold(Poly::constant(1), |acc, f| acc.mul(f))
}

/// Eq. 1.9 of the reference notes (docs/CONVENTIONS.md), typed in term by term.
fn eq_1_9() -> Mat3 {
    let rows = [
        [
            prod(&[c(T), c(S)]),
            prod(&[s(P), s(T), c(S)]).add(&prod(&[c(P), s(S)])),
            prod(&[c(P), s(T), c(S)]).neg().add(&prod(&[s(P), s(S)])),
        ],
        [
            prod(&[c(T), s(S)]).neg(),
            prod(&[s(P), s(T), s(S)]).neg().add(&prod(&[c(P), c(S)])),
            prod(&[c(P), s(T), s(S)]).add(&prod(&[s(P), c(S)])),
        ],
        [s(T), prod(&[s(P), c(T)]).neg(), prod(&[c(P), c(T)])],
    ];
    Mat3 { rows }.map(pass::simplify)
}

fn xyz() -> Sequence {
    Sequence::parse("XYZ").unwrap()
}

#[test]
fn frame_intrinsic_xyz_is_eq_1_9_term_by_term() {
    let m = Form::FrameIntrinsic.matrix(xyz());
    let want = eq_1_9();
    for i in 0..3 {
        for j in 0..3 {
            assert_eq!(m.rows[i][j], want.rows[i][j], "t{}{}", i + 1, j + 1);
        }
    }
}

#[test]
fn reduced_matrix_at_half_pi_is_the_notes() {
    let d = Derivation::new(xyz(), Form::FrameIntrinsic).unwrap();
    let lock = &d.locks[0];
    assert_eq!(lock.at.text(), "pi/2");
    let sum = Arg::angle(P).combine(&Arg::angle(S), 1).0;
    let sp = Poly::factor(Factor::Sin(sum.clone()));
    let cp = Poly::factor(Factor::Cos(sum.clone()));
    let z = Poly::zero();
    let want = Mat3 {
        rows: [
            [z.clone(), sp.clone(), cp.neg()],
            [z.clone(), cp.clone(), sp.clone()],
            [Poly::constant(1), z.clone(), z],
        ],
    };
    assert_eq!(lock.reduced, want);
    assert_eq!(lock.combination, sum);
    // The notes' arcsin(t12) loses the quadrant; the engine reads a
    // sine and a cosine entry instead.
    assert_eq!((lock.sin.row, lock.sin.col, lock.sin.sign), (0, 1, 1));
    assert_eq!((lock.cos.row, lock.cos.col, lock.cos.sign), (1, 1, 1));
}

#[test]
fn frame_is_vector_transposed_for_all_twelve() {
    for seq in Sequence::all() {
        assert_eq!(
            Form::FrameIntrinsic.matrix(seq),
            Form::VectorIntrinsic.matrix(seq).transpose(),
            "{seq} intrinsic"
        );
        assert_eq!(
            Form::FrameExtrinsic.matrix(seq),
            Form::VectorExtrinsic.matrix(seq).transpose(),
            "{seq} extrinsic"
        );
    }
}

/// Renames the angles a1 <-> a3 in a polynomial.
fn swap_outer(p: &Poly) -> Poly {
    let map = |f: &Factor| -> Poly {
        let swap = |a: &Arg| -> Angle {
            match a.single() {
                Some(Angle::A1) => S,
                Some(Angle::A3) => P,
                Some(x) => x,
                None => panic!("only single angles in a composed matrix"),
            }
        };
        match f {
            Factor::Sin(a) => Poly::sin(swap(a)),
            Factor::Cos(a) => Poly::cos(swap(a)),
            Factor::Entry(r, c) => Poly::entry(usize::from(*r), usize::from(*c)),
            Factor::Sym(_) => panic!("no rate symbols in a composed matrix"),
        }
    };
    let mut out = Poly::zero();
    for t in &p.terms {
        let mut m = Poly::constant(t.coef);
        for (f, k) in t.mono.powers() {
            for _ in 0..k {
                m = m.mul(&map(f));
            }
        }
        out = out.add(&m);
    }
    pass::simplify(&out)
}

#[test]
fn extrinsic_is_reversed_intrinsic_for_all_twelve() {
    for seq in Sequence::all() {
        let [a, b, c] = seq.axes();
        let rev = Sequence::new([c, b, a]).unwrap();
        for (ext, int) in [
            (Form::FrameExtrinsic, Form::FrameIntrinsic),
            (Form::VectorExtrinsic, Form::VectorIntrinsic),
        ] {
            let want = int.matrix(rev).map(swap_outer);
            assert_eq!(ext.matrix(seq), want, "{seq} {}", ext.label());
        }
    }
}

#[test]
fn every_matrix_is_orthonormal_symbolically() {
    for seq in Sequence::all() {
        for form in Form::ALL {
            let m = form.matrix(seq);
            assert_eq!(
                m.mul(&m.transpose()),
                Mat3::identity(),
                "{seq} {}",
                form.label()
            );
        }
    }
}

#[test]
fn engine_finds_the_family_from_the_matrix() {
    for d in Derivation::all().unwrap() {
        let want = match d.sequence.family() {
            Family::Cardan => MiddleTrig::SineLike,
            Family::Euler => MiddleTrig::CosineLike,
        };
        assert_eq!(d.middle_trig, want, "{}", d.sequence);
    }
}

fn max_diff(a: &[[f64; 3]; 3], b: &[[f64; 3]; 3]) -> f64 {
    let mut m = 0.0f64;
    for i in 0..3 {
        for j in 0..3 {
            m = m.max((a[i][j] - b[i][j]).abs());
        }
    }
    m
}

fn compose(d: &Derivation, a: [f64; 3]) -> [[f64; 3]; 3] {
    d.matrix.eval(&Env::angles(a))
}

fn wrap(x: f64) -> f64 {
    let y = (x + PI).rem_euclid(2.0 * PI) - PI;
    if y <= -PI { y + 2.0 * PI } else { y }
}

fn angle_close(a: f64, b: f64, tol: f64) -> bool {
    wrap(a - b).abs() < tol
}

#[test]
fn symbolic_matrix_evaluates_like_the_numeric_product() {
    let mut rng = Rng::new(1);
    for d in Derivation::all().unwrap() {
        for _ in 0..50 {
            let a = [rng.range(-PI, PI), rng.range(-PI, PI), rng.range(-PI, PI)];
            let env = Env::angles(a);
            let f = d.form.factors(d.sequence).map(|e| e.matrix().eval(&env));
            let mut p = [[0.0; 3]; 3];
            for i in 0..3 {
                for j in 0..3 {
                    for k in 0..3 {
                        for l in 0..3 {
                            p[i][j] += f[0][i][k] * f[1][k][l] * f[2][l][j];
                        }
                    }
                }
            }
            assert!(max_diff(&p, &compose(&d, a)) < 1e-14);
        }
    }
}

#[test]
fn inverse_recovers_random_angles_and_rebuilds_the_matrix() {
    let mut rng = Rng::new(2);
    for d in Derivation::all().unwrap() {
        let (lo, hi) = match d.middle_trig {
            MiddleTrig::SineLike => (-FRAC_PI_2, FRAC_PI_2),
            MiddleTrig::CosineLike => (0.0, PI),
        };
        for _ in 0..200 {
            let a = [rng.range(-PI, PI), rng.range(lo, hi), rng.range(-PI, PI)];
            let m = compose(&d, a);
            let (b, h) = d.decompose(&m, 1e-300);
            assert!(h > 0.0);
            for k in 0..3 {
                assert!(
                    angle_close(a[k], b[k], 1e-9),
                    "{} {}: {a:?} -> {b:?}",
                    d.sequence,
                    d.form.label()
                );
            }
            assert!(max_diff(&m, &compose(&d, b)) < 8.0 * f64::EPSILON);
        }
    }
}

#[test]
fn inverse_rebuilds_near_and_at_lock() {
    let mut rng = Rng::new(3);
    for d in Derivation::all().unwrap() {
        for lock in &d.locks {
            for k in 0..400 {
                // Offsets from 1e-16 to 1e-2 rad, on either side, and zero.
                let off = if k % 20 == 0 {
                    0.0
                } else {
                    10f64.powf(rng.range(-16.0, -2.0))
                };
                let side = if k % 2 == 0 { 1.0 } else { -1.0 };
                let a2 = lock.at.radians() + side * off;
                let a = [rng.range(-PI, PI), a2, rng.range(-PI, PI)];
                let m = compose(&d, a);
                for threshold in [0.0, 2.0 * f64::EPSILON] {
                    let (b, _) = d.decompose(&m, threshold);
                    let err = max_diff(&m, &compose(&d, b));
                    assert!(
                        err < 8.0 * f64::EPSILON,
                        "{} {} err {err:e} at {a:?}",
                        d.sequence,
                        d.form.label()
                    );
                }
            }
        }
    }
}

#[test]
fn lock_formula_gives_the_combination_and_policy_agrees() {
    let mut rng = Rng::new(4);
    for d in Derivation::all().unwrap() {
        for lock in &d.locks {
            for _ in 0..100 {
                let a = [rng.range(-PI, PI), lock.at.radians(), rng.range(-PI, PI)];
                let m = compose(&d, a);
                // The reduced matrix equals the full one at the singular angle.
                let r = lock.reduced.eval(&Env::angles(a));
                assert!(max_diff(&m, &r) < 1e-15);
                let comb = lock.sin.eval(&m).atan2(lock.cos.eval(&m));
                let want = a[0] + f64::from(lock.combination_sign()) * a[2];
                assert!(
                    angle_close(comb, want, 1e-12),
                    "{} {}",
                    d.sequence,
                    d.form.label()
                );
                // The policy: a3 = 0 and a1 the combination.
                let (b, h) = d.decompose(&m, 2.0 * f64::EPSILON);
                assert!(h < 1e-15);
                assert_eq!(b[2], 0.0);
                assert!(angle_close(b[0], comb, 1e-12));
            }
        }
    }
}

#[test]
fn pairs_are_scaled_sines_and_cosines() {
    let mut rng = Rng::new(5);
    for d in Derivation::all().unwrap() {
        let a = [rng.range(-PI, PI), 0.4, rng.range(-PI, PI)];
        let m = compose(&d, a);
        let f2 = match d.middle_trig {
            MiddleTrig::SineLike => a[1].cos(),
            MiddleTrig::CosineLike => a[1].sin(),
        };
        for (pair, x) in [(d.a3_pair, a[2]), (d.a1_pair, a[0])] {
            assert!((pair[0].eval(&m) - f2 * x.sin()).abs() < 1e-15);
            assert!((pair[1].eval(&m) - f2 * x.cos()).abs() < 1e-15);
        }
    }
}
