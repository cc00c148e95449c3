//! HTML text shared by the report page ([`crate::report`]) and the viewer
//! page ([`crate::view`]); it imports neither.

/// HTML text with `<`, `>`, `&` and quotes escaped, and control characters
/// made visible ([`crate::output::printable`]).
pub fn esc(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in crate::output::printable(s).chars() {
        match c {
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '&' => o.push_str("&amp;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&#39;"),
            c => o.push(c),
        }
    }
    o
}
