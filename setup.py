# The C core is compiled by cffi at install time (twice: the flight code in float, as flown, and in double,
# for the precision tests); everything else is in pyproject.toml. The extensions use only CPython's limited
# API (cffi builds them with Py_LIMITED_API), so the wheel is tagged abi3: one wheel for every CPython >= 3.11.
import copy
import os

from setuptools import setup
from setuptools.command.build_ext import build_ext


class build_ext_apart(build_ext):
    """The two extensions compiled side by side (setuptools' parallel build_ext), each into a build_temp of its own:
    they compile the same sources, one in float and one in double, so in one folder they would overwrite each
    other's objects (tried in session 8 without this: the LTO link of mixed objects failed)."""

    def build_extension(self, ext):
        own = copy.copy(self)  # per extension: the threads share the command, not its build_temp
        own.build_temp = os.path.join(self.build_temp, ext.name)
        build_ext.build_extension(own, ext)


setup(
    cffi_modules=["core/bindings/cffi_build.py:ffibuilder", "core/bindings/cffi_build.py:ffibuilder_fc64"],
    cmdclass={"build_ext": build_ext_apart},
    options={"bdist_wheel": {"py_limited_api": "cp311"}, "build_ext": {"parallel": 2}},
)
