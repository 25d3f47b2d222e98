//! meshbench command line.
fn main() {}
