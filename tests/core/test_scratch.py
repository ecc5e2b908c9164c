"""The pipeline's per-draw work arrays (softgl.core.scratch)."""
import numpy as np

from softgl.core import scratch


def test_with_rows_extends_a_buffer_in_place_and_keeps_its_rows():
    scratch.release()
    a = scratch.array("t_var", (1000, 3))
    a[:] = np.arange(3000).reshape(1000, 3)
    grown = scratch.with_rows(a, 10)                 # no room yet: a larger buffer, kept for later draws
    assert grown.shape == (1010, 3) and np.array_equal(grown[:1000], a)
    grown[1000:] = -1.0
    b = scratch.array("t_var", (1000, 3))            # the next draw gets the grown buffer
    assert b.__array_interface__["data"][0] == grown.__array_interface__["data"][0]
    b[:] = 7.0
    again = scratch.with_rows(b, 10)                 # room now: the same memory, nothing copied
    assert again.__array_interface__["data"][0] == b.__array_interface__["data"][0]
    assert again.shape == (1010, 3) and (again[:1000] == 7.0).all()


def test_with_rows_copies_an_array_of_the_callers_own():
    scratch.release()
    mine = np.ones((5, 4), np.float32)
    out = scratch.with_rows(mine, 2)
    assert out.shape == (7, 4) and out.dtype == np.float32 and (out[:5] == 1.0).all()
    out[5:] = 2.0
    assert (mine == 1.0).all() and mine.shape == (5, 4)   # the caller's array is left as it was


def test_with_rows_of_a_view_past_the_start_copies():
    scratch.release()
    a = scratch.array("t_rows", (100, 2))
    a[:] = 3.0
    tail = a[10:]
    out = scratch.with_rows(tail, 5)
    assert out.shape == (95, 2) and (out[:90] == 3.0).all()
    assert out.__array_interface__["data"][0] != a.__array_interface__["data"][0]


def test_room_lets_the_first_draw_append_without_a_copy():
    scratch.release()
    a = scratch.array("t_room", (1000, 5), room=250)
    a[:] = 1.0
    out = scratch.with_rows(a, 250)                  # within the room: the same memory
    assert out.__array_interface__["data"][0] == a.__array_interface__["data"][0]
    assert out.shape == (1250, 5) and (out[:1000] == 1.0).all()
    past = scratch.with_rows(a, 251)                 # past it: a larger buffer
    assert past.__array_interface__["data"][0] != a.__array_interface__["data"][0]
    assert (past[:1000] == 1.0).all()


def test_a_first_draw_appends_clipped_vertices_without_growing_its_buffers():
    from softgl import gl
    gl.create_context(64, 64)
    scratch.release()
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-1, 1, -1, 1, 1, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glBegin(gl.GL_TRIANGLES)                      # crosses the near plane: clipping makes vertices
    for x, y, z in ((-1, -1, -0.5), (1, -1, -5), (0, 1, -5)):
        gl.glVertex3f(x, y, z)
    gl.glEnd()
    gl.glFinish()
    pool = scratch._local.pool
    assert pool["clip_var"].size > 0                 # the draw did clip
    # the vertex stage's buffer, 3 rows and its room, not one regrown to the rows used
    assert pool["p_clip"].size == 4 * (3 + 64)
