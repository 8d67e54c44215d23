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
//! input's deviation from orthonormality).

mod common;

use rotseq::{Angles, Form, Lock, Real, SequenceKind};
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

fn is_euler(k: SequenceKind) -> bool {
    let a = k.axes();
    a[0] == a[2]
}

/// The inputs of one form: random rotations, multiples of rotations,
/// matrices with a NaN or infinite entry, rotations near lock with entry
/// noise, and exact-lock rotations (the a3 pair exactly zero).
fn inputs(k: SequenceKind, f: Form, rng: &mut Rng) -> Vec<M> {
    use std::f64::consts::PI;
    let mut v = Vec::new();
    let compose = |a: [f64; 3]| k.compose_rows(f, Angles::new(a[0], a[1], a[2]));
    for _ in 0..200 {
        let a2 = if is_euler(k) {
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
            let a2 = if is_euler(k) { 1.0 } else { 0.5 };
            let m = compose([rng.unit() * PI, a2 + rng.unit() * 0.5, rng.unit() * PI]);
            v.push(m.map(|r| r.map(|x| x * scale)));
        }
    }
    // Non-finite entries, one position at a time: the lock test is
    // written so that NaN takes the locked path, in Rust and in C alike.
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for pos in 0..9 {
            let mut m = compose([rng.unit() * PI, 0.5, rng.unit() * PI]);
            m[pos / 3][pos % 3] = bad;
            v.push(m);
        }
    }
    let locks: [f64; 2] = if is_euler(k) {
        [0.0, PI]
    } else {
        [PI / 2.0, -PI / 2.0]
    };
    for at in locks {
        for e in 1..=16 {
            let offset = 10f64.powi(-e) * if at > 0.0 { -1.0 } else { 1.0 };
            let mut m = compose([rng.unit() * PI, at + offset, rng.unit() * PI]);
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
         typedef void (*com_f)(const float *, float (*)[3]);\n",
    );
    for (ty, suffix, op) in [
        ("dec_d", "", "decompose"),
        ("com_d", "", "compose"),
        ("dec_f", "_f", "decompose"),
        ("com_f", "_f", "compose"),
    ] {
        writeln!(s, "static const {ty} T_{ty}[] = {{").unwrap();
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
        if (op == 'd') {
            double m[3][3], a[3];
            for (i = 0; i < 3; i++) for (j = 0; j < 3; j++) if (scanf("%lf", &m[i][j]) != 1) return 2;
            i = T_dec_d[k]((const double (*)[3])m, a);
            printf("%d %.17g %.17g %.17g\n", i, a[0], a[1], a[2]);
        } else if (op == 'f') {
            float m[3][3], a[3];
            for (i = 0; i < 3; i++) for (j = 0; j < 3; j++) if (scanf("%f", &m[i][j]) != 1) return 2;
            i = T_dec_f[k]((const float (*)[3])m, a);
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

#[test]
fn emitted_c_matches_the_rust_functions() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("emit_c");
    std::fs::create_dir_all(&dir).unwrap();
    let out = common::run(&["emit", "c"], b"");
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
    for exe in [&c, &cpp] {
        let w64 = compare::<f64>(exe, &cases, &all, 'd', 'c');
        let w32 = compare::<f32>(exe, &cases, &all, 'f', 'g');
        // Every class is present: some inputs lock, most do not.
        for w in [&w64, &w32] {
            assert!(w.locked > 0 && w.locked < w.n, "{w:?}");
        }
        eprintln!(
            "{}: f64 {w64:?}\n{}: f32 {w32:?}",
            exe.display(),
            exe.display()
        );
    }
}
