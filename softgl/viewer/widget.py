"""The viewer inside Jupyter: ``softgl.viewer.widget.Viewer(scene)`` shows softgl's frames
in a notebook cell, with the page's orbit (drag), pan (shift-drag) and zoom (wheel) and the
same parameters (``viewer.set("light.diffuse", [1, 0.5, 0.5])``, checked as the page's are).

It needs the optional ``anywidget`` package (``pip install 'softgl[notebook]'``); scenes and
render results show inline without it (``_repr_png_``).
"""
import io

try:
    import anywidget
    import traitlets
except ImportError as e:       # pragma: no cover - the message says what to install
    raise ImportError("softgl.viewer.widget needs anywidget: pip install 'softgl[notebook]'") from e

from .server import BadRequest, SceneApp
from .session import Session

_ESM = """
function render({ model, el }) {
  const img = document.createElement("img");
  img.style.cursor = "grab";
  const show = () => {
    const bytes = model.get("frame");
    const blob = new Blob([bytes.buffer ? bytes.buffer : bytes], { type: "image/png" });
    img.src = URL.createObjectURL(blob);
  };
  model.on("change:frame", show);
  show();
  let drag = null;
  img.addEventListener("mousedown", e => { drag = { x: e.clientX, y: e.clientY, pan: e.shiftKey }; e.preventDefault(); });
  window.addEventListener("mouseup", () => { drag = null; });
  img.addEventListener("mousemove", e => {
    if (!drag) return;
    const dx = e.clientX - drag.x, dy = e.clientY - drag.y; drag.x = e.clientX; drag.y = e.clientY;
    model.send(drag.pan ? { pan: [dx / img.width, dy / img.height] } : { orbit: [dx * 0.5, dy * 0.5] });
  });
  img.addEventListener("wheel", e => { e.preventDefault(); model.send({ zoom: e.deltaY > 0 ? 1.1 : 1 / 1.1 }); });
  el.appendChild(img);
}
export default { render };
"""


class Viewer(anywidget.AnyWidget):
    """A scene in a notebook cell; ``frame`` holds the current PNG."""

    _esm = _ESM
    frame = traitlets.Bytes(b"").tag(sync=True)
    frame_ms = traitlets.Float(0.0).tag(sync=True)

    def __init__(self, scene, width=640, height=480, **kwargs):
        super().__init__(**kwargs)
        self._app = SceneApp(Session(scene, width=width, height=height))
        self.on_msg(self._on_message)
        self.redraw()

    def redraw(self):
        png, ms = self._app.frame({})
        self.frame, self.frame_ms = png, ms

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
        from PIL import Image
        return Image.open(io.BytesIO(self.frame))
