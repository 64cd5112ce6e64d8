//! The summary table: one row per case, `index`, the parameters, the metrics, `status` (ok
//! or failed), `message` (why it failed) and `wall_time` (s). Rows are appended to
//! `summary.csv` as the cases finish (whole lines, flushed: an interrupted study keeps them
//! and `--resume` reads them back); at the end the table is rewritten in case order and as
//! `summary.parquet` (typed columns: Int64, Float64, Boolean, Utf8; missing metrics of a
//! failed case are null). Reals are written in shortest round-trip form, so the CSV and the
//! Parquet file hold the same numbers bit for bit.

use super::spec::{Block, Dist, Param};
use super::{CaseResult, Status, Study, FIXED_COLUMNS};
use crate::error::{Error, Result};
use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// A column's type in the Parquet file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    Int,
    Real,
    Bool,
    Text,
}

/// The table's layout and its rows (cells as text, by case index).
#[derive(Debug, Clone)]
pub struct Summary {
    pub header: Vec<String>,
    pub kinds: Vec<Kind>,
    pub rows: BTreeMap<usize, Vec<String>>,
}

fn kind_of(values: impl Iterator<Item = Param>) -> Kind {
    let mut k: Option<Kind> = None;
    for p in values {
        let this = match p {
            Param::Int(_) => Kind::Int,
            Param::Real(_) => Kind::Real,
            Param::Bool(_) => Kind::Bool,
            Param::Text(_) => Kind::Text,
        };
        k = Some(match (k, this) {
            (None, t) => t,
            (Some(a), b) if a == b => a,
            (Some(Kind::Int), Kind::Real) | (Some(Kind::Real), Kind::Int) => Kind::Real,
            _ => Kind::Text,
        });
    }
    k.unwrap_or(Kind::Text)
}

fn param_kinds(blocks: &[Block]) -> Vec<Kind> {
    let mut kinds = Vec::new();
    for b in blocks {
        match b {
            Block::Rows { names, rows } => {
                for c in 0..names.len() {
                    kinds.push(kind_of(rows.iter().map(|r| r[c].clone())));
                }
            }
            Block::MonteCarlo { vars, .. } => {
                for (_, d) in vars {
                    kinds.push(match d {
                        Dist::Choice(values) => kind_of(values.iter().cloned()),
                        _ => Kind::Real,
                    });
                }
            }
        }
    }
    kinds
}

impl Summary {
    /// An empty table for `study`.
    pub fn new(study: &Study) -> Summary {
        let mut header = vec![FIXED_COLUMNS[0].to_string()];
        let mut kinds = vec![Kind::Int];
        header.extend(study.cases.names.iter().cloned());
        kinds.extend(param_kinds(&study.spec.blocks));
        for m in &study.metric_names {
            header.push(m.clone());
            kinds.push(Kind::Real);
        }
        for (name, kind) in [
            (FIXED_COLUMNS[1], Kind::Text),
            (FIXED_COLUMNS[2], Kind::Text),
            (FIXED_COLUMNS[3], Kind::Real),
        ] {
            header.push(name.into());
            kinds.push(kind);
        }
        Summary {
            header,
            kinds,
            rows: BTreeMap::new(),
        }
    }

    /// The cells of a result.
    pub fn cells(study: &Study, r: &CaseResult) -> Vec<String> {
        let mut b = ryu::Buffer::new();
        let mut cells = vec![r.index.to_string()];
        cells.extend(study.cases.case(r.index).iter().map(Param::text));
        match &r.status {
            Status::Ok => {
                for m in &r.metrics {
                    cells.push(crate::values::format_real(*m, &mut b).to_string());
                }
                cells.extend(["ok".to_string(), String::new()]);
            }
            Status::Failed(msg) => {
                cells.extend(study.metric_names.iter().map(|_| String::new()));
                cells.extend(["failed".to_string(), msg.clone()]);
            }
        }
        cells.push(crate::values::format_real(r.wall, &mut b).to_string());
        cells
    }

    /// Read a summary CSV written for a table of this layout: its whole rows (a last line
    /// cut short by a crash is left out). A file of another layout is an error.
    pub fn read_rows(&mut self, path: &Path) -> Result<()> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        // only whole lines: the writer ends every row with a newline
        let whole = match text.rfind('\n') {
            Some(p) => &text[..=p],
            None => "",
        };
        let mut reader = csv::ReaderBuilder::new()
            .has_headers(true)
            .from_reader(whole.as_bytes());
        let header: Vec<String> = reader
            .headers()
            .map_err(|e| Error::invalid(format!("{}: {e}", path.display())))?
            .iter()
            .map(String::from)
            .collect();
        if header != self.header {
            return Err(Error::invalid(format!(
                "{}: its columns ({}) are not this study's ({}); was the spec changed?",
                path.display(),
                header.join(","),
                self.header.join(",")
            )));
        }
        for (line, rec) in reader.records().enumerate() {
            let rec = rec.map_err(|e| Error::invalid(format!("{}: {e}", path.display())))?;
            let cells: Vec<String> = rec.iter().map(String::from).collect();
            let index = cells[0].parse::<usize>().map_err(|_| {
                Error::invalid(format!(
                    "{}: row {}: \"{}\" is not a case index",
                    path.display(),
                    line + 1,
                    cells[0]
                ))
            })?;
            if self.rows.insert(index, cells).is_some() {
                return Err(Error::invalid(format!(
                    "{}: case {index} is there twice",
                    path.display()
                )));
            }
        }
        Ok(())
    }

    /// Write the table in case order: `summary.csv` and `summary.parquet` in `dir`, each
    /// through a temporary file renamed into place.
    pub fn write(&self, dir: &Path) -> Result<()> {
        let csv_path = dir.join("summary.csv");
        let tmp = dir.join(".summary.csv.tmp");
        {
            let mut w = csv::Writer::from_path(&tmp).map_err(|e| csv_error(&tmp, e))?;
            w.write_record(&self.header)
                .map_err(|e| csv_error(&tmp, e))?;
            for cells in self.rows.values() {
                w.write_record(cells).map_err(|e| csv_error(&tmp, e))?;
            }
            w.flush().map_err(|e| Error::io(&tmp, e))?;
        }
        std::fs::rename(&tmp, &csv_path).map_err(|e| Error::io(&csv_path, e))?;
        self.write_parquet(&dir.join("summary.parquet"))
    }

    fn write_parquet(&self, path: &Path) -> Result<()> {
        use arrow_array::{ArrayRef, BooleanArray, Float64Array, Int64Array, StringArray};
        use arrow_schema::{DataType, Field, Schema};
        let mut fields = Vec::new();
        let mut arrays: Vec<ArrayRef> = Vec::new();
        for (c, (name, kind)) in self.header.iter().zip(&self.kinds).enumerate() {
            let cells = self.rows.values().map(|r| r[c].as_str());
            let (ty, array): (DataType, ArrayRef) = match kind {
                Kind::Int => (
                    DataType::Int64,
                    Arc::new(cells.map(|s| s.parse::<i64>().ok()).collect::<Int64Array>()),
                ),
                Kind::Real => (
                    DataType::Float64,
                    Arc::new(
                        cells
                            .map(|s| (!s.is_empty()).then(|| s.parse::<f64>().ok()).flatten())
                            .collect::<Float64Array>(),
                    ),
                ),
                Kind::Bool => (
                    DataType::Boolean,
                    Arc::new(
                        cells
                            .map(|s| s.parse::<bool>().ok())
                            .collect::<BooleanArray>(),
                    ),
                ),
                Kind::Text => (
                    DataType::Utf8,
                    Arc::new(cells.map(Some).collect::<StringArray>()),
                ),
            };
            fields.push(Field::new(name, ty, true));
            arrays.push(array);
        }
        let schema = Arc::new(Schema::new(fields));
        let batch = arrow_array::RecordBatch::try_new(schema.clone(), arrays)
            .map_err(|e| Error::invalid(format!("{}: {e}", path.display())))?;
        let tmp = path.with_file_name(".summary.parquet.tmp");
        let file = std::fs::File::create(&tmp).map_err(|e| Error::io(&tmp, e))?;
        let pq =
            |e: parquet::errors::ParquetError| Error::invalid(format!("{}: {e}", path.display()));
        let mut w = parquet::arrow::ArrowWriter::try_new(file, schema, None).map_err(pq)?;
        w.write(&batch).map_err(pq)?;
        w.close().map_err(pq)?;
        std::fs::rename(&tmp, path).map_err(|e| Error::io(path, e))
    }
}

fn csv_error(path: &Path, e: csv::Error) -> Error {
    Error::invalid(format!("{}: {e}", path.display()))
}

/// Appends rows to a summary CSV as cases finish: one whole line per write, flushed.
pub struct LiveCsv {
    file: std::fs::File,
    path: PathBuf,
}

impl LiveCsv {
    /// Open `path` to append to (writing the header when it is new or empty).
    pub fn open(path: &Path, header: &[String]) -> Result<LiveCsv> {
        let fresh = std::fs::metadata(path).map_or(true, |m| m.len() == 0);
        let mut file = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(path)
            .map_err(|e| Error::io(path, e))?;
        if fresh {
            file.write_all(&line(header))
                .map_err(|e| Error::io(path, e))?;
        } else {
            // a line cut short by a crash (never read back as a row): cut it off, so the
            // next row starts a line of its own
            let text = std::fs::read(path).map_err(|e| Error::io(path, e))?;
            if text.last().is_some_and(|&b| b != b'\n') {
                let keep = text.iter().rposition(|&b| b == b'\n').map_or(0, |p| p + 1);
                file.set_len(keep as u64).map_err(|e| Error::io(path, e))?;
            }
        }
        Ok(LiveCsv {
            file,
            path: path.to_path_buf(),
        })
    }

    pub fn append(&mut self, cells: &[String]) -> Result<()> {
        self.file
            .write_all(&line(cells))
            .and_then(|()| self.file.flush())
            .map_err(|e| Error::io(&self.path, e))
    }
}

fn line(cells: &[String]) -> Vec<u8> {
    let mut w = csv::WriterBuilder::new().from_writer(Vec::new());
    // writing to memory cannot fail
    let _ = w.write_record(cells);
    w.into_inner().unwrap_or_default()
}

/// The directory of shard `k` of `n` in a study's output directory.
pub fn shard_dir(out: &Path, k: usize, n: usize) -> PathBuf {
    out.join(format!("shard-{k}-of-{n}"))
}

/// Combine the shards' summaries in `dir` (`shard-K-of-N/summary.csv`) into `dir`'s
/// summary; every case of `study` must be there exactly once. Returns (cases, shards).
pub fn merge(study: &Study, dir: &Path) -> Result<(usize, usize)> {
    let mut table = Summary::new(study);
    let mut shards: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| Error::io(dir, e))?
        .filter_map(|e| e.ok())
        .map(|e| e.path())
        .filter(|p| {
            p.is_dir()
                && p.file_name()
                    .and_then(|n| n.to_str())
                    .is_some_and(|n| n.starts_with("shard-"))
        })
        .collect();
    shards.sort();
    if shards.is_empty() {
        return Err(Error::invalid(format!(
            "{}: no shard-K-of-N directories to merge",
            dir.display()
        )));
    }
    let total = study.cases.len();
    let mut count = vec![0usize; total];
    for s in &shards {
        let path = s.join("summary.csv");
        let mut part = Summary::new(study);
        part.read_rows(&path)?;
        for (i, cells) in part.rows {
            if i >= total {
                return Err(Error::invalid(format!(
                    "{}: case {i} is not in the study (it has {total} cases)",
                    path.display()
                )));
            }
            count[i] += 1;
            table.rows.insert(i, cells);
        }
    }
    let listed = |which: Vec<usize>| {
        let mut s: Vec<String> = which.iter().take(10).map(|i| i.to_string()).collect();
        if which.len() > 10 {
            s.push(format!("... ({} in all)", which.len()));
        }
        s.join(", ")
    };
    let twice: Vec<usize> = (0..total).filter(|&i| count[i] > 1).collect();
    if !twice.is_empty() {
        return Err(Error::invalid(format!(
            "{}: cases in more than one shard: {}",
            dir.display(),
            listed(twice)
        )));
    }
    let missing: Vec<usize> = (0..total).filter(|&i| count[i] == 0).collect();
    if !missing.is_empty() {
        return Err(Error::invalid(format!(
            "{}: cases missing from the shards: {}",
            dir.display(),
            listed(missing)
        )));
    }
    table.write(dir)?;
    Ok((total, shards.len()))
}
