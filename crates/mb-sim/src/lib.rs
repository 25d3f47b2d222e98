//! Deterministic terrestrial-scanner and multi-beam LiDAR simulator over analytic scenes with exact ground truth, writing 3DTK scan folders.
