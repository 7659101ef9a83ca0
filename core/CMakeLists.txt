# crackfx::core: the effect's stages as pure functions over plain structs. No OFX, no file I/O, no
# environment: the plug-in gives it the simulation store and the ray tracer's setting.
# Heavy headers stay inside: CGAL code lives in src/cgal/ (its own target, linked PRIVATE, so
# -frounding-math does not spread); Embree and Bullet are PRIVATE dependencies.

# crackfx::base: the vocabulary the effect and the host share (Status, Image, stage timings, the
# memory a process may use, and the header-only hashes of rng.h),
# so that the host links this and not the effect.
add_library(crackfx_base STATIC src/image.cpp src/memory_limit.cpp src/profile.cpp)
add_library(crackfx::base ALIAS crackfx_base)
target_include_directories(crackfx_base PUBLIC include)
crackfx_target_options(crackfx_base)

add_library(crackfx_geometry STATIC
  src/cgal/voronoi_arrangement.cpp
  src/cgal_anchor.cpp)
target_include_directories(crackfx_geometry PUBLIC include PRIVATE src)
target_link_libraries(crackfx_geometry PRIVATE CGAL::CGAL)
crackfx_target_options(crackfx_geometry)

add_library(crackfx_core STATIC
  src/camera.cpp
  src/camera_solve.cpp
  src/cells.cpp
  src/contours.cpp
  src/crack_draw.cpp
  src/crack_timing.cpp
  src/bake.cpp
  src/effect.cpp
  src/fracture_phase.cpp
  src/fragments.cpp
  src/geometry.cpp
  src/ground_view.cpp
  src/layers.cpp
  src/outline_band.cpp
  src/painted_shadow.cpp
  src/parallel.cpp
  src/pose.cpp
  src/push_pull.cpp
  src/raster.cpp
  src/release.cpp
  src/release_cracks.cpp
  src/render.cpp
  src/render_bvh.cpp
  src/render_frame.cpp
  src/render_pixels.cpp
  src/render_shade.cpp
  src/render_shadow.cpp
  src/render_test_scene.cpp
  src/render_trace.cpp
  src/row_fill.cpp
  src/scene.cpp
  src/sim_cache.cpp
  src/sim_ground.cpp
  src/sim_shapes.cpp
  src/sim_world.cpp
  src/simulation.cpp
  src/sites.cpp
  src/triangulate.cpp
  src/views.cpp)
add_library(crackfx::core ALIAS crackfx_core)
target_include_directories(crackfx_core PUBLIC include PRIVATE src)
target_link_libraries(crackfx_core PUBLIC crackfx::base
  PRIVATE crackfx_geometry TBB::tbb embree crackfx::bullet Threads::Threads)
crackfx_target_options(crackfx_core)
