"""Framebuffer objects: drawing into textures and renderbuffers (GL 3.0 section 4.4,
ARB_framebuffer_object; the EXT_framebuffer_object names are the same calls).

A framebuffer object gathers attachments: a level of a 2D texture (or a cube-map face) or a
renderbuffer at GL_COLOR_ATTACHMENT0..7, GL_DEPTH_ATTACHMENT, GL_STENCIL_ATTACHMENT or
GL_DEPTH_STENCIL_ATTACHMENT. Bound to GL_DRAW_FRAMEBUFFER (or GL_FRAMEBUFFER, both
bindings), it takes the place of the window's buffers for every draw, clear and pixel
write; bound to GL_READ_FRAMEBUFFER, glReadPixels and glCopyTexImage read from it.

**No copies.** The pipeline draws into a :class:`softgl.core.framebuffer.Framebuffer`'s
planes. A bound framebuffer object is one whose planes *are* the attached images: the
texture level's ``(h, w, 4) uint8`` array, the renderbuffer's depth or stencil array. So
a draw writes the texture directly; when the object is unbound its textures are marked
changed, so that the next draw sampling them packs the new texels. An attachment with no
image of its kind (no depth attachment, say) is a plane of the object's own that nothing
reads: the depth or stencil test is then off, as GL says for a missing buffer.

**Completeness** is checked as Mesa checks it with ARB_framebuffer_object (the draw and read
buffers are not checked, as with ARB_ES2_compatibility): no attachment is
GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT, an attachment without an image or of the
wrong kind (a colour renderbuffer at the depth point, a missing level) is
GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT. Two restrictions of softgl's are
GL_FRAMEBUFFER_UNSUPPORTED, which GL allows an implementation: attachments of different
sizes (Mesa draws into their common rectangle), and colour textures of base format other
than RGB and RGBA (Mesa also draws into GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA and
GL_INTENSITY textures). Drawing, clearing or reading with an incomplete framebuffer sets
GL_INVALID_FRAMEBUFFER_OPERATION and does nothing.

**Orientation.** llvmpipe rasterizes in the order of a buffer's rows in memory: its
window (OSMesa's buffer) top row first, a framebuffer object bottom row first, as GL
numbers texture rows. Which pixel an edge covers and a depth's last bits depend on it.
softgl's pipeline draws as llvmpipe draws the window; to draw into an object as llvmpipe
does, a draw sees the object upside down: its planes held top row first (one copy, made
before the first draw after anything else touched them, copied back when anything else
does, :meth:`FramebufferObject.upright`), with the viewport, the projection's y, the
winding, the scissor rectangle, the polygon stipple and the point-sprite origin mirrored
to match (:func:`as_drawn`). The pipeline then computes what llvmpipe computes, row for row.

A depth texture at GL_DEPTH_ATTACHMENT (a shadow map) is drawn into as a float plane of the
object's, made from its texels when the object is bound and stored back into them when it
is unbound (its texels hold 24-bit depths; see :mod:`softgl.core.texture`).

Levels of 1D textures and slices of 3D textures attach too (glFramebufferTexture1D,
glFramebufferTexture3D, glFramebufferTextureLayer).

Several draw buffers (glDrawBuffers) are several colour attachments drawn at once, each
turned upside down for a draw as the first is (:mod:`softgl.gl.draw_buffers`).

Not yet: multisample renderbuffers (GL_MAX_SAMPLES is 0), stencil textures, and the
precision of a 16-bit depth renderbuffer (it keeps 24 bits, as the window's buffer).
"""
import numpy as np

from ..core import texture as T
from ..core.framebuffer import Framebuffer
from . import _enums as E
from .dispatch import glfunc, invalid_enum, invalid_operation, invalid_value
from .queries import EXTRA_STATE
from .textures.images import CUBE_FACES, MAX_TEXTURE_SIZE

MAX_COLOR_ATTACHMENTS = 8
MAX_RENDERBUFFER_SIZE = MAX_TEXTURE_SIZE
MAX_SAMPLES = 0             # no multisample renderbuffers
COLOR_ATTACHMENTS = tuple(E.GL_COLOR_ATTACHMENT0 + k for k in range(MAX_COLOR_ATTACHMENTS))
ATTACHMENTS = COLOR_ATTACHMENTS + (E.GL_DEPTH_ATTACHMENT, E.GL_STENCIL_ATTACHMENT)
DRAW_TARGETS = (E.GL_FRAMEBUFFER, E.GL_DRAW_FRAMEBUFFER)
TARGETS = DRAW_TARGETS + (E.GL_READ_FRAMEBUFFER,)

# Renderbuffer internal formats -> (kind, bits): what the image holds
COLOR, DEPTH, STENCIL, DEPTH_STENCIL = "color", "depth", "stencil", "depth_stencil"
_RB_COLOR = (E.GL_RGBA, E.GL_RGBA8, E.GL_RGBA4, E.GL_RGB5_A1, E.GL_RGBA2, E.GL_RGB10_A2, E.GL_RGBA12,
             E.GL_RGBA16, E.GL_RGB, E.GL_RGB8, E.GL_R3_G3_B2, E.GL_RGB4, E.GL_RGB5, E.GL_RGB10, E.GL_RGB12,
             E.GL_RGB16)
RENDERBUFFER_FORMATS = {
    **{f: COLOR for f in _RB_COLOR},
    E.GL_DEPTH_COMPONENT: DEPTH, E.GL_DEPTH_COMPONENT16: DEPTH, E.GL_DEPTH_COMPONENT24: DEPTH,
    E.GL_DEPTH_COMPONENT32: DEPTH,
    E.GL_STENCIL_INDEX: STENCIL, E.GL_STENCIL_INDEX1: STENCIL, E.GL_STENCIL_INDEX4: STENCIL,
    E.GL_STENCIL_INDEX8: STENCIL, E.GL_STENCIL_INDEX16: STENCIL,
    E.GL_DEPTH_STENCIL: DEPTH_STENCIL, E.GL_DEPTH24_STENCIL8: DEPTH_STENCIL,
}
_RGB_ONLY = {E.GL_RGB, E.GL_RGB8, E.GL_R3_G3_B2, E.GL_RGB4, E.GL_RGB5, E.GL_RGB10, E.GL_RGB12, E.GL_RGB16}


class Renderbuffer:
    """A renderbuffer's image: ``color (h, w, 4) uint8`` or ``depth (h, w) float32`` and/or
    ``stencil (h, w) uint8``, as the internal format says (no image before glRenderbufferStorage)."""

    def __init__(self):
        self.internal_format = E.GL_RGBA
        self.width = self.height = 0
        self.color = self.depth = self.stencil = None

    @property
    def kind(self):
        return RENDERBUFFER_FORMATS[self.internal_format]

    def allocate(self, internal_format, width, height):
        self.internal_format, self.width, self.height = internal_format, width, height
        kind = self.kind
        self.color = np.zeros((height, width, 4), np.uint8) if kind == COLOR else None
        if kind == COLOR and internal_format in _RGB_ONLY:
            self.color[..., 3] = 255
        self.depth = np.zeros((height, width), np.float32) if kind in (DEPTH, DEPTH_STENCIL) else None
        self.stencil = np.zeros((height, width), np.uint8) if kind in (STENCIL, DEPTH_STENCIL) else None


class Attachment:
    """What one attachment point holds: a texture's level (and cube face) or a renderbuffer."""

    def __init__(self, texture=None, texture_name=0, level=0, face=0, renderbuffer=None, renderbuffer_name=0,
                 layer=None):
        self.texture, self.texture_name, self.level, self.face = texture, texture_name, level, face
        self.renderbuffer, self.renderbuffer_name = renderbuffer, renderbuffer_name
        self.layer = layer          # a 3D texture's slice (its level is (d, h, w, 4))

    def color_image(self):
        """The ``(h, w, 4) uint8`` image drawn into at a colour point, else None (a 3D
        texture's slice is a view of its volume, drawn into in place)."""
        if self.renderbuffer is not None:
            return self.renderbuffer.color
        img = self.texture.level(self.level, self.face)
        if img is None or self.layer is None:
            return img
        return img[self.layer] if 0 <= self.layer < img.shape[0] else None

    def size(self):
        if self.renderbuffer is not None:
            rb = self.renderbuffer
            return (rb.height, rb.width) if rb.width and rb.height else None
        img = self.color_image()
        return None if img is None else img.shape[:2]

    def has_alpha(self):
        if self.renderbuffer is not None:
            return self.renderbuffer.internal_format not in _RGB_ONLY
        return self.texture.base_format(self.level, self.face) != T.BASE_RGB


class FramebufferObject:
    """Attachments, the draw and read buffers, and (while complete) the Framebuffer whose
    planes are the attached images."""

    def __init__(self):
        self.attachments = {}
        self.draw_buffer = self.read_buffer = E.GL_COLOR_ATTACHMENT0
        self.more_draw_buffers = ()  # glDrawBuffers' points after the first
        self.more_colors = []       # their images as drawn (None where nothing is attached)
        self.planes = None          # (Framebuffer, has depth, has stencil, images) when complete
        self._spare = {}            # planes of the object's own where nothing is attached
        self._upright = None        # while drawn upside down: the planes' own arrays
        self._flipped = {}          # the upside-down copies
        self._depth_texture = None  # (level, plane): a depth texture's texels and the plane drawn

    def status(self):
        """GL's completeness status of the attachments as they are now."""
        if not self.attachments:
            return E.GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT
        sizes = set()
        for point, a in self.attachments.items():
            size = a.size()
            if size is None or 0 in size:
                return E.GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT
            if a.renderbuffer is not None:
                kind = a.renderbuffer.kind
                fits = {E.GL_DEPTH_ATTACHMENT: kind in (DEPTH, DEPTH_STENCIL),
                        E.GL_STENCIL_ATTACHMENT: kind in (STENCIL, DEPTH_STENCIL)}.get(point, kind == COLOR)
            else:
                base = a.texture.base_format(a.level, a.face)
                if point == E.GL_DEPTH_ATTACHMENT:
                    fits = base == T.BASE_DEPTH
                elif point == E.GL_STENCIL_ATTACHMENT:
                    fits = False                     # no stencil textures
                else:
                    fits = base != T.BASE_DEPTH
                    if fits and base not in (T.BASE_RGB, T.BASE_RGBA):
                        return E.GL_FRAMEBUFFER_UNSUPPORTED
            if not fits:
                return E.GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT
            sizes.add(tuple(size))
        if len(sizes) > 1:
            return E.GL_FRAMEBUFFER_UNSUPPORTED
        return E.GL_FRAMEBUFFER_COMPLETE

    def images(self):
        """``[(point, array, ...)]``: the arrays the attachments hold now, to tell when one was
        attached, detached or specified again."""
        out = []
        for point, a in self.attachments.items():
            if a.renderbuffer is not None:
                out.append((point, a, a.renderbuffer.color, a.renderbuffer.depth, a.renderbuffer.stencil))
            else:
                out.append((point, a, a.texture.level(a.level, a.face)))
        return out

    def changed(self):
        """Whether the attachments or their images differ from those the planes were made of."""
        if self.planes is None:
            return True
        now, then = self.images(), self.planes[3]
        return len(now) != len(then) or any(x[0] != y[0] or len(x) != len(y) or
                                            any(u is not v for u, v in zip(x[1:], y[1:]))
                                            for x, y in zip(now, then))

    def build(self):
        """The Framebuffer drawn into, or None when the object is not complete."""
        if self.status() != E.GL_FRAMEBUFFER_COMPLETE:
            self.planes = None
            return None
        h, w = next(iter(self.attachments.values())).size()
        fb = Framebuffer.__new__(Framebuffer)
        fb.width, fb.height = w, h
        color_point = self.attachments.get(self.draw_buffer)
        # the draw buffer's image; GL_NONE or a point with nothing attached draws into a plane
        # nothing reads
        fb.color = self._own(color_point.color_image()) if color_point is not None else self._spare_plane("color", h, w)
        points = [self.attachments.get(name) for name in self.more_draw_buffers]
        self.more_colors = [self._own(p.color_image()) if p is not None else None for p in points]
        fb.has_alpha = color_point.has_alpha() if color_point is not None else True
        depth = self.attachments.get(E.GL_DEPTH_ATTACHMENT)
        stencil = self.attachments.get(E.GL_STENCIL_ATTACHMENT)
        if depth is None:
            fb.depth = self._spare_plane("depth", h, w)
        elif depth.renderbuffer is not None:
            fb.depth = depth.renderbuffer.depth
        else:                       # a depth texture: its depths drawn into a plane, stored back
            level = depth.texture.level(depth.level, depth.face)
            fb.depth = T.texel_depths(level)
            self._depth_texture = (level, fb.depth)
        fb.stencil = stencil.renderbuffer.stencil if stencil is not None else self._spare_plane("stencil", h, w)
        self.planes = (fb, depth is not None, stencil is not None, self.images())
        return fb

    def _own(self, image):
        """A texture level drawn into must be the texture's own writable array."""
        for a in self.attachments.values():
            if a.texture is not None and a.texture.level(a.level, a.face) is image and not (
                    image.flags.owndata and image.flags.writeable and image.flags.c_contiguous):
                image = np.array(image)
                a.texture.set_level(a.level, image, a.texture.base_format(a.level, a.face), a.face)
        return image

    def _spare_plane(self, kind, h, w):
        plane = self._spare.get(kind)
        if plane is None or plane.shape[:2] != (h, w):
            shape, dtype = {"color": ((h, w, 4), np.uint8), "depth": ((h, w), np.float32),
                            "stencil": ((h, w), np.uint8)}[kind]
            plane = self._spare[kind] = np.zeros(shape, dtype)
        return plane

    def draw_planes(self):
        """``[(plane, output)]`` of :func:`softgl.gl.draw_buffers.draw_planes`: the images of
        the attachment points the draw buffers name, as drawn now."""
        fb = self.planes[0] if self.planes is not None else None
        if fb is None:
            return []
        out = [(fb.color, 0)] if self.draw_buffer in self.attachments else []
        return out + [(plane, k + 1) for k, plane in enumerate(self.more_colors) if plane is not None]

    def upside_down(self):
        """Hold the planes top row first, for a draw (see the module's notes)."""
        if self._upright is not None or self.planes is None:
            return
        fb, has_depth, has_stencil = self.planes[:3]
        self._upright = (fb.color, fb.depth, fb.stencil, *self.more_colors)
        # a plane nothing is attached to holds nothing anyone reads: it stays as it is
        kept = (self.draw_buffer in self.attachments, has_depth, has_stencil,
                *(plane is not None for plane in self.more_colors))
        kinds = ("color", "depth", "stencil", *((f"color{k + 1}" for k in range(len(self.more_colors)))))
        flipped = []
        for kind, plane, attached in zip(kinds, self._upright, kept):
            if attached:
                copy = self._flipped.get(kind)
                if copy is None or copy.shape != plane.shape:
                    copy = self._flipped[kind] = np.empty_like(plane)
                np.copyto(copy, plane[::-1])
                plane = copy
            flipped.append(plane)
        fb.color, fb.depth, fb.stencil = flipped[:3]
        self.more_colors = flipped[3:]

    def upright(self):
        """Put the planes back bottom row first, into the attached images."""
        if self._upright is None:
            return
        fb = self.planes[0]
        for plane, copy in zip(self._upright, (fb.color, fb.depth, fb.stencil, *self.more_colors)):
            if copy is not plane:
                np.copyto(plane, copy[::-1])
        fb.color, fb.depth, fb.stencil = self._upright[:3]
        self.more_colors = list(self._upright[3:])
        self._upright = None

    def store_depths(self):
        """Store the depths drawn into an attached depth texture's plane in its texels (the
        plane stays the one drawn into)."""
        if self._depth_texture is not None:
            level, plane = self._depth_texture
            if level.shape[:2] == plane.shape:
                level[...] = T.depth_texels(plane, of_plane=True)

    def settle(self):
        """What was drawn, into the attached images: the planes bottom row first, a depth
        texture's depths in its texels, and the textures marked changed, so that the next
        draw sampling them packs the drawn texels."""
        self.upright()
        self.store_depths()
        for a in self.attachments.values():
            if a.texture is not None:
                a.texture.touch()


# --- binding: the context draws into the bound object's planes ------------------------------

class _Window:
    """The window's framebuffer and buffer choices, kept while an object is bound."""

    def __init__(self, c):
        from .draw_buffers import color_buffers
        self.fb, self.buffers = c._fb, color_buffers(c)
        self.draw_buffer, self.read_buffer = c.draw_buffer, c.read_buffer
        self.more_draw_buffers = c.more_draw_buffers


def _state(c):
    """The context's framebuffer-object state, made on first use."""
    s = c.fbo
    if s is None:
        s = c.fbo = _State()
    return s


class _State:
    def __init__(self):
        self.objects = {}           # name -> FramebufferObject (None: generated, never bound)
        self.renderbuffers = {}     # name -> Renderbuffer (None likewise)
        self.next_name = self.next_rb_name = 1
        self.draw = self.read = 0   # bound names
        self.renderbuffer = 0
        self.window = None          # _Window while an object is bound for drawing
        self.installed = None       # the FramebufferObject whose planes the context draws into


def _uninstall(c, s):
    """Put the window's buffers back (and keep the object's buffer choices)."""
    fbo = s.installed
    if fbo is None:
        return
    fbo.settle()
    fbo.draw_buffer, fbo.read_buffer, fbo.more_draw_buffers = c.draw_buffer, c.read_buffer, c.more_draw_buffers
    w = s.window
    c._fb, c.color_buffers, c.draw_buffer, c.read_buffer = w.fb, w.buffers, w.draw_buffer, w.read_buffer
    c.more_draw_buffers = w.more_draw_buffers
    s.installed = s.window = None
    c.fbo_incomplete = False


def _install(c, s, fbo):
    """Draw into ``fbo``: its attached images become the context's planes."""
    from .draw_buffers import ColorBuffers
    if s.window is None:
        s.window = _Window(c)
    s.installed = fbo
    fb = fbo.build()
    c.fbo_incomplete = fb is None
    if fb is None:          # nothing is drawn (GL_INVALID_FRAMEBUFFER_OPERATION); a plane to point at
        fb = Framebuffer(1, 1)
    c._fb = fb
    buffers = ColorBuffers(fb)
    buffers.selected = fbo.draw_buffer
    c.color_buffers, c.draw_buffer, c.read_buffer = buffers, fbo.draw_buffer, fbo.read_buffer
    c.more_draw_buffers = fbo.more_draw_buffers


def refresh(c):
    """Rebuild the bound object's planes when its attachments' images changed (a texture
    level specified again, a renderbuffer's storage); called before each draw and pixel
    operation while an object is bound."""
    s = c.fbo
    fbo = None if s is None else s.installed
    if fbo is None:
        return
    if fbo.changed():
        _reinstall(c, s, fbo)


def _reinstall(c, s, fbo, which=None, mode=None):
    """Install ``fbo`` again (new images, or ``which`` buffer, "draw" or "read", now ``mode``:
    the draw buffers' names, the read buffer's), what was drawn settled into its images first."""
    fbo.settle()
    fbo.draw_buffer, fbo.read_buffer, fbo.more_draw_buffers = c.draw_buffer, c.read_buffer, c.more_draw_buffers
    if which == "draw":
        fbo.draw_buffer, fbo.more_draw_buffers = mode[0], tuple(mode[1:])
    elif which == "read":
        fbo.read_buffer = mode
    _install(c, s, fbo)


def upright(c):
    """Before anything but a draw touches the bound object's planes: bottom row first."""
    fbo = c.fbo.installed
    if fbo is not None:
        fbo.upright()


def sync_textures(c):
    """Before a texture call reads or replaces a texture's images while an object is bound:
    the attached textures hold what was drawn (a texture drawn into and then read with
    glGetTexImage or filtered with glGenerateMipmap before the object is unbound)."""
    fbo = c.fbo.installed if c.fbo is not None else None
    if fbo is not None:
        fbo.settle()


def as_drawn(c, geometry, raster):
    """The bound object's planes upside down, and the draw's state mirrored to match:
    ``(geometry, raster)`` for the pipeline (see the module's notes)."""
    fbo = c.fbo.installed
    fbo.upside_down()
    h = c._fb.height
    vx, vy, vw, vh = geometry.viewport
    geometry.viewport = (vx, h - vy - vh, vw, vh)
    proj = np.array(geometry.clip_from_eye, np.float64)
    proj[1] = -proj[1]              # negated exactly, in float64 and in Mesa's float32 alike
    geometry.clip_from_eye = proj
    geometry.front_ccw = not geometry.front_ccw
    if geometry.polygon_stipple is not None:
        rows = (h - 1 - np.arange(32)) % 32
        geometry.polygon_stipple = np.ascontiguousarray(geometry.polygon_stipple[rows])
    x0, y0, x1, y1 = raster.clip_rect
    raster.clip_rect = (x0, h - y1, x1, h - y0)
    on, replace, upper_left = raster.point_sprite
    raster.point_sprite = (on, replace, not upper_left)
    return geometry, raster


def has_plane(c, plane):
    """Whether the framebuffer drawn into has a ``plane`` ("depth" or "stencil") buffer (the
    window always has)."""
    s = c.fbo
    if s is None or s.installed is None:
        return True
    planes = s.installed.planes
    return planes is not None and planes[1 if plane == "depth" else 2]


def _names_of(args):
    """glDeleteFramebuffers(n, names) or (names): the names as ints (None for a negative n)."""
    names = args[-1]
    if isinstance(names, (int, np.integer)):
        names = [int(names)]
    else:
        names = [int(x) for x in np.asarray(names).reshape(-1)]
    if len(args) == 2 and int(args[0]) < 0:
        return None
    return names[:int(args[0])] if len(args) == 2 else names


def _gen(c, n, table, counter):
    n = int(n)
    if n < 0:
        invalid_value(c)
        return None
    s = _state(c)
    names = []
    while len(names) < n:
        name = getattr(s, counter)
        setattr(s, counter, name + 1)
        if name not in table:
            table[name] = None
            names.append(name)
    return np.uint32(names[0]) if n == 1 else np.array(names, np.uint32)


@glfunc(listable=False)
def glGenFramebuffers(c, n):
    """``n`` unused framebuffer names: one int for n = 1, else a uint32 array (as PyOpenGL)."""
    return _gen(c, n, _state(c).objects, "next_name")


@glfunc(listable=False)
def glGenRenderbuffers(c, n):
    return _gen(c, n, _state(c).renderbuffers, "next_rb_name")


@glfunc(listable=False)
def glIsFramebuffer(c, framebuffer):
    return _state(c).objects.get(int(framebuffer)) is not None


@glfunc(listable=False)
def glIsRenderbuffer(c, renderbuffer):
    return _state(c).renderbuffers.get(int(renderbuffer)) is not None


@glfunc(listable=False)
def glBindFramebuffer(c, target, framebuffer):
    """Draw into (GL_DRAW_FRAMEBUFFER), read from (GL_READ_FRAMEBUFFER) or both
    (GL_FRAMEBUFFER) the object ``framebuffer``; 0 is the window. An unused name makes an
    object, as the compatibility profile allows."""
    if target not in TARGETS:
        return invalid_enum(c)
    s = _state(c)
    name = int(framebuffer)
    fbo = None
    if name:
        fbo = s.objects.get(name)
        if fbo is None:
            fbo = s.objects[name] = FramebufferObject()
    if target in DRAW_TARGETS:
        if s.installed is not None:
            _uninstall(c, s)
        s.draw = name
        if fbo is not None:
            _install(c, s, fbo)
    if target in (E.GL_FRAMEBUFFER, E.GL_READ_FRAMEBUFFER):
        s.read = name


@glfunc(listable=False)
def glDeleteFramebuffers(c, *args):
    s = _state(c)
    names = _names_of(args)
    if names is None:
        return invalid_value(c)
    for name in names:
        if not name or name not in s.objects:
            continue
        if s.draw == name:
            _uninstall(c, s)
            s.draw = 0
        if s.read == name:
            s.read = 0
        del s.objects[name]


@glfunc(listable=False)
def glBindRenderbuffer(c, target, renderbuffer):
    if target != E.GL_RENDERBUFFER:
        return invalid_enum(c)
    s = _state(c)
    name = int(renderbuffer)
    if name and s.renderbuffers.get(name) is None:
        s.renderbuffers[name] = Renderbuffer()
    s.renderbuffer = name


@glfunc(listable=False)
def glDeleteRenderbuffers(c, *args):
    s = _state(c)
    names = _names_of(args)
    if names is None:
        return invalid_value(c)
    for name in names:
        rb = s.renderbuffers.get(name)
        if not name or name not in s.renderbuffers:
            continue
        if s.renderbuffer == name:
            s.renderbuffer = 0
        # GL 3.0 section 4.4.2.2: detached from the bound framebuffers
        for bound in {s.draw, s.read} - {0}:
            fbo = s.objects[bound]
            for point in [p for p, a in fbo.attachments.items() if rb is not None and a.renderbuffer is rb]:
                del fbo.attachments[point]
        del s.renderbuffers[name]
    refresh(c)


@glfunc(listable=False)
def glRenderbufferStorage(c, target, internalformat, width, height):
    if target != E.GL_RENDERBUFFER or int(internalformat) not in RENDERBUFFER_FORMATS:
        return invalid_enum(c)
    width, height = int(width), int(height)
    if not (0 <= width <= MAX_RENDERBUFFER_SIZE and 0 <= height <= MAX_RENDERBUFFER_SIZE):
        return invalid_value(c)
    s = _state(c)
    if not s.renderbuffer:
        return invalid_operation(c)
    s.renderbuffers[s.renderbuffer].allocate(int(internalformat), width, height)
    refresh(c)


def _bound_object(c, target):
    """The object bound to ``target`` for attaching, or None with GL's error set."""
    if target not in TARGETS:
        invalid_enum(c)
        return None
    s = _state(c)
    name = s.read if target == E.GL_READ_FRAMEBUFFER else s.draw
    if not name:
        invalid_operation(c)        # the window's attachments cannot change
        return None
    return s.objects[name]


def _attachment_points(c, attachment):
    """The points an attachment name sets, or None (GL_INVALID_OPERATION for a colour point
    past the last, GL_INVALID_ENUM for no attachment name: Mesa's errors)."""
    attachment = int(attachment)
    if attachment == E.GL_DEPTH_STENCIL_ATTACHMENT:
        return (E.GL_DEPTH_ATTACHMENT, E.GL_STENCIL_ATTACHMENT)
    if attachment in ATTACHMENTS:
        return (attachment,)
    if E.GL_COLOR_ATTACHMENT0 <= attachment <= E.GL_COLOR_ATTACHMENT0 + 31:
        invalid_operation(c)
    else:
        invalid_enum(c)
    return None


def _points_of(c, target, attachment):
    """``(object, attachment points)`` an attaching call changes, or None with GL's error set."""
    fbo = _bound_object(c, target)
    if fbo is None:
        return None
    points = _attachment_points(c, attachment)
    return None if points is None else (fbo, points)


def _attach(c, fbo, points, attachment):
    for point in points:
        if attachment is None:
            fbo.attachments.pop(point, None)
        else:
            fbo.attachments[point] = attachment
    refresh(c)


@glfunc(listable=False)
def glFramebufferTexture2D(c, target, attachment, textarget, texture, level):
    """Attach level ``level`` of 2D texture ``texture`` (or of a cube-map face) to
    ``attachment`` of the framebuffer bound to ``target``; texture 0 detaches."""
    found = _points_of(c, target, attachment)
    if found is None:
        return
    fbo, points = found
    name, level, textarget = int(texture), int(level), int(textarget)
    if not name:
        return _attach(c, fbo, points, None)
    if textarget in (E.GL_TEXTURE_1D, E.GL_TEXTURE_3D, E.GL_TEXTURE_CUBE_MAP):
        return invalid_operation(c)         # a texture target, not a 2D image's: Mesa's error
    if textarget != E.GL_TEXTURE_2D and textarget not in CUBE_FACES:
        return invalid_enum(c)
    tex = c.textures.get(name)
    if tex is None:
        return invalid_operation(c)
    wanted = T.TEX_CUBE if textarget in CUBE_FACES else T.TEX_2D
    if tex.target != wanted:
        return invalid_operation(c)
    if not 0 <= level < 15:
        return invalid_value(c)
    _attach(c, fbo, points, Attachment(texture=tex, texture_name=name, level=level,
                                       face=CUBE_FACES.get(textarget, 0)))


@glfunc(listable=False)
def glFramebufferTexture1D(c, target, attachment, textarget, texture, level):
    """Attach a level of 1D texture ``texture`` (an image one texel high)."""
    _attach_texture(c, target, attachment, textarget, texture, level, E.GL_TEXTURE_1D, T.TEX_1D)


@glfunc(listable=False)
def glFramebufferTexture3D(c, target, attachment, textarget, texture, level, zoffset):
    """Attach slice ``zoffset`` of a level of 3D texture ``texture``."""
    _attach_texture(c, target, attachment, textarget, texture, level, E.GL_TEXTURE_3D, T.TEX_3D, zoffset)


@glfunc(listable=False)
def glFramebufferTextureLayer(c, target, attachment, texture, level, layer):
    """Attach layer ``layer`` of a level of 3D texture ``texture`` (the only layered kind here)."""
    tex = c.textures.get(int(texture)) if int(texture) else None
    if int(texture) and tex is None:
        return invalid_operation(c)
    if tex is not None and tex.target != T.TEX_3D:
        return invalid_operation(c)
    _attach_texture(c, target, attachment, E.GL_TEXTURE_3D, texture, level, E.GL_TEXTURE_3D, T.TEX_3D, layer)


def _attach_texture(c, target, attachment, textarget, texture, level, wanted_target, wanted_kind, layer=None):
    found = _points_of(c, target, attachment)
    if found is None:
        return None
    fbo, points = found
    name, level, layer = int(texture), int(level), None if layer is None else int(layer)
    if not name:
        return _attach(c, fbo, points, None)
    if int(textarget) != wanted_target:
        return invalid_operation(c) if int(textarget) in TEXTURE_KINDS else invalid_enum(c)
    tex = c.textures.get(name)
    if tex is None or tex.target != wanted_kind:
        return invalid_operation(c)
    if not 0 <= level < 15 or (layer is not None and layer < 0):
        return invalid_value(c)
    _attach(c, fbo, points, Attachment(texture=tex, texture_name=name, level=level, layer=layer))


TEXTURE_KINDS = (E.GL_TEXTURE_1D, E.GL_TEXTURE_2D, E.GL_TEXTURE_3D, E.GL_TEXTURE_CUBE_MAP, *CUBE_FACES)


@glfunc(listable=False)
def glRenderbufferStorageMultisample(c, target, samples, internalformat, width, height):
    """Storage with ``samples`` samples a pixel: softgl has no multisample buffers
    (GL_MAX_SAMPLES is 0), so 0 is glRenderbufferStorage and more is GL_INVALID_VALUE."""
    if int(samples) < 0 or int(samples) > MAX_SAMPLES:
        return invalid_value(c)
    glRenderbufferStorage.impl(c, target, internalformat, width, height)


@glfunc(listable=False)
def glFramebufferRenderbuffer(c, target, attachment, renderbuffertarget, renderbuffer):
    found = _points_of(c, target, attachment)
    if found is None:
        return
    fbo, points = found
    if int(renderbuffertarget) != E.GL_RENDERBUFFER:
        return invalid_enum(c)
    name = int(renderbuffer)
    if not name:
        return _attach(c, fbo, points, None)
    rb = _state(c).renderbuffers.get(name)
    if rb is None:
        return invalid_operation(c)
    _attach(c, fbo, points, Attachment(renderbuffer=rb, renderbuffer_name=name))


@glfunc(listable=False)
def glCheckFramebufferStatus(c, target):
    """GL_FRAMEBUFFER_COMPLETE or why not (0 and GL_INVALID_ENUM for a bad target)."""
    if target not in TARGETS:
        invalid_enum(c)
        return 0
    s = _state(c)
    name = s.read if target == E.GL_READ_FRAMEBUFFER else s.draw
    return E.GL_FRAMEBUFFER_COMPLETE if not name else s.objects[name].status()


_RB_PARAMETERS = {E.GL_RENDERBUFFER_WIDTH, E.GL_RENDERBUFFER_HEIGHT, E.GL_RENDERBUFFER_INTERNAL_FORMAT,
                  E.GL_RENDERBUFFER_RED_SIZE, E.GL_RENDERBUFFER_GREEN_SIZE, E.GL_RENDERBUFFER_BLUE_SIZE,
                  E.GL_RENDERBUFFER_ALPHA_SIZE, E.GL_RENDERBUFFER_DEPTH_SIZE, E.GL_RENDERBUFFER_STENCIL_SIZE,
                  E.GL_RENDERBUFFER_SAMPLES}


@glfunc(listable=False)
def glGetRenderbufferParameteriv(c, target, pname):
    if target != E.GL_RENDERBUFFER or pname not in _RB_PARAMETERS:
        invalid_enum(c)
        return None
    s = _state(c)
    if not s.renderbuffer:
        invalid_operation(c)
        return None
    rb = s.renderbuffers[s.renderbuffer]
    kind = rb.kind if rb.width else None
    rgb = 8 if kind == COLOR else 0
    value = {E.GL_RENDERBUFFER_WIDTH: rb.width, E.GL_RENDERBUFFER_HEIGHT: rb.height,
             E.GL_RENDERBUFFER_INTERNAL_FORMAT: rb.internal_format,
             E.GL_RENDERBUFFER_RED_SIZE: rgb, E.GL_RENDERBUFFER_GREEN_SIZE: rgb, E.GL_RENDERBUFFER_BLUE_SIZE: rgb,
             E.GL_RENDERBUFFER_ALPHA_SIZE: rgb if rb.internal_format not in _RGB_ONLY else 0,
             E.GL_RENDERBUFFER_DEPTH_SIZE: 24 if kind in (DEPTH, DEPTH_STENCIL) else 0,
             E.GL_RENDERBUFFER_STENCIL_SIZE: 8 if kind in (STENCIL, DEPTH_STENCIL) else 0,
             E.GL_RENDERBUFFER_SAMPLES: 0}[pname]
    return np.int32(value)


@glfunc(listable=False)
def glGetFramebufferAttachmentParameteriv(c, target, attachment, pname):
    fbo = _bound_object(c, target)
    if fbo is None:
        return None
    points = _attachment_points(c, attachment)
    if points is None:
        return None
    a = fbo.attachments.get(points[0])
    kind = E.GL_NONE if a is None else (E.GL_RENDERBUFFER if a.renderbuffer is not None else E.GL_TEXTURE)
    if pname == E.GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE:
        return np.int32(kind)
    if a is None:               # only the type and the name of nothing can be asked (Mesa)
        if pname == E.GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME:
            return np.int32(0)
        invalid_operation(c)
        return None
    values = {E.GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME: a.renderbuffer_name if a.renderbuffer is not None
              else a.texture_name}
    color = points[0] in COLOR_ATTACHMENTS
    depth_bits = 24 if points[0] == E.GL_DEPTH_ATTACHMENT else 0
    stencil_bits = 8 if points[0] == E.GL_STENCIL_ATTACHMENT else 0
    values.update({E.GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE: 8 * color, E.GL_FRAMEBUFFER_ATTACHMENT_GREEN_SIZE: 8 * color,
                   E.GL_FRAMEBUFFER_ATTACHMENT_BLUE_SIZE: 8 * color,
                   E.GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE: 8 * (color and a.has_alpha()),
                   E.GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE: depth_bits,
                   E.GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE: stencil_bits,
                   E.GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE: E.GL_UNSIGNED_NORMALIZED,
                   E.GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING: E.GL_LINEAR})
    if a.texture is not None:
        values[E.GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL] = a.level
        values[E.GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE] = (
            E.GL_TEXTURE_CUBE_MAP_POSITIVE_X + a.face if a.texture.target == T.TEX_CUBE else 0)
    if pname not in values:
        invalid_enum(c)
        return None
    return np.int32(values[pname])


def _read_object(c):
    """The object bound for reading when it is not the one drawn into, else None."""
    s = c.fbo
    if s is None or s.read == s.draw or not s.read:
        return None
    return s.objects[s.read]


def read_incomplete(c):
    """Whether the framebuffer pixel reads take is incomplete (GL_INVALID_FRAMEBUFFER_OPERATION)."""
    s = c.fbo
    if s is None:
        return False
    name = s.read
    return bool(name) and s.objects[name].status() != E.GL_FRAMEBUFFER_COMPLETE


def read_lacks(c, format):
    """Whether the object bound for reading has no image for a read of ``format``: no depth
    or stencil attachment, or nothing at the read buffer's point (GL_INVALID_OPERATION)."""
    s = c.fbo
    if s is None or not s.read:
        return False
    fbo = s.objects[s.read]
    if format == E.GL_DEPTH_COMPONENT:
        return E.GL_DEPTH_ATTACHMENT not in fbo.attachments
    if format == E.GL_STENCIL_INDEX:
        return E.GL_STENCIL_ATTACHMENT not in fbo.attachments
    point = c.read_buffer if fbo is s.installed else fbo.read_buffer
    return point != E.GL_NONE and point not in fbo.attachments


def read_framebuffer(c):
    """The framebuffer whose depth and stencil pixel reads take: the object bound to
    GL_READ_FRAMEBUFFER, else the one drawn into (the window when the read binding is 0)."""
    s = c.fbo
    if s is None or s.read == s.draw:
        return c.fb
    if not s.read:
        return s.window.fb
    fbo = s.objects[s.read]
    return fbo.build() or c.fb


def read_plane(c):
    """The colour plane pixel reads take while an object is bound (None: the window's own
    choice applies): the read buffer's attachment, zeros where it has none."""
    s = c.fbo
    if s is None or (s.read == 0 and s.window is None):
        return None
    if not s.read:
        w = s.window
        plane = w.buffers.plane(w.read_buffer)
        return plane if plane is not None else np.zeros_like(w.fb.color)
    fbo = s.objects[s.read]
    fb = read_framebuffer(c)
    point = c.read_buffer if fbo is s.installed else fbo.read_buffer
    a = fbo.attachments.get(point)
    plane = a.color_image() if a is not None else None
    return plane if plane is not None else np.zeros_like(fb.color)


def set_buffer(c, which, mode):
    """glDrawBuffer / glReadBuffer (``which``: "draw" or "read") while an object is bound for
    drawing: GL_NONE or a colour attachment point; a window buffer's name is
    GL_INVALID_OPERATION, anything else GL_INVALID_ENUM. glDrawBuffers' ``mode`` is the
    tuple of its (checked) names."""
    from .draw_buffers import BUFFER_NAMES
    if isinstance(mode, tuple):
        return _reinstall(c, c.fbo, c.fbo.installed, which, mode)
    if mode != E.GL_NONE and mode not in COLOR_ATTACHMENTS:
        return invalid_operation(c) if mode in BUFFER_NAMES else invalid_enum(c)
    _reinstall(c, c.fbo, c.fbo.installed, which, (mode,) if which == "draw" else mode)


def texture_deleted(c, tex):
    """Detach a deleted texture from the bound objects (GL 3.0 section 4.4.2.3)."""
    s = c.fbo
    if s is None:
        return
    for name in {s.draw, s.read} - {0}:
        fbo = s.objects[name]
        for point in [p for p, a in fbo.attachments.items() if a.texture is tex]:
            del fbo.attachments[point]
    refresh(c)


_BLIT_BITS = E.GL_COLOR_BUFFER_BIT | E.GL_DEPTH_BUFFER_BIT | E.GL_STENCIL_BUFFER_BIT


@glfunc(listable=False)
def glBlitFramebuffer(c, srcX0, srcY0, srcX1, srcY1, dstX0, dstY0, dstX1, dstY1, mask, filter):
    """Copy a rectangle of the read framebuffer to one of the draw framebuffer, scaled
    (GL_NEAREST, or GL_LINEAR for colour) and mirrored where a rectangle's ends are swapped
    (GL 3.0 section 4.3.2). Each destination pixel takes the source at its centre, mapped
    as llvmpipe's blit maps it: ``src0 + (x + 0.5 - dst0) * (src1 - src0) / (dst1 - dst0)``;
    linear filtering clamps at the source buffer's edges. The scissor box limits what is
    written; nothing else of the fragment stage applies.

    llvmpipe blits by drawing a textured rectangle, whose interpolated texture coordinate
    can fall a hair either side of a texel edge where this mapping lands on it exactly
    (a 1.5x scale, say): a scaled nearest blit may then take the neighbouring texel for
    such a row or column, and linear blits differ from llvmpipe's fixed-point filtering by
    up to 2/255."""
    mask = int(mask)
    if mask & ~_BLIT_BITS:
        return invalid_value(c)
    if filter not in (E.GL_NEAREST, E.GL_LINEAR):
        return invalid_enum(c)
    if filter == E.GL_LINEAR and mask & (E.GL_DEPTH_BUFFER_BIT | E.GL_STENCIL_BUFFER_BIT):
        return invalid_operation(c)
    if c.fbo is not None and (read_incomplete(c) or c.fbo_incomplete):
        return c.set_error(E.GL_INVALID_FRAMEBUFFER_OPERATION)
    src = [int(v) for v in (srcX0, srcY0, srcX1, srcY1)]
    dst = [int(v) for v in (dstX0, dstY0, dstX1, dstY1)]
    if not mask or src[0] == src[2] or src[1] == src[3] or dst[0] == dst[2] or dst[1] == dst[3]:
        return None
    from .draw_buffers import draw_planes, read_color_plane
    target = c.fb
    source = read_framebuffer(c) if c.fbo is not None else target
    x0, x1 = sorted((dst[0], dst[2]))
    y0, y1 = sorted((dst[1], dst[3]))
    x0, y0, x1, y1 = max(x0, 0), max(y0, 0), min(x1, target.width), min(y1, target.height)
    if E.GL_SCISSOR_TEST in c.enabled:
        sx, sy, sw, sh = c.scissor_box
        x0, y0, x1, y1 = max(x0, sx), max(y0, sy), min(x1, sx + sw), min(y1, sy + sh)
    if x1 <= x0 or y1 <= y0:
        return None
    # the source coordinate of each destination pixel's centre, float32 as the blit shader has it
    f = np.float32
    xs = f(src[0]) + (np.arange(x0, x1, dtype=f) + f(0.5) - f(dst[0])) * (f(src[2] - src[0]) / f(dst[2] - dst[0]))
    ys = f(src[1]) + (np.arange(y0, y1, dtype=f) + f(0.5) - f(dst[1])) * (f(src[3] - src[1]) / f(dst[3] - dst[1]))
    planes = []
    if mask & E.GL_COLOR_BUFFER_BIT:
        source_color = read_color_plane(c)
        planes += [(source_color, plane, filter) for plane, _ in draw_planes(c)]
    if mask & E.GL_DEPTH_BUFFER_BIT and has_plane(c, "depth"):
        planes.append((source.depth, target.depth, E.GL_NEAREST))
    if mask & E.GL_STENCIL_BUFFER_BIT and has_plane(c, "stencil"):
        planes.append((source.stencil, target.stencil, E.GL_NEAREST))
    for src_plane, dst_plane, how in planes:
        h, w = src_plane.shape[:2]
        if how == E.GL_NEAREST:
            ix, iy = np.floor(xs).astype(np.int64), np.floor(ys).astype(np.int64)
            inside_x, inside_y = (ix >= 0) & (ix < w), (iy >= 0) & (iy < h)
            block = src_plane[np.clip(iy, 0, h - 1)][:, np.clip(ix, 0, w - 1)]
            keep = inside_y[:, None] & inside_x[None, :]      # outside the source: left as it was
            region = dst_plane[y0:y1, x0:x1]
            region[keep] = block[keep]
        else:
            u, v = xs - f(0.5), ys - f(0.5)
            i0, j0 = np.floor(u).astype(np.int64), np.floor(v).astype(np.int64)
            a, b = (u - i0).astype(f)[None, :, None], (v - j0).astype(f)[:, None, None]
            xi = [np.clip(i0, 0, w - 1), np.clip(i0 + 1, 0, w - 1)]
            yj = [np.clip(j0, 0, h - 1), np.clip(j0 + 1, 0, h - 1)]
            t = src_plane.astype(f)
            top = t[yj[0]][:, xi[0]] * (1 - a) + t[yj[0]][:, xi[1]] * a
            bottom = t[yj[1]][:, xi[0]] * (1 - a) + t[yj[1]][:, xi[1]] * a
            value = top * (1 - b) + bottom * b
            dst_plane[y0:y1, x0:x1] = np.clip(np.rint(value), 0, 255).astype(np.uint8)


_COLOR_BITS = (E.GL_RED_BITS, E.GL_GREEN_BITS, E.GL_BLUE_BITS)
_ACCUM_BITS = (E.GL_ACCUM_RED_BITS, E.GL_ACCUM_GREEN_BITS, E.GL_ACCUM_BLUE_BITS, E.GL_ACCUM_ALPHA_BITS)


def buffer_bits(c, pname):
    """GL_RED_BITS ... GL_STENCIL_BITS and the accumulation bits of the bound object (the
    draw buffer's image, the attachments; none of an incomplete one), else None."""
    fbo = c.fbo.installed
    if pname in _ACCUM_BITS:
        return (0,)
    if pname not in _COLOR_BITS + (E.GL_ALPHA_BITS, E.GL_DEPTH_BITS, E.GL_STENCIL_BITS):
        return None
    if fbo.planes is None:
        return (0,)
    color = fbo.attachments.get(c.draw_buffer)
    if pname in _COLOR_BITS:
        return (8 if color is not None else 0,)
    if pname == E.GL_ALPHA_BITS:
        return (8 if color is not None and color.has_alpha() else 0,)
    if pname == E.GL_DEPTH_BITS:
        return (24 if fbo.planes[1] else 0,)
    return (8 if fbo.planes[2] else 0,)


def framebuffer_state_values(c, pname):
    s = getattr(c, "fbo", None)
    table = {E.GL_FRAMEBUFFER_BINDING: s.draw if s else 0, E.GL_READ_FRAMEBUFFER_BINDING: s.read if s else 0,
             E.GL_RENDERBUFFER_BINDING: s.renderbuffer if s else 0,
             E.GL_MAX_COLOR_ATTACHMENTS: MAX_COLOR_ATTACHMENTS, E.GL_MAX_RENDERBUFFER_SIZE: MAX_RENDERBUFFER_SIZE,
             E.GL_MAX_SAMPLES: MAX_SAMPLES}
    return (table[pname],) if pname in table else None


EXTRA_STATE.append(framebuffer_state_values)

# The EXT_framebuffer_object and ARB names PyOpenGL programs use: the same calls
_CALLS = ("glGenFramebuffers", "glGenRenderbuffers", "glIsFramebuffer", "glIsRenderbuffer", "glBindFramebuffer",
          "glDeleteFramebuffers", "glBindRenderbuffer", "glDeleteRenderbuffers", "glRenderbufferStorage",
          "glFramebufferTexture2D", "glFramebufferRenderbuffer", "glCheckFramebufferStatus",
          "glGetRenderbufferParameteriv", "glGetFramebufferAttachmentParameteriv", "glBlitFramebuffer",
          "glFramebufferTexture1D", "glFramebufferTexture3D", "glFramebufferTextureLayer",
          "glRenderbufferStorageMultisample")
for _name in _CALLS:
    globals()[_name + "EXT"] = globals()[_name]
_ENUMS = ("GL_FRAMEBUFFER", "GL_RENDERBUFFER", "GL_DEPTH_ATTACHMENT", "GL_STENCIL_ATTACHMENT",
          "GL_FRAMEBUFFER_COMPLETE", "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT",
          "GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT", "GL_FRAMEBUFFER_UNSUPPORTED",
          "GL_FRAMEBUFFER_BINDING", "GL_RENDERBUFFER_BINDING", "GL_MAX_COLOR_ATTACHMENTS",
          "GL_MAX_RENDERBUFFER_SIZE", "GL_INVALID_FRAMEBUFFER_OPERATION", "GL_RENDERBUFFER_WIDTH",
          "GL_RENDERBUFFER_HEIGHT", "GL_RENDERBUFFER_INTERNAL_FORMAT", "GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE",
          "GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME", "GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL",
          "GL_DEPTH24_STENCIL8", "GL_DEPTH_STENCIL", "GL_READ_FRAMEBUFFER", "GL_DRAW_FRAMEBUFFER",
          "GL_READ_FRAMEBUFFER_BINDING", "GL_DRAW_FRAMEBUFFER_BINDING", "GL_MAX_SAMPLES",
          "GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER", "GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER",
          "GL_RENDERBUFFER_SAMPLES") + tuple(f"GL_COLOR_ATTACHMENT{k}" for k in range(8))
for _name in _ENUMS:
    globals()[_name + "_EXT"] = getattr(E, _name)

__all__ = [*_CALLS, *(n + "EXT" for n in _CALLS), *(n + "_EXT" for n in _ENUMS)]

# The names of PyOpenGL's extension modules for these (OpenGL.GL.EXT.framebuffer_object, ...),
# which `softgl run` gives a program that imports them
_BLIT = ("glBlitFramebuffer", "GL_READ_FRAMEBUFFER", "GL_DRAW_FRAMEBUFFER", "GL_READ_FRAMEBUFFER_BINDING",
         "GL_DRAW_FRAMEBUFFER_BINDING")
EXTENSION_NAMES = {
    "GL_EXT_framebuffer_object": tuple(n + "EXT" for n in _CALLS if n != "glBlitFramebuffer")
    + tuple(n + "_EXT" for n in _ENUMS if n + "_EXT" != "GL_INVALID_FRAMEBUFFER_OPERATION_EXT")
    + ("GL_INVALID_FRAMEBUFFER_OPERATION_EXT",),
    "GL_EXT_framebuffer_blit": tuple(n + ("EXT" if n.startswith("gl") else "_EXT") for n in _BLIT),
    "GL_EXT_packed_depth_stencil": ("GL_DEPTH24_STENCIL8_EXT", "GL_DEPTH_STENCIL_EXT"),
    "GL_ARB_framebuffer_object": _CALLS + _ENUMS + _BLIT[1:],
}
