//! Muscles: the Hill curves (with the vectorisable exp and ln of `elementary`), the rigid-tendon Hill model and (in `path`) musculotendon paths.

pub mod curves;
pub mod elementary;
pub mod hill;
pub mod path;
pub mod wrap;
