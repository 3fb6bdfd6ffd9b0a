"""ament_python package: colcon build on a Jazzy machine, or pip install into a virtual environment."""

from glob import glob

from setuptools import find_packages, setup

package_name = "c2f_pose_ros"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test", "test.*"]),
    package_data={package_name: ["products/data/*/*", "models/weights/*"]},
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
        ("share/" + package_name + "/config", glob("config/*")),
        ("share/" + package_name + "/launch", glob("launch/*.launch.py")),
    ],
    install_requires=["setuptools"],
    extras_require={"icp": ["open3d-cpu==0.20.0"]},  # the ICP baseline of the evaluation
    zip_safe=False,
    maintainer="c2f_pose_ros developers",
    maintainer_email="c2f-pose-ros@example.com",
    description="RGB-only coarse-to-fine 6D pose estimation and suction grasping for store products",
    license="Apache-2.0",
    tests_require=["pytest"],
    python_requires=">=3.10",
    entry_points={
        "console_scripts": [
            "c2f_make_products = c2f_pose_ros.tools.make_products:main",
            "c2f_add_product = c2f_pose_ros.tools.add_product:main",
            "pose_node = c2f_pose_ros.nodes.pose_node:main",
            "frame_replay = c2f_pose_ros.nodes.frame_replay:main",
            "segmentation_node = c2f_pose_ros.nodes.segmentation_node:main",
            "grasp_node = c2f_pose_ros.nodes.grasp_node:main",
            "c2f_bench_grasp = c2f_pose_ros.tools.bench_grasp:main",
            "c2f_bench_nodes = c2f_pose_ros.tools.bench_nodes:main",
            "c2f_demo = c2f_pose_ros.tools.demo:main",
            "c2f_record_bag = c2f_pose_ros.tools.record_bag:main",
            "c2f_bench_render = c2f_pose_ros.tools.bench_render:main",
            "c2f_write_config = c2f_pose_ros.tools.write_config:main",
            "c2f_train_decoder = c2f_pose_ros.tools.train_decoder:main",
            "c2f_train_segmenter = c2f_pose_ros.tools.train_segmenter:main",
            "c2f_bench_decoder = c2f_pose_ros.tools.bench_decoder:main",
            "c2f_bench_segmenter = c2f_pose_ros.tools.bench_segmenter:main",
            "c2f_evaluate = c2f_pose_ros.tools.evaluate:main",
            "c2f_example_meshes = c2f_pose_ros.tools.example_meshes:main",
        ],
    },
)
