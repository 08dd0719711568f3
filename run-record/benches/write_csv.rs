//! Writing a run CSV: `run_record::write_samples` (ryu's digits, one row buffer) against the
//! writer it replaced, in the same process: every value through `Display` into a `String` and the
//! `csv` crate's record writer. Both write the same bytes (checked before timing). One 300 s run's
//! 30,001 samples, with values like a run's (full-precision motion, exact zeros and ones).

use criterion::{criterion_group, criterion_main, Criterion};
use run_record::{Sample, COLUMN_GROUPS};
use std::hint::black_box;

fn samples(n: usize) -> Vec<Sample> {
    (0..n)
        .map(|k| {
            let t = k as f64 * 0.01;
            let wave = |i: usize| (0.37 * t + i as f64).sin() * (1.0 + i as f64);
            let six = |o: usize| std::array::from_fn(|i| wave(i + o));
            Sample {
                t,
                eta: six(0),
                nu: six(6),
                eta_measured: six(0),
                nu_measured: six(6),
                eta_d: [1.5 + 0.01 * t, 0.0, -1.2, 0.0, 0.0, 0.0],
                f_th: std::array::from_fn(|i| wave(i + 12) * 3.0),
                tau: six(20),
                region_f: wave(30) * 1e-3,
                inside: k % 3 == 0,
                theta_hat: std::array::from_fn(|i| 10.0 + wave(i + 40)),
                health: [1.0; 8],
                disturbance_hat: [0.0; 3],
            }
        })
        .collect()
}

/// The writer before: a `String` per value, `csv::Writer::write_record`.
fn display_writer(out: impl std::io::Write, samples: &[Sample]) {
    let mut w = csv::Writer::from_writer(out);
    w.write_record(run_record::columns::header()).unwrap();
    let mut row: Vec<String> = Vec::new();
    for s in samples {
        row.clear();
        for (field, _, _) in COLUMN_GROUPS {
            match field {
                run_record::Field::InsideRegion => row.push((s.inside as u8).to_string()),
                _ => row
                    .extend(run_record::columns::values_of(s, field).iter().map(|v| v.to_string())),
            }
        }
        w.write_record(&row).unwrap();
    }
    w.flush().unwrap();
}

fn bench(c: &mut Criterion) {
    let samples = samples(30_001);
    let (mut now, mut before) = (Vec::new(), Vec::new());
    run_record::write_samples(&mut now, &samples).unwrap();
    display_writer(&mut before, &samples);
    assert!(now == before, "the two writers wrote different bytes");
    let mut g = c.benchmark_group("write_csv_30001_samples");
    g.sample_size(20);
    g.bench_function("write_samples", |b| {
        b.iter(|| {
            let mut out = Vec::with_capacity(now.len());
            run_record::write_samples(&mut out, black_box(&samples)).unwrap();
            out
        })
    });
    g.bench_function("display_and_csv_writer (before)", |b| {
        b.iter(|| {
            let mut out = Vec::with_capacity(now.len());
            display_writer(&mut out, black_box(&samples));
            out
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
