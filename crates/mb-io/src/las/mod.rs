//! LAS / LAZ through the `las` crate: the checks made before handing a file to it and the
//! colour depth rule ([`checks`]), and the batch-decoding chunked reader ([`cloud`]).

pub(crate) mod checks;
pub(crate) mod cloud;
