"""``softgl view SCENE --shader FILE``: a GLSL fragment shader on every material of the scene,
compiled again whenever the file changes.

The viewer polls the file's modification time before each frame; a new text that compiles
replaces the materials' shader, one that does not keeps the last that did, and either way
its log (the compiler's messages, or what compiled when) is what the page's shader panel
shows (``/shader.json``).
"""
import os
import time


class ShaderWatch:
    """The shader file ``path``, its last compile's ``log`` and a ``version`` counting changes."""

    def __init__(self, path):
        self.path = os.fspath(path)
        self.mtime = None
        self.log = ""
        self.ok = False
        self.version = 0

    def poll(self, scene):
        """Compile the file again if it changed since the last poll and, if it compiles, give
        every material of ``scene`` its text. Returns whether anything changed."""
        from ..glsl.program import compile_shader
        try:
            mtime = os.stat(self.path).st_mtime_ns
        except OSError as e:
            message = f"{self.path}: {e.strerror or e}"
            changed = message != self.log
            self.log, self.ok = message, False
            self.version += changed
            return changed
        if mtime == self.mtime:
            return False
        self.mtime = mtime
        self.version += 1
        try:
            with open(self.path, encoding="utf-8", errors="replace") as f:
                source = f.read()
        except OSError as e:
            self.log, self.ok = f"{self.path}: {e.strerror or e}", False
            return True
        unit, log = compile_shader("fragment", source)
        if unit is None:
            self.log, self.ok = f"{self.path} does not compile; the last shader that did stays:\n{log.rstrip()}", False
            return True
        for node, _, _ in scene.instances():
            node.mesh.material.fragment_shader = source
        self.log, self.ok = f"{self.path}: compiled at {time.strftime('%H:%M:%S')}", True
        return True

    def status(self):
        return {"watching": True, "path": self.path, "log": self.log, "ok": self.ok, "version": self.version}
