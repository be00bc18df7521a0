# Runs inside Blender (blender -b --factory-startup --python blender_camera_check.py -- IN OUT):
# imports an exported camera as a user would, with Blender's own glTF importer or its Nuke
# .chan add-on, and projects world points through it at given frames.
#   IN:  {"file": path, "fps": 12, "resolution": [W, H], "frames": {"0": [[x, y, z], ...], ...}}
#        with the points in Blender's world.
#   OUT: {"0": [[px, py], ...], ...}: pixel positions, x right and y down from the top-left corner.
# With "picture": {"path": PNG, "frame": F, "points": [[x, y, z], ...], "radius": R} in IN, it also
# renders small glowing spheres at those points through the imported camera with Cycles, on a
# transparent background (docs/export.md composites it over our frame).
import json
import sys

import addon_utils
import bpy
from bpy_extras.object_utils import world_to_camera_view
from mathutils import Vector

args = sys.argv[sys.argv.index("--") + 1:]
with open(args[0]) as f:
    request = json.load(f)

bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.render.fps = request["fps"]
scene.render.fps_base = 1
width, height = request["resolution"]
scene.render.resolution_x = width
scene.render.resolution_y = height
scene.render.resolution_percentage = 100

path = request["file"]
if path.endswith(".chan"):
    addon_utils.enable("io_anim_nuke_chan")
    bpy.ops.object.camera_add()
    camera = bpy.context.active_object
    # The sensor's aspect is the image's: the add-on sets the vertical field of view with a
    # horizontal sensor fit.
    bpy.ops.import_scene.import_chan(filepath=path, rotation_order="ZXY", z_up=True, sensor_width=36.0,
                                     sensor_height=36.0 * height / width)
else:
    bpy.ops.import_scene.gltf(filepath=path)
    cameras = [o for o in scene.objects if o.type == "CAMERA"]
    if len(cameras) != 1:
        sys.exit("expected one camera in %s, found %d" % (path, len(cameras)))
    camera = cameras[0]
scene.camera = camera

result = {}
for frame, points in request["frames"].items():
    scene.frame_set(int(frame))
    projected = []
    for p in points:
        ndc = world_to_camera_view(scene, camera, Vector(p))
        projected.append([ndc.x * width, (1.0 - ndc.y) * height])
    result[frame] = projected
with open(args[1], "w") as f:
    json.dump(result, f)

picture = request.get("picture")
if picture:
    scene.frame_set(picture["frame"])
    material = bpy.data.materials.new("marker")
    material.use_nodes = True
    nodes = material.node_tree.nodes
    nodes.clear()
    emission = nodes.new("ShaderNodeEmission")
    emission.inputs["Color"].default_value = (0.0, 0.6, 1.0, 1.0)
    emission.inputs["Strength"].default_value = 3.0
    out = nodes.new("ShaderNodeOutputMaterial")
    material.node_tree.links.new(emission.outputs["Emission"], out.inputs["Surface"])
    for p in picture["points"]:
        bpy.ops.mesh.primitive_uv_sphere_add(radius=picture["radius"], location=p, segments=16, ring_count=8)
        bpy.context.active_object.data.materials.append(material)
    scene.world = bpy.data.worlds.new("none")
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.samples = 16
    scene.cycles.use_denoising = False
    scene.render.film_transparent = True
    scene.render.image_settings.file_format = "PNG"
    scene.render.image_settings.color_mode = "RGBA"
    scene.render.filepath = picture["path"]
    bpy.ops.render.render(write_still=True)
