"""benchmarks/vs_pyrender.py: the pyrender scene it describes is the softgl scene it times.

Only the softgl side is checked here (pyrender lives in its own interpreter, which the suite
does not install): the light poses, the shininess-to-roughness map, the light intensities and
the exported meshes, materials and camera, each against the number it must be.
"""
import math
import sys
from pathlib import Path

import numpy as np
import pytest

from softgl.scene import DirectionalLight, Material, Mesh, PerspectiveCamera, PointLight, Scene, transform as T

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "benchmarks"))
import vs_pyrender  # noqa: E402


@pytest.mark.parametrize("direction", [(-0.4, -1, -0.5), (0, -1, 0), (0, 1, 0), (1, 0, 0), (0.2, 0.95, -0.1)])
def test_light_pose_shines_down_its_minus_z(direction):
    pose = vs_pyrender.pose_shining_along(direction)
    d = np.asarray(direction, float) / np.linalg.norm(direction)
    np.testing.assert_allclose(-pose[:3, 2], d, atol=1e-12)
    np.testing.assert_allclose(pose[:3, :3].T @ pose[:3, :3], np.eye(3), atol=1e-12)
    assert np.linalg.det(pose[:3, :3]) == pytest.approx(1.0)
    np.testing.assert_array_equal(pose[3], [0, 0, 0, 1])


@pytest.mark.parametrize("roughness", [0.4, 0.5, 0.7, 0.9, 1.0])
def test_roughness_for_shininess_inverts_from_metallic_roughness(roughness):
    phong = Material.from_metallic_roughness(metallic=0.0, roughness=roughness)
    assert vs_pyrender.roughness_for_shininess(phong.shininess) == pytest.approx(roughness, abs=1e-9)


def test_point_light_matches_gl_at_the_nearest_vertex():
    """GL's unattenuated point light equals pyrender's ``I / d^2`` with ``I / pi`` = d^2 at the
    sphere's point nearest the light: ``d = |p| - r`` for a light at p and a sphere of radius r."""
    scene = Scene()
    scene.add(Mesh.sphere(1.0, 96, 48))
    scene.add(PointLight((2.0, 3.0, 4.0)))
    scene.add(PerspectiveCamera(fov=40).look_at((0, 0, 3.5)))
    meta, _ = vs_pyrender.pyrender_spec(scene)
    (light,) = meta["lights"]
    assert light["type"] == "point" and not light["shadows"]
    np.testing.assert_allclose(np.array(light["pose"])[:3, 3], (2, 3, 4))
    assert math.sqrt(light["intensity"] / math.pi) == pytest.approx(math.sqrt(29.0) - 1.0, abs=0.01)


def test_inverse_square_point_light_is_pyrender_intensity_over_pi():
    scene = Scene()
    scene.add(Mesh.sphere(1.0, 8, 4))
    scene.add(PointLight((0.0, 0.0, 5.0), attenuation=(0, 0, 2), diffuse=(0.5, 0.25, 0.5)))
    scene.add(PerspectiveCamera(fov=40).look_at((0, 0, 3.5)))
    (light,) = vs_pyrender.pyrender_spec(scene)[0]["lights"]
    assert light["intensity"] == pytest.approx(math.pi * 0.5 / 2)
    np.testing.assert_allclose(light["color"], (1.0, 0.5, 1.0))


def test_nine_spheres_export_as_built():
    scene = vs_pyrender.build_scene("spheres_shadow")
    assert scene.srgb, "pyrender gamma-encodes; the per-pixel scenes must too"
    meta, arrays = vs_pyrender.pyrender_spec(scene)
    materials = meta["materials"]
    assert len(materials) == 10
    for k in range(9):
        m = materials[k]
        assert m["metallic"] == pytest.approx(k / 8) and m["roughness"] == pytest.approx(0.2 + 0.08 * k)
        np.testing.assert_allclose(m["base_color"], (0.8, 0.5, 0.3, 1.0))
        np.testing.assert_allclose(arrays[f"world_{k}"][:3, 3], (-2.0 + (k % 3) * 2.0, 1.0 - (k // 3) * 1.0, 0))
    assert materials[9] == {"base_color": [0.6, 0.6, 0.6, 1.0], "metallic": 0.0, "roughness": 1.0,
                            "double_sided": False}
    np.testing.assert_allclose(arrays["world_9"][:3, 3], (0, -1.6, 0))
    (light,) = meta["lights"]
    assert light["type"] == "directional" and light["shadows"]
    assert light["intensity"] == pytest.approx(math.pi)
    d = np.array([-0.4, -1, -0.5]) / np.linalg.norm([-0.4, -1, -0.5])
    np.testing.assert_allclose(-np.array(light["pose"])[:3, 2], d, atol=1e-12)
    cam = meta["camera"]
    np.testing.assert_allclose(cam["pose"], T.look_at((0, 1.0, 6.0), (0, 0, 0)), atol=1e-12)
    assert (cam["fov"], cam["near"], cam["far"]) == (40.0, 0.1, 100.0)
    np.testing.assert_allclose(meta["ambient_light"], [0.05] * 3)     # gltf_pbr, lambert: ambient x base
    assert meta["background"] == [0.0, 0.0, 0.0, 1.0]


def test_exported_sphere_is_the_mesh_softgl_draws():
    scene = Scene()
    mesh = Mesh.sphere(0.5, 12, 6, material=Material(specular=(1, 1, 1), shininess=30))
    scene.add(mesh, T.translate(1, 2, 3))
    scene.add(DirectionalLight((0, 0, -1)))
    scene.add(PerspectiveCamera(fov=30).look_at((0, 0, 5)))
    meta, arrays = vs_pyrender.pyrender_spec(scene)
    np.testing.assert_array_equal(arrays["positions_0"], mesh.positions)
    np.testing.assert_array_equal(arrays["normals_0"], mesh.normals)
    np.testing.assert_array_equal(arrays["indices_0"], mesh.indices)
    np.testing.assert_allclose(arrays["world_0"][:3, 3], (1, 2, 3))
    assert meta["materials"][0]["metallic"] == 0.0
    assert meta["materials"][0]["roughness"] == pytest.approx(0.5)       # (2 / 32)^(1/4)
    np.testing.assert_allclose(meta["ambient_light"], [0.2 * 0.2 / 0.8] * 3)   # GL: a_scene a_material / base


def test_unsupported_material_model_is_refused():
    scene = Scene()
    scene.add(Mesh.sphere(0.5, 8, 4, material=Material(model="toon")))
    scene.add(DirectionalLight((0, 0, -1)))
    scene.add(PerspectiveCamera().look_at((0, 0, 5)))
    with pytest.raises(ValueError, match="no pyrender counterpart for material model 'toon'"):
        vs_pyrender.pyrender_spec(scene)


@pytest.mark.parametrize("argv, message", [
    (["--pyrender-python", "/nonexistent/python"], "SOFTGL_PYRENDER_PYTHON"),
    (["--sizes", "640by480", "--pyrender-python", sys.executable], "--sizes takes WxH"),
    (["--sizes", "0x480", "--pyrender-python", sys.executable], "--sizes must be positive"),
    (["--scenes", "teapot", "--pyrender-python", sys.executable], "unknown scene 'teapot'"),
    (["--frames", "0", "--pyrender-python", sys.executable], "--frames must be at least 1"),
])
def test_bad_arguments_are_refused_before_any_work(argv, message):
    with pytest.raises(SystemExit, match=message):
        vs_pyrender.main(argv)


def test_agreement_counts_pixels_with_every_channel_within_tolerance():
    a = np.zeros((2, 2, 3), np.uint8)
    b = a.copy()
    b[0, 0] = (8, 8, 8)           # within
    b[0, 1] = (0, 9, 0)           # one channel past
    b[1, 0] = (255, 0, 0)
    assert vs_pyrender.agreement(a, b) == 0.5


def test_depth_difference_skips_what_either_left_empty():
    ours = np.array([[2.0, np.inf], [4.0, 1.0]], np.float32)       # softgl: inf where empty
    theirs = np.array([[2.2, 0.0], [4.0, 0.0]], np.float32)        # pyrender: 0 where empty
    assert vs_pyrender.depth_difference(ours, theirs) == pytest.approx(np.percentile([0.2 / 2.2, 0.0], 99))
    assert np.isnan(vs_pyrender.depth_difference(np.full((1, 1), np.inf), np.zeros((1, 1))))
