//! Named dataset registry (manifests in datasets/), fetch with checksum and atomic unpack, and resolution of a name to real or simulated data.
