"""config/*.yaml mirror the config dataclasses, and the installed share/ has them."""

from pathlib import Path

import yaml
from ament_index_python.packages import get_package_share_directory

from c2f_pose_ros.tools.write_config import node_parameters, render

CONFIG = Path(__file__).resolve().parent.parent / "config"


def test_yaml_files_mirror_the_defaults():
    for node, params in node_parameters().items():
        text = (CONFIG / f"{node}.yaml").read_text()
        assert text == render(node, params), f"config/{node}.yaml is stale: run c2f_write_config"
        assert yaml.safe_load(text)[node]["ros__parameters"] == params


def test_ament_index_finds_the_installed_package():
    share = Path(get_package_share_directory("c2f_pose_ros"))
    assert (share / "package.xml").is_file()
    assert (share / "config" / "pose_node.yaml").is_file()
    assert (share / "config" / "fastdds_large_frames.xml").is_file()


def test_readme_lists_every_parameter():
    readme = (CONFIG.parent / "README.md").read_text()
    for node, params in node_parameters().items():
        for name in params:
            assert f"`{name}`" in readme, f"README does not list {node} parameter {name}"


def test_launch_file_starts_installed_nodes_with_their_config():
    """launch/c2f_pose.launch.py cannot run here (no launch): its executables are this package's
    console scripts, each config it loads exists, and its camera topics are the demo's."""
    import ast
    import re

    from c2f_pose_ros.tools import demo

    root = CONFIG.parent
    text = (root / "launch" / "c2f_pose.launch.py").read_text()
    ast.parse(text)
    scripts = set(re.findall(r'"(\w+) = c2f_pose_ros\.', (root / "setup.py").read_text()))
    executables = set(re.findall(r'executable="(\w+)"', text))
    assert executables == {"frame_replay", "segmentation_node", "pose_node", "grasp_node"}
    assert executables <= scripts
    for name in re.findall(r'_config\("(\w+)"\)', text):
        assert (CONFIG / f"{name}.yaml").is_file(), name
    assert f'"{demo.IMAGE_TOPIC}"' in text and f'"{demo.INFO_TOPIC}"' in text
