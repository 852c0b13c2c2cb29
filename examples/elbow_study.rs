//! Placeholder until the study example lands (next commit).
fn main() {}
