# crackfx::core: the effect's stages as pure functions over plain structs. No OFX, no file I/O, no
# environment: the plug-in gives it the simulation store and the ray tracer's setting.
# src/ has one folder per stage of the pipeline (the README's Development section lists them);
# sources are listed by name (tests/core/check_sources_listed.sh checks that none is left out).
# Heavy headers stay inside: CGAL code lives in src/cells/cgal/ (its own target, linked PRIVATE,
# so -frounding-math does not spread); Embree (src/render/) and Bullet (src/simulation/) are
# PRIVATE dependencies.

# crackfx::base: the vocabulary the effect and the host share (Status, Image, stage timings, the
# memory a process may use, and the header-only hashes of rng.h),
# so that the host links this and not the effect.
add_library(crackfx_base STATIC
  src/common/image.cpp
  src/common/memory_limit.cpp
  src/common/profile.cpp)
add_library(crackfx::base ALIAS crackfx_base)
target_include_directories(crackfx_base PUBLIC include)
crackfx_target_options(crackfx_base)

add_library(crackfx_geometry STATIC
  src/cells/cgal/voronoi_arrangement.cpp
  src/cells/cgal_anchor.cpp)
target_include_directories(crackfx_geometry PUBLIC include PRIVATE src)
target_link_libraries(crackfx_geometry PRIVATE CGAL::CGAL)
crackfx_target_options(crackfx_geometry)

add_library(crackfx_core STATIC
  # common/: what every stage uses
  src/common/geometry.cpp
  src/common/parallel.cpp
  src/common/raster.cpp
  # layers/: stage 1: front and back halves, outline band, clean background
  src/layers/layers.cpp
  src/layers/matte_gap.cpp
  src/layers/outline_band.cpp
  src/layers/painted_shadow.cpp
  src/layers/partial_cover.cpp
  src/layers/pinholes.cpp
  src/layers/push_pull.cpp
  src/layers/row_fill.cpp
  src/layers/texture_fill.cpp
  # contours/: mattes traced into polygons
  src/contours/contours.cpp
  # cells/: Voronoi sites and cells
  src/cells/cells.cpp
  src/cells/block_cover.cpp
  src/cells/sites.cpp
  # cracks/: crack timing, strokes, the crack frame
  src/cracks/crack_composite.cpp
  src/cracks/crack_draw.cpp
  src/cracks/crack_state.cpp
  src/cracks/crack_timing.cpp
  # scene/: the cached crack model, its keys and hashes
  src/scene/input_hash.cpp
  src/scene/scene_build.cpp
  src/scene/scene_cache.cpp
  src/scene/scene_keys.cpp
  # fragments/: 3D pieces, poses, release
  src/fragments/fragments.cpp
  src/fragments/pose.cpp
  src/fragments/release.cpp
  src/fragments/release_cracks.cpp
  src/fragments/triangulate.cpp
  # simulation/: Bullet run, cache and timeline
  src/simulation/sim_cache.cpp
  src/simulation/sim_dispatch.cpp
  src/simulation/sim_ground.cpp
  src/simulation/sim_shapes.cpp
  src/simulation/sim_world.cpp
  src/simulation/simulation.cpp
  # camera/: the camera from the ground handles
  src/camera/camera.cpp
  src/camera/camera_solve.cpp
  src/camera/horizon_find.cpp
  # render/: the fracture renderer (Embree)
  src/render/render.cpp
  src/render/render_bvh.cpp
  src/render/render_frame.cpp
  src/render/render_pixels.cpp
  src/render/render_shade.cpp
  src/render/render_shadow.cpp
  src/render/render_test_scene.cpp
  src/render/render_trace.cpp
  # effect/: the frame, the fracture phase, baking
  src/effect/bake.cpp
  src/effect/cracked_texture_cache.cpp
  src/effect/effect.cpp
  src/effect/fracture_model.cpp
  src/effect/fracture_phase.cpp
  src/effect/frame_poses.cpp
  src/effect/inverted_matte.cpp
  src/effect/see_through.cpp
  src/effect/swapped_halves.cpp
  src/effect/small_pieces.cpp
  src/effect/output_packing.cpp
  src/effect/plate_horizon.cpp
  src/effect/still_frame.cpp
  # views/: the View pictures
  src/views/ground_view.cpp
  src/views/views.cpp)
add_library(crackfx::core ALIAS crackfx_core)
target_include_directories(crackfx_core PUBLIC include PRIVATE src)
target_link_libraries(crackfx_core PUBLIC crackfx::base
  PRIVATE crackfx_geometry TBB::tbb embree crackfx::bullet Threads::Threads)
crackfx_target_options(crackfx_core)
