# The metadata lives in pyproject.toml; this file hooks the cffi builder into setuptools and
# adds two steps around it (see sonine_build.py for the ways libsonine is linked):
#   build_ext  compiles libsonine (bundled mode) or finds it, then builds the extension;
#   sdist      vendors the C sources (CMakeLists.txt, cmake/, include/, lib/) into
#              libsonine-src/, so that the sdist builds on a machine without the project tree.
import os
import shutil
import sys

from setuptools import setup
from setuptools.command.build_ext import build_ext
from setuptools.command.sdist import sdist

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sonine_build  # noqa: E402


class BuildExtWithLibsonine(build_ext):
    def run(self):
        opts = sonine_build.link_options(os.path.join(os.path.abspath(self.build_temp),
                                                      "libsonine"))
        for ext in self.extensions:
            if ext.name == "sonine._sonine":
                sonine_build.apply_link_options(ext, opts)
        super().run()


class SdistWithCSources(sdist):
    def make_release_tree(self, base_dir, files):
        super().make_release_tree(base_dir, files)
        source = sonine_build.c_source_dir()
        dest = os.path.join(base_dir, sonine_build.VENDORED)
        ignore = shutil.ignore_patterns("__pycache__", "*.o", "*.a", "*.so")
        for item in sonine_build.VENDORED_ITEMS:
            src = os.path.join(source, item)
            if os.path.isdir(src):
                shutil.copytree(src, os.path.join(dest, item), ignore=ignore)
            else:
                os.makedirs(dest, exist_ok=True)
                shutil.copy2(src, os.path.join(dest, item))


setup(cffi_modules=["sonine_build.py:ffibuilder"],
      cmdclass={"build_ext": BuildExtWithLibsonine, "sdist": SdistWithCSources})
