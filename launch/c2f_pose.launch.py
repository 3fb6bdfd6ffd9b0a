"""Start the c2f_pose_ros pipeline on a real ROS 2 Jazzy machine.

    ros2 launch c2f_pose_ros c2f_pose.launch.py product:=sandwich robot_ip:=192.168.1.10
    ros2 launch c2f_pose_ros c2f_pose.launch.py sim:=true bag:=/path/to/bag   # replay recorded frames, simulated arm

It mirrors what the tests and c2f_demo start as processes: segmentation_node on
/camera/color/image_raw, pose_node on its surface_mask and /camera/color/camera_info, and
grasp_node on pose (each with its config/<node>.yaml). With sim:=true, frame_replay publishes the
bag's camera topics and ground truth (grasp_node's simulated arm judges against
/ground_truth/pose) and grasp_node runs the simulated UR5e; otherwise grasp_node drives the UR5e at
robot_ip over ur_rtde. masks:=ground_truth feeds pose_node the bag's true labels instead of the
segmenter's (sim only). Call /grasp_node/pick_and_place to pick.
Export FASTRTPS_DEFAULT_PROFILES_FILE (config/fastdds_large_frames.xml) before launching: full
camera frames between processes on one host need its larger shared-memory segment (README).
"""

from launch.actions import DeclareLaunchArgument
from launch.conditions import IfCondition, UnlessCondition
from launch.substitutions import LaunchConfiguration, PathJoinSubstitution, PythonExpression
from launch_ros.actions import Node
from launch_ros.substitutions import FindPackageShare

from launch import LaunchDescription


def _config(node: str):
    return PathJoinSubstitution([FindPackageShare("c2f_pose_ros"), "config", f"{node}.yaml"])


def generate_launch_description():
    product = LaunchConfiguration("product")
    sim = LaunchConfiguration("sim")
    masks = LaunchConfiguration("masks")
    gt_masks = PythonExpression(["'", sim, "' == 'true' and '", masks, "' == 'ground_truth'"])
    info = ("camera_info", "/camera/color/camera_info")
    return LaunchDescription([
        DeclareLaunchArgument("product", default_value="sandwich"),
        DeclareLaunchArgument("sim", default_value="false"),
        DeclareLaunchArgument("bag", default_value=""),
        DeclareLaunchArgument("masks", default_value="segmenter", choices=["segmenter", "ground_truth"]),
        DeclareLaunchArgument("robot_ip", default_value="192.168.1.10"),
        Node(package="c2f_pose_ros", executable="frame_replay", name="frame_replay",
             parameters=[_config("frame_replay"), {"bag_path": LaunchConfiguration("bag"), "loop": True}],
             condition=IfCondition(sim)),
        Node(package="c2f_pose_ros", executable="segmentation_node", name="segmentation_node",
             parameters=[_config("segmentation_node"), {"product": product}],
             remappings=[("image", "/camera/color/image_raw")],
             condition=UnlessCondition(gt_masks)),
        Node(package="c2f_pose_ros", executable="pose_node", name="pose_node",
             parameters=[_config("pose_node"), {"product": product}],
             remappings=[("surface_mask", PythonExpression(["'/ground_truth/surface_mask' if ", gt_masks, " else '/surface_mask'"])), info]),
        Node(package="c2f_pose_ros", executable="grasp_node", name="grasp_node",
             parameters=[_config("grasp_node"), {"product": product, "sim": sim, "robot_ip": LaunchConfiguration("robot_ip")}],
             remappings=[info]),
    ])
