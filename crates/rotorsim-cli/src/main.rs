//! rotorsim binary.
fn main() {}
