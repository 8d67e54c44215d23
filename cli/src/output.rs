//! Output safety: every output of a run checked before anything is read, regular files staged in temporary files and renamed into place only after all outputs were written, devices, FIFOs and standard output written directly.
//!
//! Why: writing a regular file in place truncates the old file first, so an
//! `--output` equal to the input destroyed the input, a `--plot` equal to
//! `--output` overwrote the CSV, a failing `--plot` left the CSV already
//! replaced and a full disk left a truncated file where the old one was.
//! Renaming over a path that is not a regular file is as bad the other
//! way: it replaced `/dev/null` with a regular file (as root), gave a
//! FIFO's reader nothing and hid `/dev/full`'s write error. So:
//!
//! - [`Outputs::prepare`], before the input is read: an output is standard
//!   output (`-`), a *direct* output (an existing path that is not a
//!   regular file: a device, a FIFO, or a path through `/proc/PID/fd`
//!   such as `/dev/stdout`), or a regular file (existing or new). A
//!   directory is refused; outputs that are the input or each other (by
//!   device and inode) are refused, as are two on standard output; every
//!   regular output gets its temporary file in its directory now (so an
//!   unwritable directory fails here), and every direct output is opened
//!   now (a FIFO waits here for its reader).
//! - [`Outputs::commit`], after everything is computed: first the regular
//!   outputs are written to their temporary files (a failure removes them
//!   and writes nothing else), then the direct outputs are written in
//!   order (their write and flush errors are errors; a closed pipe is
//!   not), then each old regular file is kept aside under a temporary name
//!   (a hard link, or a copy) and the new ones are renamed into place. If
//!   a rename fails, those already renamed are put back from the kept
//!   files and the message says so; the kept files are removed at the end.
//!
//! What a direct output has received cannot be taken back, which is why
//! direct outputs come after every regular output is complete and before
//! the renames: a FIFO's reader gets the data, and a failed direct write
//! still leaves every regular file as it was.

use std::fs::{self, File, OpenOptions};
use std::io::{self, BufWriter, ErrorKind, Write};
use std::path::{Component, Path, PathBuf};
use tempfile::{NamedTempFile, TempPath};

/// What identifies a file: its device and inode when it exists (so hard
/// links, symbolic links and `./a` vs `a` compare equal), else its
/// canonical directory joined with its name.
#[derive(Debug, PartialEq, Eq)]
enum Identity {
    Inode(u64, u64),
    Path(PathBuf),
}

fn identity(path: &Path) -> Result<Identity, String> {
    match fs::metadata(path) {
        Ok(m) => {
            #[cfg(unix)]
            {
                use std::os::unix::fs::MetadataExt;
                Ok(Identity::Inode(m.dev(), m.ino()))
            }
            #[cfg(not(unix))]
            {
                let _ = m;
                fs::canonicalize(path)
                    .map(Identity::Path)
                    .map_err(|e| format!("{}: {e}", path.display()))
            }
        }
        Err(e) if e.kind() == ErrorKind::NotFound => {
            let name = path
                .file_name()
                .ok_or_else(|| format!("{}: not a file name", path.display()))?;
            let dir = match path.parent() {
                Some(p) if !p.as_os_str().is_empty() => p,
                _ => Path::new("."),
            };
            let dir = fs::canonicalize(dir)
                .map_err(|e| format!("the directory of {}: {e}", path.display()))?;
            Ok(Identity::Path(dir.join(name)))
        }
        Err(e) => Err(format!("{}: {e}", path.display())),
    }
}

/// The identity of what standard output is connected to, if it is open.
fn stdout_identity() -> Option<Identity> {
    #[cfg(unix)]
    {
        use std::os::fd::AsFd;
        use std::os::unix::fs::MetadataExt;
        let fd = io::stdout().as_fd().try_clone_to_owned().ok()?;
        let m = File::from(fd).metadata().ok()?;
        Some(Identity::Inode(m.dev(), m.ino())).filter(|_| !is_char_device(&m))
    }
    #[cfg(not(unix))]
    {
        None
    }
}

/// Whether `m` is a character device (`/dev/null`, a terminal): two
/// outputs on one are written one after the other and harm nothing, so
/// they are not refused as the same file (a FIFO or pipe is: its reader
/// would get both outputs run together).
fn is_char_device(m: &fs::Metadata) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        m.file_type().is_char_device()
    }
    #[cfg(not(unix))]
    {
        let _ = m;
        false
    }
}

/// Whether `dir` (canonical) is a process's descriptor directory,
/// `/proc/PID/fd` or `/proc/PID/task/TID/fd`.
fn is_fd_dir(dir: &Path) -> bool {
    let parts: Vec<Component> = dir.components().collect();
    let name = |i: usize| parts.get(i).and_then(|c| c.as_os_str().to_str());
    matches!(parts.first(), Some(Component::RootDir))
        && name(1) == Some("proc")
        && match parts.len() {
            4 => name(3) == Some("fd"),
            6 => name(3) == Some("task") && name(5) == Some("fd"),
            _ => false,
        }
}

/// Whether `path`, or a symbolic link on the way from it to its target,
/// lies in a descriptor directory (`/dev/stdout`, `/dev/fd/3`,
/// `/proc/self/fd/1`): such a path names an open descriptor, which is
/// written, never renamed over, even when it is a regular file (a shell's
/// `>> log` must be appended to, not replaced).
fn through_a_descriptor(path: &Path) -> bool {
    let mut p = path.to_path_buf();
    // A bound on the links followed, like the kernel's.
    for _ in 0..40 {
        let dir = match p.parent() {
            Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
            _ => PathBuf::from("."),
        };
        let Ok(dir) = fs::canonicalize(&dir) else {
            return false;
        };
        if is_fd_dir(&dir) {
            return true;
        }
        match fs::read_link(&p) {
            Ok(t) => p = if t.is_absolute() { t } else { dir.join(t) },
            Err(_) => return false,
        }
    }
    false
}

/// Refuses an output that is the input file or another output (`outputs`:
/// the option's name and path), comparing files by identity, not by the
/// path's spelling.
#[cfg(test)]
fn check_distinct(input: &Path, outputs: &[(&str, &Path)]) -> Result<(), String> {
    let ids = outputs
        .iter()
        .map(|&(flag, path)| {
            Ok((
                flag.to_string(),
                path.display().to_string(),
                identity(path)?,
            ))
        })
        .collect::<Result<Vec<_>, String>>()?;
    distinct(Some(input), &ids)
}

/// The check of [`check_distinct`] on identities already known (`None`:
/// unknown, e.g. a closed standard output).
fn distinct<I: std::borrow::Borrow<Identity>>(
    input: Option<&Path>,
    outputs: &[(String, String, I)],
) -> Result<(), String> {
    let input_id = input.and_then(|i| identity(i).ok());
    for (k, (flag, shown, id)) in outputs.iter().enumerate() {
        if input_id.as_ref() == Some(id.borrow()) {
            return Err(format!(
                "{flag} {shown} is the input file; refusing to overwrite it"
            ));
        }
        if let Some((other, other_shown, _)) = outputs[..k]
            .iter()
            .find(|(_, _, i)| i.borrow() == id.borrow())
        {
            return Err(format!(
                "{flag} {shown} and {other} {other_shown} are the same file; give two different files"
            ));
        }
    }
    Ok(())
}

/// Where one output goes.
enum Sink {
    /// Standard output.
    Stdout,
    /// An existing path that is not a regular file, or one through an open
    /// descriptor: written in place.
    Direct(File),
    /// A regular file (or a new one): written to `tmp`, renamed over
    /// `target` (a symbolic link's target, so the link is kept).
    Staged { tmp: NamedTempFile, target: PathBuf },
}

/// One output: the option that names it, how messages show it, its sink.
struct Slot {
    flag: String,
    shown: String,
    sink: Sink,
}

/// Every output of a run, checked and opened by [`Outputs::prepare`] and
/// written by [`Outputs::commit`]; dropped without a commit, it removes its
/// temporary files and replaces nothing.
pub struct Outputs {
    slots: Vec<Slot>,
}

/// How [`Outputs::prepare`] classified a path before opening anything.
enum Kind {
    Stdout,
    Direct { path: PathBuf, append: bool },
    Regular { target: PathBuf },
}

impl Outputs {
    /// Checks and prepares the outputs `requests` (the option's name, and
    /// its path: `-` is standard output, `None` standard output by default)
    /// against `input` and each other, before anything is read or written:
    /// see the [module documentation](self).
    pub fn prepare(
        input: Option<&Path>,
        requests: &[(&str, Option<&Path>)],
    ) -> Result<Outputs, String> {
        let mut kinds = Vec::with_capacity(requests.len());
        let mut ids: Vec<(String, String, Option<Identity>)> = Vec::new();
        let mut on_stdout: Option<String> = None;
        for &(flag, path) in requests {
            let (shown, kind, id) = match path {
                None => ("(standard output)".to_string(), Kind::Stdout, None),
                Some(p) if p.as_os_str() == "-" => {
                    ("- (standard output)".to_string(), Kind::Stdout, None)
                }
                Some(p) => {
                    let shown = p.display().to_string();
                    let (kind, id) = classify(flag, p)?;
                    (shown, kind, id)
                }
            };
            let id = match kind {
                Kind::Stdout => {
                    let named = format!("{flag} {shown}");
                    if let Some(other) = &on_stdout {
                        return Err(format!(
                            "{named} and {other} both write to standard output; give a file for one of them"
                        ));
                    }
                    on_stdout = Some(named);
                    stdout_identity()
                }
                _ => id,
            };
            ids.push((flag.to_string(), shown, id));
            kinds.push(kind);
        }
        // Only identities that are known take part (a closed stdout has none).
        let known: Vec<(String, String, &Identity)> = ids
            .iter()
            .filter_map(|(f, s, i)| i.as_ref().map(|i| (f.clone(), s.clone(), i)))
            .collect();
        distinct(input, &known)?;
        // Temporary files first (an unwritable directory fails before any
        // FIFO is opened), then the direct outputs.
        let mut sinks: Vec<Option<Sink>> = Vec::with_capacity(kinds.len());
        for ((flag, shown, _), kind) in ids.iter().zip(&kinds) {
            sinks.push(match kind {
                Kind::Regular { target } => Some(Sink::Staged {
                    tmp: temporary(flag, shown, target)?,
                    target: target.clone(),
                }),
                _ => None,
            });
        }
        for (((flag, shown, _), kind), sink) in ids.iter().zip(&kinds).zip(&mut sinks) {
            match kind {
                Kind::Stdout => *sink = Some(Sink::Stdout),
                Kind::Direct { path, append } => {
                    // Never created: it exists (a device, a FIFO, a
                    // descriptor); a path that vanished is an error, not
                    // a new regular file.
                    let f = OpenOptions::new()
                        .write(true)
                        .append(*append)
                        .open(path)
                        .map_err(|e| format!("opening {flag} {shown}: {e}"))?;
                    *sink = Some(Sink::Direct(f));
                }
                Kind::Regular { .. } => {}
            }
        }
        let slots = ids
            .into_iter()
            .zip(sinks)
            .filter_map(|((flag, shown, _), sink)| sink.map(|sink| Slot { flag, shown, sink }))
            .collect();
        Ok(Outputs { slots })
    }

    /// Writes every output through `write` (called with the output's index
    /// in the requests and its option name): regular outputs to their
    /// temporary files, then the direct outputs, then the regular files
    /// renamed into place (see the [module documentation](self)).
    pub fn commit(
        self,
        write: impl FnMut(usize, &str, &mut dyn Write) -> io::Result<()>,
    ) -> Result<(), String> {
        self.commit_with(write, |_, tmp, target| {
            tmp.persist(target).map_err(|e| e.error)
        })
    }

    /// [`Outputs::commit`] with the rename given (the tests inject a
    /// failing one): `rename(k, tmp, target)` for the k-th regular output.
    fn commit_with(
        self,
        mut write: impl FnMut(usize, &str, &mut dyn Write) -> io::Result<()>,
        mut rename: impl FnMut(usize, TempPath, &Path) -> io::Result<()>,
    ) -> Result<(), String> {
        // The regular outputs, to their temporary files.
        let mut staged: Vec<(String, TempPath, PathBuf)> = Vec::new();
        let mut direct: Vec<(usize, String, String, Sink)> = Vec::new();
        for (i, slot) in self.slots.into_iter().enumerate() {
            match slot.sink {
                Sink::Staged { mut tmp, target } => {
                    let keep = fs::metadata(&target).ok().map(|m| m.permissions());
                    let written = (|| {
                        let mut w = BufWriter::with_capacity(64 * 1024, tmp.as_file_mut());
                        write(i, &slot.flag, &mut w)?;
                        w.flush()?;
                        drop(w);
                        if let Some(p) = keep {
                            tmp.as_file().set_permissions(p)?;
                        }
                        tmp.as_file().sync_all()
                    })();
                    written.map_err(|e| format!("writing {}: {e}", slot.shown))?;
                    staged.push((
                        format!("{} {}", slot.flag, slot.shown),
                        tmp.into_temp_path(),
                        target,
                    ));
                }
                sink => direct.push((i, slot.flag, slot.shown, sink)),
            }
        }
        // The direct outputs, in order.
        for (i, flag, shown, sink) in direct {
            let result = match sink {
                Sink::Stdout => write_direct(io::stdout().lock(), |w| write(i, &flag, w)),
                Sink::Direct(f) => write_direct(f, |w| write(i, &flag, w)),
                Sink::Staged { .. } => Ok(()),
            };
            match result {
                Ok(()) => {}
                // The reader stopped reading (`| head`): not an error.
                Err(e) if e.kind() == ErrorKind::BrokenPipe => {}
                Err(e) => {
                    // The path alone, as the OS error names it: the option
                    // is the one the user gave with that path.
                    let what = if shown.starts_with('(') {
                        format!("standard output ({flag})")
                    } else {
                        shown.clone()
                    };
                    return Err(format!("writing {what}: {e}"));
                }
            }
        }
        // Every old regular file kept aside before the first rename.
        let mut backups: Vec<Option<TempPath>> = Vec::with_capacity(staged.len());
        for (what, _, target) in &staged {
            backups.push(
                keep_aside(target).map_err(|e| {
                    format!("{what}: keeping the old file before replacing it: {e}")
                })?,
            );
        }
        let mut replaced: Vec<(PathBuf, Option<TempPath>)> = Vec::new();
        for (k, ((_, tmp, target), backup)) in staged.into_iter().zip(backups).enumerate() {
            if let Err(e) = rename(k, tmp, &target) {
                return Err(format!(
                    "replacing {}: {e}; {}",
                    target.display(),
                    roll_back(replaced)
                ));
            }
            replaced.push((target, backup));
        }
        // Success: the kept old files are removed as `replaced` is dropped.
        Ok(())
    }
}

/// Classifies an existing or new path `p` of option `flag`.
fn classify(flag: &str, p: &Path) -> Result<(Kind, Option<Identity>), String> {
    let shown = p.display();
    match fs::metadata(p) {
        Ok(m) if m.is_dir() => Err(format!("{flag} {shown} is a directory; give a file name")),
        Ok(m) => {
            let id = Some(identity(p)?).filter(|_| !is_char_device(&m));
            let descriptor = through_a_descriptor(p);
            if m.is_file() && !descriptor {
                // Through a symbolic link: replace the file it points to,
                // not the link.
                let target = match fs::symlink_metadata(p) {
                    Ok(l) if l.file_type().is_symlink() => {
                        fs::canonicalize(p).map_err(|e| format!("{flag} {shown}: {e}"))?
                    }
                    _ => p.to_path_buf(),
                };
                Ok((Kind::Regular { target }, id))
            } else {
                // A regular file reached through a descriptor is appended
                // to (a shell's `>` has emptied it, a `>>` wants the end).
                Ok((
                    Kind::Direct {
                        path: p.to_path_buf(),
                        append: m.is_file(),
                    },
                    id,
                ))
            }
        }
        Err(e) if e.kind() == ErrorKind::NotFound => {
            let id = identity(p).map_err(|e| format!("{flag} {e}"))?;
            match fs::symlink_metadata(p) {
                Ok(l) if l.file_type().is_symlink() => Err(format!(
                    "{flag} {shown} is a symbolic link to a file that does not exist"
                )),
                _ => Ok((
                    Kind::Regular {
                        target: p.to_path_buf(),
                    },
                    Some(id),
                )),
            }
        }
        Err(e) => Err(format!("{flag} {shown}: {e}")),
    }
}

/// The temporary file for `target`, in its directory (so the final rename
/// stays on one file system and is atomic).
fn temporary(flag: &str, shown: &str, target: &Path) -> Result<NamedTempFile, String> {
    let dir = parent(target);
    let mut builder = tempfile::Builder::new();
    builder.prefix(".rotseq-").suffix(".tmp");
    // A new file gets the usual mode (0666 less the umask), not tempfile's
    // private 0600; a replaced file keeps its own (set at commit).
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(fs::Permissions::from_mode(0o666));
    }
    builder.tempfile_in(&dir).map_err(|e| {
        format!(
            "{flag} {shown}: creating a temporary file in {}: {e}",
            dir.display()
        )
    })
}

fn parent(path: &Path) -> PathBuf {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// Writes to a direct output through a buffer and flushes it, so a full
/// device's error is seen.
fn write_direct<W: Write>(
    sink: W,
    write: impl FnOnce(&mut dyn Write) -> io::Result<()>,
) -> io::Result<()> {
    let mut w = BufWriter::with_capacity(64 * 1024, sink);
    write(&mut w)?;
    w.flush()
}

/// The old content of `target` under a temporary name in its directory (a
/// hard link, or a copy where links are not possible), removed when
/// dropped; `None` when there is no old file.
fn keep_aside(target: &Path) -> io::Result<Option<TempPath>> {
    match fs::symlink_metadata(target) {
        Ok(m) if m.is_file() => {}
        Ok(_) => return Ok(None),
        Err(e) if e.kind() == ErrorKind::NotFound => return Ok(None),
        Err(e) => return Err(e),
    }
    let dir = parent(target);
    let mut builder = tempfile::Builder::new();
    builder.prefix(".rotseq-").suffix(".old");
    match builder.make_in(&dir, |p| fs::hard_link(target, p)) {
        Ok(f) => Ok(Some(f.into_temp_path())),
        Err(_) => {
            let mut copy = builder.tempfile_in(&dir)?;
            io::copy(&mut File::open(target)?, copy.as_file_mut())?;
            copy.as_file()
                .set_permissions(fs::metadata(target)?.permissions())?;
            copy.as_file().sync_all()?;
            Ok(Some(copy.into_temp_path()))
        }
    }
}

/// Puts back the old content of the outputs already renamed (removes the
/// ones that were new) and says what happened to each.
fn roll_back(replaced: Vec<(PathBuf, Option<TempPath>)>) -> String {
    if replaced.is_empty() {
        return "nothing was replaced".into();
    }
    let mut restored = Vec::new();
    let mut lost = Vec::new();
    for (target, backup) in replaced.into_iter().rev() {
        let result = match backup {
            Some(old) => old.persist(&target).map_err(|e| {
                let kept = e.path.keep().map(|p| p.display().to_string());
                format!(
                    "{} could not be put back ({}): it holds the new output, the old one is in {}",
                    target.display(),
                    e.error,
                    kept.unwrap_or_else(|_| "nothing".into())
                )
            }),
            None => fs::remove_file(&target).map_err(|e| {
                format!(
                    "{} (new) could not be removed ({e}): it holds the new output",
                    target.display()
                )
            }),
        };
        match result {
            Ok(()) => restored.push(target.display().to_string()),
            Err(m) => lost.push(m),
        }
    }
    let mut msg = String::new();
    if !restored.is_empty() {
        msg = format!(
            "put back as they were: {}",
            restored.into_iter().rev().collect::<Vec<_>>().join(", ")
        );
    }
    if !lost.is_empty() {
        if !msg.is_empty() {
            msg.push_str("; ");
        }
        msg.push_str("replaced: ");
        msg.push_str(&lost.join("; "));
    }
    msg
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn identity_not_spelling() {
        let dir = tempfile::tempdir().unwrap();
        let input = dir.path().join("in.c3d");
        fs::write(&input, b"x").unwrap();
        let dotted = dir.path().join(".").join("in.c3d");
        let e = check_distinct(&input, &[("--output", &dotted)]).unwrap_err();
        assert!(e.contains("is the input file"), "{e}");
        #[cfg(unix)]
        {
            let link = dir.path().join("link");
            std::os::unix::fs::symlink(&input, &link).unwrap();
            assert!(check_distinct(&input, &[("--plot", &link)]).is_err());
            let hard = dir.path().join("hard");
            fs::hard_link(&input, &hard).unwrap();
            assert!(check_distinct(&input, &[("--plot", &hard)]).is_err());
        }
        // Two spellings of one file that does not exist yet.
        let a = dir.path().join("a.csv");
        let b = dir.path().join("sub").join("..").join("a.csv");
        fs::create_dir(dir.path().join("sub")).unwrap();
        let e = check_distinct(&input, &[("--output", &a), ("--plot", &b)]).unwrap_err();
        assert!(e.contains("are the same file"), "{e}");
        let c = dir.path().join("c.svg");
        assert!(check_distinct(&input, &[("--output", &a), ("--plot", &c)]).is_ok());
    }

    /// Writes `content[i]` to output i.
    fn contents<'a>(
        content: &'a [&'a [u8]],
    ) -> impl FnMut(usize, &str, &mut dyn Write) -> io::Result<()> + 'a {
        move |i, _, w| w.write_all(content[i])
    }

    #[test]
    fn nothing_is_replaced_until_commit_and_a_failure_keeps_the_old_file() {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("out.csv");
        let plot = dir.path().join("out.svg");
        fs::write(&out, b"old").unwrap();
        let outputs = Outputs::prepare(
            None,
            &[
                ("--output", Some(out.as_path())),
                ("--plot", Some(plot.as_path())),
            ],
        )
        .unwrap();
        assert_eq!(fs::read(&out).unwrap(), b"old");
        let e = outputs
            .commit(|i, _, w| {
                if i == 0 {
                    w.write_all(b"new")
                } else {
                    Err(io::Error::other("disk full"))
                }
            })
            .unwrap_err();
        assert!(
            e.contains(&format!("writing {}", plot.display())) && e.contains("disk full"),
            "{e}"
        );
        assert_eq!(fs::read(&out).unwrap(), b"old");
        assert!(!plot.exists());
        let leftovers = fs::read_dir(dir.path()).unwrap().count();
        assert_eq!(leftovers, 1, "temporary files are removed");
        // Dropped without a commit: nothing replaced, nothing left.
        let outputs = Outputs::prepare(None, &[("--output", Some(out.as_path()))]).unwrap();
        assert_eq!(fs::read_dir(dir.path()).unwrap().count(), 2);
        drop(outputs);
        assert_eq!(fs::read_dir(dir.path()).unwrap().count(), 1);
        let outputs = Outputs::prepare(
            None,
            &[
                ("--output", Some(out.as_path())),
                ("--plot", Some(plot.as_path())),
            ],
        )
        .unwrap();
        outputs.commit(contents(&[b"new", b"<svg"])).unwrap();
        assert_eq!(fs::read(&out).unwrap(), b"new");
        assert_eq!(fs::read(&plot).unwrap(), b"<svg");
        assert_eq!(
            fs::read_dir(dir.path()).unwrap().count(),
            2,
            "no kept file left"
        );
    }

    #[test]
    fn a_rename_failing_midway_puts_the_replaced_files_back() {
        let dir = tempfile::tempdir().unwrap();
        let a = dir.path().join("a.csv");
        let b = dir.path().join("b.svg");
        let c = dir.path().join("c.svg");
        fs::write(&a, b"old a").unwrap();
        // b is new; c exists and is the one whose rename fails.
        fs::write(&c, b"old c").unwrap();
        let requests = [
            ("--output", Some(a.as_path())),
            ("--plot", Some(b.as_path())),
            ("--plot-velocity", Some(c.as_path())),
        ];
        let outputs = Outputs::prepare(None, &requests).unwrap();
        let mut renamed = Vec::new();
        let e = outputs
            .commit_with(
                contents(&[b"new a", b"new b", b"new c"]),
                |k, tmp, target| {
                    if k == 2 {
                        // Both earlier renames are done: the new content is in place.
                        assert_eq!(fs::read(&a).unwrap(), b"new a");
                        assert_eq!(fs::read(&b).unwrap(), b"new b");
                        return Err(io::Error::other("injected failure"));
                    }
                    renamed.push(target.to_path_buf());
                    tmp.persist(target).map_err(|e| e.error)
                },
            )
            .unwrap_err();
        assert_eq!(renamed, [a.clone(), b.clone()]);
        assert_eq!(fs::read(&a).unwrap(), b"old a", "{e}");
        assert!(!b.exists(), "the new file is removed again: {e}");
        assert_eq!(fs::read(&c).unwrap(), b"old c");
        assert!(
            e.starts_with(&format!(
                "replacing {}: injected failure; put back as they were: ",
                c.display()
            )),
            "{e}"
        );
        assert!(
            e.contains(&a.display().to_string()) && e.contains(&b.display().to_string()),
            "{e}"
        );
        let names: Vec<String> = fs::read_dir(dir.path())
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        assert_eq!(names.len(), 2, "no temporary or kept file left: {names:?}");

        // The first rename failing: nothing was replaced.
        let outputs = Outputs::prepare(None, &requests).unwrap();
        let e = outputs
            .commit_with(contents(&[b"1", b"2", b"3"]), |_, _, _| {
                Err(io::Error::other("injected"))
            })
            .unwrap_err();
        assert!(e.ends_with("injected; nothing was replaced"), "{e}");
        assert_eq!(fs::read(&a).unwrap(), b"old a");
    }

    #[test]
    fn directories_and_missing_directories_are_refused_before_anything_is_written() {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("out.csv");
        fs::write(&out, b"old").unwrap();
        let sub = dir.path().join("files");
        fs::create_dir(&sub).unwrap();
        let e = Outputs::prepare(
            None,
            &[
                ("--output", Some(out.as_path())),
                ("--plot", Some(sub.as_path())),
            ],
        )
        .err()
        .unwrap();
        assert_eq!(
            e,
            format!("--plot {} is a directory; give a file name", sub.display())
        );
        let nowhere = dir.path().join("no-such-dir").join("p.svg");
        let e = Outputs::prepare(
            None,
            &[
                ("--output", Some(out.as_path())),
                ("--plot", Some(nowhere.as_path())),
            ],
        )
        .err()
        .unwrap();
        assert!(e.starts_with("--plot the directory of "), "{e}");
        assert_eq!(fs::read(&out).unwrap(), b"old");
        assert_eq!(
            fs::read_dir(dir.path()).unwrap().count(),
            2,
            "no temporary file"
        );
    }

    #[test]
    fn two_outputs_on_standard_output_are_refused() {
        let dash = Path::new("-");
        let e = Outputs::prepare(None, &[("--output", None), ("--plot", Some(dash))])
            .err()
            .unwrap();
        assert_eq!(
            e,
            "--plot - (standard output) and --output (standard output) both write to standard output; give a file for one of them"
        );
        assert!(
            Outputs::prepare(None, &[("--output", Some(dash)), ("--plot", Some(dash))]).is_err()
        );
        assert!(Outputs::prepare(None, &[("--output", Some(dash))]).is_ok());
    }

    #[test]
    fn descriptor_directories() {
        assert!(is_fd_dir(Path::new("/proc/123/fd")));
        assert!(is_fd_dir(Path::new("/proc/123/task/124/fd")));
        assert!(!is_fd_dir(Path::new("/proc/123")));
        assert!(!is_fd_dir(Path::new("/home/proc/1/fd")));
        assert!(!is_fd_dir(Path::new("/dev")));
        let dir = tempfile::tempdir().unwrap();
        let f = dir.path().join("f");
        fs::write(&f, b"").unwrap();
        assert!(!through_a_descriptor(&f));
        #[cfg(target_os = "linux")]
        {
            assert!(through_a_descriptor(Path::new("/dev/stdout")));
            assert!(through_a_descriptor(Path::new("/proc/self/fd/1")));
            assert!(!through_a_descriptor(Path::new("/dev/null")));
        }
    }
}
