"""trimesh's meshes, point clouds and scenes as softgl meshes (:meth:`Mesh.from_trimesh`).

trimesh keeps colour in a mesh's ``visual``: ``ColorVisuals`` (vertex or face colours, uint8)
or ``TextureVisuals`` (uv and a ``SimpleMaterial``, OBJ-like, or a ``PBRMaterial``,
glTF-like, with PIL images). trimesh is imported only when one of its objects is converted,
so softgl does not depend on it.
"""
import warnings

import numpy as np

from .material import Material
from .texture import Texture


def convert(mesh_class, tm, material=None, pbr=False, smooth=True):
    """:meth:`Mesh.from_trimesh`'s body: see its docstring for what each input gives."""
    if isinstance(tm, (list, tuple)):
        return [convert(mesh_class, t, material, pbr, smooth) for t in tm]
    try:
        import trimesh
    except ImportError:
        raise ValueError(f"from_trimesh needs trimesh objects (pip install trimesh), got {type(tm).__name__}") from None
    if isinstance(tm, trimesh.Scene):
        return scene_nodes(mesh_class, tm, material, pbr, smooth)
    if isinstance(tm, trimesh.PointCloud):
        return _point_cloud(mesh_class, tm, material)
    if not isinstance(tm, trimesh.Trimesh):
        raise ValueError(f"from_trimesh needs a trimesh Trimesh, PointCloud, Scene or a list of them, "
                         f"got {type(tm).__name__}")
    return _triangles(mesh_class, tm, material, pbr, smooth)


def scene_nodes(mesh_class, tscene, material=None, pbr=False, smooth=True):
    """One :class:`Node` per geometry instance of a ``trimesh.Scene``, with its world transform;
    instances of one geometry share one mesh. Geometry that is neither triangles nor points
    (paths) is skipped with a warning."""
    import trimesh
    from .graph import Node
    meshes, nodes = {}, []
    for node_name in tscene.graph.nodes_geometry:
        world, geometry_name = tscene.graph[node_name]
        if geometry_name not in meshes:
            geometry = tscene.geometry[geometry_name]
            if isinstance(geometry, (trimesh.Trimesh, trimesh.PointCloud)):
                meshes[geometry_name] = convert(mesh_class, geometry, material, pbr, smooth)
                if meshes[geometry_name].name is None:
                    meshes[geometry_name].name = geometry_name
            else:
                warnings.warn(f"from_trimesh: geometry {geometry_name!r} is a {type(geometry).__name__}, "
                              "neither triangles nor points; it is not drawn", stacklevel=3)
                meshes[geometry_name] = None
        if meshes[geometry_name] is not None:
            nodes.append(Node(meshes[geometry_name], np.asarray(world, np.float64), name=node_name))
    return nodes


def _point_cloud(mesh_class, pc, material):
    colors = getattr(pc, "colors", None)
    colors = None if colors is None or len(colors) != len(pc.vertices) else np.asarray(colors)
    return mesh_class.from_points(np.asarray(pc.vertices), colors=colors, material=material,
                                  name=getattr(pc, "metadata", {}).get("name"))


def _triangles(mesh_class, tm, material, pbr, smooth):
    visual = getattr(tm, "visual", None)
    kind = getattr(visual, "kind", None)
    positions, faces = np.asarray(tm.vertices), np.asarray(tm.faces)
    normals = np.asarray(tm.vertex_normals)
    uv = np.asarray(visual.uv) if kind == "texture" and getattr(visual, "uv", None) is not None else None
    if uv is not None and len(uv) != len(positions):
        uv = None
    colors = np.asarray(visual.vertex_colors) if kind == "vertex" else None
    if kind == "face" or not smooth:
        # each face its own three vertices: face colours, or flat faces
        corners = faces.ravel()
        positions = positions[corners]
        normals = normals[corners] if smooth else np.repeat(np.asarray(tm.face_normals), 3, axis=0)
        uv = None if uv is None else uv[corners]
        colors = np.repeat(np.asarray(visual.face_colors), 3, axis=0) if kind == "face" else \
            None if colors is None else colors[corners]
        faces = np.arange(len(corners)).reshape(-1, 3)
    if material is None:
        blend = colors is not None and np.any(np.asarray(colors)[:, 3] < 255)
        if kind == "texture":
            material = material_from_trimesh(getattr(visual, "material", None), pbr)
        elif pbr:
            # pyrender's materials for a mesh without one: white under vertex or face colours, else grey
            material = Material.from_metallic_roughness((1.0, 1.0, 1.0, 1.0) if colors is not None else
                                                        (0.3, 0.3, 0.3, 1.0), 0.2, 0.8, pbr=True)
        elif blend:
            material = Material()
        if blend:
            material.alpha_mode = "blend"
    return mesh_class(positions, faces, normals=normals, texcoords=uv, colors=colors, material=material,
                      name=getattr(tm, "metadata", {}).get("name"))


def _texture(image):
    """A PIL image (or array) as a :class:`Texture`, keeping an alpha channel where it has one."""
    if image is None:
        return None
    if hasattr(image, "convert"):
        image = np.asarray(image.convert("RGBA" if image.mode in ("RGBA", "LA", "PA") or
                                         "transparency" in image.info else "RGB"))
    return Texture(image)


def _unit_color(c, default):
    """A trimesh colour (uint8 0-255, or floats in [0, 1]) as floats in [0, 1]."""
    if c is None:
        return np.asarray(default, np.float64)
    a = np.asarray(c)
    return a.astype(np.float64) / 255.0 if a.dtype == np.uint8 or a.max() > 1.0 else a.astype(np.float64)


def material_from_trimesh(mat, pbr=False):
    """trimesh's ``SimpleMaterial`` (OBJ-like) or ``PBRMaterial`` (glTF-like) as a softgl material."""
    if mat is None:
        return None
    if hasattr(mat, "baseColorFactor") or hasattr(mat, "metallicFactor"):
        mode = (getattr(mat, "alphaMode", None) or "OPAQUE").lower()
        cutoff = getattr(mat, "alphaCutoff", None)
        out = Material.from_metallic_roughness(
            _unit_color(mat.baseColorFactor, (1.0, 1.0, 1.0, 1.0)),
            1.0 if mat.metallicFactor is None else float(mat.metallicFactor),
            1.0 if mat.roughnessFactor is None else float(mat.roughnessFactor),
            emissive=_unit_color(getattr(mat, "emissiveFactor", None), (0.0, 0.0, 0.0))[:3],
            base_color_texture=_texture(getattr(mat, "baseColorTexture", None)),
            metallic_roughness_texture=_texture(getattr(mat, "metallicRoughnessTexture", None)),
            pbr=pbr, name=getattr(mat, "name", None), alpha_mode=mode if mode in ("opaque", "mask", "blend") else "opaque",
            alpha_cutoff=0.5 if cutoff is None else float(cutoff), double_sided=bool(getattr(mat, "doubleSided", False)))
        out.normal_texture = _texture(getattr(mat, "normalTexture", None))
        out.occlusion_texture = _texture(getattr(mat, "occlusionTexture", None))
        out.emission_texture = _texture(getattr(mat, "emissiveTexture", None))
        if out.emission_texture is not None and getattr(mat, "emissiveFactor", None) is None:
            out.emission = np.array([1.0, 1.0, 1.0, 1.0])      # glTF: the texture times a factor of 1
        return out
    out = Material(name=getattr(mat, "name", None))
    if getattr(mat, "diffuse", None) is not None:
        out.update(diffuse=_unit_color(mat.diffuse, (0.8, 0.8, 0.8, 1.0)),
                   ambient=_unit_color(getattr(mat, "ambient", None), (0.2, 0.2, 0.2, 1.0)),
                   specular=_unit_color(getattr(mat, "specular", None), (0.0, 0.0, 0.0, 1.0)),
                   shininess=min(float(getattr(mat, "glossiness", 0.0) or 0.0), 128.0))
    out.diffuse_texture = _texture(getattr(mat, "image", None))
    if pbr:                         # as pyrender reads it: the diffuse colour as base, roughness from Ns
        glossiness = float(getattr(mat, "glossiness", None) or 1.0)
        out = Material.from_metallic_roughness(out.diffuse, 1.0, (2.0 / (glossiness + 2.0)) ** 0.25, pbr=True,
                                               base_color_texture=out.diffuse_texture, name=out.name)
    return out
