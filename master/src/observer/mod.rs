//! Observe: what a run records and who receives it. [`select::columns`] chooses the recorded
//! variables (globs), a [`Sampler`] reads them from the instances at each communication
//! point, one batch per instance and type, and every [`Observer`] gets the row: the
//! [`csv::CsvWriter`] (result files), the [`memory::MemoryObserver`] (results kept in memory,
//! for Python and tests), the [`summary::SummaryObserver`] (min/max/mean/RMS/final per
//! column, for parameter studies), or a front end's progress display.

pub mod csv;
pub mod memory;
pub mod quantities;
pub mod select;
pub mod summary;

pub use self::csv::CsvWriter;
pub use memory::MemoryObserver;
pub use quantities::{QuantitiesObserver, Quantity, QuantityKind, QuantityValue};
pub use select::columns;
pub use summary::{ColumnSummary, SummaryObserver};

use crate::error::Result;
use crate::fmi::direct::AsInstance;
use crate::fmi::model_description::VarType;
use crate::fmi::Instance;
use crate::values::{BooleanKind, IntegerKind, RealKind, StringKind, ValueKind};

/// One recorded column: the instance, value reference and type.
#[derive(Debug, Clone)]
pub struct Column {
    pub name: String,
    pub inst: usize,
    pub vr: u32,
    pub ty: VarType,
    /// A Real column recorded as `factor * value + offset` (a system connector's value, see
    /// [`crate::system::SystemConnector`]); None: as read.
    pub scale: Option<(f64, f64)>,
}

/// The values of the recorded columns at one communication point.
#[derive(Debug, Clone, Copy)]
pub struct Row<'a> {
    pub time: f64,
    /// per column: Real as is, Integer and Enumeration exactly as f64, Boolean 0 or 1; NaN for
    /// String columns
    pub numbers: &'a [f64],
    /// per column: the text of String columns, empty for the others
    pub texts: &'a [String],
}

/// Receives what a run records. Every method but [`Observer::observe`] has a default.
pub trait Observer {
    /// Before the first row, with the recorded columns (in row order).
    fn start(&mut self, _columns: &[Column]) -> Result<()> {
        Ok(())
    }

    /// One row, at the start time and then every output interval.
    fn observe(&mut self, row: &Row<'_>) -> Result<()>;

    /// Now and then during the stepping: `done` of `total` steps.
    fn progress(&mut self, _done: usize, _total: usize) {}

    /// After the last row, also when the run failed (flush what was written).
    fn finish(&mut self) -> Result<()> {
        Ok(())
    }
}

/// The recorded variables of one instance and type, read with one call.
struct Batch<K: ValueKind> {
    vr: Vec<u32>,
    values: Vec<K::V>,
    col: Vec<usize>,
}

impl<K: ValueKind> Default for Batch<K> {
    fn default() -> Self {
        Batch {
            vr: Vec::new(),
            values: Vec::new(),
            col: Vec::new(),
        }
    }
}

impl<K: ValueKind> Batch<K> {
    fn add(&mut self, vr: u32, col: usize) {
        self.vr.push(vr);
        self.values.push(K::V::default());
        self.col.push(col);
    }

    /// Read the batch and hand each value to `store` with its column.
    #[inline]
    fn read(&mut self, inst: &mut dyn Instance, mut store: impl FnMut(usize, &K::V)) -> Result<()> {
        if !self.vr.is_empty() {
            K::get(inst, &self.vr, &mut self.values)?;
            for (v, &col) in self.values.iter().zip(&self.col) {
                store(col, v);
            }
        }
        Ok(())
    }
}

#[derive(Default)]
struct InstanceBatches {
    real: Batch<RealKind>,
    /// The columns of `real` when they are consecutive in the row (as [`select::columns`]
    /// gives them): read into the row directly.
    real_columns: Option<std::ops::Range<usize>>,
    integer: Batch<IntegerKind>,
    boolean: Batch<BooleanKind>,
    string: Batch<StringKind>,
}

/// Reads the recorded columns from the instances into a [`Row`].
pub struct Sampler {
    batches: Vec<InstanceBatches>,
    numbers: Vec<f64>,
    texts: Vec<String>,
    rows: usize,
    /// The columns recorded scaled (column, factor, offset): usually none.
    scaled: Vec<(usize, f64, f64)>,
}

impl Sampler {
    pub fn new(columns: &[Column], instances: usize) -> Sampler {
        let mut batches: Vec<InstanceBatches> =
            (0..instances).map(|_| InstanceBatches::default()).collect();
        for (col, c) in columns.iter().enumerate() {
            let b = &mut batches[c.inst];
            match c.ty {
                VarType::Real => b.real.add(c.vr, col),
                VarType::Integer | VarType::Enumeration => b.integer.add(c.vr, col),
                VarType::Boolean => b.boolean.add(c.vr, col),
                VarType::String => b.string.add(c.vr, col),
            }
        }
        for b in &mut batches {
            let col = &b.real.col;
            if !col.is_empty() && col.windows(2).all(|w| w[1] == w[0] + 1) {
                b.real_columns = Some(col[0]..col[0] + col.len());
            }
        }
        Sampler {
            batches,
            numbers: vec![f64::NAN; columns.len()],
            texts: vec![String::new(); columns.len()],
            rows: 0,
            scaled: columns
                .iter()
                .enumerate()
                .filter_map(|(k, c)| c.scale.map(|(f, o)| (k, f, o)))
                .collect(),
        }
    }

    /// Rows sampled so far.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// Read every recorded variable now and hand the row at `time` to every observer. The
    /// row is complete before any observer sees it.
    /// The extra rows the instances ask for (see [`Instance::extra_rows`]), oldest first,
    /// then the row at `time` ([`Sampler::sample`]).
    /// (`instances`: the boxed instances, or those a run steps directly, see
    /// [`crate::fmi::direct`])
    pub fn sample_after_extra_rows<I: AsInstance>(
        &mut self,
        time: f64,
        instances: &mut [I],
        observers: &mut [&mut dyn Observer],
    ) -> Result<()> {
        for i in 0..instances.len() {
            let n = instances[i].instance().extra_rows();
            if n == 0 {
                continue;
            }
            for k in 0..n {
                let at = instances[i].instance().replay_extra_row(Some(k));
                let r = self.sample(at, instances, observers);
                if r.is_err() {
                    instances[i].instance().replay_extra_row(None);
                    return r;
                }
            }
            instances[i].instance().replay_extra_row(None);
            instances[i].instance().clear_extra_rows();
        }
        self.sample(time, instances, observers)
    }

    pub fn sample<I: AsInstance>(
        &mut self,
        time: f64,
        instances: &mut [I],
        observers: &mut [&mut dyn Observer],
    ) -> Result<()> {
        let (numbers, texts) = (&mut self.numbers, &mut self.texts);
        for (b, inst) in self.batches.iter_mut().zip(instances.iter_mut()) {
            let inst = inst.instance();
            match b.real_columns.clone() {
                // the usual case: straight into the row
                Some(cols) => inst.get_real(&b.real.vr, &mut numbers[cols])?,
                None => b.real.read(inst, |col, v| numbers[col] = *v)?,
            }
            b.integer.read(inst, |col, v| numbers[col] = *v as f64)?;
            b.boolean
                .read(inst, |col, v| numbers[col] = if *v { 1.0 } else { 0.0 })?;
            b.string.read(inst, |col, v| {
                texts[col].clear();
                texts[col].push_str(v);
            })?;
        }
        for &(col, f, o) in &self.scaled {
            numbers[col] = f * numbers[col] + o;
        }
        // the FMI calls are done: the observers may touch their buffers (see crate::crash)
        crate::crash::leave();
        let row = Row {
            time,
            numbers: &self.numbers,
            texts: &self.texts,
        };
        for o in observers.iter_mut() {
            o.observe(&row)?;
        }
        self.rows += 1;
        Ok(())
    }
}
