"""The ROS 2 nodes: thin layers that convert messages, call the core and publish."""
