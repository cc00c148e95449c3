//! Many plain wrenches on the standard instance through `BatchQuery`:
//! `cargo run --release --example batch_query -- [loads] [repeats]`.

use steadfast::bench_instance::standard;
use steadfast::fast::BatchQuery;
use steadfast::FrictionModel;

fn main() -> Result<(), steadfast::Error> {
    let mut args = std::env::args().skip(1).map(|a| a.parse::<usize>());
    let n = args.next().and_then(Result::ok).unwrap_or(100_000);
    let repeats = args.next().and_then(Result::ok).unwrap_or(1);
    let p = standard(4, FrictionModel::pyramid(4)?)?;
    // The loads of `steadfast bench --suite batch`: the force tilted round
    // a circle, the moment turning.
    let wrenches: Vec<[f64; 6]> = (0..n)
        .map(|k| {
            let a = k as f64 / n as f64 * std::f64::consts::TAU;
            [
                0.2 + 0.6 * a.cos(),
                0.1 + 0.6 * a.sin(),
                5.0,
                0.02 * (3.0 * a).sin(),
                0.02 * (2.0 * a).cos(),
                0.05 * a.cos(),
            ]
        })
        .collect();
    let batch = BatchQuery::new(&p);
    let mut out = vec![false; n];
    let t = std::time::Instant::now();
    for _ in 0..repeats {
        batch.stable_into(&wrenches, &mut out)?;
    }
    let secs = t.elapsed().as_secs_f64();
    let stable = out.iter().filter(|&&s| s).count();
    println!(
        "{stable} of {n} loads potentially stable; {:.1} M loads/s",
        (n * repeats) as f64 / secs / 1e6
    );
    Ok(())
}
