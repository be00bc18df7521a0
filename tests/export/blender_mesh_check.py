# Runs inside Blender (blender -b --factory-startup --python blender_mesh_check.py -- IN OUT):
# imports exported meshes with Blender's own importers and reports their world-space bounds.
#   IN:  {"files": [path, ...], "picture": optional {"path": PNG, "camera": GLB, "frame": F,
#         "fps": N, "resolution": [W, H], "sun": the light's direction of travel in Blender's world}}
#   OUT: {path: {"low": [x, y, z], "high": [x, y, z], and for a mesh "vertices", "faces",
#         "color_attributes", for a volume "grids"}, ...}
# With "picture", the first file is rendered with Cycles through the exported camera, its vertex
# colours as the base colour, lit by a sun (docs/export.md).
import json
import sys

import bpy
import numpy
from mathutils import Vector

# Debian 12's Blender 3.4 glTF importer still says np.bool, which Debian 12's NumPy 1.24 removed:
# its mesh import fails without the old alias (docs/export.md, "Into Blender").
if not hasattr(numpy, "bool"):
    numpy.bool = bool

args = sys.argv[sys.argv.index("--") + 1:]
with open(args[0]) as f:
    request = json.load(f)


def import_file(path):
    before = set(bpy.context.scene.objects)
    if path.endswith(".vdb"):
        bpy.ops.object.volume_import(filepath=path)
        return [o for o in bpy.context.scene.objects if o not in before and o.type == "VOLUME"]
    if path.endswith(".ply"):
        bpy.ops.import_mesh.ply(filepath=path)
    elif path.endswith(".obj"):
        bpy.ops.wm.obj_import(filepath=path)
    else:
        bpy.ops.import_scene.gltf(filepath=path)
    return [o for o in bpy.context.scene.objects if o not in before and o.type == "MESH"]


result = {}
for path in request["files"]:
    bpy.ops.wm.read_factory_settings(use_empty=True)
    objects = import_file(path)
    if len(objects) != 1:
        sys.exit("expected one mesh in %s, found %d" % (path, len(objects)))
    obj = objects[0]
    if obj.type == "VOLUME":
        obj.data.grids.load()
        grids = [g.name for g in obj.data.grids]
        corners = [obj.matrix_world @ Vector(c) for c in obj.bound_box]
        info = {"grids": grids, "is_level_set": [g.data_type for g in obj.data.grids]}
    else:
        corners = [obj.matrix_world @ Vector(v.co) for v in obj.data.vertices]
        attributes = obj.data.color_attributes
        info = {"vertices": len(obj.data.vertices), "faces": len(obj.data.polygons),
                "color_attributes": [a.name for a in attributes],
                # linear RGB, whatever the attribute stores
                "first_color": list(attributes[0].data[0].color)[:3] if len(attributes) else None}
    info["low"] = [min(c[k] for c in corners) for k in range(3)]
    info["high"] = [max(c[k] for c in corners) for k in range(3)]
    result[path] = info

picture = request.get("picture")
if picture:
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    scene.render.fps = picture["fps"]
    scene.render.resolution_x, scene.render.resolution_y = picture["resolution"]
    scene.render.resolution_percentage = 100
    obj = import_file(request["files"][0])[0]
    material = bpy.data.materials.new("albedo")
    material.use_nodes = True
    nodes = material.node_tree.nodes
    attribute = nodes.new("ShaderNodeVertexColor")
    attribute.layer_name = obj.data.color_attributes[0].name
    material.node_tree.links.new(attribute.outputs["Color"], nodes["Principled BSDF"].inputs["Base Color"])
    nodes["Principled BSDF"].inputs["Roughness"].default_value = 0.6
    obj.data.materials.clear()
    obj.data.materials.append(material)
    bpy.ops.import_scene.gltf(filepath=picture["camera"])
    scene.camera = [o for o in scene.objects if o.type == "CAMERA"][0]
    scene.frame_set(picture["frame"])
    sun = bpy.data.objects.new("sun", bpy.data.lights.new("sun", "SUN"))
    sun.data.energy = 4
    sun.rotation_euler = Vector(picture["sun"]).to_track_quat("-Z", "Y").to_euler()  # travelling along it
    scene.collection.objects.link(sun)
    scene.world = bpy.data.worlds.new("sky")
    scene.world.use_nodes = True
    scene.world.node_tree.nodes["Background"].inputs["Strength"].default_value = 0.3
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.samples = 32
    scene.cycles.use_denoising = False
    scene.view_settings.view_transform = "Standard"  # sRGB, as our PNG
    scene.render.image_settings.file_format = "PNG"
    scene.render.filepath = picture["path"]
    bpy.ops.render.render(write_still=True)

with open(args[1], "w") as f:
    json.dump(result, f)
