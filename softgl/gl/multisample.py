"""glSampleCoverage (GL 1.3 section 3.2.1). softgl's framebuffer has one sample per pixel
(GL_SAMPLE_BUFFERS 0, as Mesa's OSMesa context), so the coverage value, its inversion and the
GL_SAMPLE_COVERAGE / GL_SAMPLE_ALPHA_TO_* enables are state only: they change nothing drawn."""
from . import _enums as E
from .dispatch import glfunc
from .queries import EXTRA_STATE


@glfunc()
def glSampleCoverage(c, value, invert):
    """Keep the coverage value, clamped to [0, 1] (as Mesa), and whether it is inverted."""
    value = float(value)
    c.sample_coverage = (0.0 if value != value else min(max(value, 0.0), 1.0), bool(invert))   # NaN: 0, as Mesa


glSampleCoverageARB = glSampleCoverage


def sample_state_values(c, pname):
    value, invert = c.sample_coverage
    values = {E.GL_SAMPLE_COVERAGE_VALUE: (value,), E.GL_SAMPLE_COVERAGE_INVERT: (invert,), E.GL_SAMPLES: (0,)}
    return values.get(pname)


EXTRA_STATE.append(sample_state_values)

__all__ = ["glSampleCoverage", "glSampleCoverageARB"]
