//! Evaluation library: point-to-surface and ground-truth metrics (BVH distance), compression, plots and a software renderer.
