//! The result CSV: `time`, then one column per recorded variable, written through a 1 MiB
//! buffer, every Real in shortest round-trip form, Booleans as 0/1.
//!
//! The rows go to `.<name>.partial-<pid>` beside the target, renamed to the target when the
//! writer finishes (also after a failure), so an earlier result is never truncated before a
//! run, and a crash cannot leave a destroyed one. The buffer is written out on whole-row
//! boundaries only: when the next row might not fit, after the first row, and at the first
//! row after each second of wall time (a clock thread ticks; the row loop reads one atomic),
//! so the partial file always ends on a whole row and a crash loses at most a second of rows.

use super::{Column, Observer, Row};
use crate::error::{Error, Result};
use crate::fmi::model_description::VarType;
use crate::values::format_real;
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
    /// Whole rows not yet written to `file`: the first `len` of the [`BUFFER`] bytes (never
    /// reallocated: a crash handler may read it in place).
    buf: Box<[u8; BUFFER]>,
    len: usize,
    /// The clock tick at the last write-out.
    tick: u64,
    rows: usize,
    /// Registered with [`crate::crash`]: the paths as C strings.
    crash: Option<(std::ffi::CString, std::ffi::CString)>,
    finished: bool,
    kinds: Vec<CellKind>,
    /// Every column is Real.
    all_real: bool,
    /// The longest row can be, when no column is a String and that fits the buffer: rows are
    /// then formatted straight into the buffer, behind its whole rows. None: through `line`.
    max_row: Option<usize>,
    line: Vec<u8>,
    ryu: ryu::Buffer,
}

/// The longest Real cell: ryu's longest form (24 bytes, e.g. `-2.2250738585072014e-308`);
/// `nan`, `inf` and `-inf` are shorter.
const REAL_CELL: usize = 24;
/// The longest Integer cell, `-2147483648`.
const INTEGER_CELL: usize = 11;

/// Copy a cell `s` of at most [`REAL_CELL`] bytes to `dst`; returns its length. Two
/// overlapping copies of a fixed size instead of a call to memcpy: at one row per step,
/// formatting the CSV is the master's largest cost per row.
#[inline(always)]
fn put_cell(dst: &mut [u8; REAL_CELL], s: &[u8]) -> usize {
    let n = s.len();
    match n {
        16..=REAL_CELL => {
            dst[..16].copy_from_slice(&s[..16]);
            dst[n - 16..n].copy_from_slice(&s[n - 16..]);
        }
        8..=15 => {
            dst[..8].copy_from_slice(&s[..8]);
            dst[n - 8..n].copy_from_slice(&s[n - 8..]);
        }
        4..=7 => {
            dst[..4].copy_from_slice(&s[..4]);
            dst[n - 4..n].copy_from_slice(&s[n - 4..]);
        }
        1..=3 => {
            dst[0] = s[0];
            dst[n / 2] = s[n / 2];
            dst[n - 1] = s[n - 1];
        }
        0 => {}
        _ => unreachable!("a CSV cell longer than {REAL_CELL} bytes"),
    }
    n
}

/// The `N` bytes of the buffer at `pos` (a row's bound keeps them inside).
#[inline(always)]
fn room<const N: usize>(buf: &mut [u8; BUFFER], pos: usize) -> &mut [u8; N] {
    buf[pos..]
        .first_chunk_mut()
        .expect("a row's bound keeps it inside the buffer")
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
        let mut header = b"time".to_vec();
        for c in columns {
            header.push(b',');
            push_quoted(&mut header, &c.name);
        }
        header.push(b'\n');
        let kinds: Vec<CellKind> = columns
            .iter()
            .map(|c| match c.ty {
                VarType::Real => CellKind::Real,
                VarType::Integer | VarType::Enumeration => CellKind::Integer,
                VarType::Boolean => CellKind::Boolean,
                VarType::String => CellKind::Text,
            })
            .collect();
        // the cells with their commas, the time and the newline
        let max_row = kinds
            .iter()
            .map(|k| match k {
                CellKind::Real => Some(1 + REAL_CELL),
                CellKind::Integer => Some(1 + INTEGER_CELL),
                CellKind::Boolean => Some(2),
                CellKind::Text => None,
            })
            .sum::<Option<usize>>()
            .map(|cells| REAL_CELL + cells + 1)
            .filter(|&n| n <= BUFFER);
        let mut w = CsvWriter {
            path: path.to_path_buf(),
            target,
            partial,
            file,
            buf: vec![0; BUFFER]
                .into_boxed_slice()
                .try_into()
                .expect("BUFFER bytes"),
            len: 0,
            tick: TICKS.load(Ordering::Relaxed),
            rows: 0,
            crash: None,
            finished: false,
            all_real: kinds.iter().all(|k| matches!(k, CellKind::Real)),
            kinds,
            max_row,
            line: Vec::with_capacity(256),
            ryu: ryu::Buffer::new(),
        };
        w.push_line(&header).map_err(|e| Error::io(path, e))?;
        Ok(w)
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
            CSV_LEN.store(self.len, Ordering::Release);
            CSV_FD.store(self.file.as_raw_fd(), Ordering::Release);
            CSV_THREAD.store(this_thread(), Ordering::Release);
            self.crash = Some((partial, target));
        }
    }

    /// Write the buffered whole rows to the file.
    #[cold]
    #[inline(never)]
    fn write_out(&mut self) -> Result<()> {
        self.write_out_io().map_err(|e| Error::io(&self.path, e))
    }

    /// Append a whole row (or the header) to the buffer, written out first when it would
    /// not fit; a line longer than the buffer goes to the file directly.
    fn push_line(&mut self, line: &[u8]) -> std::io::Result<()> {
        if self.len + line.len() > BUFFER {
            self.write_out_io()?;
        }
        if line.len() > BUFFER {
            self.file.write_all(line)
        } else {
            self.buf[self.len..self.len + line.len()].copy_from_slice(line);
            self.len += line.len();
            Ok(())
        }
    }

    /// [`CsvWriter::write_out`] with the bare error.
    #[cold]
    #[inline(never)]
    fn write_out_io(&mut self) -> std::io::Result<()> {
        if self.crash.is_some() {
            crate::crash::CSV_LEN.store(0, Ordering::Release);
        }
        let r = self.file.write_all(&self.buf[..self.len]);
        self.len = 0;
        r
    }

    /// Format a row of numbers (no String column) behind the buffer's whole rows, where
    /// `max_row` bytes are free; returns the buffer's length with the row.
    #[inline(always)]
    fn format_numbers(&mut self, row: &Row<'_>) -> usize {
        let (buf, ryu) = (&mut *self.buf, &mut self.ryu);
        let mut pos = self.len;
        pos += put_cell(room(buf, pos), format_real(row.time, ryu).as_bytes());
        let numbers = &row.numbers[..self.kinds.len()];
        if self.all_real {
            // the usual row: no kind to look at per cell
            for &x in numbers {
                let cell: &mut [u8; 1 + REAL_CELL] = room(buf, pos);
                cell[0] = b',';
                let (_, rest) = cell.split_first_mut().expect("a cell has room");
                pos += 1 + put_cell(
                    rest.try_into().expect("REAL_CELL bytes"),
                    format_real(x, ryu).as_bytes(),
                );
            }
        } else {
            for (&x, kind) in numbers.iter().zip(&self.kinds) {
                room::<1>(buf, pos)[0] = b',';
                pos += 1;
                match kind {
                    CellKind::Real => {
                        pos += put_cell(room(buf, pos), format_real(x, ryu).as_bytes());
                    }
                    CellKind::Integer => {
                        let mut cell = &mut room::<INTEGER_CELL>(buf, pos)[..];
                        let _ = write!(cell, "{}", x as i32);
                        pos += INTEGER_CELL - cell.len();
                    }
                    CellKind::Boolean => {
                        room::<1>(buf, pos)[0] = if x != 0.0 { b'1' } else { b'0' };
                        pos += 1;
                    }
                    CellKind::Text => unreachable!("a String column in a row of numbers"),
                }
            }
        }
        room::<1>(buf, pos)[0] = b'\n';
        pos + 1
    }

    /// Format a row with String columns into `line`.
    fn format_line(&mut self, row: &Row<'_>) {
        let line = &mut self.line;
        line.clear();
        line.extend_from_slice(format_real(row.time, &mut self.ryu).as_bytes());
        for (col, kind) in self.kinds.iter().enumerate() {
            line.push(b',');
            let x = row.numbers[col];
            match kind {
                CellKind::Real => {
                    line.extend_from_slice(format_real(x, &mut self.ryu).as_bytes());
                }
                CellKind::Integer => {
                    let _ = write!(line, "{}", x as i32);
                }
                CellKind::Boolean => line.push(if x != 0.0 { b'1' } else { b'0' }),
                CellKind::Text => push_quoted(line, &row.texts[col]),
            }
        }
        line.push(b'\n');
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
    /// a row; numbers go straight into the buffer behind its whole rows (no per-cell
    /// strings, no line copied: at 1 kHz with every output recorded, writing the CSV costs
    /// more than the models), and the length the crash handler reads moves past a row only
    /// once it is whole.
    fn observe(&mut self, row: &Row<'_>) -> Result<()> {
        if let Some(max_row) = self.max_row {
            if self.len + max_row > BUFFER {
                self.write_out()?;
            }
            self.len = self.format_numbers(row);
        } else {
            self.format_line(row);
            let line = std::mem::take(&mut self.line);
            let r = self.push_line(&line);
            self.line = line;
            r.map_err(|e| Error::io(&self.path, e))?;
        }
        if self.crash.is_some() {
            crate::crash::CSV_LEN.store(self.len, Ordering::Release);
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

    #[test]
    fn numbers_of_every_length_are_written_as_ryu_writes_them() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("out.csv");
        // short and long cells (3 to 24 bytes, ryu's longest), the non-finite ones, and an
        // Integer and a Boolean column after them
        let values = [
            0.0,
            -0.0,
            1e-7,
            0.25,
            -1.5e-10,
            123456.789,
            0.1 + 0.2,
            -2.2250738585072014e-308,
            5e-324,
            1.7976931348623157e308,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ];
        let mut columns: Vec<Column> = values.iter().map(|_| col("x", VarType::Real)).collect();
        columns.push(col("n", VarType::Integer));
        columns.push(col("on", VarType::Boolean));
        let expected_cells = "0.0,-0.0,1e-7,0.25,-1.5e-10,123456.789,0.30000000000000004,\
                              -2.2250738585072014e-308,5e-324,1.7976931348623157e308,nan,inf,-inf";
        let mut w = CsvWriter::create(&path, &columns).unwrap();
        let texts = vec![String::new(); columns.len()];
        let mut expected = String::from("time,x,x,x,x,x,x,x,x,x,x,x,x,x,n,on\n");
        for (k, (n, on)) in [(i32::MIN as f64, 1.0), (i32::MAX as f64, 0.0), (-7.0, 1.0)]
            .into_iter()
            .enumerate()
        {
            let mut numbers = values.to_vec();
            numbers.extend([n, on]);
            let time = [0.0, 1e-4, -2.2250738585072014e-308][k];
            w.observe(&Row {
                time,
                numbers: &numbers,
                texts: &texts,
            })
            .unwrap();
            let time = ["0.0", "0.0001", "-2.2250738585072014e-308"][k];
            let on = if on != 0.0 { 1 } else { 0 };
            expected += &format!("{time},{expected_cells},{},{on}\n", n as i32);
        }
        w.finish().unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), expected);
    }

    #[test]
    fn rows_past_the_buffer_are_written_out_whole_and_in_order() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("out.csv");
        let columns: Vec<Column> = (0..20).map(|_| col("x", VarType::Real)).collect();
        let mut w = CsvWriter::create(&path, &columns).unwrap();
        let partial = dir
            .path()
            .join(format!(".out.csv.partial-{}", std::process::id()));
        let texts = vec![String::new(); columns.len()];
        let mut expected = format!("time{}\n", ",x".repeat(20));
        // a varied cell length (3 to 24 bytes): over 4 MiB of rows, the buffer filled
        // four times over at row boundaries that are not a fixed multiple
        let mut x = 0.123_f64;
        let mut b = ryu::Buffer::new();
        for k in 0..15000 {
            let numbers: Vec<f64> = (0..20)
                .map(|j| {
                    x = (x * 3.9 * (1.0 - x)).abs();
                    if j % 3 == 0 {
                        (x * 1e6).round()
                    } else {
                        -x * 10f64.powi(j - 10)
                    }
                })
                .collect();
            w.observe(&Row {
                time: k as f64,
                numbers: &numbers,
                texts: &texts,
            })
            .unwrap();
            expected += b.format(k as f64);
            for v in &numbers {
                expected.push(',');
                expected += b.format(*v);
            }
            expected.push('\n');
            if k % 1000 == 0 {
                // the partial file holds the header and whole rows only, a prefix of them all
                let text = std::fs::read_to_string(&partial).unwrap();
                assert!(text.ends_with('\n') && expected.starts_with(&text));
            }
        }
        assert!(expected.len() > 4 * BUFFER, "{}", expected.len());
        w.finish().unwrap();
        assert!(std::fs::read_to_string(&path).unwrap() == expected);
    }
}
