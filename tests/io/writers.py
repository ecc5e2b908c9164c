"""Small writers for the model formats, independent of the readers under test: the tests
make their own files, so a reader is checked against data it did not produce."""
import base64
import io
import json
import struct

import numpy as np


def png_bytes(img):
    from PIL import Image
    buf = io.BytesIO()
    Image.fromarray(np.asarray(img, np.uint8)).save(buf, format="PNG")
    return buf.getvalue()


def write_obj(path, positions, faces, texcoords=None, normals=None, mtl=None, mtl_name="m", extra_lines=()):
    """One-group OBJ; ``faces`` (F, 3) 0-based indices shared by v, vt and vn; ``mtl`` a dict
    of MTL lines (key -> value string) written to ``<stem>.mtl``."""
    lines = []
    if mtl is not None:
        mtl_file = path.with_suffix(".mtl")
        body = [f"newmtl {mtl_name}"] + [f"{k} {v}" for k, v in mtl.items()]
        mtl_file.write_text("# test material\n" + "\n".join(body) + "\n")
        lines += [f"mtllib {mtl_file.name}", f"usemtl {mtl_name}"]
    lines += [f"v {float(x)!r} {float(y)!r} {float(z)!r}" for x, y, z in positions]
    if texcoords is not None:
        lines += [f"vt {float(s)!r} {float(t)!r}" for s, t in texcoords]
    if normals is not None:
        lines += [f"vn {float(x)!r} {float(y)!r} {float(z)!r}" for x, y, z in normals]
    for f in np.asarray(faces) + 1:
        if texcoords is not None and normals is not None:
            lines.append("f " + " ".join(f"{i}/{i}/{i}" for i in f))
        elif normals is not None:
            lines.append("f " + " ".join(f"{i}//{i}" for i in f))
        elif texcoords is not None:
            lines.append("f " + " ".join(f"{i}/{i}" for i in f))
        else:
            lines.append("f " + " ".join(str(i) for i in f))
    lines += list(extra_lines)
    path.write_text("# test model\n" + "\n".join(lines) + "\n")


class Gltf:
    """A glTF document being written: ``accessor(array)`` packs data into one buffer."""

    def __init__(self):
        self.doc = {"asset": {"version": "2.0", "generator": "softgl tests"}, "buffers": [], "bufferViews": [],
                    "accessors": []}
        self.blob = bytearray()

    def view(self, data, target=None):
        while len(self.blob) % 4:
            self.blob.append(0)
        view = {"buffer": 0, "byteOffset": len(self.blob), "byteLength": len(data)}
        if target:
            view["target"] = target
        self.blob += data
        self.doc["bufferViews"].append(view)
        return len(self.doc["bufferViews"]) - 1

    def accessor(self, array, kind, component=5126, indices=False):
        a = np.ascontiguousarray(array, {5126: np.float32, 5125: np.uint32, 5123: np.uint16, 5121: np.uint8}[component])
        view = self.view(a.tobytes(), 34963 if indices else 34962)
        acc = {"bufferView": view, "componentType": component, "count": len(a), "type": kind}
        if kind == "VEC3" and not indices:
            acc["min"], acc["max"] = a.min(0).tolist(), a.max(0).tolist()
        self.doc["accessors"].append(acc)
        return len(self.doc["accessors"]) - 1

    def add(self, collection, item):
        self.doc.setdefault(collection, []).append(item)
        return len(self.doc[collection]) - 1

    def image(self, img, embed=True, uri=None):
        if embed:
            return self.add("images", {"bufferView": self.view(png_bytes(img)), "mimeType": "image/png"})
        return self.add("images", {"uri": uri})

    def write_gltf(self, path, bin_name=None):
        doc = json.loads(json.dumps(self.doc))
        if bin_name:
            (path.parent / bin_name).write_bytes(bytes(self.blob))
            doc["buffers"] = [{"uri": bin_name, "byteLength": len(self.blob)}]
        else:
            doc["buffers"] = [{"uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(self.blob)).decode(),
                               "byteLength": len(self.blob)}]
        path.write_text(json.dumps(doc, indent=1))

    def write_glb(self, path):
        doc = json.loads(json.dumps(self.doc))
        doc["buffers"] = [{"byteLength": len(self.blob)}]
        js = json.dumps(doc).encode()
        js += b" " * (-len(js) % 4)
        blob = bytes(self.blob) + b"\0" * (-len(self.blob) % 4)
        total = 12 + 8 + len(js) + 8 + len(blob)
        path.write_bytes(struct.pack("<4sII", b"glTF", 2, total) + struct.pack("<I4s", len(js), b"JSON") + js
                         + struct.pack("<I4s", len(blob), b"BIN\0") + blob)


def write_ply_ascii(path, positions, faces, colors=None, normals=None):
    n = len(positions)
    head = ["ply", "format ascii 1.0", f"element vertex {n}", "property float x", "property float y",
            "property float z"]
    if normals is not None:
        head += ["property float nx", "property float ny", "property float nz"]
    if colors is not None:
        head += ["property uchar red", "property uchar green", "property uchar blue"]
    head += [f"element face {len(faces)}", "property list uchar int vertex_indices", "end_header"]
    rows = []
    for i in range(n):
        row = [repr(float(v)) for v in positions[i]]
        if normals is not None:
            row += [repr(float(v)) for v in normals[i]]
        if colors is not None:
            row += [str(int(v)) for v in colors[i]]
        rows.append(" ".join(row))
    rows += [f"{len(f)} " + " ".join(str(int(i)) for i in f) for f in faces]
    path.write_text("\n".join(head + rows) + "\n")


def write_stl_binary(path, triangles):
    t = np.asarray(triangles, np.float32)
    n = np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0])
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    out = bytearray(b"softgl test".ljust(80, b" ") + struct.pack("<I", len(t)))
    for k in range(len(t)):
        out += struct.pack("<12fH", *n[k], *t[k].ravel(), 0)
    path.write_bytes(bytes(out))


def write_stl_ascii(path, triangles):
    lines = ["solid test"]
    for tri in np.asarray(triangles, np.float64):
        n = np.cross(tri[1] - tri[0], tri[2] - tri[0])
        n /= np.linalg.norm(n)
        lines += [f"facet normal {float(n[0])!r} {float(n[1])!r} {float(n[2])!r}", "outer loop"]
        lines += [f"vertex {float(x)!r} {float(y)!r} {float(z)!r}" for x, y, z in tri]
        lines += ["endloop", "endfacet"]
    lines.append("endsolid test")
    path.write_text("\n".join(lines) + "\n")
