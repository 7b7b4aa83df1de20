#!/usr/bin/env python3
"""Generate quadsim's committed mesh assets, deterministically (Python 3 stdlib only).

    python3 apps/make_meshes.py            # writes into the repository

Outputs (all lengths in metres, all files in the project's z-up frame once node
transforms are applied):
  assets/meshes/quadcopter.glb                   the vehicle, body frame B (binary glTF)
  assets/meshes/quadcopter.obj, quadcopter.mtl   the same vehicle as OBJ
  assets/meshes/arch.stl                         binary STL obstacle
  assets/meshes/pillar.glb                       binary glTF 2.0 obstacle
  assets/meshes/rock.gltf                        glTF 2.0 with embedded base64 buffer
  tests/data/meshes/{empty.obj,corrupt.stl,no_vertices.gltf}  bad meshes for error tests

assets/meshes/README.md documents the geometry; keep the constants below in sync with it
and with tests/world/test_mesh.cpp.
"""

import base64
import json
import math
import struct
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
ASSETS = ROOT / "assets" / "meshes"
BAD = ROOT / "tests" / "data" / "meshes"

# --- Vehicle geometry [m], body frame B: x to rotor 1, y to rotor 4, z up ---------------
ARM_LENGTH = 0.225  # l of the default airframe (Luukkonen 2011)
HUB_HALF = (0.05, 0.05, 0.02)  # hub box half extents: 0.10 x 0.10 x 0.04
ARM_HALF_WIDTH = 0.008  # arms are 16 mm wide ...
ARM_HALF_HEIGHT = 0.006  # ... and 12 mm tall, centred on z = 0
MOTOR_RADIUS = 0.014
MOTOR_Z = (-0.010, 0.030)  # motor pod bottom and top
ROTOR_RADIUS = 0.12
ROTOR_THICKNESS = 0.006
ROTOR_Z = 0.035  # rotor disc centre height
LEG_HALF_WIDTH = 0.006  # 12 mm square legs under each motor pod
LEG_LOWEST_Z = -0.080  # lowest point of the vehicle
ROTOR_SEGMENTS = 24
MOTOR_SEGMENTS = 16

# Rotor i's arm direction in B, from docs/conventions.md's rotor table.
ROTOR_DIRECTIONS = {1: (1.0, 0.0), 2: (0.0, -1.0), 3: (-1.0, 0.0), 4: (0.0, 1.0)}

# name: (diffuse rgb, dissolve/alpha)
MATERIALS = {
    "hub": ((0.25, 0.25, 0.27), 1.0),
    "arm": ((0.05, 0.05, 0.05), 1.0),
    "motor": ((0.75, 0.75, 0.78), 1.0),
    "rotor": ((0.85, 0.85, 0.88), 0.6),
    "rotor_front": ((0.85, 0.10, 0.10), 0.8),  # rotor 1 (+x) is red so heading is visible
    "leg": ((0.45, 0.45, 0.45), 1.0),
}


def fmt(value):
    """Fixed-precision text without '-0.000000', so reruns are byte-identical."""
    text = f"{value:.6f}"
    return "0.000000" if text == "-0.000000" else text


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def normalized(v):
    n = math.sqrt(sum(x * x for x in v))
    return tuple(x / n for x in v)


def face_normal(a, b, c):
    return normalized(cross(sub(b, a), sub(c, a)))


class Solid:
    """Triangles with per-corner normals; every solid here is convex and closed."""

    def __init__(self):
        self.positions = []  # unique corner positions
        self.normals = []  # unique normals
        self.triangles = []  # ((pos index, normal index) x 3), counter-clockwise from outside

    def _index(self, table, value):
        table.append(value)
        return len(table) - 1

    def flat_polygon(self, corners):
        """A planar convex polygon, fanned into triangles, with its face normal."""
        n = self._index(self.normals, face_normal(*corners[:3]))
        p = [self._index(self.positions, c) for c in corners]
        for i in range(1, len(p) - 1):
            self.triangles.append(((p[0], n), (p[i], n), (p[i + 1], n)))

    def smooth_quad(self, corners, corner_normals):
        p = [self._index(self.positions, c) for c in corners]
        n = [self._index(self.normals, v) for v in corner_normals]
        self.triangles.append(((p[0], n[0]), (p[1], n[1]), (p[2], n[2])))
        self.triangles.append(((p[0], n[0]), (p[2], n[2]), (p[3], n[3])))


def box(lo, hi):
    """Axis-aligned box from its min and max corners."""
    s = Solid()
    x0, y0, z0 = lo
    x1, y1, z1 = hi
    s.flat_polygon([(x0, y0, z0), (x0, y1, z0), (x1, y1, z0), (x1, y0, z0)])  # -z
    s.flat_polygon([(x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)])  # +z
    s.flat_polygon([(x0, y0, z0), (x1, y0, z0), (x1, y0, z1), (x0, y0, z1)])  # -y
    s.flat_polygon([(x0, y1, z0), (x0, y1, z1), (x1, y1, z1), (x1, y1, z0)])  # +y
    s.flat_polygon([(x0, y0, z0), (x0, y0, z1), (x0, y1, z1), (x0, y1, z0)])  # -x
    s.flat_polygon([(x1, y0, z0), (x1, y1, z0), (x1, y1, z1), (x1, y0, z1)])  # +x
    return s


def cylinder(cx, cy, radius, z0, z1, segments):
    """Vertical n-gon prism: flat caps, smooth sides."""
    s = Solid()
    ring = []
    for k in range(segments):
        a = 2.0 * math.pi * k / segments
        ring.append((math.cos(a), math.sin(a)))
    bottom = [(cx + radius * c, cy + radius * sn, z0) for c, sn in ring]
    top = [(cx + radius * c, cy + radius * sn, z1) for c, sn in ring]
    s.flat_polygon(top)
    s.flat_polygon(list(reversed(bottom)))
    for k in range(segments):
        j = (k + 1) % segments
        nk = (ring[k][0], ring[k][1], 0.0)
        nj = (ring[j][0], ring[j][1], 0.0)
        s.smooth_quad([bottom[k], bottom[j], top[j], top[k]], [nk, nj, nj, nk])
    return s


def rotor_centre(i):
    dx, dy = ROTOR_DIRECTIONS[i]
    return (ARM_LENGTH * dx, ARM_LENGTH * dy, ROTOR_Z)


def arm(i):
    """Box from the hub's side face to the rotor axis, along rotor i's direction."""
    dx, dy = ROTOR_DIRECTIONS[i]
    inner, outer = HUB_HALF[0], ARM_LENGTH
    along = sorted((inner * (dx + dy), outer * (dx + dy)))
    if dx != 0.0:
        lo = (along[0], -ARM_HALF_WIDTH, -ARM_HALF_HEIGHT)
        hi = (along[1], ARM_HALF_WIDTH, ARM_HALF_HEIGHT)
    else:
        lo = (-ARM_HALF_WIDTH, along[0], -ARM_HALF_HEIGHT)
        hi = (ARM_HALF_WIDTH, along[1], ARM_HALF_HEIGHT)
    return box(lo, hi)


def vehicle_parts():
    """(object name, material, solid) in file order."""
    parts = [("hub", "hub", box(tuple(-h for h in HUB_HALF), HUB_HALF))]
    for i in range(1, 5):
        parts.append((f"arm_{i}", "arm", arm(i)))
    for i in range(1, 5):
        cx, cy, _ = rotor_centre(i)
        parts.append((f"motor_{i}", "motor", cylinder(cx, cy, MOTOR_RADIUS, *MOTOR_Z, MOTOR_SEGMENTS)))
    for i in range(1, 5):
        cx, cy, cz = rotor_centre(i)
        half = ROTOR_THICKNESS / 2.0
        disc = cylinder(cx, cy, ROTOR_RADIUS, cz - half, cz + half, ROTOR_SEGMENTS)
        parts.append((f"rotor_{i}", "rotor_front" if i == 1 else "rotor", disc))
    for i in range(1, 5):
        cx, cy, _ = rotor_centre(i)
        w = LEG_HALF_WIDTH
        parts.append((f"leg_{i}", "leg", box((cx - w, cy - w, LEG_LOWEST_Z), (cx + w, cy + w, MOTOR_Z[0]))))
    return parts


def turned_about_z(solid, degrees):
    """The solid turned about z_B (positive: counter-clockwise seen from above)."""
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    turn = lambda v: (c * v[0] - s * v[1], s * v[0] + c * v[1], v[2])  # noqa: E731
    out = Solid()
    out.positions = [turn(p) for p in solid.positions]
    out.normals = [turn(n) for n in solid.normals]
    out.triangles = list(solid.triangles)
    return out


def x_vehicle_parts():
    """The "x" layout (docs/conventions.md): every part but the hub turned 45 deg
    clockwise, rotor 1 (red) front right."""
    return [(name, material, solid if name == "hub" else turned_about_z(solid, -45.0))
            for name, material, solid in vehicle_parts()]


def write_obj(path, mtl_name, parts):
    lines = [
        "# quadsim quadcopter, generated by apps/make_meshes.py; do not edit by hand.",
        "# Body frame: origin at the centre of mass, x to rotor 1, y to rotor 4, z up. Metres.",
        f"mtllib {mtl_name}",
    ]
    v_base = vn_base = 1  # OBJ indices are global and 1-based
    triangles = 0
    for name, material, solid in parts:
        lines.append(f"o {name}")
        lines += [f"v {fmt(x)} {fmt(y)} {fmt(z)}" for x, y, z in solid.positions]
        lines += [f"vn {fmt(x)} {fmt(y)} {fmt(z)}" for x, y, z in solid.normals]
        lines.append(f"usemtl {material}")
        for tri in solid.triangles:
            lines.append("f " + " ".join(f"{p + v_base}//{n + vn_base}" for p, n in tri))
        v_base += len(solid.positions)
        vn_base += len(solid.normals)
        triangles += len(solid.triangles)
    path.write_text("\n".join(lines) + "\n")
    return triangles


def write_mtl(path):
    lines = ["# quadsim quadcopter materials, generated by apps/make_meshes.py"]
    for name, (rgb, alpha) in MATERIALS.items():
        lines += [
            f"newmtl {name}",
            "Ka 0.000000 0.000000 0.000000",
            "Kd " + " ".join(fmt(c) for c in rgb),
            "Ks 0.200000 0.200000 0.200000",
            "Ns 32.000000",
            f"d {fmt(alpha)}",
            "illum 2",
        ]
    path.write_text("\n".join(lines) + "\n")


# --- Obstacles ------------------------------------------------------------------------


def arch_triangles():
    """Semicircular arch standing on z = 0: outer radius 1.0, inner 0.8, 0.2 deep in y.

    Bounding box x in [-1, 1], y in [-0.1, 0.1], z in [0, 1]; the opening under it is
    1.6 m wide and 0.8 m tall. Not convex: it is a static triangle-mesh obstacle.
    """
    outer, inner, half_depth, segments = 1.0, 0.8, 0.1, 16
    angles = [math.pi * k / segments for k in range(segments + 1)]

    def point(radius, a, y):
        # Clamp the round-off of cos/sin so the end caps sit exactly on z = 0.
        return (radius * math.cos(a), y, max(0.0, radius * math.sin(a)))

    tris = []
    for k in range(segments):
        a0, a1 = angles[k], angles[k + 1]
        o0f, o1f = point(outer, a0, -half_depth), point(outer, a1, -half_depth)
        i0f, i1f = point(inner, a0, -half_depth), point(inner, a1, -half_depth)
        o0b, o1b = point(outer, a0, half_depth), point(outer, a1, half_depth)
        i0b, i1b = point(inner, a0, half_depth), point(inner, a1, half_depth)
        tris += [(o0f, i1f, i0f), (o0f, o1f, i1f)]  # front face, -y
        tris += [(o0b, i1b, o1b), (o0b, i0b, i1b)]  # back face, +y
        tris += [(o0f, o1b, o1f), (o0f, o0b, o1b)]  # outer curve
        tris += [(i0f, i1b, i0b), (i0f, i1f, i1b)]  # inner curve
    for a in (angles[0], angles[-1]):  # feet, on the ground
        of, ib = point(outer, a, -half_depth), point(inner, a, half_depth)
        inf, ob = point(inner, a, -half_depth), point(outer, a, half_depth)
        tris += [(of, ib, ob), (of, inf, ib)] if a == 0.0 else [(of, ib, inf), (of, ob, ib)]
    return tris


def write_binary_stl(path, triangles):
    # The header must not start with "solid", or readers take the file for ASCII STL.
    header = b"quadsim arch, binary STL, metres, z up".ljust(80, b" ")
    body = bytearray(header + struct.pack("<I", len(triangles)))
    for a, b, c in triangles:
        body += struct.pack("<3f", *face_normal(a, b, c))
        for corner in (a, b, c):
            body += struct.pack("<3f", *corner)
        body += struct.pack("<H", 0)
    path.write_bytes(bytes(body))


# glTF is y-up; this root-node rotation (+90 deg about x) maps its y onto quadsim's z, so
# assets are authored the glTF way and arrive z-up once node transforms are applied.
GLTF_Y_UP_TO_Z_UP = [math.sqrt(0.5), 0.0, 0.0, math.sqrt(0.5)]  # quaternion x, y, z, w


def pillar_geometry():
    """Hexagonal prism, 0.2 m across corners, 2 m tall; glTF coordinates (y up), base at y = 0.

    Indexed, and without normals on purpose: the loader must generate them.
    """
    radius, height = 0.1, 2.0
    ring = [(radius * math.cos(math.pi * k / 3), radius * math.sin(math.pi * k / 3)) for k in range(6)]
    positions = [(x, 0.0, -z) for x, z in ring] + [(x, height, -z) for x, z in ring]
    indices = []
    for k in range(6):
        j = (k + 1) % 6
        indices += [k, j, 6 + j, k, 6 + j, 6 + k]  # side
    for k in range(1, 5):
        indices += [6, 6 + k, 6 + k + 1]  # top
        indices += [0, k + 1, k]  # bottom
    return positions, indices


def rock_geometry():
    """A squashed icosahedron resting on the ground; glTF coordinates (y up).

    Semi-axes 0.4 (x), 0.25 (up), 0.3 (depth), lifted by 0.25 so it spans y in [0, 0.5].
    Non-indexed, flat-shaded, with normals.
    """
    phi = (1.0 + math.sqrt(5.0)) / 2.0
    unit = []
    for a in (-1.0, 1.0):
        for b in (-phi, phi):
            unit += [(0.0, a, b), (a, b, 0.0), (b, 0.0, a)]
    extent = phi  # largest coordinate of the icosahedron above, on every axis
    semi = (0.4, 0.25, 0.3)
    verts = [tuple(s * c / extent for s, c in zip(semi, v)) for v in unit]
    verts = [(x, y + semi[1], z) for x, y, z in verts]
    # The faces are the triples of mutually adjacent vertices (edge length 2 on the unit
    # icosahedron; the next-nearest pairs are 2 phi apart).
    faces = []
    for i in range(12):
        for j in range(i + 1, 12):
            for k in range(j + 1, 12):
                if all(_unit_dist2(unit[p], unit[q]) < 4.5 for p, q in ((i, j), (j, k), (i, k))):
                    faces.append((i, j, k))
    centre = (0.0, semi[1], 0.0)
    positions, normals = [], []
    for i, j, k in faces:
        a, b, c = verts[i], verts[j], verts[k]
        n = face_normal(a, b, c)
        if sum(x * y for x, y in zip(n, sub(a, centre))) < 0.0:  # wind counter-clockwise outward
            b, c = c, b
            n = tuple(-x for x in n)
        positions += [a, b, c]
        normals += [n, n, n]
    return positions, normals


def _unit_dist2(a, b):
    return sum((x - y) ** 2 for x, y in zip(a, b))


class GltfBuilder:
    """Minimal glTF 2.0 document with one buffer. A root node turns glTF's y-up into z-up;
    under it, one child node per part, each with its own mesh, and one material per name."""

    def __init__(self, name):
        self.blob = bytearray()
        self.materials = {}  # name -> index
        self.doc = {
            "asset": {"version": "2.0", "generator": "quadsim apps/make_meshes.py"},
            "scene": 0,
            "scenes": [{"name": name, "nodes": [0]}],
            "nodes": [{"name": name, "rotation": GLTF_Y_UP_TO_Z_UP, "children": []}],
            "materials": [],
            "meshes": [],
            "bufferViews": [],
            "accessors": [],
        }

    def add_part(self, name, material, rgba, positions, indices=None, normals=None):
        """A node and mesh called `name`; positions and normals in glTF coordinates (y up)."""
        attributes = {"POSITION": self._vec3(positions)}
        if normals is not None:
            attributes["NORMAL"] = self._vec3(normals)
        primitive = {"attributes": attributes, "material": self._material(material, rgba), "mode": 4}
        if indices is not None:
            primitive["indices"] = self._indices(indices)
        self.doc["meshes"].append({"name": name, "primitives": [primitive]})
        self.doc["nodes"].append({"name": name, "mesh": len(self.doc["meshes"]) - 1})
        self.doc["nodes"][0]["children"].append(len(self.doc["nodes"]) - 1)

    def _material(self, name, rgba):
        if name not in self.materials:
            material = {"name": name, "pbrMetallicRoughness": {"baseColorFactor": list(rgba), "metallicFactor": 0.0}}
            if rgba[3] < 1.0:
                material["alphaMode"] = "BLEND"
            self.doc["materials"].append(material)
            self.materials[name] = len(self.doc["materials"]) - 1
        return self.materials[name]

    def _view(self, data, target):
        while len(self.blob) % 4:
            self.blob.append(0)
        self.doc["bufferViews"].append(
            {"buffer": 0, "byteOffset": len(self.blob), "byteLength": len(data), "target": target})
        self.blob += data
        return len(self.doc["bufferViews"]) - 1

    def _vec3(self, values):
        data = b"".join(struct.pack("<3f", *v) for v in values)
        # min/max of the float32 values actually stored, as the spec requires for POSITION.
        stored = [struct.unpack("<3f", struct.pack("<3f", *v)) for v in values]
        accessor = {
            "bufferView": self._view(data, 34962),  # ARRAY_BUFFER
            "componentType": 5126,  # FLOAT
            "count": len(values),
            "type": "VEC3",
            "min": [min(v[i] for v in stored) for i in range(3)],
            "max": [max(v[i] for v in stored) for i in range(3)],
        }
        self.doc["accessors"].append(accessor)
        return len(self.doc["accessors"]) - 1

    def _indices(self, values):
        data = b"".join(struct.pack("<H", i) for i in values)
        self.doc["accessors"].append({
            "bufferView": self._view(data, 34963),  # ELEMENT_ARRAY_BUFFER
            "componentType": 5123,  # UNSIGNED_SHORT
            "count": len(values),
            "type": "SCALAR",
        })
        return len(self.doc["accessors"]) - 1

    def _finish_blob(self):
        while len(self.blob) % 4:
            self.blob.append(0)
        return bytes(self.blob)

    def write_embedded(self, path):
        blob = self._finish_blob()
        uri = "data:application/octet-stream;base64," + base64.b64encode(blob).decode("ascii")
        self.doc["buffers"] = [{"byteLength": len(blob), "uri": uri}]
        path.write_text(json.dumps(self.doc, indent=1) + "\n")

    def write_glb(self, path):
        blob = self._finish_blob()
        self.doc["buffers"] = [{"byteLength": len(blob)}]
        text = json.dumps(self.doc, separators=(",", ":")).encode("ascii")
        text += b" " * (-len(text) % 4)  # the JSON chunk is padded with spaces
        total = 12 + 8 + len(text) + 8 + len(blob)
        out = struct.pack("<4sII", b"glTF", 2, total)
        out += struct.pack("<I4s", len(text), b"JSON") + text
        out += struct.pack("<I4s", len(blob), b"BIN\x00") + blob
        path.write_bytes(out)


def write_pillar(path):
    positions, indices = pillar_geometry()
    gltf = GltfBuilder("pillar")
    gltf.add_part("pillar", "pillar", (0.6, 0.6, 0.65, 1.0), positions, indices=indices)
    gltf.write_glb(path)


def write_rock(path):
    positions, normals = rock_geometry()
    gltf = GltfBuilder("rock")
    gltf.add_part("rock", "rock", (0.45, 0.4, 0.35, 1.0), positions, normals=normals)
    gltf.write_embedded(path)


def z_up_to_gltf(v):
    """Body-frame (z up) coordinates to glTF's (y up): the inverse of the root rotation."""
    return (v[0], v[2], -v[1])


def write_vehicle_glb(path, parts):
    """The vehicle as binary glTF, part for part the same as the OBJ. The default vehicle:
    assimp's OBJ importer fills two 16 MiB buffers per file, most of a short run's start-up."""
    gltf = GltfBuilder("quadcopter")
    for name, material, solid in parts:
        corners = {}  # (position index, normal index) -> glTF vertex
        indices = []
        for tri in solid.triangles:
            for corner in tri:
                indices.append(corners.setdefault(corner, len(corners)))
        positions = [z_up_to_gltf(solid.positions[p]) for p, _ in corners]
        normals = [z_up_to_gltf(solid.normals[n]) for _, n in corners]
        rgb, alpha = MATERIALS[material]
        gltf.add_part(name, material, (*rgb, alpha), positions, indices=indices, normals=normals)
    gltf.write_glb(path)


# --- Bad meshes for the loader's error tests -------------------------------------------


def write_bad_meshes(directory):
    (directory / "empty.obj").write_text("# an OBJ file with no vertices and no faces\n")
    # Neither ASCII ("solid ...") nor binary STL: the face count in bytes 80..83 promises
    # far more data than the file holds.
    garbage = bytes((37 * i + 11) % 256 for i in range(120))
    (directory / "corrupt.stl").write_bytes(b"this is not an STL file\n".ljust(80, b"#") + garbage)
    no_vertices = {
        "asset": {"version": "2.0", "generator": "quadsim apps/make_meshes.py"},
        "scene": 0,
        "scenes": [{"name": "empty", "nodes": [0]}],
        "nodes": [{"name": "empty_node"}],
    }
    (directory / "no_vertices.gltf").write_text(json.dumps(no_vertices, indent=1) + "\n")


def main():
    ASSETS.mkdir(parents=True, exist_ok=True)
    BAD.mkdir(parents=True, exist_ok=True)
    write_mtl(ASSETS / "quadcopter.mtl")
    triangles = write_obj(ASSETS / "quadcopter.obj", "quadcopter.mtl", vehicle_parts())
    write_vehicle_glb(ASSETS / "quadcopter.glb", vehicle_parts())
    write_vehicle_glb(ASSETS / "quadcopter_x.glb", x_vehicle_parts())
    write_binary_stl(ASSETS / "arch.stl", arch_triangles())
    write_pillar(ASSETS / "pillar.glb")
    write_rock(ASSETS / "rock.gltf")
    write_bad_meshes(BAD)
    print(f"quadcopter.obj: {triangles} triangles; wrote {ASSETS} and {BAD}")


if __name__ == "__main__":
    main()
