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
    let rows = bench::run(&opts);
    print!("{}", bench::table(&rows));
    println!("{}", serde_json::to_string(&rows).unwrap());
}
