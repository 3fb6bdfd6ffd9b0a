"""c2f_pose_ros: RGB-only coarse-to-fine 6D pose estimation and suction grasping for store products.

The core (``core``, ``products``, ``rendering``, models, estimation, grasping) never imports
rclpy; the ROS 2 nodes are thin layers on top of it.
"""

__version__ = "0.1.0"
