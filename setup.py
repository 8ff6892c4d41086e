# The C core is compiled by cffi at install time (twice: the flight code in float, as flown, and in double,
# for the precision tests); everything else is in pyproject.toml.
from setuptools import setup

setup(cffi_modules=["core/bindings/cffi_build.py:ffibuilder", "core/bindings/cffi_build.py:ffibuilder_fc64"])
