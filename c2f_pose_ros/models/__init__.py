"""Models: the pose decoder G(q, t) (and, with its issue, the SegNet segmenter), their training and checkpoints."""
