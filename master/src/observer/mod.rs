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
use crate::fmi::direct::Instances;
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
    integer: Batch<IntegerKind>,
    boolean: Batch<BooleanKind>,
    string: Batch<StringKind>,
}

/// The Reals of one instance whose columns are consecutive in the row (as
/// [`select::columns`] gives them): read into the row directly, one call.
struct DirectReals {
    inst: usize,
    vr: Vec<u32>,
    /// The first column.
    at: usize,
}

/// Reads the recorded columns from the instances into a [`Row`].
pub struct Sampler {
    /// The usual row, decided once: per instance with recorded Reals only, in consecutive
    /// columns, one read straight into the row; nothing else to read.
    direct: Option<Vec<DirectReals>>,
    /// Every other row: per instance one batch per type.
    batches: Vec<InstanceBatches>,
    numbers: Vec<f64>,
    texts: Vec<String>,
    rows: usize,
    /// The columns recorded scaled (column, factor, offset): usually none.
    scaled: Vec<(usize, f64, f64)>,
    /// The instances that may ask for extra rows (see [`Instance::extra_rows`]), found at the
    /// first row: an FMI 2.0 Co-Simulation instance in process never does (only Model
    /// Exchange instances have event rows), so the usual system asks none of its instances
    /// at each row.
    extra: Option<Vec<usize>>,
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
        let direct = batches
            .iter()
            .enumerate()
            .filter(|(_, b)| !b.real.vr.is_empty())
            .map(|(inst, b)| {
                let col = &b.real.col;
                let consecutive = col.windows(2).all(|w| w[1] == w[0] + 1);
                consecutive.then(|| DirectReals {
                    inst,
                    vr: b.real.vr.clone(),
                    at: col[0],
                })
            })
            .collect::<Option<Vec<_>>>()
            .filter(|_| {
                batches.iter().all(|b| {
                    b.integer.vr.is_empty() && b.boolean.vr.is_empty() && b.string.vr.is_empty()
                })
            });
        Sampler {
            direct,
            batches,
            numbers: vec![f64::NAN; columns.len()],
            texts: vec![String::new(); columns.len()],
            rows: 0,
            scaled: columns
                .iter()
                .enumerate()
                .filter_map(|(k, c)| c.scale.map(|(f, o)| (k, f, o)))
                .collect(),
            extra: None,
        }
    }

    /// Rows sampled so far.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// The extra rows the instances ask for (see [`Instance::extra_rows`]), oldest first,
    /// then the row at `time` ([`Sampler::sample`]).
    /// (`instances`: the boxed instances, or those a run steps directly, see
    /// [`crate::fmi::direct`])
    pub fn sample_after_extra_rows<S: Instances + ?Sized>(
        &mut self,
        time: f64,
        instances: &mut S,
        observers: &mut [&mut dyn Observer],
    ) -> Result<()> {
        if self.extra.as_ref().is_some_and(Vec::is_empty) {
            return self.sample(time, instances, observers);
        }
        self.extra_rows_then_sample(time, instances, observers)
    }

    /// [`Sampler::sample_after_extra_rows`] when some instance may have extra rows (or at
    /// the first row, which finds out): out of line, so that the usual row does not pay for
    /// its frame.
    #[inline(never)]
    fn extra_rows_then_sample<S: Instances + ?Sized>(
        &mut self,
        time: f64,
        instances: &mut S,
        observers: &mut [&mut dyn Observer],
    ) -> Result<()> {
        let candidates = self
            .extra
            .get_or_insert_with(|| {
                (0..instances.count())
                    .filter(|&i| instances.at(i).may_have_extra_rows())
                    .collect()
            })
            .len();
        for j in 0..candidates {
            let i = self.extra.as_ref().map_or(0, |e| e[j]);
            let n = instances.at(i).extra_rows();
            if n == 0 {
                continue;
            }
            for k in 0..n {
                let at = instances.at(i).replay_extra_row(Some(k));
                let r = self.sample(at, instances, observers);
                if r.is_err() {
                    instances.at(i).replay_extra_row(None);
                    return r;
                }
            }
            instances.at(i).replay_extra_row(None);
            instances.at(i).clear_extra_rows();
        }
        self.sample(time, instances, observers)
    }

    /// Read every recorded variable now and hand the row at `time` to every observer. The
    /// row is complete before any observer sees it.
    pub fn sample<S: Instances + ?Sized>(
        &mut self,
        time: f64,
        instances: &mut S,
        observers: &mut [&mut dyn Observer],
    ) -> Result<()> {
        let (numbers, texts) = (&mut self.numbers, &mut self.texts);
        if let Some(direct) = &self.direct {
            // the usual case: one read per instance straight into the row
            for d in direct {
                let cols = &mut numbers[d.at..d.at + d.vr.len()];
                instances.at(d.inst).get_real(&d.vr, cols)?;
            }
        } else {
            let n = instances.count();
            for (i, b) in self.batches.iter_mut().enumerate().take(n) {
                let inst = instances.at(i);
                b.real.read(inst, |col, v| numbers[col] = *v)?;
                b.integer.read(inst, |col, v| numbers[col] = *v as f64)?;
                b.boolean
                    .read(inst, |col, v| numbers[col] = if *v { 1.0 } else { 0.0 })?;
                b.string.read(inst, |col, v| {
                    texts[col].clear();
                    texts[col].push_str(v);
                })?;
            }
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::{StepOutcome, StepResult};

    /// An instance whose variable `vr` reads `vr + time` (Real), `10 vr` (Integer), `vr` odd
    /// (Boolean), `s<vr>` (String); its extra rows are at the times in `extra`.
    struct Fake {
        time: f64,
        extra: Vec<f64>,
        replaying: Option<f64>,
    }

    impl Fake {
        fn boxed(time: f64) -> Box<dyn Instance> {
            Box::new(Fake {
                time,
                extra: Vec::new(),
                replaying: None,
            })
        }
    }

    impl Instance for Fake {
        fn name(&self) -> &str {
            "fake"
        }
        fn setup_experiment(&mut self, _: Option<f64>, _: f64, _: Option<f64>) -> Result<()> {
            Ok(())
        }
        fn enter_initialization_mode(&mut self) -> Result<()> {
            Ok(())
        }
        fn exit_initialization_mode(&mut self) -> Result<()> {
            Ok(())
        }
        fn terminate(&mut self) -> Result<()> {
            Ok(())
        }
        fn get_real(&mut self, vr: &[u32], out: &mut [f64]) -> Result<()> {
            let t = self.replaying.unwrap_or(self.time);
            for (o, &v) in out.iter_mut().zip(vr) {
                *o = v as f64 + t;
            }
            Ok(())
        }
        fn set_real(&mut self, _: &[u32], _: &[f64]) -> Result<()> {
            Ok(())
        }
        fn get_integer(&mut self, vr: &[u32], out: &mut [i32]) -> Result<()> {
            for (o, &v) in out.iter_mut().zip(vr) {
                *o = 10 * v as i32;
            }
            Ok(())
        }
        fn set_integer(&mut self, _: &[u32], _: &[i32]) -> Result<()> {
            Ok(())
        }
        fn get_boolean(&mut self, vr: &[u32], out: &mut [bool]) -> Result<()> {
            for (o, &v) in out.iter_mut().zip(vr) {
                *o = v % 2 == 1;
            }
            Ok(())
        }
        fn set_boolean(&mut self, _: &[u32], _: &[bool]) -> Result<()> {
            Ok(())
        }
        fn get_string(&mut self, vr: &[u32], out: &mut [String]) -> Result<()> {
            for (o, &v) in out.iter_mut().zip(vr) {
                *o = format!("s{v}");
            }
            Ok(())
        }
        fn set_string(&mut self, _: &[u32], _: &[String]) -> Result<()> {
            Ok(())
        }
        fn do_step(&mut self, t: f64, h: f64) -> StepOutcome {
            self.time = t + h;
            Ok(StepResult::Completed)
        }
        fn extra_rows(&self) -> usize {
            self.extra.len()
        }
        fn replay_extra_row(&mut self, k: Option<usize>) -> f64 {
            self.replaying = k.map(|k| self.extra[k]);
            self.replaying.unwrap_or(f64::NAN)
        }
        fn clear_extra_rows(&mut self) {
            self.extra.clear();
        }
    }

    #[derive(Default)]
    struct Rows(Vec<(f64, Vec<f64>, Vec<String>)>);

    impl Observer for Rows {
        fn observe(&mut self, row: &Row<'_>) -> Result<()> {
            self.0
                .push((row.time, row.numbers.to_vec(), row.texts.to_vec()));
            Ok(())
        }
    }

    fn col(inst: usize, vr: u32, ty: VarType) -> Column {
        Column {
            name: format!("{inst}.{vr}"),
            inst,
            vr,
            ty,
            scale: None,
        }
    }

    #[test]
    fn reals_in_consecutive_columns_are_read_into_the_row() {
        // instance 1 records nothing
        let columns = [
            col(0, 3, VarType::Real),
            col(0, 1, VarType::Real),
            col(2, 7, VarType::Real),
        ];
        let mut instances = [Fake::boxed(0.5), Fake::boxed(9.0), Fake::boxed(0.25)];
        let mut sampler = Sampler::new(&columns, instances.len());
        assert!(sampler.direct.is_some());
        let mut rows = Rows::default();
        sampler
            .sample(0.0, &mut instances[..], &mut [&mut rows])
            .unwrap();
        instances[0].do_step(0.5, 0.5).unwrap();
        sampler
            .sample_after_extra_rows(1.0, &mut instances[..], &mut [&mut rows])
            .unwrap();
        assert_eq!(rows.0[0].0, 0.0);
        assert_eq!(rows.0[0].1, [3.5, 1.5, 7.25]);
        assert_eq!(rows.0[1].0, 1.0);
        assert_eq!(rows.0[1].1, [4.0, 2.0, 7.25]);
        assert_eq!(sampler.rows(), 2);
    }

    #[test]
    fn every_type_and_scattered_columns_go_to_their_columns() {
        let mut scaled = col(0, 5, VarType::Real);
        scaled.scale = Some((2.0, -1.0));
        let columns = [
            col(0, 3, VarType::Real),
            col(1, 2, VarType::Real),
            col(0, 4, VarType::Integer),
            col(1, 5, VarType::Boolean),
            col(1, 6, VarType::Boolean),
            col(0, 9, VarType::String),
            scaled,
            col(0, 8, VarType::Enumeration),
        ];
        let mut instances = [Fake::boxed(0.5), Fake::boxed(0.25)];
        let mut sampler = Sampler::new(&columns, instances.len());
        assert!(sampler.direct.is_none());
        let mut rows = Rows::default();
        sampler
            .sample_after_extra_rows(2.0, &mut instances[..], &mut [&mut rows])
            .unwrap();
        let (time, numbers, texts) = &rows.0[0];
        assert_eq!(*time, 2.0);
        assert_eq!(numbers[..5], [3.5, 2.25, 40.0, 1.0, 0.0]);
        assert!(numbers[5].is_nan());
        assert_eq!(numbers[6..], [2.0 * 5.5 - 1.0, 80.0]);
        assert_eq!(texts[5], "s9");
        assert!(texts
            .iter()
            .enumerate()
            .all(|(k, t)| k == 5 || t.is_empty()));
    }

    #[test]
    fn extra_rows_come_before_the_row_whenever_an_instance_asks() {
        let columns = [col(0, 1, VarType::Real), col(1, 2, VarType::Real)];
        let mut instances = [Fake::boxed(0.0), Fake::boxed(0.0)];
        let mut sampler = Sampler::new(&columns, instances.len());
        let mut rows = Rows::default();
        // a first row without extra rows, then one after an instance recorded two
        sampler
            .sample_after_extra_rows(0.1, &mut instances[..], &mut [&mut rows])
            .unwrap();
        // instance 1 stepped to 0.5 and asks for rows at 0.3 and 0.4 (a boxed trait
        // object: replaced by one in that state)
        instances[1] = Box::new(Fake {
            time: 0.5,
            extra: vec![0.3, 0.4],
            replaying: None,
        });
        sampler
            .sample_after_extra_rows(0.5, &mut instances[..], &mut [&mut rows])
            .unwrap();
        sampler
            .sample_after_extra_rows(0.6, &mut instances[..], &mut [&mut rows])
            .unwrap();
        let got: Vec<(f64, Vec<f64>)> = rows.0.iter().map(|r| (r.0, r.1.clone())).collect();
        assert_eq!(
            got,
            [
                (0.1, vec![1.0, 2.0]),
                (0.3, vec![1.0, 2.0 + 0.3]),
                (0.4, vec![1.0, 2.0 + 0.4]),
                (0.5, vec![1.0, 2.5]),
                (0.6, vec![1.0, 2.5]),
            ]
        );
    }
}
