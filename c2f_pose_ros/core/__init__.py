"""ROS-free geometry: rotations and transforms, the pinhole camera, pose sampling, pose errors."""
