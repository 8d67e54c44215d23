//! `joint-angles A B ... --output-dir DIR`: good and bad files in one run.
//! Every good file's output is byte for byte what a single run with
//! `--output` writes; a bad file is named on stderr once, leaves nothing in
//! DIR (an old output of the same name is left as it was), and makes the
//! exit status 1; two files with the same stem are refused before anything
//! runs.

mod common;

use common::{data, run_no_stdin, stderr};
use std::fs;
use std::path::{Path, PathBuf};

const HIP: [&str; 7] = [
    "--preset",
    "pig-right-hip",
    "--proximal",
    "PELO,PELA,PELL,PELP",
    "--distal",
    "RFEO,RFEA,RFEL,RFEP",
    "--degrees",
];

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// A CSV trial of 30 frames at 100 Hz: the pelvis on the lab axes, the
/// femur flexed by k degrees about the lab y axis in frame k.
fn flexing_csv() -> String {
    let mut text = String::from("frame,time");
    for l in [
        "PELO", "PELA", "PELL", "PELP", "RFEO", "RFEA", "RFEL", "RFEP",
    ] {
        text.push_str(&format!(",{l}_x,{l}_y,{l}_z"));
    }
    text.push('\n');
    for k in 0..30 {
        let (sn, c) = (k as f64).to_radians().sin_cos();
        text.push_str(&format!("{},{}", k + 1, k as f64 / 100.0));
        text.push_str(",0,0,900,100,0,900,0,100,900,0,0,1000");
        let o = [0.0, -80.0, 500.0];
        // The femur axes x, y, z turned about y.
        let axes = [[c, 0.0, -sn], [0.0, 1.0, 0.0], [sn, 0.0, c]];
        text.push_str(&format!(",{},{},{}", o[0], o[1], o[2]));
        for a in axes {
            text.push_str(&format!(
                ",{},{},{}",
                o[0] + 100.0 * a[0],
                o[1] + 100.0 * a[1],
                o[2] + 100.0 * a[2]
            ));
        }
        text.push('\n');
    }
    text
}

/// The trials: two good (the sample C3D, the CSV of [`flexing_csv`]),
/// three bad (not a trajectory file, a truncated C3D, a CSV without the
/// femur markers).
fn trials(dir: &Path) -> (Vec<PathBuf>, Vec<PathBuf>) {
    let sample = fs::read(data("c3d-org-sample03/gait-pig-nz.c3d")).unwrap();
    let good = vec![dir.join("walk1.c3d"), dir.join("walk2.csv")];
    fs::write(&good[0], &sample).unwrap();
    fs::write(&good[1], flexing_csv()).unwrap();
    let bad = vec![
        dir.join("notes.c3d"),
        dir.join("cut.c3d"),
        dir.join("pelvis-only.csv"),
    ];
    fs::write(&bad[0], "just some notes\n").unwrap();
    fs::write(&bad[1], &sample[..sample.len() / 2]).unwrap();
    fs::write(&bad[2], "frame,PELO_x,PELO_y,PELO_z\n1,0,0,0\n2,1,0,0\n").unwrap();
    (good, bad)
}

fn many(files: &[PathBuf], out: &Path, extra: &[&str]) -> std::process::Output {
    let mut args = vec!["joint-angles"];
    args.extend(files.iter().map(|f| s(f)));
    args.extend_from_slice(&HIP);
    args.extend_from_slice(extra);
    args.extend_from_slice(&["--output-dir", s(out)]);
    run_no_stdin(&args)
}

/// The bytes of a single run of `file` with `--output target`.
fn single(file: &Path, target: &Path, extra: &[&str]) -> Vec<u8> {
    let mut args = vec!["joint-angles", s(file)];
    args.extend_from_slice(&HIP);
    args.extend_from_slice(extra);
    args.extend_from_slice(&["--output", s(target)]);
    let o = run_no_stdin(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    fs::read(target).unwrap()
}

fn listing(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

#[test]
fn good_files_are_written_as_single_runs_write_them_and_bad_ones_are_named() {
    let dir = tempfile::tempdir().unwrap();
    let (good, bad) = trials(dir.path());
    let singles = dir.path().join("singles");
    fs::create_dir(&singles).unwrap();
    for (extra, ext) in [
        (vec![], "csv"),
        (vec!["--format", "mot", "--velocity"], "mot"),
        (vec!["--format", "json", "--continuous"], "json"),
    ] {
        let out = dir.path().join(format!("out-{ext}"));
        fs::create_dir(&out).unwrap();
        // An old output of a bad file stays as it was.
        fs::write(out.join(format!("cut.{ext}")), "old").unwrap();
        let files: Vec<PathBuf> = [&bad[0], &good[0], &bad[1], &good[1], &bad[2]]
            .into_iter()
            .cloned()
            .collect();
        let o = many(&files, &out, &extra);
        assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
        let e = stderr(&o);
        for b in &bad {
            let named: Vec<&str> = e
                .lines()
                .filter(|l| l.starts_with(&format!("error: {}: ", b.display())))
                .collect();
            assert_eq!(named.len(), 1, "{b:?} in {e}");
        }
        assert!(
            e.ends_with(&format!(
                "error: 3 of 5 file(s) failed (named above); the others were written to {}\n",
                out.display()
            )),
            "{e}"
        );
        assert_eq!(
            listing(&out),
            [
                format!("cut.{ext}"),
                format!("walk1.{ext}"),
                format!("walk2.{ext}")
            ]
        );
        assert_eq!(fs::read(out.join(format!("cut.{ext}"))).unwrap(), b"old");
        for g in &good {
            let stem = g.file_stem().unwrap().to_str().unwrap();
            let expected = single(g, &singles.join(format!("{stem}.{ext}")), &extra);
            assert!(expected.len() > 500, "{stem}.{ext}");
            assert_eq!(
                fs::read(out.join(format!("{stem}.{ext}"))).unwrap(),
                expected,
                "{stem}.{ext}"
            );
        }
    }
}

#[test]
fn all_good_files_exit_0_and_summaries_name_their_file() {
    let dir = tempfile::tempdir().unwrap();
    let arm = data("arm-at-rest.csv");
    let copy = dir.path().join("arm2.csv");
    fs::copy(&arm, &copy).unwrap();
    let out = dir.path().join("out");
    fs::create_dir(&out).unwrap();
    let o = run_no_stdin(&[
        "joint-angles",
        s(&arm),
        s(&copy),
        "--preset",
        "thoracohumeral",
        "--proximal",
        "THXO,THXX,THXY,THXZ",
        "--distal",
        "HUMO,HUMX,HUMY,HUMZ",
        "--output-dir",
        s(&out),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let e = stderr(&o);
    for f in [&arm, &copy] {
        assert!(
            e.contains(&format!(
                "{}: 5 of 100 frame(s) missing a marker: written with empty angles and lock `missing`\n",
                f.display()
            )),
            "{e}"
        );
    }
    assert_eq!(listing(&out), ["arm-at-rest.csv", "arm2.csv"]);
}

#[test]
fn same_stems_several_files_without_a_dir_and_plots_are_refused_before_anything_runs() {
    let dir = tempfile::tempdir().unwrap();
    let (good, _) = trials(dir.path());
    let sub = dir.path().join("b");
    fs::create_dir(&sub).unwrap();
    let twin = sub.join("walk1.csv");
    fs::write(&twin, "not even read\n").unwrap();
    let out = dir.path().join("out");
    fs::create_dir(&out).unwrap();
    let o = many(&[good[0].clone(), good[1].clone(), twin.clone()], &out, &[]);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(
        stderr(&o),
        format!(
            "error: {} and {} have the same stem `walk1`: both would be written to {}; rename one or run them separately\n",
            good[0].display(),
            twin.display(),
            out.join("walk1.csv").display()
        )
    );
    assert!(listing(&out).is_empty());

    let mut args = vec!["joint-angles", s(&good[0]), s(&good[1])];
    args.extend_from_slice(&HIP);
    let o = run_no_stdin(&args);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("several FILEs need --output-dir DIR"),
        "{}",
        stderr(&o)
    );

    let o = many(&good, &out, &["--plot", "x.svg"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("--plot draws one trial"),
        "{}",
        stderr(&o)
    );
    let o = many(&good, &dir.path().join("nowhere"), &[]);
    assert_eq!(o.status.code(), Some(1));
    assert!(listing(&out).is_empty());
}
