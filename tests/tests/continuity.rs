//! Continuous decomposition over smooth trajectories, all 12 sequences x 4
//! forms: through +-pi, through the middle angle's range limit and through
//! an exact-lock frame the angles come back as the trajectory itself; and
//! they still rebuild every input within the accuracy guarantee.

use rotseq::continuity::{Continuous, make_continuous};
use rotseq::{Decomposition, Form, SequenceKind, batch};
use rotseq_tests::plain::{self, max_diff};
use rotseq_tests::{Rng, all_forms, axis_indices, singular_middles};
use std::f64::consts::PI;

const EPS: f64 = f64::EPSILON;

/// The matrices of a trajectory, built by the plain product of elementary
/// rotations (independent of the generated compose).
fn matrices(k: SequenceKind, f: Form, traj: &[[f64; 3]]) -> Vec<plain::M3> {
    traj.iter()
        .map(|a| plain::compose(axis_indices(k), f, *a))
        .collect()
}

/// Continuous decomposition of `ms` through the stream type, checked equal
/// to the batch form, and every frame checked to rebuild its input.
fn continuous(k: SequenceKind, f: Form, ms: &[plain::M3]) -> Vec<Decomposition<f64>> {
    let mut stream = Continuous::new();
    let streamed: Vec<_> = ms
        .iter()
        .map(|m| stream.next(k.decompose(f, m).unwrap()))
        .collect();
    let mut batched = batch::buffer(ms.len());
    k.decompose_batch_continuous(f, ms, &mut batched).unwrap();
    let mut scalar: Vec<_> = ms.iter().map(|m| k.decompose(f, m).unwrap()).collect();
    make_continuous(&mut scalar);
    assert_eq!(scalar, streamed, "{k} {f}");
    for (i, (s, b)) in streamed.iter().zip(&batched).enumerate() {
        // The batch atan2 differs from libm by a few ulp.
        let diff = (0..3)
            .map(|j| (s.angles.to_array()[j] - b.angles.to_array()[j]).abs())
            .fold(0.0, f64::max);
        assert!(diff < 1e-12, "{k} {f} frame {i}: batch {b:?}, stream {s:?}");
        assert_eq!(s.lock.is_locked(), b.lock.is_locked());
    }
    for (m, d) in ms.iter().zip(&streamed) {
        let back = plain::compose(axis_indices(k), f, d.angles.to_array());
        let dev = rotseq::check::orthonormality_deviation(m) / EPS;
        let err = max_diff(m, &back) / EPS;
        // The guarantee of the canonical angles, unchanged (measured worst
        // over this file: 3.75 eps beyond the input's deviation, at angles
        // past one turn; 2.25 eps within (-pi, pi]).
        assert!(err <= 4.0 + dev, "{k} {f}: rebuilt to {err} eps: {d:?}");
    }
    streamed
}

/// Largest change of any angle between neighbouring frames at `i`.
fn step_at(traj: &[[f64; 3]], i: usize) -> f64 {
    (0..3)
        .map(|j| (traj[i][j] - traj[i - 1][j]).abs())
        .fold(0.0, f64::max)
}

/// Asserts the output is the trajectory: within 1e-6 rad, and at a locked
/// frame within one frame's change (the matrix does not fix a3 there).
/// A trajectory that starts outside the canonical ranges is first mapped
/// onto the solution set and turns the canonical first frame is in.
fn assert_follows(k: SequenceKind, f: Form, what: &str, traj: &[[f64; 3]]) -> usize {
    let out = continuous(k, f, &matrices(k, f, traj));
    let traj = &as_started(k, traj, out[0].angles.to_array());
    let mut locked = 0;
    for (i, (d, want)) in out.iter().zip(traj).enumerate() {
        let got = d.angles.to_array();
        let tol = if d.lock.is_locked() {
            locked += 1;
            step_at(traj, i) + 1e-6
        } else {
            1e-6
        };
        for j in 0..3 {
            assert!(
                (got[j] - want[j]).abs() <= tol,
                "{k} {f} {what}: frame {i} angle a{}: got {got:?}, want {want:?}",
                j + 1
            );
        }
    }
    locked
}

/// `traj` in the solution set and turns of `first` (the canonical angles of
/// its first frame): the other set (Cardan (a1 + pi, pi - a2, a3 + pi),
/// Euler (a1 + pi, -a2, a3 + pi)) when that matches, then the whole turns.
fn as_started(k: SequenceKind, traj: &[[f64; 3]], first: [f64; 3]) -> Vec<[f64; 3]> {
    let other = |a: [f64; 3]| {
        let a2 = if k.is_euler() { -a[1] } else { PI - a[1] };
        [a[0] + PI, a2, a[2] + PI]
    };
    let turns = |a: [f64; 3]| [0, 1, 2].map(|j| ((first[j] - a[j]) / (2.0 * PI)).round());
    let off = |a: [f64; 3], t: [f64; 3]| {
        (0..3)
            .map(|j| (a[j] + 2.0 * PI * t[j] - first[j]).abs())
            .fold(0.0, f64::max)
    };
    let t0 = turns(traj[0]);
    let o0 = other(traj[0]);
    let t1 = turns(o0);
    let map: Box<dyn Fn([f64; 3]) -> [f64; 3]> = if off(traj[0], t0) < 1e-6 {
        Box::new(move |a| [0, 1, 2].map(|j| a[j] + 2.0 * PI * t0[j]))
    } else {
        assert!(off(o0, t1) < 1e-6, "{k}: {first:?} is not {:?}", traj[0]);
        Box::new(move |a| {
            let o = other(a);
            [0, 1, 2].map(|j| o[j] + 2.0 * PI * t1[j])
        })
    };
    traj.iter().map(|a| map(*a)).collect()
}

/// `n + 1` frames from `from` to `to`, linearly.
fn line(from: [f64; 3], to: [f64; 3], n: usize) -> Vec<[f64; 3]> {
    (0..=n)
        .map(|i| {
            let t = i as f64 / n as f64;
            [0, 1, 2].map(|j| from[j] + t * (to[j] - from[j]))
        })
        .collect()
}

#[test]
fn through_plus_minus_pi() {
    for (k, f) in all_forms() {
        let mid = if k.is_euler() { 1.1 } else { 0.4 };
        // a1 rises through pi, a3 falls through -pi: two and a half turns
        // of a1 in all, so the 2 pi shifts reach past one turn.
        let traj = line([2.9, mid, -2.8], [2.9 + 5.0 * PI, mid + 0.2, -4.0], 400);
        assert_eq!(assert_follows(k, f, "+-pi", &traj), 0);
    }
}

#[test]
fn through_the_range_limit() {
    for (k, f) in all_forms() {
        // The middle angle passes its range limit (Cardan pi/2, Euler 0 and
        // pi) between frames, where the other solution set takes over.
        let [s1, s2] = singular_middles(k);
        let lows = if k.is_euler() {
            vec![(s1 + 0.7, s1 - 0.613), (s2 - 0.7, s2 + 0.613)]
        } else {
            vec![(s1 - 0.7, s1 + 0.613), (s2 + 0.7, s2 - 0.613)]
        };
        for (from, to) in lows {
            let traj = line([0.3, from, -0.5], [1.4, to, 0.9], 250);
            assert_eq!(assert_follows(k, f, "limit", &traj), 0, "{k} {f}");
            // And back again.
            let back: Vec<_> = traj.iter().rev().copied().collect();
            assert_eq!(assert_follows(k, f, "limit back", &back), 0, "{k} {f}");
        }
    }
}

#[test]
fn through_an_exact_lock_frame() {
    for (k, f) in all_forms() {
        for s in singular_middles(k) {
            // Frame 100 sits exactly on the singular value; the outer angles
            // keep moving through it.
            let dir = if s > 0.0 { -1.0 } else { 1.0 };
            let traj: Vec<[f64; 3]> = (0..=200)
                .map(|i| {
                    let t = i as f64 - 100.0;
                    let a2 = if i == 100 { s } else { s + dir * 0.004 * t };
                    [0.2 + 0.01 * t, a2, -0.4 + 0.013 * t]
                })
                .collect();
            let locked = assert_follows(k, f, "lock", &traj);
            assert_eq!(locked, 1, "{k} {f} at {s}: one locked frame");
            // Touching lock and turning back.
            let bounce: Vec<[f64; 3]> = (0..=200)
                .map(|i| {
                    let t = i as f64 - 100.0;
                    let a2 = if i == 100 {
                        s
                    } else {
                        s - dir * 0.004 * t.abs()
                    };
                    [0.2 + 0.01 * t, a2, -0.4 + 0.013 * t]
                })
                .collect();
            assert_eq!(assert_follows(k, f, "bounce", &bounce), 1, "{k} {f}");
        }
    }
}

#[test]
fn random_smooth_trajectories_come_back() {
    let mut rng = Rng(11);
    for (k, f) in all_forms() {
        let [lo, hi] = if k.is_euler() {
            [0.3, PI - 0.3]
        } else {
            [-1.2, 1.2]
        };
        for _ in 0..5 {
            // Start inside the canonical ranges (the first output frame is
            // canonical), then slow sines of up to two radians on each
            // angle: every later frame wanders out of the ranges.
            let start = [
                rng.range(-3.0, 3.0),
                rng.range(lo, hi),
                rng.range(-3.0, 3.0),
            ];
            let c: Vec<[f64; 2]> = (0..3)
                .map(|_| [rng.range(0.5, 2.0), rng.range(1.0, 3.0)])
                .collect();
            let traj: Vec<[f64; 3]> = (0..400)
                .map(|i| {
                    let t = i as f64 / 400.0;
                    [0, 1, 2].map(|j| start[j] + c[j][0] * (2.0 * PI * c[j][1] * t).sin())
                })
                .collect();
            assert_follows(k, f, "random", &traj);
        }
    }
}
