//! CSV time histories: a `time` column and one column per chosen output
//! (by default every output the vehicle and the sensors have, in the order
//! of [`crate::outputs::all_output_variables`]), Booleans as `0`/`1`,
//! numbers as [`write_number`] writes them: the shortest digits that read back to the same `f64`, without an exponent
//! unless that is shorter (`66842.8875`, `0`, `3.7`, `1e-5`, `2.5e5`).
//! The impacts of a run go to their own file ([`ImpactWriter`], columns
//! [`IMPACT_COLUMNS`]), in the same number format.

use crate::impacts::Impact;
use crate::outputs::{all_output_variables, OutputVariable, Outputs};
use std::fmt::Write as _;
use std::io::Write;

/// The output columns of a vehicle with `wheel_count` wheels: every output
/// whose wheel is at most `wheel_count` (track outputs have wheel 0), the
/// accelerations last.
pub fn columns(wheel_count: usize) -> Vec<&'static OutputVariable> {
    columns_with_sensors(wheel_count, 0)
}

/// The columns of [`crate::outputs::output_variables`] of a vehicle with `wheel_count`
/// wheels, then the `sensor[k].*` outputs of the first `sensor_count`
/// sensors, then the vehicle's accelerations (added later, at the end of the
/// row, so that no earlier column moves): [`all_output_variables`].
pub fn columns_with_sensors(wheel_count: usize, sensor_count: usize) -> Vec<&'static OutputVariable> {
    all_output_variables(wheel_count, sensor_count).collect()
}

/// Appends `v` in its shortest round-trip form: Rust's `{}` (positional,
/// e.g. `0.00012`) unless the `{:e}` form (`1.2e-4`) is shorter. Both print
/// the fewest significant digits that parse back to exactly `v`, so the
/// file reads back bit for bit.
pub fn write_number(line: &mut String, v: f64) {
    let start = line.len();
    // Writing into a String cannot fail. Both forms go into `line` (no
    // allocation per value), then the longer one is cut out.
    let _ = write!(line, "{v}");
    let middle = line.len();
    let _ = write!(line, "{v:e}");
    let (positional, scientific) = (middle - start, line.len() - middle);
    if scientific < positional {
        line.replace_range(start..middle, "");
    } else {
        line.truncate(middle);
    }
}

/// The unit of an output as the units row and `wheeltrack describe` write
/// it: its SI unit, `-` when dimensionless, `0/1` for a Boolean.
pub fn unit_text(v: &OutputVariable) -> &'static str {
    if v.boolean {
        "0/1"
    } else if v.unit.is_empty() || v.unit == "1" {
        "-"
    } else {
        v.unit
    }
}

/// Writes rows of outputs as CSV.
pub struct CsvWriter<W: Write> {
    out: W,
    columns: Vec<&'static OutputVariable>,
    line: String,
}

impl<W: Write> CsvWriter<W> {
    /// Writes the header `time,<name>,<name>,…` of every output of a vehicle
    /// with `wheel_count` wheels ([`columns`]).
    pub fn new(out: W, wheel_count: usize) -> std::io::Result<Self> {
        Self::with_columns(out, columns(wheel_count))
    }

    /// Writes the header `time,<name>,…` of these columns, in this order.
    pub fn with_columns(out: W, columns: Vec<&'static OutputVariable>) -> std::io::Result<Self> {
        Self::with_header(out, columns, false)
    }

    /// [`Self::with_columns`]; `units`: a second header row of each
    /// column's unit ([`unit_text`]: `s,N,-,0/1,…`), for spreadsheets and
    /// `pandas.read_csv(f, header=[0, 1])`. Off by default: existing readers
    /// take the first row as the header and every later row as numbers.
    pub fn with_header(mut out: W, columns: Vec<&'static OutputVariable>, units: bool) -> std::io::Result<Self> {
        let mut header = String::from("time");
        for c in &columns {
            header.push(',');
            header.push_str(c.name);
        }
        header.push('\n');
        if units {
            header.push('s');
            for c in &columns {
                header.push(',');
                header.push_str(unit_text(c));
            }
            header.push('\n');
        }
        out.write_all(header.as_bytes())?;
        Ok(CsvWriter { out, columns, line: String::with_capacity(64 * 24) })
    }

    /// Writes one row: `time` then every column.
    pub fn write_row(&mut self, time: f64, outputs: &Outputs) -> std::io::Result<()> {
        self.line.clear();
        write_number(&mut self.line, time);
        for c in &self.columns {
            let v = (c.read)(outputs);
            if c.boolean {
                self.line.push_str(if v != 0.0 { ",1" } else { ",0" });
            } else {
                self.line.push(',');
                write_number(&mut self.line, v);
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

/// The header of an impacts file ([`ImpactWriter`]): wheel (1-based), time
/// (s), distance travelled (m), position along the track (m), place in the
/// sleeper bay (0–1), peak force (N), peak over `P_w` (–), time out of
/// contact in the passage before the peak (s).
pub const IMPACT_COLUMNS: &str = "wheel,time,distance,position,bay_fraction,peak_force,peak_force_ratio,loss_duration";

/// The units row of an impacts file written with units ([`ImpactWriter::with_units`]).
pub const IMPACT_UNITS: &str = "-,s,m,m,-,N,-,s";

/// Writes impacts as CSV, one row each as they are found ([`crate::impacts`]).
pub struct ImpactWriter<W: Write> {
    out: W,
    line: String,
}

impl<W: Write> ImpactWriter<W> {
    /// Writes the header [`IMPACT_COLUMNS`].
    pub fn new(out: W) -> std::io::Result<Self> {
        Self::with_units(out, false)
    }

    /// Writes the header [`IMPACT_COLUMNS`], and with `units` the row [`IMPACT_UNITS`].
    pub fn with_units(mut out: W, units: bool) -> std::io::Result<Self> {
        out.write_all(IMPACT_COLUMNS.as_bytes())?;
        out.write_all(b"\n")?;
        if units {
            out.write_all(IMPACT_UNITS.as_bytes())?;
            out.write_all(b"\n")?;
        }
        Ok(ImpactWriter { out, line: String::with_capacity(8 * 24) })
    }

    /// Writes one impact.
    pub fn write(&mut self, impact: &Impact) -> std::io::Result<()> {
        self.line.clear();
        let _ = write!(self.line, "{}", impact.wheel);
        for v in [
            impact.time,
            impact.distance,
            impact.position,
            impact.bay_fraction,
            impact.peak_force,
            impact.peak_force_ratio,
            impact.loss_duration,
        ] {
            self.line.push(',');
            write_number(&mut self.line, v);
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

#[cfg(test)]
mod tests {
    use super::*;

    fn number(v: f64) -> String {
        let mut s = String::new();
        write_number(&mut s, v);
        s
    }

    #[test]
    fn numbers_are_short_and_read_back_exactly() {
        for (v, text) in [
            (3.7, "3.7"),
            (0.0, "0"),
            (-0.0, "-0"),
            (66842.8874999999, "66842.8874999999"),
            (1e-4, "1e-4"),
            (0.0012, "0.0012"),
            (1.5e-4, "1.5e-4"),
            (-2.25e-7, "-2.25e-7"),
            (1e-20, "1e-20"),
            (1e20, "1e20"),
            (123456.0, "123456"),
            (100.0, "100"),
            (250000.0, "2.5e5"),
            (0.001, "1e-3"),
            (0.01, "0.01"),
            (1e15, "1e15"),
            (0.1 + 0.2, "0.30000000000000004"),
        ] {
            assert_eq!(number(v), text, "{v:e}");
        }
        // Bit for bit, over many magnitudes and every digit count.
        let mut x = 0x9E37_79B9_7F4A_7C15u64;
        for _ in 0..100_000 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let v = f64::from_bits(x);
            if v.is_finite() {
                let s = number(v);
                assert_eq!(s.parse::<f64>().unwrap().to_bits(), v.to_bits(), "{s}");
                assert!(s.len() <= format!("{v:e}").len() && s.len() <= format!("{v}").len(), "{s}");
            }
        }
    }
}
