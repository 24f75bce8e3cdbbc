//! `generate`'s in-memory work for seed 000's 35:35 miter pair, with and
//! without the exchange files of issue 14 (the `pair.3mf`, the assembly and
//! colour layers are in every run that writes STEP):
//!
//!   cargo bench --bench exchange
//!
//! The budget: all formats no more than 10 % slower than the
//! STEP + STL + report + drawings run before it.

use bevelforge::pair::{build_pair, output_files_selected, Outputs};
use bevelforge::spec::parse_toml;
use criterion::{criterion_group, criterion_main, Criterion};

const SEED000: &str = include_str!("../templates/seed000_miter_35x35.toml");

fn generate_miter(c: &mut Criterion) {
    let spec = parse_toml(SEED000).unwrap();
    let mut g = c.benchmark_group("seed000 miter pair, generate in memory");
    g.sample_size(10);
    let without_3mf = Outputs {
        threemf: false,
        ..Outputs::ALL
    };
    g.bench_function("build + step, stl, report, drawing", |b| {
        b.iter(|| {
            let r = build_pair(&spec).unwrap();
            output_files_selected(&r, &without_3mf).len()
        })
    });
    g.bench_function("build + all formats (with 3mf)", |b| {
        b.iter(|| {
            let r = build_pair(&spec).unwrap();
            output_files_selected(&r, &Outputs::ALL).len()
        })
    });
    let r = build_pair(&spec).unwrap();
    g.bench_function("pair.3mf bytes alone", |b| {
        let only = Outputs {
            step: false,
            stl: false,
            threemf: true,
            report: false,
            drawing: false,
        };
        b.iter(|| output_files_selected(&r, &only).len())
    });
    g.finish();
}

criterion_group!(benches, generate_miter);
criterion_main!(benches);
