//! Observe: sample recorded variables and write the result CSV (`time`, then one column per
//! variable), buffered, every number in shortest round-trip form.

use crate::error::{Error, Result};
use crate::fmu::Instance;
use crate::model_description::VarType;
use std::io::Write;
use std::path::{Path, PathBuf};

/// The recorded variables of one instance, batched per type for one get call each.
#[derive(Default)]
struct Batch {
    real_vr: Vec<u32>,
    real: Vec<f64>,
    real_col: Vec<usize>,
    int_vr: Vec<u32>,
    int: Vec<i32>,
    int_col: Vec<usize>,
    bool_vr: Vec<u32>,
    boolean: Vec<i32>,
    bool_col: Vec<usize>,
    str_vr: Vec<u32>,
    str_col: Vec<usize>,
}

/// One recorded column: the instance, value reference and type.
pub struct Column {
    pub name: String,
    pub inst: usize,
    pub vr: u32,
    pub ty: VarType,
}

pub struct CsvRecorder {
    path: PathBuf,
    out: std::io::BufWriter<std::fs::File>,
    batches: Vec<Batch>,
    /// the current row's values by column: numbers (Real; Integer and Boolean as f64, exact)
    /// and quoted strings; `is_text` marks the string columns
    numbers: Vec<f64>,
    texts: Vec<String>,
    kinds: Vec<CellKind>,
    line: Vec<u8>,
    rows: usize,
    ryu: ryu::Buffer,
}

/// How a column's value is written.
#[derive(Clone, Copy, PartialEq)]
enum CellKind {
    Real,
    Integer,
    Boolean,
    Text,
}

fn quote(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

impl CsvRecorder {
    /// Create the file and write the header.
    pub fn create(path: &Path, columns: &[Column], instances: usize) -> Result<CsvRecorder> {
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
        }
        let file = std::fs::File::create(path).map_err(|e| Error::io(path, e))?;
        let mut out = std::io::BufWriter::with_capacity(1 << 20, file);
        let mut header = String::from("time");
        for c in columns {
            header.push(',');
            header.push_str(&quote(&c.name));
        }
        header.push('\n');
        out.write_all(header.as_bytes())
            .map_err(|e| Error::io(path, e))?;
        let mut batches: Vec<Batch> = (0..instances).map(|_| Batch::default()).collect();
        for (col, c) in columns.iter().enumerate() {
            let b = &mut batches[c.inst];
            match c.ty {
                VarType::Real => {
                    b.real_vr.push(c.vr);
                    b.real_col.push(col);
                }
                VarType::Integer | VarType::Enumeration => {
                    b.int_vr.push(c.vr);
                    b.int_col.push(col);
                }
                VarType::Boolean => {
                    b.bool_vr.push(c.vr);
                    b.bool_col.push(col);
                }
                VarType::String => {
                    b.str_vr.push(c.vr);
                    b.str_col.push(col);
                }
            }
        }
        for b in &mut batches {
            b.real = vec![0.0; b.real_vr.len()];
            b.int = vec![0; b.int_vr.len()];
            b.boolean = vec![0; b.bool_vr.len()];
        }
        let kinds = columns
            .iter()
            .map(|c| match c.ty {
                VarType::Real => CellKind::Real,
                VarType::Integer | VarType::Enumeration => CellKind::Integer,
                VarType::Boolean => CellKind::Boolean,
                VarType::String => CellKind::Text,
            })
            .collect();
        Ok(CsvRecorder {
            path: path.to_path_buf(),
            out,
            batches,
            numbers: vec![0.0; columns.len()],
            texts: vec![String::new(); columns.len()],
            kinds,
            line: Vec::with_capacity(256),
            rows: 0,
            ryu: ryu::Buffer::new(),
        })
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Read every recorded variable now and append the row at `time`. The row is assembled
    /// fully before it reaches the file, so a failure never leaves half a row.
    pub fn sample(&mut self, time: f64, instances: &mut [Instance]) -> Result<()> {
        use std::io::Write as _;
        for (b, inst) in self.batches.iter_mut().zip(instances.iter_mut()) {
            if !b.real_vr.is_empty() {
                inst.get_real(&b.real_vr, &mut b.real)?;
                for (v, &col) in b.real.iter().zip(&b.real_col) {
                    self.numbers[col] = *v;
                }
            }
            if !b.int_vr.is_empty() {
                inst.get_integer(&b.int_vr, &mut b.int)?;
                for (v, &col) in b.int.iter().zip(&b.int_col) {
                    self.numbers[col] = *v as f64;
                }
            }
            if !b.bool_vr.is_empty() {
                inst.get_boolean(&b.bool_vr, &mut b.boolean)?;
                for (v, &col) in b.boolean.iter().zip(&b.bool_col) {
                    self.numbers[col] = if *v != 0 { 1.0 } else { 0.0 };
                }
            }
            if !b.str_vr.is_empty() {
                for (s, &col) in inst.get_string(&b.str_vr)?.into_iter().zip(&b.str_col) {
                    self.texts[col] = quote(&s);
                }
            }
        }
        // formatted straight into the row (no per-cell strings: at 1 kHz with every output
        // recorded, writing the CSV costs more than the models)
        let line = &mut self.line;
        line.clear();
        line.extend_from_slice(crate::values::format_real(time, &mut self.ryu).as_bytes());
        for (col, kind) in self.kinds.iter().enumerate() {
            line.push(b',');
            match kind {
                CellKind::Real => line.extend_from_slice(
                    crate::values::format_real(self.numbers[col], &mut self.ryu).as_bytes(),
                ),
                CellKind::Integer => {
                    let _ = write!(line, "{}", self.numbers[col] as i32);
                }
                CellKind::Boolean => line.push(if self.numbers[col] != 0.0 { b'1' } else { b'0' }),
                CellKind::Text => line.extend_from_slice(self.texts[col].as_bytes()),
            }
        }
        self.line.push(b'\n');
        self.out
            .write_all(&self.line)
            .map_err(|e| Error::io(&self.path, e))?;
        self.rows += 1;
        Ok(())
    }

    /// Flush what was written (also on failure: rows so far stay on disk).
    pub fn flush(&mut self) -> Result<()> {
        self.out.flush().map_err(|e| Error::io(&self.path, e))
    }
}
