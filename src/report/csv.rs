//! CSV time histories: a `time` column and one column per output of
//! [`crate::outputs::output_variables`], written with Rust's shortest
//! round-trip scientific notation (`{:e}`), Booleans as `0`/`1`.

use crate::outputs::{output_variables, OutputVariable, Outputs};
use std::fmt::Write as _;
use std::io::Write;

/// The output columns of a vehicle with `wheel_count` wheels: every output
/// whose wheel is at most `wheel_count` (track and vehicle outputs have wheel 0).
pub fn columns(wheel_count: usize) -> Vec<&'static OutputVariable> {
    output_variables().filter(|v| v.wheel <= wheel_count).collect()
}

/// Writes rows of outputs as CSV.
pub struct CsvWriter<W: Write> {
    out: W,
    columns: Vec<&'static OutputVariable>,
    line: String,
}

impl<W: Write> CsvWriter<W> {
    /// Writes the header `time,<name>,<name>,…`.
    pub fn new(mut out: W, wheel_count: usize) -> std::io::Result<Self> {
        let columns = columns(wheel_count);
        let mut header = String::from("time");
        for c in &columns {
            header.push(',');
            header.push_str(c.name);
        }
        header.push('\n');
        out.write_all(header.as_bytes())?;
        Ok(CsvWriter { out, columns, line: String::with_capacity(64 * 24) })
    }

    /// Writes one row: `time` then every column.
    pub fn write_row(&mut self, time: f64, outputs: &Outputs) -> std::io::Result<()> {
        self.line.clear();
        // Writing into a String cannot fail.
        let _ = write!(self.line, "{time:e}");
        for c in &self.columns {
            let v = (c.read)(outputs);
            if c.boolean {
                self.line.push_str(if v != 0.0 { ",1" } else { ",0" });
            } else {
                let _ = write!(self.line, ",{v:e}");
            }
        }
        self.line.push('\n');
        self.out.write_all(self.line.as_bytes())
    }

    /// Flushes and returns the underlying writer.
    pub fn finish(mut self) -> std::io::Result<W> {
        self.out.flush()?;
        Ok(self.out)
    }
}
