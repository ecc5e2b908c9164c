"""What a pyrender script relies on: poses in Scene.add, trimesh's colours and materials,
trimesh scenes, point clouds and pyrender's depth convention (0 where empty).

Colours are checked against GL's equation where it is simple: a face seen head on under a
directional light along the view axis, so ``n.l = n.h = 1``, with the scene's ambient 0.2:
``colour = 0.2 ambient + diffuse + specular`` (the specular added after a texture).
"""
import numpy as np
import pytest

import softgl
from softgl.scene import (AmbientLight, DirectionalLight, Material, Mesh, Node, OrthographicCamera, PerspectiveCamera,
                          PointLight, Scene, SpotLight, transform as T)

trimesh = pytest.importorskip("trimesh")

W, H = 64, 48


def _lit_scene(*meshes):
    scene = Scene()
    for m in meshes:
        scene.add(m)
    return scene


def _head_on(scene, height=2.0):
    """An orthographic camera on +z looking down -z, and a white light along -z."""
    scene.add(DirectionalLight((0, 0, -1.0), color=(1, 1, 1)))
    scene.add(OrthographicCamera(height=height, near=0.1, far=10).look_at((0, 0, 4)))
    scene.local_viewer = False                  # v = +z everywhere, so h = l = +z
    return scene


def _same(a, b):
    ia, ib = softgl.render(a, W, H).color, softgl.render(b, W, H).color
    assert len(np.unique(ib[..., :3].reshape(-1, 3), axis=0)) > 8, "the reference image is nearly blank"
    d = np.abs(ia.astype(int) - ib.astype(int)).max()
    assert d == 0, f"the posed and the look_at scenes differ by up to {d}/255"


def _teapot_scene():
    scene = Scene()
    scene.add(Mesh.teapot(0.8, 6, material=Material(diffuse=(0.8, 0.5, 0.3), specular=(1, 1, 1), shininess=30)))
    scene.add(Mesh.plane(4.0, material=Material(diffuse=(0.4, 0.6, 0.8))), T.translate(0, -0.6, 0))
    return scene


# --- poses ------------------------------------------------------------------------------
EYE, TARGET = (1.8, 1.4, 3.2), (0.0, 0.1, 0.0)


def test_camera_pose_is_look_at():
    a, b, c = _teapot_scene(), _teapot_scene(), _teapot_scene()
    for s in (a, b, c):
        s.add(PointLight((2, 3, 2)))
    a.add(PerspectiveCamera(fov=40).look_at(EYE, TARGET))
    cam = PerspectiveCamera(fov=40)
    added = b.add(cam, pose=T.look_at(EYE, TARGET))
    c.add(PerspectiveCamera(fov=40), T.look_at(EYE, TARGET))              # softgl's name for the same matrix
    _same(b, a)
    _same(c, a)
    assert np.array_equal(cam.pose, np.eye(4)) and added is b.camera      # a posed copy; the caller's camera unchanged


def test_set_pose_moves_the_camera_as_pyrender_does():
    a, b = _teapot_scene(), _teapot_scene()
    a.add(PerspectiveCamera(fov=40).look_at(EYE, TARGET))
    node = b.add(PerspectiveCamera(fov=40), pose=np.eye(4))
    b.set_pose(node, T.look_at(EYE, TARGET))
    _same(b, a)
    assert np.allclose(b.get_pose(node), T.look_at(EYE, TARGET))


@pytest.mark.parametrize("kind", ["directional", "point", "spot"])
def test_light_pose_places_the_light_at_its_origin_shining_down_its_minus_z(kind):
    light_at = np.array([1.5, 2.5, 1.0])
    pose = T.look_at(light_at, (0.2, 0.0, 0.0))
    direction = pose[:3, :3] @ [0, 0, -1.0]
    by_hand = {"directional": DirectionalLight(direction),
               "point": PointLight(light_at, attenuation=(1, 0.1, 0)),
               "spot": SpotLight(light_at, direction, spot_cutoff=25, spot_exponent=4)}[kind]
    posed = {"directional": DirectionalLight(), "point": PointLight(attenuation=(1, 0.1, 0)),
             "spot": SpotLight(spot_cutoff=25, spot_exponent=4)}[kind]
    a, b = _teapot_scene(), _teapot_scene()
    for s in (a, b):
        s.add(PerspectiveCamera(fov=40).look_at(EYE, TARGET))
    a.add(by_hand)
    node = b.add(posed, pose=pose)
    _same(b, a)
    # set_pose re-places it from its own frame, not from where it was
    c = _teapot_scene()
    c.add(PerspectiveCamera(fov=40).look_at(EYE, TARGET))
    moved = c.add(posed, pose=T.translate(5, 5, 5))
    c.set_pose(moved, pose)
    _same(c, a)
    assert node is b.lights[0] and np.allclose(b.get_pose(node), pose)


def test_camera_frame_light_pose_is_camera_from_light():
    a, b = _teapot_scene(), _teapot_scene()
    for s in (a, b):
        s.add(PerspectiveCamera(fov=40).look_at(EYE, TARGET))
    a.add(DirectionalLight((0.3, -0.4, -1.0), frame="camera"))
    b.add(DirectionalLight(frame="camera"), pose=T.look_at((0, 0, 0), (0.3, -0.4, -1.0)))
    _same(b, a)


def test_mesh_pose_is_its_transform():
    m = Mesh.teapot(0.8, 6)
    a, b = Scene(), Scene()
    a.add(m, T.translate(0.3, 0, 0) @ T.rotate(40, (0, 1, 0)))
    node = b.add(m, pose=T.translate(0.3, 0, 0) @ T.rotate(40, (0, 1, 0)), name="pot")
    for s in (a, b):
        s.add(PerspectiveCamera(fov=40).look_at(EYE, TARGET))
        s.add(PointLight((2, 3, 2)))
    _same(b, a)
    assert node.name == "pot"


def test_every_keyword_of_add_is_used_or_refused():
    s = Scene()
    with pytest.raises(ValueError, match="not both"):
        s.add(Mesh.cube(), T.translate(1, 0, 0), pose=np.eye(4))
    with pytest.raises(ValueError, match="no pose"):
        s.add(AmbientLight(), pose=np.eye(4))
    with pytest.raises(ValueError, match="meshes and nodes"):
        s.add(PointLight(), id=3)
    with pytest.raises(ValueError, match="meshes and nodes"):
        s.add(PerspectiveCamera(), parent_node=s.root)
    with pytest.raises(ValueError, match="4x4"):
        s.add(PerspectiveCamera(), pose=np.eye(3))
    with pytest.raises(TypeError):
        s.add(Mesh.cube(), poze=np.eye(4))                    # a misspelt keyword is not swallowed
    parent = s.add(Node(transform=T.translate(0, 1, 0)))
    child = s.add(Mesh.cube(), pose=T.translate(1, 0, 0), parent_node=parent, id=9)
    assert parent.children == [child] and child.id == 9
    assert np.allclose(s.get_pose(child), T.translate(1, 1, 0))
    assert s.add(PointLight(), name="key").name == "key" and s.add(PerspectiveCamera(), name="main").name == "main"


# --- trimesh's colours and materials ---------------------------------------------------------
def _front_pixel(scene):
    r = softgl.render(scene, W, H)
    return r.color[H // 2, W // 2, :3].astype(float)


def _expect(ambient, diffuse, specular=0.0, texel=1.0):
    """GL's colour head on (n.l = n.h = 1, shininess anything) under a white light, scene ambient 0.2."""
    c = np.clip(0.2 * np.asarray(ambient) + np.asarray(diffuse), 0, 1) * texel + specular
    return np.clip(c, 0, 1) * 255


def test_from_trimesh_keeps_vertex_and_face_colours():
    box = trimesh.creation.box((1, 1, 1))
    box.visual.vertex_colors = [128, 64, 26, 255]
    c = np.array([128, 64, 26]) / 255
    # smooth=False: each face with its face normal (a box's shared corners average three faces)
    assert np.allclose(_front_pixel(_head_on(_lit_scene(Mesh.from_trimesh(box, smooth=False)))), _expect(c, c), atol=1)
    box = trimesh.creation.box((1, 1, 1))
    colours = np.tile([[40, 40, 40, 255]], (len(box.faces), 1))
    front = np.flatnonzero(box.face_normals[:, 2] > 0.9)
    colours[front] = [200, 30, 90, 255]
    box.visual.face_colors = colours
    mesh = Mesh.from_trimesh(box, smooth=False)
    c = np.array([200, 30, 90]) / 255
    assert np.allclose(_front_pixel(_head_on(_lit_scene(mesh))), _expect(c, c), atol=1)
    assert len(mesh.positions) == 3 * len(box.faces)                   # each face its own corners
    pbr = Mesh.from_trimesh(box, pbr=True).material                    # pyrender's material for coloured meshes
    assert pbr.model == "gltf_pbr" and (pbr.metallic, pbr.roughness) == (0.2, 0.8) and np.all(pbr.diffuse == 1)


def test_from_trimesh_keeps_pbr_factors():
    from trimesh.visual.material import PBRMaterial
    box = trimesh.creation.box((1, 1, 1))
    box.visual = trimesh.visual.TextureVisuals(material=PBRMaterial(
        baseColorFactor=[0.2, 0.6, 0.9, 1.0], metallicFactor=0.0, roughnessFactor=0.6, emissiveFactor=[0.1, 0.0, 0.0]))
    m = Mesh.from_trimesh(box).material
    base = np.asarray(box.visual.material.baseColorFactor[:3]) / 255    # trimesh keeps the factor as uint8
    assert np.allclose(m.diffuse[:3], base) and m.metallic == 0.0 and m.roughness == 0.6
    assert np.allclose(m.emission[:3], [0.1, 0, 0])
    expected = _expect(base, base, 0.04) + [0.1 * 255, 0, 0]
    flat = Mesh.from_trimesh(box, smooth=False)
    assert np.allclose(_front_pixel(_head_on(_lit_scene(flat))), np.clip(expected, 0, 255), atol=1)
    pbr = Mesh.from_trimesh(box, pbr=True).material
    assert pbr.model == "gltf_pbr" and np.allclose(pbr.diffuse[:3], base)


def _quadrants(n=16):
    """An n x n image, top row first: red top left, green top right, blue bottom left, grey
    bottom right (each a solid block, so filtering inside one returns it exactly)."""
    img = np.zeros((n, n, 3), np.uint8)
    h = n // 2
    img[:h, :h], img[:h, h:], img[h:, :h], img[h:, h:] = [200, 20, 20], [20, 200, 20], [20, 20, 200], [120, 120, 120]
    return img


QUADRANTS = {(0, 0): [200, 20, 20], (0, 1): [20, 200, 20], (1, 0): [20, 20, 200], (1, 1): [120, 120, 120]}


def _textured_quad(material):
    """A unit square in z = 0 facing +z, uv (0, 0) at its lower-left corner (trimesh's convention)."""
    from PIL import Image
    quad = trimesh.Trimesh([[-0.5, -0.5, 0], [0.5, -0.5, 0], [0.5, 0.5, 0], [-0.5, 0.5, 0]], [[0, 1, 2], [0, 2, 3]],
                           process=False)
    image = Image.fromarray(_quadrants())
    if material == "simple":
        mat = trimesh.visual.material.SimpleMaterial(image=image, diffuse=[255, 255, 255, 255],
                                                     ambient=[255, 255, 255, 255], specular=[0, 0, 0, 255])
    else:
        mat = trimesh.visual.material.PBRMaterial(baseColorTexture=image, baseColorFactor=[128, 128, 128, 255],
                                                  metallicFactor=0.0)
    quad.visual = trimesh.visual.TextureVisuals(uv=[[0, 0], [1, 0], [1, 1], [0, 1]], material=mat)
    return quad


def _quadrant_pixels(color, height=1.0):
    """The image's pixel at the centre of each quadrant of the unit quad seen head on, ``height`` high."""
    h, w = color.shape[:2]
    px = h / height                                     # pixels per world unit
    out = {}
    for (row, col) in QUADRANTS:
        x = w / 2 + (-0.25 if col == 0 else 0.25) * px
        y = h / 2 + (-0.25 if row == 0 else 0.25) * px
        out[row, col] = color[int(y), int(x), :3].astype(float)
    return out


@pytest.mark.parametrize("material", ["simple", "pbr"])
def test_from_trimesh_keeps_the_texture(material):
    scene = _head_on(_lit_scene(Mesh.from_trimesh(_textured_quad(material))), height=2.0)
    seen = _quadrant_pixels(softgl.render(scene, W, H).color, height=2.0)
    if material == "simple":                    # white ambient and diffuse, no specular: the texel itself
        factor, specular = 1.0, 0.0
    else:                                       # base 128/255, dielectric: diffuse = base, specular 0.04
        factor, specular = min(1.2 * 128 / 255, 1.0), 0.04
    for q, texel in QUADRANTS.items():
        assert np.allclose(seen[q], np.clip(factor * np.array(texel) + specular * 255, 0, 255), atol=1.5), q
    pbr = Mesh.from_trimesh(_textured_quad(material), pbr=True).material
    assert pbr.model == "gltf_pbr" and pbr.diffuse_texture is not None


def test_trimesh_exported_textured_glb_shows_its_texture(tmp_path):
    """trimesh writes a textured mesh's GLB without a metallicFactor (glTF's default 1) and a
    roughness of about 0.9: softgl.load must still show the texture in the Phong mapping."""
    import json
    import struct
    from PIL import Image
    quad = _textured_quad("simple")
    quad.visual = trimesh.visual.TextureVisuals(uv=quad.visual.uv, image=Image.fromarray(_quadrants()))
    path = tmp_path / "quad.glb"
    quad.export(path)
    blob = path.read_bytes()
    doc = json.loads(blob[20:20 + struct.unpack("<I", blob[12:16])[0]])
    pbr = doc["materials"][0]["pbrMetallicRoughness"]
    assert "metallicFactor" not in pbr and "baseColorTexture" in pbr      # the case the issue is about
    scene = softgl.load(path)
    (node, _, _), = scene.instances()
    m = node.mesh.material
    base, roughness = np.array(pbr.get("baseColorFactor", [1, 1, 1, 1]))[:3], pbr.get("roughnessFactor", 1.0)
    a = roughness ** 2                                   # Material.from_metallic_roughness with metallic 1
    assert np.allclose(m.diffuse[:3], base * a) and np.allclose(m.specular[:3], base * (1 - a))
    seen = _quadrant_pixels(softgl.render(_head_on(scene, height=2.0), W, H).color, height=2.0)
    for q, texel in QUADRANTS.items():
        expected = _expect(base * a, base * a, base * (1 - a), np.array(texel) / 255)
        assert np.allclose(seen[q], expected, atol=1.5), q
    # and the quadrants are told apart: red where the texture is red, ...
    assert seen[0, 0].argmax() == 0 and seen[0, 1].argmax() == 1 and seen[1, 0].argmax() == 2


def test_trimesh_scene_gives_nodes_and_a_scene():
    tscene = trimesh.Scene()
    red, blue = trimesh.creation.box((0.6, 0.6, 0.6)), trimesh.creation.icosphere(2, 0.4)
    red.visual.vertex_colors, blue.visual.vertex_colors = [230, 30, 30, 255], [30, 30, 230, 255]
    tscene.add_geometry(red, node_name="red", geom_name="box", transform=T.translate(-0.7, 0, 0))
    tscene.add_geometry(blue, node_name="blue", transform=T.translate(0.7, 0, 0))
    tscene.graph.update(frame_to="red again", geometry="box", matrix=T.translate(0, 0.7, 0))   # an instance
    nodes = Mesh.from_trimesh(tscene)
    assert [n.name for n in nodes] == ["red", "blue", "red again"] and nodes[0].mesh is nodes[2].mesh
    assert np.allclose(nodes[1].transform, T.translate(0.7, 0, 0))
    scene = Scene.from_trimesh_scene(tscene, background=(0, 0, 0))
    by_hand = Scene(background=(0, 0, 0))
    by_hand.add(Mesh.from_trimesh(red), T.translate(-0.7, 0, 0))
    by_hand.add(Mesh.from_trimesh(blue), T.translate(0.7, 0, 0))
    by_hand.add(Mesh.from_trimesh(red), T.translate(0, 0.7, 0))
    for s in (scene, by_hand):
        _head_on(s, height=3.0)
    _same(scene, by_hand)
    image = softgl.render(scene, W, H).color
    left, right = image[H // 2, W // 2 - 15, :3].astype(int), image[H // 2, W // 2 + 15, :3].astype(int)
    assert left[0] - left[1:].max() > 120 and right[2] - right[:2].max() > 120       # red box, blue ball
    meshes = Mesh.from_trimesh([red, blue])
    assert [type(m) for m in meshes] == [Mesh, Mesh]
    # a list is added as one node, as pyrender adds a mesh of two primitives
    grouped = Scene()
    node = grouped.add(Mesh.from_trimesh(tscene), pose=T.translate(0, 0, 0.5), id=4)
    assert len(node.children) == 3 and {oid for _, _, oid in grouped.instances()} == {4}
    assert np.allclose(grouped.get_pose(node.children[1]), T.translate(0.7, 0, 0.5))


def test_trimesh_scene_camera_is_kept():
    tscene = trimesh.Scene(trimesh.creation.box())
    tscene.set_camera(angles=(0.3, 0.4, 0), distance=4, fov=(50, 40))
    scene = Scene.from_trimesh_scene(tscene)
    assert scene.camera.fov == pytest.approx(40) and np.allclose(scene.camera.pose, tscene.camera_transform)


# --- points -------------------------------------------------------------------------------
def _point_scene(points, **kw):
    scene = Scene(background=(0, 0, 0))
    node = scene.add(Mesh.from_points(points, **kw), id=5)
    scene.add(OrthographicCamera(height=H / 10, width=W / 10, near=0.1, far=10).look_at((0, 0, 5)))
    return scene, node


def _pixel_of(x, y):
    """The pixel holding the point (x, y, 0) under _point_scene's camera: 10 pixels a unit."""
    return int(np.floor(H / 2 - 10 * y)), int(np.floor(W / 2 + 10 * x))


@pytest.mark.parametrize("size", [1, 4, 5])
def test_a_point_covers_size_by_size_pixels_in_its_colour(size):
    scene, _ = _point_scene([[0.73, -0.41, 0.0]], colors=[[0.9, 0.3, 0.1]], point_size=size)
    r = softgl.render(scene, W, H)
    lit = np.any(r.color[..., :3] > 0, axis=2)
    ys, xs = np.nonzero(lit)
    assert lit.sum() == size * size and np.ptp(ys) == np.ptp(xs) == size - 1
    assert np.array_equal(r.color[ys[0], xs[0], :3], np.rint(np.array([0.9, 0.3, 0.1]) * 255))
    row, col = _pixel_of(0.73, -0.41)
    if size % 2:                                        # odd sizes centre on the point's pixel (GL 2.1 3.4)
        assert (ys.min() + ys.max()) // 2 == row and (xs.min() + xs.max()) // 2 == col
    assert np.array_equal(lit, r.mask) and np.all(r.ids[lit] == 5) and np.all(r.primitive_ids[lit] == 0)
    assert np.allclose(r.depth[lit], 5.0)


def test_points_have_a_size_each_and_are_hidden_behind_surfaces():
    scene, _ = _point_scene([[-2, 0, 0], [0, 0, 0], [2, 0, 0], [0.03, 1.53, 0.5], [0.23, 1.53, 0.0]],
                            colors=[[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 1], [1, 1, 0]], point_size=[3, 7, 2, 3, 3])
    scene.add(Mesh.plane(1.0, material=Material(lit=False, diffuse=(0.5, 0.5, 0.5))),
              T.translate(0, 1.5, 0.2) @ T.rotate(90, (1, 0, 0)), id=8)     # facing +z, between points 3 and 4
    r = softgl.render(scene, W, H)
    c = r.color[..., :3].astype(int)
    assert (c == [255, 0, 0]).all(2).sum() == 9 and (c == [0, 255, 0]).all(2).sum() == 49
    assert (c == [0, 0, 255]).all(2).sum() == 4
    assert (c == [255, 255, 255]).all(2).sum() == 9                    # in front of the plane
    assert (c == [255, 255, 0]).all(2).sum() == 0                      # behind it
    row, col = _pixel_of(0.03, 1.53)
    assert r.ids[row, col] == 5 and r.primitive_ids[row, col] == 3 and r.depth[row, col] == pytest.approx(4.5)
    assert r.ids[row - 3, col] == 8 and r.depth[row - 3, col] == pytest.approx(4.8)


def test_point_size_holds_in_output_pixels_when_supersampled():
    scene, _ = _point_scene([[0.05, 0.05, 0.0]], colors=[[1, 1, 1]], point_size=3)
    r = softgl.render(scene, W, H, supersample=2)
    assert (r.color[..., 0] > 0).sum() in (9, 12, 16)                  # 6x6 fine pixels over 3x3 or 4x4 coarse ones


def test_trimesh_point_cloud_becomes_points():
    cloud = trimesh.PointCloud([[0, 0, 0], [1, 1, 0]], colors=[[255, 0, 0, 255], [0, 255, 0, 255]])
    m = Mesh.from_trimesh(cloud)
    assert m.mode == "points" and np.allclose(m.colors[1], [0, 1, 0, 1]) and m.primitive_count == 2


# --- depth convention ---------------------------------------------------------------------
def test_depth_empty_gives_pyrenders_zero_where_nothing_is():
    scene = Scene()
    scene.add(Mesh.sphere(0.8))
    scene.add(PerspectiveCamera(fov=40).look_at((0, 0, 4)))
    default, pyr = softgl.render(scene, W, H), softgl.render(scene, W, H, depth_empty=0.0)
    assert np.all(np.isinf(default.depth[~default.mask])) and np.all(pyr.depth[~pyr.mask] == 0)
    assert np.array_equal(default.depth[default.mask], pyr.depth[pyr.mask])
    assert pyr.depth[H // 2, W // 2] == pytest.approx(3.2, abs=0.01)      # the tessellated sphere's front
    assert np.array_equal(default.preview("depth"), pyr.preview("depth"))
    with pytest.raises(ValueError, match="depth_empty"):
        softgl.render(scene, W, H, depth_empty="zero")


def test_points_multisampled_keep_their_size_and_colour():
    scene, _ = _point_scene([[0.73, -0.41, 0.0]], colors=[[0.9, 0.3, 0.1]], point_size=3)
    r = softgl.render(scene, W, H, multisample=2)
    coverage = r.color[..., 0] / (0.9 * 255)              # 6x6 samples of 2x2 per pixel: 9 pixels' worth
    row, col = _pixel_of(0.73, -0.41)
    assert coverage.sum() == pytest.approx(9, abs=0.05) and r.color[row, col, 0] == round(0.9 * 255)


def test_trimesh_scene_paths_are_skipped_with_a_warning():
    tscene = trimesh.Scene([trimesh.creation.box(), trimesh.load_path([[0, 0, 0], [1, 1, 1]])])
    with pytest.warns(UserWarning, match="neither triangles nor points"):
        nodes = Mesh.from_trimesh(tscene)
    assert len(nodes) == 1
    with pytest.raises(ValueError, match="from_trimesh needs"):
        Mesh.from_trimesh("box.obj")


def test_integer_colours_are_0_to_255():
    import numpy as np
    from softgl import Mesh
    for colours in ([[200, 100, 0]], np.array([[200, 100, 0]], np.int64), np.array([[200, 100, 0]], np.uint8)):
        m = Mesh.from_points([[0, 0, 0]], colors=colours)
        assert np.allclose(m.colors[0], (200 / 255, 100 / 255, 0, 1))
    import pytest
    with pytest.raises(ValueError, match="0 to 255"):
        Mesh.from_points([[0, 0, 0]], colors=[[300, 0, 0]])


def test_integer_colours_of_0_and_1_read_as_floats():
    import numpy as np
    from softgl import Mesh
    assert np.allclose(Mesh.from_points([[0, 0, 0]], colors=[[1, 0, 1]]).colors[0], (1, 0, 1, 1))
