//! The FE analysis of one roll position of seed 001's 17:35 pair, 3 teeth
//! per member, 50 N*m on the pinion (issue 11's budget: bevelforge's own
//! part, meshing, the deck and reading the results, under 2 s; the ccx solve
//! under 120 s at the level whose peak pressure is within 5 % of the
//! finest). Criterion times bevelforge's part; `FE_BENCH_SOLVE=1` also
//! solves each level once (a solve takes minutes, too long for criterion's
//! ten samples) and prints its wall time, size and peak pressure.
//!
//!   cargo bench --bench fe
//!   FE_BENCH_SOLVE=1 cargo bench --bench fe

use bevelforge::design::stated::{design_spec, Trust};
use bevelforge::fe::cases::STEEL;
use bevelforge::fe::gear::Level;
use bevelforge::fe::pair::{pair_model, PairSettings};
use bevelforge::fe::results::read_position;
use bevelforge::fe::{dat, frd};
use bevelforge::jobs::ccx::run_ccx;
use bevelforge::kinematics::Mounting;
use bevelforge::model::pair_models;
use bevelforge::spec::parse_toml;
use criterion::{criterion_group, criterion_main, Criterion};

fn one_position(c: &mut Criterion) {
    let spec = parse_toml(include_str!("../templates/seed001_17x35.toml")).unwrap();
    let design = design_spec(&spec, Trust::Primary).unwrap();
    let models = pair_models(&design, &spec).unwrap();
    // Two steels (the template's material): E* = E / (2 (1 - nu^2)).
    let e_star = 0.5 * STEEL.young_mpa / (1.0 - STEEL.poisson * STEEL.poisson);
    let hz = bevelforge::fe::pair::nominal_contact(&design, 50_000.0, e_star);
    let mut g = c.benchmark_group("fe seed001 17:35, 3 teeth, one position");
    g.sample_size(10);
    for level in [Level::Coarse, Level::Medium] {
        let s = PairSettings {
            teeth: 3,
            density: level.density(),
            torque_pinion_nmm: 50_000.0,
            materials: [STEEL; 2],
            e_star_mpa: e_star,
            hertz_half_width_mm: hz.half_width_mm,
            mounting: Mounting::default(),
            friction: None,
        };
        g.bench_function(format!("{} mesh + deck", level.name()), |b| {
            b.iter(|| pair_model(&design, &models, &s, 0.0).deck.to_inp())
        });
        if level == Level::Coarse {
            let m = pair_model(&design, &models, &s, 0.0);
            let out = run_ccx(&m.deck.to_inp(), "bench", false).unwrap();
            g.bench_function(format!("{} read results", level.name()), |b| {
                b.iter(|| {
                    let f = frd::parse(&out.frd).unwrap();
                    let d = dat::parse(&out.dat).unwrap();
                    let c = dat::contact_totals(&out.dat);
                    read_position(&m, &f, &d, c.as_ref(), 50_000.0, [17, 35]).unwrap()
                })
            });
        }
        if std::env::var("FE_BENCH_SOLVE").is_ok() {
            let m = pair_model(&design, &models, &s, 0.0);
            let inp = m.deck.to_inp();
            let t0 = std::time::Instant::now();
            let out = run_ccx(&inp, "bench", false).unwrap();
            let secs = t0.elapsed().as_secs_f64();
            let f = frd::parse(&out.frd).unwrap();
            let d = dat::parse(&out.dat).unwrap();
            let c = dat::contact_totals(&out.dat);
            let r = read_position(&m, &f, &d, c.as_ref(), 50_000.0, [17, 35]).unwrap();
            eprintln!(
                "{} ccx solve: {secs:.1} s wall, {} elements, {} nodes, peak {:.1} MPa, root {:.1} / {:.1} MPa, k {:.1} N/um",
                level.name(),
                m.deck.mesh.elements.len(),
                m.deck.mesh.nodes.len(),
                r.peak_contact_pressure_mpa,
                r.max_root_stress_mpa[0],
                r.max_root_stress_mpa[1],
                r.mesh_stiffness_n_per_um
            );
        }
    }
    g.finish();
}

criterion_group!(benches, one_position);
criterion_main!(benches);
