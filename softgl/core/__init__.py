"""The core pipeline: vertex stage -> clipping -> rasterization -> fragment stage -> framebuffer.

Both front ends (`softgl.gl` and the scene API) describe a draw as flat NumPy arrays
and hand it to :func:`softgl.core.pipeline.draw`; nothing here knows about GL calls.
"""
