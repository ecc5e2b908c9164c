"""The scene: a node hierarchy of meshes with transforms, lights, a camera, fog and a background."""
import copy

import numpy as np

from .camera import Camera, PerspectiveCamera
from .light import AmbientLight, DirectionalLight, Light
from .mesh import Mesh
from .settings import ShadowSettings
from ._checks import rgba as _rgba
from .transform import as_matrix

FOG_MODES = ("linear", "exp", "exp2")


class Node:
    """A transform with an optional mesh and children.

    ``transform`` is ``parent_from_node``; a mesh's world transform is the product of its
    ancestors' transforms, root first. ``id`` is the object id ``render`` reports per pixel
    (``RenderResult.ids``); None assigns 1, 2, ... in traversal order.
    """

    def __init__(self, mesh=None, transform=None, children=(), name=None, id=None):
        if mesh is not None and not isinstance(mesh, Mesh):
            raise ValueError(f"node mesh must be a softgl Mesh, got {type(mesh).__name__}")
        self.mesh = mesh
        self.transform = np.eye(4) if transform is None else as_matrix(transform, "node transform")
        self.children = []
        for c in children:
            self.add(c)
        self.name = name if name is not None else (mesh.name if mesh is not None else None)
        self.id = _checked_id(id)

    def add(self, child, transform=None, **kwargs):
        """Add a :class:`Node` or a :class:`Mesh` (wrapped in a node) as a child; returns the node."""
        node = _as_node(child, transform, **kwargs)
        self.children.append(node)
        return node

    def walk(self, parent=np.eye(4)):
        """``(node, world_from_node)`` for this node and every descendant, depth first."""
        world = parent @ self.transform
        yield self, world
        for c in self.children:
            yield from c.walk(world)

    def __repr__(self):
        return f"Node({self.name!r}, mesh={self.mesh!r}, {len(self.children)} children)"


def _checked_id(id):
    if id is not None and (isinstance(id, bool) or not isinstance(id, (int, np.integer)) or not 0 < id < 2 ** 31):
        raise ValueError(f"node id must be an integer from 1 to 2**31 - 1, got {id!r}")
    return None if id is None else int(id)


def _as_node(child, transform=None, **kwargs):
    if isinstance(child, Node):
        if transform is not None:
            child.transform = as_matrix(transform, "node transform")
        return child
    if isinstance(child, Mesh):
        return Node(child, transform, **kwargs)
    raise ValueError(f"a scene holds Nodes and Meshes, got {type(child).__name__}")


class Fog:
    """GL's fog (GL 2.1 section 3.10) from the eye distance |z_eye|.

    ``linear``: ``f = (end - z) / (end - start)``; ``exp``: ``f = exp(-density z)``;
    ``exp2``: ``f = exp(-(density z)^2)``; the colour is ``f c + (1 - f) color``.
    Defaults are GL's: start 0, end 1, density 1, colour (0, 0, 0, 0).
    """

    def __init__(self, mode="linear", color=(0.0, 0.0, 0.0, 0.0), start=0.0, end=1.0, density=1.0):
        if mode not in FOG_MODES:
            raise ValueError(f"fog mode must be one of {FOG_MODES}, got {mode!r}")
        self.mode = mode
        self.color = _rgba(color, "fog color")
        self.start, self.end, self.density = float(start), float(end), float(density)
        if not all(np.isfinite([self.start, self.end, self.density])):
            raise ValueError("fog start, end and density must be finite")
        if self.density < 0:
            raise ValueError(f"fog density must be >= 0 (GL_INVALID_VALUE otherwise), got {density!r}")


def _rgba_property(name, doc):
    """An RGBA attribute checked (and RGB given alpha 1) whenever it is set, as on creation."""
    key = "_" + name

    def get(self):
        return getattr(self, key)

    def set(self, value):
        setattr(self, key, _rgba(value, name))
    return property(get, set, doc=doc + ", checked when set")


class Scene:
    """Meshes in a node hierarchy, lights, a camera, fog and a background colour.

    Parameters
    ----------
    background : RGBA
        The clear colour. Default (0, 0, 0, 1).
    ambient : RGBA
        GL_LIGHT_MODEL_AMBIENT, default GL's (0.2, 0.2, 0.2, 1); :class:`AmbientLight` adds to it.
    camera : Camera or None
        None: :func:`softgl.render` frames the whole scene (:meth:`frame`).
    fog : Fog or None
    local_viewer : bool
        GL_LIGHT_MODEL_LOCAL_VIEWER; default True (what a camera in a scene implies; GL's
        default is False).

    ``srgb`` (attribute): None (default) encodes the colour as sRGB when a material is
    physically based, True or False always or never (see :meth:`encodes_srgb`).

    A scene without lights is drawn under :meth:`default_lights` (a key, fill and rim light
    that move with the camera), so a loaded model alone shows its shape.
    """

    def __init__(self, background=(0.0, 0.0, 0.0, 1.0), ambient=(0.2, 0.2, 0.2, 1.0), camera=None, fog=None,
                 local_viewer=True, name=None):
        self.root = Node(name="root")
        self.lights = []
        self.background = _rgba(background, "background")
        self.ambient = _rgba(ambient, "ambient")
        self.camera = None
        if camera is not None:
            self.set_camera(camera)
        if fog is not None and not isinstance(fog, Fog):
            raise ValueError(f"fog must be a softgl Fog, got {type(fog).__name__}")
        self.fog = fog
        self.local_viewer = bool(local_viewer)
        self.name = name
        self.shadow_settings = ShadowSettings()
        self.environment = None           # an Environment: reflections, refraction, image-based light
        self.ambient_occlusion = None     # an AmbientOcclusion: screen-space AO, off by default
        self.tone_mapping = "clamp"       # "clamp", "reinhard" or "aces" (the per-pixel path)
        self.exposure = 1.0
        self.srgb = None                  # sRGB output: True, False, or None: if a material is physically based

    PHYSICAL_MODELS = ("gltf_pbr", "cook_torrance")

    def encodes_srgb(self):
        """Whether the frame's colour is sRGB-encoded: ``srgb`` when set, else when a material is
        physically based (a linear workflow, as glTF viewers and pyrender have it). GL's
        fixed-function materials alone keep GL's output, which is not encoded."""
        if self.srgb is not None:
            return bool(self.srgb)
        return any(node.mesh.material.lit and node.mesh.material.model in self.PHYSICAL_MODELS
                   for node, _, _ in self.instances())

    def add(self, item, transform=None, pose=None, name=None, id=None, parent_node=None):
        """Add a :class:`Mesh` or :class:`Node`, a light or a camera; returns what was added (a
        mesh comes back as its node).

        Parameters
        ----------
        item : Mesh, Node, list of them, Light, AmbientLight or Camera
            A list (``Mesh.from_trimesh`` of a list or a ``trimesh.Scene``) is added as one
            node holding them, as pyrender adds a mesh of several primitives; ``id`` then
            labels every mesh in it.
        transform, pose : (4, 4) array_like or None
            The same thing under softgl's and pyrender's names (give one): the item's
            ``parent_from_object`` matrix (world_from_object under the root). For a mesh or
            node it is the node's transform. A camera or light is added as a copy placed by
            it -- the camera's pose; the light at its origin shining down its -z axis
            (:meth:`Light.posed`) -- and the copy is returned. An :class:`AmbientLight` has
            no place: a pose for it is an error.
        name : str or None
            The node's, camera's or light's name.
        id : int or None
            Meshes and nodes: the object id ``render`` reports (:class:`Node`).
        parent_node : Node or None
            Meshes and nodes: the node to add under (pyrender's keyword); default the root.
        """
        if transform is not None and pose is not None:
            raise ValueError("give transform or pose (the same matrix under two names), not both")
        pose = transform if pose is None else pose
        if isinstance(item, (Light, AmbientLight, Camera)):
            what = type(item).__name__
            for key, value in (("id", id), ("parent_node", parent_node)):
                if value is not None:
                    raise ValueError(f"{key} is for meshes and nodes, not a {what}")
            if pose is not None:
                if isinstance(item, AmbientLight):
                    raise ValueError("an AmbientLight lights from everywhere and has no pose")
                item = item.posed(pose)
            if name is not None:
                if pose is None:
                    item = copy.copy(item)
                item.name = name
            if isinstance(item, Camera):
                return self.set_camera(item)
            self.lights.append(item)
            return item
        parent = self.root if parent_node is None else parent_node
        if parent_node is not None and not any(n is parent_node for n, _ in self.root.walk()):
            raise ValueError("parent_node is not a node of this scene")
        if isinstance(item, (list, tuple)):
            group, oid = Node(transform=pose, name=name), _checked_id(id)
            for child in item:
                node = group.add(child)
                if oid is not None:
                    for n, _ in node.walk():
                        if n.mesh is not None:
                            n.id = oid
            parent.add(group)
            return group
        kwargs = {k: v for k, v in (("name", name), ("id", id)) if v is not None}
        if isinstance(item, Node) and kwargs:
            raise ValueError("name and id are set on the Node itself; pass them to Node(...)")
        return parent.add(item, pose, **kwargs)

    def set_pose(self, item, pose):
        """Move what :meth:`add` returned (pyrender's ``Scene.set_pose``): a node's transform,
        the scene's camera's pose, or one of its lights, re-placed by :meth:`Light.posed` from
        the position and direction it was made with."""
        if isinstance(item, Node):
            item.transform = as_matrix(pose, "node transform")
        elif isinstance(item, Camera):
            if item is not self.camera:
                raise ValueError("set_pose: that camera is not this scene's camera (use what add returned)")
            item.pose = as_matrix(pose, "camera pose")
        elif isinstance(item, Light):
            if not any(l is item for l in self.lights):
                raise ValueError("set_pose: that light is not in this scene (use what add returned)")
            placed = item.posed(pose)
            item.__dict__.update(placed.__dict__)
        elif isinstance(item, AmbientLight):
            raise ValueError("an AmbientLight lights from everywhere and has no pose")
        else:
            raise ValueError(f"set_pose needs a Node, camera or light of this scene, got {type(item).__name__}")
        return item

    def get_pose(self, item):
        """The ``(4, 4)`` pose of a node (its world transform), the camera or a posed light
        (None for a light placed by position and direction)."""
        if isinstance(item, Node):
            for n, world in self.root.walk():
                if n is item:
                    return world
            raise ValueError("get_pose: that node is not in this scene")
        if isinstance(item, Camera):
            return item.pose.copy()
        if isinstance(item, Light):
            return None if item.pose is None else item.pose.copy()
        raise ValueError(f"get_pose needs a Node, camera or light, got {type(item).__name__}")

    @classmethod
    def from_trimesh_scene(cls, tscene, pbr=False, smooth=True, **scene_params):
        """A scene of a ``trimesh.Scene``'s geometry (pyrender's ``Scene.from_trimesh_scene``).

        Each instance becomes a node with its world transform (:meth:`Mesh.from_trimesh`);
        the trimesh scene's camera, where it has one (``tscene.has_camera``), becomes a
        :class:`PerspectiveCamera` with its vertical fov and ``camera_transform`` as the pose
        (trimesh's cameras look down -z too). trimesh's lights are not read (neither does
        pyrender); a scene without lights gets :meth:`default_lights`.
        ``scene_params`` are :class:`Scene`'s (``background``, ``ambient``, ...).
        """
        scene = cls(**scene_params)
        for node in Mesh.from_trimesh(tscene, pbr=pbr, smooth=smooth):
            scene.add(node)
        if getattr(tscene, "has_camera", False):
            cam = tscene.camera
            scene.set_camera(PerspectiveCamera(fov=float(cam.fov[1]), near=float(cam.z_near), far=float(cam.z_far),
                                               pose=np.asarray(tscene.camera_transform, np.float64)))
        return scene

    def set_camera(self, camera):
        if not isinstance(camera, Camera):
            raise ValueError(f"camera must be a softgl camera, got {type(camera).__name__}")
        self.camera = camera
        return camera

    @property
    def nodes(self):
        return self.root.children

    def instances(self):
        """``(node, world_from_object, object_id)`` for every node with a mesh, in traversal order."""
        out = []
        walked = [(n, w) for n, w in self.root.walk() if n.mesh is not None]
        used = {n.id for n, _ in walked if n.id is not None}
        next_id = 1
        for node, world in walked:
            oid = node.id
            if oid is None:
                while next_id in used:
                    next_id += 1
                oid = next_id
                used.add(oid)
            out.append((node, world, oid))
        return out

    def bounds(self):
        """``(2, 3)`` world-space box around every mesh; None for an empty scene."""
        boxes = []
        for node, world, _ in self.instances():
            if len(node.mesh.positions):
                p = node.mesh.positions @ world[:3, :3].T + world[:3, 3]
                boxes.append(np.stack([p.min(0), p.max(0)]))
        if not boxes:
            return None
        boxes = np.array(boxes)
        return np.stack([boxes[:, 0].min(0), boxes[:, 1].max(0)])

    def frame(self, aspect=4 / 3, direction=(0.4, 0.35, 1.0), fov=40.0, margin=1.08):
        """A perspective camera looking at the scene's centre from ``direction`` (world space,
        from the centre towards the camera), as close as it can be with every corner of the
        scene's bounding box inside the view (``margin`` leaves a border) for an image of
        width / height ``aspect``."""
        box = self.bounds()
        if box is None:
            box = np.array([[-1.0, -1.0, -1.0], [1.0, 1.0, 1.0]])
        centre = box.mean(0)
        d = np.asarray(direction, np.float64)
        d = d / np.linalg.norm(d)
        up = np.array([0.0, 1.0, 0.0]) if abs(d[1]) < 0.99 else np.array([0.0, 0.0, -1.0])
        right = np.cross(up, d)
        right /= np.linalg.norm(right)
        true_up = np.cross(d, right)
        corners = np.array([[box[i, 0], box[j, 1], box[k, 2]] for i in (0, 1) for j in (0, 1) for k in (0, 1)]) - centre
        tan_y = np.tan(np.radians(fov) / 2) / margin
        tan_x = tan_y * aspect
        along = corners @ d                   # towards the camera
        # a corner at (x, y, along) is in view from distance D when |x| <= (D - along) tan_x, likewise y
        distance = max(float(np.max(along + np.abs(corners @ right) / tan_x)),
                       float(np.max(along + np.abs(corners @ true_up) / tan_y)), 1e-6)
        radius = max(float(np.linalg.norm(box[1] - box[0])) / 2, 1e-6)
        cam = PerspectiveCamera(fov=fov, near=max(distance - radius * 1.01, distance * 1e-3), far=distance + radius * 1.01)
        return cam.look_at(centre + distance * d, centre, up)

    background = _rgba_property("background", "RGBA clear colour (3 values: alpha 1)")
    ambient = _rgba_property("ambient", "RGBA scene ambient light (GL_LIGHT_MODEL_AMBIENT)")

    @staticmethod
    def default_lights():
        """Three lights in the camera's frame: a key light above left, a dimmer fill from the
        right and a rim light from behind."""
        return [DirectionalLight((0.5, -0.6, -1.0), color=(0.8, 0.8, 0.8), frame="camera"),
                DirectionalLight((-0.8, -0.2, -0.6), diffuse=(0.35, 0.35, 0.4), specular=(0, 0, 0), frame="camera"),
                DirectionalLight((0.0, -0.5, 1.0), diffuse=(0.25, 0.25, 0.25), specular=(0, 0, 0), frame="camera")]

    def triangle_count(self):
        return sum(len(n.mesh.indices) for n, _, _ in self.instances())

    def _repr_png_(self):
        from .render import render
        return render(self, 480, 360)._repr_png_()

    def __repr__(self):
        return (f"Scene({len(self.instances())} meshes, {self.triangle_count()} triangles, {len(self.lights)} lights, "
                f"camera={type(self.camera).__name__ if self.camera else None})")

