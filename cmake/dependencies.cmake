# Every dependency comes from Debian 12 packages (scripts/install-deps.sh); quirks are in third_party_notes/.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres 2.1 REQUIRED)
find_package(octomap 1.9 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(fmt 9 REQUIRED)
find_package(Threads REQUIRED)

# OctoMap 1.9.7 exports plain variables, not targets: wrap them once so modules link a target.
if(NOT TARGET rummage_octomap)
  add_library(rummage_octomap INTERFACE)
  target_include_directories(rummage_octomap SYSTEM INTERFACE ${OCTOMAP_INCLUDE_DIRS})
  # Full paths, not a link directory: a system link directory left an empty entry in the binaries' RUNPATH, which
  # made the loader search the current folder.
  target_link_libraries(rummage_octomap INTERFACE ${OCTOMAP_LIBRARIES})
endif()

if(RUMMAGE_BUILD_TESTS)
  find_package(GTest 1.12 REQUIRED)
endif()
if(RUMMAGE_BUILD_BENCHMARKS)
  find_package(benchmark 1.7 REQUIRED)
endif()
find_package(Python3 COMPONENTS Interpreter)

# MuJoCo world: MuJoCo 2.2.2 and headless OpenGL through EGL.
find_package(mujoco 2.2 REQUIRED)
# Debian's mujoco config names a missing /usr/include/libqhull_r/ in its include list (third_party_notes/mujoco.md),
# which CMake refuses. Only the folders that do not exist are dropped; the package's own stay as it says.
get_target_property(rummage_mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
set(rummage_mujoco_existing_includes "")
foreach(dir IN LISTS rummage_mujoco_includes)
  if(EXISTS "${dir}")
    list(APPEND rummage_mujoco_existing_includes "${dir}")
  endif()
endforeach()
set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${rummage_mujoco_existing_includes}")
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(urdfdom REQUIRED)
# OMPL 1.5.2's package: its include folder and library are right, but OMPL_LIBRARIES also names Boost development
# libraries that Debian does not install with it (third_party_notes/ompl.md). One imported target with what the
# package found for OMPL itself; libompl.so names the Boost runtime libraries it needs.
find_package(ompl 1.5 REQUIRED CONFIG)
if(NOT TARGET ompl::ompl)
  find_library(RUMMAGE_OMPL_LIBRARY NAMES ompl PATHS ${OMPL_LIBRARY_DIR} NO_DEFAULT_PATH REQUIRED)
  add_library(ompl::ompl SHARED IMPORTED)
  set_target_properties(ompl::ompl PROPERTIES IMPORTED_LOCATION ${RUMMAGE_OMPL_LIBRARY}
                                              INTERFACE_INCLUDE_DIRECTORIES ${OMPL_INCLUDE_DIR})
endif()
# urdfdom reports problems through console_bridge; the URDF converter captures them (third_party_notes/urdfdom.md).
find_package(console_bridge REQUIRED)
# FFmpeg 5.1 has no CMake package: pkg-config (third_party_notes/ffmpeg.md). PNG images and MP4 videos.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)

# The Python module and Python policies in the rummage program (python/, cli/python_policies.cc).
if(RUMMAGE_BUILD_PYTHON)
  # Debian's python3 (/usr/bin/python3) is the one Debian's pybind11 and numpy serve; another python3 earlier on
  # PATH (pyenv, conda) is not used unless Python_EXECUTABLE names it.
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module Development.Embed)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.10 CONFIG REQUIRED)
endif()
