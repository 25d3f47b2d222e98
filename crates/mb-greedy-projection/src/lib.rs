//! Greedy projection triangulation (Marton, Rusu & Beetz 2009), faithful to PCL's GreedyProjectionTriangulation.
