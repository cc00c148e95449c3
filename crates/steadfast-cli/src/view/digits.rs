//! The numbers of the viewer's page, rounded: the page needs no more
//! digits, and short numbers keep it small.

/// Rounds to `digits` decimals (no negative zero).
pub(super) fn round(x: f64, digits: i32) -> f64 {
    let s = 10f64.powi(digits);
    let r = (x * s).round() / s;
    if r == 0.0 {
        0.0
    } else {
        r
    }
}

/// [`round`] of each coordinate.
pub(super) fn round3(v: [f64; 3], digits: i32) -> [f64; 3] {
    v.map(|x| round(x, digits))
}
