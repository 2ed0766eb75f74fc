#!/usr/bin/env python3
# Writes schema/reef.schema.json: python3 tools/gen_schema.py > schema/reef.schema.json
# (then ./build/reefc schema --markdown > schema/REFERENCE.md). The JSON is what Reef reads.
import json
from collections import OrderedDict as O

def num(desc, default=None, minimum=None, maximum=None, exmin=None, exmax=None, integer=False):
    d = O(); d["type"] = "integer" if integer else "number"; d["description"] = desc
    if minimum is not None: d["minimum"] = minimum
    if maximum is not None: d["maximum"] = maximum
    if exmin is not None: d["exclusiveMinimum"] = exmin
    if exmax is not None: d["exclusiveMaximum"] = exmax
    if default is not None: d["default"] = default
    return d
def vec3(desc, default=None):
    d = O([("$ref", "#/definitions/vec3"), ("description", desc)])
    if default is not None: d["default"] = default
    return d
def colour(desc, default=None):
    d = O([("$ref", "#/definitions/colour"), ("description", desc)])
    if default is not None: d["default"] = default
    return d
def enum(desc, values, default=None):
    d = O([("type", "string"), ("enum", values), ("description", desc)])
    if default is not None: d["default"] = default
    return d

KERNEL = enum("Field kernel: wyvill (1-s)^3 or soft_objects (Wyvill, McPheeters, Wyvill 1986).", ["wyvill", "soft_objects"], "wyvill")

def common(kind, desc):
    return O([
        ("kind", O([("const", kind), ("description", desc)])),
        ("name", O([("type", "string"), ("minLength", 1), ("maxLength", 64), ("pattern", "^[A-Za-z_][A-Za-z0-9_.-]*$"), ("description", "Name of the node: the glTF node name for a scene item, and how the tree dump refers to it.")])),
        ("transform", O([("$ref", "#/definitions/transform"), ("description", "Moves the node: scale, then rotate, then translate.")])),
        ("colour", colour("Colour of the whole subtree, as #rrggbb sRGB.")),
    ])

def node(kind, desc, props, required):
    p = common(kind, desc)
    for k, v in props.items(): p[k] = v
    return O([("type", "object"), ("description", desc), ("additionalProperties", False), ("required", ["kind"] + required), ("properties", p)])

CHILDREN = O([("type", "array"), ("items", O([("$ref", "#/definitions/node")])), ("minItems", 1), ("maxItems", 10000), ("description", "The nodes combined by this operator.")])
CHILD = O([("$ref", "#/definitions/node"), ("description", "The node this warp deforms.")])

defs = O()
defs["vec3"] = O([("type", "array"), ("items", O([("type", "number"), ("minimum", -1000000), ("maximum", 1000000)])), ("minItems", 3), ("maxItems", 3), ("description", "A point or vector [x, y, z] in the spec's units; y is up.")])
defs["range"] = O([("type", "array"), ("items", O([("type", "number")])), ("minItems", 2), ("maxItems", 2), ("description", "A closed interval [low, high].")])
defs["colour"] = O([("type", "string"), ("pattern", "^#[0-9a-fA-F]{6}$"), ("description", "An sRGB colour written #rrggbb.")])
defs["transform"] = O([("type", "object"), ("additionalProperties", False), ("description", "An affine transform: scale, then rotate about x, y, z, then translate."), ("properties", O([
    ("translate", vec3("Translation.", [0, 0, 0])),
    ("rotate", vec3("Rotation in degrees about x, then y, then z.", [0, 0, 0])),
    ("scale", O([("oneOf", [O([("type", "number"), ("exclusiveMinimum", 0), ("maximum", 1000)]), O([("type", "array"), ("items", O([("type", "number"), ("exclusiveMinimum", 0), ("maximum", 1000)])), ("minItems", 3), ("maxItems", 3)])]), ("description", "Uniform scale factor or per-axis [sx, sy, sz], each above 0 (a mirror would turn the surface inside out)."), ("default", 1)])),
]))])

prims = O()
prims["point"] = node("point", "A sphere around a skeleton point.", O([
    ("centre", vec3("The skeleton point.", [0, 0, 0])),
    ("radius", num("Surface radius: distance from the skeleton to the surface.", exmin=0, maximum=1000)),
    ("kernel", KERNEL)]), ["radius"])
prims["segment"] = node("segment", "A capsule around a line segment (the paper's line primitive).", O([
    ("a", vec3("First end of the skeleton segment.")), ("b", vec3("Second end of the skeleton segment.")),
    ("radius", num("Surface radius.", exmin=0, maximum=1000)), ("kernel", KERNEL)]), ["a", "b", "radius"])
prims["cone"] = node("cone", "A tapered segment: the offset of a round cone, so the blend band is uniform along it.", O([
    ("a", vec3("Wide end of the skeleton.")), ("b", vec3("Narrow end of the skeleton.")),
    ("radius_a", num("Surface radius at a.", exmin=0, maximum=1000)), ("radius_b", num("Surface radius at b.", exmin=0, maximum=1000)),
    ("support", num("Kernel support radius R; 0 derives it from the larger radius.", 0, minimum=0, maximum=1000)),
    ("kernel", KERNEL)]), ["a", "b", "radius_a", "radius_b"])
prims["circle"] = node("circle", "A torus: the skeleton is a circle.", O([
    ("centre", vec3("Centre of the circle.", [0, 0, 0])), ("normal", vec3("Axis of the circle.", [0, 1, 0])),
    ("ring_radius", num("Radius of the skeleton circle.", exmin=0, maximum=1000)),
    ("radius", num("Surface radius of the tube.", exmin=0, maximum=1000)), ("kernel", KERNEL)]), ["ring_radius", "radius"])
prims["disk"] = node("disk", "A rounded slab: the skeleton is a filled disk.", O([
    ("centre", vec3("Centre of the disk.", [0, 0, 0])), ("normal", vec3("Axis of the disk.", [0, 1, 0])),
    ("radius", num("Visible radius of the slab.", exmin=0, maximum=1000)),
    ("thickness", num("Visible thickness of the slab.", exmin=0, maximum=1000)), ("kernel", KERNEL)]), ["radius", "thickness"])
prims["cylinder"] = node("cylinder", "A rounded cylinder.", O([
    ("base", vec3("Centre of the bottom face.", [0, 0, 0])), ("axis", vec3("Direction from bottom to top.", [0, 1, 0])),
    ("height", num("Visible height.", exmin=0, maximum=1000)), ("radius", num("Visible radius.", exmin=0, maximum=1000)),
    ("rounding", num("Radius of the rounded edges: the distance from the skeleton to the surface.", exmin=0, maximum=1000)),
    ("kernel", KERNEL)]), ["height", "radius", "rounding"])
ops = O()
ops["sum"] = node("sum", "Sum blend: F = sum of the children's fields.", O([("children", CHILDREN)]), ["children"])
ops["ricci_blend"] = node("ricci_blend", "Ricci's super-elliptic blend (sum f^n)^(1/n): 1 is the sum, large n the union.", O([
    ("exponent", num("Blend exponent n.", 2, minimum=1, maximum=64)), ("children", CHILDREN)]), ["children"])
ops["union"] = node("union", "CSG union: the largest field.", O([("children", CHILDREN)]), ["children"])
ops["intersection"] = node("intersection", "CSG intersection: the smallest field.", O([("children", CHILDREN)]), ["children"])
ops["difference"] = node("difference", "CSG difference: the first child minus all the others.", O([("children", O(CHILDREN, minItems=2))]), ["children"])
ops["controlled_blend"] = node("controlled_blend", "Controlled blending (Guy and Wyvill 1995): the value is the largest, over the groups of mutually neighbouring children in the blend graph (its maximal cliques), of the group's sum, so children that are not neighbours never add: for edges A-B and B-C, max(A + B, B + C).", O([
    ("edges", O([("type", "array"), ("items", O([("type", "array"), ("items", O([("type", "integer"), ("minimum", 0)])), ("minItems", 2), ("maxItems", 2)])), ("default", []), ("maxItems", 100000), ("description", "Pairs [i, j] of child indices (from 0) that blend with each other.")])),
    ("children", CHILDREN)]), ["children"])
ops["precise_contact"] = node("precise_contact", "Precise contact (Cani-Gascuel): the children press together along a contact surface, with no gap and no overlap, and bulge around it.", O([
    ("band", num("Width of the bulging propagation band, in field units.", 0.2, exmin=0, maximum=0.5)),
    ("children", O(CHILDREN, minItems=2))]), ["children"])
warps = O()
warps["bend"] = node("bend", "Barr's bend of the y axis towards +z over a range of y.", O([
    ("angle", num("Total bend angle over the range, degrees.", minimum=-270, maximum=270)),
    ("range", O([("$ref", "#/definitions/range"), ("description", "The [low, high] range of y that bends; outside it the shape continues rigidly.")])),
    ("child", CHILD)]), ["angle", "range", "child"])
warps["twist"] = node("twist", "Twist about the y axis.", O([
    ("rate", num("Degrees of turn per unit of height.", minimum=-3600, maximum=3600)), ("child", CHILD)]), ["rate", "child"])
warps["taper"] = node("taper", "Taper along y: cross-sections scale by 1 + rate * y.", O([
    ("rate", num("Change of scale per unit of height.", minimum=-100, maximum=100)), ("child", CHILD)]), ["rate", "child"])

def obj(desc, props):
    return O([("type", "object"), ("additionalProperties", False), ("description", desc), ("default", {}), ("properties", props)])

stomphia = node("stomphia_coccinea", "The sea anemone Stomphia coccinea (paper, sections 3.1 and 5.1).", O([
    ("seed", num("Seed of this creature's noise, mixed with the spec's seed.", 0, minimum=0, maximum=4294967295, integer=True)),
    ("body", obj("The column, base and upper disk.", O([
        ("height", num("Height of the column from the base to the disk, cm.", 3.5, minimum=0.5, maximum=20)),
        ("base_radius", num("Radius of the adherent base, cm (about 2.5: a 5 cm base).", 2.5, minimum=0.2, maximum=20)),
        ("disk_radius", num("Radius of the upper disk, cm (about 1.5: a 3 cm disk).", 1.5, minimum=0.2, maximum=20)),
        ("column_radius", num("Radius of the column, cm; narrower than base and disk.", 1.1, minimum=0.1, maximum=20)),
        ("base_irregularity", num("Relative noise on the base outline.", 0.12, minimum=0, maximum=0.5)),
    ]))),
    ("mouth", obj("The slit mouth in the tentacle-free centre of the disk.", O([
        ("length", num("Length of the slit, cm.", 0.7, minimum=0, maximum=10)),
        ("width", num("Surface radius of the line primitive that cuts the slit, cm.", 0.12, minimum=0.01, maximum=5)),
    ]))),
    ("tentacles", obj("Tentacles placed by the modified collision-based phyllotaxis of section 5.1.", O([
        ("cycles", O([("type", "array"), ("items", O([("type", "integer"), ("minimum", 1), ("maximum", 200)])), ("minItems", 1), ("maxItems", 8), ("default", [6, 12, 18, 36]), ("description", "Tentacles per cycle, innermost first (6, 12, 18, 36 = 72; 6, 10, 16, 32 = 64).")])),
        ("divergence_angle", O([("oneOf", [O([("type", "number"), ("exclusiveMinimum", 0), ("exclusiveMaximum", 360)]), O([("const", "golden")])]), ("default", 137.5), ("description", "Angle between successive tentacles, degrees; 'golden' is the exact 137.50776...")])),
        ("length", num("Length of the outermost cycle's tentacles, cm.", 1.1, exmin=0, maximum=10)),
        ("inner_length", num("Length of the innermost cycle's tentacles, cm (the paper: up to 1.5).", 1.4, exmin=0, maximum=10)),
        ("base_radius", num("Surface radius at a tentacle's base, cm.", 0.1, exmin=0, maximum=2)),
        ("tip_radius", num("Surface radius at a tentacle's tip, cm.", 0.035, exmin=0, maximum=2)),
        ("tip_fraction", num("Fraction of the length taken by the tip, the second layer.", 0.3, minimum=0.05, maximum=0.9)),
        ("irregularity", num("Relative noise on length, radius and angle; outer cycles get more.", 0.12, minimum=0, maximum=0.5)),
        ("margin_bend", num("Bend of the outer cycles down over the margin, degrees.", 120, minimum=0, maximum=180)),
        ("inner_bend", num("Bend of the innermost cycle inward over the disk, degrees.", 70, minimum=0, maximum=180)),
        ("random_bend", num("Largest random bend of the middle cycles, degrees.", 45, minimum=0, maximum=180)),
    ]))),
    ("bend", obj("A global bend of the whole anemone (figure 8), above the tentacles.", O([
        ("angle", num("Bend angle over the column, degrees (0: upright; figure 8: 270).", 0, minimum=-270, maximum=270)),
        ("radius", num("Radius of curvature of the bent column, cm; 0: the tightest curl that never folds it (1.4 column radii). "
                       "A wider curl holds the crown clear of the column.", 0, minimum=0, maximum=1000)),
        ("turn", num("Bend of the top of the column aside (towards +x), degrees, before the curl: a crown curled through "
                     "270 degrees then looks past the column instead of at it.", 0, minimum=-180, maximum=180)),
    ]))),
    ("colours", obj("The palette of section 3.1.", O([
        ("column", colour("Column: pale orange.", "#f5c9a6")),
        ("column_patch", colour("Irregular patches on the column.", "#e5662e")),
        ("disk", colour("Upper disk: translucent pale.", "#f2ddc8")),
        ("disk_patch", colour("Patches on the disk.", "#ea7a3a")),
        ("tentacle", colour("Tentacles: white or transparent.", "#f7f3ec")),
        ("ring", colour("The two rings around each tentacle.", "#e4572e")),
        ("spot", colour("The small spot at each tentacle's base.", "#ffffff")),
        ("mouth", colour("Inside of the mouth slit.", "#b8482a")),
    ]))),
]), [])

def varnum(desc, default, minimum, maximum):
    fixed = O([("type", "number"), ("minimum", minimum), ("maximum", maximum)])
    rng = O([("type", "object"), ("additionalProperties", False), ("required", ["min", "max"]), ("properties", O([
        ("min", O([("type", "number"), ("minimum", minimum), ("maximum", maximum), ("description", "Low end of the range.")])),
        ("max", O([("type", "number"), ("minimum", minimum), ("maximum", maximum), ("description", "High end of the range.")]))]))])
    return O([("oneOf", [fixed, rng]), ("default", default), ("description", desc + " A number, or {min, max} for a seeded random draw.")])

BROWNS = ["#5b3a29", "#7a4a2e", "#8e5a3c", "#a0663f", "#6b4226", "#b07850"]
dermasterias = node("dermasterias_imbricata", "The leather star Dermasterias imbricata (paper, sections 3.2 and 5.2).", O([
    ("seed", num("Seed of this creature's randomness, mixed with the spec's seed: one spec and a list of seeds give a family of stars.", 0, minimum=0, maximum=4294967295, integer=True)),
    ("arms", obj("The arms: cone primitives in the X-Z plane on a circle.", O([
        ("count", num("Number of arms (usually 5).", 5, minimum=3, maximum=12, integer=True)),
        ("length", varnum("Length of an arm from the centre to its tip, cm (up to 12).", 10, 2, 30)),
        ("lengths", O([("type", "array"), ("items", O([("type", "number"), ("minimum", 2), ("maximum", 30)])), ("maxItems", 12), ("default", []), ("description", "Per-arm lengths, cm; when given, one per arm, overriding length.")])),
        ("angles", O([("type", "array"), ("items", O([("type", "number"), ("minimum", -360), ("maximum", 360)])), ("maxItems", 12), ("default", []), ("description", "Per-arm angles in degrees, as measured from a picture; when given, one per arm. Regular by default.")])),
        ("base_radius", varnum("Surface radius of an arm where it leaves the disk, cm.", 2.3, 0.3, 8)),
        ("tip_radius", varnum("Surface radius at an arm's tip, cm.", 0.7, 0.1, 4)),
        ("flatten", varnum("Height of an arm's cross-section over its width.", 0.6, 0.3, 1)),
        ("tip_lift", varnum("How far the tips turn upward, degrees.", 25, 0, 80)),
        ("bend", varnum("Sideways bend of each leg, degrees (figure 13: slightly bent).", 0, -60, 60)),
        ("webbing", varnum("Webbing between the arms, 0 (none) to 1.", 0.35, 0, 1)),
    ]))),
    ("disk", obj("The large, high central disk.", O([
        ("radius", varnum("Radius of the disk, cm.", 4.0, 1, 15)),
        ("height", varnum("Thickness of the disk, cm (about a third of its diameter).", 2.6, 0.5, 10)),
    ]))),
    ("bumps", obj("Point primitives over the skin (figure 12), or a few at the centre (figure 13).", O([
        ("layout", enum("grid: a grid over every arm; centre: a few at random angles and radii near the centre; none.", ["grid", "centre", "none"], "grid")),
        ("density", varnum("Bumps per square cm of arm surface (grid layout).", 2.5, 0.05, 8)),
        ("count", num("Number of bumps (centre layout).", 14, minimum=0, maximum=500, integer=True)),
        ("radius", varnum("Surface radius of a bump, cm.", 0.3, 0.05, 2)),
        ("inset", varnum("Largest random push into the surface, as a fraction of the bump radius; beyond 1 a bump disappears.", 1.3, 0, 3)),
    ]))),
    ("colours", obj("Mottled reddish-brown to orange skin with grey-rimmed blotches; bumps from a palette of browns.", O([
        ("skin", colour("Base colour of the skin: orange.", "#c96a34")),
        ("blotch", colour("Reddish-brown blotches.", "#8a3b22")),
        ("outline", colour("The grey rim of each blotch.", "#8e9399")),
        ("palette", O([("type", "array"), ("items", O([("$ref", "#/definitions/colour")])), ("minItems", 1), ("maxItems", 32), ("default", BROWNS), ("description", "Colours a bump is drawn from (the paper: six browns found on the star).")])),
    ]))),
]), [])

kinds = list(prims) + list(ops) + list(warps) + ["stomphia_coccinea", "dermasterias_imbricata"]
alls = []
for name, d in list(prims.items()) + list(ops.items()) + list(warps.items()) + [("stomphia_coccinea", stomphia), ("dermasterias_imbricata", dermasterias)]:
    defs[name] = d
    alls.append(O([("if", O([("properties", O([("kind", O([("const", name)]))])), ("required", ["kind"])])), ("then", O([("$ref", "#/definitions/" + name)]))]))
defs["node"] = O([("type", "object"), ("description", "A scene node: a creature or a raw BlobTree node, selected by 'kind'."), ("required", ["kind"]),
    ("properties", O([("kind", O([("type", "string"), ("enum", kinds), ("description", "What the node is.")]))])), ("allOf", alls)])

schema = O([
    ("$schema", "http://json-schema.org/draft-07/schema#"),
    ("$id", "https://reef.invalid/schema/reef.schema.json"),
    ("title", "Reef creature spec"),
    ("description", "A Reef spec: creatures and raw BlobTree nodes, compiled to a manifold glTF."),
    ("type", "object"), ("additionalProperties", False), ("required", ["version", "scene"]),
    ("properties", O([
        ("$schema", O([("type", "string"), ("description", "Where editors find this schema.")])),
        ("version", O([("const", 1), ("description", "Spec format version; 1 is the only one.")])),
        ("units", enum("Length unit of every size in the spec; the glTF is always in metres.", ["mm", "cm", "m"], "cm")),
        ("seed", num("Seed of all noise and randomness: the same seed gives the same model.", 1, minimum=0, maximum=4294967295, integer=True)),
        ("mesh", obj("How finely to mesh.", O([
            ("quality", enum("Preset: draft, preview or final.", ["draft", "preview", "final"], "preview")),
            ("surface_error", num("Largest facet distance from the surface, as a fraction of the model's bounding-box diagonal; overrides the preset.", minimum=0.00005, maximum=0.05)),
            ("facet_size", num("Largest triangle circumradius, as a fraction of the diagonal; overrides the preset.", minimum=0.001, maximum=0.5)),
            ("facet_angle", num("Smallest triangle angle, degrees; overrides the preset.", minimum=5, maximum=30)),
            ("max_triangles", num("Triangle budget per scene item; a larger mesh is an error.", 5000000, minimum=100, maximum=50000000, integer=True)),
            ("bounds", O([("type", "object"), ("additionalProperties", False), ("required", ["min", "max"]),
                          ("description", "The box every scene item's surface must lie in, in the spec's units; a surface reaching outside it is an error."),
                          ("properties", O([("min", vec3("The box's lowest corner.")), ("max", vec3("The box's highest corner."))]))])),
        ]))),
        ("output", obj("What the glTF holds.", O([
            ("transmission", O([("type", "boolean"), ("default", False), ("description", "Add KHR_materials_transmission, for translucent tissue.")])),
            ("roughness", num("PBR roughness of the wet skin.", 0.45, minimum=0, maximum=1)),
        ]))),
        ("scene", O([("type", "array"), ("minItems", 1), ("maxItems", 64), ("items", O([("$ref", "#/definitions/node")])), ("description", "The scene items; each is meshed on its own into one glTF node.")])),
        ("timeline", O([("type", "object"), ("additionalProperties", False), ("required", ["phases"]),
            ("description", "An animation: named phases one after another, and tracks of keyframes that drive numeric spec parameters. Each frame is the spec with its keyed values applied, meshed like any spec; the glTF plays the frames as a flipbook, one animation per phase and one for the whole."),
            ("properties", O([
                ("name", O([("type", "string"), ("minLength", 1), ("maxLength", 64), ("pattern", "^[A-Za-z_][A-Za-z0-9_.-]*$"), ("default", "whole"), ("description", "Name of the glTF animation that plays every phase.")])),
                ("fps", num("Frames per second: a frame is meshed at every 1/fps seconds, from 0 to the end.", 4, exmin=0, maximum=60)),
                ("phases", O([("type", "array"), ("minItems", 1), ("maxItems", 64), ("description", "The phases in order; each is one glTF animation named after it."),
                    ("items", O([("type", "object"), ("additionalProperties", False), ("required", ["name", "duration"]), ("description", "A named stretch of the timeline."), ("properties", O([
                        ("name", O([("type", "string"), ("minLength", 1), ("maxLength", 64), ("pattern", "^[A-Za-z_][A-Za-z0-9_.-]*$"), ("description", "Name of the phase and of its glTF animation.")])),
                        ("duration", num("Length of the phase, seconds: a whole number of frames.", exmin=0, maximum=3600)),
                    ]))]))])),
                ("tracks", O([("type", "array"), ("maxItems", 1000), ("default", []), ("description", "Keyframed parameters; at most one track per parameter."),
                    ("items", O([("type", "object"), ("additionalProperties", False), ("required", ["pointer", "keys"]), ("description", "The keyframes of one numeric parameter."), ("properties", O([
                        ("pointer", O([("type", "string"), ("pattern", "^(/[^/]*)+$"), ("description", "JSON pointer to the numeric parameter this track drives, e.g. /scene/0/body/height or /scene/1/transform/translate/0. Keyed values must lie in that parameter's range at every frame.")])),
                        ("interpolation", enum("Between keys: linear, step (hold until the next key) or smooth (ease in and out).", ["linear", "step", "smooth"], "linear")),
                        ("keys", O([("type", "array"), ("minItems", 1), ("maxItems", 10000), ("description", "Keys in rising time; before the first and after the last the value holds."),
                            ("items", O([("type", "object"), ("additionalProperties", False), ("required", ["time", "value"]), ("description", "One keyframe."), ("properties", O([
                                ("time", num("Time of the key from the start of the timeline, seconds.", minimum=0, maximum=3600)),
                                ("value", num("The parameter's value at that time, in its own units.")),
                            ]))]))])),
                    ]))]))])),
            ]))])),
    ])),
    ("definitions", defs),
])
print(json.dumps(schema, indent=2))
