"""Estimation: the coarse-to-fine estimator (paper preset and our defaults) and its evaluation."""
