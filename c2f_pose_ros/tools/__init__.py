"""Command-line tools (console scripts): product files, previews, benchmarks."""
