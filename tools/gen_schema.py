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
        ("material", O([("$ref", "#/definitions/material"), ("description", "Material of the whole subtree, a part of its own in the glTF (a primitive with this material); untagged parts take the wet skin.")])),
    ])

# A scene item's piece count. No default: one would be filled into nested nodes too, where
# the compiler refuses the key.
PIECES = O([("$ref", "#/definitions/pieces"),
    ("description", "Scene items only: how many separate pieces the item's mesh must have, or any. Without it a raw item "
                    "may mesh to any number of pieces; with a number, any other count is an error. Refused on a node nested in an item.")])
CREATURE_PIECES = O([("const", 1), ("description", "A creature is always one piece: only 1 is accepted, and a creature that falls apart is an error without it.")])

def node(kind, desc, props, required, pieces=PIECES):
    p = common(kind, desc)
    for k, v in props.items(): p[k] = v
    p["pieces"] = pieces
    return O([("type", "object"), ("description", desc), ("additionalProperties", False), ("required", ["kind"] + required), ("properties", p)])

CHILDREN = O([("type", "array"), ("items", O([("$ref", "#/definitions/node")])), ("minItems", 1), ("maxItems", 10000), ("description", "The nodes combined by this operator.")])
CHILD = O([("$ref", "#/definitions/node"), ("description", "The node this warp deforms.")])

defs = O()
defs["vec3"] = O([("type", "array"), ("items", O([("type", "number"), ("minimum", -1000000), ("maximum", 1000000)])), ("minItems", 3), ("maxItems", 3), ("description", "A point or vector [x, y, z] in the spec's units; y is up.")])
defs["range"] = O([("type", "array"), ("items", O([("type", "number")])), ("minItems", 2), ("maxItems", 2), ("description", "A closed interval [low, high].")])
defs["colour"] = O([("type", "string"), ("pattern", "^#[0-9a-fA-F]{6}$"), ("description", "An sRGB colour written #rrggbb.")])
defs["pieces"] = O([("oneOf", [O([("type", "integer"), ("minimum", 1), ("maximum", 10000)]), O([("const", "any")])]), ("description", "A number of separate pieces, from 1, or any.")])
defs["transform"] = O([("type", "object"), ("additionalProperties", False), ("description", "An affine transform: scale, then rotate about x, y, z, then translate."), ("properties", O([
    ("translate", vec3("Translation.", [0, 0, 0])),
    ("rotate", vec3("Rotation in degrees about x, then y, then z.", [0, 0, 0])),
    ("scale", O([("oneOf", [O([("type", "number"), ("exclusiveMinimum", 0), ("maximum", 1000)]), O([("type", "array"), ("items", O([("type", "number"), ("exclusiveMinimum", 0), ("maximum", 1000)])), ("minItems", 3), ("maxItems", 3)])]), ("description", "Uniform scale factor or per-axis [sx, sy, sz], each above 0 (a mirror would turn the surface inside out)."), ("default", 1)])),
]))])

defs["material"] = O([("type", "object"), ("additionalProperties", False), ("required", ["name"]),
    ("description", "A part's surface material. Each triangle takes the material of the part that dominates the field at its centre; the parts together stay one closed surface. Translucency is written with KHR_materials_transmission, KHR_materials_volume and KHR_materials_ior, which viewers without them ignore (they draw the base colour, opaque)."),
    ("properties", O([
    ("name", O([("type", "string"), ("minLength", 1), ("maxLength", 64), ("pattern", "^[A-Za-z_][A-Za-z0-9_.-]*$"), ("description", "Name of the glTF material.")])),
    ("transmission", num("Fraction of light that passes through the surface: 0 opaque, 1 clear as glass (KHR_materials_transmission).", 0, minimum=0, maximum=1)),
    ("thickness", num("Thickness of the part's volume, in the spec's units (KHR_materials_volume): about a tentacle's diameter; 0 a thin wall.", 0, minimum=0, maximum=1000)),
    ("ior", num("Index of refraction (KHR_materials_ior); soft tissue is about 1.37.", 1.5, minimum=1, maximum=3)),
    ("roughness", num("PBR roughness of the part; unset: the output's roughness.", minimum=0, maximum=1)),
    ("attenuation_colour", colour("The colour white light turns to after attenuation_distance inside the volume.")),
    ("attenuation_distance", num("Distance inside the volume, in the spec's units, after which light has the attenuation colour; unset: no attenuation.", exmin=0, maximum=1000000)),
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

# Patterns: expanded at lowering into ordinary nodes, one per copy of `child`.
TEMPLATE = O([("$ref", "#/definitions/node"), ("description", "The node copied: each copy is placed by the pattern and may vary (see vary).")])
VARY = O([("type", "array"), ("maxItems", 64), ("default", []),
          ("description", "Per-copy variation of the template's numeric fields, from Reef's seeded generator: the same seed gives the same copies."),
          ("items", O([("type", "object"), ("additionalProperties", False), ("required", ["field"]),
                       ("description", "One numeric field of the template and how it varies: {min, max} draws a value per copy; {noise, frequency} adds coherent noise over the copies' positions."),
                       ("properties", O([
                           ("field", O([("type", "string"), ("pattern", "^/"), ("minLength", 2), ("maxLength", 256), ("description", "JSON pointer into the template to a number, e.g. /radius or /b/1.")])),
                           ("min", num("Low end of the per-copy draw.", minimum=-1000000, maximum=1000000)),
                           ("max", num("High end of the per-copy draw.", minimum=-1000000, maximum=1000000)),
                           ("noise", num("Amplitude of coherent noise added to the template's value.", minimum=0, maximum=1000000)),
                           ("frequency", num("Frequency of the noise over the copies' positions, per unit length.", 1, exmin=0, maximum=1000)),
                       ]))]))])
def join(with_base):
    values = ["sum", "union"] + (["controlled"] if with_base else [])
    desc = "How copies join: sum (they blend with each other), union (they never blend)" + (
        ", or controlled: each copy blends with the node it sits on and never with another copy (controlled blending with the graph on-copy, which is the sum of on and the union of the copies)." if with_base else ".")
    return enum(desc, values, "union")
ON = O([("$ref", "#/definitions/node"), ("description", "The node the copies sit on: they are moved onto its surface by surface search. It is part of the pattern's result.")])
SEED = num("Seed of this pattern's randomness, mixed with the spec's seed.", 0, minimum=0, maximum=4294967295, integer=True)
patterns = O()
patterns["ring"] = node("ring", "Copies of child evenly around an axis.", O([
    ("count", num("Number of copies.", minimum=1, maximum=10000, integer=True)),
    ("radius", num("Distance of each copy from the axis.", minimum=0, maximum=100000)),
    ("centre", vec3("A point of the axis.", [0, 0, 0])),
    ("axis", vec3("Direction of the axis.", [0, 1, 0])),
    ("start_angle", num("Angle of the first copy about the axis, degrees, from the axis's reference direction.", 0, minimum=-360, maximum=360)),
    ("orient", O([("type", "boolean"), ("default", True), ("description", "Turn each copy with the ring, so that its +x points away from the axis; otherwise only move it.")])),
    ("join", join(False)), ("seed", SEED), ("vary", VARY), ("child", TEMPLATE)]), ["count", "radius", "child"])
patterns["grid"] = node("grid", "Copies of child on a rectangular grid, or along a line (counts [n, 1, 1]).", O([
    ("counts", O([("type", "array"), ("items", O([("type", "integer"), ("minimum", 1), ("maximum", 10000)])), ("minItems", 3), ("maxItems", 3), ("description", "Copies along x, y and z.")])),
    ("spacing", vec3("Distance between neighbouring copies along x, y and z.", [1, 1, 1])),
    ("centre", vec3("Centre of the grid.", [0, 0, 0])),
    ("join", join(False)), ("seed", SEED), ("vary", VARY), ("child", TEMPLATE)]), ["counts", "child"])
patterns["phyllotaxis"] = node("phyllotaxis", "Copies of child placed by the paper's modified collision-based phyllotaxis (sections 2.3 and 5.1; the same placement as the anemone's crown) on a surface of revolution about the y axis: each new copy sits at the next multiple of the divergence angle on the current ring; when it collides, the rest of the ring is searched, and a full ring moves placement along the generating curve by a copy's diameter (then by epsilon). The surface is a generating curve (profile) or the surface of another node (on), found by surface search.", O([
    ("profile", O([("type", "array"), ("minItems", 2), ("maxItems", 256),
                   ("items", O([("type", "array"), ("items", O([("type", "number"), ("minimum", -100000), ("maximum", 100000)])), ("minItems", 2), ("maxItems", 2)])),
                   ("description", "The generating curve as [radius, height] points, in the order placement goes (the first ring is at the first point). Its normal, along which copies turn, is the curve's direction turned a quarter-turn clockwise in the (radius, height) plane: a profile from the rim inward over a top faces up.")])),
    ("on", O([("$ref", "#/definitions/node"), ("description", "Instead of a profile: the node whose surface the copies sit on, read as a surface of revolution about the vertical line through its box's centre, from its bottom up; each copy is moved onto the real surface by surface search. It is part of the pattern's result.")])),
    ("span", O([("$ref", "#/definitions/range"), ("default", [0, 1]), ("description", "[start, end] of the curve where copies go, as fractions of its length: the first ring is centred at start, and no copy reaches past end.")])),
    ("divergence_angle", O([("oneOf", [O([("type", "number"), ("exclusiveMinimum", 0), ("exclusiveMaximum", 360)]), O([("const", "golden")])]), ("default", 137.5), ("description", "Angle between successive copies, degrees; 'golden' is the exact 137.50776...")])),
    ("cycles", O([("oneOf", [O([("type", "array"), ("items", O([("type", "integer"), ("minimum", 1), ("maximum", 10000)])), ("minItems", 1), ("maxItems", 64)]), O([("const", "fill")])]), ("default", "fill"),
                  ("description", "Copies per cycle, in the order placed; or fill: rings are added until there is no more room on the curve, and the counts emerge.")])),
    ("size", num("Collision radius of a copy: two copies' centres stay at least the sum of their sizes apart.", exmin=0, maximum=100000)),
    ("cycle_scale", O([("type", "array"), ("items", O([("type", "number"), ("exclusiveMinimum", 0), ("maximum", 100)])), ("maxItems", 64), ("default", []),
                       ("description", "Scale of each cycle's copies and of their size, in the order placed; the last value holds for later cycles (none: 1).")])),
    ("epsilon", num("Step along the curve when a ring is still full after a diameter's step, as a fraction of size.", 0.1, exmin=0, maximum=10)),
    ("irregularity", num("Largest offset of a copy from its phyllotactic place, along the curve and around the axis, in copy sizes (coherent noise over the surface, as the anemone's crown): the last listed cycle gets all of it, the first a quarter, the cycles between in proportion; with fill, the first ring all of it and the fourth on a quarter.", 0, minimum=0, maximum=1)),
    ("orient", O([("type", "boolean"), ("default", True), ("description", "Turn each copy so that its +y is the surface normal and its +x points back along the curve; otherwise only move it.")])),
    ("join", join(True)), ("seed", SEED), ("vary", VARY), ("child", TEMPLATE)]), ["size", "child"])
patterns["scatter"] = node("scatter", "Copies of child over the surface of another node with a minimum spacing, each moved onto the surface by surface search and pushed in by a seeded offset: the star's bump method (section 5.2), which the leather star's bumps use too.", O([
    ("on", ON),
    ("spacing", num("Smallest distance between two copies.", exmin=0, maximum=100000)),
    ("method", enum("Where the searches start: poisson, seeded darts uniform in the target's box (a Poisson-disk set); grid, the points of a staggered grid over the box at the spacing, from its bottom up (the paper's grid of points: the seed moves none of them).", ["poisson", "grid"], "poisson")),
    ("count", num("Largest number of copies; 0: as many as fit.", 0, minimum=0, maximum=10000, integer=True)),
    ("inset", O([("$ref", "#/definitions/range"), ("default", [0, 0]), ("description", "[low, high]: each copy is pushed into the surface by a seeded distance from this range, so that some sink in.")])),
    ("orient", O([("type", "boolean"), ("default", True), ("description", "Turn each copy so that its +y is the surface normal; otherwise only move it.")])),
    ("join", join(True)), ("seed", SEED), ("vary", VARY), ("child", TEMPLATE)]), ["on", "spacing", "child"])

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
        ("width", num("Width of the slit at the disk, cm: the line primitive's cross-section, stretched downward.", 0.14, minimum=0.01, maximum=5)),
        ("depth", num("Depth of the slit below the centre of the disk, cm (at least its width, so that it shows from above).", 0.3, minimum=0.01, maximum=10)),
    ]))),
    ("tentacles", obj("Tentacles placed by the modified collision-based phyllotaxis of section 5.1.", O([
        ("mode", O([("enum", ["fixed", "emergent"]), ("default", "fixed"), ("description", "fixed: each cycle holds the count in 'cycles'. emergent: the collision-based phyllotaxis fills rings from the margin inward until no more tentacles fit on them (the counts then follow from the disk, the tentacle sizes and 'spacing'; 'cycles' is ignored, and the report lists the counts).")])),
        ("cycles", O([("type", "array"), ("items", O([("type", "integer"), ("minimum", 1), ("maximum", 200)])), ("minItems", 1), ("maxItems", 8), ("default", [6, 12, 18, 36]), ("description", "Tentacles per cycle, innermost first (6, 12, 18, 36 = 72; 6, 10, 16, 32 = 64).")])),
        ("divergence_angle", O([("oneOf", [O([("type", "number"), ("exclusiveMinimum", 0), ("exclusiveMaximum", 360)]), O([("const", "golden")])]), ("default", 137.5), ("description", "Angle between successive tentacles, degrees; 'golden' is the exact 137.50776...")])),
        ("length", num("Length of the outermost cycle's tentacles, cm.", 1.1, exmin=0, maximum=10)),
        ("inner_length", num("Length of the innermost cycle's tentacles, cm (the paper: up to 1.5).", 1.4, exmin=0, maximum=10)),
        ("base_radius", num("Surface radius at a tentacle's base, cm.", 0.1, exmin=0, maximum=2)),
        ("tip_radius", num("Surface radius at a tentacle's tip, cm.", 0.035, exmin=0, maximum=2)),
        ("tip_fraction", num("Fraction of the length taken by the tip, the second layer.", 0.3, minimum=0.05, maximum=0.9)),
        ("irregularity", num("Relative coherent noise on length and tip radius; outer cycles get more.", 0.12, minimum=0, maximum=0.5)),
        ("spacing", num("Two tentacle bases keep at least this many times the sum of their radii apart, so neighbours stand apart instead of touching.", 1.3, minimum=1, maximum=4)),
        ("blend", num("Width of a tentacle's field, in base radii: how far beyond its surface it blends with the disk (the fillet at its base); the Wyvill kernel's own is 2.2.", 1.4, minimum=1.05, maximum=4)),
        ("upright", num("How far a tentacle's axis leans from the surface normal (0, the paper's choice) towards the disk's axis (1) where it leaves the body: the disk is dished, and its normals lean inward.", 0.5, minimum=0, maximum=1)),
        ("clear_radius", num("Radius of the tentacle-free centre of the disk around the mouth, cm: no tip comes nearer the axis, and no base nearer than one base radius more.", 0.4, minimum=0, maximum=20)),
        ("clearance", num("Least gap between two tentacles anywhere along them, cm; a bend that would bring a tentacle nearer another, or onto the body, is reduced.", 0.06, minimum=0, maximum=2)),
        ("position_irregularity", num("Largest offset of a base from its phyllotactic place, in base radii, for the outer cycle (coherent noise; the inner cycle gets a quarter, the cycles between in proportion).", 0.6, minimum=0, maximum=3)),
        ("noise_scale", num("Feature size of the coherent noise over the crown, cm: neighbours closer than this vary together.", 0.7, exmin=0, maximum=100)),
        ("margin_bend", num("Bend of the outer cycle down over the margin, degrees (the next cycle in bends 55% of it).", 120, minimum=0, maximum=180)),
        ("inner_bend", num("Bend of the innermost cycle inward over the disk, degrees; reduced where a tip would enter the tentacle-free centre.", 70, minimum=0, maximum=180)),
        ("random_bend", num("Mean bend of the middle cycles, degrees, in directions set by the noise.", 30, minimum=0, maximum=180)),
        ("bend_variation", num("Largest noise offset of a tentacle's bend angle, degrees (half of it for the inner cycle).", 25, minimum=0, maximum=90)),
        ("centre_variation", num("Largest noise offset of a tentacle's bend centre, as a fraction of its length.", 0.12, minimum=0, maximum=0.5)),
        ("range_variation", num("Largest noise offset of a tentacle's bend range, as a fraction of its length.", 0.15, minimum=0, maximum=0.5)),
        ("orientation_variation", num("Largest noise turn of the outer and inner cycles' bending direction about the normal, degrees (the middle cycles turn every way).", 25, minimum=0, maximum=180)),
    ]))),
    ("bend", obj("A global bend of the whole anemone (figure 8), above the tentacles.", O([
        ("angle", num("Bend angle of the curl over the column, degrees (0: upright). Figure 8's 270 degrees: a curl of 180 and a turn of 90; a curl of 270 in one plane ends back at its own column.", 0, minimum=-270, maximum=270)),
        ("radius", num("Radius of curvature of the bent column, cm; 0: the tightest curl that never folds it (1.4 column radii). "
                       "A wider curl holds the crown clear of the column.", 0, minimum=0, maximum=1000)),
        ("turn", num("Bend of the top of the column aside (towards +x), degrees, between the curl and the crown: after a "
                     "curl of 180 degrees a turn of 90 has the crown look sideways, clear of the column.", 0, minimum=-180, maximum=180)),
    ]))),
    ("colours", obj("The palette of section 3.1.", O([
        ("column", colour("Column: pale orange.", "#f5c9a6")),
        ("column_patch", colour("Irregular patches on the column.", "#e5662e")),
        ("disk", colour("Upper disk: translucent pale.", "#f2ddc8")),
        ("disk_patch", colour("Patches on the disk.", "#ea7a3a")),
        ("tentacle", colour("Tentacles: white or transparent (a translucent tentacle reads darker than the white spot at its base).", "#e8d6c6")),
        ("ring", colour("The two rings around each tentacle.", "#e4572e")),
        ("spot", colour("The small white spot at each tentacle's base, which stands out against the tentacle.", "#ffffff")),
        ("mouth", colour("Inside of the mouth slit.", "#b8482a")),
    ]))),
]), [], CREATURE_PIECES)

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
        ("length", varnum("Length of an arm from the centre to its tip, cm (up to 12). A range draws once per arm, as do base_radius, tip_radius, tip_lift and bend.", 10, 2, 30)),
        ("lengths", O([("type", "array"), ("items", O([("type", "number"), ("minimum", 2), ("maximum", 30)])), ("maxItems", 12), ("default", []), ("description", "Per-arm lengths, cm; when given, one per arm, overriding length.")])),
        ("angles", O([("type", "array"), ("items", O([("type", "number"), ("minimum", -360), ("maximum", 360)])), ("maxItems", 12), ("default", []), ("description", "Per-arm angles in degrees, as measured from a picture; when given, one per arm. Regular by default.")])),
        ("base_radius", varnum("Surface radius of an arm where it leaves the disk, cm.", 2.3, 0.3, 8)),
        ("tip_radius", varnum("Surface radius at an arm's tip, cm.", 0.8, 0.1, 4)),
        ("flatten", varnum("Height of an arm's cross-section above the substrate over its width: the arm is a dome on a flat oral side.", 0.4, 0.15, 1)),
        ("tip_lift", varnum("How far the tips turn upward off the substrate, degrees, over the outer 45% of the arm.", 35, 0, 80)),
        ("bend", varnum("Sideways bend of each leg, degrees (figure 13: slightly bent).", 0, -60, 60)),
        ("webbing", varnum("Webbing between the arms, 0 (none) to 1.", 0.35, 0, 1)),
    ]))),
    ("disk", obj("The large, high central disk.", O([
        ("radius", varnum("Radius of the disk, cm.", 4.0, 1, 15)),
        ("height", varnum("Height of the disk's dome above the substrate, cm (the disk is about a third as high as it is wide).", 3.0, 0.5, 10)),
        ("madreporite", obj("The madreporite: a small light button on the disk's upper side, off centre between the first two arms.", O([
            ("radius", num("Surface radius of the button, cm; 0 leaves it out.", 0.4, minimum=0, maximum=3)),
            ("offset", num("Its distance from the centre, as a fraction of the disk radius.", 0.45, minimum=0, maximum=0.9)),
        ]))),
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
        ("oral", colour("The oral side, flat on the substrate.", "#d99a62")),
        ("madreporite", colour("The madreporite's light button.", "#eadcb8")),
        ("palette", O([("type", "array"), ("items", O([("$ref", "#/definitions/colour")])), ("minItems", 1), ("maxItems", 32), ("default", BROWNS), ("description", "Colours a bump is drawn from (the paper: six browns found on the star).")])),
    ]))),
]), [], CREATURE_PIECES)

kinds = list(prims) + list(ops) + list(warps) + list(patterns) + ["stomphia_coccinea", "dermasterias_imbricata"]
alls = []
for name, d in list(prims.items()) + list(ops.items()) + list(warps.items()) + list(patterns.items()) + [("stomphia_coccinea", stomphia), ("dermasterias_imbricata", dermasterias)]:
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
        ("contact", O([("type", "array"), ("maxItems", 64), ("default", []),
                       ("description", "Scene items pressed against each other by precise contact (Cani-Gascuel 1993): where two items' fields overlap, each is deformed by the other so that their surfaces meet with no gap and no interpenetration, with a bulge around the contact; each item stays its own mesh."),
                       ("items", O([("type", "object"), ("additionalProperties", False), ("required", ["between"]),
                                    ("description", "One contact between two scene items."),
                                    ("properties", O([
                                        ("between", O([("type", "array"), ("minItems", 2), ("maxItems", 2),
                                                       ("items", O([("type", "string"), ("minLength", 1), ("maxLength", 64), ("description", "A scene item's name.")])),
                                                       ("description", "The names of the two scene items in contact.")])),
                                        ("band", num("Width of the bulge's propagation band around the contact, in field units (the iso value is 0.5).", 0.2, exmin=0, maximum=0.5)),
                                    ]))]))])),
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
