//! Geometry-core timings for the note and the README (issue 2's budget:
//! a 35-tooth gear's B-rep + STEP + STL at 0.01 mm in under 0.1 s).
//!
//!   cargo bench --bench geometry
//!
//! Each stage is timed on its own, then the whole member as `generate` makes it.

use bevelforge::brep;
use bevelforge::design::design_pair;
use bevelforge::export::{step, stl};
use bevelforge::mass::mass_properties;
use bevelforge::mesh::mesh_gear;
use bevelforge::model::pair_models;
use bevelforge::spec::parse_toml;
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

const SEED000: &str = include_str!("../templates/seed000_miter_35x35.toml");
const FIT_TARGET: f64 = 5e-5;

fn seed000_gear(c: &mut Criterion) {
    let spec = parse_toml(SEED000).unwrap();
    let design = design_pair(&spec.pair).unwrap();
    let [_, gear] = pair_models(&design, &spec).unwrap();
    let brep = brep::build(&gear, FIT_TARGET).unwrap();
    let mesh = mesh_gear(&gear, 0.01);

    let mut g = c.benchmark_group("seed000 gear (35 teeth)");
    g.sample_size(20);
    g.bench_function("analytic tooth + blank", |b| {
        b.iter(|| pair_models(&design, &spec).unwrap())
    });
    g.bench_function("B-rep (certified fit)", |b| {
        b.iter(|| brep::build(black_box(&gear), FIT_TARGET).unwrap())
    });
    g.bench_function("STEP text", |b| {
        b.iter(|| {
            let named = step::NamedSolid {
                solid: &brep.solid,
                face_names: &brep.face_names,
            };
            step::step_text(&[named], "gear", "gear.step")
        })
    });
    g.bench_function("STL mesh 0.01 mm", |b| {
        b.iter(|| mesh_gear(black_box(&gear), 0.01))
    });
    g.bench_function("STL bytes", |b| b.iter(|| stl::binary(black_box(&mesh))));
    g.bench_function("mass properties", |b| {
        b.iter(|| mass_properties(black_box(&gear), 7.85e-6))
    });
    g.bench_function("B-rep + STEP + STL", |b| {
        b.iter(|| {
            let brep = brep::build(&gear, FIT_TARGET).unwrap();
            let named = step::NamedSolid {
                solid: &brep.solid,
                face_names: &brep.face_names,
            };
            let text = step::step_text(&[named], "gear", "gear.step");
            let bytes = stl::binary(&mesh_gear(&gear, 0.01));
            (text.len(), bytes.len())
        })
    });
    g.finish();
}

/// The work of the Python binding's `Pair.from_toml(text)` followed by
/// `pair.pinion.step()`, here in Rust: python/benches/binding.py times the binding.
fn seed000_pair_and_pinion_step(c: &mut Criterion) {
    let mut g = c.benchmark_group("seed000 pair (35:35), as the Python binding");
    g.sample_size(20);
    g.bench_function("parse + build pair + pinion STEP text", |b| {
        b.iter(|| {
            let spec = parse_toml(black_box(SEED000)).unwrap();
            let pair = bevelforge::pair::build_pair(&spec).unwrap();
            bevelforge::pair::member_step_text(&pair.members[0]).len()
        })
    });
    g.finish();
}

criterion_group!(benches, seed000_gear, seed000_pair_and_pinion_step);
criterion_main!(benches);
