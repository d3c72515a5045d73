//! Checks that the test support builds; each family has its own test file.
mod support;
use support::q::*;

#[test]
fn rational_helpers() {
    let a = q3([1.0, 0.0, 0.0]);
    let b = q3([0.0, 1.0, 0.0]);
    assert_eq!(cross(&a, &b), q3([0.0, 0.0, 1.0]));
    assert_eq!(sgn(&dot(&a, &b)), 0);
    assert_eq!(to_f64(&q(0.1)), 0.1);
}
