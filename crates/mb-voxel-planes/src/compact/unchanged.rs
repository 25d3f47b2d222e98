//! Thinning a delta against what its receiver holds.

use crate::compact::format::CompactKind;
use crate::compact::map::CompactMap;

impl CompactMap {
    /// This delta without what `receiver` (the map the delta will be applied to, e.g. the
    /// sender's mirror of it) already holds: changed voxels whose quantised plane and labels
    /// equal the receiver's voxel of that key (an update that moved a plane by less than a
    /// code step), and removed keys the receiver does not have. Applying the result to
    /// `receiver` gives what applying the whole delta gives (tested). A map is returned as it
    /// is.
    pub fn without_unchanged(mut self, receiver: &CompactMap) -> Self {
        if self.kind != CompactKind::Delta || receiver.quant != self.quant {
            return self;
        }
        self.voxels.retain(|v| receiver.held(v.key) != Some(v));
        self.removed.retain(|k| receiver.held(*k).is_some());
        self
    }
}
