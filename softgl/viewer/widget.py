"""The viewer inside Jupyter: ``softgl.viewer.widget.Viewer(scene)`` shows softgl's frames
in a notebook cell, with the page's orbit (drag), pan (shift-drag) and zoom (wheel) and its
panels (light, material, shading, fog, texture parameters, each slider with its value), or
from Python ``viewer.set("light.diffuse", [1, 0.5, 0.5])``, checked as the page's are.

The panels are the page's own code: the ``panels-js`` and ``panels-css`` blocks of
``page.html``, so the page and the widget cannot drift apart.

A saved notebook has no kernel: ``_repr_mimebundle_`` puts ``image/png`` (the frame when
the viewer was displayed) beside the widget view, so a front end without the widget's
JavaScript shows the picture. ``jupyter nbconvert --to html`` shows the PNG when the
notebook holds no widget state (JupyterLab's default, or ``nbconvert --execute
--ExecutePreprocessor.store_widget_state=False``); with widget state it writes the widget
view instead, which loads the widget manager from a CDN (nothing shows offline).

It needs the optional ``anywidget`` package (``pip install 'softgl[notebook]'``); scenes and
render results show inline without it (``_repr_png_``).
"""
import base64
import io
import re
from importlib import resources

try:
    import anywidget
    import traitlets
except ImportError as e:       # pragma: no cover - the message says what to install
    raise ImportError("softgl.viewer.widget needs anywidget: pip install 'softgl[notebook]'") from e

from .server import PAGE, BadRequest, SceneApp
from .session import Session


def _page_block(tag, block_id):
    """The text of ``<tag id="block_id">`` in the viewer page."""
    page = resources.files("softgl.viewer").joinpath(PAGE).read_text()
    found = re.search(rf'<{tag} id="{block_id}">(.*?)</{tag}>', page, re.S)
    if found is None:          # pragma: no cover - page.html and this file change together
        raise RuntimeError(f"{PAGE} has no <{tag} id={block_id!r}> block")
    return found.group(1)


_ESM = _page_block("script", "panels-js") + """
function render({ model, el }) {
  const root = document.createElement("div"); root.className = "softgl-widget";
  const img = document.createElement("img");
  img.style.cursor = "grab";
  const show = () => {
    const bytes = model.get("frame");
    const blob = new Blob([bytes.buffer ? bytes.buffer : bytes], { type: "image/png" });
    if (img.src) URL.revokeObjectURL(img.src);
    img.src = URL.createObjectURL(blob);
  };
  model.on("change:frame", show);
  show();
  let drag = null;
  const release = () => { drag = null; };
  img.addEventListener("mousedown", e => { drag = { x: e.clientX, y: e.clientY, pan: e.shiftKey }; e.preventDefault(); });
  window.addEventListener("mouseup", release);
  img.addEventListener("mousemove", e => {
    if (!drag) return;
    const dx = e.clientX - drag.x, dy = e.clientY - drag.y; drag.x = e.clientX; drag.y = e.clientY;
    model.send(drag.pan ? { pan: [dx / img.width, dy / img.height] } : { orbit: [dx * 0.5, dy * 0.5] });
  });
  img.addEventListener("wheel", e => { e.preventDefault(); model.send({ zoom: e.deltaY > 0 ? 1.1 : 1 / 1.1 }); });
  const box = document.createElement("div"); box.className = "softgl-panels";
  const send = message => model.send(message);
  // rebuilt only when the set of parameters changes (a spot light adds its cutoff), not while a slider moves
  const panels = () => {
    const p = model.get("params");
    if (Object.keys(p).join(" ") !== box.dataset.names) buildPanels(box, p, send);
  };
  model.on("change:params", panels);
  panels();
  root.appendChild(img); root.appendChild(box); el.appendChild(root);
  return () => window.removeEventListener("mouseup", release);
}
export default { render };
"""

_CSS = _page_block("style", "panels-css") + """
.softgl-widget{display:flex;gap:12px;align-items:flex-start}
.softgl-widget img{display:block;user-select:none}
.softgl-widget .softgl-panels{max-height:520px;overflow:auto;padding-right:4px}
"""


class Viewer(anywidget.AnyWidget):
    """A scene in a notebook cell: ``frame`` holds the current PNG, ``params`` every
    parameter's kind, range and value (what the page's ``/params.json`` serves)."""

    _esm = _ESM
    _css = _CSS
    frame = traitlets.Bytes(b"").tag(sync=True)
    frame_ms = traitlets.Float(0.0).tag(sync=True)
    params = traitlets.Dict({}).tag(sync=True)

    def __init__(self, scene, width=640, height=480, **kwargs):
        super().__init__(**kwargs)
        self._app = SceneApp(Session(scene, width=width, height=height))
        self.on_msg(self._on_message)
        self.redraw()

    def redraw(self):
        png, ms = self._app.frame({})
        self.frame, self.frame_ms = png, ms
        self.params = self._app.params()["parameters"]

    def _on_message(self, widget, content, buffers):
        try:
            self._app.input(content if isinstance(content, dict) else {})
        except (BadRequest, ValueError, TypeError):
            return                  # a bad message from the page changes nothing
        self.redraw()

    def set(self, name, value):
        """Change a parameter (see :data:`softgl.viewer.session.PARAMETERS`) and redraw."""
        self._app.input({"set": {name: value}})
        self.redraw()

    def image(self):
        """The current frame as a PIL image (it shows inline in a notebook)."""
        from PIL import Image
        return Image.open(io.BytesIO(self.frame))

    def _repr_mimebundle_(self, **kwargs):
        """The widget view and, for saved notebooks and HTML without the widget's
        JavaScript, ``image/png``: the frame when the viewer was displayed."""
        bundle = super()._repr_mimebundle_(**kwargs)
        data, metadata = bundle if isinstance(bundle, tuple) else (bundle, {})
        data = dict(data, **{"image/png": base64.b64encode(self.frame).decode("ascii")})
        session = self._app.session
        metadata = dict(metadata or {}, **{"image/png": {"width": session.width, "height": session.height}})
        return data, metadata
