"""Counts the points of an .xyz file (x y z per line, more columns ignored)
within RADIUS of a point P and of its mirror image through the points'
centroid: `points_near.py FILE PX PY PZ RADIUS` prints `near N mirror M`.
The viewer-script test paints the density up at P and expects more points
there than on the far side of the (symmetric) sphere."""
import math
import sys


def main():
    path, px, py, pz, radius = sys.argv[1], *map(float, sys.argv[2:6])
    points = []
    with open(path) as f:
        for line in f:
            fields = line.split()
            if len(fields) >= 3:
                points.append(tuple(map(float, fields[:3])))
    centre = [sum(p[k] for p in points) / len(points) for k in range(3)]
    p = (px, py, pz)
    mirror = tuple(2 * centre[k] - p[k] for k in range(3))
    near = sum(math.dist(q, p) < radius for q in points)
    far = sum(math.dist(q, mirror) < radius for q in points)
    print(f"near {near} mirror {far}")


main()
