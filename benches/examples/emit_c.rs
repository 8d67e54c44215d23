//! The emitted C header's decompose against the Rust scalar path, on the same matrices and the same machine.
//!
//! `cargo run --release -p rotseq-benches --example emit_c`: writes the
//! header (`rotseq_engine::emit::c`, what `rotseq emit c` prints) and a C
//! timing loop into a temporary folder, compiles it with gcc at `-O2` and at
//! `-O3 -march=native`, feeds it the benchmarks' 4096 random rotations
//! (`rotations(4096, 7)`, the criterion bench's inputs) as raw f64, and
//! times the same loop in Rust (`decompose_rows_unchecked`, summing the
//! angles as `decompose/<SEQ>/rotseq_scalar` does). Each figure is the best
//! of 200 passes, in ns per matrix; the ratio is C over Rust.

use rotseq::{FormSpec, FrameIntrinsic, Sequence, VectorIntrinsic};
use rotseq_engine::emit::{Plan, c};
use std::hint::black_box;
use std::io::Write;
use std::process::Command;
use std::time::Instant;

const PASSES: usize = 200;

/// The forms timed: the criterion bench's vector intrinsic ZXY and ZYZ,
/// and the default form of XYZ.
const TIMED: [(&str, rotseq::Form); 3] = [
    ("ZXY", rotseq::Form::VectorIntrinsic),
    ("ZYZ", rotseq::Form::VectorIntrinsic),
    ("XYZ", rotseq::Form::FrameIntrinsic),
];

fn engine_form(f: rotseq::Form) -> rotseq_engine::Form {
    rotseq_engine::Form::ALL[f.index()]
}

/// Best of [`PASSES`] of the criterion bench's scalar loop, ns per matrix:
/// the type path, so the generated function inlines into the loop as the
/// C one does.
fn rust_ns<S: Sequence, F: FormSpec>(form: F, ms: &[[[f64; 3]; 3]]) -> f64 {
    let mut best = f64::INFINITY;
    for _ in 0..PASSES {
        let t = Instant::now();
        let mut acc = 0.0;
        for m in black_box(ms) {
            let d = S::decompose_rows_unchecked(form, m);
            acc += d.angles.a1 + d.angles.a2 + d.angles.a3;
        }
        black_box(acc);
        best = best.min(t.elapsed().as_secs_f64());
    }
    best * 1e9 / ms.len() as f64
}

fn c_source(stems: &[String]) -> String {
    let mut s = String::from(
        "#define _POSIX_C_SOURCE 199309L\n#include <stdio.h>\n#include <stdlib.h>\n#include <time.h>\n#include \"rotseq.h\"\n\
         static double now(void) { struct timespec t; clock_gettime(CLOCK_MONOTONIC, &t); return t.tv_sec + 1e-9 * t.tv_nsec; }\n\
         /* One timing loop per function, each with a direct call the compiler inlines. */\n\
         #define TIME(F) do { double best = 1e30; volatile double sink = 0; \\\n\
         \x20   for (p = 0; p < PASSES; p++) { double t = now(), acc = 0, a[3]; \\\n\
         \x20       for (i = 0; i < n; i++) { F((const double (*)[3])ms[i], a); acc += a[0] + a[1] + a[2]; } \\\n\
         \x20       t = now() - t; sink = acc; if (t < best) best = t; } \\\n\
         \x20   (void)sink; printf(\"%.3f\\n\", best * 1e9 / (double)n); } while (0)\n",
    );
    s.push_str(&format!("#define PASSES {PASSES}\n"));
    let calls: String = stems
        .iter()
        .map(|st| format!("    TIME(rotseq_{st}_decompose);\n"))
        .collect();
    s.push_str(&format!(
        "int main(int argc, char **argv)\n{{\n\
         \x20   size_t n, i; int p; double (*ms)[3][3]; FILE *f = fopen(argv[1], \"rb\");\n\
         \x20   (void)argc; fseek(f, 0, SEEK_END); n = (size_t)ftell(f) / sizeof(double[3][3]); rewind(f);\n\
         \x20   ms = malloc(n * sizeof *ms); if (fread(ms, sizeof *ms, n, f) != n) return 1; fclose(f);\n\
         {calls}    return 0;\n}}\n"
    ));
    s
}

fn main() {
    let ms = rotseq_benches::rotations(4096, 7);
    let dir = std::env::temp_dir().join(format!("rotseq-emit-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temporary folder");
    let plans: Vec<Plan> = TIMED
        .iter()
        .map(|&(s, f)| {
            let seq = rotseq_engine::Sequence::parse(s).expect("a sequence");
            Plan::new(&rotseq_engine::Derivation::new(seq, engine_form(f)).expect("derives"))
                .expect("plans")
        })
        .collect();
    let stems: Vec<String> = plans.iter().map(|p| p.stem.clone()).collect();
    std::fs::write(
        dir.join("rotseq.h"),
        c::header(&plans, env!("CARGO_PKG_VERSION")),
    )
    .unwrap();
    std::fs::write(dir.join("bench.c"), c_source(&stems)).unwrap();
    let mut raw = std::fs::File::create(dir.join("ms.bin")).unwrap();
    for m in &ms {
        for x in m.iter().flatten() {
            raw.write_all(&x.to_ne_bytes()).unwrap();
        }
    }
    drop(raw);
    let mut c_ns: Vec<(String, Vec<f64>)> = Vec::new();
    for flags in [vec!["-O2"], vec!["-O3", "-march=native"]] {
        let exe = dir.join("bench");
        let st = Command::new("gcc")
            .args(["-std=c99", "-Wall", "-Wextra", "-pedantic", "-Werror"])
            .args(&flags)
            .arg("-o")
            .arg(&exe)
            .arg(dir.join("bench.c"))
            .arg("-lm")
            .status()
            .expect("gcc");
        assert!(st.success(), "gcc failed");
        let out = Command::new(&exe)
            .arg(dir.join("ms.bin"))
            .output()
            .expect("run the C bench");
        assert!(out.status.success());
        let v = String::from_utf8(out.stdout)
            .unwrap()
            .lines()
            .map(|l| l.parse().unwrap())
            .collect();
        c_ns.push((format!("gcc {}", flags.join(" ")), v));
    }
    // In TIMED's order.
    let rust = [
        rust_ns::<rotseq::Zxy, _>(VectorIntrinsic, &ms),
        rust_ns::<rotseq::Zyz, _>(VectorIntrinsic, &ms),
        rust_ns::<rotseq::Xyz, _>(FrameIntrinsic, &ms),
    ];
    println!(
        "| form | Rust scalar (ns/matrix) | {} | {} |",
        c_ns[0].0, c_ns[1].0
    );
    println!("|---|---|---|---|");
    for (i, (s, f)) in TIMED.iter().enumerate() {
        println!(
            "| {s} {} | {:.2} | {:.2} ({:.2}x) | {:.2} ({:.2}x) |",
            f.name(),
            rust[i],
            c_ns[0].1[i],
            c_ns[0].1[i] / rust[i],
            c_ns[1].1[i],
            c_ns[1].1[i] / rust[i]
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
