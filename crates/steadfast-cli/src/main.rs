//! TEMPORARY (branch `speed` only): runs `bench` with fixed options for
//! manual timing; the real CLI lives on main.

mod bench;

fn main() {
    let mut opts = bench::BenchOptions::default();
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.iter().any(|a| a == "cone") {
        opts.friction = vec![steadfast::contact::FrictionModel::Cone];
        opts.modes = vec![bench::Mode::OneShot, bench::Mode::General];
    }
    if args.iter().any(|a| a == "general") {
        opts.modes.push(bench::Mode::General);
    }
    if args.iter().any(|a| a == "many") {
        many();
        return;
    }
    let rows = bench::run(&opts);
    print!("{}", bench::table(&rows));
    println!("{}", serde_json::to_string(&rows).unwrap());
}

/// check_many throughput on the standard instance: loads swept around eq. (4.21).
fn many() {
    use steadfast::bench_instance::{standard, standard_load};
    use steadfast::loads::GroundReaction;
    let base = standard_load();
    let loads: Vec<GroundReaction> = (0..200_000)
        .map(|k| {
            let t = k as f64 / 200_000.0 * std::f64::consts::TAU;
            GroundReaction {
                force: [
                    base.force[0] + 0.6 * t.cos(),
                    base.force[1] + 0.6 * t.sin(),
                    5.0,
                ],
                moment: [
                    0.02 * (3.0 * t).sin(),
                    0.02 * (2.0 * t).cos(),
                    0.05 * t.cos(),
                ],
            }
        })
        .collect();
    for n in [4, 64, 256, 1024] {
        let p = standard(n, steadfast::contact::FrictionModel::Pyramid { faces: 4 }).unwrap();
        let count = loads.len();
        let t = std::time::Instant::now();
        let v = steadfast::fast::check_many(&p, &loads[..count]);
        let s = t.elapsed().as_secs_f64();
        let stable = v.iter().filter(|v| v.is_stable()).count();
        let unknown = v.iter().filter(|v| v.label() == "unknown").count();
        println!(
            "check_many n_c={n}: {count} loads in {s:.3} s = {:.0} checks/s ({stable} stable, {unknown} unknown, {} threads)",
            count as f64 / s,
            std::thread::available_parallelism().map_or(1, |n| n.get())
        );
    }
}
