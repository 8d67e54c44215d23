//! End-to-end tests of `rotseq decompose --continuous` over smooth
//! trajectories in all 48 forms, file arguments and `-` for stdin, and no
//! `-0` in the output.

use rotseq::{Angles, Form, SequenceKind};
use std::f64::consts::{FRAC_PI_2, PI};

mod common;

use common::{form_flags, run, stderr, stdout};

/// The matrices of a trajectory as decompose's input lines.
fn input(k: SequenceKind, f: Form, traj: &[[f64; 3]]) -> String {
    let mut s = String::new();
    for a in traj {
        let m = k.compose_rows(f, Angles::from(*a));
        let v: Vec<String> = m.as_flattened().iter().map(|x| format!("{x}")).collect();
        s.push_str(&v.join(","));
        s.push('\n');
    }
    s
}

/// Parses `a1,a2,a3,LOCK` lines.
fn parsed(out: &str) -> Vec<([f64; 3], String)> {
    out.lines()
        .map(|line| {
            let f: Vec<&str> = line.split(',').collect();
            assert_eq!(f.len(), 4, "{line}");
            (
                [0, 1, 2].map(|i| f[i].parse::<f64>().unwrap()),
                f[3].to_string(),
            )
        })
        .collect()
}

/// `rotseq decompose SEQ --continuous` on the trajectory's matrices: each
/// line within 1e-6 rad of the trajectory, at a locked line within one
/// frame's change. The trajectories start in the canonical ranges.
fn assert_follows(k: SequenceKind, f: Form, traj: &[[f64; 3]]) -> usize {
    let seq = k.to_string();
    let mut args = vec!["decompose", seq.as_str(), "--continuous"];
    args.extend(form_flags(f));
    let o = run(&args, input(k, f, traj).as_bytes());
    assert!(o.status.success(), "{}", stderr(&o));
    let out = parsed(&stdout(&o));
    assert_eq!(out.len(), traj.len());
    let mut locked = 0;
    for (i, ((got, lock), want)) in out.iter().zip(traj).enumerate() {
        let tol = if lock == "none" {
            1e-6
        } else {
            locked += 1;
            (0..3)
                .map(|j| (traj[i][j] - traj[i - 1][j]).abs())
                .fold(0.0, f64::max)
                + 1e-6
        };
        for j in 0..3 {
            assert!(
                (got[j] - want[j]).abs() <= tol,
                "{k} {f} line {}: {got:?} {lock}, want {want:?}",
                i + 1
            );
        }
    }
    locked
}

#[test]
fn continuous_follows_smooth_trajectories_in_all_48_forms() {
    for k in SequenceKind::ALL {
        for f in Form::ALL {
            let (mid, singular) = if k.is_euler() {
                (1.0, [0.0, PI])
            } else {
                (0.3, [FRAC_PI_2, -FRAC_PI_2])
            };
            // Through +-pi: a1 up past pi, a3 down past -pi.
            let pm: Vec<[f64; 3]> = (0..120)
                .map(|i| {
                    let t = f64::from(i);
                    [2.8 + 0.01 * t, mid, -2.9 - 0.008 * t]
                })
                .collect();
            assert_eq!(assert_follows(k, f, &pm), 0, "{k} {f}");
            for s in singular {
                let inward = if s > 0.0 { -1.0 } else { 1.0 };
                // Through the range limit, between frames.
                let limit: Vec<[f64; 3]> = (0..100)
                    .map(|i| {
                        let t = f64::from(i) - 49.5;
                        [0.4 + 0.01 * t, s - inward * 0.007 * t, -0.6 + 0.012 * t]
                    })
                    .collect();
                assert_eq!(assert_follows(k, f, &limit), 0, "{k} {f} limit {s}");
                // Through an exact lock frame (line 51).
                let lock: Vec<[f64; 3]> = (0..100)
                    .map(|i| {
                        let t = f64::from(i) - 50.0;
                        let a2 = if i == 50 { s } else { s - inward * 0.007 * t };
                        [0.4 + 0.01 * t, a2, -0.6 + 0.012 * t]
                    })
                    .collect();
                assert_eq!(assert_follows(k, f, &lock), 1, "{k} {f} lock {s}");
            }
        }
    }
}

#[test]
fn without_continuous_the_angles_stay_canonical() {
    let traj = [[3.1, 0.2, 0.0], [3.2, 0.2, 0.0]];
    let o = run(
        &["decompose", "ZXY"],
        input(SequenceKind::Zxy, Form::FrameIntrinsic, &traj).as_bytes(),
    );
    let out = parsed(&stdout(&o));
    assert!((out[1].0[0] - (3.2 - 2.0 * PI)).abs() < 1e-12);
}

#[test]
fn files_and_dash_for_stdin() {
    let dir = std::env::temp_dir().join(format!("rotseq-trials-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let k = SequenceKind::Zxy;
    let f = Form::FrameIntrinsic;
    let a = dir.join("a.txt");
    let b = dir.join("b.txt");
    std::fs::write(&a, input(k, f, &[[3.0, 0.1, 0.2], [3.1, 0.1, 0.2]])).unwrap();
    std::fs::write(&b, input(k, f, &[[3.3, 0.1, 0.2]])).unwrap();
    let (a, b) = (a.to_str().unwrap(), b.to_str().unwrap());

    // A file argument; `-` reads stdin between two files; continuity runs
    // across them as one stream.
    let stdin = input(k, f, &[[3.2, 0.1, 0.2]]);
    let o = run(
        &["decompose", "ZXY", "--continuous", a, "-", b],
        stdin.as_bytes(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let out = parsed(&stdout(&o));
    let a1: Vec<f64> = out.iter().map(|l| l.0[0]).collect();
    for (got, want) in a1.iter().zip([3.0, 3.1, 3.2, 3.3]) {
        assert!((got - want).abs() < 1e-12, "{a1:?}");
    }

    // compose takes files too.
    let angles = dir.join("angles.txt");
    std::fs::write(&angles, "0 0 0\n").unwrap();
    let o = run(&["compose", "XYZ", angles.to_str().unwrap()], b"");
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(stdout(&o), "1,0,0,0,1,0,0,0,1\n");

    // A missing file: one line, status 1, no output even from the files
    // before it.
    let missing = dir.join("missing.txt");
    let o = run(&["decompose", "ZXY", a, missing.to_str().unwrap()], b"");
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(stdout(&o), "");
    let err = stderr(&o);
    assert!(
        err.starts_with("error: opening ") && err.lines().count() == 1,
        "{err}"
    );

    // Errors name the file.
    let bad = dir.join("bad.txt");
    std::fs::write(&bad, "1 0 0 0 1 0 0 0 1\n1 2\n").unwrap();
    let bad = bad.to_str().unwrap();
    let o = run(&["decompose", "ZXY", bad], b"");
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(
        stderr(&o),
        format!("error: {bad}: line 2: found 2 fields, expected 9\n")
    );
    let o = run(&["decompose", "ZXY", "-", "-"], b"");
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("more than once"));
    let o = run(&["decompose", "ZXY", dir.to_str().unwrap()], b"");
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("is a directory"), "{}", stderr(&o));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn no_negative_zero_in_the_output() {
    for k in SequenceKind::ALL {
        for f in Form::ALL {
            let seq = k.to_string();
            let mut args = vec!["decompose", seq.as_str()];
            args.extend(form_flags(f));
            let o = run(&args, b"1 0 0 0 1 0 0 0 1\n-1 0 0 0 -1 0 0 0 1\n");
            assert!(!stdout(&o).contains("-0,"), "{k} {f}: {}", stdout(&o));
            let mut args = vec!["compose", seq.as_str()];
            args.extend(form_flags(f));
            let o = run(&args, b"0 0 0\n-0 -0 -0\n0 3.141592653589793 0\n");
            let text = stdout(&o);
            assert!(
                !text.split([',', '\n']).any(|v| v == "-0"),
                "{k} {f}: {text}"
            );
        }
    }
}
