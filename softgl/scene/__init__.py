"""The Python scene API: meshes in a node hierarchy, lights, a camera, fog, and ``render``.

It compiles to the same core pipeline as ``softgl.gl``::

    import softgl
    from softgl.scene import Scene, Mesh, Material, PointLight, PerspectiveCamera

    scene = Scene(background=(0.1, 0.1, 0.12))
    scene.add(Mesh.sphere(material=Material(diffuse=(0.8, 0.3, 0.2), specular=(1, 1, 1), shininess=40)))
    scene.add(PointLight(position=(2, 3, 4)))
    scene.add(PerspectiveCamera(fov=40).look_at((0, 0, 4)))
    result = softgl.render(scene, 640, 480)
    result.save("sphere.png"); result.depth; result.normals; result.ids
"""
from .settings import AmbientOcclusion, ShadowSettings
from .camera import Camera, IntrinsicsCamera, OrthographicCamera, PerspectiveCamera
from .graph import Fog, Node, Scene
from .light import AmbientLight, DirectionalLight, PointLight, SpotLight
from .material import Material
from .environment import Environment
from .mesh import Mesh
from .render import render
from .result import RenderResult
from .texture import Texture
from . import transform

__all__ = ["Camera", "IntrinsicsCamera", "OrthographicCamera", "PerspectiveCamera", "Fog", "Node", "Scene",
           "AmbientLight", "DirectionalLight", "PointLight", "SpotLight", "Material", "Mesh", "render",
           "RenderResult", "Texture", "transform", "Environment", "AmbientOcclusion", "ShadowSettings"]
