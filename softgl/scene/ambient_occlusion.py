"""Screen-space ambient occlusion (SSAO, after Crytek 2007 and the normal-oriented hemisphere
variant): for each shaded point, samples in the hemisphere around its normal, within
``radius`` world units, are projected into the frame; a sample behind the depth buffer's
surface there (and not farther than ``radius`` from it) is occluded. The visible share
scales the ambient and the environment's diffuse light: the first step of global
illumination the course names.

The occlusion is evaluated in the deferred stage (:func:`softgl.core.deferred`).
"""
from .settings import AmbientOcclusion  # noqa: F401  (its home before settings.py)
