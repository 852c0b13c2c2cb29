//! A Parquet table of f64 columns written row by row: the compact, columnar twin of
//! `aviator_neck::report::CsvLog` for the study's outputs (pandas, polars, pyarrow, DuckDB and
//! Matlab read it directly).
//!
//! Rows are buffered by column and written as a row group every [`ROWS_PER_GROUP`] rows
//! (compressed with zstd), so memory stays bounded and a run that stops with an error keeps every
//! row up to the last one pushed: dropping the log (as an early return does) writes the rows
//! still buffered and the file's footer. Only a process that is killed loses the file.

use std::fs::File;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use parquet::basic::{Compression, Repetition, Type as PhysicalType, ZstdLevel};
use parquet::data_type::DoubleType;
use parquet::file::properties::WriterProperties;
use parquet::file::writer::SerializedFileWriter;
use parquet::schema::types::Type;

/// Rows per row group: 20 s of the study at its 10 ms communication step.
pub const ROWS_PER_GROUP: usize = 2000;

/// zstd level: 3 is zstd's own default, a good ratio at a small fraction of the run's time.
const ZSTD_LEVEL: i32 = 3;

/// The Parquet file being written.
pub struct ParquetLog {
    path: PathBuf,
    /// `None` once finished.
    writer: Option<SerializedFileWriter<File>>,
    /// The rows not yet written, one vector per column.
    columns: Vec<Vec<f64>>,
}

impl ParquetLog {
    /// Creates `path` (and its folder) with one required DOUBLE column per name of `header`.
    pub fn create(path: &Path, header: &[String]) -> Result<Self, String> {
        let err = |e: parquet::errors::ParquetError| format!("{}: {e}", path.display());
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        }
        let fields = header
            .iter()
            .map(|name| {
                Type::primitive_type_builder(name, PhysicalType::DOUBLE)
                    .with_repetition(Repetition::REQUIRED)
                    .build()
                    .map(Arc::new)
            })
            .collect::<Result<Vec<_>, _>>()
            .map_err(err)?;
        let schema = Type::group_type_builder("outputs")
            .with_fields(fields)
            .build()
            .map_err(err)?;
        let level = ZstdLevel::try_new(ZSTD_LEVEL).map_err(err)?;
        let properties = WriterProperties::builder()
            .set_compression(Compression::ZSTD(level))
            .set_created_by(format!("aviator-neck {}", env!("CARGO_PKG_VERSION")))
            .build();
        let file = File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let writer =
            SerializedFileWriter::new(file, Arc::new(schema), Arc::new(properties)).map_err(err)?;
        Ok(ParquetLog {
            path: path.to_path_buf(),
            writer: Some(writer),
            columns: header
                .iter()
                .map(|_| Vec::with_capacity(ROWS_PER_GROUP))
                .collect(),
        })
    }

    /// Appends one row (one value per column).
    pub fn row(&mut self, values: &[f64]) -> Result<(), String> {
        if values.len() != self.columns.len() {
            return Err(format!(
                "{}: a row of {} values for {} columns",
                self.path.display(),
                values.len(),
                self.columns.len()
            ));
        }
        for (c, &v) in self.columns.iter_mut().zip(values) {
            c.push(v);
        }
        if self
            .columns
            .first()
            .is_some_and(|c| c.len() >= ROWS_PER_GROUP)
        {
            self.write_group()?;
        }
        Ok(())
    }

    /// Writes the buffered rows and the footer; the file is complete after this.
    pub fn finish(mut self) -> Result<(), String> {
        self.close()
    }

    fn close(&mut self) -> Result<(), String> {
        self.write_group()?;
        match self.writer.take() {
            Some(w) => w
                .close()
                .map(|_| ())
                .map_err(|e| format!("{}: {e}", self.path.display())),
            None => Ok(()),
        }
    }

    /// The buffered rows as one row group.
    fn write_group(&mut self) -> Result<(), String> {
        let path = self.path.display().to_string();
        let err = |e: parquet::errors::ParquetError| format!("{path}: {e}");
        let Some(writer) = self.writer.as_mut() else {
            return Ok(());
        };
        if self.columns.first().is_none_or(Vec::is_empty) {
            return Ok(());
        }
        let mut group = writer.next_row_group().map_err(err)?;
        let mut k = 0;
        while let Some(mut column) = group.next_column().map_err(err)? {
            column
                .typed::<DoubleType>()
                .write_batch(&self.columns[k], None, None)
                .map_err(err)?;
            column.close().map_err(err)?;
            self.columns[k].clear();
            k += 1;
        }
        group.close().map_err(err)?;
        Ok(())
    }
}

impl Drop for ParquetLog {
    /// A log dropped unfinished (an error further up) still ends as a readable file.
    fn drop(&mut self) {
        if self.writer.is_some()
            && let Err(e) = self.close()
        {
            eprintln!("{e}");
        }
    }
}
