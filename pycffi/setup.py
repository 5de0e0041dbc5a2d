# The metadata lives in pyproject.toml; this file only hooks the cffi builder into setuptools.
from setuptools import setup

setup(cffi_modules=["sonine_build.py:ffibuilder"])
