//! PCL's PCD format (v0.7): the header ([`header`]: fields, sizes, types, counts, organised
//! width × height, `VIEWPOINT`) and the chunked reader of the ascii, binary and
//! binary_compressed (LZF, column-major) bodies ([`cloud`]).

pub(crate) mod cloud;
pub(crate) mod header;
