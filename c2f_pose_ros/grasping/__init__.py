"""Grasp planning: face analysis, the pick-and-place plan, safety limits and robot backends."""
