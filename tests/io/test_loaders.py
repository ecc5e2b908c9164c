"""Model files the tests write themselves, loaded and drawn, against the same scene built by hand."""
import math

import numpy as np
import pytest

import softgl
from softgl.scene import (DirectionalLight, Material, Mesh, Node, PerspectiveCamera, Scene, SpotLight,
                          Texture, transform as T)
from softgl.scene.light import spot_exponent_for_cone

from .writers import Gltf, write_obj, write_ply_ascii, write_stl_ascii, write_stl_binary

W, H = 96, 72


def checker(n=8):
    i, j = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    img = np.where(((i // 2 + j // 2) % 2 == 0)[..., None], [240, 200, 40], [40, 80, 220]).astype(np.uint8)
    img[:2, :2] = [255, 0, 0]
    return img


def lit(scene):
    scene.add(DirectionalLight((-0.3, -0.5, -1.0), specular=(1, 1, 1)))
    scene.add(PerspectiveCamera(fov=40, near=0.5, far=20).look_at((1.5, 1.2, 3.0), (0, 0, 0)))
    return scene


def same_pixels(a, b, least_colours=20):
    ia, ib = softgl.render(a, W, H).color, softgl.render(b, W, H).color
    assert len(np.unique(ib[..., :3].reshape(-1, 3), axis=0)) >= least_colours, "the hand-built image is nearly blank"
    d = np.abs(ia.astype(int) - ib.astype(int)).max()
    assert d == 0, f"loaded and hand-built scenes differ by up to {d}/255"


def test_obj_with_mtl_and_texture(tmp_path):
    from PIL import Image
    cube = Mesh.cube(1.2)
    Image.fromarray(checker()).save(tmp_path / "check.png")
    write_obj(tmp_path / "cube.obj", cube.positions, cube.indices, cube.texcoords, cube.normals,
              mtl={"Ka": "0.1 0.1 0.1", "Kd": "0.9 0.8 0.7", "Ks": "0.5 0.5 0.5", "Ke": "0.05 0 0",
                   "Ns": "40", "illum": "2", "map_Kd": "check.png"})
    loaded = softgl.load(tmp_path / "cube.obj")
    (node, _, _), = loaded.instances()
    m = node.mesh.material
    assert m.name == "m" and m.shininess == 40 and np.allclose(m.diffuse, [0.9, 0.8, 0.7, 1])
    assert np.allclose(m.emission[:3], [0.05, 0, 0]) and m.diffuse_texture.size == (8, 8)
    by_hand = Scene()
    by_hand.add(Mesh(cube.positions, cube.indices, cube.normals, cube.texcoords,
                     material=Material(ambient=(0.1, 0.1, 0.1), diffuse=(0.9, 0.8, 0.7), specular=(0.5, 0.5, 0.5),
                                       emission=(0.05, 0, 0), shininess=40, diffuse_texture=Texture(checker()))))
    same_pixels(lit(loaded), lit(by_hand))


def test_obj_polygons_negative_indices_and_materials_per_group(tmp_path):
    (tmp_path / "two.mtl").write_text("newmtl red\nKd 1 0 0\nd 0.5\nnewmtl flat\nKd 0 1 0\nillum 1\nKs 1 1 1\n")
    (tmp_path / "two.obj").write_text(
        "mtllib two.mtl\no quad\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nusemtl red\nf -4 -3 -2 -1\n"
        "o tri\nv 0 0 1\nv 1 0 1\nv 0 1 1\nusemtl flat\nf 5 6 7\n")
    scene = softgl.load(tmp_path / "two.obj")
    meshes = [n.mesh for n, _, _ in scene.instances()]
    assert [m.name for m in meshes] == ["quad", "tri"]
    assert len(meshes[0].indices) == 2 and len(meshes[1].indices) == 1          # a quad is two triangles
    assert meshes[0].material.alpha == 0.5 and meshes[0].material.alpha_mode == "blend"
    assert not meshes[1].material.specular[:3].any()                               # illum 1: no highlight


def gltf_scene_doc(embed_image=True):
    """A hierarchy (a parent moved and turned, a child mesh scaled), a camera, a spot and a
    directional light, a textured material with a nearest/clamp sampler."""
    g = Gltf()
    sphere = Mesh.sphere(0.8, 16, 8)
    uv = sphere.texcoords.copy()
    uv[:, 1] = 1.0 - uv[:, 1]                           # glTF's v runs down the image
    attrs = {"POSITION": g.accessor(sphere.positions, "VEC3"), "NORMAL": g.accessor(sphere.normals, "VEC3"),
             "TEXCOORD_0": g.accessor(uv, "VEC2")}
    idx = g.accessor(sphere.indices.ravel(), "SCALAR", 5125, indices=True)
    g.add("samplers", {"magFilter": 9728, "minFilter": 9728, "wrapS": 33071, "wrapT": 33071})
    g.image(checker(), embed=embed_image, uri="check.png")
    g.add("textures", {"sampler": 0, "source": 0})
    g.add("materials", {"name": "shiny", "pbrMetallicRoughness": {
        "baseColorFactor": [1.0, 0.9, 0.8, 1.0], "baseColorTexture": {"index": 0},
        "metallicFactor": 0.25, "roughnessFactor": 0.5}, "emissiveFactor": [0.0, 0.0, 0.1]})
    g.add("meshes", {"name": "ball", "primitives": [{"attributes": attrs, "indices": idx, "material": 0}]})
    g.add("cameras", {"type": "perspective", "perspective": {"yfov": math.radians(40), "znear": 0.5, "zfar": 20}})
    g.doc["extensionsUsed"] = ["KHR_lights_punctual"]
    g.doc["extensions"] = {"KHR_lights_punctual": {"lights": [
        {"type": "directional", "color": [1.0, 1.0, 0.9], "intensity": 0.8},
        {"type": "spot", "color": [0.3, 0.5, 1.0], "intensity": 6.0, "spot": {"innerConeAngle": 0.2,
                                                                              "outerConeAngle": 0.5}}]}}
    q = [0.0, math.sin(math.radians(15)), 0.0, math.cos(math.radians(15))]          # 30 degrees about y
    g.doc["nodes"] = [
        {"name": "parent", "translation": [0.2, 0.0, 0.0], "rotation": q, "children": [1]},
        {"name": "child", "mesh": 0, "scale": [1.0, 1.2, 1.0]},
        {"name": "camera", "camera": 0, "matrix": T.look_at((1.5, 1.2, 3.0), (0, 0, 0)).T.ravel().tolist()},
        {"name": "sun", "rotation": [-0.3826834, 0.0, 0.0, 0.9238795],
         "extensions": {"KHR_lights_punctual": {"light": 0}}},
        {"name": "spot", "matrix": T.look_at((0.0, 2.5, 1.5), (0, 0, 0)).T.ravel().tolist(),
         "extensions": {"KHR_lights_punctual": {"light": 1}}}]
    g.doc["scenes"] = [{"nodes": [0, 2, 3, 4]}]
    g.doc["scene"] = 0
    return g, sphere


def gltf_by_hand():
    """The scene gltf_scene_doc describes, through the mapping softgl.io.gltf documents."""
    sphere = Mesh.sphere(0.8, 16, 8)
    metallic, roughness, base = 0.25, 0.5, np.array([1.0, 0.9, 0.8])
    a = roughness ** 2                       # a metal's reflection split: the broad lobe diffuse, the rest highlight
    diffuse = base * (1 - metallic) + base * metallic * a
    shininess = min(2 / a ** 2 - 2, 128)
    mat = Material(ambient=diffuse, diffuse=diffuse, specular=0.04 * (1 - metallic) + base * metallic * (1 - a),
                   emission=(0, 0, 0.1), shininess=shininess,
                   diffuse_texture=Texture(checker(), wrap="clamp_to_edge", min_filter="nearest", mag_filter="nearest"))
    sphere.material = mat
    scene = Scene()
    parent = scene.add(Node(transform=T.translate(0.2, 0, 0) @ T.rotate(30, (0, 1, 0))))
    parent.add(Node(transform=T.scale(1.0, 1.2, 1.0))).add(sphere)
    scene.camera = PerspectiveCamera(fov=40, near=0.5, far=20).look_at((1.5, 1.2, 3.0), (0, 0, 0))
    sun = T.rotate(-45, (1, 0, 0))[:3, :3] @ [0, 0, -1]
    scene.add(DirectionalLight(sun, color=np.array([1.0, 1.0, 0.9]) * 0.8))
    pose = T.look_at((0.0, 2.5, 1.5), (0, 0, 0))
    scene.add(SpotLight(pose[:3, 3], pose[:3, :3] @ [0, 0, -1], spot_cutoff=math.degrees(0.5),
                        spot_exponent=spot_exponent_for_cone(math.degrees(0.2), math.degrees(0.5)),
                        color=(0.3, 0.5, 1.0), attenuation=(0, 0, 1 / 6.0)))
    return scene


@pytest.mark.parametrize("container", ["gltf+bin", "gltf-embedded", "glb"])
def test_gltf_and_glb_hierarchy_camera_lights_material(tmp_path, container):
    from PIL import Image
    g, _ = gltf_scene_doc(embed_image=container != "gltf+bin")
    if container == "gltf+bin":
        Image.fromarray(checker()).save(tmp_path / "check.png")
        g.write_gltf(tmp_path / "scene.gltf", bin_name="scene.bin")
        path = tmp_path / "scene.gltf"
    elif container == "gltf-embedded":
        g.write_gltf(tmp_path / "scene.gltf")
        path = tmp_path / "scene.gltf"
    else:
        g.write_glb(tmp_path / "scene.glb")
        path = tmp_path / "scene.glb"
    loaded = softgl.load(path)
    assert isinstance(loaded.camera, PerspectiveCamera) and len(loaded.lights) == 2
    (node, world, _), = loaded.instances()
    assert np.allclose(world, T.translate(0.2, 0, 0) @ T.rotate(30, (0, 1, 0)) @ T.scale(1, 1.2, 1))
    assert node.mesh.material.metallic == 0.25 and node.mesh.material.diffuse_texture.wrap == ("clamp_to_edge",) * 2
    same_pixels(loaded, gltf_by_hand())


def test_gltf_strips_fans_and_normalised_colours(tmp_path):
    g = Gltf()
    p = np.array([[-1, -1, 0], [1, -1, 0], [-1, 1, 0], [1, 1, 0]], np.float32)
    colors = np.array([[255, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255], [255, 255, 255, 255]], np.uint8)
    g.accessor(p, "VEC3")
    g.accessor(colors, "VEC4", 5121)
    g.doc["accessors"][1]["normalized"] = True
    g.add("meshes", {"primitives": [{"attributes": {"POSITION": 0, "COLOR_0": 1}, "mode": 5}]})
    g.doc["nodes"] = [{"mesh": 0}]
    g.doc["scenes"] = [{"nodes": [0]}]
    g.write_gltf(tmp_path / "strip.gltf")
    (node, _, _), = softgl.load(tmp_path / "strip.gltf").instances()
    assert node.mesh.indices.tolist() == [[0, 1, 2], [2, 1, 3]]
    assert np.allclose(node.mesh.colors[:, :3], colors[:, :3] / 255.0)


def test_ply_with_vertex_colours(tmp_path):
    torus = Mesh.torus(0.3, 0.8, 8, 16)
    colors = (np.abs(torus.normals) * 255).round().astype(np.uint8)
    write_ply_ascii(tmp_path / "torus.ply", torus.positions, torus.indices, colors=colors, normals=torus.normals)
    loaded = softgl.load(tmp_path / "torus.ply")
    by_hand = Scene()
    by_hand.add(Mesh(np.float32(torus.positions), torus.indices, normals=np.float32(torus.normals),
                     colors=colors / 255.0))
    same_pixels(lit(loaded), lit(by_hand))


@pytest.mark.parametrize("encoding", ["binary", "ascii"])
def test_stl_facets(tmp_path, encoding):
    cube = Mesh.cube(1.0)
    tris = cube.positions[cube.indices]
    (write_stl_binary if encoding == "binary" else write_stl_ascii)(tmp_path / "cube.stl", tris)
    loaded = softgl.load(tmp_path / "cube.stl")
    (node, _, _), = loaded.instances()
    assert len(node.mesh.indices) == 12
    flat = np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0])
    flat /= np.linalg.norm(flat, axis=1, keepdims=True)
    by_hand = Scene()
    by_hand.add(Mesh(np.float32(tris.reshape(-1, 3)), normals=np.repeat(flat, 3, axis=0)))
    same_pixels(lit(loaded), lit(by_hand), least_colours=4)      # three flat faces in view and the background


def test_mesh_from_trimesh():
    import trimesh
    tm = trimesh.creation.icosphere(2)
    m = Mesh.from_trimesh(tm)
    assert len(m.indices) == len(tm.faces) and np.allclose(m.normals, tm.vertex_normals)
    a, b = Scene(), Scene()
    a.add(m)
    b.add(Mesh(tm.vertices, tm.faces, normals=tm.vertex_normals))
    same_pixels(lit(a), lit(b))


def test_gltf_materials_stay_physically_based_with_pbr(tmp_path):
    g, _ = gltf_scene_doc()
    g.write_glb(tmp_path / "s.glb")
    (node, _, _), = softgl.load(tmp_path / "s.glb", pbr=True).instances()
    m = node.mesh.material
    assert m.model == "gltf_pbr" and m.per_pixel and np.allclose(m.diffuse, [1.0, 0.9, 0.8, 1.0])
    assert m.metallic == 0.25 and m.roughness == 0.5 and m.diffuse_texture is not None
    assert softgl.render(softgl.load(tmp_path / "s.glb", pbr=True), 32, 24).mask.any()


def test_gltf_points_are_point_meshes(tmp_path):
    """trimesh writes a PointCloud as a POINTS primitive with COLOR_0 and no normals: it loads
    as a point mesh, unlit, one pixel a point, in its colours."""
    import trimesh
    cloud = trimesh.PointCloud([[-0.5, 0.2, 0.0], [0.4, -0.3, 0.0]], colors=[[255, 0, 0, 255], [0, 0, 255, 255]])
    cloud.export(tmp_path / "cloud.glb")
    scene = softgl.load(tmp_path / "cloud.glb")
    (node, _, _), = scene.instances()
    m = node.mesh
    assert m.mode == "points" and not m.material.lit and m.primitive_count == 2
    scene.add(PerspectiveCamera(fov=40, near=0.5, far=20).look_at((0, 0, 3)))
    image = softgl.render(scene, W, H).color[..., :3].astype(int)
    assert (image == [255, 0, 0]).all(2).sum() == 1 and (image == [0, 0, 255]).all(2).sum() == 1


def test_khr_materials_unlit_shows_the_base_colour_unlit(tmp_path):
    """KHR_materials_unlit: the base colour (times its texture) as it is, lit by nothing."""
    g, _ = gltf_scene_doc()
    g.doc["materials"][0]["extensions"] = {"KHR_materials_unlit": {}}
    g.doc["extensionsUsed"] = ["KHR_lights_punctual", "KHR_materials_unlit"]
    g.write_glb(tmp_path / "unlit.glb")
    m = softgl.load(tmp_path / "unlit.glb").instances()[0][0].mesh.material
    assert not m.lit and np.allclose(m.diffuse, (1.0, 0.9, 0.8, 1.0)) and m.diffuse_texture is not None


@pytest.mark.parametrize("name", ["brick_cube.obj", "torus_knot.ply", "gear.stl", "pedestal.glb"])
def test_the_sample_models_wind_their_faces_as_their_normals_point(name):
    """GL culls the faces wound clockwise: a sample model whose winding disagrees with its
    normals shows its inside, dark (the torus knot once did)."""
    from softgl.gallery.models import data_path
    for node, _, _ in softgl.load(data_path(name)).instances():
        m = node.mesh
        p = m.positions[m.indices]
        face = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
        area = np.linalg.norm(face, axis=1)
        face = face[area > 1e-6 * area.max()]          # the fans' degenerate triangles face nowhere
        agree = np.einsum("ij,ij->i", m.normals[m.indices][area > 1e-6 * area.max()].mean(1), face) > 0
        assert agree.mean() > 0.95, (node.mesh.name, agree.mean())
