# Third-party dependencies, all from Debian 12's archive. Each block works around one packaging
# quirk of Debian's CMake configs; the targets below are the only names the rest of the build uses.

find_package(Threads REQUIRED)
find_package(TBB CONFIG REQUIRED)

# OpenImageIO: its interface lists /usr/include/opencv4, which exists only with an OpenCV -dev
# package installed; drop it, or generation fails on machines without OpenCV.
find_package(OpenImageIO 2.4 CONFIG REQUIRED)
foreach(_oiio_target OpenImageIO::OpenImageIO OpenImageIO::OpenImageIO_Util)
  if(TARGET ${_oiio_target})
    get_target_property(_dirs ${_oiio_target} INTERFACE_INCLUDE_DIRECTORIES)
    if(_dirs)
      list(FILTER _dirs EXCLUDE REGEX "opencv")
      set_target_properties(${_oiio_target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_dirs}")
    endif()
  endif()
endforeach()

find_package(OpenEXR 3.1 CONFIG REQUIRED)
find_package(Imath CONFIG REQUIRED)
# zlib: the host compresses ZIP chunks of EXR frames as OpenEXR does (host/src/io/exr_zip_chunks.h).
find_package(ZLIB REQUIRED)

# OpenColorIO: Debian installs the config under /usr/share/cmake, where CMake does not look,
# and its include directory comes out as /include.
find_package(OpenColorIO 2.1 CONFIG REQUIRED PATHS /usr/share/cmake /usr/share/cmake/OpenColorIO)
if(TARGET OpenColorIO::OpenColorIO)
  set_target_properties(OpenColorIO::OpenColorIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES /usr/include)
endif()

# CGAL is header-only but adds -frounding-math to whatever links it: only crackfx_geometry may
# link it, PRIVATE.
find_package(CGAL 5.5 CONFIG REQUIRED)

find_package(embree 3.13 CONFIG REQUIRED)

# Bullet: the config only sets variables and names BulletInverseDynamics, which Debian lacks.
# Single precision libraries; never mix with the -float64 ones.
find_path(CRACKFX_BULLET_INCLUDE_DIR btBulletDynamicsCommon.h PATH_SUFFIXES bullet REQUIRED)
foreach(_lib BulletDynamics BulletCollision LinearMath)
  find_library(CRACKFX_${_lib}_LIBRARY ${_lib} REQUIRED)
endforeach()
add_library(crackfx_bullet INTERFACE)
add_library(crackfx::bullet ALIAS crackfx_bullet)
target_include_directories(crackfx_bullet SYSTEM INTERFACE ${CRACKFX_BULLET_INCLUDE_DIR})
target_link_libraries(crackfx_bullet INTERFACE
  ${CRACKFX_BulletDynamics_LIBRARY} ${CRACKFX_BulletCollision_LIBRARY} ${CRACKFX_LinearMath_LIBRARY})

# nlohmann::json (header only): the host reads --params files with it.
find_package(nlohmann_json 3.11 CONFIG REQUIRED)

if(CRACKFX_BUILD_TESTS)
  find_package(GTest CONFIG REQUIRED)
endif()
if(CRACKFX_BUILD_BENCHMARKS)
  find_package(benchmark CONFIG REQUIRED)
endif()
