//! The result CSV: `time`, then one column per recorded variable, written through a 1 MiB
//! buffer, every Real in shortest round-trip form, Booleans as 0/1.
//!
//! The rows go to `.<name>.partial-<pid>` beside the target, renamed to the target when the
//! writer finishes (also after a failure), so an earlier result is never truncated before a
//! run, and a crash cannot leave a destroyed one. The buffer is written out on whole-row
//! boundaries only: when full, after the first row, and at the first row after each second
//! of wall time (a clock thread ticks; the row loop reads one atomic), so the partial file
//! always ends on a whole row and a crash loses at most a second of rows.

use super::{Column, Observer, Row};
use crate::error::{Error, Result};
use crate::fmi::model_description::VarType;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

/// The buffer's size: rows are written out before it would grow past it (so it is never
/// reallocated: a crash handler may read it in place).
const BUFFER: usize = 1 << 20;

/// Seconds of wall time since the first writer was created, counted by a clock thread.
static TICKS: AtomicU64 = AtomicU64::new(0);

fn start_clock() {
    static CLOCK: std::sync::Once = std::sync::Once::new();
    CLOCK.call_once(|| {
        let _ = std::thread::Builder::new()
            .name("cosim-csv-clock".into())
            .spawn(|| loop {
                std::thread::sleep(std::time::Duration::from_secs(1));
                TICKS.fetch_add(1, Ordering::Relaxed);
            });
    });
}

/// How a column's value is written.
#[derive(Clone, Copy, PartialEq)]
enum CellKind {
    Real,
    Integer,
    Boolean,
    Text,
}

fn needs_quotes(s: &str) -> bool {
    s.contains([',', '"', '\n', '\r'])
}

fn push_quoted(line: &mut Vec<u8>, s: &str) {
    if needs_quotes(s) {
        line.push(b'"');
        line.extend_from_slice(s.replace('"', "\"\"").as_bytes());
        line.push(b'"');
    } else {
        line.extend_from_slice(s.as_bytes());
    }
}

/// Writes the rows of a run to a CSV file.
pub struct CsvWriter {
    path: PathBuf,
    /// The file `path` names (a symbolic link resolved); the partial file is renamed to it.
    target: PathBuf,
    /// Where the rows go until [`Observer::finish`] renames it to `path`.
    partial: PathBuf,
    file: std::fs::File,
    /// Whole rows not yet written to `file` (capacity [`BUFFER`], never exceeded).
    buf: Vec<u8>,
    /// The clock tick at the last write-out.
    tick: u64,
    rows: usize,
    /// Registered with [`crate::crash`]: the paths as C strings.
    crash: Option<(std::ffi::CString, std::ffi::CString)>,
    finished: bool,
    kinds: Vec<CellKind>,
    /// Every column is Real.
    all_real: bool,
    line: Vec<u8>,
    ryu: ryu::Buffer,
}

impl CsvWriter {
    /// Create the partial file beside `path` (and the directory) and write the header; the
    /// target itself is only replaced when the writer finishes.
    pub fn create(path: &Path, columns: &[Column]) -> Result<CsvWriter> {
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
        }
        // A symbolic link is written through (the file it names is replaced), and a target
        // that is not a regular file (/dev/stdout, a FIFO, /dev/full) is written directly:
        // renaming onto a device would replace the device node with a plain file.
        let target = match std::fs::symlink_metadata(path) {
            Ok(m) if m.file_type().is_symlink() => {
                std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf())
            }
            _ => path.to_path_buf(),
        };
        let direct = std::fs::metadata(&target).is_ok_and(|m| !m.is_file() && !m.is_dir());
        let (partial, file) = if direct {
            let file = std::fs::OpenOptions::new()
                .write(true)
                .open(&target)
                .map_err(|e| Error::io(path, e))?;
            (target.clone(), file)
        } else {
            let name = target
                .file_name()
                .ok_or_else(|| Error::invalid(format!("{}: not a file name", path.display())))?;
            let mut partial_name = std::ffi::OsString::from(".");
            partial_name.push(name);
            partial_name.push(format!(".partial-{}", std::process::id()));
            let partial = target.with_file_name(partial_name);
            let file = std::fs::File::create(&partial).map_err(|e| Error::io(path, e))?;
            (partial, file)
        };
        start_clock();
        let mut out = Vec::with_capacity(BUFFER);
        let mut header = b"time".to_vec();
        for c in columns {
            header.push(b',');
            push_quoted(&mut header, &c.name);
        }
        header.push(b'\n');
        out.extend_from_slice(&header);
        let kinds: Vec<CellKind> = columns
            .iter()
            .map(|c| match c.ty {
                VarType::Real => CellKind::Real,
                VarType::Integer | VarType::Enumeration => CellKind::Integer,
                VarType::Boolean => CellKind::Boolean,
                VarType::String => CellKind::Text,
            })
            .collect();
        Ok(CsvWriter {
            path: path.to_path_buf(),
            target,
            partial,
            file,
            buf: out,
            tick: TICKS.load(Ordering::Relaxed),
            rows: 0,
            crash: None,
            finished: false,
            all_real: kinds.iter().all(|k| matches!(k, CellKind::Real)),
            kinds,
            line: Vec::with_capacity(256),
            ryu: ryu::Buffer::new(),
        })
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Register this writer with [`crate::crash`], so that a front end's crash handler can
    /// write out its buffered rows and rename the partial file to the target (one writer at a
    /// time: the last registered; for a command line running one system).
    pub fn report_on_crash(&mut self) {
        use std::os::unix::ffi::OsStrExt;
        use std::os::unix::io::AsRawFd;
        let c = |p: &Path| std::ffi::CString::new(p.as_os_str().as_bytes()).ok();
        if let (Some(partial), Some(target)) = (c(&self.partial), c(&self.target)) {
            use crate::crash::*;
            CSV_PARTIAL.store(partial.as_ptr() as *mut _, Ordering::Release);
            CSV_TARGET.store(target.as_ptr() as *mut _, Ordering::Release);
            CSV_BUF.store(self.buf.as_mut_ptr(), Ordering::Release);
            CSV_LEN.store(self.buf.len(), Ordering::Release);
            CSV_FD.store(self.file.as_raw_fd(), Ordering::Release);
            CSV_THREAD.store(this_thread(), Ordering::Release);
            self.crash = Some((partial, target));
        }
    }

    /// Write the buffered whole rows to the file.
    #[cold]
    #[inline(never)]
    fn write_out(&mut self) -> Result<()> {
        if self.crash.is_some() {
            crate::crash::CSV_LEN.store(0, Ordering::Release);
        }
        let r = self.file.write_all(&self.buf);
        self.buf.clear();
        r.map_err(|e| Error::io(&self.path, e))
    }

    /// Write out, unregister, rename the partial file to the target.
    fn close(&mut self) -> Result<()> {
        if self.finished {
            return Ok(());
        }
        self.finished = true;
        let written = self.write_out();
        if self.crash.take().is_some() {
            crate::crash::unregister_csv();
        }
        let renamed = if self.partial == self.target {
            Ok(()) // written directly (not a regular file)
        } else {
            std::fs::rename(&self.partial, &self.target).map_err(|e| Error::io(&self.path, e))
        };
        written.and(renamed)
    }
}

impl Drop for CsvWriter {
    /// A writer dropped without finishing still keeps its rows.
    fn drop(&mut self) {
        let _ = self.close();
    }
}

impl Observer for CsvWriter {
    /// The row is formatted fully before it reaches the file, so a failure never leaves half
    /// a row; numbers go straight into the line (no per-cell strings: at 1 kHz with every
    /// output recorded, writing the CSV costs more than the models).
    fn observe(&mut self, row: &Row<'_>) -> Result<()> {
        let line = &mut self.line;
        line.clear();
        line.extend_from_slice(crate::values::format_real(row.time, &mut self.ryu).as_bytes());
        if self.all_real {
            // the usual row: numbers only, no kind to look at per cell
            for &x in &row.numbers[..self.kinds.len()] {
                line.push(b',');
                line.extend_from_slice(crate::values::format_real(x, &mut self.ryu).as_bytes());
            }
        } else {
            for (col, kind) in self.kinds.iter().enumerate() {
                line.push(b',');
                let x = row.numbers[col];
                match kind {
                    CellKind::Real => line
                        .extend_from_slice(crate::values::format_real(x, &mut self.ryu).as_bytes()),
                    CellKind::Integer => {
                        let _ = write!(line, "{}", x as i32);
                    }
                    CellKind::Boolean => line.push(if x != 0.0 { b'1' } else { b'0' }),
                    CellKind::Text => push_quoted(line, &row.texts[col]),
                }
            }
        }
        line.push(b'\n');
        if self.buf.len() + self.line.len() > BUFFER {
            self.write_out()?;
        }
        if self.line.len() > BUFFER {
            self.file
                .write_all(&self.line)
                .map_err(|e| Error::io(&self.path, e))?;
        } else {
            self.buf.extend_from_slice(&self.line);
        }
        if self.crash.is_some() {
            crate::crash::CSV_LEN.store(self.buf.len(), Ordering::Release);
        }
        self.rows += 1;
        let tick = TICKS.load(Ordering::Relaxed);
        if tick != self.tick || self.rows == 1 {
            self.tick = tick;
            self.write_out()?;
        }
        Ok(())
    }

    /// Write out what was buffered and rename the partial file to the target (also on
    /// failure: rows so far are kept).
    fn finish(&mut self) -> Result<()> {
        self.close()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn col(name: &str, ty: VarType) -> Column {
        Column {
            name: name.into(),
            inst: 0,
            vr: 0,
            ty,
            scale: None,
        }
    }

    #[test]
    fn writes_header_and_rows_as_a_user_reads_them() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("sub/out.csv");
        let columns = [
            col("a.x", VarType::Real),
            col("a.n", VarType::Integer),
            col("a.on", VarType::Boolean),
            col("a.s", VarType::String),
            col("a,odd", VarType::Enumeration),
        ];
        let mut w = CsvWriter::create(&path, &columns).unwrap();
        let texts = |s: &str| {
            vec![
                String::new(),
                String::new(),
                String::new(),
                s.to_string(),
                String::new(),
            ]
        };
        let t = texts("plain");
        w.observe(&Row {
            time: 0.0,
            numbers: &[0.1, -3.0, 1.0, f64::NAN, 2.0],
            texts: &t,
        })
        .unwrap();
        let t = texts("say \"hi\", twice");
        w.observe(&Row {
            time: 0.25,
            numbers: &[f64::INFINITY, 7.0, 0.0, f64::NAN, 0.0],
            texts: &t,
        })
        .unwrap();
        w.finish().unwrap();
        assert_eq!(w.path(), path);
        assert_eq!(
            std::fs::read_to_string(&path).unwrap(),
            "time,a.x,a.n,a.on,a.s,\"a,odd\"\n\
             0.0,0.1,-3,1,plain,2\n\
             0.25,inf,7,0,\"say \"\"hi\"\", twice\",0\n"
        );
    }

    #[test]
    fn links_are_written_through_and_devices_directly() {
        let dir = tempfile::tempdir().unwrap();
        let row = |w: &mut CsvWriter| {
            w.observe(&Row {
                time: 1.0,
                numbers: &[2.0],
                texts: &[String::new()],
            })
            .unwrap();
            w.finish().unwrap();
        };
        // a link to a result: the file it names gets the rows, the link stays a link
        let real = dir.path().join("real.csv");
        std::fs::write(&real, "old\n").unwrap();
        let link = dir.path().join("link.csv");
        std::os::unix::fs::symlink(&real, &link).unwrap();
        let mut w = CsvWriter::create(&link, &[col("x", VarType::Real)]).unwrap();
        row(&mut w);
        assert!(std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink());
        assert_eq!(std::fs::read_to_string(&real).unwrap(), "time,x\n1.0,2.0\n");
        // a device is written to, never replaced by a plain file
        let mut w = CsvWriter::create(Path::new("/dev/null"), &[col("x", VarType::Real)]).unwrap();
        row(&mut w);
        use std::os::unix::fs::FileTypeExt;
        assert!(std::fs::metadata("/dev/null")
            .unwrap()
            .file_type()
            .is_char_device());
        assert!(std::fs::read_dir("/dev").unwrap().all(|e| !e
            .unwrap()
            .file_name()
            .to_string_lossy()
            .contains(".partial-")));
    }

    #[test]
    fn an_earlier_result_stays_until_the_writer_finishes() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("out.csv");
        std::fs::write(&path, "an earlier result\n").unwrap();
        let mut w = CsvWriter::create(&path, &[col("x", VarType::Real)]).unwrap();
        let texts = vec![String::new()];
        for k in 0..3 {
            w.observe(&Row {
                time: k as f64,
                numbers: &[2.0 * k as f64],
                texts: &texts,
            })
            .unwrap();
        }
        assert_eq!(
            std::fs::read_to_string(&path).unwrap(),
            "an earlier result\n"
        );
        let partial = dir
            .path()
            .join(format!(".out.csv.partial-{}", std::process::id()));
        // the header and the first row are written at once, then whole rows only (a clock
        // tick in between may have written more)
        let text = std::fs::read_to_string(&partial).unwrap();
        assert!(
            text.starts_with("time,x\n0.0,0.0\n") && text.ends_with('\n'),
            "{text}"
        );
        w.finish().unwrap();
        assert_eq!(
            std::fs::read_to_string(&path).unwrap(),
            "time,x\n0.0,0.0\n1.0,2.0\n2.0,4.0\n"
        );
        assert!(!partial.exists());
    }
}
