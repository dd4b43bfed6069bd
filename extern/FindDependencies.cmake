# How third-party dependencies are found. Nothing is vendored and nothing is downloaded.
#
# Eigen 3.4: a system install (Debian's libeigen3-dev) or the cmeel-eigen wheel, which pip
# installs as a build requirement into <site-packages>/cmeel.prefix (in pip's isolated
# build environment that is an overlay on sys.path, not sysconfig's purelib). We put every
# such prefix on the Python running the build first in the search path.
find_package(Python 3.9 COMPONENTS Interpreter QUIET)
if(Python_Interpreter_FOUND)
  execute_process(
    COMMAND ${Python_EXECUTABLE} -c
            "import os, sys; print(';'.join(p for p in (os.path.join(d, 'cmeel.prefix') for d in sys.path) if os.path.isdir(p)))"
    OUTPUT_VARIABLE _squirmers_cmeel OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  list(PREPEND CMAKE_PREFIX_PATH ${_squirmers_cmeel})
endif()
find_package(Eigen3 3.4 CONFIG REQUIRED)
message(STATUS "squirmers: Eigen ${Eigen3_VERSION} from ${Eigen3_DIR}")
