# The Blender side of the comparison (bench/blender/compare.sh): the same job as the crackfx shot,
# done the way a Blender artist would: a flat object (the house demo's proportions: a slab 1 unit
# deep standing on a ground plane) broken into CELLS pieces with the Cell Fracture add-on, a
# rigid-body simulation baked over FRAMES frames, rendered with Workbench at WIDTHxHEIGHT with
# shadows to OpenEXR (half, ZIP, like crackfx's default output).
#   blender -b --factory-startup -P shot.py -- OUT_DIR CELLS FRAMES WIDTH HEIGHT
# Prints one line per stage, "stage NAME SECONDS", measured inside Blender.
import sys
import time

import addon_utils
import bpy

args = sys.argv[sys.argv.index("--") + 1:]
out_dir, cells, frames, width, height = args[0], int(args[1]), int(args[2]), int(args[3]), int(args[4])


def stage(name, start):
    print(f"stage {name} {time.perf_counter() - start:.3f}", flush=True)


def empty_scene():
    bpy.ops.object.select_all(action="SELECT")
    bpy.ops.object.delete()
    scene = bpy.context.scene
    scene.frame_start, scene.frame_end = 0, frames - 1
    return scene


def add_object():
    # A slab 6 wide, 4.5 high, 0.3 deep, resting on the ground, hit by gravity alone after a
    # small push, as the cartoon object leaves its plate.
    bpy.ops.mesh.primitive_cube_add(size=1, location=(0, 0, 2.3))
    slab = bpy.context.active_object
    slab.scale = (6, 0.3, 4.5)
    bpy.ops.object.transform_apply(scale=True)
    bpy.ops.object.particle_system_add()
    settings = slab.particle_systems[0].settings
    settings.count = cells
    settings.frame_start = settings.frame_end = 0
    settings.emit_from = "VOLUME"
    settings.distribution = "RAND"
    slab.particle_systems[0].seed = 1
    return slab


def fracture(slab):
    addon_utils.enable("object_fracture_cell", default_set=True)
    bpy.ops.object.select_all(action="DESELECT")
    slab.select_set(True)
    bpy.context.view_layer.objects.active = slab
    bpy.ops.object.add_fracture_cell_objects(source={"PARTICLE_OWN"}, source_limit=cells,
                                             source_noise=0.0, use_smooth_faces=False,
                                             use_remove_original=True, use_recenter=True,
                                             margin=0.001)
    # The add-on keeps the original in this version whatever use_remove_original says.
    pieces = [o for o in bpy.context.scene.objects if o.type == "MESH" and o is not slab]
    bpy.data.objects.remove(slab, do_unlink=True)
    return pieces


def simulate(pieces, scene):
    bpy.ops.mesh.primitive_plane_add(size=60, location=(0, 0, 0))
    ground = bpy.context.active_object
    bpy.ops.rigidbody.world_add()
    scene.rigidbody_world.point_cache.frame_start = 0
    scene.rigidbody_world.point_cache.frame_end = frames - 1
    bpy.ops.object.select_all(action="DESELECT")
    for p in pieces:
        p.select_set(True)
    bpy.context.view_layer.objects.active = pieces[0]
    bpy.ops.rigidbody.objects_add(type="ACTIVE")
    bpy.ops.object.select_all(action="DESELECT")
    ground.select_set(True)
    bpy.context.view_layer.objects.active = ground
    bpy.ops.rigidbody.objects_add(type="PASSIVE")
    override = {"scene": scene, "point_cache": scene.rigidbody_world.point_cache}
    with bpy.context.temp_override(**override):
        bpy.ops.ptcache.bake(bake=True)


def render(scene):
    bpy.ops.object.camera_add(location=(0, -22, 4), rotation=(1.45, 0, 0))
    scene.camera = bpy.context.active_object
    bpy.ops.object.light_add(type="SUN", location=(4, -4, 10))
    scene.render.engine = "BLENDER_WORKBENCH"
    scene.display.shading.show_shadows = True
    scene.render.resolution_x, scene.render.resolution_y = width, height
    scene.render.resolution_percentage = 100
    scene.render.image_settings.file_format = "OPEN_EXR"
    scene.render.image_settings.color_depth = "16"
    scene.render.image_settings.exr_codec = "ZIP"
    scene.render.image_settings.color_mode = "RGBA"
    scene.render.film_transparent = True
    scene.render.filepath = out_dir + "/b.####"
    bpy.ops.render.render(animation=True)


scene = empty_scene()
t = time.perf_counter()
pieces = fracture(add_object())
stage("fracture", t)
print(f"pieces {len(pieces)}", flush=True)
t = time.perf_counter()
simulate(pieces, scene)
stage("bake", t)
t = time.perf_counter()
render(scene)
stage("render", t)
