"""Start the c2f_pose_ros pipeline on a real ROS 2 Jazzy machine.

    ros2 launch c2f_pose_ros c2f_pose.launch.py product:=sandwich
    ros2 launch c2f_pose_ros c2f_pose.launch.py sim:=true bag:=/path/to/bag   # replay recorded frames

It mirrors what the tests start as processes: frame_replay (with sim:=true) publishing the camera
topics, and pose_node with config/pose_node.yaml. With sim:=true the replayed bag's ground-truth
masks (/ground_truth/surface_mask) feed pose_node; on a real camera remap surface_mask to the
segmenter's output.
"""

from launch.actions import DeclareLaunchArgument
from launch.conditions import IfCondition
from launch.substitutions import LaunchConfiguration, PathJoinSubstitution, PythonExpression
from launch_ros.actions import Node
from launch_ros.substitutions import FindPackageShare

from launch import LaunchDescription


def generate_launch_description():
    product = LaunchConfiguration("product")
    sim = LaunchConfiguration("sim")
    bag = LaunchConfiguration("bag")
    mask = LaunchConfiguration("surface_mask")
    config = PathJoinSubstitution([FindPackageShare("c2f_pose_ros"), "config", "pose_node.yaml"])
    return LaunchDescription([
        DeclareLaunchArgument("product", default_value="sandwich"),
        DeclareLaunchArgument("sim", default_value="false"),
        DeclareLaunchArgument("bag", default_value=""),
        DeclareLaunchArgument("surface_mask", default_value=PythonExpression(["'/ground_truth/surface_mask' if '", sim, "' == 'true' else 'surface_mask'"])),
        Node(
            package="c2f_pose_ros",
            executable="frame_replay",
            name="frame_replay",
            parameters=[{"bag_path": bag, "loop": True}],
            condition=IfCondition(sim),
        ),
        Node(
            package="c2f_pose_ros",
            executable="pose_node",
            name="pose_node",
            parameters=[config, {"product": product}],
            remappings=[("surface_mask", mask), ("camera_info", "/camera/color/camera_info")],
        ),
    ])
