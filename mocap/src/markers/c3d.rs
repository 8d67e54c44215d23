//! The bounded C3D reader behind [`load`](super::load): header and parameter section checked against the file's length, then the 3D points one frame at a time.
//!
//! Our own reader rather than a general C3D crate because the crate we
//! used (`c3dio`) allocated from header values before checking them (a
//! 6-byte header edit made it ask for 103 GB) and reads the analog data we
//! never use. This one reads the 512-byte header, the parameter section
//! (at most 255 blocks, checked against the file's length before it is
//! read) and, of the data section, only the points: one frame's bytes at a
//! time, keeping the markers asked for. Nothing is allocated from a count
//! before the file is known to hold what the count implies.
//!
//! Layout (C3D User Guide, c3d.org): header words are 16-bit, in the
//! byte order of the processor named in the parameter section's fourth
//! byte (84 Intel, 85 DEC, 86 SGI/MIPS). Word 1: parameter block (byte 1)
//! and the signature 0x50 (byte 2); 2: points per frame; 3: analog
//! samples per frame (all channels); 4, 5: first and last frame; 7-8:
//! scale (negative: floating-point data); 9: first block of the data
//! section; 10: analog samples per channel per frame; 11-12: frame rate.
//! A frame is, for each point, x, y, z and a residual word (4 words), then
//! the analog samples; a word is an i16 (integer data, times |scale|) or
//! an f32.

use super::{MarkerError, Trial, resolve, trim_label};
use nalgebra::Vector3;
use std::collections::HashMap;
use std::fmt;
use std::io::{self, Read, Seek, SeekFrom};
use std::path::Path;

/// What is wrong with a C3D file, naming the field and its value.
#[derive(Clone, Debug, PartialEq)]
pub enum C3dError {
    /// Shorter than its 512-byte header (or than what the header points to).
    TooShort {
        /// What the file is too short to hold.
        what: &'static str,
        /// Bytes it would need.
        needed: u64,
        /// The file's length.
        len: u64,
    },
    /// A header or parameter field with a value that cannot be right.
    Field {
        /// The field (`header word 9 (data start block)`, `POINT:SCALE`, ...).
        field: &'static str,
        /// Its value, as read.
        value: String,
        /// Why it cannot be right.
        why: &'static str,
    },
    /// Two fields that must agree and do not.
    Mismatch {
        /// The first field.
        a: &'static str,
        /// Its value.
        a_value: i64,
        /// The second field.
        b: &'static str,
        /// Its value.
        b_value: i64,
    },
    /// The parameter section is malformed at a byte offset in the file.
    Parameters {
        /// Byte offset (from the start of the file).
        offset: u64,
        /// What is wrong there.
        why: &'static str,
    },
}

impl fmt::Display for C3dError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            C3dError::TooShort { what, needed, len } => write!(
                f,
                "{len} bytes long, too short for {what} ({needed} bytes needed)"
            ),
            C3dError::Field { field, value, why } => write!(f, "{field} is {value}: {why}"),
            C3dError::Mismatch {
                a,
                a_value,
                b,
                b_value,
            } => write!(f, "{a} is {a_value} but {b} is {b_value}; they must agree"),
            C3dError::Parameters { offset, why } => {
                write!(f, "parameter section, byte {offset}: {why}")
            }
        }
    }
}

impl std::error::Error for C3dError {}

/// Byte order and float format of a file.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Processor {
    Intel,
    Dec,
    Mips,
}

impl Processor {
    fn u16(self, b: [u8; 2]) -> u16 {
        match self {
            Processor::Intel | Processor::Dec => u16::from_le_bytes(b),
            Processor::Mips => u16::from_be_bytes(b),
        }
    }

    fn i16(self, b: [u8; 2]) -> i16 {
        self.u16(b) as i16
    }

    fn f32(self, b: [u8; 4]) -> f32 {
        match self {
            Processor::Intel => f32::from_le_bytes(b),
            Processor::Mips => f32::from_be_bytes(b),
            // VAX F-float: the two 16-bit halves swapped and an exponent
            // bias 2 above IEEE's, i.e. four times the value; 0 exponent
            // bits mean 0 whatever the rest.
            Processor::Dec => {
                let v = f32::from_le_bytes([b[2], b[3], b[0], b[1]]);
                if b[1] & 0x7f == 0 && b[0] & 0x80 == 0 {
                    0.0
                } else {
                    v / 4.0
                }
            }
        }
    }
}

/// One parameter's record: its type, dimensions and data bytes (within
/// the parameter section).
struct Param<'a> {
    group: u8,
    name: String,
    kind: i8,
    dims: Vec<usize>,
    data: &'a [u8],
}

/// The parameters rotseq reads, from the parameter section `s` (which
/// starts at byte `base` of the file). Walks the records from byte 4,
/// each pointing forward to the next; every length is checked against
/// the section, so the walk is linear and allocates at most the section's
/// size.
fn parameters(s: &[u8], base: u64, proc_: Processor) -> Result<Vec<(String, Param<'_>)>, C3dError> {
    let bad = |at: usize, why| C3dError::Parameters {
        offset: base + at as u64,
        why,
    };
    // Group ids as magnitudes: -128 has no i8 negation (found by fuzzing).
    let mut groups: Vec<(u8, String)> = Vec::new();
    let mut params: Vec<Param<'_>> = Vec::new();
    let mut p = 4;
    while p + 2 <= s.len() {
        let nlen = usize::from((s[p] as i8).unsigned_abs());
        let id = s[p + 1] as i8;
        if nlen == 0 || id == 0 {
            break;
        }
        let name_end = p + 2 + nlen;
        let name = s
            .get(p + 2..name_end)
            .ok_or_else(|| bad(p, "a name runs past the end of the section"))?;
        let name = String::from_utf8_lossy(name).trim().to_ascii_uppercase();
        let off_bytes = s
            .get(name_end..name_end + 2)
            .ok_or_else(|| bad(p, "a record runs past the end of the section"))?;
        let next = usize::from(proc_.u16([off_bytes[0], off_bytes[1]]));
        if id < 0 {
            groups.push((id.unsigned_abs(), name));
        } else {
            let q = name_end + 2;
            let head = s
                .get(q..q + 2)
                .ok_or_else(|| bad(p, "a parameter runs past the end of the section"))?;
            let kind = head[0] as i8;
            let ndims = usize::from(head[1]);
            let size = match kind {
                -1 | 1 => 1,
                2 => 2,
                4 => 4,
                _ => return Err(bad(q, "a parameter type byte is not -1, 1, 2 or 4")),
            };
            let dims: Vec<usize> = s
                .get(q + 2..q + 2 + ndims)
                .ok_or_else(|| {
                    bad(
                        p,
                        "a parameter's dimensions run past the end of the section",
                    )
                })?
                .iter()
                .map(|&d| usize::from(d))
                .collect();
            // At most 255^ndims elements: checked, and against the section.
            let count = dims
                .iter()
                .try_fold(1usize, |a, &d| a.checked_mul(d))
                .and_then(|c| c.checked_mul(size))
                .filter(|&n| n <= s.len())
                .ok_or_else(|| bad(q, "a parameter's data is larger than the section"))?;
            let start = q + 2 + ndims;
            let data = s
                .get(start..start + count)
                .ok_or_else(|| bad(p, "a parameter's data runs past the end of the section"))?;
            params.push(Param {
                group: id.unsigned_abs(),
                name,
                kind,
                dims,
                data,
            });
        }
        if next == 0 {
            break;
        }
        let to = name_end + next;
        if to <= p {
            return Err(bad(p, "a record points backwards"));
        }
        p = to;
    }
    // Group names by id (the first record of an id wins), so naming the
    // parameters is linear.
    let mut names: Vec<Option<String>> = vec![None; 129];
    for (id, name) in groups {
        group_step();
        names[usize::from(id)].get_or_insert(name);
    }
    Ok(params
        .into_iter()
        .filter_map(|prm| {
            group_step();
            Some((names[usize::from(prm.group)].clone()?, prm))
        })
        .collect())
}

// Group-table steps taken while naming parameters (an entry written or
// looked up), counted in tests only, so that the naming is checked to be
// linear by count rather than by the clock.
#[cfg(test)]
thread_local! {
    static GROUP_STEPS: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
}

/// One step over the group table: counted in tests, nothing otherwise.
#[inline(always)]
fn group_step() {
    #[cfg(test)]
    GROUP_STEPS.with(|n| n.set(n.get() + 1));
}

impl Param<'_> {
    /// The first element as an integer (16-bit values as stored, signed).
    fn int(&self, proc_: Processor) -> Option<i64> {
        match self.kind {
            1 => self.data.first().map(|&b| i64::from(b)),
            2 if self.data.len() >= 2 => Some(i64::from(proc_.i16([self.data[0], self.data[1]]))),
            4 if self.data.len() >= 4 => {
                let v = proc_.f32(self.data[..4].try_into().ok()?);
                (v.is_finite() && v.fract() == 0.0).then_some(v as i64)
            }
            _ => None,
        }
    }

    /// A character array's strings (first dimension the length), trimmed.
    fn strings(&self) -> Vec<String> {
        if self.kind != -1 {
            return Vec::new();
        }
        let len = self.dims.first().copied().unwrap_or(0);
        if len == 0 {
            return Vec::new();
        }
        self.data
            .chunks(len)
            .map(|c| trim_label(&String::from_utf8_lossy(c)).to_string())
            .collect()
    }
}

/// Whether a point is missing by its fourth (residual) word, as read:
/// the word is 16 bits, camera mask in the high byte, residual in the low
/// byte, and its top bit (a negative i16) marks a point no camera
/// reconstructed. Floating-point files store the 16-bit word as a float,
/// some writers as the unsigned value: the c3d.org sample has 32753.0
/// (0x7ff1, cameras 0x7f, residual 241) for a valid point and 65535.0
/// (0xffff) for an invalid one, others -1.0. So the float is rounded and
/// its low 16 bits tested; a value outside the range of 16 bits (or NaN)
/// is corrupt and the point missing. A point whose coordinates are not
/// finite (a corrupt float) is missing too, never a NaN in the output.
fn residual_missing(word: f64) -> bool {
    let r = word.round();
    if !(-32768.0..=65535.0).contains(&r) {
        return true;
    }
    (r as i32 as u16) & 0x8000 != 0
}

/// Reads the whole of `buf` from `r` at `offset`.
fn read_at<R: Read + Seek>(r: &mut R, offset: u64, buf: &mut [u8]) -> io::Result<()> {
    r.seek(SeekFrom::Start(offset))?;
    r.read_exact(buf)
}

/// Reads `wanted` from the C3D file `r` of `len` bytes (named `path`).
pub(super) fn read<R: Read + Seek>(
    path: &Path,
    r: R,
    len: u64,
    wanted: &[String],
) -> Result<Trial, MarkerError> {
    read_points(path, r, len, Select::Wanted(wanted)).map(|(trial, _)| trial)
}

/// Which points [`read_points`] reads.
pub(super) enum Select<'a> {
    /// These labels, resolved as [`super::load`] resolves them.
    Wanted(&'a [String]),
    /// Every point, in file order, under its label (trimmed); labels that
    /// occur twice are kept twice.
    All,
}

/// Reads the points `select` names from the C3D file `r` of `len` bytes
/// (named `path`), with the header's frame rate in Hz.
pub(super) fn read_points<R: Read + Seek>(
    path: &Path,
    mut r: R,
    len: u64,
    select: Select<'_>,
) -> Result<(Trial, f64), MarkerError> {
    let c3d = |error| MarkerError::C3d {
        path: path.to_path_buf(),
        error,
    };
    let io_err = |error| MarkerError::Io {
        path: path.to_path_buf(),
        error,
    };
    if len < 512 {
        return Err(c3d(C3dError::TooShort {
            what: "the 512-byte header",
            needed: 512,
            len,
        }));
    }
    let mut h = [0u8; 512];
    read_at(&mut r, 0, &mut h).map_err(io_err)?;
    if h[1] != 0x50 {
        return Err(c3d(C3dError::Field {
            field: "header byte 2 (signature)",
            value: format!("0x{:02x}", h[1]),
            why: "a C3D file has 0x50",
        }));
    }
    let param_block = u64::from(h[0]);
    if param_block < 2 {
        return Err(c3d(C3dError::Field {
            field: "header byte 1 (parameter block)",
            value: param_block.to_string(),
            why: "the parameters follow the header, in block 2 or later",
        }));
    }
    let base = (param_block - 1) * 512;
    if base + 4 > len {
        return Err(c3d(C3dError::TooShort {
            what: "the parameter section the header points to",
            needed: base + 4,
            len,
        }));
    }
    let mut ph = [0u8; 4];
    read_at(&mut r, base, &mut ph).map_err(io_err)?;
    let proc_ = match ph[3] {
        84 => Processor::Intel,
        85 => Processor::Dec,
        86 => Processor::Mips,
        b => {
            return Err(c3d(C3dError::Field {
                field: "parameter section byte 4 (processor type)",
                value: b.to_string(),
                why: "must be 84 (Intel), 85 (DEC) or 86 (SGI/MIPS)",
            }));
        }
    };
    let blocks = u64::from(ph[2]).max(1);
    let section_len = blocks * 512;
    if base + section_len > len {
        return Err(c3d(C3dError::TooShort {
            what: "the parameter section its header announces",
            needed: base + section_len,
            len,
        }));
    }
    // At most 255 blocks of 512 bytes, and within the file (just checked).
    let mut section = vec![0u8; section_len as usize];
    read_at(&mut r, base, &mut section).map_err(io_err)?;
    let params = parameters(&section, base, proc_).map_err(c3d)?;
    // One hash map (the first of duplicate names wins): lookups stay O(1)
    // however many records a hostile section holds.
    let mut index: HashMap<(&str, &str), &Param<'_>> = HashMap::new();
    for (g, p) in &params {
        index.entry((g.as_str(), p.name.as_str())).or_insert(p);
    }
    let find = |group: &str, name: &str| index.get(&(group, name)).copied();

    let word = |i: usize| proc_.u16([h[2 * i - 2], h[2 * i - 1]]);
    let float_word = |i: usize| proc_.f32([h[2 * i - 2], h[2 * i - 1], h[2 * i], h[2 * i + 1]]);
    let points = i64::from(word(2));
    if let Some(used) = find("POINT", "USED").and_then(|p| p.int(proc_)) {
        // Written as a signed word; above 32767 it reads negative.
        let used = if used < 0 { used + 65536 } else { used };
        if used != points {
            return Err(c3d(C3dError::Mismatch {
                a: "header word 2 (points per frame)",
                a_value: points,
                b: "POINT:USED",
                b_value: used,
            }));
        }
    }
    let analog = i64::from(word(3));
    let per_channel = i64::from(word(10));
    if let Some(used) = find("ANALOG", "USED").and_then(|p| p.int(proc_)) {
        if used < 0 {
            return Err(c3d(C3dError::Field {
                field: "ANALOG:USED",
                value: used.to_string(),
                why: "a channel count cannot be negative",
            }));
        }
        // The header's samples per frame are the channels times the
        // samples per channel; the data layout depends on it.
        if per_channel > 0 && used * per_channel != analog {
            return Err(c3d(C3dError::Mismatch {
                a: "header word 3 (analog samples per frame)",
                a_value: analog,
                b: "ANALOG:USED x header word 10 (samples per channel)",
                b_value: used * per_channel,
            }));
        }
    }
    let first = i64::from(word(4));
    let last = i64::from(word(5));
    if last < first {
        return Err(c3d(C3dError::Mismatch {
            a: "header word 4 (first frame)",
            a_value: first,
            b: "header word 5 (last frame), which must not be less,",
            b_value: last,
        }));
    }
    let mut expected = (last - first + 1) as u64;
    // More than 65535 frames do not fit the header's 16-bit last frame:
    // writers then set it to 65535 and give the count in POINT:FRAMES (a
    // float, or a 16-bit word read unsigned).
    if last == 65535
        && let Some(p) = find("POINT", "FRAMES")
    {
        let n = match p.kind {
            4 if p.data.len() >= 4 => {
                let v = proc_.f32([p.data[0], p.data[1], p.data[2], p.data[3]]);
                (v.is_finite() && v >= 0.0 && v.fract() == 0.0).then_some(v as u64)
            }
            2 if p.data.len() >= 2 => Some(u64::from(proc_.u16([p.data[0], p.data[1]]))),
            _ => None,
        };
        if let Some(n) = n.filter(|&n| n > expected) {
            expected = n;
        }
    }
    let scale = float_word(7);
    if !scale.is_finite() || scale == 0.0 {
        return Err(c3d(C3dError::Field {
            field: "header words 7-8 (scale)",
            value: scale.to_string(),
            why: "must be finite and non-zero",
        }));
    }
    let float = scale < 0.0;
    let rate = float_word(11);
    if !rate.is_finite() || rate < 0.0 {
        return Err(c3d(C3dError::Field {
            field: "header words 11-12 (frame rate)",
            value: rate.to_string(),
            why: "must be finite and not negative",
        }));
    }
    let data_block = u64::from(word(9));
    if data_block < 2 || data_block <= param_block {
        return Err(c3d(C3dError::Field {
            field: "header word 9 (data start block)",
            value: data_block.to_string(),
            why: "the data follow the header and the parameters",
        }));
    }
    if let Some(start) = find("POINT", "DATA_START").and_then(|p| p.int(proc_)) {
        let start = if start < 0 { start + 65536 } else { start };
        if start != data_block as i64 {
            return Err(c3d(C3dError::Mismatch {
                a: "header word 9 (data start block)",
                a_value: data_block as i64,
                b: "POINT:DATA_START",
                b_value: start,
            }));
        }
    }
    let data_start = (data_block - 1) * 512;
    if data_start > len {
        return Err(c3d(C3dError::TooShort {
            what: "the data section the header points to",
            needed: data_start,
            len,
        }));
    }
    let word_bytes: u64 = if float { 4 } else { 2 };
    // At most (4 x 65535 + 65535) x 4 bytes: no overflow.
    let stride = (4 * points as u64 + analog as u64) * word_bytes;
    let present = (len - data_start).checked_div(stride).unwrap_or(expected);
    let rows = expected.min(present);

    // The labels: POINT:LABELS, then LABELS2, LABELS3, ... for files with
    // more than 255 points; the first `points` of them name the points.
    let mut labels: Vec<String> = Vec::new();
    for k in 1.. {
        let name = if k == 1 {
            "LABELS".to_string()
        } else {
            format!("LABELS{k}")
        };
        let Some(p) = find("POINT", &name) else {
            break;
        };
        let before = labels.len();
        labels.extend(p.strings());
        // An empty LABELSk ends the list: no run of empty records.
        if labels.len() == before {
            break;
        }
        if labels.len() >= points as usize {
            break;
        }
    }
    labels.truncate(points as usize);
    let (names, columns) = match select {
        Select::Wanted(wanted) => (
            wanted.to_vec(),
            resolve(path, wanted, &labels, |i| format!("point {}", i + 1))?,
        ),
        Select::All => {
            // A file with fewer labels than points: the rest are named by
            // number, as `point N` in the messages.
            let mut all = labels.clone();
            all.extend((all.len()..points as usize).map(|i| format!("point {}", i + 1)));
            let columns = (0..all.len()).collect();
            (all, columns)
        }
    };

    // Only now, with `rows` frames known to be in the file, allocate.
    let mut trial = Trial::with_capacity(&names, rows as usize);
    let mut frame = vec![0u8; if rows > 0 { stride as usize } else { 0 }];
    r.seek(SeekFrom::Start(data_start)).map_err(io_err)?;
    let scale = f64::from(scale.abs());
    for i in 0..rows {
        r.read_exact(&mut frame).map_err(io_err)?;
        let f = first + i as i64;
        trial.frames.push(f);
        trial
            .times
            .push((rate > 0.0).then(|| (f - 1) as f64 / f64::from(rate)));
        for (m, &c) in columns.iter().enumerate() {
            let at = c * 4 * word_bytes as usize;
            let p = &frame[at..at + 4 * word_bytes as usize];
            let (xyz, residual) = if float {
                let v = |k: usize| proc_.f32(p[4 * k..4 * k + 4].try_into().unwrap_or([0; 4]));
                ([v(0), v(1), v(2)].map(f64::from), f64::from(v(3)))
            } else {
                let v = |k: usize| proc_.i16([p[2 * k], p[2 * k + 1]]);
                (
                    [v(0), v(1), v(2)].map(|x| f64::from(x) * scale),
                    f64::from(v(3)),
                )
            };
            let point = (!residual_missing(residual) && xyz.iter().all(|x| x.is_finite()))
                .then(|| Vector3::new(xyz[0], xyz[1], xyz[2]));
            trial.points[m].push(point);
        }
    }
    if present < expected {
        return Err(MarkerError::Truncated {
            path: path.to_path_buf(),
            expected,
            present,
            partial: Box::new(trial),
        });
    }
    Ok((trial, f64::from(rate)))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A small C3D file: `labels` points, `frames` frames (point p of frame
    /// f at (f, p, 1), its residual word `w(f, p)`), no analog data;
    /// header last frame `last`, POINT:FRAMES `frames_param` if given.
    fn build(
        mips: bool,
        float: bool,
        labels: &[&str],
        frames: usize,
        last: u16,
        frames_param: Option<f32>,
        w: impl Fn(usize, usize) -> i16,
    ) -> Vec<u8> {
        let u16b = |v: u16| {
            if mips {
                v.to_be_bytes()
            } else {
                v.to_le_bytes()
            }
        };
        let f32b = |v: f32| {
            if mips {
                v.to_be_bytes()
            } else {
                v.to_le_bytes()
            }
        };
        let mut b = vec![0u8; 1024];
        b[0] = 2;
        b[1] = 0x50;
        let mut word =
            |i: usize, bytes: &[u8]| b[2 * i - 2..2 * i - 2 + bytes.len()].copy_from_slice(bytes);
        word(2, &u16b(labels.len() as u16));
        word(4, &u16b(1));
        word(5, &u16b(last));
        word(7, &f32b(if float { -0.1 } else { 0.5 }));
        word(9, &u16b(3));
        word(11, &f32b(100.0));
        let mut p = vec![1u8, 0x50, 1, if mips { 86 } else { 84 }];
        p.extend([5, 0xff]);
        p.extend(b"POINT");
        p.extend(u16b(3));
        p.push(0);
        p.extend([4, 1]);
        p.extend(b"USED");
        p.extend(u16b(7));
        p.extend([2, 0]);
        p.extend(u16b(labels.len() as u16));
        p.push(0);
        p.extend([6, 1]);
        p.extend(b"LABELS");
        p.extend(u16b(2 + 4 + 4 * labels.len() as u16 + 1));
        p.extend([0xff, 2, 4, labels.len() as u8]);
        for l in labels {
            let mut l = l.as_bytes().to_vec();
            l.resize(4, b' ');
            p.extend(l);
        }
        p.push(0);
        if let Some(n) = frames_param {
            p.extend([6, 1]);
            p.extend(b"FRAMES");
            p.extend(u16b(0));
            p.extend([4, 0]);
            p.extend(f32b(n));
            p.push(0);
        }
        b[512..512 + p.len()].copy_from_slice(&p);
        for f in 0..frames {
            for k in 0..labels.len() {
                let v = [f as f32, k as f32, 1.0];
                if float {
                    for x in v {
                        b.extend(f32b(x));
                    }
                    b.extend(f32b(f32::from(w(f, k))));
                } else {
                    for x in v {
                        b.extend(u16b((x / 0.5) as i16 as u16));
                    }
                    b.extend(u16b(w(f, k) as u16));
                }
            }
        }
        b
    }

    fn read_all(b: &[u8], wanted: &[&str]) -> Result<Trial, MarkerError> {
        let wanted: Vec<String> = wanted.iter().map(|s| s.to_string()).collect();
        read(
            Path::new("t.c3d"),
            std::io::Cursor::new(b),
            b.len() as u64,
            &wanted,
        )
    }

    #[test]
    fn integer_big_endian_files() {
        let b = build(true, false, &["A", "B"], 3, 3, None, |f, k| {
            if f == 1 && k == 1 { -1 } else { 5 }
        });
        let t = read_all(&b, &["B", "A"]).unwrap();
        assert_eq!(t.frames, [1, 2, 3]);
        assert_eq!(t.times[2], Some(0.02));
        assert_eq!(t.points[0][0], Some(Vector3::new(0.0, 1.0, 1.0)));
        assert_eq!(t.points[0][1], None, "residual word -1");
        assert_eq!(t.points[1][2], Some(Vector3::new(2.0, 0.0, 1.0)));
        // One frame short: truncated, with the two frames present.
        let cut = &b[..b.len() - 1];
        match read_all(cut, &["A"]) {
            Err(MarkerError::Truncated {
                expected: 3,
                present: 2,
                partial,
                ..
            }) => {
                assert_eq!(partial.frames, [1, 2]);
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn more_than_65535_frames_from_point_frames() {
        let n = 70_000;
        let b = build(false, true, &["A"], n, 65535, Some(n as f32), |_, _| 0);
        let t = read_all(&b, &["A"]).unwrap();
        assert_eq!(t.frames.len(), n);
        assert_eq!(
            t.points[0][n - 1],
            Some(Vector3::new((n - 1) as f64, 0.0, 1.0))
        );
        // POINT:FRAMES larger than the data: truncated, not an allocation.
        let b = build(false, true, &["A"], 10, 65535, Some(1e9), |_, _| 0);
        assert!(matches!(
            read_all(&b, &["A"]),
            Err(MarkerError::Truncated {
                expected: 1_000_000_000,
                present: 10,
                ..
            })
        ));
    }

    #[test]
    fn naming_parameters_takes_at_most_two_steps_a_record() {
        // 255 blocks of alternating one-letter groups and parameters
        // (about 8 700 of each): naming them by a scan of the groups for
        // each parameter was groups x parameters.
        let mut s = vec![0u8; 255 * 512];
        s[3] = 84;
        let mut p = 4;
        let mut k = 0u8;
        let mut records = 0;
        while p + 16 < s.len() {
            let id = 1 + k % 127;
            // Group: name `G`, offset 3, no description.
            s[p..p + 6].copy_from_slice(&[1, (-(id as i8)) as u8, b'G', 3, 0, 0]);
            p += 6;
            // Parameter of that group: name `P`, byte type, no dimensions.
            s[p..p + 9].copy_from_slice(&[1, id, b'P', 6, 0, 1, 0, 7, 0]);
            p += 9;
            k = k.wrapping_add(1);
            records += 2;
        }
        let before = GROUP_STEPS.with(|n| n.get());
        let params = parameters(&s, 512, Processor::Intel).unwrap();
        let steps = GROUP_STEPS.with(|n| n.get()) - before;
        assert_eq!(params.len(), records / 2);
        // Linear: at most two steps over the group table a record (one
        // is what the walk takes); a scan of the groups per parameter
        // takes dozens a parameter here.
        assert!(steps <= 2 * records, "{steps} steps for {records} records");
    }

    #[test]
    fn residual_rule() {
        assert!(
            !residual_missing(32753.0),
            "0x7ff1: valid, residual byte 241"
        );
        assert!(!residual_missing(0.0));
        assert!(residual_missing(65535.0), "0xffff");
        assert!(residual_missing(-1.0));
        assert!(residual_missing(40000.0), "top bit set");
        assert!(residual_missing(1e9));
        assert!(residual_missing(f64::NAN));
    }

    #[test]
    fn dec_and_mips_floats() {
        // 1.0: IEEE 0x3f800000; as a VAX F-float 0x40800000 with halves
        // swapped: bytes 80 40 00 00.
        assert_eq!(Processor::Dec.f32([0x80, 0x40, 0, 0]), 1.0);
        assert_eq!(Processor::Dec.f32([0, 0, 0, 0]), 0.0);
        assert_eq!(Processor::Mips.f32(1.5f32.to_be_bytes()), 1.5);
        assert_eq!(Processor::Mips.i16([0xff, 0xfe]), -2);
    }

    #[test]
    fn parameter_walk_is_bounded() {
        // A group and a parameter whose dimensions claim far more data
        // than the section holds.
        let mut s = vec![0u8; 512];
        s[3] = 84;
        let g = [5u8, 0xff, b'P', b'O', b'I', b'N', b'T', 3, 0, 0];
        s[4..14].copy_from_slice(&g);
        let prm = [4u8, 1, b'U', b'S', b'E', b'D', 10, 0, 2, 2, 255, 255];
        s[14..26].copy_from_slice(&prm);
        let e = parameters(&s, 512, Processor::Intel).err().unwrap();
        assert_eq!(
            e.to_string(),
            "parameter section, byte 534: a parameter's data is larger than the section"
        );
        // Group id -128 (byte 0x80): found by fuzzing, negating it overflowed.
        s[5] = 0x80;
        s[14..26].fill(0);
        let p = parameters(&s, 512, Processor::Intel).unwrap();
        assert!(p.is_empty());
    }
}
