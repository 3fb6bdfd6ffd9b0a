"""Rendering: surface labels and depth by ray casting, and synthetic RGB for the segmenter."""
