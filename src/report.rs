//! Result files of long runs: CSV written row by row (so a run that stops early keeps what it
//! wrote) and PNG line plots.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use plotters::prelude::*;
use thiserror::Error;

/// Errors writing results.
#[derive(Debug, Error)]
pub enum ReportError {
    /// File system or CSV error, with the file.
    #[error("{path}: {message}")]
    Write {
        /// File being written.
        path: PathBuf,
        /// Cause.
        message: String,
    },
    /// A plot could not be drawn.
    #[error("plot {path}: {message}")]
    Plot {
        /// PNG being drawn.
        path: PathBuf,
        /// Cause.
        message: String,
    },
}

/// A CSV file written one row at a time, flushed every `flush_every` rows and on drop.
///
/// Numbers are written in the shortest form that reads back to the same `f64` (the `ryu`
/// algorithm, the same digits as Rust's `{:?}`), straight into the file's buffer: formatting
/// was a fifth of the main study's wall time when each number went through `format!`. A
/// column whose value has the same bits as in the row above reuses that row's text (a third of
/// the main study's cells do: inputs, flags, saturated and resting muscles), and a row goes to
/// the file's buffer as one slice.
pub struct CsvLog {
    path: PathBuf,
    writer: BufWriter<File>,
    number: ryu::Buffer,
    /// Per column, the last value's bits and its text.
    last: Vec<(u64, CellText)>,
    /// The row being written.
    line: Vec<u8>,
    rows: usize,
    flush_every: usize,
}

/// A number's text as the CSV holds it (ryu writes at most 24 bytes).
#[derive(Debug, Clone, Copy)]
struct CellText {
    bytes: [u8; 24],
    len: u8,
}

impl CellText {
    fn new(text: &str) -> Self {
        let mut bytes = [0; 24];
        bytes[..text.len()].copy_from_slice(text.as_bytes());
        CellText {
            bytes,
            len: text.len() as u8,
        }
    }

    fn as_bytes(&self) -> &[u8] {
        &self.bytes[..usize::from(self.len)]
    }
}

impl CsvLog {
    /// Creates the file (and its folder) and writes the header (names quoted where CSV needs
    /// it).
    pub fn create(path: &Path, header: &[String]) -> Result<Self, ReportError> {
        let err = |e: &dyn std::fmt::Display| ReportError::Write {
            path: path.to_path_buf(),
            message: e.to_string(),
        };
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir).map_err(|e| err(&e))?;
        }
        let mut head = csv::Writer::from_writer(Vec::new());
        head.write_record(header).map_err(|e| err(&e))?;
        let head = head.into_inner().map_err(|e| err(&e))?;
        let mut writer =
            BufWriter::with_capacity(1 << 16, File::create(path).map_err(|e| err(&e))?);
        writer.write_all(&head).map_err(|e| err(&e))?;
        Ok(CsvLog {
            path: path.to_path_buf(),
            writer,
            number: ryu::Buffer::new(),
            last: Vec::new(),
            line: Vec::new(),
            rows: 0,
            flush_every: 100,
        })
    }

    /// Appends one row of numbers (each in its shortest round-trip form).
    pub fn row(&mut self, values: &[f64]) -> Result<(), ReportError> {
        if self.last.len() != values.len() {
            // A start that is a true entry: the bits of one NaN, and its text.
            let nan = f64::from_bits(u64::MAX);
            let start = (nan.to_bits(), CellText::new(self.number.format(nan)));
            self.last = vec![start; values.len()];
        }
        self.line.clear();
        for (i, (v, last)) in values.iter().zip(&mut self.last).enumerate() {
            if i > 0 {
                self.line.push(b',');
            }
            if v.to_bits() != last.0 {
                *last = (v.to_bits(), CellText::new(self.number.format(*v)));
            }
            self.line.extend_from_slice(last.1.as_bytes());
        }
        self.line.push(b'\n');
        self.writer
            .write_all(&self.line)
            .map_err(|e| self.error(&e))?;
        self.rows += 1;
        if self.rows.is_multiple_of(self.flush_every) {
            self.flush()?;
        }
        Ok(())
    }

    /// Flushes what is buffered.
    pub fn flush(&mut self) -> Result<(), ReportError> {
        self.writer.flush().map_err(|e| self.error(&e))
    }

    fn error(&self, e: &std::io::Error) -> ReportError {
        ReportError::Write {
            path: self.path.clone(),
            message: e.to_string(),
        }
    }
}

impl Drop for CsvLog {
    fn drop(&mut self) {
        let _ = self.writer.flush();
    }
}

/// One line of a plot.
pub struct Line<'a> {
    /// Legend label.
    pub label: &'a str,
    /// y values, one per time sample.
    pub values: &'a [f64],
}

/// Draws lines against time into a PNG of 1200×700 pixels.
pub fn plot_lines(
    path: &Path,
    title: &str,
    y_label: &str,
    time: &[f64],
    lines: &[Line],
) -> Result<(), ReportError> {
    let err = |e: &dyn std::fmt::Display| ReportError::Plot {
        path: path.to_path_buf(),
        message: e.to_string(),
    };
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).map_err(|e| err(&e))?;
    }
    let (t0, t1) = match (time.first(), time.last()) {
        (Some(&a), Some(&b)) if b > a => (a, b),
        _ => return Err(err(&"fewer than two time samples")),
    };
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for l in lines {
        for &v in l.values.iter().filter(|v| v.is_finite()) {
            lo = lo.min(v);
            hi = hi.max(v);
        }
    }
    if !lo.is_finite() {
        return Err(err(&"no finite values"));
    }
    let pad = if hi > lo { 0.05 * (hi - lo) } else { 1.0 };
    let root = BitMapBackend::new(path, (1200, 700)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 26))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(75)
        .build_cartesian_2d(t0..t1, (lo - pad)..(hi + pad))
        .map_err(|e| err(&e))?;
    chart
        .configure_mesh()
        .x_desc("time [s]")
        .y_desc(y_label)
        .draw()
        .map_err(|e| err(&e))?;
    for (k, l) in lines.iter().enumerate() {
        let color = Palette99::pick(k).to_rgba();
        chart
            .draw_series(LineSeries::new(
                time.iter()
                    .zip(l.values)
                    .filter(|(_, v)| v.is_finite())
                    .map(|(&t, &v)| (t, v)),
                color.stroke_width(2),
            ))
            .map_err(|e| err(&e))?
            .label(l.label)
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
            });
    }
    if lines.len() > 1 {
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(|e| err(&e))?;
    }
    root.present().map_err(|e| err(&e))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_rows_survive_an_early_stop() {
        let dir = tempfile::tempdir().unwrap();
        let f = dir.path().join("sub/run.csv");
        {
            let mut log = CsvLog::create(&f, &["t".into(), "x".into()]).unwrap();
            log.row(&[0.0, 1.5]).unwrap();
            log.row(&[0.1, -2.0]).unwrap();
            // Dropped without an explicit flush, as when a run returns early with an error.
        }
        assert_eq!(
            std::fs::read_to_string(&f).unwrap(),
            "t,x\n0.0,1.5\n0.1,-2.0\n"
        );
    }

    #[test]
    fn csv_numbers_read_back_to_the_same_bits() {
        let dir = tempfile::tempdir().unwrap();
        let f = dir.path().join("n.csv");
        let values = [
            0.1 + 0.2,
            -1.0 / 3.0,
            1e-300,
            f64::MIN_POSITIVE / 3.0,
            f64::MAX,
            123456789.0,
            -0.0,
            f64::INFINITY,
        ];
        {
            let mut log = CsvLog::create(&f, &["a,b".into(), "c".into()]).unwrap();
            log.row(&values).unwrap();
            log.row(&[f64::NAN]).unwrap();
        }
        let text = std::fs::read_to_string(&f).unwrap();
        let mut lines = text.lines();
        assert_eq!(lines.next(), Some("\"a,b\",c"));
        let back: Vec<f64> = lines
            .next()
            .unwrap()
            .split(',')
            .map(|x| x.parse().unwrap())
            .collect();
        assert_eq!(back.len(), values.len());
        for (b, v) in back.iter().zip(&values) {
            assert_eq!(b.to_bits(), v.to_bits(), "{v:?} came back as {b:?}");
        }
        assert!(lines.next().unwrap().parse::<f64>().unwrap().is_nan());
    }

    #[test]
    fn csv_reused_text_equals_fresh_formatting() {
        let dir = tempfile::tempdir().unwrap();
        let f = dir.path().join("r.csv");
        let nan = f64::from_bits(u64::MAX);
        let rows = [
            vec![0.0, 1.5, nan, 2.0],
            vec![0.0, 1.5, nan, 2.0],
            vec![-0.0, 1.5, 7.25, 2.0],
            vec![0.0, -1.5, 7.25, f64::NAN],
            vec![0.1, 0.2],
            vec![0.1, 0.3],
        ];
        let mut expected = String::from("a,b,c,d\n");
        {
            let head: Vec<String> = ["a", "b", "c", "d"].map(String::from).to_vec();
            let mut log = CsvLog::create(&f, &head).unwrap();
            for r in &rows {
                log.row(r).unwrap();
                let texts: Vec<String> = r
                    .iter()
                    .map(|v| ryu::Buffer::new().format(*v).to_string())
                    .collect();
                expected += &texts.join(",");
                expected += "\n";
            }
        }
        assert_eq!(std::fs::read_to_string(&f).unwrap(), expected);
    }

    #[test]
    fn plot_writes_a_png_and_refuses_empty_data() {
        let dir = tempfile::tempdir().unwrap();
        let f = dir.path().join("p.png");
        let t = [0.0, 1.0, 2.0];
        plot_lines(
            &f,
            "test",
            "y [1]",
            &t,
            &[Line {
                label: "a",
                values: &[0.0, 1.0, 0.5],
            }],
        )
        .unwrap();
        let bytes = std::fs::read(&f).unwrap();
        assert_eq!(&bytes[1..4], b"PNG");
        assert!(plot_lines(&f, "t", "y", &t[..1], &[]).is_err());
        assert!(
            plot_lines(
                &f,
                "t",
                "y",
                &t,
                &[Line {
                    label: "a",
                    values: &[f64::NAN; 3]
                }]
            )
            .is_err()
        );
    }
}
