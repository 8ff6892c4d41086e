# The C core is compiled by cffi at install time; everything else is in pyproject.toml.
from setuptools import setup

setup(cffi_modules=["core/bindings/cffi_build.py:ffibuilder"])
