//! Writing output files so that a failure never leaves a half-written one behind: the one place
//! where outputs get their temporary names and are renamed into place.
//!
//! Two ways, by how long a file takes to write:
//! - [`write_file_atomically`] for a file rendered in memory (plots, summaries, tables): a hidden
//!   per-process temporary in the same directory, then a rename, so readers see the old file or
//!   the whole new one;
//! - [`PartialFile`] for a file written while a run goes on (MCAP logs, a sweep's table): it is
//!   `PATH.partial` ([`partial_path`]) until [`PartialFile::commit`] renames it, so an interrupted
//!   run leaves a file plainly marked unfinished.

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

/// Where a file is kept while it is written: `PATH.partial`.
pub fn partial_path(path: &Path) -> PathBuf {
    let mut name = path.as_os_str().to_owned();
    name.push(".partial");
    PathBuf::from(name)
}

/// A file being written under its [`partial_path`] (buffered), renamed to its final name by
/// [`PartialFile::commit`]. Dropped without a commit, it stays behind as `PATH.partial`.
#[derive(Debug)]
pub struct PartialFile {
    file: BufWriter<File>,
    partial: PathBuf,
    path: PathBuf,
}

impl PartialFile {
    /// Creates (or truncates) `PATH.partial`, and the directories above it.
    pub fn create(path: &Path) -> Result<Self, WriteError> {
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            create_dir_all(dir).map_err(|e| WriteError {
                path: path.to_path_buf(),
                source: e.source,
            })?;
        }
        let partial = partial_path(path);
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
        assert!(dir.path().join("sub/run.mcap.partial").exists());
        assert!(!p.exists());
        assert_eq!(f.commit().expect("commit"), p);
        assert_eq!(std::fs::read(&p).expect("read back"), b"data");
        assert!(!dir.path().join("sub/run.mcap.partial").exists());
    }

    #[test]
    fn missing_directory_names_the_path() {
        let dir = tempfile::tempdir().expect("temp dir");
        let p = dir.path().join("no/such/dir/a.txt");
        let e = write_file_atomically(&p, b"x").expect_err("no directory");
        assert!(e.to_string().contains("a.txt"), "{e}");
    }
}
