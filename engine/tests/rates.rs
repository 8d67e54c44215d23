//! The engine's rate formulas against numbers for all 48 forms: angular velocity from a central difference of the symbolic matrix, the inverse round trip, and alpha from a difference of w.

use rotseq_engine::Derivation;
use rotseq_engine::rates::Inverse;
use rotseq_engine::sequence::Rotating;
use rotseq_engine::symbolic::{Env, Factor, Mat3, Poly};

type M = [[f64; 3]; 3];

fn mul(a: &M, b: &M) -> M {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}

fn tr(a: &M) -> M {
    std::array::from_fn(|i| std::array::from_fn(|j| a[j][i]))
}

/// A path: angles a0 + rates t + accels t^2 / 2.
fn env_at(a0: [f64; 3], rates: [f64; 3], accels: [f64; 3], t: f64) -> Env {
    let mut e = Env::angles(std::array::from_fn(|i| {
        a0[i] + rates[i] * t + 0.5 * accels[i] * t * t
    }));
    e.rates = std::array::from_fn(|i| rates[i] + accels[i] * t);
    e.accels = accels;
    e
}

fn eval3(p: &[Poly; 3], env: &Env) -> [f64; 3] {
    std::array::from_fn(|i| p[i].eval(env))
}

fn inverse_eval(inv: &Inverse, lock: &Factor, env: &Env) -> [f64; 3] {
    let l = Poly::factor(lock.clone()).eval(env);
    std::array::from_fn(|i| inv.whole[i].eval(env) + inv.over[i].eval(env) / l)
}

fn rng(seed: &mut u64) -> f64 {
    *seed = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    ((*seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
}

#[test]
fn rates_match_the_matrix_for_all_48_forms() {
    let mut seed = 7u64;
    for d in Derivation::all().unwrap() {
        let r = &d.rates;
        for _ in 0..20 {
            let a0 = [
                rng(&mut seed) * 3.0,
                rng(&mut seed) * 1.2 + 1.6,
                rng(&mut seed) * 3.0,
            ];
            let rates = [rng(&mut seed), rng(&mut seed), rng(&mut seed)].map(|x| 2.0 * x);
            let accels = [rng(&mut seed), rng(&mut seed), rng(&mut seed)].map(|x| 3.0 * x);
            let h = 1e-5;
            let at = |t| env_at(a0, rates, accels, t);
            let m: &Mat3 = &d.matrix;
            let (mp, m0, mm) = (m.eval(&at(h)), m.eval(&at(0.0)), m.eval(&at(-h)));
            let dm: M =
                std::array::from_fn(|i| std::array::from_fn(|j| (mp[i][j] - mm[i][j]) / (2.0 * h)));
            let (sm, sf) = match d.form.rotating() {
                Rotating::Frame => (mul(&m0, &tr(&dm)), mul(&tr(&dm), &m0)),
                Rotating::Vector => (mul(&tr(&m0), &dm), mul(&dm, &tr(&m0))),
            };
            let skew = |s: &M| [s[2][1], s[0][2], s[1][0]];
            let e0 = at(0.0);
            let (wm, wf) = (eval3(&r.omega_moving, &e0), eval3(&r.omega_fixed, &e0));
            for k in 0..3 {
                assert!(
                    (wm[k] - skew(&sm)[k]).abs() < 1e-8,
                    "{} {:?} w_m",
                    d.sequence,
                    d.form
                );
                assert!(
                    (wf[k] - skew(&sf)[k]).abs() < 1e-8,
                    "{} {:?} w_f",
                    d.sequence,
                    d.form
                );
            }
            // Round trip through both inverses.
            let mut env = e0;
            env.omega_moving = wm;
            env.omega_fixed = wf;
            let back_m = inverse_eval(&r.from_moving, &r.lock_factor, &env);
            let back_f = inverse_eval(&r.from_fixed, &r.lock_factor, &env);
            for k in 0..3 {
                assert!(
                    (back_m[k] - rates[k]).abs() < 1e-9,
                    "{} {:?}",
                    d.sequence,
                    d.form
                );
                assert!(
                    (back_f[k] - rates[k]).abs() < 1e-9,
                    "{} {:?}",
                    d.sequence,
                    d.form
                );
            }
            // alpha against a central difference of w along the path.
            let (am, af) = (eval3(&r.alpha_moving, &e0), eval3(&r.alpha_fixed, &e0));
            let wmp = eval3(&r.omega_moving, &at(h));
            let wmm = eval3(&r.omega_moving, &at(-h));
            let wfp = eval3(&r.omega_fixed, &at(h));
            let wfm = eval3(&r.omega_fixed, &at(-h));
            for k in 0..3 {
                assert!((am[k] - (wmp[k] - wmm[k]) / (2.0 * h)).abs() < 1e-7);
                assert!((af[k] - (wfp[k] - wfm[k]) / (2.0 * h)).abs() < 1e-7);
            }
        }
    }
}

/// det E is the lock factor the decomposition found (cos a2 for Cardan,
/// sin a2 for Euler), so the rates are singular exactly at gimbal lock.
#[test]
fn singular_factor_is_the_lock_factor() {
    use rotseq_engine::MiddleTrig;
    use rotseq_engine::symbolic::Angle;
    for d in Derivation::all().unwrap() {
        let want = match d.middle_trig {
            MiddleTrig::SineLike => Factor::cos(Angle::A2),
            MiddleTrig::CosineLike => Factor::sin(Angle::A2),
        };
        assert_eq!(d.rates.lock_factor, want);
        for l in &d.locks {
            let env = Env::angles([0.3, l.at.radians(), -0.2]);
            assert!(Poly::factor(want.clone()).eval(&env).abs() < 1e-15);
        }
    }
}
