//! The whole of `rotseq compose` and `rotseq decompose`, byte for byte,
//! against the pipeline the CLI had before its fast paths: fields split at
//! commas and whitespace and read with `str::parse`, the library's
//! compose or checked decompose, every number written with `{}` of
//! `v + 0.0`. The input file is generated (seeded) with every kind of
//! value where the fast parser or formatter could differ: random angles,
//! multiples of pi/2 (gimbal lock), tiny and subnormal values, `-0`,
//! integers in degrees, angles of many turns, mixed separators.

mod common;

use common::run;
use rotseq::continuity::Continuous;
use rotseq::{Angles, Form, Real, SequenceKind};

/// xorshift64: reproducible lines without a dependency.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// An angle from one of the classes above (radians, or degrees when
/// `degrees`).
fn angle(rng: &mut Rng, degrees: bool) -> f64 {
    let turn = if degrees {
        360.0
    } else {
        std::f64::consts::TAU
    };
    match rng.next() % 10 {
        0 => (rng.next() % 9) as f64 * turn / 4.0 - turn,
        1 => [0.0, -0.0, 5e-324, -1e-300, 1e-17, 2.5e-8][(rng.next() % 6) as usize],
        2 if degrees => (rng.next() % 721) as f64 - 360.0,
        3 => (rng.unit() - 0.5) * turn * 1000.0,
        4 => 0.5 * (rng.next() % 16) as f64 - 4.0,
        _ => (rng.unit() - 0.5) * turn,
    }
}

/// The old writer: `{}` of `v + 0.0`, comma-separated.
fn old_record(values: &[f64], label: Option<&str>) -> String {
    let mut line: Vec<String> = values.iter().map(|v| format!("{}", v + 0.0)).collect();
    line.extend(label.map(str::to_string));
    line.join(",") + "\n"
}

/// The old reader: commas, then whitespace, then `str::parse`.
fn old_fields(line: &str) -> Vec<f64> {
    line.split(',')
        .flat_map(str::split_ascii_whitespace)
        .map(|f| f.parse().unwrap())
        .collect()
}

fn flags(form: Form, degrees: bool, continuous: bool) -> Vec<&'static str> {
    let mut f = Vec::new();
    if matches!(form, Form::FrameExtrinsic | Form::VectorExtrinsic) {
        f.push("--extrinsic");
    }
    if matches!(form, Form::VectorIntrinsic | Form::VectorExtrinsic) {
        f.push("--vector");
    }
    if degrees {
        f.push("--degrees");
    }
    if continuous {
        f.push("--continuous");
    }
    f
}

#[test]
fn compose_and_decompose_write_what_the_old_pipeline_wrote() {
    let mut rng = Rng(0x853C_49E6_748F_EA9B);
    let cases = [
        (SequenceKind::Zxy, Form::FrameIntrinsic, false, false),
        (SequenceKind::Xyz, Form::VectorExtrinsic, true, false),
        (SequenceKind::Zyz, Form::FrameExtrinsic, false, true),
        (SequenceKind::Yxy, Form::VectorIntrinsic, true, true),
    ];
    let separators = [" ", ",", ", ", "\t", " , "];
    for (kind, form, degrees, continuous) in cases {
        let mut angles_text = String::new();
        let mut want_matrices = String::new();
        for _ in 0..5_000 {
            let a = [0, 1, 2].map(|_| angle(&mut rng, degrees));
            let sep = separators[(rng.next() % separators.len() as u64) as usize];
            angles_text += &format!("{:?}{sep}{:?}{sep}{:?}\n", a[0], a[1], a[2]);
            let angles = if degrees {
                Angles::from_degrees(a[0], a[1], a[2])
            } else {
                Angles::new(a[0], a[1], a[2])
            };
            want_matrices += &old_record(kind.compose_rows(form, angles).as_flattened(), None);
        }
        let name = kind.name();
        let args = flags(form, degrees, false);
        let c = run(
            &[&["compose", name], &args[..]].concat(),
            angles_text.as_bytes(),
        );
        assert!(c.status.success(), "{}", String::from_utf8_lossy(&c.stderr));
        let matrices = String::from_utf8(c.stdout).unwrap();
        assert!(matrices == want_matrices, "compose {name} {args:?} differs");

        let mut want_angles = String::new();
        let mut stream = continuous.then(Continuous::new);
        for line in matrices.lines() {
            let v = old_fields(line);
            let m = [[v[0], v[1], v[2]], [v[3], v[4], v[5]], [v[6], v[7], v[8]]];
            let mut d = kind
                .decompose_with_tolerance(form, &m, <f64 as Real>::DEFAULT_TOLERANCE)
                .unwrap();
            if let Some(s) = stream.as_mut() {
                d = s.next(d);
            }
            let a = if degrees {
                d.angles.to_degrees()
            } else {
                d.angles.to_array()
            };
            want_angles += &old_record(&a, Some(&d.lock.label()));
        }
        // Both kinds of line are in the file.
        assert!(want_angles.contains(",none\n"));
        assert!(want_angles.contains(":sum\n") || want_angles.contains(":difference\n"));
        let args = flags(form, degrees, continuous);
        let d = run(
            &[&["decompose", name], &args[..]].concat(),
            matrices.as_bytes(),
        );
        assert!(d.status.success(), "{}", String::from_utf8_lossy(&d.stderr));
        let got = String::from_utf8(d.stdout).unwrap();
        assert_eq!(got.lines().count(), want_angles.lines().count());
        for (i, (g, w)) in got.lines().zip(want_angles.lines()).enumerate() {
            assert_eq!(g, w, "decompose {name} {args:?}, line {}", i + 1);
        }
    }
}
