"""Build backend of the sonine package: setuptools', plus PyPI's cmake as a build requirement
when the extension will compile libsonine (the default, bundled mode) and no cmake of at least
sonine_build.CMAKE_MIN is on the PATH.  Everything else is setuptools.build_meta unchanged."""
import os
import re
import shutil
import subprocess

from setuptools import build_meta as _setuptools
from setuptools.build_meta import *  # noqa: F401,F403  (the PEP 517 hooks)

CMAKE_MIN = (3, 18)  # as in sonine_build.py and CMakeLists.txt


def _needs_pypi_cmake():
    if os.environ.get("SONINE_BUILD_DIR") or os.environ.get("SONINE_USE_PKG_CONFIG", "") not in ("", "0"):
        return False
    exe = shutil.which("cmake")
    if not exe:
        return True
    try:
        out = subprocess.run([exe, "--version"], check=True, capture_output=True, text=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return True
    m = re.search(r"version (\d+)\.(\d+)", out)
    return not m or (int(m.group(1)), int(m.group(2))) < CMAKE_MIN


def _extra():
    return ["cmake>=%d.%d" % CMAKE_MIN] if _needs_pypi_cmake() else []


def get_requires_for_build_wheel(config_settings=None):
    return _setuptools.get_requires_for_build_wheel(config_settings) + _extra()


def get_requires_for_build_editable(config_settings=None):
    return _setuptools.get_requires_for_build_editable(config_settings) + _extra()
