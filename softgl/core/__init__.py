"""The core pipeline: vertex stage -> clipping -> rasterization -> fragment stage -> framebuffer.

Both front ends (`softgl.gl` and the scene API) describe a draw as flat NumPy arrays
and hand it to :func:`softgl.core.pipeline.draw`; nothing here knows about GL calls.
"""
from . import kernel_cache  # noqa: F401,E402 - files the kernels of every core module in softgl's cache
