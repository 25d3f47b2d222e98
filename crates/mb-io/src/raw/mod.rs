//! Headerless float32 point records (KITTI, nuScenes, SUN RGB-D): the record layout from a
//! column spec ([`layout`]) and the chunked reader ([`cloud`]).

pub(crate) mod cloud;
pub(crate) mod layout;
