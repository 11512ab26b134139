"""Analysis of benchmark results (figures and reports); filled in by the analysis issue."""
