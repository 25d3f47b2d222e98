//! XYZ / TXT / CSV / PTS: one point per line, whitespace or comma separated, optional header
//! line of names, `#` comments, and a column spec. [`layout`] finds the columns, [`cloud`]
//! reads the lines in chunks through the parallel text-table reader.

pub(crate) mod cloud;
pub(crate) mod layout;
