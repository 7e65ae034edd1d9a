"""hip_eval: seeded in-process episodes of every method, campaigns and the report."""

from pkgutil import extend_path

__path__ = extend_path(__path__, __name__)
