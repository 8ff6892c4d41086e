# The C core is compiled by cffi at install time (twice: the flight code in float, as flown, and in double,
# for the precision tests); everything else is in pyproject.toml. The extensions use only CPython's limited
# API (cffi builds them with Py_LIMITED_API), so the wheel is tagged abi3: one wheel for every CPython >= 3.11.
from setuptools import setup

setup(
    cffi_modules=["core/bindings/cffi_build.py:ffibuilder", "core/bindings/cffi_build.py:ffibuilder_fc64"],
    # The two extensions compile side by side (setuptools' parallel build_ext, one thread each): a fresh install
    # compiles the whole core twice, serially 4 minutes on two cores for the sanitized build of scripts/test.sh.
    options={"bdist_wheel": {"py_limited_api": "cp311"}, "build_ext": {"parallel": 2}},
)
