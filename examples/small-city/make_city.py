#!/usr/bin/env python3
"""Writes small-city.city.json: a made-up block of Gothenburg as CityJSON 2.0 (EPSG:3006),
the bundled example of a city model (README "Your own city"). Everything in it is generated
here, so the repository holds no third-party data:

- a row of four terraced houses with gabled LoD2 roofs, touching wall to wall (party walls),
- a perimeter block around a courtyard (a flat roof with a hole, inner walls),
- a tower with a hipped roof, as two BuildingParts: a podium and the tower standing on it.

Run: python3 examples/small-city/make_city.py   (rewrites the file beside this script)
"""
import json
import pathlib

SCALE = 0.001
ORIGIN = (319000.0, 6399000.0, 10.0)  # SWEREF99 TM, near Gustav Adolfs torg; ground 10 m

vertices = []
index_of = {}


def v(x, y, z):
    key = (round(x / SCALE), round(y / SCALE), round(z / SCALE))
    if key not in index_of:
        index_of[key] = len(vertices)
        vertices.append(list(key))
    return index_of[key]


def ring(points):
    return [v(*p) for p in points]


def prism(outline, z0, z1):
    """Floor, roof and walls of a vertical prism over a counter-clockwise outline."""
    floor = [ring([(x, y, z0) for x, y in reversed(outline)])]
    roof = [ring([(x, y, z1) for x, y in outline])]
    walls = []
    for (ax, ay), (bx, by) in zip(outline, outline[1:] + outline[:1]):
        walls.append([ring([(ax, ay, z0), (bx, by, z0), (bx, by, z1), (ax, ay, z1)])])
    return floor, roof, walls


def solid(surfaces, kinds):
    types = ["GroundSurface", "RoofSurface", "WallSurface"]
    return {
        "type": "Solid",
        "lod": "2.2",
        "boundaries": [surfaces],
        "semantics": {
            "surfaces": [{"type": t} for t in types],
            "values": [[types.index(k) for k in kinds]],
        },
    }


def gabled_house(x0, y0, width, depth, eaves, ridge):
    """A house whose ridge runs along x, gable walls at x0 and x0 + width."""
    x1, y1, ym = x0 + width, y0 + depth, y0 + depth / 2
    surfaces, kinds = [], []
    surfaces.append([ring([(x0, y0, 0), (x0, y1, 0), (x1, y1, 0), (x1, y0, 0)])])
    kinds.append("GroundSurface")
    surfaces.append([ring([(x0, y0, eaves), (x1, y0, eaves), (x1, ym, ridge), (x0, ym, ridge)])])
    kinds.append("RoofSurface")
    surfaces.append([ring([(x1, y1, eaves), (x0, y1, eaves), (x0, ym, ridge), (x1, ym, ridge)])])
    kinds.append("RoofSurface")
    surfaces.append([ring([(x0, y0, 0), (x1, y0, 0), (x1, y0, eaves), (x0, y0, eaves)])])
    surfaces.append([ring([(x1, y1, 0), (x0, y1, 0), (x0, y1, eaves), (x1, y1, eaves)])])
    surfaces.append([ring([(x1, y0, 0), (x1, y1, 0), (x1, y1, eaves), (x1, ym, ridge), (x1, y0, eaves)])])
    surfaces.append([ring([(x0, y1, 0), (x0, y0, 0), (x0, y0, eaves), (x0, ym, ridge), (x0, y1, eaves)])])
    kinds += ["WallSurface"] * 4
    return solid(surfaces, kinds)


def courtyard_block(x0, y0, size, yard, height):
    a, b = x0, x0 + size
    c, d = x0 + (size - yard) / 2, x0 + (size + yard) / 2
    ya, yb, yc, yd = y0, y0 + size, y0 + (size - yard) / 2, y0 + (size + yard) / 2
    outer = [(a, ya), (b, ya), (b, yb), (a, yb)]
    inner = [(c, yc), (c, yd), (d, yd), (d, yc)]  # clockwise seen from above: a hole
    floor = [ring([(x, y, 0) for x, y in reversed(outer)]), ring([(x, y, 0) for x, y in reversed(inner)])]
    roof = [ring([(x, y, height) for x, y in outer]), ring([(x, y, height) for x, y in inner])]
    walls = []
    for loop in (outer, inner):
        for (ax, ay), (bx, by) in zip(loop, loop[1:] + loop[:1]):
            walls.append([ring([(ax, ay, 0), (bx, by, 0), (bx, by, height), (ax, ay, height)])])
    return solid([floor, roof] + walls, ["GroundSurface", "RoofSurface"] + ["WallSurface"] * len(walls))


def hipped_tower(x0, y0, size, z0, eaves, apex):
    x1, y1 = x0 + size, y0 + size
    mx, my = x0 + size / 2, y0 + size / 2
    floor, _, walls = prism([(x0, y0), (x1, y0), (x1, y1), (x0, y1)], z0, eaves)
    corners = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
    roofs = []
    for (ax, ay), (bx, by) in zip(corners, corners[1:] + corners[:1]):
        roofs.append([ring([(ax, ay, eaves), (bx, by, eaves), (mx, my, apex)])])
    return solid([floor] + roofs + walls, ["GroundSurface"] + ["RoofSurface"] * 4 + ["WallSurface"] * 4)


def box_solid(outline, z0, z1):
    floor, roof, walls = prism(outline, z0, z1)
    return solid([floor, roof] + walls, ["GroundSurface", "RoofSurface"] + ["WallSurface"] * len(walls))


objects = {}
for i in range(4):  # terraced houses, 7 m wide, wall to wall
    objects[f"terrace-{i + 1}"] = {
        "type": "Building",
        "attributes": {"function": "residential", "yearOfConstruction": 1912 + i,
                       "storeysAboveGround": 2, "roofType": "gabled"},
        "geometry": [gabled_house(7.0 * i, 0.0, 7.0, 10.0, 6.0, 9.5)],
    }
objects["courtyard-block"] = {
    "type": "Building",
    "attributes": {"function": "residential", "yearOfConstruction": 1934,
                   "storeysAboveGround": 5, "roofType": "flat"},
    "geometry": [courtyard_block(40.0, -5.0, 36.0, 16.0, 16.0)],
}
objects["tower"] = {
    "type": "Building",
    "attributes": {"function": "office", "yearOfConstruction": 1972},
    "children": ["tower-podium", "tower-shaft"],
}
objects["tower-podium"] = {
    "type": "BuildingPart", "parents": ["tower"],
    "geometry": [box_solid([(0.0, 24.0), (30.0, 24.0), (30.0, 44.0), (0.0, 44.0)], 0.0, 6.0)],
}
objects["tower-shaft"] = {
    "type": "BuildingPart", "parents": ["tower"],
    "geometry": [hipped_tower(8.0, 27.0, 14.0, 6.0, 40.0, 46.0)],
}

# Move every vertex to map coordinates: integer millimetres from the transform's translate.
model = {
    "type": "CityJSON",
    "version": "2.0",
    "transform": {"scale": [SCALE] * 3, "translate": list(ORIGIN)},
    "metadata": {"referenceSystem": "https://www.opengis.net/def/crs/EPSG/0/3006",
                 "title": "urbanray small-city example (generated by make_city.py)"},
    "CityObjects": objects,
    "vertices": vertices,
}
out = pathlib.Path(__file__).with_name("small-city.city.json")
out.write_text(json.dumps(model, separators=(",", ":")) + "\n")
print(f"wrote {out}: {len(objects)} city objects, {len(vertices)} vertices")
