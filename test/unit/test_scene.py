"""The simulator's scene file: defaults, agreement with the task file, clear errors."""

import pytest

from hrc_tree.sim.scene import SceneSpec, load_scene, scene_from_data
from hrc_tree.task_file import load_tree
from hrc_tree.tree import TreeError

from conftest import config_path


def test_scene_matches_the_tea_table_task():
    scene = load_scene(config_path("scene.yaml"))
    tree = load_tree(config_path("tea_table.yaml"))
    assert set(scene.objects) == set(tree.objects)
    for name, spec in tree.objects.items():
        assert scene.objects[name].start == pytest.approx(spec.start)
        assert scene.objects[name].goal == pytest.approx(spec.goal)


def test_scene_objects_fit_the_gripper_and_the_table():
    scene = load_scene(config_path("scene.yaml"))
    half_x, half_y = scene.table.size[0] / 2, scene.table.size[1] / 2
    for name, obj in scene.objects.items():
        if obj.shape == "box":
            width = obj.size[1]                       # grasped across y
        elif obj.shape == "teapot":
            width = 2 * obj.size[2]                   # by the knob
        else:
            width = 2 * obj.size[0]
        assert 0.025 <= width <= 0.058, name          # Baxter's electric gripper: 1.8 cm closed, 6 cm open
        assert 0 < obj.grasp_height < obj.height
        for x, y, _ in (obj.start, obj.goal):
            assert abs(x) < half_x - 0.05 and abs(y) < half_y - 0.05, name


def test_defaults_are_the_shipped_file():
    shipped = load_scene(config_path("scene.yaml"))
    defaults = SceneSpec()
    for section in ("physics", "table", "robot", "camera", "human"):
        assert getattr(shipped, section) == getattr(defaults, section), section


@pytest.mark.parametrize("data, where", [
    ({"objects": {"cup": {"shape": "cone", "size": [1]}}}, "objects/cup/shape"),
    ({"objects": {"cup": {"shape": "sphere", "size": [0.1, 0.2]}}}, "objects/cup/size"),
    ({"objects": {"cup": {"shape": "sphere", "size": [0.03], "mass": "heavy"}}}, "objects/cup/mass"),
    ({"camera": {"width": 500}, "objects": {"cup": {"shape": "sphere", "size": [0.03]}}}, "camera/width"),
    ({"robot": {"speed": 1}, "objects": {"cup": {"shape": "sphere", "size": [0.03]}}}, "robot/speed"),
    ({"tabel": {}}, "tabel"),
    ({"table": {}}, "objects"),
])
def test_bad_scene_names_the_key(data, where):
    with pytest.raises(TreeError) as err:
        scene_from_data(data, "scene.yaml")
    assert err.value.path == where and "scene.yaml" in str(err.value)
