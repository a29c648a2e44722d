"""Developer tools: the mesh generator, picture rendering, benchmarks."""
