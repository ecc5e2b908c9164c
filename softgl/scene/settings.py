"""Settings of the scene API's effects, apart from the code that uses them (so a scene can
hold them without importing a renderer)."""
from dataclasses import dataclass

import numpy as np


@dataclass
class ShadowSettings:
    """Shadow map size in texels, PCF radius in texels, depth bias and polygon offset."""
    size: int = 1024
    pcf: int = 1
    bias: float = 2e-4
    offset_factor: float = 2.0
    offset_units: float = 4.0

    def __post_init__(self):
        if isinstance(self.size, bool) or not isinstance(self.size, (int, np.integer)) or not 16 <= self.size <= 8192:
            raise ValueError(f"shadow map size must be an integer from 16 to 8192, got {self.size!r}")
        if isinstance(self.pcf, bool) or not isinstance(self.pcf, (int, np.integer)) or not 0 <= self.pcf <= 8:
            raise ValueError(f"shadow pcf radius must be an integer from 0 to 8, got {self.pcf!r}")
        if not 0.0 <= float(self.bias) < 0.1:
            raise ValueError(f"shadow bias must be in [0, 0.1) (window depth units), got {self.bias!r}")


@dataclass
class AmbientOcclusion:
    """SSAO settings: ``radius`` in world units, ``samples`` per pixel, ``strength`` in [0, 1]."""
    radius: float = 0.5
    samples: int = 16
    strength: float = 1.0

    def __post_init__(self):
        if not float(self.radius) > 0:
            raise ValueError(f"ambient occlusion radius must be > 0, got {self.radius!r}")
        if isinstance(self.samples, bool) or not isinstance(self.samples, (int, np.integer)) or not 1 <= self.samples <= 256:
            raise ValueError(f"ambient occlusion samples must be an integer from 1 to 256, got {self.samples!r}")
        if not 0.0 <= float(self.strength) <= 1.0:
            raise ValueError(f"ambient occlusion strength must be in [0, 1], got {self.strength!r}")
