//! The result CSV: `time`, then one column per recorded variable, written through a 1 MiB
//! buffer, every Real in shortest round-trip form, Booleans as 0/1.

use super::{Column, Observer, Row};
use crate::error::{Error, Result};
use crate::fmi::model_description::VarType;
use std::io::Write;
use std::path::{Path, PathBuf};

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
    out: std::io::BufWriter<std::fs::File>,
    kinds: Vec<CellKind>,
    line: Vec<u8>,
    ryu: ryu::Buffer,
}

impl CsvWriter {
    /// Create the file (and its directory) and write the header.
    pub fn create(path: &Path, columns: &[Column]) -> Result<CsvWriter> {
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
        }
        let file = std::fs::File::create(path).map_err(|e| Error::io(path, e))?;
        let mut out = std::io::BufWriter::with_capacity(1 << 20, file);
        let mut header = b"time".to_vec();
        for c in columns {
            header.push(b',');
            push_quoted(&mut header, &c.name);
        }
        header.push(b'\n');
        out.write_all(&header).map_err(|e| Error::io(path, e))?;
        let kinds = columns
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
            out,
            kinds,
            line: Vec::with_capacity(256),
            ryu: ryu::Buffer::new(),
        })
    }

    pub fn path(&self) -> &Path {
        &self.path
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
        for (col, kind) in self.kinds.iter().enumerate() {
            line.push(b',');
            let x = row.numbers[col];
            match kind {
                CellKind::Real => {
                    line.extend_from_slice(crate::values::format_real(x, &mut self.ryu).as_bytes())
                }
                CellKind::Integer => {
                    let _ = write!(line, "{}", x as i32);
                }
                CellKind::Boolean => line.push(if x != 0.0 { b'1' } else { b'0' }),
                CellKind::Text => push_quoted(line, &row.texts[col]),
            }
        }
        line.push(b'\n');
        self.out
            .write_all(line)
            .map_err(|e| Error::io(&self.path, e))
    }

    /// Flush what was written (also on failure: rows so far stay on disk).
    fn finish(&mut self) -> Result<()> {
        self.out.flush().map_err(|e| Error::io(&self.path, e))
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
}
