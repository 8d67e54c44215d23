//! The streaming loops of `rotseq compose` and `rotseq decompose`: one
//! record per input line, constant memory, errors reported by line number.
//!
//! Memory stays bounded whatever the input: lines are read in place in the
//! input's buffer ([`INPUT_BUFFER`] bytes), one reused buffer gathers a
//! line that straddles a refill, and a line longer than [`MAX_LINE_BYTES`]
//! is reported as malformed and skipped over without being stored
//! (measured: about 4 MiB peak resident set for 100 000 or 3 000 000
//! lines, `python3 scripts/bench_cli.py`). The usual line is parsed
//! straight out of that buffer ([`parse::fast_line`]) without first being
//! found with `memchr`; any other goes through [`LineReader::next`].

use rotseq::continuity::Continuous;
use rotseq::{Angles, Form, Lock, Real, SequenceKind};
use rotseq_text::number;
use rotseq_text::parse::{self, LineError};
use std::fmt::{self, Display};
use std::fs::File;
use std::io::{self, BufRead, BufReader, ErrorKind, Write};
use std::path::{Path, PathBuf};

/// The longest line accepted, in bytes, without its line ending. A valid
/// line of nine numbers needs a few hundred bytes; longer lines are
/// malformed ([`LineError::TooLong`]).
pub const MAX_LINE_BYTES: usize = 1 << 20;

/// The read buffer of every input, bytes.
const INPUT_BUFFER: usize = 128 * 1024;

/// A line buffer that has grown past this capacity is shrunk back after
/// the line that grew it.
const KEEP_CAPACITY: usize = 64 * 1024;

/// How many bytes of output lines [`run`] gathers before writing them.
const OUTPUT_BATCH: usize = 64 * 1024;

/// How the loop treats input.
#[derive(Clone, Copy, Debug)]
pub struct Options<'a> {
    /// Report invalid lines as `skipped: line N: ...` and go on, rather
    /// than stopping at the first with `error: line N: ...`.
    pub skip_invalid: bool,
    /// The longest line accepted, in bytes ([`MAX_LINE_BYTES`] normally).
    pub max_line_bytes: usize,
    /// The input file's name, put before the line number in diagnostics
    /// (`error: FILE: line N: ...`); `None` for stdin.
    pub source: Option<&'a str>,
}

impl Options<'_> {
    /// The defaults with `skip_invalid` as given, reading stdin.
    pub fn new(skip_invalid: bool) -> Options<'static> {
        Options {
            skip_invalid,
            max_line_bytes: MAX_LINE_BYTES,
            source: None,
        }
    }
}

/// Where a diagnostic's line number is: `line N` or `FILE: line N`.
struct At<'a>(Option<&'a str>, u64);

impl Display for At<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.0 {
            Some(file) => write!(f, "{file}: line {}", self.1),
            None => write!(f, "line {}", self.1),
        }
    }
}

/// How a run ended. The diagnostics are already written when it returns.
#[derive(Debug)]
pub enum Outcome {
    /// All input was read (invalid lines skipped under `--skip-invalid`
    /// have been reported, with the summary).
    Finished,
    /// Stopped at the first invalid line (without `--skip-invalid`).
    Invalid,
    /// The output was closed by its reader (broken pipe): stop quietly.
    Closed,
    /// Reading the input or writing the output failed otherwise.
    Failed,
}

impl Outcome {
    /// The process exit status: 0 when finished or when the reader closed
    /// the output, 1 for an invalid line or an I/O failure.
    pub fn exit_code(&self) -> u8 {
        match self {
            Outcome::Finished | Outcome::Closed => 0,
            Outcome::Invalid | Outcome::Failed => 1,
        }
    }
}

/// What is wrong with one record: its text, or what it says.
#[derive(Debug)]
pub enum RecordError<E> {
    /// The line is not `N` finite numbers.
    Line(LineError),
    /// The numbers were refused by the conversion (for decompose: not a
    /// rotation).
    Convert(E),
}

impl<E: Display> Display for RecordError<E> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RecordError::Line(e) => e.fmt(f),
            RecordError::Convert(e) => e.fmt(f),
        }
    }
}

/// One line as read by [`LineReader::next`].
enum Fetched<'a> {
    /// End of input.
    Eof,
    /// A line (its `\n`, if any, still attached).
    Line(&'a [u8]),
    /// The line was longer than the limit; it has been consumed, not kept.
    TooLong,
}

/// Lines out of a [`BufRead`] without copying them: a line that lies whole
/// in the reader's buffer (all but about one in a buffer's worth) is lent
/// from there; only a line that straddles a refill is gathered in
/// `carry`, up to `max + 1` bytes, so memory stays bounded.
struct LineReader<R> {
    input: R,
    /// The straddling line, when there is one.
    carry: Vec<u8>,
    /// Bytes of the reader's buffer lent out by the last `next` or read in
    /// place by `fast` since, to be consumed by the next `next`.
    lent: usize,
    /// Bytes known to be left in the reader's buffer once `lent` is
    /// consumed (0: not known).
    left: usize,
    /// The longest line accepted, without its `\n`.
    max: usize,
}

/// The reader's buffer, refilled if empty (retrying interrupted reads).
fn fill<R: BufRead>(input: &mut R) -> io::Result<&[u8]> {
    loop {
        match input.fill_buf() {
            Err(e) if e.kind() == ErrorKind::Interrupted => {}
            // Borrowed again so that the loop can retry (an NLL limitation).
            Ok(_) => return input.fill_buf(),
            Err(e) => return Err(e),
        }
    }
}

impl<R: BufRead> LineReader<R> {
    fn new(input: R, max: usize) -> Self {
        LineReader {
            input,
            carry: Vec::new(),
            lent: 0,
            left: 0,
            max,
        }
    }

    /// The next line, keeping at most `max + 1` bytes of it; a longer line
    /// is consumed up to and including its `\n` and reported as
    /// [`Fetched::TooLong`].
    fn next(&mut self) -> io::Result<Fetched<'_>> {
        self.input.consume(std::mem::take(&mut self.lent));
        if self.carry.capacity() > KEEP_CAPACITY {
            self.carry = Vec::new();
        }
        self.carry.clear();
        let max = self.max;
        // Bytes left in the buffer: no read, so nothing to retry.
        let available = if std::mem::take(&mut self.left) > 0 {
            self.input.fill_buf()?
        } else {
            fill(&mut self.input)?
        };
        if available.is_empty() {
            return Ok(Fetched::Eof);
        }
        let len = available.len();
        match memchr::memchr(b'\n', available) {
            Some(i) if i <= max => {
                self.lent = i + 1;
                self.left = len - (i + 1);
                // The buffer is not empty: borrowed again without a read
                // (so without the retry of `fill`).
                return Ok(Fetched::Line(&self.input.fill_buf()?[..=i]));
            }
            Some(i) => {
                self.input.consume(i + 1);
                return Ok(Fetched::TooLong);
            }
            None => {}
        }
        // The line continues past the buffer: gather it.
        loop {
            let available = fill(&mut self.input)?;
            if available.is_empty() {
                return Ok(Fetched::Line(&self.carry));
            }
            let (take, done) = match memchr::memchr(b'\n', available) {
                Some(i) => (i + 1, true),
                None => (available.len(), false),
            };
            // Without its `\n`, the line may hold `max` bytes.
            if self.carry.len() + take - usize::from(done) > max {
                self.input.consume(take);
                if !done {
                    self.skip_line()?;
                }
                return Ok(Fetched::TooLong);
            }
            self.carry.extend_from_slice(&available[..take]);
            self.input.consume(take);
            if done {
                return Ok(Fetched::Line(&self.carry));
            }
        }
    }

    /// The next line's `N` numbers when [`parse::fast_line`] reads it in
    /// place, in the bytes already buffered (no read here): the line then
    /// counts as consumed. `None` otherwise, consuming nothing more, so that
    /// [`LineReader::next`] reads the same line as usual.
    #[inline(always)]
    fn fast<const N: usize>(&mut self) -> Option<[f64; N]> {
        if self.left == 0 {
            return None;
        }
        // Bytes left in the buffer: no read, hence no error to report.
        // The lines read here are consumed together by the next `next`
        // (one call of the reader's `consume`, not one a line).
        let available = self.input.fill_buf().ok()?.get(self.lent..)?;
        let (values, used) = parse::fast_line::<N>(available, self.max)?;
        self.left = available.len() - used;
        self.lent += used;
        Some(values)
    }

    /// Consumes the rest of a line, up to and including its `\n`.
    fn skip_line(&mut self) -> io::Result<()> {
        loop {
            let available = fill(&mut self.input)?;
            if available.is_empty() {
                return Ok(());
            }
            match memchr::memchr(b'\n', available) {
                Some(i) => {
                    self.input.consume(i + 1);
                    return Ok(());
                }
                None => {
                    let len = available.len();
                    self.input.consume(len);
                }
            }
        }
    }
}

/// Whether an output error means that the reader went away.
fn is_closed(e: &io::Error) -> bool {
    e.kind() == ErrorKind::BrokenPipe
}

/// Writes a diagnostic line, ignoring failure (nowhere left to report it).
fn diagnose<D: Write>(diagnostics: &mut D, args: fmt::Arguments<'_>) {
    let _ = diagnostics.write_fmt(args);
    let _ = diagnostics.flush();
}

/// The outcome of an output error, reported unless it is a broken pipe.
fn output_failed<D: Write>(diagnostics: &mut D, e: &io::Error) -> Outcome {
    if is_closed(e) {
        Outcome::Closed
    } else {
        diagnose(diagnostics, format_args!("error: writing output: {e}\n"));
        Outcome::Failed
    }
}

/// Writes out what has gathered, then flushes.
fn drain<W: Write>(output: &mut W, record: &mut Vec<u8>) -> io::Result<()> {
    output.write_all(record)?;
    record.clear();
    output.flush()
}

/// Ends a run early: the output gathered so far is written out first, then
/// `message` is reported and `outcome` returned (or the output's failure,
/// if writing it fails). Out of line: error paths only.
#[cold]
#[inline(never)]
fn stop<W: Write, D: Write>(
    output: &mut W,
    record: &mut Vec<u8>,
    diagnostics: &mut D,
    message: fmt::Arguments<'_>,
    outcome: Outcome,
) -> Outcome {
    if let Err(e) = drain(output, record) {
        return output_failed(diagnostics, &e);
    }
    diagnose(diagnostics, message);
    outcome
}

/// Runs one conversion over every line of `input`: each data line must
/// hold `N` finite numbers, which `convert` turns into one output line
/// (appended, with its `\n`, to the buffer it is given; a refusal's partial
/// line is cut off again) or refuses. Blank and comment lines are skipped (see [`parse`]).
///
/// Invalid lines are reported on `diagnostics` as `error: line N: ...`
/// (stopping, after flushing the output written so far) or, with
/// [`Options::skip_invalid`], as `skipped: line N: ...` followed at the end
/// by `K line(s) skipped`. A broken pipe on `output` stops the loop
/// quietly.
pub fn run<const N: usize, R, W, D, F, E>(
    input: R,
    mut output: W,
    mut diagnostics: D,
    options: Options<'_>,
    mut convert: F,
) -> Outcome
where
    R: BufRead,
    W: Write,
    D: Write,
    F: FnMut([f64; N], &mut Vec<u8>) -> Result<(), E>,
    E: Display,
{
    let mut lines = LineReader::new(input, options.max_line_bytes);
    // Output lines gather here and go to `output` [`OUTPUT_BATCH`] bytes
    // at a time: a write that large bypasses a `BufWriter`'s buffer, where
    // one write a line cost a copy and a call per line.
    let mut record = Vec::with_capacity(OUTPUT_BATCH + 1024);
    let mut line_no: u64 = 0;
    let mut skipped: u64 = 0;
    loop {
        // The usual line, read in place; on any doubt the same line is
        // read below as a line. A refused line goes on to the one handling
        // of invalid lines at the end of the loop.
        let result = if let Some(values) = lines.fast::<N>() {
            line_no += 1;
            let start = record.len();
            match convert(values, &mut record) {
                Ok(()) => {
                    if record.len() >= OUTPUT_BATCH {
                        if let Err(e) = output.write_all(&record) {
                            return output_failed(&mut diagnostics, &e);
                        }
                        record.clear();
                    }
                    continue;
                }
                Err(e) => {
                    record.truncate(start);
                    Err(RecordError::<E>::Convert(e))
                }
            }
        } else {
            let read = match lines.next() {
                Ok(r) => r,
                Err(e) => {
                    return stop(
                        &mut output,
                        &mut record,
                        &mut diagnostics,
                        format_args!(
                            "error: reading input after {}: {e}\n",
                            At(options.source, line_no)
                        ),
                        Outcome::Failed,
                    );
                }
            };
            match read {
                Fetched::Eof => break,
                Fetched::TooLong => {
                    line_no += 1;
                    Err(RecordError::Line(LineError::TooLong {
                        limit: options.max_line_bytes,
                    }))
                }
                Fetched::Line(line) => {
                    line_no += 1;
                    if parse::is_skippable(line) {
                        Ok(false)
                    } else {
                        match parse::parse_numbers::<N>(line) {
                            Err(e) => Err(RecordError::Line(e)),
                            Ok(values) => {
                                let start = record.len();
                                convert(values, &mut record).map(|()| true).map_err(|e| {
                                    record.truncate(start);
                                    RecordError::Convert(e)
                                })
                            }
                        }
                    }
                }
            }
        };
        match result {
            Ok(false) => {}
            Ok(true) => {
                if record.len() >= OUTPUT_BATCH {
                    if let Err(e) = output.write_all(&record) {
                        return output_failed(&mut diagnostics, &e);
                    }
                    record.clear();
                }
            }
            Err(e) if options.skip_invalid => {
                skipped += 1;
                diagnose(
                    &mut diagnostics,
                    format_args!("skipped: {}: {e}\n", At(options.source, line_no)),
                );
            }
            Err(e) => {
                return stop(
                    &mut output,
                    &mut record,
                    &mut diagnostics,
                    format_args!("error: {}: {e}\n", At(options.source, line_no)),
                    Outcome::Invalid,
                );
            }
        }
    }
    if let Err(e) = drain(&mut output, &mut record) {
        return output_failed(&mut diagnostics, &e);
    }
    if skipped > 0 {
        diagnose(
            &mut diagnostics,
            format_args!("{skipped} line(s) skipped\n"),
        );
    }
    Outcome::Finished
}

/// What to convert: the sequence, the form and the angle unit.
#[derive(Clone, Copy, Debug)]
pub struct Conversion {
    /// The rotation sequence.
    pub kind: SequenceKind,
    /// The matrix form.
    pub form: Form,
    /// Angles in degrees rather than radians (input of compose, output of
    /// decompose).
    pub degrees: bool,
}

/// `rotseq compose`: three angles per line (radians, or degrees when
/// `degrees`) to the nine entries of the matrix, row-major, `,`-separated.
pub fn compose<R: BufRead, W: Write, D: Write>(
    Conversion {
        kind,
        form,
        degrees,
    }: Conversion,
    input: R,
    output: W,
    diagnostics: D,
    options: Options<'_>,
) -> Outcome {
    let newline = number::LineEnd::new(b"\n").expect("one byte is short");
    run::<3, _, _, _, _, _>(input, output, diagnostics, options, |[a1, a2, a3], out| {
        let angles = if degrees {
            Angles::from_degrees(a1, a2, a3)
        } else {
            Angles::new(a1, a2, a3)
        };
        let m = kind.compose_rows(form, angles);
        let flat: &[f64; 9] = m.as_flattened().try_into().expect("3 x 3 entries");
        number::write_line(out, flat, &newline);
        Ok::<(), std::convert::Infallible>(())
    })
}

/// `rotseq decompose`: nine entries per line (row-major) to
/// `a1,a2,a3,LOCK` (radians, or degrees when `degrees`), refusing matrices
/// that are not rotations to within `tolerance`. Holds the state across its
/// inputs: with `--continuous`
/// the previous line's angles, which carry over from one input file to
/// the next as if they were one stream.
#[derive(Clone, Debug)]
pub struct Decomposer {
    conversion: Conversion,
    tolerance: f64,
    continuity: Option<Continuous<f64>>,
}

impl Decomposer {
    /// Canonical angles on every line, or with `continuous` the first line
    /// canonical and every later one the solution nearest the previous
    /// line ([`rotseq::Decomposition::nearest_to`]: both solution sets and
    /// their 2 pi shifts; at lock a3 keeps the previous value and a1 takes
    /// the determined combination with it, LOCK still reported).
    pub fn new(conversion: Conversion, tolerance: f64, continuous: bool) -> Decomposer {
        Decomposer {
            conversion,
            tolerance,
            continuity: continuous.then(Continuous::new),
        }
    }

    /// Decomposes every line of `input`. A refused line does not become
    /// the previous line of the next one.
    pub fn run<R: BufRead, W: Write, D: Write>(
        &mut self,
        input: R,
        output: W,
        diagnostics: D,
        options: Options<'_>,
    ) -> Outcome {
        let Conversion {
            kind,
            form,
            degrees,
        } = self.conversion;
        let tolerance = self.tolerance;
        let continuity = &mut self.continuity;
        // The label of nearly every line, made once rather than per line.
        let free = number::LineEnd::new(format!(",{}\n", Lock::<f64>::Free.label()).as_bytes())
            .expect("`,none\n` is short");
        run::<9, _, _, _, _, _>(input, output, diagnostics, options, |v, out| {
            let m = [[v[0], v[1], v[2]], [v[3], v[4], v[5]], [v[6], v[7], v[8]]];
            let mut d = kind.decompose_with_tolerance(form, &m, tolerance)?;
            if let Some(stream) = continuity.as_mut() {
                d = stream.next(d);
            }
            let angles = if degrees {
                d.angles.to_degrees()
            } else {
                d.angles.to_array()
            };
            match d.lock {
                Lock::Free => number::write_line(out, &angles, &free),
                locked => {
                    let end = format!(",{}\n", locked.label());
                    match number::LineEnd::new(end.as_bytes()) {
                        Some(end) => number::write_line(out, &angles, &end),
                        None => number::write_line_long(out, &angles, end.as_bytes()),
                    }
                }
            }
            Ok::<(), rotseq::RotationError>(())
        })
    }
}

/// The inputs of a stream command: the files named, `-` for stdin, stdin
/// when none is. Every file is opened before any line is read, so that a
/// misspelt name writes no output at all.
pub enum Input {
    /// Standard input.
    Stdin,
    /// An opened file and its name as given.
    File(BufReader<File>, String),
}

/// Opens `files` (see [`Input`]); the error is the one-line message.
pub fn open_inputs(files: &[PathBuf]) -> Result<Vec<Input>, String> {
    if files.is_empty() {
        return Ok(vec![Input::Stdin]);
    }
    if files
        .iter()
        .filter(|f| f.as_path() == Path::new("-"))
        .count()
        > 1
    {
        return Err("`-` (stdin) is named more than once".into());
    }
    files
        .iter()
        .map(|f| {
            if f.as_path() == Path::new("-") {
                return Ok(Input::Stdin);
            }
            let name = f.display().to_string();
            match File::open(f) {
                // A directory opens on Unix but cannot be read: say so now.
                Ok(file) if file.metadata().is_ok_and(|m| m.is_dir()) => {
                    Err(format!("{name}: is a directory"))
                }
                Ok(file) => Ok(Input::File(
                    BufReader::with_capacity(INPUT_BUFFER, file),
                    name,
                )),
                Err(e) => Err(format!("opening {name}: {e}")),
            }
        })
        .collect()
}

/// Runs `each` over the inputs in order, stopping at the first run that
/// does not finish: stdin without a name in diagnostics, a file with its
/// name.
pub fn run_inputs<D: Write>(
    inputs: Vec<Input>,
    mut diagnostics: D,
    options: Options<'_>,
    mut each: impl FnMut(&mut dyn BufRead, &mut D, Options<'_>) -> Outcome,
) -> Outcome {
    for input in inputs {
        let outcome = match input {
            Input::Stdin => {
                // The lock's own buffer is 8 KiB; a larger one means fewer
                // reads and fewer lines gathered across a refill.
                let mut stdin = BufReader::with_capacity(INPUT_BUFFER, io::stdin().lock());
                each(&mut stdin, &mut diagnostics, options)
            }
            Input::File(mut reader, name) => each(
                &mut reader,
                &mut diagnostics,
                Options {
                    source: Some(&name),
                    ..options
                },
            ),
        };
        if !matches!(outcome, Outcome::Finished) {
            return outcome;
        }
    }
    Outcome::Finished
}

/// The default `--tolerance` of decompose.
pub const DEFAULT_TOLERANCE: f64 = <f64 as Real>::DEFAULT_TOLERANCE;

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Cursor;

    const XYZ: Conversion = Conversion {
        kind: SequenceKind::Xyz,
        form: Form::FrameIntrinsic,
        degrees: false,
    };

    fn run_compose(input: &str, skip: bool) -> (Outcome, String, String) {
        let mut out = Vec::new();
        let mut err = Vec::new();
        let o = compose(
            XYZ,
            Cursor::new(input.as_bytes().to_vec()),
            &mut out,
            &mut err,
            Options::new(skip),
        );
        (
            o,
            String::from_utf8(out).unwrap(),
            String::from_utf8(err).unwrap(),
        )
    }

    fn run_decompose(input: &[u8], skip: bool, max: usize) -> (Outcome, String, String) {
        let mut out = Vec::new();
        let mut err = Vec::new();
        let conversion = Conversion {
            kind: SequenceKind::Zyz,
            form: Form::VectorExtrinsic,
            degrees: false,
        };
        let o = Decomposer::new(conversion, DEFAULT_TOLERANCE, false).run(
            Cursor::new(input.to_vec()),
            &mut out,
            &mut err,
            Options {
                skip_invalid: skip,
                max_line_bytes: max,
                source: None,
            },
        );
        (
            o,
            String::from_utf8(out).unwrap(),
            String::from_utf8(err).unwrap(),
        )
    }

    #[test]
    fn compose_identity_and_skipping() {
        let (o, out, err) = run_compose("# header\n\n0 0 0\r\n  \n0,0,0", false);
        assert!(matches!(o, Outcome::Finished));
        assert_eq!(out, "1,0,0,0,1,0,0,0,1\n".repeat(2));
        assert_eq!(err, "");
    }

    #[test]
    fn stops_at_first_error_after_output() {
        let (o, out, err) = run_compose("0 0 0\n1 2\n0 0 0\n", false);
        assert!(matches!(o, Outcome::Invalid));
        assert_eq!(o.exit_code(), 1);
        assert_eq!(out, "1,0,0,0,1,0,0,0,1\n");
        assert_eq!(err, "error: line 2: found 2 fields, expected 3\n");
    }

    #[test]
    fn skip_invalid_goes_on_and_summarises() {
        let (o, out, err) = run_compose("1 2\n0 0 0\nnan 0 0\n0 0 0\n", true);
        assert!(matches!(o, Outcome::Finished));
        assert_eq!(o.exit_code(), 0);
        assert_eq!(out.lines().count(), 2);
        let lines: Vec<&str> = err.lines().collect();
        assert_eq!(lines.len(), 3, "{err}");
        assert!(lines[0].starts_with("skipped: line 1: found 2 fields"));
        assert!(lines[1].starts_with("skipped: line 3: field 1 is not finite"));
        assert_eq!(lines[2], "2 line(s) skipped");
    }

    #[test]
    fn decompose_refuses_non_rotation() {
        let (o, out, err) = run_decompose(b"1 0 0 0 1 0 0 0 1\n2 0 0 0 2 0 0 0 2\n", false, 100);
        assert!(matches!(o, Outcome::Invalid));
        assert_eq!(out.lines().count(), 1);
        assert!(err.starts_with("error: line 2: not a rotation"), "{err}");
        let (o, _, err) = run_decompose(b"-1 0 0 0 1 0 0 0 1\n", false, 100);
        assert!(matches!(o, Outcome::Invalid));
        assert!(err.contains("reflection"), "{err}");
    }

    /// Lines read in place ([`LineReader::fast`]) report refusals as lines
    /// read as lines do: the same line numbers, skipped or stopping, and
    /// the same output, whatever the buffer size (1 byte: every line is
    /// read as a line).
    #[test]
    fn refusals_read_in_place_are_reported_alike() {
        let input = "1 0 0 0 1 0 0 0 1\n2 0 0 0 2 0 0 0 2\n# c\n0 0 1 0 1 0 -1 0 0\n\
                     -1 0 0 0 1 0 0 0 1\n1,0,0,0,1,0,0,0,1\n";
        let read = |capacity: usize, skip: bool| {
            let (mut out, mut err) = (Vec::new(), Vec::new());
            let conversion = Conversion {
                kind: SequenceKind::Zyz,
                form: Form::VectorExtrinsic,
                degrees: false,
            };
            let o = Decomposer::new(conversion, DEFAULT_TOLERANCE, false).run(
                std::io::BufReader::with_capacity(capacity, input.as_bytes()),
                &mut out,
                &mut err,
                Options::new(skip),
            );
            (
                o.exit_code(),
                String::from_utf8(out).unwrap(),
                String::from_utf8(err).unwrap(),
            )
        };
        let (code, out, err) = read(1 << 16, true);
        assert_eq!(code, 0);
        assert_eq!(out.lines().count(), 3, "{out}");
        let lines: Vec<&str> = err.lines().collect();
        assert!(
            lines[0].starts_with("skipped: line 2: not a rotation"),
            "{err}"
        );
        assert!(lines[1].starts_with("skipped: line 5: "), "{err}");
        assert_eq!(lines[2], "2 line(s) skipped");
        let (code, out, err) = read(1 << 16, false);
        assert_eq!((code, out.lines().count()), (1, 1));
        assert!(err.starts_with("error: line 2: not a rotation"), "{err}");
        for capacity in [1, 7, 19, 40] {
            assert_eq!(read(capacity, true), read(1 << 16, true), "{capacity}");
            assert_eq!(read(capacity, false), read(1 << 16, false), "{capacity}");
        }
    }

    /// Lines that straddle a refill of the reader's buffer (gathered in
    /// `carry`) must read as lines that do not: the same output and the
    /// same diagnostics for every buffer size, with lines just under, at
    /// and over the limit, blank lines, CRLF and a last line without `\n`.
    #[test]
    fn lines_across_buffer_refills_read_the_same() {
        let row = "1 0 0 0 1 0 0 0 1";
        let mut input = String::new();
        // A `\r` counts towards the limit; the `\n` does not.
        for (pad, end) in [
            (0, "\n"),
            (1, "\r\n"),
            (30, "\r\n"),
            (82, "\r\n"),
            (83, "\n"),
            (84, "\n"),
            (90, "\r\n"),
            (200, "\n"),
        ] {
            input += &" ".repeat(pad);
            input += row;
            input += end;
            input += "\n# comment\n";
        }
        input += "0 0 1 0 1 0 -1 0 0";
        let max = 100;
        let read = |reader: &mut dyn BufRead| {
            let (mut out, mut err) = (Vec::new(), Vec::new());
            let conversion = Conversion {
                kind: SequenceKind::Xyz,
                form: Form::FrameIntrinsic,
                degrees: false,
            };
            let o = Decomposer::new(conversion, DEFAULT_TOLERANCE, false).run(
                reader,
                &mut out,
                &mut err,
                Options {
                    skip_invalid: true,
                    max_line_bytes: max,
                    source: None,
                },
            );
            assert!(matches!(o, Outcome::Finished));
            (
                String::from_utf8(out).unwrap(),
                String::from_utf8(err).unwrap(),
            )
        };
        let (out, err) = read(&mut Cursor::new(input.as_bytes()));
        // 82 + 17 + `\r` and 83 + 17 are exactly the limit; the three
        // longer lines are skipped (the first is line 16), and the summary.
        assert_eq!(out.lines().count(), 6, "{out}");
        assert_eq!(err.lines().count(), 4, "{err}");
        assert!(err.starts_with("skipped: line 16: line is longer than 100 bytes\n"));
        for capacity in 1..=130 {
            let mut small = std::io::BufReader::with_capacity(capacity, input.as_bytes());
            assert_eq!(read(&mut small), (out.clone(), err.clone()), "{capacity}");
        }
    }

    #[test]
    fn long_lines_are_malformed_and_consumed() {
        let mut input = b"1 0 0 0 1 0 0 0 1\n".to_vec();
        input.extend(std::iter::repeat_n(b' ', 500));
        input.extend(b"1\n1 0 0 0 1 0 0 0 1");
        let (o, out, err) = run_decompose(&input, true, 100);
        assert!(matches!(o, Outcome::Finished));
        assert_eq!(out.lines().count(), 2);
        assert!(
            err.starts_with("skipped: line 2: line is longer than 100 bytes\n"),
            "{err}"
        );
        // Exactly at the limit is fine, and so is the last line without `\n`.
        let mut exact = vec![b' '; 100 - 17];
        exact.extend(b"1 0 0 0 1 0 0 0 1");
        assert_eq!(exact.len(), 100);
        let (o, out, _) = run_decompose(&exact, false, 100);
        assert!(matches!(o, Outcome::Finished));
        assert_eq!(out.lines().count(), 1);
        exact.push(b'\n');
        let (o, out, _) = run_decompose(&exact, false, 100);
        assert!(matches!(o, Outcome::Finished));
        assert_eq!(out.lines().count(), 1);
    }

    #[test]
    fn invalid_utf8_is_a_line_error() {
        let (o, _, err) = run_decompose(b"1 0 0 0 1 0 0 0 \xff1\n", false, 100);
        assert!(matches!(o, Outcome::Invalid));
        assert!(
            err.starts_with("error: line 1: line is not valid UTF-8"),
            "{err}"
        );
    }

    /// A writer that accepts `room` bytes, then reports a broken pipe.
    struct Pipe {
        room: usize,
    }

    impl Write for Pipe {
        fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
            if self.room == 0 {
                return Err(io::Error::from(ErrorKind::BrokenPipe));
            }
            let n = buf.len().min(self.room);
            self.room -= n;
            Ok(n)
        }
        fn flush(&mut self) -> io::Result<()> {
            Ok(())
        }
    }

    #[test]
    fn broken_pipe_is_quiet() {
        let input = "0.1 0.2 0.3\n".repeat(1000);
        let mut err = Vec::new();
        let o = compose(
            XYZ,
            Cursor::new(input),
            Pipe { room: 100 },
            &mut err,
            Options::new(false),
        );
        assert!(matches!(o, Outcome::Closed));
        assert_eq!(o.exit_code(), 0);
        assert!(err.is_empty());
    }

    #[test]
    fn other_output_errors_are_reported() {
        struct Full;
        impl Write for Full {
            fn write(&mut self, _: &[u8]) -> io::Result<usize> {
                Err(io::Error::other("disk full"))
            }
            fn flush(&mut self) -> io::Result<()> {
                Ok(())
            }
        }
        let mut err = Vec::new();
        let o = compose(
            XYZ,
            Cursor::new("0 0 0\n"),
            Full,
            &mut err,
            Options::new(false),
        );
        assert!(matches!(o, Outcome::Failed));
        assert_eq!(
            String::from_utf8(err).unwrap(),
            "error: writing output: disk full\n"
        );
    }
}
