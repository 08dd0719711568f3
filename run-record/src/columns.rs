//! The per-run CSV: its columns as one table of groups, the writer and a reader by header name.
//!
//! A group of one value is one column named as the group (`t`, `region_f`, `inside_region`); a
//! group of n values is n columns `NAME_1` … `NAME_n` (`eta_1` … `eta_6`). The order of
//! [`COLUMN_GROUPS`] is the order of the columns in the file.

use crate::Sample;
use std::collections::HashMap;

/// One group of columns of the run CSV.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Field {
    /// Time (s).
    T,
    /// Pose η = [x, y, z, φ, θ, ψ] (NED, m and rad).
    Eta,
    /// Velocity ν = [u, v, w, p, q, r].
    Nu,
    /// Desired pose η_d.
    EtaD,
    /// Commanded thruster forces (N), in the column order of E.
    FTh,
    /// The controller's generalized force τ.
    Tau,
    /// The region function f (≤ 0 inside).
    RegionF,
    /// 1 inside the region, 0 outside.
    InsideRegion,
    /// The parameter estimate θ̂ in scenario.md's order.
    ThetaHat,
    /// Thruster health (1 healthy, 0 failed).
    Health,
}

/// The columns of the run CSV, in file order: the group's field, its name, its number of values.
pub const COLUMN_GROUPS: [(Field, &str, usize); 10] = [
    (Field::T, "t", 1),
    (Field::Eta, "eta", 6),
    (Field::Nu, "nu", 6),
    (Field::EtaD, "eta_d", 6),
    (Field::FTh, "F_th", 8),
    (Field::Tau, "tau", 6),
    (Field::RegionF, "region_f", 1),
    (Field::InsideRegion, "inside_region", 1),
    (Field::ThetaHat, "theta_hat", 8),
    (Field::Health, "health", 8),
];

impl Field {
    fn group(self) -> (&'static str, usize) {
        let (_, name, n) =
            COLUMN_GROUPS.iter().find(|g| g.0 == self).expect("every field is in COLUMN_GROUPS");
        (name, *n)
    }

    /// The group's name (`eta`, `F_th`, `t`).
    pub fn name(self) -> &'static str {
        self.group().0
    }

    /// How many values (columns) the group has.
    pub fn width(self) -> usize {
        self.group().1
    }

    /// The group's column names: `[name]` for one value, `name_1` … `name_n` for n.
    pub fn columns(self) -> Vec<String> {
        let (name, n) = self.group();
        if n == 1 {
            vec![name.to_string()]
        } else {
            (1..=n).map(|i| format!("{name}_{i}")).collect()
        }
    }
}

/// Every column name of the run CSV, in file order (`t`, `eta_1`, …, `health_8`).
pub fn header() -> Vec<String> {
    COLUMN_GROUPS.iter().flat_map(|g| g.0.columns()).collect()
}

/// Writes the header and one row per sample. Numbers are Rust's `Display` of the f64 (the
/// shortest text that reads back to the same double, [`crate::decimal`]), `inside_region` is 0 or
/// 1. No field needs CSV quoting (names and numbers have no comma, quote or line break).
pub fn write_samples(out: impl std::io::Write, samples: &[Sample]) -> Result<(), csv::Error> {
    use std::io::Write;
    let mut out = std::io::BufWriter::with_capacity(1 << 16, out);
    out.write_all(header().join(",").as_bytes())?;
    out.write_all(b"\n")?;
    let mut row: Vec<u8> = Vec::with_capacity(2048);
    for s in samples {
        row.clear();
        for (field, _, _) in COLUMN_GROUPS {
            match field {
                Field::InsideRegion => row.push(if s.inside { b'1' } else { b'0' }),
                _ => values_of(s, field).iter().enumerate().for_each(|(i, &v)| {
                    if i > 0 {
                        row.push(b',');
                    }
                    crate::decimal::push_f64(&mut row, v);
                }),
            }
            row.push(b',');
        }
        *row.last_mut().expect("a row has columns") = b'\n';
        out.write_all(&row)?;
    }
    out.flush()?;
    Ok(())
}

/// The values of a group of a sample (one value for `t` and `region_f`; not `inside_region`).
pub fn values_of(s: &Sample, field: Field) -> &[f64] {
    match field {
        Field::Eta => &s.eta,
        Field::Nu => &s.nu,
        Field::EtaD => &s.eta_d,
        Field::FTh => &s.f_th,
        Field::Tau => &s.tau,
        Field::ThetaHat => &s.theta_hat,
        Field::Health => &s.health,
        Field::T => std::slice::from_ref(&s.t),
        Field::RegionF => std::slice::from_ref(&s.region_f),
        Field::InsideRegion => unreachable!("inside_region is a bool, written as 0 or 1"),
    }
}

/// A run CSV that cannot be read: what is wrong, with the line and column where there is one.
#[derive(Debug, Clone, PartialEq)]
pub struct ReadError(pub String);

impl std::fmt::Display for ReadError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ReadError {}

/// One row of a run CSV as [`read_rows`] gives it: the values of the groups asked for.
pub struct Row<'a> {
    values: &'a [f64],
    offsets: &'a HashMap<Field, usize>,
}

impl Row<'_> {
    /// The values of `field` (one for a scalar group). Panics for a field the read did not ask for.
    pub fn get(&self, field: Field) -> &[f64] {
        let start = *self
            .offsets
            .get(&field)
            .unwrap_or_else(|| panic!("column group `{}` was not read", field.name()));
        &self.values[start..start + field.width()]
    }
}

/// Reads a run CSV by header name: the groups in `fields` must be there (in any order; other
/// columns are ignored), `each` is called with every row. Cells are trimmed; every cell asked
/// for must be a number. Returns the number of rows.
pub fn read_rows(
    reader: impl std::io::Read, fields: &[Field],
    mut each: impl FnMut(Row<'_>) -> Result<(), ReadError>,
) -> Result<usize, ReadError> {
    let mut rdr = csv::ReaderBuilder::new().trim(csv::Trim::All).from_reader(reader);
    let headers =
        rdr.headers().map_err(|e| ReadError(format!("cannot read the header: {e}")))?.clone();
    let index: HashMap<&str, usize> = headers.iter().enumerate().map(|(i, h)| (h, i)).collect();
    let mut cols = Vec::new();
    let mut offsets = HashMap::new();
    for &field in fields {
        offsets.insert(field, cols.len());
        for name in field.columns() {
            cols.push(
                *index
                    .get(name.as_str())
                    .ok_or_else(|| ReadError(format!("missing column `{name}`")))?,
            );
        }
    }
    let mut values = vec![0.0; cols.len()];
    let mut n = 0;
    for (row, rec) in rdr.records().enumerate() {
        let line = row + 2;
        let rec = rec.map_err(|e| ReadError(format!("line {line}: {e}")))?;
        for (v, &c) in values.iter_mut().zip(&cols) {
            let s = rec.get(c).unwrap_or("");
            *v = s.parse::<f64>().map_err(|_| {
                ReadError(format!("line {line}, column `{}`: not a number: {s:?}", &headers[c]))
            })?;
        }
        each(Row { values: &values, offsets: &offsets })?;
        n += 1;
    }
    Ok(n)
}

/// Every sample of a run CSV (all of [`COLUMN_GROUPS`] must be there): the inverse of
/// [`write_samples`]. `inside_region` is read as inside when above 0.5; `disturbance_hat`, not a
/// column, is 0; `eta_measured` and `nu_measured`, not columns either, are NaN (unknown: the
/// file does not say what the controller was given).
pub fn read_samples(reader: impl std::io::Read) -> Result<Vec<Sample>, ReadError> {
    let all: Vec<Field> = COLUMN_GROUPS.iter().map(|g| g.0).collect();
    let mut out = Vec::new();
    read_rows(reader, &all, |r| {
        let arr6 = |f| <[f64; 6]>::try_from(r.get(f)).expect("six values");
        let arr8 = |f| <[f64; 8]>::try_from(r.get(f)).expect("eight values");
        out.push(Sample {
            t: r.get(Field::T)[0],
            eta: arr6(Field::Eta),
            nu: arr6(Field::Nu),
            eta_measured: [f64::NAN; 6],
            nu_measured: [f64::NAN; 6],
            eta_d: arr6(Field::EtaD),
            f_th: arr8(Field::FTh),
            tau: arr6(Field::Tau),
            region_f: r.get(Field::RegionF)[0],
            inside: r.get(Field::InsideRegion)[0] > 0.5,
            theta_hat: arr8(Field::ThetaHat),
            health: arr8(Field::Health),
            disturbance_hat: [0.0; 3],
        });
        Ok(())
    })?;
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(k: usize) -> Sample {
        // Values that need all 17 digits, a negative zero and exponents, so that a lossy
        // formatter or parser shows.
        let x = |i: usize| {
            (k as f64 + 0.1) * (i as f64 + 1.0) / 3.0
                * if i.is_multiple_of(2) { 1.0 } else { -1e-7 }
        };
        Sample {
            t: k as f64 * 0.01,
            eta: std::array::from_fn(x),
            nu: std::array::from_fn(|i| x(i + 6)),
            eta_measured: std::array::from_fn(|i| x(i + 40)),
            nu_measured: std::array::from_fn(|i| x(i + 46)),
            eta_d: std::array::from_fn(|i| x(i + 12)),
            f_th: std::array::from_fn(|i| x(i + 18) * 1e12),
            tau: [-0.0, 1.0, 2.5, 1e-300, -3.0, 4.0],
            region_f: -x(3),
            inside: k.is_multiple_of(3),
            theta_hat: std::array::from_fn(|i| x(i + 30)),
            health: [1.0, 0.0, 1.0, 1.0, 0.5, 1.0, 1.0, 0.0],
            disturbance_hat: [0.0; 3],
        }
    }

    #[test]
    fn the_header_is_the_documented_column_list() {
        // Spelt out by hand (docs/results.md, examples/fmpy_lockstep.py have always used these).
        let mut expected = vec!["t".to_string()];
        for (p, n) in [("eta", 6), ("nu", 6), ("eta_d", 6), ("F_th", 8), ("tau", 6)] {
            expected.extend((1..=n).map(|i| format!("{p}_{i}")));
        }
        expected.push("region_f".into());
        expected.push("inside_region".into());
        for (p, n) in [("theta_hat", 8), ("health", 8)] {
            expected.extend((1..=n).map(|i| format!("{p}_{i}")));
        }
        assert_eq!(header(), expected);
        assert_eq!(header().len(), 51);
    }

    #[test]
    fn a_row_is_the_display_of_each_value_in_column_order() {
        // Sample 4 is outside the region (inside_region 0), sample 3 inside (1).
        let (s, inside) = (sample(4), sample(3));
        let mut one = Vec::new();
        write_samples(&mut one, std::slice::from_ref(&inside)).unwrap();
        assert_eq!(
            String::from_utf8(one).unwrap().lines().nth(1).unwrap().split(',').nth(34),
            Some("1")
        );
        let mut text = Vec::new();
        write_samples(&mut text, std::slice::from_ref(&s)).unwrap();
        let text = String::from_utf8(text).unwrap();
        let line = text.lines().nth(1).unwrap();
        // Built here from the struct's fields directly, in the order the docs give.
        let mut cells = vec![s.t.to_string()];
        for v in s.eta.iter().chain(&s.nu).chain(&s.eta_d).chain(&s.f_th).chain(&s.tau) {
            cells.push(v.to_string());
        }
        cells.push(s.region_f.to_string());
        cells.push("0".into());
        for v in s.theta_hat.iter().chain(&s.health) {
            cells.push(v.to_string());
        }
        assert_eq!(line, cells.join(","));
        assert_eq!(text.lines().count(), 2);
    }

    #[test]
    fn read_samples_gives_back_what_write_samples_wrote_bit_for_bit() {
        let samples: Vec<Sample> = (0..5).map(sample).collect();
        let mut text = Vec::new();
        write_samples(&mut text, &samples).unwrap();
        let back = read_samples(text.as_slice()).unwrap();
        assert_eq!(back.len(), 5);
        for (a, b) in samples.iter().zip(&back) {
            // PartialEq on f64 would let -0.0 == 0.0 pass; compare the bits.
            let bits = |s: &Sample| {
                s.eta
                    .iter()
                    .chain(&s.nu)
                    .chain(&s.eta_d)
                    .chain(&s.f_th)
                    .chain(&s.tau)
                    .chain(&s.theta_hat)
                    .chain(&s.health)
                    .map(|v| v.to_bits())
                    .collect::<Vec<_>>()
            };
            assert_eq!(bits(a), bits(b));
            assert_eq!(
                (a.t.to_bits(), a.region_f.to_bits(), a.inside),
                (b.t.to_bits(), b.region_f.to_bits(), b.inside)
            );
        }
    }

    #[test]
    fn columns_are_found_by_name_in_any_order_and_a_missing_one_is_named() {
        let text = "extra, inside_region ,t,F_th_1,F_th_2,F_th_3,F_th_4,F_th_5,F_th_6,F_th_7,F_th_8\n9,1,0.5,1,2,3,4,5,6,7,8\n9,0,0.75,-1,-2,-3,-4,-5,-6,-7,-8\n";
        let mut seen = Vec::new();
        let n = read_rows(text.as_bytes(), &[Field::T, Field::FTh, Field::InsideRegion], |r| {
            seen.push((r.get(Field::T)[0], r.get(Field::FTh)[7], r.get(Field::InsideRegion)[0]));
            Ok(())
        })
        .unwrap();
        assert_eq!(n, 2);
        assert_eq!(seen, [(0.5, 8.0, 1.0), (0.75, -8.0, 0.0)]);
        let e = read_rows(text.replace("F_th_3", "F_th_x").as_bytes(), &[Field::FTh], |_| Ok(()))
            .unwrap_err();
        assert_eq!(e.0, "missing column `F_th_3`");
        let e =
            read_rows(text.replace("0.75", "abc").as_bytes(), &[Field::T], |_| Ok(())).unwrap_err();
        assert_eq!(e.0, "line 3, column `t`: not a number: \"abc\"");
    }
}
