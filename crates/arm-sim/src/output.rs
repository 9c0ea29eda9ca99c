//! Writing output files so that a failure never leaves a half-written one behind: the one place
//! where outputs get their temporary names and are renamed into place.
//!
//! Two ways, by how long a file takes to write:
//! - [`write_file_atomically`] for a file rendered in memory (plots, summaries, tables): a hidden
//!   per-process temporary in the same directory, then a rename, so readers see the old file or
//!   the whole new one;
//! - [`PartialFile`] for a file written while a run goes on (MCAP logs): it is
//!   `PATH.PID.partial` ([`process_partial_path`]) until [`PartialFile::commit`] renames it, so an
//!   interrupted run leaves a file plainly marked unfinished, and two processes writing the same
//!   output never share a temporary.
//!
//! And the guards around them: [`OutputLock`] refuses a second writer of the same outputs while
//! the first holds them, [`check_file_name`] keeps a name from the input (a scenario's) from
//! leaving the output folder, and [`refuse_overwriting_inputs`] keeps an output from replacing a
//! file the run reads.

use std::fs::File;
use std::io::{BufWriter, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};

/// A file that could not be written.
#[derive(Debug, thiserror::Error)]
#[error("cannot write `{path}`: {source}")]
pub struct WriteError {
    /// The file (or the directory it was to go in).
    pub path: PathBuf,
    /// The underlying I/O error.
    pub source: std::io::Error,
}

/// Writes `contents` to `path` through a temporary file in the same directory and a rename, so
/// readers see either the old file or the whole new one.
pub fn write_file_atomically(path: &Path, contents: &[u8]) -> Result<(), WriteError> {
    let err = |source| WriteError {
        path: path.to_path_buf(),
        source,
    };
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let file_name = path.file_name().ok_or_else(|| {
        err(std::io::Error::new(
            std::io::ErrorKind::InvalidInput,
            "the path names no file",
        ))
    })?;
    // Same directory, so the rename stays on one file system and is atomic; the process id keeps
    // two concurrent runs from sharing a temporary.
    let mut tmp_name = std::ffi::OsString::from(".");
    tmp_name.push(file_name);
    tmp_name.push(format!(".tmp{}", std::process::id()));
    let tmp = dir.join(tmp_name);
    let result = File::create(&tmp)
        .and_then(|mut f| {
            f.write_all(contents)?;
            f.sync_all()
        })
        .and_then(|()| std::fs::rename(&tmp, path));
    if let Err(e) = result {
        // Best effort: the temporary may not exist if creating it was what failed.
        let _ = std::fs::remove_file(&tmp);
        return Err(err(e));
    }
    Ok(())
}

/// Where a file is kept while it is written by a process that others wait for or resume from
/// (a sweep's table, whose rows a resumed sweep reads back): `PATH.partial`. Such a file needs
/// an [`OutputLock`] to keep a second writer away.
pub fn partial_path(path: &Path) -> PathBuf {
    let mut name = path.as_os_str().to_owned();
    name.push(".partial");
    PathBuf::from(name)
}

/// Where this process keeps a file while it writes it: `PATH.PID.partial`. The process id keeps
/// two runs writing the same output from writing into one file (each renames its own, whole,
/// into place); the `.partial` ending still marks it unfinished.
pub fn process_partial_path(path: &Path) -> PathBuf {
    let mut name = path.as_os_str().to_owned();
    name.push(format!(".{}.partial", std::process::id()));
    PathBuf::from(name)
}

/// A file being written under its [`process_partial_path`] (buffered), renamed to its final
/// name by [`PartialFile::commit`]. Dropped without a commit, it stays behind as
/// `PATH.PID.partial`.
#[derive(Debug)]
pub struct PartialFile {
    file: BufWriter<File>,
    partial: PathBuf,
    path: PathBuf,
}

impl PartialFile {
    /// Creates (or truncates) `PATH.PID.partial`, and the directories above it.
    pub fn create(path: &Path) -> Result<Self, WriteError> {
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            create_dir_all(dir).map_err(|e| WriteError {
                path: path.to_path_buf(),
                source: e.source,
            })?;
        }
        let partial = process_partial_path(path);
        let file = File::create(&partial).map_err(|source| WriteError {
            path: partial.clone(),
            source,
        })?;
        Ok(Self {
            file: BufWriter::new(file),
            partial,
            path: path.to_path_buf(),
        })
    }

    /// The final path.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Where the file is while it is written.
    pub fn partial(&self) -> &Path {
        &self.partial
    }

    /// Flushes the file and renames it to its final path, which it returns.
    pub fn commit(self) -> Result<PathBuf, WriteError> {
        let Self {
            file,
            partial,
            path,
        } = self;
        let file = file.into_inner().map_err(|e| WriteError {
            path: partial.clone(),
            source: e.into_error(),
        })?;
        drop(file);
        std::fs::rename(&partial, &path).map_err(|source| WriteError {
            path: path.clone(),
            source,
        })?;
        Ok(path)
    }
}

impl Write for PartialFile {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.file.write(buf)
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.file.flush()
    }
}

impl Seek for PartialFile {
    fn seek(&mut self, pos: SeekFrom) -> std::io::Result<u64> {
        self.file.seek(pos)
    }
}

/// Why an output cannot be written where it was asked for: the caller's input (a name, a flag)
/// is wrong, or another process holds it.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// A name that becomes part of an output's file name is not a plain file name.
    #[error("in `{path}`: `{field}` = {value:?}: {reason}; {FILE_NAME_RULE}")]
    BadName {
        /// The file the name is in.
        path: PathBuf,
        /// The field.
        field: String,
        /// The name.
        value: String,
        /// What is wrong with it.
        reason: String,
    },
    /// An output would replace a file the command reads.
    #[error("output `{output}` is the input `{input}`: refusing to overwrite an input; choose another output path")]
    OverwritesInput {
        /// The output path asked for.
        output: PathBuf,
        /// The input it is.
        input: PathBuf,
    },
    /// Another process is writing the same outputs.
    #[error("another arm-sim process is writing `{what}` (it holds the lock `{lock}`); wait for it to finish, or choose another output")]
    Locked {
        /// The outputs.
        what: PathBuf,
        /// The lock file.
        lock: PathBuf,
    },
    /// The lock file could not be created or locked.
    #[error(transparent)]
    Write(#[from] WriteError),
}

/// A name swapped or a flag given wrongly is the caller's input; a lock held by another process
/// or a file that cannot be written is not.
impl crate::input_error::InputError for OutputError {
    fn is_input_error(&self) -> bool {
        matches!(
            self,
            OutputError::BadName { .. } | OutputError::OverwritesInput { .. }
        )
    }
}

/// The longest name [`check_file_name`] accepts, in characters.
pub const MAX_NAME_LEN: usize = 100;

/// What keeps `value`, which becomes part of output file names, from being a plain file name,
/// or `None` when it is one: it must not climb out of the output folder (`..`, `/`), hide itself
/// (a leading `.`) or carry characters file systems treat differently.
pub fn file_name_problem(value: &str) -> Option<String> {
    if value.is_empty() {
        return Some("it is empty".into());
    }
    if value.chars().count() > MAX_NAME_LEN {
        return Some("it is too long".into());
    }
    if value.contains(['/', '\\']) {
        return Some("it contains a path separator".into());
    }
    if value.contains("..") {
        return Some("it contains `..`".into());
    }
    if value.starts_with('.') {
        return Some("it starts with `.`".into());
    }
    value
        .chars()
        .find(|c| !(c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.')))
        .map(|c| format!("it contains {c:?}"))
}

/// The rule [`file_name_problem`] checks, in words, for messages.
pub const FILE_NAME_RULE: &str = "it names output files, so it must be a plain name (ASCII letters, digits, `_`, `-`, `.`; not starting with `.`; no `..`; at most 100 characters)";

/// [`file_name_problem`] as an error naming the file `path` and its field `field`.
pub fn check_file_name(path: &Path, field: &str, value: &str) -> Result<(), OutputError> {
    match file_name_problem(value) {
        None => Ok(()),
        Some(reason) => Err(OutputError::BadName {
            path: path.to_path_buf(),
            field: field.to_string(),
            value: value.to_string(),
            reason,
        }),
    }
}

/// The absolute, symlink-free form of `p`, which need not exist yet (its folder is resolved
/// when it exists); `None` when neither can be resolved.
fn resolved(p: &Path) -> Option<PathBuf> {
    if let Ok(c) = p.canonicalize() {
        return Some(c);
    }
    let name = p.file_name()?;
    let dir = match p.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    Some(dir.canonicalize().ok()?.join(name))
}

/// Refuses when any of `outputs` is one of `inputs` (compared after resolving `.`, `..` and
/// symbolic links): an output must never replace a file the command reads.
pub fn refuse_overwriting_inputs<'a>(
    outputs: impl IntoIterator<Item = &'a Path>,
    inputs: &[PathBuf],
) -> Result<(), OutputError> {
    let inputs: Vec<(PathBuf, &PathBuf)> = inputs
        .iter()
        .filter_map(|i| Some((resolved(i)?, i)))
        .collect();
    for out in outputs {
        let Some(r) = resolved(out) else { continue };
        if let Some((_, input)) = inputs.iter().find(|(i, _)| *i == r) {
            return Err(OutputError::OverwritesInput {
                output: out.to_path_buf(),
                input: (*input).clone(),
            });
        }
    }
    Ok(())
}

/// An advisory lock (`flock`) on `.NAME.lock` beside the outputs it guards, held until dropped.
/// The operating system releases it when the process ends, however it ends, so a killed run
/// leaves no stale lock; the (empty) lock file itself stays, since removing it would let a third
/// process lock a new file while a second still waits on the old one.
#[derive(Debug)]
pub struct OutputLock {
    _file: File,
    path: PathBuf,
}

impl OutputLock {
    /// Locks the outputs `what` (a file or a stem: `DIR/NAME`), creating `DIR/.NAME.lock` and
    /// `DIR`; refuses with [`OutputError::Locked`] when another process holds them.
    pub fn acquire(what: &Path) -> Result<Self, OutputError> {
        let dir = match what.parent() {
            Some(d) if !d.as_os_str().is_empty() => d,
            _ => Path::new("."),
        };
        create_dir_all(dir)?;
        let mut name = std::ffi::OsString::from(".");
        name.push(what.file_name().unwrap_or(what.as_os_str()));
        name.push(".lock");
        let path = dir.join(name);
        let write_err = |source| WriteError {
            path: path.clone(),
            source,
        };
        let file = std::fs::OpenOptions::new()
            .create(true)
            .truncate(false)
            .write(true)
            .open(&path)
            .map_err(write_err)?;
        // Called through the trait: `File::try_lock` of the standard library is newer than the
        // workspace's minimum Rust.
        match fs4::FileExt::try_lock(&file) {
            Ok(()) => Ok(Self { _file: file, path }),
            Err(fs4::TryLockError::WouldBlock) => Err(OutputError::Locked {
                what: what.to_path_buf(),
                lock: path,
            }),
            Err(fs4::TryLockError::Error(e)) => Err(write_err(e).into()),
        }
    }

    /// The lock file.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

/// Creates `dir` and its parents if needed.
pub fn create_dir_all(dir: &Path) -> Result<(), WriteError> {
    std::fs::create_dir_all(dir).map_err(|source| WriteError {
        path: dir.to_path_buf(),
        source,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_and_replaces() {
        let dir = tempfile::tempdir().expect("temp dir");
        let p = dir.path().join("a.txt");
        write_file_atomically(&p, b"one").expect("first write");
        write_file_atomically(&p, b"two").expect("second write");
        assert_eq!(std::fs::read(&p).expect("read back"), b"two");
        let names: Vec<_> = std::fs::read_dir(dir.path())
            .expect("list")
            .map(|e| e.expect("entry").file_name())
            .collect();
        assert_eq!(names, vec![std::ffi::OsString::from("a.txt")]);
    }

    #[test]
    fn a_partial_file_is_marked_until_committed() {
        let dir = tempfile::tempdir().expect("temp dir");
        let p = dir.path().join("sub/run.mcap");
        let mut f = PartialFile::create(&p).expect("create");
        f.write_all(b"data").expect("write");
        let partial = dir
            .path()
            .join(format!("sub/run.mcap.{}.partial", std::process::id()));
        assert_eq!(f.partial(), partial);
        assert!(partial.exists());
        assert!(!p.exists());
        assert_eq!(f.commit().expect("commit"), p);
        assert_eq!(std::fs::read(&p).expect("read back"), b"data");
        assert!(!partial.exists());
    }

    #[test]
    fn names_that_would_leave_the_folder_are_refused() {
        let p = Path::new("s.toml");
        for ok in ["strike_rubber", "a.b-c_1", "X"] {
            check_file_name(p, "name", ok).expect(ok);
        }
        for bad in [
            "../../x", "a/b", "a\\b", "..", ".hidden", "", "a b", "x\0y", "é",
        ] {
            let e = check_file_name(p, "name", bad).expect_err(bad);
            let text = e.to_string();
            assert!(text.contains("s.toml") && text.contains("`name`"), "{text}");
            assert!(crate::input_error::is_input_error(&e), "{text}");
        }
        let long = "a".repeat(MAX_NAME_LEN + 1);
        assert!(check_file_name(p, "name", &long).is_err());
    }

    #[test]
    fn an_output_that_is_an_input_is_refused() {
        let dir = tempfile::tempdir().expect("temp dir");
        let input = dir.path().join("s.toml");
        std::fs::write(&input, "x").expect("write");
        let same = dir.path().join("sub/../s.toml");
        std::fs::create_dir(dir.path().join("sub")).expect("mkdir");
        let e = refuse_overwriting_inputs([same.as_path()], std::slice::from_ref(&input))
            .expect_err("the same file");
        assert!(e.to_string().contains("s.toml"), "{e}");
        let other = dir.path().join("s.mcap");
        refuse_overwriting_inputs([other.as_path()], &[input]).expect("another file");
    }

    #[test]
    fn a_second_lock_of_the_same_outputs_is_refused_until_the_first_is_dropped() {
        let dir = tempfile::tempdir().expect("temp dir");
        let stem = dir.path().join("out/strike");
        let first = OutputLock::acquire(&stem).expect("first");
        assert_eq!(first.path(), dir.path().join("out/.strike.lock"));
        let e = OutputLock::acquire(&stem).expect_err("second");
        assert!(matches!(e, OutputError::Locked { .. }), "{e}");
        assert!(!crate::input_error::is_input_error(&e));
        OutputLock::acquire(&dir.path().join("out/other")).expect("other outputs");
        drop(first);
        OutputLock::acquire(&stem).expect("free again");
    }

    #[test]
    fn missing_directory_names_the_path() {
        let dir = tempfile::tempdir().expect("temp dir");
        let p = dir.path().join("no/such/dir/a.txt");
        let e = write_file_atomically(&p, b"x").expect_err("no directory");
        assert!(e.to_string().contains("a.txt"), "{e}");
    }
}
