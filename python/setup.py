"""The cdt3 Python package: ctypes over libcdt3.so, with cdt3-verify.

Installed from a cdt3 checkout, offline, with Debian's python3-setuptools:

    python3 -m venv --system-site-packages ENV   # Debian's numpy and meshio
    ENV/bin/pip install ./python

Building the package builds libcdt3.so (BUILD_SHARED_LIBS=ON) and cdt3-verify
with CMake from the checkout this folder is in, into $CDT3_CMAKE_BUILD_DIR
(default: build-python/ beside this folder; an existing build there is reused
as it is configured, and must have BUILD_SHARED_LIBS=ON), and installs both
inside the package (cdt3/_lib/).
"""
import os
import re
import shutil
import subprocess
import sys

from setuptools import setup
from setuptools.command.build_py import build_py
from setuptools.dist import Distribution

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
HEADER = os.path.join(REPO, "algo", "include", "cdt3.h")


def version():
    with open(HEADER) as f:
        return re.search(r'#define CDT3_VERSION_STRING "([^"]+)"', f.read()).group(1)


def run(cmd):
    print("cdt3 setup: " + " ".join(cmd), flush=True)
    subprocess.run(cmd, check=True)


class build_with_library(build_py):
    """build_py, then libcdt3.so and cdt3-verify copied into the package."""

    def run(self):
        super().run()
        if not os.path.exists(os.path.join(REPO, "CMakeLists.txt")) or not os.path.exists(HEADER):
            sys.exit("cdt3 setup: %s is not a cdt3 checkout (install from the repository: "
                     "pip install ./python)" % REPO)
        build = os.environ.get("CDT3_CMAKE_BUILD_DIR") or os.path.join(REPO, "build-python")
        cache = os.path.join(build, "CMakeCache.txt")
        if not os.path.exists(cache):
            run(["cmake", "-S", REPO, "-B", build, "-DCMAKE_BUILD_TYPE=Release",
                 "-DBUILD_SHARED_LIBS=ON", "-DCDT3_TESTS=OFF", "-DCDT3_PEERS=OFF",
                 "-DCDT3_MANPAGES=OFF"])
        with open(cache) as f:
            if "BUILD_SHARED_LIBS:BOOL=ON" not in f.read():
                sys.exit("cdt3 setup: %s is not configured with -DBUILD_SHARED_LIBS=ON" % build)
        run(["cmake", "--build", build, "-j", str(os.cpu_count() or 2), "--target", "cdt3_shared",
             "cdt3-verify"])
        dest = os.path.join(self.build_lib, "cdt3", "_lib")
        os.makedirs(dest, exist_ok=True)
        lib = os.path.realpath(os.path.join(build, "lib", "libcdt3.so.0"))
        shutil.copyfile(lib, os.path.join(dest, "libcdt3.so.0"))
        verify = os.path.join(dest, "cdt3-verify")
        shutil.copyfile(os.path.join(build, "bin", "cdt3-verify"), verify)
        os.chmod(verify, 0o755)


class BinaryDistribution(Distribution):
    """The package holds a native library: its wheel is platform-specific."""

    def has_ext_modules(self):
        return True


setup(
    name="cdt3",
    distclass=BinaryDistribution,
    version=version(),
    description="Constrained Delaunay tetrahedralization of 3D PLCs (ctypes over libcdt3)",
    packages=["cdt3"],
    python_requires=">=3.9",
    install_requires=["numpy"],
    cmdclass={"build_py": build_with_library},
    zip_safe=False,
)
