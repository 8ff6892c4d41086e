# The C core is compiled by cffi at install time (twice: the flight code in float, as flown, and in double,
# for the precision tests); everything else is in pyproject.toml. The extensions use only CPython's limited
# API (cffi builds them with Py_LIMITED_API), so the wheel is tagged abi3: one wheel for every CPython >= 3.11.
from setuptools import setup

setup(
    cffi_modules=["core/bindings/cffi_build.py:ffibuilder", "core/bindings/cffi_build.py:ffibuilder_fc64"],
    # Not setuptools' parallel build_ext: both extensions compile the same sources into the same object paths of
    # build_temp (one in float, one in double), so side by side they overwrite each other's objects (tried: the
    # link of mixed objects failed under LTO, and without LTO it would not have noticed).
    options={"bdist_wheel": {"py_limited_api": "cp311"}},
)
