"""Shapes (GLU quadrics, GLUT solids) drawn through the facade: a list of
:class:`softgl.shapes.primitive.Primitive` becomes draw calls with the current state."""
import numpy as np

from ..core.assembly import assemble, kind_of
from ..core.pipeline import DrawCall, PIPELINE_SPLIT_MODES
from . import _enums as E
from . import dispatch
from .context import CURRENT, MAX_TEXTURE_UNITS, current
from .dispatch import invalid_operation
from .immediate import DEFAULT_SECONDARY, _optional_rows

_CUR = CURRENT


def draw_primitives(primitives, immediate=False):
    """Draw a list of :class:`softgl.shapes.primitive.Primitive` with the current state, as
    the library that made them would through GL: one draw per primitive, each vertex
    without a normal or texture coordinate of its own taking the current one.

    ``immediate`` True: they stand for glBegin/glEnd calls (GLU), so afterwards the current
    normal and texture coordinate are the last ones sent, as they would be. Recorded into
    a display list being compiled, like any other draw.
    """
    c = _CUR.ctx or current()
    if dispatch.record(c, draw_primitives, (primitives, immediate)):
        return
    if c.prim_mode is not None:
        return invalid_operation(c)
    _draw_primitives(c, primitives, immediate)


def _draw_primitives(c, primitives, immediate):
    color = np.array([c.color], np.float64)
    others = [np.array([c.texcoord[u]], np.float64) for u in range(1, MAX_TEXTURE_UNITS)]
    extra = (_optional_rows(None, c.secondary_color, DEFAULT_SECONDARY), _optional_rows(None, (c.fog_coord,), (0.0,)))
    queue = E.GL_COLOR_MATERIAL not in c.enabled
    if not queue and c.pending:
        c.flush()
    v1_v3 = c.geometry_state().quads_v1_v3     # as merge_draws assembles queued draws
    for run in _shared_vertex_runs(primitives, c.render_mode == E.GL_RENDER):
        prim = run[-1]
        nrm = _with_current(prim.normals, c.normal)
        tex = prim.texcoords
        if tex is None:
            tex = np.array([c.texcoord[0]], np.float64)
        else:
            tex = _with_current(np.concatenate([tex, np.zeros((len(tex), 1), tex.dtype),
                                                np.ones((len(tex), 1), tex.dtype)], 1), c.texcoord[0])
        pos = np.ones((len(prim.positions), 4), np.float64)     # (x, y, z, 1), as glVertex3f gives
        pos[:, :3] = prim.positions
        call = DrawCall(mode=prim.mode, positions=pos, normals=nrm, colors=color,
                        material_index=np.zeros(len(prim.positions), np.int32), elements=prim.elements,
                        texcoords=[tex] + others, secondary_colors=extra[0], fog_coords=extra[1],
                        assembled=_assembled(run, v1_v3), assembled_v1_v3=None if v1_v3 or not any(
                            p.mode in PIPELINE_SPLIT_MODES for p in run) else _assembled(run, True))
        if queue and prim.elements is None:
            c.queue(call)
        else:
            if c.pending:
                c.flush()
            c.submit(call)
        if immediate:
            if prim.normals is not None and not np.isnan(prim.normals[-1, 0]):
                c.normal = tuple(float(v) for v in prim.normals[-1])
            if prim.texcoords is not None and not np.isnan(prim.texcoords[-1, 0]):
                c.texcoord[0] = tuple(float(v) for v in tex[-1])


def _shared_vertex_runs(primitives, merge):
    """The primitives in runs that one draw call can carry: with ``merge``, consecutive indexed
    primitives over the same vertex arrays (a GLUT sphere's stacks: one strip each over one
    array) whose modes draw one kind, so that the arrays go through the vertex stage once
    and the pipeline runs once, not once per stack; else one primitive a run."""
    run = []
    for prim in primitives:
        if run and not (merge and prim.elements is not None and run[0].elements is not None
                        and prim.positions is run[0].positions and prim.normals is run[0].normals
                        and prim.texcoords is run[0].texcoords and kind_of(prim.mode) == kind_of(run[0].mode)):
            yield run
            run = []
        run.append(prim)
    if run:
        yield run


_ASSEMBLED = {}          # (id of a run's first primitive, quads_v1_v3) -> (the run, its primitives)
_MAX_ASSEMBLED = 256


def _assembled(run, quads_v1_v3):
    """A run's primitives, assembled and end to end (:func:`softgl.core.assembly.assemble`);
    None for a run of one, which the pipeline assembles itself. Remembered for the same run
    of primitive objects (softgl.glut keeps its shapes', which come back every frame); the
    pipeline only reads the arrays."""
    if len(run) == 1:
        return None
    key = (id(run[0]), quads_v1_v3)
    hit = _ASSEMBLED.get(key)
    if hit is not None and len(hit[0]) == len(run) and all(a is b for a, b in zip(hit[0], run)):
        return hit[1]
    parts = [assemble(p.mode, p.elements, quads_v1_v3) for p in run]
    result = tuple(np.concatenate([part[k] for part in parts]) for k in range(3))
    if len(_ASSEMBLED) >= _MAX_ASSEMBLED:
        _ASSEMBLED.clear()
    _ASSEMBLED[key] = (tuple(run), result)     # the run is kept alive with it: its ids stay its own
    return result


def _with_current(rows, value):
    """Per-vertex rows, float64, NaN rows (no value sent yet) replaced by the current ``value``;
    None gives the current value alone."""
    if rows is None:
        return np.array([value], np.float64)
    out = np.asarray(rows, np.float64)
    missing = np.isnan(out[:, 0])
    if missing.any():
        out = out.copy()
        out[missing] = value
    return out
