#!/usr/bin/python3
"""Meshes that are hard for a sampler, written as OFF files: thin parts,
sheets that nearly touch, near-touching components, a component smaller than
one cell, slivers, noise, a huge offset. For the seed sweep (seed_sweep.py),
not for CI.

    hard_meshes.py OUT_FOLDER [--shared ../shared/meshes]
"""
import argparse
import math
import os
import random


def write_off(path, vertices, faces):
    with open(path, "w") as out:
        out.write("OFF\n%d %d 0\n" % (len(vertices), len(faces)))
        for v in vertices:
            out.write("%.17g %.17g %.17g\n" % tuple(v))
        for f in faces:
            out.write("%d %s\n" % (len(f), " ".join(str(i) for i in f)))


def revolve(profile, around):
    """A closed surface of revolution about z: profile (r, z) from the bottom
    pole (r = 0) to the top pole (r = 0), `around` points per ring."""
    vertices = [(0.0, 0.0, profile[0][1])]
    for r, z in profile[1:-1]:
        for k in range(around):
            a = 2 * math.pi * k / around
            vertices.append((r * math.cos(a), r * math.sin(a), z))
    vertices.append((0.0, 0.0, profile[-1][1]))
    rings = len(profile) - 2
    ring = lambda i, k: 1 + i * around + k % around
    faces = [(0, ring(0, k + 1), ring(0, k)) for k in range(around)]
    for i in range(rings - 1):
        for k in range(around):
            faces.append((ring(i, k), ring(i, k + 1), ring(i + 1, k + 1)))
            faces.append((ring(i, k), ring(i + 1, k + 1), ring(i + 1, k)))
    top = len(vertices) - 1
    faces += [(top, ring(rings - 1, k), ring(rings - 1, k + 1)) for k in range(around)]
    return vertices, faces


def arc(centre_z, radius, z_from, z_to, steps):
    """Profile points on a sphere's meridian between two heights."""
    points = []
    for s in range(steps + 1):
        z = z_from + (z_to - z_from) * s / steps
        points.append((math.sqrt(max(0.0, radius * radius - (z - centre_z) ** 2)), z))
    return points


def dumbbell(neck=0.01):
    """Two spheres of radius 0.5 joined by a neck of radius `neck`, length 1."""
    join = math.sqrt(0.25 - neck * neck)
    profile = arc(-1.0, 0.5, -1.5, -1.0 + join, 60)
    profile += [(neck, (-1 + join) + (2 - 2 * join) * t / 40) for t in range(1, 40)]
    profile += arc(1.0, 0.5, 1.0 - join, 1.5, 60)
    return revolve(profile, 96)


def flange(gap=0.002, outer=1.2):
    """A sphere of radius 0.5 with a thin disc around its equator: the disc's
    two faces are `gap` apart."""
    h = gap / 2
    inner = math.sqrt(0.25 - h * h)
    profile = arc(0.0, 0.5, -0.5, -h, 60)
    profile += [(inner + (outer - inner) * t / 30, -h) for t in range(1, 31)]
    profile += [(outer, h)]
    profile += [(outer - (outer - inner) * t / 30, h) for t in range(1, 30)]
    profile += arc(0.0, 0.5, h, 0.5, 60)
    return revolve(profile, 128)


def grid(nx, ny, point):
    """A (nx+1) x (ny+1) grid of point(i/nx, j/ny), two triangles a cell."""
    vertices = [point(i / nx, j / ny) for j in range(ny + 1) for i in range(nx + 1)]
    idx = lambda i, j: j * (nx + 1) + i
    faces = []
    for j in range(ny):
        for i in range(nx):
            faces.append((idx(i, j), idx(i + 1, j), idx(i + 1, j + 1)))
            faces.append((idx(i, j), idx(i + 1, j + 1), idx(i, j + 1)))
    return vertices, faces


def folded_sheet(gap=0.001):
    """An open unit sheet folded back over itself, the halves `gap` apart."""
    r = gap / 2
    def point(u, v):
        s = 2 + math.pi * r  # unfolded length: out, around, back
        t = u * s
        if t <= 1:
            return (t, v, 0.0)
        if t <= 1 + math.pi * r:
            a = (t - 1) / r
            return (1 + r * math.sin(a), v, r - r * math.cos(a))
        return (1 - (t - 1 - math.pi * r), v, gap)
    return grid(160, 40, point)


def icosphere(subdivisions, radius=1.0, centre=(0.0, 0.0, 0.0)):
    p = (1 + math.sqrt(5)) / 2
    vertices = [(-1, p, 0), (1, p, 0), (-1, -p, 0), (1, -p, 0), (0, -1, p), (0, 1, p),
                (0, -1, -p), (0, 1, -p), (p, 0, -1), (p, 0, 1), (-p, 0, -1), (-p, 0, 1)]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
             (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
             (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    unit = lambda v: tuple(c / math.sqrt(sum(x * x for x in v)) for c in v)
    vertices = [unit(v) for v in vertices]
    for _ in range(subdivisions):
        middle = {}
        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in middle:
                vertices.append(unit(tuple((vertices[a][k] + vertices[b][k]) / 2 for k in range(3))))
                middle[key] = len(vertices) - 1
            return middle[key]
        next_faces = []
        for a, b, c in faces:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            next_faces += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = next_faces
    return [tuple(radius * v[k] + centre[k] for k in range(3)) for v in vertices], faces


def union(*meshes):
    vertices, faces = [], []
    for v, f in meshes:
        offset = len(vertices)
        vertices += v
        faces += [tuple(i + offset for i in face) for face in f]
    return vertices, faces


def thin_box(gap=0.001, cells=40):
    """A closed 1 x 1 x gap box: two unit faces `gap` apart."""
    vertices, faces = [], []
    index = {}
    def vertex(p):
        key = tuple(round(c * 1e9) for c in p)
        if key not in index:
            index[key] = len(vertices)
            vertices.append(p)
        return index[key]
    def quad_grid(origin, du, dv, nu, nv, flip):
        for j in range(nv):
            for i in range(nu):
                corner = lambda a, b: vertex(tuple(origin[k] + du[k] * a / nu + dv[k] * b / nv for k in range(3)))
                q = [corner(i, j), corner(i + 1, j), corner(i + 1, j + 1), corner(i, j + 1)]
                if flip:
                    q.reverse()
                faces.append((q[0], q[1], q[2]))
                faces.append((q[0], q[2], q[3]))
    quad_grid((0, 0, 0), (1, 0, 0), (0, 1, 0), cells, cells, True)     # bottom, facing -z
    quad_grid((0, 0, gap), (1, 0, 0), (0, 1, 0), cells, cells, False)  # top, facing +z
    quad_grid((0, 0, 0), (1, 0, 0), (0, 0, gap), cells, 1, False)      # y = 0
    quad_grid((0, 1, 0), (1, 0, 0), (0, 0, gap), cells, 1, True)       # y = 1
    quad_grid((0, 0, 0), (0, 1, 0), (0, 0, gap), cells, 1, True)       # x = 0
    quad_grid((1, 0, 0), (0, 1, 0), (0, 0, gap), cells, 1, False)      # x = 1
    return vertices, faces


def slivers():
    """A sphere as a latitude-longitude grid with 512 longitudes and 12
    latitudes: needle triangles everywhere."""
    profile = [(math.sin(math.pi * k / 12), -math.cos(math.pi * k / 12)) for k in range(13)]
    return revolve(profile, 512)


def noisy_sphere(seed=3):
    random.seed(seed)
    vertices, faces = icosphere(4)
    edge = 2 * math.pi / (5 * 16)
    return [tuple(c + random.uniform(-0.4, 0.4) * edge for c in v) for v in vertices], faces


def capsule(radius, length, axis, around=24, rings=40):
    """A closed thin capsule from the origin along the unit vector `axis`."""
    profile = arc(0.0, radius, -radius, 0.0, 6)[:-1] + [(radius, length * t / rings) for t in range(rings + 1)]
    profile += arc(length, radius, length, length + radius, 6)[1:]
    vertices, faces = revolve(profile, around)
    # rotate z onto axis
    ax = axis
    norm = math.sqrt(sum(c * c for c in ax))
    w = [c / norm for c in ax]
    helper = (1.0, 0.0, 0.0) if abs(w[0]) < 0.9 else (0.0, 1.0, 0.0)
    u = [helper[1] * w[2] - helper[2] * w[1], helper[2] * w[0] - helper[0] * w[2], helper[0] * w[1] - helper[1] * w[0]]
    un = math.sqrt(sum(c * c for c in u))
    u = [c / un for c in u]
    v = [w[1] * u[2] - w[2] * u[1], w[2] * u[0] - w[0] * u[2], w[0] * u[1] - w[1] * u[0]]
    return [tuple(p[0] * u[k] + p[1] * v[k] + p[2] * w[k] for k in range(3)) for p in vertices], faces


def urchin():
    """A sphere with eight thin spikes through it: an intersecting soup with
    thin parts, as scans of hands and plants are."""
    random.seed(11)
    parts = [icosphere(3, 0.5)]
    for k in range(8):
        axis = [random.gauss(0, 1) for _ in range(3)]
        parts.append(capsule(0.01 + 0.005 * k, 0.9, axis))
    return union(*parts)


def stacked_sheets(gap=0.001, sheets=5):
    """Thin closed boxes stacked `gap` apart: sheets nearly touching on both sides."""
    boxes = []
    for s in range(sheets):
        v, f = thin_box(gap, 30)
        boxes.append(([(x, y, z + 2 * gap * s) for x, y, z in v], f))
    return union(*boxes)


def read_off(path):
    tokens = []
    with open(path) as f:
        for line in f:
            line = line.split("#")[0].split()
            tokens += line
    assert tokens[0] == "OFF"
    nv, nf = int(tokens[1]), int(tokens[2])
    values = tokens[4:]
    vertices = [tuple(float(values[3 * i + k]) for k in range(3)) for i in range(nv)]
    rest = values[3 * nv:]
    faces, at = [], 0
    for _ in range(nf):
        k = int(rest[at])
        faces.append(tuple(int(x) for x in rest[at + 1:at + 1 + k]))
        at += 1 + k
    return vertices, faces


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("out")
    parser.add_argument("--shared", default=os.path.join(os.path.dirname(__file__), "..", "..", "shared", "meshes"))
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    meshes = {
        "dumbbell_neck0.01": dumbbell(0.01),
        "dumbbell_neck0.002": dumbbell(0.002),
        "urchin": urchin(),
        "stacked_sheets": stacked_sheets(),
        "flange_gap0.002": flange(0.002),
        "folded_sheet_gap0.001": folded_sheet(0.001),
        "thin_box_gap0.001": thin_box(0.001),
        "two_spheres_gap1e-4": union(icosphere(3), icosphere(3, 1.0, (2.0001, 0, 0))),
        "sphere_and_speck": union(icosphere(3), icosphere(1, 0.01, (3, 0, 0))),
        "slivers": slivers(),
        "noisy_sphere": noisy_sphere(),
    }
    camel = os.path.join(args.shared, "camel.off")
    if os.path.exists(camel):
        v, f = read_off(camel)
        meshes["camel_offset1e6"] = ([(x + 1e6, y - 1e6, z + 1e6) for x, y, z in v], f)
    for name, (vertices, faces) in meshes.items():
        write_off(os.path.join(args.out, name + ".off"), vertices, faces)
        print("%-24s %7d vertices %7d faces" % (name, len(vertices), len(faces)))


if __name__ == "__main__":
    main()
