//! The emitted C header against the Rust functions: compiled with gcc and g++, run on the same inputs.
//!
//! `rotseq emit c` writes the full header (all 48 forms) into a temporary
//! folder with a driver that reads matrices and angles on stdin and calls
//! the emitted functions by index; the test compiles it as C99 and as
//! C++11 with warnings as errors, feeds it random, near-lock-with-noise,
//! exact-lock, scaled and non-finite matrices, and compares each answer
//! with `SequenceKind::decompose_rows_unchecked` / `compose_rows` on the
//! same input, in f64 and in f32: the same lock flag, angles within 4 eps,
//! and a recomposition error within the Rust guarantee (4 eps plus the
//! input's deviation from orthonormality). The rate functions likewise
//! against `SequenceKind::angular_velocity` / `angle_rates_from_moving` on
//! random, near-lock, at-lock, overflowing and non-finite inputs: the same
//! outcome (0 / Ok, 1 / Singular, 2 / NonFinite, the rates untouched when
//! not 0) and values within 4 eps relative to the largest component.

mod common;

use rotseq::{Angles, Form, Lock, RatesError, Real, SequenceKind};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;

/// A small deterministic generator (SplitMix64), so a failure reproduces.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [-1, 1).
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
}

type M = [[f64; 3]; 3];

/// The 48 (kind, form) pairs in the driver's index order.
fn cases() -> Vec<(SequenceKind, Form)> {
    SequenceKind::ALL
        .iter()
        .flat_map(|&k| Form::ALL.iter().map(move |&f| (k, f)))
        .collect()
}

fn stem(k: SequenceKind, f: Form) -> String {
    format!("{}_{}", k.name().to_lowercase(), f.name().replace('-', "_"))
}

/// The middle angles at which `k` locks: 0 and pi (Euler), +-pi/2 (Cardan).
fn lock_middles(k: SequenceKind) -> [f64; 2] {
    use std::f64::consts::PI;
    if k.is_euler() {
        [0.0, PI]
    } else {
        [PI / 2.0, -PI / 2.0]
    }
}

/// Middle angles approaching the lock at `at` from inside the range,
/// 1e-1 to 1e-16 away.
fn toward(at: f64) -> impl Iterator<Item = f64> {
    (1..=16).map(move |e| at + 10f64.powi(-e) * if at > 0.0 { -1.0 } else { 1.0 })
}

/// The inputs of one form: random rotations, multiples of rotations,
/// matrices with a NaN or infinite entry, rotations near lock with entry
/// noise, and exact-lock rotations (the a3 pair exactly zero).
fn inputs(k: SequenceKind, f: Form, rng: &mut Rng) -> Vec<M> {
    use std::f64::consts::PI;
    let mut v = Vec::new();
    let compose = |a: [f64; 3]| k.compose_rows(f, Angles::new(a[0], a[1], a[2]));
    for _ in 0..200 {
        let a2 = if k.is_euler() {
            (rng.unit() + 1.0) * PI / 2.0
        } else {
            rng.unit() * PI / 2.0
        };
        v.push(compose([rng.unit() * PI, a2, rng.unit() * PI]));
    }
    // Not rotations: positive multiples, which the unchecked path reads as
    // the rotation itself (the pair scaled by 1/h when h > 1), and tiny
    // ones, which are below the lock threshold.
    for scale in [3.0, 1e-20] {
        for _ in 0..10 {
            let a2 = if k.is_euler() { 1.0 } else { 0.5 };
            let m = compose([rng.unit() * PI, a2 + rng.unit() * 0.5, rng.unit() * PI]);
            v.push(m.map(|r| r.map(|x| x * scale)));
        }
    }
    // Non-finite entries, one position at a time: NaN in each of the 9
    // (NaN angles and the lock flag, the emitters' rule), infinities as
    // Rust answers them.
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for pos in 0..9 {
            let mut m = compose([rng.unit() * PI, 0.5, rng.unit() * PI]);
            m[pos / 3][pos % 3] = bad;
            v.push(m);
        }
    }
    for at in lock_middles(k) {
        for a2 in toward(at) {
            let mut m = compose([rng.unit() * PI, a2, rng.unit() * PI]);
            for row in &mut m {
                for x in row.iter_mut() {
                    *x += rng.unit() * 2.0 * f64::EPSILON;
                }
            }
            v.push(m);
        }
        for _ in 0..10 {
            let mut m = compose([rng.unit() * PI, at, rng.unit() * PI]);
            // cos(pi/2) and sin(pi) are not 0 in f64: zero what is zero in
            // exact arithmetic, so that h is exactly 0.
            for row in &mut m {
                for x in row.iter_mut() {
                    if x.abs() < 1e-15 {
                        *x = 0.0;
                    }
                }
            }
            v.push(m);
        }
    }
    v
}

fn driver(cases: &[(SequenceKind, Form)]) -> String {
    let mut s = String::from(
        "#include <stdio.h>\n#include \"rotseq.h\"\n\
         typedef int (*dec_d)(const double (*)[3], double *);\n\
         typedef void (*com_d)(const double *, double (*)[3]);\n\
         typedef int (*dec_f)(const float (*)[3], float *);\n\
         typedef void (*com_f)(const float *, float (*)[3]);\n\
         typedef void (*vel_d)(const double *, const double *, double *, double *);\n\
         typedef int (*rat_d)(const double *, const double *, double *);\n\
         typedef void (*vel_f)(const float *, const float *, float *, float *);\n\
         typedef int (*rat_f)(const float *, const float *, float *);\n",
    );
    for (ty, suffix, op) in [
        ("dec_d", "", "decompose"),
        ("com_d", "", "compose"),
        ("dec_f", "_f", "decompose"),
        ("com_f", "_f", "compose"),
        ("vel_d", "", "angular_velocity"),
        ("rat_d", "", "angle_rates"),
        ("vel_f", "_f", "angular_velocity"),
        ("rat_f", "_f", "angle_rates"),
        ("dec_d", "", "decompose_checked"),
        ("dec_f", "_f", "decompose_checked"),
    ] {
        let table = if op == "decompose_checked" {
            format!("K_{ty}")
        } else {
            format!("T_{ty}")
        };
        writeln!(s, "static const {ty} {table}[] = {{").unwrap();
        for &(k, f) in cases {
            writeln!(s, "    rotseq_{}_{op}{suffix},", stem(k, f)).unwrap();
        }
        s.push_str("};\n");
    }
    s.push_str(
        r#"int main(void)
{
    char op;
    int k, i, j;
    while (scanf(" %c %d", &op, &k) == 2) {
        if (op == 'd' || op == 'D') {
            double m[3][3], a[3];
            for (i = 0; i < 3; i++) for (j = 0; j < 3; j++) if (scanf("%lf", &m[i][j]) != 1) return 2;
            i = (op == 'd' ? T_dec_d : K_dec_d)[k]((const double (*)[3])m, a);
            printf("%d %.17g %.17g %.17g\n", i, a[0], a[1], a[2]);
        } else if (op == 'f' || op == 'F') {
            float m[3][3], a[3];
            for (i = 0; i < 3; i++) for (j = 0; j < 3; j++) if (scanf("%f", &m[i][j]) != 1) return 2;
            i = (op == 'f' ? T_dec_f : K_dec_f)[k]((const float (*)[3])m, a);
            printf("%d %.9g %.9g %.9g\n", i, (double)a[0], (double)a[1], (double)a[2]);
        } else if (op == 'c') {
            double a[3], m[3][3];
            if (scanf("%lf %lf %lf", &a[0], &a[1], &a[2]) != 3) return 2;
            T_com_d[k](a, m);
            for (i = 0; i < 9; i++) printf(i < 8 ? "%.17g " : "%.17g\n", m[i / 3][i % 3]);
        } else if (op == 'g') {
            float a[3], m[3][3];
            if (scanf("%f %f %f", &a[0], &a[1], &a[2]) != 3) return 2;
            T_com_f[k](a, m);
            for (i = 0; i < 9; i++) printf(i < 8 ? "%.9g " : "%.9g\n", (double)m[i / 3][i % 3]);
        } else if (op == 'v' || op == 'r') {
            /* angles and rates (v) or omega_moving (r); rates start as 7 to show "untouched". */
            double a[3], x[3], wm[3], wf[3], r[3] = {7, 7, 7};
            if (scanf("%lf %lf %lf %lf %lf %lf", &a[0], &a[1], &a[2], &x[0], &x[1], &x[2]) != 6) return 2;
            if (op == 'v') {
                T_vel_d[k](a, x, wm, wf);
                printf("%.17g %.17g %.17g %.17g %.17g %.17g\n", wm[0], wm[1], wm[2], wf[0], wf[1], wf[2]);
            } else {
                i = T_rat_d[k](a, x, r);
                printf("%d %.17g %.17g %.17g\n", i, r[0], r[1], r[2]);
            }
        } else if (op == 'u' || op == 'q') {
            float a[3], x[3], wm[3], wf[3], r[3] = {7, 7, 7};
            if (scanf("%f %f %f %f %f %f", &a[0], &a[1], &a[2], &x[0], &x[1], &x[2]) != 6) return 2;
            if (op == 'u') {
                T_vel_f[k](a, x, wm, wf);
                printf("%.9g %.9g %.9g %.9g %.9g %.9g\n", (double)wm[0], (double)wm[1], (double)wm[2],
                       (double)wf[0], (double)wf[1], (double)wf[2]);
            } else {
                i = T_rat_f[k](a, x, r);
                printf("%d %.9g %.9g %.9g\n", i, (double)r[0], (double)r[1], (double)r[2]);
            }
        } else {
            return 3;
        }
    }
    return 0;
}
"#,
    );
    s
}

fn compile(dir: &Path, compiler: &str, flags: &[&str], src: &str, exe: &str) -> PathBuf {
    let out = dir.join(exe);
    let status = Command::new(compiler)
        .args(flags)
        .arg("-O2")
        .arg("-o")
        .arg(&out)
        .arg(dir.join(src))
        .arg("-lm")
        .output()
        .unwrap_or_else(|e| panic!("running {compiler}: {e}"));
    assert!(
        status.status.success(),
        "{compiler} {flags:?} failed:\n{}",
        String::from_utf8_lossy(&status.stderr)
    );
    out
}

fn run(exe: &Path, input: &str) -> Vec<String> {
    let mut child = Command::new(exe)
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .expect("spawn the driver");
    let mut stdin = child.stdin.take().unwrap();
    let data = input.as_bytes().to_vec();
    let w = std::thread::spawn(move || {
        use std::io::Write;
        stdin.write_all(&data).unwrap();
    });
    let out = child.wait_with_output().expect("driver output");
    w.join().unwrap();
    assert!(out.status.success(), "driver failed: {:?}", out.status);
    String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(String::from)
        .collect()
}

/// The difference of two angles modulo 2 pi, in (-pi, pi].
fn angle_diff(a: f64, b: f64) -> f64 {
    use std::f64::consts::PI;
    let d = (a - b).rem_euclid(2.0 * PI);
    if d > PI { d - 2.0 * PI } else { d }
}

fn max_diff<T: Real>(a: &[[T; 3]; 3], b: &[[T; 3]; 3]) -> f64 {
    let mut w = 0.0f64;
    for i in 0..3 {
        for j in 0..3 {
            w = w.max((a[i][j].to_f64() - b[i][j].to_f64()).abs());
        }
    }
    w
}

/// Worst numbers over all inputs of one precision.
#[derive(Default, Debug)]
struct Worst {
    angle_eps: f64,
    recompose_excess_eps: f64,
    compose_diff_eps: f64,
    locked: usize,
    n: usize,
    non_finite: usize,
    nan: usize,
}

/// Compares the driver's answers in precision T with the Rust functions.
fn compare<T: Real + std::str::FromStr + std::fmt::Debug>(
    exe: &Path,
    cases: &[(SequenceKind, Form)],
    all: &[Vec<M>],
    dop: char,
    cop: char,
) -> Worst
where
    <T as std::str::FromStr>::Err: std::fmt::Debug,
{
    let eps = T::EPSILON.to_f64();
    let conv = |m: &M| m.map(|r| r.map(T::from_f64));
    let mut input = String::new();
    for (i, ms) in all.iter().enumerate() {
        for m in ms {
            write!(input, "{dop} {i}").unwrap();
            for x in conv(m).iter().flatten() {
                write!(input, " {x:?}").unwrap();
            }
            input.push('\n');
        }
        for m in ms {
            // Compose: the Rust angles of this input, through both.
            let d = cases[i].0.decompose_rows_unchecked(cases[i].1, &conv(m));
            let a = d.angles;
            writeln!(input, "{cop} {i} {:?} {:?} {:?}", a.a1, a.a2, a.a3).unwrap();
        }
    }
    let lines = run(exe, &input);
    let mut it = lines.iter();
    let mut w = Worst::default();
    for (i, ms) in all.iter().enumerate() {
        let (k, f) = cases[i];
        let mut rust_angles = Vec::new();
        for m in ms {
            let m = conv(m);
            let line = it.next().expect("one line per matrix");
            let v: Vec<&str> = line.split(' ').collect();
            let c_locked = v[0] == "1";
            let c: Vec<T> = v[1..].iter().map(|x| x.parse::<T>().unwrap()).collect();
            let r = k.decompose_rows_unchecked(f, &m);
            if m.iter().flatten().any(|x| x.to_f64().is_nan()) {
                // The emitters' NaN rule, where Rust's unchecked path reads
                // only the entries its formulas use: NaN angles, locked.
                w.nan += 1;
                assert!(
                    c_locked && c.iter().all(|x| x.to_f64().is_nan()),
                    "{k} {f:?}: NaN input {m:?} gives {line}"
                );
                rust_angles.push(r.angles);
                continue;
            }
            let r_locked = matches!(r.lock, Lock::Locked { .. });
            assert_eq!(c_locked, r_locked, "{k} {f:?}: lock flag differs on {m:?}");
            w.locked += usize::from(c_locked);
            w.n += 1;
            let ra = [r.angles.a1, r.angles.a2, r.angles.a3];
            if m.iter().flatten().any(|x| !x.is_finite()) {
                // No guarantee beyond "no crash" and the same answer: NaN
                // where Rust gives NaN, the same angle elsewhere.
                w.non_finite += 1;
                for j in 0..3 {
                    let (x, y) = (c[j].to_f64(), ra[j].to_f64());
                    assert!(
                        (x.is_nan() && y.is_nan()) || angle_diff(x, y).abs() <= 4.0 * eps,
                        "{k} {f:?}: angle {j} on non-finite {m:?}: C {c:?}, Rust {ra:?}"
                    );
                }
                rust_angles.push(r.angles);
                continue;
            }
            for j in 0..3 {
                let d = angle_diff(c[j].to_f64(), ra[j].to_f64()).abs() / eps;
                w.angle_eps = w.angle_eps.max(d);
                assert!(
                    d <= 4.0,
                    "{k} {f:?}: angle {j} differs by {d} eps on {m:?}: C {c:?}, Rust {ra:?}"
                );
            }
            // The C angles rebuilt by the Rust compose: the guarantee.
            let back = k.compose_rows(f, Angles::new(c[0], c[1], c[2]));
            let dev = rotseq::check::orthonormality_deviation(&m).to_f64();
            let excess = (max_diff(&back, &m) - dev) / eps;
            w.recompose_excess_eps = w.recompose_excess_eps.max(excess);
            assert!(
                excess <= 4.0,
                "{k} {f:?}: recomposition error {excess} eps beyond the input's deviation on {m:?}"
            );
            rust_angles.push(r.angles);
        }
        for a in rust_angles {
            let line = it.next().expect("one line per compose");
            let c: Vec<T> = line.split(' ').map(|x| x.parse::<T>().unwrap()).collect();
            let c: [[T; 3]; 3] = [[c[0], c[1], c[2]], [c[3], c[4], c[5]], [c[6], c[7], c[8]]];
            let r = k.compose_rows(f, a);
            let d = max_diff(&c, &r) / eps;
            w.compose_diff_eps = w.compose_diff_eps.max(d);
            assert!(d <= 4.0, "{k} {f:?}: compose differs by {d} eps at {a:?}");
        }
    }
    assert!(it.next().is_none(), "the driver wrote extra lines");
    w
}

/// The rate inputs of one form: (angles, rates or omega) pairs: random,
/// near lock (the middle angle 1e-1 ... 1e-16 from each singular value),
/// at the singular values as f64 rounds them (where Euler's sin(0) is
/// exactly 0 and the rest are tiny but not 0), huge angular velocities
/// next to lock (dividing overflows), and NaN / infinite components.
fn rate_inputs(k: SequenceKind, rng: &mut Rng) -> Vec<[f64; 6]> {
    use std::f64::consts::PI;
    let mut v = Vec::new();
    let vec3 = |rng: &mut Rng, a2: f64| {
        [
            rng.unit() * PI,
            a2,
            rng.unit() * PI,
            rng.unit() * 3.0,
            rng.unit() * 3.0,
            rng.unit() * 3.0,
        ]
    };
    for _ in 0..100 {
        let a2 = if k.is_euler() {
            (rng.unit() + 1.0) * PI / 2.0
        } else {
            rng.unit() * PI / 2.0
        };
        v.push(vec3(rng, a2));
    }
    for at in lock_middles(k) {
        for a2 in toward(at) {
            v.push(vec3(rng, a2));
        }
        for _ in 0..5 {
            v.push(vec3(rng, at));
        }
        let mut huge = vec3(rng, at);
        huge[3..].iter_mut().for_each(|x| *x *= 1e300);
        v.push(huge);
    }
    for bad in [f64::NAN, f64::INFINITY] {
        for pos in 0..6 {
            let mut x = vec3(rng, 0.5);
            x[pos] = bad;
            v.push(x);
        }
    }
    v
}

/// Worst numbers of the rate functions over all inputs of one precision.
#[derive(Default, Debug)]
struct RateWorst {
    velocity_rel_eps: f64,
    rates_rel_eps: f64,
    singular: usize,
    non_finite: usize,
    n: usize,
}

/// The largest |c - r| / (eps * max(|r|_inf, tiny)) over three components.
fn rel_eps(c: &[f64], r: &[f64], eps: f64) -> f64 {
    let scale = r
        .iter()
        .fold(0.0f64, |m, x| m.max(x.abs()))
        .max(f64::MIN_POSITIVE);
    c.iter()
        .zip(r)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs() / (eps * scale)))
}

/// Compares the driver's rate functions in precision T with the Rust ones.
fn compare_rates<T: Real + std::str::FromStr + std::fmt::Debug>(
    exe: &Path,
    cases: &[(SequenceKind, Form)],
    all: &[Vec<[f64; 6]>],
    vop: char,
    rop: char,
) -> RateWorst
where
    <T as std::str::FromStr>::Err: std::fmt::Debug,
{
    let eps = T::EPSILON.to_f64();
    let conv = |x: &[f64; 6]| x.map(T::from_f64);
    let mut input = String::new();
    for (i, xs) in all.iter().enumerate() {
        for op in [vop, rop] {
            for x in xs {
                write!(input, "{op} {i}").unwrap();
                for y in conv(x) {
                    write!(input, " {y:?}").unwrap();
                }
                input.push('\n');
            }
        }
    }
    let lines = run(exe, &input);
    let mut it = lines.iter();
    let parse = |line: &str| -> Vec<f64> {
        line.split(' ')
            .map(|x| x.parse::<T>().unwrap().to_f64())
            .collect()
    };
    let mut w = RateWorst::default();
    for (i, xs) in all.iter().enumerate() {
        let (k, f) = cases[i];
        for x in xs {
            let x = conv(x);
            let angles = Angles::new(x[0], x[1], x[2]);
            let c = parse(it.next().expect("one line per velocity"));
            let r = k.angular_velocity(f, angles, Angles::new(x[3], x[4], x[5]));
            let r: Vec<f64> = r
                .moving
                .iter()
                .chain(&r.fixed)
                .map(|v| v.to_f64())
                .collect();
            if x.iter().all(|v| v.is_finite()) {
                let d = rel_eps(&c[..3], &r[..3], eps).max(rel_eps(&c[3..], &r[3..], eps));
                w.velocity_rel_eps = w.velocity_rel_eps.max(d);
                assert!(
                    d <= 4.0,
                    "{k} {f:?}: angular velocity differs by {d} eps at {x:?}: C {c:?}, Rust {r:?}"
                );
            }
        }
        for x in xs {
            let x = conv(x);
            let angles = Angles::new(x[0], x[1], x[2]);
            let line = it.next().expect("one line per angle-rate call");
            let (flag, c) = line.split_once(' ').unwrap();
            let c = parse(c);
            w.n += 1;
            match k.angle_rates_from_moving(f, angles, [x[3], x[4], x[5]]) {
                Ok(r) => {
                    assert_eq!(
                        flag, "0",
                        "{k} {f:?}: C flags {flag} where Rust succeeds at {x:?}"
                    );
                    let r = [r.rates.a1, r.rates.a2, r.rates.a3].map(|v| v.to_f64());
                    let d = rel_eps(&c, &r, eps);
                    w.rates_rel_eps = w.rates_rel_eps.max(d);
                    assert!(
                        d <= 4.0,
                        "{k} {f:?}: angle rates differ by {d} eps at {x:?}: C {c:?}, Rust {r:?}"
                    );
                }
                Err(e) => {
                    let want = match e {
                        RatesError::Singular { .. } => {
                            w.singular += 1;
                            "1"
                        }
                        RatesError::NonFinite => {
                            w.non_finite += 1;
                            "2"
                        }
                    };
                    assert_eq!(
                        flag, want,
                        "{k} {f:?}: C flags {flag} where Rust gives {e:?} at {x:?}"
                    );
                    assert_eq!(c, [7.0; 3], "{k} {f:?}: C wrote the rates on {e:?}");
                }
            }
        }
    }
    assert!(it.next().is_none(), "the driver wrote extra lines");
    w
}

/// The inputs of the checked variant: the form's inputs (rotations, at
/// and near lock, multiples, non-finite), their reflections, and rotations
/// with one entry moved by 0.5, 0.999, 1.001 and 2 times the f64 and f32
/// tolerances (either side of the limit).
fn checked_inputs(ms: &[M], rng: &mut Rng) -> Vec<M> {
    let mut v = ms.to_vec();
    v.extend(ms.iter().take(20).map(|m| m.map(|r| r.map(|x| -x))));
    for tol in [1e-6, 1e-4] {
        for factor in [0.5, 0.999, 1.001, 2.0] {
            for (i, &m) in ms.iter().take(4).enumerate() {
                let mut m = m;
                let pos = (rng.next() % 9) as usize;
                m[pos / 3][pos % 3] += factor * tol / 2.0 * if i % 2 == 0 { 1.0 } else { -1.0 };
                v.push(m);
            }
        }
    }
    v
}

/// Counts of the checked comparison.
#[derive(Default, Debug)]
struct Checked {
    n: usize,
    refused: usize,
}

/// decompose_checked against `check_rotation` with rotseq's default
/// tolerance (whose value the header's ROTSEQ_TOLERANCE must be): flag 3
/// and NaN angles exactly where Rust refuses, else decompose's answer.
fn compare_checked<T: Real + std::str::FromStr + std::fmt::Debug>(
    exe: &Path,
    cases: &[(SequenceKind, Form)],
    all: &[Vec<M>],
    op: char,
) -> Checked
where
    <T as std::str::FromStr>::Err: std::fmt::Debug,
{
    let conv = |m: &M| m.map(|r| r.map(T::from_f64));
    let mut input = String::new();
    for (i, ms) in all.iter().enumerate() {
        for m in ms {
            write!(input, "{op} {i}").unwrap();
            for x in conv(m).iter().flatten() {
                write!(input, " {x:?}").unwrap();
            }
            input.push('\n');
        }
    }
    let lines = run(exe, &input);
    let mut it = lines.iter();
    let mut w = Checked::default();
    for (i, ms) in all.iter().enumerate() {
        let (k, f) = cases[i];
        for m in ms {
            let m = conv(m);
            let line = it.next().expect("one line per matrix");
            let v: Vec<&str> = line.split(' ').collect();
            let c: Vec<T> = v[1..].iter().map(|x| x.parse::<T>().unwrap()).collect();
            let ok = rotseq::check::check_rotation(&m, T::DEFAULT_TOLERANCE).is_ok();
            w.n += 1;
            if ok {
                let r = k.decompose_rows_unchecked(f, &m);
                let want = if matches!(r.lock, Lock::Locked { .. }) {
                    "1"
                } else {
                    "0"
                };
                assert_eq!(v[0], want, "{k} {f:?}: checked flag on {m:?}: {line}");
            } else {
                w.refused += 1;
                assert!(
                    v[0] == "3" && c.iter().all(|x| x.to_f64().is_nan()),
                    "{k} {f:?}: not a rotation for Rust, C gives {line} on {m:?}"
                );
            }
        }
    }
    assert!(it.next().is_none(), "the driver wrote extra lines");
    assert!(w.refused > 0 && w.refused < w.n, "{w:?}");
    w
}

#[test]
fn emitted_c_matches_the_rust_functions() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("emit_c");
    std::fs::create_dir_all(&dir).unwrap();
    let out = common::run(&["emit", "c", "--checked"], b"");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    std::fs::write(dir.join("rotseq.h"), &out.stdout).unwrap();
    let cases = cases();
    let src = driver(&cases);
    std::fs::write(dir.join("driver.c"), &src).unwrap();
    std::fs::write(dir.join("driver.cpp"), &src).unwrap();
    let c = compile(
        &dir,
        "gcc",
        &["-std=c99", "-Wall", "-Wextra", "-pedantic", "-Werror"],
        "driver.c",
        "driver_c",
    );
    let cpp = compile(
        &dir,
        "g++",
        &["-std=c++11", "-Wall", "-Wextra", "-Werror"],
        "driver.cpp",
        "driver_cpp",
    );
    let mut rng = Rng(0x5eed_e417);
    let all: Vec<Vec<M>> = cases.iter().map(|&(k, f)| inputs(k, f, &mut rng)).collect();
    let rate_all: Vec<Vec<[f64; 6]>> = cases
        .iter()
        .map(|&(k, _)| rate_inputs(k, &mut rng))
        .collect();
    for exe in [&c, &cpp] {
        let w64 = compare::<f64>(exe, &cases, &all, 'd', 'c');
        let w32 = compare::<f32>(exe, &cases, &all, 'f', 'g');
        // Every class is present: some inputs lock, most do not.
        for w in [&w64, &w32] {
            assert!(w.locked > 0 && w.locked < w.n, "{w:?}");
            assert_eq!(w.nan, 9 * cases.len(), "{w:?}");
        }
        let checked_all: Vec<Vec<M>> = all
            .iter()
            .map(|ms| checked_inputs(ms, &mut Rng(0x0c4e_c4ed)))
            .collect();
        let k64 = compare_checked::<f64>(exe, &cases, &checked_all, 'D');
        let k32 = compare_checked::<f32>(exe, &cases, &checked_all, 'F');
        eprintln!("{}: checked f64 {k64:?}, f32 {k32:?}", exe.display());
        eprintln!(
            "{}: f64 {w64:?}\n{}: f32 {w32:?}",
            exe.display(),
            exe.display()
        );
        let r64 = compare_rates::<f64>(exe, &cases, &rate_all, 'v', 'r');
        let r32 = compare_rates::<f32>(exe, &cases, &rate_all, 'u', 'q');
        // Every outcome is present: singular (Euler's exact sin(0), the
        // overflowing huge velocities), non-finite, and ordinary.
        for r in [&r64, &r32] {
            assert!(
                r.singular > 0 && r.non_finite > 0 && r.singular + r.non_finite < r.n,
                "{r:?}"
            );
        }
        eprintln!(
            "{}: rates f64 {r64:?}\n{}: rates f32 {r32:?}",
            exe.display(),
            exe.display()
        );
    }
}

/// Compiles `src` (which includes the header in `dir`) with gcc and
/// `flags`: the status and stderr.
fn try_compile(dir: &Path, flags: &[&str], src: &str) -> (bool, String) {
    std::fs::write(dir.join("probe.c"), src).unwrap();
    let out = Command::new("gcc")
        .args([
            "-std=c99",
            "-Wall",
            "-Wextra",
            "-pedantic",
            "-Werror",
            "-c",
            "-o",
        ])
        .arg(dir.join("probe.o"))
        .args(flags)
        .arg(dir.join("probe.c"))
        .output()
        .expect("run gcc");
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn header_refuses_fast_math_unless_opted_in() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("emit_c_fast_math");
    std::fs::create_dir_all(&dir).unwrap();
    let out = common::run(&["emit", "c", "--sequences", "ZYX", "--checked"], b"");
    assert!(out.status.success());
    let h = String::from_utf8(out.stdout).unwrap();
    // The checked path's tolerances are rotseq's.
    assert!(h.contains(&format!(
        "#define ROTSEQ_TOLERANCE {:e}\n",
        f64::DEFAULT_TOLERANCE
    )));
    assert!(h.contains(&format!(
        "#define ROTSEQ_TOLERANCE_F {:e}f\n",
        f32::DEFAULT_TOLERANCE
    )));
    std::fs::write(dir.join("rotseq.h"), &h).unwrap();
    let src = "#include \"rotseq.h\"\nint probe(const double m[3][3], double a[3]) { return rotseq_zyx_vector_intrinsic_decompose(m, a); }\n";
    let (ok, err) = try_compile(&dir, &[], src);
    assert!(ok, "{err}");
    for flag in ["-ffast-math", "-ffinite-math-only"] {
        let (ok, err) = try_compile(&dir, &[flag], src);
        assert!(!ok, "{flag} compiled");
        assert!(
            err.contains("#error") && err.contains("define ROTSEQ_ALLOW_FAST_MATH"),
            "{flag}: {err}"
        );
        let (ok, err) = try_compile(&dir, &[flag, "-DROTSEQ_ALLOW_FAST_MATH"], src);
        assert!(ok, "{flag} with the opt-in: {err}");
    }
}
