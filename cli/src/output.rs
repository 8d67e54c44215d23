//! Output safety: output paths checked against the input and each other by file identity, every output staged in a temporary file and renamed into place only after all of them were written.
//!
//! Why: writing in place truncates the old file first, so an `--output`
//! equal to the input destroyed the input, a `--plot` equal to `--output`
//! overwrote the CSV, a failing `--plot` left the CSV already replaced and
//! a full disk left a truncated file where the old one was. Now a failure
//! at any point leaves every old file as it was (the temporary files are
//! removed when they are dropped), and the renames happen last.

use std::fs::{self, File};
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};
use tempfile::NamedTempFile;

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
        Err(e) if e.kind() == io::ErrorKind::NotFound => {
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

/// Refuses an output that is the input file or another output (`outputs`:
/// the option's name and path), comparing files by identity, not by the
/// path's spelling.
pub fn check_distinct(input: &Path, outputs: &[(&str, &Path)]) -> Result<(), String> {
    let input_id = identity(input).ok();
    let mut seen: Vec<(&str, &Path, Identity)> = Vec::new();
    for &(flag, path) in outputs {
        let id = identity(path)?;
        if input_id.as_ref() == Some(&id) {
            return Err(format!(
                "{flag} {} is the input file; refusing to overwrite it",
                path.display()
            ));
        }
        if let Some((other, other_path, _)) = seen.iter().find(|(_, _, i)| *i == id) {
            return Err(format!(
                "{flag} {} and {other} {} are the same file; give two different files",
                path.display(),
                other_path.display()
            ));
        }
        seen.push((flag, path, id));
    }
    Ok(())
}

/// Outputs written to temporary files, each in its target's directory (so
/// the final rename stays on one file system and is atomic).
#[derive(Default)]
pub struct Staged {
    files: Vec<(NamedTempFile, PathBuf)>,
}

impl Staged {
    /// Writes the output `path` (named `flag` in messages) to a temporary
    /// file through `write`; it replaces `path` only at [`Staged::commit`].
    pub fn stage(
        &mut self,
        flag: &str,
        path: &Path,
        write: impl FnOnce(&mut BufWriter<&mut File>) -> io::Result<()>,
    ) -> Result<(), String> {
        // Through a symbolic link: replace the file it points to, not the
        // link.
        let target = match fs::symlink_metadata(path) {
            Ok(m) if m.file_type().is_symlink() => {
                fs::canonicalize(path).map_err(|e| format!("{flag} {}: {e}", path.display()))?
            }
            _ => path.to_path_buf(),
        };
        let dir = match target.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        let mut builder = tempfile::Builder::new();
        builder.prefix(".rotseq-").suffix(".tmp");
        // A new file gets the usual mode (0666 less the umask), not
        // tempfile's private 0600; a replaced file keeps its own.
        let keep = fs::metadata(&target).ok().map(|m| m.permissions());
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            builder.permissions(fs::Permissions::from_mode(0o666));
        }
        let mut tmp = builder.tempfile_in(&dir).map_err(|e| {
            format!(
                "{flag} {}: creating a temporary file in {}: {e}",
                path.display(),
                dir.display()
            )
        })?;
        let written = (|| {
            let mut w = BufWriter::with_capacity(64 * 1024, tmp.as_file_mut());
            write(&mut w)?;
            w.flush()?;
            drop(w);
            if let Some(p) = keep {
                tmp.as_file().set_permissions(p)?;
            }
            tmp.as_file().sync_all()
        })();
        written.map_err(|e| format!("writing {flag} {}: {e}", path.display()))?;
        self.files.push((tmp, target));
        Ok(())
    }

    /// Renames every staged file into place, in the order staged.
    pub fn commit(self) -> Result<(), String> {
        for (tmp, target) in self.files {
            tmp.persist(&target)
                .map_err(|e| format!("replacing {}: {}", target.display(), e.error))?;
        }
        Ok(())
    }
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

    #[test]
    fn nothing_is_replaced_until_commit_and_a_failure_keeps_the_old_file() {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("out.csv");
        fs::write(&out, b"old").unwrap();
        let mut staged = Staged::default();
        staged
            .stage("--output", &out, |w| w.write_all(b"new"))
            .unwrap();
        assert_eq!(fs::read(&out).unwrap(), b"old");
        let e = staged
            .stage("--plot", &out, |_| Err(io::Error::other("disk full")))
            .unwrap_err();
        assert!(e.contains("disk full"), "{e}");
        drop(staged);
        assert_eq!(fs::read(&out).unwrap(), b"old", "dropped, not committed");
        let leftovers = fs::read_dir(dir.path()).unwrap().count();
        assert_eq!(leftovers, 1, "temporary files are removed");
        let mut staged = Staged::default();
        staged
            .stage("--output", &out, |w| w.write_all(b"new"))
            .unwrap();
        staged.commit().unwrap();
        assert_eq!(fs::read(&out).unwrap(), b"new");
    }
}
