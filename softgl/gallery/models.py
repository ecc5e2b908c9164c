"""Gallery figures drawn from the model and scene files in ``softgl/data`` through the
scene API (:mod:`softgl.scene`, :mod:`softgl.io`)."""
from importlib import resources

from . import Figure, side_by_side

SECTION = "Models and scene files"


def data_path(name):
    """The path of a file softgl ships in ``softgl/data``."""
    return str(resources.files("softgl") / "data" / name)


def _file(name):
    def render(width, height):
        from .. import load, render as render_scene
        return render_scene(load(data_path(name)), width, height).color
    return render


def _outputs(width, height):
    """The still life's colour, depth, normals and ids side by side."""
    from .. import load, render as render_scene
    w = width // 4
    r = render_scene(load(data_path("still_life.toml")), w, height)
    return side_by_side([r.color[..., :3]] + [r.preview(name) for name in ("depth", "normals", "ids")], width)


def _model_row(width, height):
    """The four model formats, each loaded alone: framed automatically, default lights."""
    from .. import load, render as render_scene
    w = width // 4
    names = ("brick_cube.obj", "pedestal.glb", "torus_knot.ply", "gear.stl")
    panels = []
    for name in names:
        scene = load(data_path(name))
        scene.camera = None             # the GLB's own camera is for its own aspect; frame it instead
        scene.lights = []
        panels.append(render_scene(scene, w, height).color)
    return side_by_side(panels, width)


FIGURES = [
    Figure("models_formats", SECTION, "OBJ + MTL with a texture, glTF binary (GLB), PLY with vertex colours and "
           "STL, each loaded alone with softgl.load: framed automatically and lit by the default lights.",
           render=_model_row, width=600, height=150, labels=("OBJ + MTL", "glTF binary (GLB)", "PLY", "STL")),
    Figure("models_still_life", SECTION, "still_life.toml: a scene file placing three model files (OBJ, PLY, STL) "
           "on a textured floor, with a point and a directional light, linear fog and material overrides.",
           render=_file("still_life.toml"), width=480, height=300),
    Figure("models_gltf", SECTION, "pedestal.gltf: a glTF node hierarchy with its own camera, a "
           "KHR_lights_punctual sun and spot, metallic-roughness materials mapped onto Phong, and a "
           "blended glass ball.", render=_file("pedestal.gltf"), width=480, height=300),
    Figure("models_shininess", SECTION, "shininess.json: Phong shininess 5, 20, 60 and 128 under one point light, "
           "through an orthographic camera; the light is near and to the left, so each sphere's highlight sits "
           "at a different place.", render=_file("shininess.json"), width=720, height=180,
           labels=("shininess 5", "shininess 20", "shininess 60", "shininess 128")),
    Figure("models_outputs", SECTION, "The outputs softgl.render gives besides colour: linear depth, world-space "
           "normals and object ids.", render=_outputs, width=960, height=150,
           labels=("color", "depth", "normals", "ids")),
]
