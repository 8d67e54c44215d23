//! OpenSim files through rotseq-mocap, for scripts/ci/check_opensim.py
//! (and as an example of the API):
//!
//! - `opensim_io markers FILE [LABEL...]`: the markers `markers::load` reads
//!   from FILE (C3D, TRC or CSV; every point of a C3D when no LABEL is
//!   given), as CSV on stdout: `frame,time,L_x,L_y,L_z,...`, each number in
//!   its shortest round-trip form, empty cells for a missing marker.
//! - `opensim_io table IN.csv OUT.mot|OUT.sto [--degrees] [--name NAME]`:
//!   the `rotseq joint-angles` CSV IN.csv (`frame,time,angles...,lock`) as
//!   an OpenSim motion or storage file (by OUT's extension): `time`, then
//!   every column but `frame` and `lock`, an empty cell as NaN,
//!   `inDegrees=yes` with `--degrees`.
//!
//! `cargo run -p rotseq-mocap --example opensim_io -- markers tests/data/opensim/walk-m.trc LASI`

use rotseq_mocap::markers::{load, read_all};
use rotseq_mocap::opensim::{OpenSimKind, write_table};
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

fn markers(file: &Path, labels: &[String]) -> Result<(), Box<dyn std::error::Error>> {
    let trial = if labels.is_empty() {
        read_all(file)?.trial
    } else {
        load(file, labels, None)?
    };
    let mut out = BufWriter::new(io::stdout().lock());
    write!(out, "frame,time")?;
    for l in &trial.labels {
        write!(out, ",{l}_x,{l}_y,{l}_z")?;
    }
    writeln!(out)?;
    for row in 0..trial.frames.len() {
        write!(out, "{},", trial.frames[row])?;
        if let Some(t) = trial.times[row] {
            write!(out, "{t}")?;
        }
        for p in &trial.points {
            match p[row] {
                Some(v) => write!(out, ",{},{},{}", v.x, v.y, v.z)?,
                None => write!(out, ",,,")?,
            }
        }
        writeln!(out)?;
    }
    out.flush()?;
    Ok(())
}

fn table(
    input: &Path,
    output: &Path,
    degrees: bool,
    name: &str,
) -> Result<(), Box<dyn std::error::Error>> {
    let kind = OpenSimKind::from_path(output).ok_or("OUT must end .mot or .sto")?;
    let text = std::fs::read_to_string(input)?;
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().ok_or("empty CSV")?.split(',').collect();
    let time = header
        .iter()
        .position(|h| *h == "time")
        .ok_or("no time column")?;
    let keep: Vec<usize> = (0..header.len())
        .filter(|&i| i != time && header[i] != "frame" && header[i] != "lock")
        .collect();
    let columns: Vec<&str> = keep.iter().map(|&i| header[i]).collect();
    let mut rows = Vec::new();
    for (n, line) in lines.enumerate() {
        let cells: Vec<&str> = line.split(',').collect();
        let number = |i: usize| -> Result<f64, String> {
            match cells.get(i).copied() {
                Some("") => Ok(f64::NAN),
                Some(c) => c
                    .parse()
                    .map_err(|_| format!("row {}: `{c}` is not a number", n + 1)),
                None => Err(format!("row {}: too few cells", n + 1)),
            }
        };
        let mut row = vec![number(time)?];
        for &i in &keep {
            row.push(number(i)?);
        }
        rows.push(row);
    }
    let mut bytes = Vec::new();
    write_table(&mut bytes, kind, name, degrees, &columns, &rows)?;
    std::fs::write(output, bytes)?;
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("markers") if args.len() >= 2 => markers(Path::new(&args[1]), &args[2..]),
        Some("table") if args.len() >= 3 => {
            let mut degrees = false;
            let mut name = "rotseq joint angles".to_string();
            let mut rest = args[3..].iter();
            let mut bad = None;
            while let Some(a) = rest.next() {
                match a.as_str() {
                    "--degrees" => degrees = true,
                    "--name" => match rest.next() {
                        Some(n) => name = n.clone(),
                        None => bad = Some("--name needs a value".to_string()),
                    },
                    other => bad = Some(format!("unknown argument `{other}`")),
                }
            }
            match bad {
                Some(b) => Err(b.into()),
                None => table(
                    &PathBuf::from(&args[1]),
                    &PathBuf::from(&args[2]),
                    degrees,
                    &name,
                ),
            }
        }
        _ => Err("usage: opensim_io markers FILE [LABEL...] | table IN.csv OUT.mot|OUT.sto [--degrees] [--name NAME]".into()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
