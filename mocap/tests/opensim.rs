//! The OpenSim MOT/STO writer: the text structure OpenSim's reader needs
//! (the header lines, `endheader`, a tab-separated `time` header row and
//! rows), values read back exactly, and each refusal before any byte is
//! written. (OpenSim itself reads these files in scripts/ci/check_opensim.py.)

use rotseq_mocap::opensim::{OpenSimError, OpenSimKind, format_number, write_table};
use std::io::{self, Write};

fn write(
    kind: OpenSimKind,
    name: &str,
    degrees: bool,
    columns: &[&str],
    rows: &[Vec<f64>],
) -> Result<String, OpenSimError> {
    let mut out = Vec::new();
    let r = write_table(&mut out, kind, name, degrees, columns, rows);
    if r.is_err() {
        assert!(out.is_empty(), "an error writes nothing");
    }
    r.map(|()| String::from_utf8(out).unwrap())
}

#[test]
fn mot_and_sto_headers() {
    let rows = vec![vec![0.0, 1.5, f64::NAN], vec![0.5, -0.0, 2e-300]];
    let mot = write(
        OpenSimKind::Mot,
        "Coordinates",
        true,
        &["hip", "knee"],
        &rows,
    )
    .unwrap();
    assert_eq!(
        mot,
        "Coordinates\nversion=1\nnRows=2\nnColumns=3\ninDegrees=yes\nendheader\n\
         time\thip\tknee\n0\t1.5\tNaN\n0.5\t0\t2e-300\n"
    );
    let sto = write(
        OpenSimKind::Sto,
        "Coordinates",
        false,
        &["hip", "knee"],
        &rows,
    )
    .unwrap();
    assert_eq!(
        sto,
        "Coordinates\nversion=1\nnRows=2\nnColumns=3\ninDegrees=no\nDataType=double\nendheader\n\
         time\thip\tknee\n0\t1.5\tNaN\n0.5\t0\t2e-300\n"
    );
    // No rows, no columns: still a well-formed header.
    let empty: Vec<Vec<f64>> = Vec::new();
    assert_eq!(
        write(OpenSimKind::Mot, "t", false, &[], &empty).unwrap(),
        "t\nversion=1\nnRows=0\nnColumns=1\ninDegrees=no\nendheader\ntime\n"
    );
}

/// The body of a file as the reader splits it: header row, then rows of
/// numbers, every cell parsed back.
fn body(text: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut lines = text
        .lines()
        .skip_while(|l| !l.contains("endheader"))
        .skip(1);
    let header = lines
        .next()
        .unwrap()
        .split('\t')
        .map(String::from)
        .collect();
    let rows = lines
        .map(|l| l.split('\t').map(|c| c.parse::<f64>().unwrap()).collect())
        .collect();
    (header, rows)
}

#[test]
fn values_read_back_exactly() {
    // Angles of every size a trial gives, and the awkward floats.
    let values = [
        std::f64::consts::PI,
        -179.99999999999997,
        1e-7,
        123456.789,
        0.1 + 0.2,
        f64::MIN_POSITIVE,
        -1e300,
        f64::NAN,
    ];
    let rows: Vec<Vec<f64>> = (0..values.len())
        .map(|i| {
            let mut r = vec![i as f64 / 120.0];
            r.extend(values.iter().cycle().skip(i).take(3));
            r
        })
        .collect();
    let text = write(
        OpenSimKind::Sto,
        "angles",
        false,
        &["a1", "a2", "a3"],
        &rows,
    )
    .unwrap();
    let (header, back) = body(&text);
    assert_eq!(header, ["time", "a1", "a2", "a3"]);
    assert_eq!(back.len(), rows.len());
    for (a, b) in back.iter().zip(&rows) {
        for (x, y) in a.iter().zip(b) {
            assert!(x == y || (x.is_nan() && y.is_nan()), "{x} vs {y}");
        }
    }
    assert!(
        text.lines()
            .all(|l| !l.contains("\t\t") && !l.ends_with('\t')),
        "no empty cell"
    );
    assert_eq!(format_number(f64::NAN), "NaN");
}

/// Name, columns, rows, the error message.
type Case = (&'static str, Vec<&'static str>, Vec<Vec<f64>>, &'static str);

#[test]
fn refusals_write_nothing() {
    let ok = vec![vec![0.0, 1.0]];
    let cases: Vec<Case> = vec![
        (
            "",
            vec!["a"],
            ok.clone(),
            "OpenSim table name ``: it must be one non-empty line without `=` or `endheader`",
        ),
        (
            "a=b",
            vec!["a"],
            ok.clone(),
            "OpenSim table name `a=b`: it must be one non-empty line without `=` or `endheader`",
        ),
        (
            "x\ny",
            vec!["a"],
            ok.clone(),
            "OpenSim table name `x\\ny`: it must be one non-empty line without `=` or `endheader`",
        ),
        (
            "my endheader",
            vec!["a"],
            ok.clone(),
            "OpenSim table name `my endheader`: it must be one non-empty line without `=` or `endheader`",
        ),
        (
            "t",
            vec![""],
            ok.clone(),
            "OpenSim column 1 ``: an empty label",
        ),
        (
            "t",
            vec!["a\tb"],
            ok.clone(),
            "OpenSim column 1 `a\\tb`: a label holds a control character (a tab would split it)",
        ),
        (
            "t",
            vec!["time"],
            ok.clone(),
            "OpenSim column 1 `time`: `time` is the first column already",
        ),
        (
            "t",
            vec!["a", "b", "a"],
            vec![vec![0.0, 1.0, 2.0, 3.0]],
            "OpenSim column 3 `a`: the label repeats an earlier column's",
        ),
        (
            "t",
            vec!["a"],
            vec![vec![0.0, 1.0], vec![0.1]],
            "OpenSim table row 2: 1 values, but time and the columns make 2",
        ),
        (
            "t",
            vec!["a"],
            vec![vec![f64::NAN, 1.0]],
            "OpenSim table row 1: the time is NaN, not finite",
        ),
        (
            "t",
            vec!["a"],
            vec![vec![0.0, 1.0], vec![0.0, 1.0]],
            "OpenSim table row 2: the time 0 is not after the previous row's 0 (OpenSim needs increasing times)",
        ),
        (
            "t",
            vec!["a"],
            vec![vec![0.0, 1.0], vec![0.1, f64::NEG_INFINITY]],
            "OpenSim table row 2: column `a` is -inf (only finite numbers and NaN for missing)",
        ),
    ];
    for (name, columns, rows, expected) in cases {
        for kind in [OpenSimKind::Mot, OpenSimKind::Sto] {
            let e = write(kind, name, true, &columns, &rows).unwrap_err();
            assert_eq!(e.to_string(), expected);
        }
    }
}

/// A writer that fails after `left` bytes.
struct Full {
    left: usize,
}

impl Write for Full {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        if self.left == 0 {
            return Err(io::Error::new(io::ErrorKind::StorageFull, "disk full"));
        }
        let n = buf.len().min(self.left);
        self.left -= n;
        Ok(n)
    }
    fn flush(&mut self) -> io::Result<()> {
        Ok(())
    }
}

#[test]
fn a_failing_writer_is_an_io_error() {
    let rows = vec![vec![0.0, 1.0]; 1];
    let e = write_table(
        Full { left: 10 },
        OpenSimKind::Mot,
        "t",
        true,
        &["a"],
        &rows,
    )
    .unwrap_err();
    assert!(matches!(e, OpenSimError::Io(_)), "{e}");
    assert_eq!(e.to_string(), "writing the OpenSim file: disk full");
}
