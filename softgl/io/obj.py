"""Wavefront OBJ with MTL materials, read line by line.

No library fits here: trimesh keeps only Kd, Ka, Ks, Ns and map_Kd of an MTL and drops
errors silently; tinyobjloader has no wheels for this platform. OBJ and MTL are line
formats, so a small parser gives every statement its meaning and every error its line.

Geometry: ``v`` (with optional vertex colours ``v x y z r g b``), ``vt``, ``vn``, ``f`` with
``v``, ``v/vt``, ``v//vn`` and ``v/vt/vn`` corners and negative (relative) indices, polygons
triangulated as fans; ``usemtl`` splits the mesh, one :class:`Mesh` per material and object.
``o``, ``g``, ``s``, ``mtllib`` are read; ``l``, ``p`` and free-form statements are skipped
with a warning. Faces without ``vn`` get smooth normals.

Materials map onto the course's Phong model (:class:`softgl.scene.Material`):

=========================  ==================================================================
MTL                        Material
=========================  ==================================================================
Ka, Kd, Ks, Ke             ambient, diffuse, specular, emission
Ns                         shininess, clamped to GL's [0, 128]
d / Tr                     alpha (``Tr`` is ``1 - d``); below 1 the material blends
illum                      0: unlit colour; 1: no specular; 2 and above: Phong
map_Kd                     diffuse_texture (MODULATE); ``-o``, ``-s`` (offset, scale), ``-clamp``
map_d                      alpha_texture
map_Ks, map_Ke             specular_texture, emission_texture
map_bump / bump, norm      bump_texture (``-bm`` is bump_scale), normal_texture
=========================  ==================================================================

Other keys of the MTL specification and its PBR extension (Ni, Tf, Pr, Pm, map_Ka, disp,
refl ...) are accepted and ignored. Any other key is an error naming its line.
"""
import math
import os

import numpy as np

from .common import LoadError, load_texture, reading, warn
from .files import FileRefused, read_regular_file, resolve_reference

SKIPPED = {"l", "p", "vp", "cstype", "deg", "bmat", "step", "curv", "curv2", "surf", "parm", "trim", "hole",
           "scrv", "sp", "end", "con", "mg", "bevel", "c_interp", "d_interp", "lod", "usemap", "maplib",
           "shadow_obj", "trace_obj", "ctech", "stech", "call", "csh"}
MTL_IGNORED = {"Ni", "Tf", "sharpness", "Pr", "Pm", "Ps", "Pc", "Pcr", "aniso", "anisor", "map_Ka", "map_Ns",
               "map_Pr", "map_Pm", "map_Ps", "disp", "decal", "refl", "map_refl", "map_aat", "Km"}
MTL_COLORS = {"Ka": "ambient", "Kd": "diffuse", "Ks": "specular", "Ke": "emission"}
MTL_MAPS = {"map_Kd": "diffuse_texture", "map_d": "alpha_texture", "map_Ks": "specular_texture",
            "map_Ke": "emission_texture", "map_bump": "bump_texture", "bump": "bump_texture",
            "map_Bump": "bump_texture", "norm": "normal_texture", "map_Kn": "normal_texture"}
MAP_OPTIONS = {"-blendu": 1, "-blendv": 1, "-boost": 1, "-mm": 2, "-o": 3, "-s": 3, "-t": 3, "-texres": 1,
               "-clamp": 1, "-bm": 1, "-imfchan": 1, "-type": 1, "-cc": 1}


def _floats(path, lineno, parts, least, most, what):
    if not least <= len(parts) <= most:
        count = str(least) if least == most else f"{least} to {most}"
        raise LoadError(path, f"'{what}' needs {count} numbers, got {len(parts)}", lineno)
    try:
        vals = [float(p) for p in parts]
    except ValueError:
        raise LoadError(path, f"'{what}' has a value that is not a number: {' '.join(parts)[:80]!r}", lineno) from None
    if not all(math.isfinite(x) for x in vals):
        raise LoadError(path, f"'{what}' has a NaN or infinite value", lineno)
    return vals


def _index(path, lineno, text, count, what):
    """One 1-based (or negative, relative) OBJ index as 0-based."""
    try:
        i = int(text)
    except ValueError:
        raise LoadError(path, f"face {what} index {text!r} is not an integer", lineno) from None
    k = i - 1 if i > 0 else count + i
    if i == 0 or not 0 <= k < count:
        raise LoadError(path, f"face {what} index {i} is out of range (the file has {count} so far)", lineno)
    return k


def _lines(path):
    with reading(path):
        data = read_regular_file(path)
    if b"\0" in data[:4096]:
        raise LoadError(path, "is a binary file, not a text OBJ/MTL file")
    text = data.decode("utf-8", errors="replace")
    joined = text.replace("\\\r\n", " ").replace("\\\n", " ")      # line continuations
    for lineno, line in enumerate(joined.splitlines(), 1):
        line = line.split("#", 1)[0].strip()
        if line:
            parts = line.split()
            yield lineno, parts[0], parts[1:]


def load_obj(path, allow=()):
    """Read an OBJ file (and the MTL files it names) into a :class:`softgl.scene.Scene`.

    Each object/group and material becomes one mesh node, in the file's order.

    MTL files and textures are read from the OBJ's folder and the folders in ``allow``
    (:mod:`softgl.io.files`); one elsewhere, or missing, is a warning.

    Raises
    ------
    LoadError
        A statement that cannot be read, an index out of range, an unknown MTL key; the
        message names the file and line.
    """
    from ..scene import Scene
    path = os.fspath(path)
    v, vc, vt, vn = [], [], [], []
    materials, current_mtl, obj_name = {}, None, None
    groups = {}          # (object, material) -> list of corner triples (v, vt, vn)
    order = []
    for lineno, key, args in _lines(path):
        if key == "v":
            vals = _floats(path, lineno, args, 3, 7, "v")
            if len(vals) == 5:
                raise LoadError(path, "'v' needs 3, 4 (with w), 6 or 7 (with a colour) numbers, got 5", lineno)
            w = vals[3] if len(vals) in (4, 7) else 1.0          # v x y z [w] [r g b]
            if w == 0.0:
                raise LoadError(path, "'v' has w = 0 (a point at infinity)", lineno)
            v.append(np.array(vals[:3]) / w)
            vc.append(vals[3:6] if len(vals) == 6 else vals[4:7] if len(vals) == 7 else None)
        elif key == "vt":
            vals = _floats(path, lineno, args, 1, 3, "vt")
            vt.append((vals + [0.0])[:2])
        elif key == "vn":
            vn.append(_floats(path, lineno, args, 3, 3, "vn"))
        elif key == "f":
            if len(args) < 3:
                raise LoadError(path, f"a face needs at least 3 corners, got {len(args)}", lineno)
            corners = []
            for c in args:
                fields = c.split("/")
                if len(fields) > 3:
                    raise LoadError(path, f"face corner {c!r} has more than v/vt/vn", lineno)
                iv = _index(path, lineno, fields[0], len(v), "vertex")
                it = _index(path, lineno, fields[1], len(vt), "texture coordinate") if len(fields) > 1 and fields[1] else -1
                inn = _index(path, lineno, fields[2], len(vn), "normal") if len(fields) > 2 and fields[2] else -1
                corners.append((iv, it, inn))
            group = (obj_name, current_mtl)
            if group not in groups:
                groups[group] = []
                order.append(group)
            tris = groups[group]
            for k in range(1, len(corners) - 1):
                tris.append((corners[0], corners[k], corners[k + 1]))
        elif key in ("o", "g"):
            obj_name = " ".join(args) or None
        elif key == "usemtl":
            if not args:
                raise LoadError(path, "'usemtl' needs a material name", lineno)
            current_mtl = " ".join(args)
            if current_mtl not in materials:
                warn(path, f"material {current_mtl!r} is not defined in the MTL files read so far; "
                           f"using the default material", lineno)
        elif key == "mtllib":
            for name in args:
                try:
                    mtl_path = resolve_reference(os.path.dirname(path), name, allow)
                except FileRefused as e:
                    warn(path, f"material library not read ({e}); using default materials", lineno)
                    continue
                if not os.path.isfile(mtl_path):
                    warn(path, f"material library {name[:80]!r} not found; using default materials", lineno)
                    continue
                materials.update(load_mtl(mtl_path, (*allow, os.path.dirname(path) or ".")))
        elif key == "s":
            continue
        elif key in SKIPPED:
            warn(path, f"'{key}' statements are not drawn (only faces are)", lineno)
        else:
            raise LoadError(path, f"unknown statement {key!r}", lineno)
    scene = Scene(name=os.path.basename(path))
    colors = np.array([c if c is not None else (1.0, 1.0, 1.0) for c in vc]) if any(c is not None for c in vc) else None
    for group in order:
        mesh = _group_mesh(np.array(v), colors, np.array(vt).reshape(-1, 2), np.array(vn).reshape(-1, 3),
                           groups[group], materials.get(group[1]))
        mesh.name = group[0] or group[1] or os.path.splitext(os.path.basename(path))[0]
        scene.add(mesh)
    if not order:
        warn(path, "has no faces")
    return scene


def _group_mesh(v, colors, vt, vn, tris, material):
    """One mesh from a group's triangles: a vertex per distinct (v, vt, vn) corner."""
    from ..scene import Mesh
    corners = np.array(tris, np.int64).reshape(-1, 3)            # (3T, 3): v, vt, vn
    unique, inverse = np.unique(corners, axis=0, return_inverse=True)
    has_vt = bool(np.all(unique[:, 1] >= 0)) and len(vt) > 0
    has_vn = bool(np.all(unique[:, 2] >= 0)) and len(vn) > 0
    mesh = Mesh(v[unique[:, 0]], inverse.reshape(-1, 3),
                normals=vn[unique[:, 2]] if has_vn else None,
                texcoords=vt[unique[:, 1]] if has_vt else None,
                colors=None if colors is None else colors[unique[:, 0]],
                material=material)
    return mesh


def _map_args(path, lineno, key, args):
    """``(file name, Texture options, bump scale)`` of a map statement with its options."""
    options, bump_scale, i = {}, None, 0
    while i < len(args) and args[i].startswith("-") and args[i] in MAP_OPTIONS:
        opt, n = args[i], MAP_OPTIONS[args[i]]
        values = args[i + 1:i + 1 + n]
        if opt in ("-o", "-s", "-t"):        # 1 to 3 numbers
            values = []
            j = i + 1
            while j < len(args) and len(values) < 3:
                try:
                    values.append(float(args[j]))
                except ValueError:
                    break
                j += 1
            if not values:
                raise LoadError(path, f"{key} option {opt} needs numbers", lineno)
            if opt == "-o":
                options["offset"] = (values[0], values[1] if len(values) > 1 else 0.0)
            elif opt == "-s":
                options["scale"] = (values[0], values[1] if len(values) > 1 else 1.0)
            i = j
            continue
        if len(values) < n:
            raise LoadError(path, f"{key} option {opt} needs {n} value(s)", lineno)
        if opt == "-clamp" and values[0] == "on":
            options["wrap"] = "clamp_to_edge"
        elif opt == "-bm":
            try:
                bump_scale = float(values[0])
            except ValueError:
                raise LoadError(path, f"{key} -bm needs a number, got {values[0]!r}", lineno) from None
        i += 1 + n
    if i >= len(args):
        raise LoadError(path, f"{key} needs a file name", lineno)
    return " ".join(args[i:]), options, bump_scale


def load_mtl(path, allow=()):
    """The materials of an MTL file: ``{name: Material}``. See the module's table.

    Textures are read from the MTL's folder and the folders in ``allow``."""
    from ..scene import Material
    path = os.fspath(path)
    out, mat, illum = {}, None, {}
    for lineno, key, args in _lines(path):
        if key == "newmtl":
            if not args:
                raise LoadError(path, "'newmtl' needs a name", lineno)
            mat = Material(name=" ".join(args))
            out[mat.name] = mat
            continue
        if mat is None:
            raise LoadError(path, f"{key!r} before any 'newmtl'", lineno)
        if key in MTL_COLORS:
            if args and args[0] in ("spectral", "xyz"):
                warn(path, f"{key} {args[0]} colours are not supported; keeping the default", lineno)
                continue
            vals = _floats(path, lineno, args, 1, 3, key)
            rgb = vals * 3 if len(vals) == 1 else vals
            if len(rgb) != 3:
                raise LoadError(path, f"'{key}' needs 1 or 3 numbers, got {len(vals)}", lineno)
            mat.update(**{MTL_COLORS[key]: np.clip(rgb, 0.0, None)})
        elif key == "Ns":
            mat.shininess = float(np.clip(_floats(path, lineno, args, 1, 1, key)[0], 0.0, 128.0))
        elif key in ("d", "Tr"):
            vals = [a for a in args if a != "-halo"]
            value = _floats(path, lineno, vals, 1, 1, key)[0]
            alpha = float(np.clip(value if key == "d" else 1.0 - value, 0.0, 1.0))
            mat.alpha = alpha
            mat.alpha_mode = "blend" if alpha < 1.0 or mat.alpha_texture is not None else "opaque"
        elif key == "illum":
            try:
                illum[mat.name] = int(args[0])
            except (IndexError, ValueError):
                raise LoadError(path, f"'illum' needs an integer model number, got {' '.join(args)!r}", lineno) from None
        elif key in MTL_MAPS:
            name, options, bump_scale = _map_args(path, lineno, key, args)
            slot = MTL_MAPS[key]
            tex = load_texture(path, name, lineno, allowed=allow, **options)
            setattr(mat, slot, tex)
            if slot == "alpha_texture" and tex is not None:
                mat.alpha_mode = "blend"
            if bump_scale is not None:
                mat.bump_scale = bump_scale
        elif key in MTL_IGNORED:
            continue
        else:
            raise LoadError(path, f"unknown material key {key!r} in material {mat.name!r}", lineno)
    for name, model in illum.items():
        m = out[name]
        if model == 0:
            m.lit = False
        elif model == 1:
            m.specular = np.array([0.0, 0.0, 0.0, 1.0])
    return out
