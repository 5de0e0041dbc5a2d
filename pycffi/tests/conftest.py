"""Shared fixtures.  The package is imported unconditionally: if it cannot be imported the
whole run fails (it never skips)."""
import os
import subprocess
import json

import pytest

import sonine

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE_DIR = os.path.abspath(os.environ.get("SONINE_SOURCE_DIR") or os.path.join(HERE, "..", ".."))
BUILD_DIR = os.path.abspath(os.environ.get("SONINE_BUILD_DIR") or os.path.join(SOURCE_DIR, "build"))


def pytest_report_header(config):
    return "sonine %s from %s; build tree %s" % (sonine.__version__, os.path.dirname(sonine.__file__), BUILD_DIR)



@pytest.fixture(scope="session", autouse=True)
def _expected_package():
    """Under ctest the suite must test the copy built from this build tree."""
    expect = os.environ.get("SONINE_EXPECT_PACKAGE_DIR")
    if expect:
        got = os.path.dirname(os.path.abspath(sonine.__file__))
        assert os.path.samefile(got, expect), "imported sonine from %s, expected %s" % (got, expect)


def built_tool(name):
    """Path of the built tool `name`; skips (with the reason) when it is not built."""
    path = os.path.join(BUILD_DIR, "tools", name)
    if not os.access(path, os.X_OK):
        pytest.skip("%s is not built (%s missing)" % (name, path))
    return path


@pytest.fixture(scope="session")
def converge_tool():
    """Path of the built sonine-converge; skips (with the reason) when it is not built."""
    return built_tool("sonine-converge")


def run_tool(path, *args):
    """The tool's JSON output for the given options, as Python objects."""
    out = subprocess.run([path] + list(args), check=True, capture_output=True, text=True,
                         timeout=120)
    return json.loads(out.stdout)


@pytest.fixture(scope="session")
def dsmc_tool():
    """Path of the built sonine-dsmc; skips (with the reason) when it is not built."""
    return built_tool("sonine-dsmc")
