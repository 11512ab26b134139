"""Analysis of benchmark results: loading, statistics, figures, REPORT.md and comparisons."""
