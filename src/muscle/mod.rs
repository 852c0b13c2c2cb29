//! Muscles: the Hill curves, the rigid-tendon Hill model and (in `path`) musculotendon paths.

pub mod curves;
pub mod hill;
pub mod path;
pub mod wrap;
