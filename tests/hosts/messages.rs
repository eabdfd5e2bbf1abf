//! What the hosts' message tests check of every message a sweep of bad and
//! extreme parameters brings out (tests/liggghts_errors.rs,
//! tests/yade_errors.rs): it names a parameter (`name = value`) and shows
//! none of the solvers' internals.
#![allow(dead_code)]

/// A message names a parameter: `name = value` with a name of letters,
/// digits, `_`, `.` or `[k]` other than the time `t`, or a table entry
/// `name i j = value`.
pub fn names_a_parameter(msg: &str) -> bool {
    // "law linear needs stiffness: ...": a missing parameter, by its name
    let needs = msg.match_indices(" needs ").any(|(at, w)| {
        let name: String = msg[at + w.len()..]
            .chars()
            .take_while(|c| c.is_ascii_alphanumeric() || "_.".contains(*c))
            .collect();
        name.chars().any(|c| c.is_ascii_alphabetic())
    });
    needs
        || msg.match_indices(" = ").any(|(at, _)| {
            let mut head = &msg[..at];
            while let Some(p) = head.rfind(' ') {
                let index = &head[p + 1..];
                if index.is_empty() || !index.chars().all(|c| c.is_ascii_digit()) {
                    break;
                }
                head = &head[..p];
            }
            let name: String = head
                .chars()
                .rev()
                .take_while(|c| c.is_ascii_alphanumeric() || "_.[]".contains(*c))
                .collect();
            !name.is_empty() && name != "t" && name.chars().any(|c| c.is_ascii_alphabetic())
        })
}

/// A solver's internals in a message: its time variable or its step control.
pub fn shows_internals(msg: &str) -> bool {
    msg.contains(" t = ") || msg.contains("t = NaN") || msg.contains("subdivision")
}

/// The sweep's verdict on the (case, message) pairs of its `total` cases
/// that were refused: prints the tally, panics listing every message that
/// names no parameter or shows internals; returns the number refused.
pub fn check_sweep(total: usize, refused: impl IntoIterator<Item = (String, String)>) -> usize {
    let (mut count, mut unnamed, mut internal) = (0, Vec::new(), Vec::new());
    for (case, msg) in refused {
        count += 1;
        if !names_a_parameter(&msg) {
            unnamed.push(format!("{case}: {msg}"));
        }
        if shows_internals(&msg) {
            internal.push(format!("{case}: {msg}"));
        }
    }
    eprintln!(
        "sweep: {total} cases, {count} refused, {} naming no parameter, {} with internals",
        unnamed.len(),
        internal.len()
    );
    assert!(unnamed.is_empty(), "{unnamed:#?}");
    assert!(internal.is_empty(), "{internal:#?}");
    count
}
