"""Occlusion queries (GL 1.5 section 4.1.7, ARB_occlusion_query, and GL 3.3's
GL_ANY_SAMPLES_PASSED that Mesa offers alongside).

Between glBeginQuery and glEndQuery the fragment stage counts the fragments that pass
the depth and stencil tests (:func:`softgl.core.fragment.process_fragment`, one sample
per pixel: softgl has no multisampling). Draws are finished when a GL call returns, so a
result is always available. Errors are Mesa's: a name becomes a query when first begun
(any unused name may be, in the compatibility profile), one occlusion query is active at
a time, and a query never begun or still active has no result (GL_INVALID_OPERATION).
glBeginQuery and glEndQuery are compiled into display lists, as Mesa compiles them.
"""
import numpy as np

from . import _enums as E
from .dispatch import glfunc, invalid_enum, invalid_operation, invalid_value
from .queries import STRINGS

TARGETS = (E.GL_SAMPLES_PASSED, E.GL_ANY_SAMPLES_PASSED)
COUNTER_BITS = 64    # as Mesa llvmpipe reports for GL_QUERY_COUNTER_BITS
# advertised, so that extension checks (glInitXxxARB, GL_EXTENSIONS) find it
STRINGS[E.GL_EXTENSIONS] += b" GL_ARB_occlusion_query"


class Query:
    """One query object: the target it was begun with and its sample count."""

    def __init__(self, name, target):
        self.name, self.target = name, target
        self.samples = 0

    def result(self):
        return int(self.samples > 0) if self.target == E.GL_ANY_SAMPLES_PASSED else self.samples


@glfunc(listable=False)
def glGenQueries(c, n):
    """``n`` unused query names: one int for n = 1, else a uint32 array (as PyOpenGL)."""
    if int(n) < 0:
        return invalid_value(c)
    names, k = [], 1
    while len(names) < int(n):
        if k not in c.query_names and k not in c.queries:
            names.append(k)
            c.query_names.add(k)
        k += 1
    return names[0] if len(names) == 1 else np.array(names, np.uint32)


@glfunc(listable=False)
def glDeleteQueries(c, n, ids=None):
    """Delete queries; an active one ends first, as in Mesa. ``glDeleteQueries(ids)`` works too."""
    if ids is None:
        ids, n = n, None
    elif int(n) < 0:
        return invalid_value(c)
    names = [int(v) for v in np.asarray(ids).reshape(-1)]
    for name in names if n is None else names[:int(n)]:
        q = c.queries.pop(name, None)
        c.query_names.discard(name)
        if q is not None and q is c.active_query:
            c.active_query = None


@glfunc(listable=False)
def glIsQuery(c, id):
    """True once ``id`` has been begun as a query (GL 1.5: generated names are not queries yet)."""
    return int(id) in c.queries


@glfunc()
def glBeginQuery(c, target, id):
    if target not in TARGETS:
        return invalid_enum(c)
    name = int(id)
    q = c.queries.get(name)
    if name == 0 or c.active_query is not None or (q is not None and q.target != target):
        return invalid_operation(c)
    if q is None:
        q = c.queries[name] = Query(name, target)
        c.query_names.add(name)
    q.samples = 0
    c.active_query = q


@glfunc()
def glEndQuery(c, target):
    if target not in TARGETS:
        return invalid_enum(c)
    if c.active_query is None or c.active_query.target != target:
        return invalid_operation(c)
    c.active_query = None


@glfunc(listable=False)
def glGetQueryiv(c, target, pname):
    if target not in TARGETS:
        return invalid_enum(c)
    if pname == E.GL_CURRENT_QUERY:
        q = c.active_query
        return q.name if q is not None and q.target == target else 0
    if pname == E.GL_QUERY_COUNTER_BITS:
        return COUNTER_BITS
    return invalid_enum(c)


def _query_object(c, id, pname):
    q = c.queries.get(int(id))
    if q is None or q is c.active_query:
        return invalid_operation(c)
    if pname == E.GL_QUERY_RESULT:
        return q.result()
    if pname == E.GL_QUERY_RESULT_AVAILABLE:
        return 1
    return invalid_enum(c)


@glfunc(listable=False)
def glGetQueryObjectiv(c, id, pname):
    """GL_QUERY_RESULT (the count, clamped to 2**31 - 1) or GL_QUERY_RESULT_AVAILABLE (always 1)."""
    v = _query_object(c, id, pname)
    return None if v is None else np.int32(min(v, 2 ** 31 - 1))


@glfunc(listable=False)
def glGetQueryObjectuiv(c, id, pname):
    """GL_QUERY_RESULT (the count, clamped to 2**32 - 1) or GL_QUERY_RESULT_AVAILABLE (always 1)."""
    v = _query_object(c, id, pname)
    return None if v is None else np.uint32(min(v, 2 ** 32 - 1))


glGenQueriesARB, glDeleteQueriesARB, glIsQueryARB = glGenQueries, glDeleteQueries, glIsQuery
glBeginQueryARB, glEndQueryARB, glGetQueryivARB = glBeginQuery, glEndQuery, glGetQueryiv
glGetQueryObjectivARB, glGetQueryObjectuivARB = glGetQueryObjectiv, glGetQueryObjectuiv

__all__ = [n for n in dir() if n.startswith("gl")]
