# crackfx::core: the effect's stages as pure functions over plain structs. No OFX, no file I/O.
# Heavy headers stay inside: CGAL code lives in src/cgal/ (its own target, linked PRIVATE, so
# -frounding-math does not spread); Embree and Bullet are PRIVATE dependencies.

# crackfx::base: the vocabulary the effect and the host share (Status, Image, stage timings),
# so that the host links this and not the effect.
add_library(crackfx_base STATIC src/image.cpp src/profile.cpp)
add_library(crackfx::base ALIAS crackfx_base)
target_include_directories(crackfx_base PUBLIC include)
crackfx_target_options(crackfx_base)

file(GLOB CRACKFX_CGAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cgal/*.cpp)
file(GLOB CRACKFX_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM CRACKFX_CORE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/cgal_anchor.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/image.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/profile.cpp)

add_library(crackfx_geometry STATIC ${CRACKFX_CGAL_SOURCES} src/cgal_anchor.cpp)
target_include_directories(crackfx_geometry PUBLIC include PRIVATE src)
target_link_libraries(crackfx_geometry PRIVATE CGAL::CGAL)
crackfx_target_options(crackfx_geometry)
if(CRACKFX_SANITIZE)
  # CGAL's arrangement iterators trip UBSan's vptr check on valid code; the other checks stay on.
  target_compile_options(crackfx_geometry PRIVATE -fno-sanitize=vptr)
endif()

add_library(crackfx_core STATIC ${CRACKFX_CORE_SOURCES})
add_library(crackfx::core ALIAS crackfx_core)
target_include_directories(crackfx_core PUBLIC include PRIVATE src)
target_link_libraries(crackfx_core PUBLIC crackfx::base
  PRIVATE crackfx_geometry TBB::tbb embree crackfx::bullet Threads::Threads)
crackfx_target_options(crackfx_core)
